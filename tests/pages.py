"""Reading a widget's rendered state out of the page, and what CPython says it should be."""
from widgets import api

ARTICLE = {"zh": "/article/", "en": "/en/article/"}

READ_MATRICES = """root => Object.fromEntries([...root.querySelectorAll('[data-matrix]')].map(
    m => [m.dataset.matrix, [...m.querySelectorAll('[data-cell]')].map(c => c.textContent)]))"""
READ_SVG = """root => Object.fromEntries([...root.querySelectorAll('[data-svg]')].map(
    el => [el.dataset.svg, Object.fromEntries([...el.attributes].map(a => [a.name, a.value]))]))"""
READ_TEXT = """root => [...root.querySelectorAll('[data-text]')].map(el => [el.dataset.text, el.textContent])"""


def matrices(widget) -> dict:
    return widget.evaluate(READ_MATRICES)


def snapshot(widget) -> dict:
    """Everything the runtime may rewrite: cells, live text and SVG attributes."""
    return {"matrices": matrices(widget), "svg": widget.evaluate(READ_SVG), "text": widget.evaluate(READ_TEXT)}


def expected_matrices(params: dict) -> dict:
    return api.call("frame-explorer", params)["matrices"]


def settle(page):
    """Wait until no widget has an update in flight."""
    page.wait_for_function(
        "() => [...document.querySelectorAll('[data-widget]')].every(w => w.getAttribute('aria-busy') !== 'true')")


def rendered_text(page, selector: str) -> str:
    """The text a reader sees in `selector` once every block has been scrolled past: the
    article skips rendering off-screen blocks (content-visibility), and innerText only holds
    rendered text."""
    page.add_style_tag(content=".md-content__inner > * { content-visibility: visible !important; }")
    return page.locator(selector).inner_text()
