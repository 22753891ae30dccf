"""Where a reader lands: a deep link, a table-of-contents click and the back button put the
heading just under the sticky header on the first try; the language switcher keeps the section;
a keyboard reader's focus is never hidden under the header."""
import pytest

from tests.conftest import wait_state
from tests.pages import ARTICLE

pytestmark = pytest.mark.page
LINKS = ("fourth-gimbal", "rotation-matrices", "more-rotations")
NEAR = 100  # px below the header's bottom edge

def still(where: str, arg: str = "") -> str:
    """A promise that resolves once the number `where` computes stays put over two frames (a smooth
    scroll or a late layout would not)."""
    return f"""{arg or "()"} => new Promise(resolve => {{
  const where = () => {where};
  let last = where(), still = 0;
  const look = () => requestAnimationFrame(() => {{
    const now = where();
    still = now === last ? still + 1 : 0;
    last = now;
    still >= 2 ? resolve(now) : look();
  }});
  look();
}})"""


STILL = still("document.getElementById(id).getBoundingClientRect().top", "id")
# The header's language selector, once the pointer would land on it (-1 while something covers it):
# closing the search lays the header out again, and a pointer aimed at the selector meanwhile
# lands on the search field.
SELECTOR_STILL = still("""(() => { const s = document.querySelector('.md-header .md-select'), r = s.getBoundingClientRect();
    return s.contains(document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2)) ? r.left : -Math.random(); })()""")


@pytest.fixture
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": 1280, "height": 900}}


def header_bottom(page) -> float:
    return page.evaluate("() => document.querySelector('.md-header').getBoundingClientRect().bottom")


def assert_at_top(page, id_: str, label: str):
    """The heading sits just under the header, or, for a section too short to fill the screen
    below it, the page is scrolled to its very end with the heading in view."""
    top = page.evaluate(STILL, id_) - header_bottom(page)
    at_end = page.evaluate("() => Math.abs(scrollY + innerHeight - document.documentElement.scrollHeight) < 1")
    assert 0 <= top <= (page.viewport_size["height"] / 2 if at_end else NEAR), f"{label}: #{id_} is {top:.0f} px below the header"


@pytest.mark.parametrize("lang", ARTICLE)
def test_deep_links_land_at_their_heading(site, page, lang):
    for id_ in LINKS:
        site.open(f"{ARTICLE[lang]}#{id_}")
        assert_at_top(page, id_, f"{lang} deep link")


@pytest.mark.parametrize("lang", ARTICLE)
def test_toc_clicks_and_back_land_at_their_heading(site, page, lang):
    site.open(ARTICLE[lang])
    toc = page.locator(".md-sidebar--secondary")
    for id_ in LINKS:
        toc.locator(f'a[href="#{id_}"]').click()
        assert_at_top(page, id_, f"{lang} TOC click")
        active = toc.locator("a.md-nav__link--active")
        assert active.get_attribute("href") == f"#{id_}", f"{lang}: the TOC highlights another section"
    page.go_back()
    assert_at_top(page, LINKS[-2], f"{lang} back button")


@pytest.mark.parametrize("lang, other", [("en", "zh"), ("zh", "en")])
def test_language_switch_keeps_the_section(site, page, lang, other):
    site.open(ARTICLE[lang])
    # Scrolled there by hand (no fragment): the nearest heading above the viewport's top is carried.
    page.evaluate("() => document.getElementById('lost-dof').scrollIntoView()")
    page.mouse.wheel(0, 300)
    assert page.evaluate(STILL, "lost-dof") < 0  # its heading is above the viewport now
    page.locator(".md-header .md-select").hover()
    with page.expect_navigation(wait_until="domcontentloaded"):
        page.locator(f'.md-header a.md-select__link[hreflang="{other}"]').click()
    assert page.url == f"{site.url}{ARTICLE[other]}#lost-dof"
    wait_state(page, "ready")
    assert_at_top(page, "lost-dof", f"{lang} -> {other} by scrolling")
    # Reached by a link: the fragment is carried as it is.
    page.locator(".md-sidebar--secondary a[href='#appendix']").click()
    page.locator(".md-header .md-select").hover()
    with page.expect_navigation(wait_until="domcontentloaded"):
        page.locator(f'.md-header a.md-select__link[hreflang="{lang}"]').click()
    assert page.url == f"{site.url}{ARTICLE[lang]}#appendix"
    wait_state(page, "ready")
    assert_at_top(page, "appendix", f"{other} -> {lang} by a link")


def search_worker_done(page):
    """Call before the page loads; returns a test that Material's search worker has its scripts.
    The worker imports lunr's scripts after the load event, and leaving while they are in flight
    aborts them, which the guard would rightly count as a failed request."""
    pending, finished = set(), set()
    page.on("request", lambda r: pending.add(r.url))
    page.on("requestfinished", lambda r: (pending.discard(r.url), finished.add(r.url)))
    page.on("requestfailed", lambda r: pending.discard(r.url))
    return lambda: not pending and any(u.endswith("/lunr.multi.min.js") for u in finished)


def test_language_switch_works_without_widgets_on_a_text_page(site, page):
    done = search_worker_done(page)
    page.goto(site.url + "/en/")
    for _ in range(200):
        if done():
            break
        page.wait_for_timeout(50)
    assert done(), "Material's search worker never finished loading lunr"
    assert page.locator("[data-widget]").count() == 0
    page.locator(".md-header .md-select").hover()
    link = page.locator('.md-header a.md-select__link[hreflang="zh"]')
    link.click()
    page.wait_for_url(f"{site.url}/", wait_until="domcontentloaded")
    assert page.evaluate("() => document.documentElement.lang") == "zh"


# Where the focused element lies once the page has scrolled to it and Material has shown or hidden
# its "Back to top" button (on the scroll, a frame later), with the header's bottom and that button.
FOCUSED = """async () => {
  await new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)));
  const el = document.activeElement, r = el.getBoundingClientRect();
  const where = el.closest('.gl-widget') ? 'widget' : el.closest('.md-content') ? 'content' : 'outside';
  const header = document.querySelector('.md-header').getBoundingClientRect().bottom;
  const top = document.querySelector('.md-top');
  const button = top && !top.hidden ? top.getBoundingClientRect() : null;
  const covered = Boolean(button) && r.left < button.right && r.right > button.left && r.top < button.bottom && r.bottom > button.top;
  return { where, top: r.top, bottom: r.bottom, header, shown: Boolean(button), covered, tag: el.outerHTML.slice(0, 80) };
}"""


@pytest.mark.parametrize("lang", ARTICLE)
def test_shift_tab_never_hides_focus_under_the_header_or_back_to_top(site, page, lang):
    site.open(ARTICLE[lang])
    page.locator(".md-footer a").last.focus()
    seen, shown = 0, 0
    for _ in range(400):
        page.keyboard.press("Shift+Tab")
        box = page.evaluate(FOCUSED)
        if box["where"] == "outside" and seen:
            break
        if box["where"] == "outside":
            continue
        seen += box["where"] == "widget"
        shown += box["shown"]
        assert not box["covered"], f"{lang}: under Back to top: {box}"
        assert box["top"] >= box["header"] - 0.5 and box["bottom"] <= 900.5, f"{lang}: {box}"
    assert seen >= 60, f"{lang}: only {seen} widget focus stops"
    assert shown >= 20, f"{lang}: Back to top was shown at only {shown} stops"  # it shows while the page scrolls up


# The header's controls a keyboard reader can reach (Material's palette toggle is a label).
HEADER_STOPS = """() => [...document.querySelectorAll('.md-header a[href], .md-header button, .md-header input, .md-header label[tabindex]')]
  .filter(el => el.getClientRects().length && getComputedStyle(el).visibility !== 'hidden').length"""
FOCUS_STOP = """i => {
  const el = [...document.querySelectorAll('.md-header a[href], .md-header button, .md-header input, .md-header label[tabindex]')]
    .filter(el => el.getClientRects().length && getComputedStyle(el).visibility !== 'hidden')[i];
  el.focus();
  return el.outerHTML.slice(0, 80);
}"""


@pytest.mark.parametrize("lang", ARTICLE)
def test_using_the_header_never_scrolls_the_article(site, page, lang):
    site.open(f"{ARTICLE[lang]}#appendix")
    assert_at_top(page, "appendix", f"{lang} deep link")
    here = page.evaluate("() => scrollY")
    for _ in range(2):  # to the other scheme and back
        page.locator('.md-header [data-md-component="palette"] label:visible').first.click()
        page.evaluate(STILL, "appendix")
        assert page.evaluate("() => scrollY") == here, f"{lang}: the palette toggle scrolled the page"
    count = page.evaluate(HEADER_STOPS)
    assert count >= 5  # the home link, the two palette inputs, the language selector and its links, the search
    for i in range(count):  # in the order Tab reaches them; the search field comes last, as it opens the search
        stop = page.evaluate(FOCUS_STOP, i)
        page.evaluate(STILL, "appendix")
        assert page.evaluate("() => scrollY") == here, f"{lang}: focusing {stop} scrolled the page"
    page.keyboard.press("Escape")
    page.evaluate(SELECTOR_STILL)
    other = page.locator(f'.md-header a.md-select__link:not([hreflang="{lang}"])').first
    page.locator(".md-header .md-select").hover()
    other.hover()  # the switcher names the section being read once pointed at
    assert other.get_attribute("href").endswith("#appendix")
