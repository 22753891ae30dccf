"""Widget state in a link, Copy link and the Python snippet, in a real Chromium, both languages."""
import contextlib
import io
import random
from urllib.parse import quote

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hooks.markup import frame_explorer
from tests.conftest import wait_state
from tests.pages import ARTICLE, matrices, messages, read, settle
from widgets.rotations import SEQUENCES

pytestmark = [pytest.mark.page, pytest.mark.cold]
LANGS = ("zh", "en")
ID = "frame-explorer-1"  # the article's only frame-explorer, named by its rank
WIDGET = f"#{ID}"
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}


@pytest.fixture(params=LANGS)
def lang(request):
    return request.param


def link(lang: str, pairs: dict) -> str:
    return ARTICLE[lang] + "?" + "&".join(f"{quote(k)}={quote(v)}" for k, v in pairs.items())


def oracle(state: dict) -> dict:
    """R1 R2 R3 and E by scipy: upper-case sequence intrinsic, lower case extrinsic."""
    order, angles = state["order"], [state["a1"], state["a2"], state["a3"]]
    seq = order.upper() if state["frame"] == "intrinsic" else order
    out = {f"R{i + 1}": Rotation.from_euler(axis, a, degrees=True).as_matrix()
           for i, (axis, a) in enumerate(zip(order, angles))}
    out["E"] = Rotation.from_euler(seq, angles, degrees=True).as_matrix()
    return out


def assert_shows_oracle(widget, state: dict):
    shown = matrices(widget)
    for name, m in oracle(state).items():
        cells = np.array([float(c) for c in shown[name]]).reshape(3, 3)
        assert np.abs(cells - m).max() <= 5e-5 + 1e-12, name


def run_snippet(widget) -> dict:
    """The page's Python snippet, run as a script in CPython: its variables."""
    script = widget.locator('code[data-code="python"]').text_content()
    namespace = {"__name__": "__main__"}
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(script, "<page snippet>", "exec"), namespace)
    return namespace


def random_state(rng) -> dict:
    return {"order": rng.choice(SEQUENCES), "frame": rng.choice(("intrinsic", "extrinsic")),
            **{f"a{n}": round(rng.uniform(-180, 180), rng.choice((0, 1, 3, 6))) for n in (1, 2, 3)}}


def test_a_link_with_a_random_valid_state_loads_it_and_the_snippet_reproduces_it(page, site, lang):
    rng = random.Random(f"share-{lang}")
    held = []  # the worker's widgets.zip, held so that Python cannot go live before the checks below
    page.route("**/widgets.zip", held.append)
    for attempt in range(2):
        state = random_state(rng)
        page.goto(site.url + link(lang, {f"{ID}.{k}": str(v) for k, v in state.items()}), wait_until="commit")
        widget = page.locator(WIDGET)
        # Until Python is live: the prerendered default, and a status saying the link's state is coming.
        page.wait_for_selector(f'{WIDGET}[data-state="loading"]')
        assert widget.locator('[data-role="message"]').text_content() == messages("frame-explorer", lang)["status-linked"]
        assert_shows_oracle(widget, START)
        for _ in range(500):  # the worker asks for it once the core is in
            if held:
                break
            page.wait_for_timeout(20)
        assert held, "the worker never requested widgets.zip"
        held.pop().continue_()
        wait_state(page, "ready")
        settle(page)
        assert_shows_oracle(widget, state)
        assert widget.locator('select[name="order"]').input_value() == state["order"]
        assert float(widget.locator('input[type="number"][name="a2"]').input_value()) == state["a2"]
        assert widget.locator('[data-role="message"]').is_hidden()
        ns = run_snippet(widget)
        assert np.abs(ns["E"] - oracle(state)["E"]).max() <= 1e-12, attempt
        assert (ns["a1"], ns["a2"], ns["a3"]) == (state["a1"], state["a2"], state["a3"])


def test_bad_values_show_the_message_naming_each_and_keep_their_defaults(site, lang):
    pairs = {f"{ID}.a1": "200", f"{ID}.order": "xxy", f"{ID}.zoom": "3", f"{ID}.a2": "",
             f"{ID}.a3": "-12.5", "nowhere.a1": "5", "q": "gimbal"}
    page = site.open(link(lang, pairs))
    widget = page.locator(WIDGET)
    settle(page)
    assert_shows_oracle(widget, {**START, "a3": -12.5})  # the valid one applies
    t = messages("frame-explorer", lang)
    want = [t["link-out-of-range"].replace("{param}", "a1").replace("{value}", "200"),
            t["link-unknown-value"].replace("{param}", "order").replace("{value}", "xxy"),
            t["link-unknown-param"].replace("{param}", "zoom"),
            t["link-not-a-number"].replace("{param}", "a2").replace("{value}", "")]
    message = widget.locator('[data-role="message"]')
    assert message.is_visible()
    assert message.text_content() == " ".join(want)  # in the link's order
    assert widget.locator('input[type="number"][name="a1"]').input_value() == "30"
    assert "NaN" not in widget.text_content()
    # Every other widget on the page is untouched by keys that are not its own.
    assert page.locator('[data-widget] [data-role="message"]:not([hidden])').count() == 1


HOSTILE = '<img src=x onerror="window.pwned=1">'


def test_a_hostile_value_inserts_nothing_and_runs_nothing(site, lang):
    pairs = {f"{ID}.order": HOSTILE, f"{ID}.zoom": HOSTILE, HOSTILE: "1", f"{ID}.a1": "45"}
    page = site.open(link(lang, pairs))
    widget = page.locator(WIDGET)
    settle(page)
    assert page.locator("img[src='x']").count() == 0 and widget.locator("img").count() == 0
    assert page.evaluate("() => window.pwned") is None
    text = widget.locator('[data-role="message"]').text_content()
    assert HOSTILE[:40] in text  # shown as text, escaped by being text
    assert_shows_oracle(widget, {**START, "a1": 45.0})


def test_copy_link_round_trip_opens_the_same_numbers_in_a_new_tab_and_without_a_clipboard_shows_the_link(context, page, site, lang):
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=site.url)
    page = site.open(ARTICLE[lang])
    address = page.url
    widget = page.locator(WIDGET)
    widget.locator('select[name="order"]').select_option("zyz")
    widget.locator('select[name="frame"]').select_option("extrinsic")
    widget.locator('input[type="number"][name="a1"]').fill("-12.5")
    slider = widget.locator('input[type="range"][name="a3"]')
    for _ in range(4):
        slider.press("ArrowLeft")
    settle(page)
    svg = widget.locator('svg[data-role="orbit"]')
    svg.focus()
    svg.press("ArrowLeft")
    settle(page)
    assert page.url == address, "the address bar is never rewritten"
    before = read(widget)
    widget.locator('[data-role="copy-link"]').click()
    note = widget.locator('[data-role="link-note"]')
    page.wait_for_selector(f'{WIDGET} [data-role="link-note"]:not(:empty)')
    copied = page.evaluate("() => navigator.clipboard.readText()")
    assert copied == site.url + ARTICLE[lang] + (
        f"?{ID}.order=zyz&{ID}.frame=extrinsic&{ID}.a1=-12.5&{ID}.a3=16&{ID}.az=40#{ID}")
    # Pasted as HTML, the link is titled by the widget's title and the page's.
    pasted = page.evaluate("""async () => {
      const [item] = await navigator.clipboard.read();
      const html = await (await item.getType('text/html')).text();
      const a = new DOMParser().parseFromString(html, 'text/html').querySelector('a');
      return {href: a.href, text: a.textContent, types: item.types};
    }""")
    assert pasted["href"] == copied and "text/plain" in pasted["types"]
    assert pasted["text"] == f"{frame_explorer.STRINGS[lang]['title']} · {page.title()}"
    # A screen reader hears the sentence alone; the address is shown beside it, out of any live region.
    assert note.text_content() == messages("frame-explorer", lang)["link-copied"]
    shown = widget.locator('[data-role="link-url"]')
    assert shown.text_content() == copied and shown.is_visible()
    assert shown.evaluate("e => e.closest('[aria-live]')") is None
    fresh = context.new_page()
    fresh.goto(copied)
    wait_state(fresh, "ready")
    settle(fresh)
    assert read(fresh.locator(WIDGET)) == before
    assert fresh.evaluate("() => location.hash") == f"#{ID}"
    fresh.close()
    # Without a clipboard (an insecure page, a refused permission) the reader is told to copy the link shown.
    page.evaluate("() => Object.defineProperty(Navigator.prototype, 'clipboard', { get: () => undefined })")
    widget.locator('[data-role="copy-link"]').click()
    page.wait_for_function("([n, want]) => document.querySelector(n).textContent === want",
                           arg=[f'{WIDGET} [data-role="link-note"]', messages("frame-explorer", lang)["link-manual"]])
    assert shown.text_content() == copied


def test_keyboard_reaches_copy_link_and_the_python_disclosure(context, site, lang):
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=site.url)
    page = site.open(ARTICLE[lang])
    widget = page.locator(WIDGET)
    widget.locator('[data-role="reset-camera"]').focus()

    def tab_to(selector: str):
        for _ in range(12):
            page.keyboard.press("Tab")
            if page.evaluate("s => document.activeElement.matches(s)", f"{WIDGET} {selector}"):
                return
        raise AssertionError(f"Tab never reached {selector}")

    tab_to('[data-role="copy-link"]')
    page.keyboard.press("Enter")
    page.wait_for_selector(f'{WIDGET} [data-role="link-note"]:not(:empty)')
    assert page.evaluate("() => navigator.clipboard.readText()") == f"{site.url}{ARTICLE[lang]}#{ID}"
    tab_to("details.gl-python > summary")
    assert widget.locator('code[data-code="python"]').is_hidden()
    page.keyboard.press("Enter")
    assert widget.locator('code[data-code="python"]').is_visible()
    # Material's copy button, beside the code; no snippet is a `pre > code`, which Material would
    # size at load, laying out every widget that holds one (macros.html)
    assert page.locator(".gl-python pre > code").count() == 0
    tab_to("details.gl-python button.md-code__button")
    page.keyboard.press("Enter")
    code = widget.locator('code[data-code="python"]').text_content().rstrip("\n")  # as Material copies it
    for _ in range(50):  # the clipboard is written asynchronously; poll it, no sleep
        if page.evaluate("() => navigator.clipboard.readText()") == code:
            break
    assert page.evaluate("() => navigator.clipboard.readText()") == code
    assert "print(E)" in code


def test_the_snippet_follows_the_controls_live(site, lang):
    page = site.open(ARTICLE[lang])
    widget = page.locator(WIDGET)
    widget.locator('select[name="order"]').select_option("yxy")
    widget.locator('input[type="number"][name="a2"]').fill("0.1")
    settle(page)
    state = {**START, "order": "yxy", "a2": 0.1}
    ns = run_snippet(widget)
    assert np.abs(ns["E"] - oracle(state)["E"]).max() <= 1e-12
    assert ns["a2"] == 0.1
    # The new program is coloured as the first was: its number, its words and its comments are
    # spans of Material's classes, in colours other than the code's own.
    code = widget.locator('code[data-code="python"]')
    assert "0.1" in code.locator("span.mf").all_text_contents()
    assert code.locator("span.kn").first.text_content() == "import"
    assert code.locator("span.c1").first.text_content().startswith("# ")
    colours = code.evaluate("c => [c, c.querySelector('.c1'), c.querySelector('.kn'), c.querySelector('.mf')].map(e => getComputedStyle(e).color)")
    assert len(set(colours)) == 4, colours


def test_without_javascript_the_snippet_is_prerendered_and_copy_link_is_hidden(browser, site, lang):
    static = browser.new_context(java_script_enabled=False)
    try:
        page = static.new_page()
        page.goto(site.url + ARTICLE[lang])
        widget = page.locator(WIDGET)
        assert widget.get_attribute("data-state") == "static"
        assert widget.locator('[data-role="copy-link"]').is_hidden()  # it could do nothing here
        widget.locator("details.gl-python > summary").click()
        assert widget.locator('code[data-code="python"]').is_visible()
        assert widget.locator(".gl-code .md-code__button").is_hidden()  # nor could copying the code
        assert widget.locator('code[data-code="python"] span.kn').first.text_content() == "import"  # coloured at build
        ns = run_snippet(widget)
        assert np.abs(ns["E"] - oracle(START)["E"]).max() <= 1e-12
    finally:
        static.close()


def test_a_link_is_applied_when_the_runtime_runs_before_the_deferred_state_script(page, site, lang):
    # The async runtime may run once the page is parsed but before the deferred state.js, which
    # reads the link (readyState is "interactive" in both cases): it must wait for state.js.
    held = {}
    for name in ("runtime.js", "state.js"):
        page.route(f"**/assets/widgets/{name}", lambda route: held.setdefault(route.request.url.rsplit("/", 1)[1], route))
    page.goto(site.url + link(lang, {f"{ID}.a3": "45"}), wait_until="commit")
    page.wait_for_function("() => document.readyState === 'interactive'")  # parsed; state.js not yet run
    for _ in range(500):
        if len(held) == 2:
            break
        page.wait_for_timeout(20)
    assert set(held) == {"runtime.js", "state.js"}
    held["runtime.js"].continue_()
    page.wait_for_function("() => window.gimbalWorker === null")  # the runtime has run: it took the early worker
    held["state.js"].continue_()
    wait_state(page, "ready")
    assert_shows_oracle(page.locator(WIDGET), {**START, "a3": 45.0})


def test_a_link_of_more_than_200_pairs_is_refused_with_a_message_and_the_widget_keeps_its_state(page, site, lang):
    page.goto(site.url + link(lang, {f"{ID}.a{n}": "10" for n in (1, 2, 3)}) + "&x=1" * 198)  # 201 pairs
    wait_state(page, "ready")
    widget = page.locator(WIDGET)
    settle(page)
    said = messages("frame-explorer", lang)["link-too-many-pairs"].replace("{max}", "200")
    assert "{" not in said and "200" in said
    assert widget.locator('[data-role="message"]').text_content() == said
    assert_shows_oracle(widget, START)
