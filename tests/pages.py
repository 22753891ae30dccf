"""Page-test helpers: a widget's whole rendered state read out of the page, checks that it is
what CPython computes (every message in the page's language), and the controls driven."""
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from hooks.markup import MODULES
from hooks.strings import STRINGS
from tests.site_map import PAGES, WIDGET_PAGES, page_of
from widgets import api

ARTICLE = PAGES["article"]

# An element visible as Playwright's is_visible() judges it (its injected script's computeBox): shown
# by checkVisibility(), visibility `visible`, a box that is not empty. For reads of many elements in one call.
VISIBLE = """const visible = e => { const b = e.getBoundingClientRect();
  return e.checkVisibility() && getComputedStyle(e).visibility === 'visible' && b.width > 0 && b.height > 0; };"""

# Everything the runtime may rewrite (cells, live text, chosen messages, SVG and other
# attributes, each key with every element that shows it), and the sliders' and fields' values.
READ = """root => {
  const group = (attr, read) => {
    const out = {};
    for (const el of root.querySelectorAll(`[${attr}]`)) (out[el.getAttribute(attr)] ||= []).push(read(el));
    return out;
  };
  const attributes = el => Object.fromEntries([...el.attributes].map(a => [a.name, a.value]));
  return {
    matrices: Object.fromEntries([...root.querySelectorAll('[data-matrix]')].map(
      m => [m.dataset.matrix, [...m.querySelectorAll('[data-cell]')].map(c => c.textContent)])),
    text: group('data-text', el => el.textContent),
    say: group('data-say', el => el.textContent),
    svg: group('data-svg', attributes),
    attrs: group('data-attrs', attributes),
    snippets: group('data-snippet', el => el.textContent),
    inputs: Object.fromEntries([...root.querySelectorAll('input[type="number"]')].map(el => [el.name, el.value])),
    ranges: Object.fromEntries([...root.querySelectorAll('input[type="range"]')].map(el => [el.name, el.value])),
  };
}"""

# True once the widget is idle and shows the wanted cells and texts.
SHOWS = """([name, index, want]) => {
  const root = document.querySelectorAll(`[data-widget="${name}"]`)[index];
  if (root.getAttribute('aria-busy') === 'true') return false;
  for (const [m, cells] of Object.entries(want.matrices)) {
    const shown = [...root.querySelectorAll(`[data-matrix="${m}"] [data-cell]`)].map(c => c.textContent);
    if (shown.join('|') !== cells.join('|')) return false;
  }
  for (const [key, value] of Object.entries(want.text)) {
    for (const el of root.querySelectorAll(`[data-text="${key}"]`)) if (el.textContent !== value) return false;
  }
  return true;
}"""


def read(widget) -> dict:
    return widget.evaluate(READ)


def matrices(widget) -> dict:
    return read(widget)["matrices"]


def expected_matrices(params: dict) -> dict:
    """frame-explorer's matrices, as CPython computes them."""
    return api.call("frame-explorer", params)["matrices"]


def settle(page):
    """Wait until no widget has an update in flight."""
    page.wait_for_function(
        "() => [...document.querySelectorAll('[data-widget]')].every(w => w.getAttribute('aria-busy') !== 'true')")


def show_every_block(page):
    """Render the whole article at once, as a reader scrolling through it would see each part:
    off-screen blocks are otherwise skipped (content-visibility), so innerText, layout and a
    full-page screenshot would leave them out."""
    page.add_style_tag(content=".md-content__inner * { content-visibility: visible !important; }")


def rendered_text(page, selector: str) -> str:
    """The text a reader sees in `selector`, every block included."""
    show_every_block(page)
    return page.locator(selector).inner_text()


def geometry(state: dict, key: str) -> dict:
    """Where the first element drawn for `key` lies: its attributes but its name and class."""
    return {a: v for a, v in state["svg"][key][0].items() if a not in ("data-svg", "class")}


def snapshot_judgement(page):
    """What the boot cache keeps of the link's last judgement (does the snapshot pay?): "true",
    "false", or None."""
    return page.evaluate("""async () => {
        const kept = await caches.match(new URL('/assets/pyodide/snapshot-pays', location.href).href);
        return kept ? kept.text() : null;
    }""")


def engine(page):
    """The page's one status of its Python engine (its text, retry button and messages)."""
    return page.locator('[data-role="engine"]')


def engine_said(page) -> tuple:
    """What the engine status says, and the messages it says it with."""
    box = engine(page)
    return box.locator('[data-role="status"]').text_content(), box.evaluate("e => JSON.parse(e.dataset.messages)")


def messages(name: str, lang: str) -> dict:
    return {**STRINGS[lang], **MODULES[name].STRINGS[lang]}


def without(state: dict, own) -> dict:
    """A widget's state or data with the keys `own` left out of each kind."""
    return {kind: {k: v for k, v in values.items() if k not in own} if isinstance(values, dict) else values
            for kind, values in state.items()}


def assert_shows(state: dict, name: str, params: dict, lang: str, label: str = "", own=()):
    """Every displayed number, text, message and attribute is CPython's for `params`, but the
    keys `own`: those the platform's maths library decides in the last bit (checked apart)."""
    data, state = without(api.call(name, params), own), without(state, own)
    t = messages(name, lang)
    assert "error" not in data, data
    assert state["matrices"] == data.get("matrices", {}), label
    for kind in ("text", "say", "svg", "attrs"):
        assert set(state[kind]) == set(data.get(kind, {})), (label, kind)
    for key, shown in state["text"].items():
        assert shown == [data["text"][key]] * len(shown), (label, key)
    for key, shown in state["say"].items():
        assert shown == [t[data["say"][key]]] * len(shown), (label, key)
    assert set(state["snippets"]) == set(data.get("snippets", {})), label
    for key, shown in state["snippets"].items():
        assert shown == [data["snippets"][key][lang]], (label, key)
    for kind in ("svg", "attrs"):
        for key, elements in state[kind].items():
            for attrs in elements:
                assert {a: attrs.get(a) for a in data[kind][key]} == data[kind][key], (label, kind, key)


def assert_matches(widget, name: str, params: dict, label: str = "", own=()) -> dict:
    """What the widget shows now is CPython's for `params`, in the page's language; returns it."""
    state = read(widget)
    assert_shows(state, name, params, widget.evaluate("w => document.documentElement.lang"), label, own)
    return state


def wait_and_check(page, widget, name: str, params: dict, lang: str, label: str, index: int = 0) -> dict:
    """Wait (never sleep) until the widget shows CPython's cells and texts, then check everything."""
    data = api.call(name, params)
    want = {"matrices": data.get("matrices", {}), "text": data.get("text", {})}
    try:
        page.wait_for_function(SHOWS, arg=[name, index, want], timeout=15_000)
    except PlaywrightTimeout:
        pass  # the full comparison below says what differs
    state = read(widget)
    assert_shows(state, name, params, lang, label)
    return state


def prerendered(browser, url: str, name: str) -> dict:
    """The widget's state as built, read from `url` in a context without JavaScript."""
    static = browser.new_context(java_script_enabled=False)
    try:
        page = static.new_page()
        page.goto(url)
        widget = page.locator(f'[data-widget="{name}"]').first
        assert widget.get_attribute("data-state") == "static"
        return read(widget)
    finally:
        static.close()


def open_live(browser, site, lang: str, name: str, params: dict, own=()):
    """Open the widget's page in `lang` and check the widget's first live state: CPython's for
    `params`, and the same as the prerendered one (but the keys `own`, see assert_shows).
    Returns (page, widget, that state)."""
    before = prerendered(browser, site.url + page_of(name, lang), name)
    page = site.open(page_of(name, lang))
    widget = page.locator(f'[data-widget="{name}"]').first
    live = assert_matches(widget, name, params, "live start", own)
    assert without(live, own) == without(before, own), "prerendered state differs from the live one"
    return page, widget, live


# The parameters a widget's controls hold now: what the runtime sends to Python.
PARAMS = """root => {
  const params = {};
  for (const s of root.querySelectorAll('select[name]')) params[s.name] = s.value;
  for (const r of root.querySelectorAll('input[type="range"]')) {
    const number = root.querySelector(`input[type="number"][name="${r.name}"]`);
    params[r.name] = Number((number || r).value);
  }
  for (const n of root.querySelectorAll('input[type="number"]')) if (!(n.name in params)) params[n.name] = Number(n.value);
  if (root.querySelector('[data-role="orbit"]')) {
    params.az = Number(root.dataset.az);
    params.el = Number(root.dataset.el);
  }
  if (root.dataset.animate) params[root.dataset.animate] = 1;
  return params;
}"""


def params_of(widget) -> dict:
    return widget.evaluate(PARAMS)


def fill(page, widget, name: str, value: str):
    widget.locator(f'input[type="number"][name="{name}"]').fill(value)
    settle(page)


def press(page, widget, name: str, key: str, times: int = 1):
    slider = widget.locator(f'input[type="range"][name="{name}"]')
    for _ in range(times):
        slider.press(key)
    settle(page)


def nudge(page, widget, deltas: str):
    widget.locator(f"button[data-nudge='{deltas}']").click()
    settle(page)


def each_widget_page(site, lang: str):
    """Open each page that has widgets in turn, the article first; yields each one's name once
    its widgets are live, so that a check of every widget covers those of the companion pages."""
    for where in WIDGET_PAGES:
        page = site.open(PAGES[where][lang])
        yield where
        # Leaving while a font the check made visible still loads would abort it (a failed request).
        page.evaluate("() => document.fonts.ready.then(() => true)")
