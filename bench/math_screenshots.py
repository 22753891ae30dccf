"""The same formulas from two builds of the site, side by side, in Chromium, Firefox ESR and
WebKitGTK, in both languages, at 1280 and 375 px wide: how a change of math output looks
(issue #28: KaTeX's HTML before, Temml's MathML after).

Usage: .venv/bin/python bench/math_screenshots.py BEFORE_SITE AFTER_SITE OUT_DIR
where each site is a `mkdocs build` (e.g. of an older commit, in a git worktree). Writes one
PNG per engine, language and width into OUT_DIR (before on the left, after on the right) and
prints their paths. bench/math-output/ holds the ones that weighed the change (KaTeX 0.16.47 at
367990d against Temml 0.14.0); WebKitGTK's MiniBrowser keeps its window at least 447 px wide, so
its "375" shots are of its narrowest window.
"""
import base64
import functools
import http.server
import os
import sys
import threading
from pathlib import Path

from playwright.sync_api import sync_playwright

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from tests.conftest import CHROMIUM_FLAGS  # noqa: E402
from tests.engines import launch  # noqa: E402

ARTICLE = {"zh": "/article/", "en": "/en/article/"}
WIDTHS = (1280, 375)
# Display formulas of the article by index (rotation matrices, products, a lock, a two-line
# derivation), the first paragraph with inline math, and a widget caption.
PICKS = """() => {
  const style = document.createElement('style');
  style.textContent = '*{content-visibility:visible!important} [data-role="engine"],.md-top{display:none!important} .md-header{position:static!important}';
  document.head.append(style);
  const display = [...document.querySelectorAll('div.arithmatex')];
  const picked = [0, 4, 6, 8, 10, 16].map(i => display[i]);
  picked.push(document.querySelector('.md-content p:has(span.arithmatex)'));
  picked.push(document.querySelector('.gl-widget figcaption:has(.gl-math)'));
  picked.forEach((e, i) => e.setAttribute('data-shot', i));
  return document.fonts.ready.then(() => picked.length);
}"""


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def serve(folder: str) -> str:
    handler = functools.partial(Quiet, directory=folder)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return f"http://127.0.0.1:{server.server_port}"


class Chromium:
    """Playwright's Chromium with the calls of tests/engines.py that this script uses."""

    def __init__(self, playwright):
        self.browser = playwright.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_FLAGS)
        self.page = self.browser.new_page()

    def resize(self, width, height):
        self.page.set_viewport_size({"width": width, "height": height})

    def goto(self, url):
        self.page.goto(url)

    def call(self, source):
        return self.page.evaluate(source)

    def screenshot(self, css):
        return self.page.locator(css).screenshot()

    def close(self):
        self.browser.close()


def shots(engine, origin: str, lang: str, width: int) -> list[bytes]:
    engine.resize(width, 900)
    engine.goto(origin + ARTICLE[lang])
    count = engine.call(PICKS)
    return [engine.screenshot(f'[data-shot="{i}"]') for i in range(count)]


def side_by_side(page, rows: list[tuple[bytes, bytes]], title: str, out: Path):
    """One PNG: a row per formula, before | after, drawn by Chromium."""
    img = lambda png: f'<img src="data:image/png;base64,{base64.b64encode(png).decode()}">'
    cells = "".join(f"<tr><td>{img(a)}</td><td>{img(b)}</td></tr>" for a, b in rows)
    page.set_content(f"""<style>body{{margin:8px;font:14px sans-serif;background:#fff}}
      td{{vertical-align:top;padding:6px 12px;border-bottom:1px solid #ddd}}</style>
      <p>{title}: KaTeX HTML (left), Temml MathML in STIX Two Math (right)</p><table>{cells}</table>""")
    page.screenshot(path=str(out), full_page=True)


def main(before: str, after: str, out: str):
    # WebKitGTK under Xvfb without a GPU draws element screenshots black unless it composites in software.
    os.environ.update(WEBKIT_DISABLE_COMPOSITING_MODE="1", WEBKIT_DISABLE_DMABUF_RENDERER="1")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    origins = serve(before), serve(after)
    with sync_playwright() as p:
        chromium = Chromium(p)
        sheet = chromium.browser.new_page()
        for name in ("chromium", "firefox", "webkit"):
            engine = chromium if name == "chromium" else launch(name)
            try:
                for lang in ARTICLE:
                    for width in WIDTHS:
                        rows = list(zip(*(shots(engine, origin, lang, width) for origin in origins)))
                        path = out / f"{name}-{lang}-{width}.png"
                        side_by_side(sheet, rows, f"{name}, {lang}, {width} px", path)
                        print(path)
            finally:
                if engine is not chromium:
                    engine.close()
        chromium.close()


if __name__ == "__main__":
    main(*sys.argv[1:4])
