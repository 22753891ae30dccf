"""The first seconds, before the async runtime has arrived: the page's status says what this reader
is getting (Python starting; waiting for a touch when saving data; a static preview only without
JavaScript), in the page's language, and the runtime's own sentence takes over once it runs."""
import pytest

from tests.conftest import wait_state
from tests.pages import ARTICLE, engine, expected_matrices, matrices, messages

pytestmark = [pytest.mark.page, pytest.mark.cold]
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}
CONNECTION = "Object.defineProperty(Navigator.prototype, 'connection', { get: () => ({ saveData: true }) });"


def held_runtime(page):
    """Hold runtime.js at the server's door; returns the list its route lands in."""
    held = []
    page.route("**/assets/widgets/runtime.js", lambda route: held.append(route))
    return held


def shown_status(page) -> str:
    return engine(page).locator('[data-role="status"]').inner_text()


@pytest.mark.parametrize("lang", ARTICLE)
def test_a_reader_with_javascript_is_told_python_is_starting_before_the_runtime_arrives(site, page, lang):
    t = messages("frame-explorer", lang)
    held = held_runtime(page)
    page.goto(site.url + ARTICLE[lang], wait_until="domcontentloaded")
    page.wait_for_function("() => document.documentElement.classList.contains('gl-starting')")
    assert shown_status(page) == t["status-loading"]
    assert held, "the runtime was requested"
    held[0].continue_()
    wait_state(page, "ready")
    assert shown_status(page) == t["status-ready"]


@pytest.mark.parametrize("lang", ARTICLE)
def test_a_reader_saving_data_is_told_python_waits_for_a_touch_before_the_runtime_arrives(site, page, lang):
    t = messages("frame-explorer", lang)
    page.add_init_script(CONNECTION)
    held = held_runtime(page)
    page.goto(site.url + ARTICLE[lang], wait_until="domcontentloaded")
    page.wait_for_function("() => document.documentElement.classList.contains('gl-script')")
    assert shown_status(page) == t["status-save-data"]
    held[0].continue_()
    page.wait_for_function("() => !document.querySelector('[data-role=\"engine\"] .gl-say-static')")  # the runtime wrote
    assert shown_status(page) == t["status-save-data"]


@pytest.mark.parametrize("lang", ARTICLE)
def test_without_javascript_only_the_static_preview_is_said(browser, server, lang):
    context = browser.new_context(java_script_enabled=False)
    page = context.new_page()
    page.goto(server + ARTICLE[lang])
    assert shown_status(page) == messages("frame-explorer", lang)["status-static"]
    context.close()


@pytest.mark.parametrize("lang", ARTICLE)
def test_a_control_moved_while_python_starts_is_visibly_pending_then_followed(site, page, lang):
    t = messages("frame-explorer", lang)
    held, released = [], []
    # Python's own files wait at the door (the worker's requests are the page's), the runtime does not.
    page.context.route("**/assets/pyodide/**", lambda route: route.continue_() if released else held.append(route))
    page.goto(site.url + ARTICLE[lang], wait_until="domcontentloaded")
    widget = page.locator('[data-widget="frame-explorer"]').first
    page.wait_for_function("() => document.querySelector('[data-widget=\"frame-explorer\"]').dataset.state === 'loading'")
    before = matrices(widget)
    widget.locator('input[type="number"][name="a1"]').fill("35")
    page.wait_for_function("() => document.querySelector('[data-widget=\"frame-explorer\"]').hasAttribute('data-pending')")
    message = widget.locator('[data-role="message"]')
    assert message.is_visible() and message.text_content() == t["status-pending"]
    assert matrices(widget) == before  # nothing pretends to be live
    assert float(widget.locator("svg.gl-figure").first.evaluate("e => getComputedStyle(e).opacity")) < 1
    released.append(True)
    for route in held:
        route.continue_()
    wait_state(page, "ready")
    page.wait_for_function("() => !document.querySelector('[data-widget=\"frame-explorer\"]').hasAttribute('data-pending')")
    assert matrices(widget) == expected_matrices({**START, "a1": 35.0})
    assert message.is_hidden()


# The header's buttons' left edges, and whether Material's bundle has run (it takes away `no-js`).
HEADER = """() => ({ bundle: !document.documentElement.classList.contains('no-js'),
  search: document.querySelector('.md-search__inner').getBoundingClientRect().left,
  palette: [...document.querySelectorAll('[data-md-component="palette"] label')].some(l => !l.hidden),
  x: [...document.querySelectorAll('.md-header__inner > .md-header__option, .md-header__inner > label.md-header__button')]
       .map(e => Math.round(e.getBoundingClientRect().left * 2) / 2) })"""


@pytest.mark.parametrize("width", [375, 1280])  # a search button on a phone, a search field on a desktop
@pytest.mark.parametrize("lang", ARTICLE)
def test_the_headers_buttons_keep_their_places_while_materials_script_arrives(site, page, lang, width):
    page.set_viewport_size({"width": width, "height": 800})
    held = []
    page.route("**/assets/javascripts/bundle.*.min.js", lambda route: held.append(route))
    # The bundle is a script at the end of the body: the page is parsed and shown up to it, and waits.
    page.goto(site.url + ("/" if lang == "zh" else "/en/"), wait_until="commit")
    page.wait_for_function("() => document.querySelector('.md-footer')")
    before = page.evaluate(HEADER)
    assert held and not before["bundle"] and not before["palette"], before
    held[0].continue_()
    page.wait_for_function(f"() => ({HEADER})().palette")
    after = page.evaluate(HEADER)
    assert after["bundle"] and len(after["x"]) >= 3 and after["x"] == before["x"], (before, after)
    assert width < 1000 or after["search"] == before["search"], (before, after)  # the field, where it was kept
