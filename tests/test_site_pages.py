"""The built site in Chromium: math, language switcher, search, and a boot that fails."""
import pytest

from tests.conftest import wait_state
from tests.pages import ARTICLE, engine, engine_said, expected_matrices, matrices, rendered_text

pytestmark = pytest.mark.page
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}


@pytest.mark.parametrize("lang", ARTICLE)
def test_math_is_typeset_with_no_raw_tex_left_visible(site, lang):
    page = site.open(ARTICLE[lang])
    assert page.locator('math[display="block"]').count() >= 10
    assert page.locator("merror, .temml-error").count() == 0
    text = rendered_text(page, "article")
    for raw in ("$$", "\\(", "\\[", "\\begin", "\\frac"):
        assert raw not in text
    # The formulas are laid out in the self-hosted math font, and it loaded.
    assert page.evaluate("() => document.fonts.ready.then(() => document.fonts.check('16px \\'GL STIX Two Math\\''))")
    assert page.locator("math").first.evaluate("m => getComputedStyle(m).fontFamily").startswith('"GL STIX Two Math"')


@pytest.mark.parametrize("start, other", [("/article/", "/en/article/"), ("/en/article/", "/article/")])
def test_language_switcher_lands_on_the_same_page(site, start, other):
    page = site.open(start)
    page.locator(".md-header__option .md-select").hover()
    target = "English" if other.startswith("/en/") else "中文"
    page.locator(".md-select__link", has_text=target).click()
    page.wait_for_url(site.url + other)
    wait_state(page, "ready")


def test_chinese_search_finds_a_chinese_word(site):
    page = site.open("/")
    page.locator("label.md-search__icon, .md-search__input").first.click()
    page.locator(".md-search__input").fill("万向锁")
    # Material reads the query on keyup (or focus, or when its index is ready); fill() sends no
    # key, so without one the query could be missed. An IME likewise ends with a key release.
    page.locator(".md-search__input").press("End")
    results = page.locator(".md-search-result__item")
    results.first.wait_for(timeout=90_000)  # the search worker indexes the site first
    assert "万向锁" in results.first.inner_text().replace("\u200b", "")


def test_a_text_only_page_starts_no_python(site, page):
    requested = []
    page.on("request", lambda r: requested.append(r.url))
    site.open("/")
    assert page.locator("[data-widget]").count() == 0
    assert not [u for u in requested if "/assets/pyodide/" in u or "worker.js" in u]


@pytest.mark.cold  # numpy must come over the network, not from a boot cache kept by a test before
@pytest.mark.parametrize("lang", ARTICLE)
def test_a_missing_numpy_gives_a_translated_error_keeps_the_numbers_and_retry_recovers(site, page, guard, lang):
    guard.allow(r"numpy-.*\.whl")
    guard.allow(r"status of 404")
    guard.allow(r"(?i)(numpy|failed to (load|fetch)|no module named)")
    # Without numpy's files the worker falls back to its wheel: neither is there.
    page.route("**/numpy-files.zst", lambda r: r.fulfill(status=404, body="missing"))
    page.route("**/numpy-*.whl", lambda r: r.fulfill(status=404, body="missing"))
    site.open(ARTICLE[lang], state="error")
    widget = page.locator('[data-widget="frame-explorer"]').first
    status, msg = engine_said(page)
    assert status.startswith(msg["status-error"])
    assert ("无法" in status) if lang == "zh" else ("could not start" in status)
    assert "numpy-2.0.2-0site-cp312-cp312-pyodide_2024_0_wasm32.whl" in status  # the file is named
    assert matrices(widget) == expected_matrices(START)
    retry = engine(page).locator('[data-role="retry"]')
    assert retry.is_visible()
    page.unroute("**/numpy-files.zst")
    page.unroute("**/numpy-*.whl")
    retry.click()
    wait_state(page, "ready")
    assert matrices(widget) == expected_matrices(START)


def test_the_guard_catches_an_off_origin_request(site, page, guard):
    from playwright.sync_api import Error
    site.open("/")
    # The page's CSP would refuse a fetch before any request is made; a navigation is not.
    with pytest.raises(Error):
        page.goto("http://example.com/x")
    caught = [p for p in guard.problems if "off-origin request: http://example.com/x" in p]
    assert caught
    guard.problems.clear()
