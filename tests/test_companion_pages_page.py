"""The article and its companion pages in Chromium: an old link into the article's section 0.4
lands on the page that holds it now, with its widget's state; the pages follow each other in the
navigation and in the footer's previous / next links; the language switch keeps page and section."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.conftest import wait_state
from tests.pages import matrices
from tests.site_map import ORDER, PAGES
from tests.test_reader_place_page import STILL, assert_at_top

pytestmark = pytest.mark.page
ARTICLE = PAGES["article"]


@pytest.fixture(autouse=True)
def leaving_early(guard):
    # The forwarding script stops the old article's download (what it is for), and a test that
    # moves on from a page may leave before Material's search worker has its lunr scripts.
    guard.allow(r"request failed: \S+/article/(\?\S*)? net::ERR_ABORTED")
    guard.allow(r"request failed: \S+/lunr\.\S+ net::ERR_ABORTED")


def follow(page, url: str, lands: str):
    """Open `url` and wait until the page it forwards to, `lands` (a full URL), has loaded."""
    page.goto(url, wait_until="commit")
    page.wait_for_url(lands, wait_until="load")
    wait_state(page, "ready")


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_an_old_link_to_a_moved_section_lands_at_its_heading_on_its_new_page(site, page, lang):
    for section, now in (("quaternions", "recovery"), ("interpolation", "interpolation"), ("apollo-11", "no-escape")):
        follow(page, f"{site.url}{ARTICLE[lang]}#{section}", f"{site.url}{PAGES[now][lang]}#{section}")
        assert_at_top(page, section, f"{lang} old link to #{section}")
    # A section that stayed is not sent anywhere.
    page.goto(f"{site.url}{ARTICLE[lang]}#lock-intrinsic")
    wait_state(page, "ready")
    assert page.url == f"{site.url}{ARTICLE[lang]}#lock-intrinsic"


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_an_old_link_to_a_moved_widget_lands_on_its_page_with_its_state_and_back_skips_it(site, page, lang):
    query = "?euler-recovery-1.qw=1&euler-recovery-1.order=zyx#euler-recovery-1"
    follow(page, f"{site.url}{ARTICLE[lang]}{query}", f"{site.url}{PAGES['recovery'][lang]}{query}")
    widget = page.locator("#euler-recovery-1")
    page.wait_for_function("() => document.querySelector('#euler-recovery-1 select[name=\"order\"]').value === 'zyx'")
    assert widget.locator('input[name="qw"]').input_value() == "1"
    # R is the rotation of q = (1, 0.5, 0.5, 0.5) normalised; scipy takes the scalar last.
    want = Rotation.from_quat([0.5, 0.5, 0.5, 1]).as_matrix().ravel()
    page.wait_for_function("() => document.querySelector('#euler-recovery-1').getAttribute('aria-busy') !== 'true'")
    shown = np.array(matrices(widget)["R"], dtype=float)
    assert np.allclose(shown, want, atol=5.1e-5), shown
    assert page.evaluate("() => history.length") == 2  # the old address was replaced, not stacked


def test_an_old_widget_link_without_a_fragment_is_forwarded_by_its_query(site, page):
    follow(page, f"{site.url}{ARTICLE['en']}?interpolation-1.t=0.25", f"{site.url}{PAGES['interpolation']['en']}?interpolation-1.t=0.25")
    page.wait_for_function("() => document.querySelector('#interpolation-1 input[type=\"number\"][name=\"t\"]').value === '0.25'")
    # And a query that names only the article's own widgets stays.
    page.goto(f"{site.url}{ARTICLE['en']}?frame-explorer-1.a1=10")
    wait_state(page, "ready")
    assert page.url == f"{site.url}{ARTICLE['en']}?frame-explorer-1.a1=10"


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_the_pages_follow_each_other_in_the_navigation_and_the_footer(site, page, lang):
    paths = [PAGES[name][lang] for name in ORDER]
    for i, path in enumerate(paths):
        site.open(path)  # live before it is left: leaving a page that boots Python aborts its downloads
        nav = page.eval_on_selector_all(".md-sidebar--primary .md-nav__link[href]:not([href^='#'])",
                                        "links => links.map(a => new URL(a.href).pathname)")
        assert list(dict.fromkeys(nav)) == paths, path
        links = {kind: page.locator(f"a.md-footer__link--{kind}") for kind in ("prev", "next")}
        hrefs = {kind: (new_path(page, a) if a.count() else None) for kind, a in links.items()}
        assert hrefs == {"prev": paths[i - 1] if i else None, "next": paths[i + 1] if i + 1 < len(paths) else None}, path
    # The companions are grouped under a section named in the page's language.
    section = page.locator(".md-sidebar--primary .md-nav__item--section > label, .md-sidebar--primary .md-nav__item--section > .md-nav__link")
    assert ("原笔记之外" if lang == "zh" else "Beyond the note") in section.first.inner_text()


def new_path(page, link) -> str:
    return page.evaluate("a => new URL(a.href).pathname", link.element_handle())


def test_the_language_switch_on_a_companion_page_keeps_the_page_and_the_section(site, page):
    site.open(f"{PAGES['recovery']['zh']}#quaternions")
    assert page.evaluate(STILL, "quaternions") >= 0
    page.locator(".md-header .md-select").hover()
    with page.expect_navigation(wait_until="domcontentloaded"):
        page.locator('.md-header a.md-select__link[hreflang="en"]').click()
    assert page.url == f"{site.url}{PAGES['recovery']['en']}#quaternions"
    wait_state(page, "ready")
    assert_at_top(page, "quaternions", "zh -> en on a companion page")
