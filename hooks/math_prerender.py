"""Typeset every arithmatex formula at build time as MathML, with Temml from npm (run in Node).

Each formula is written once, as MathML, which the browser lays out in the STIX Two Math font
(served with the site, hooks/vendor_assets.py): no script, so the math reads the same with
JavaScript off.
"""
import json
import re
import subprocess
from html import unescape
from pathlib import Path

from mkdocs.exceptions import PluginError

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "math_render.mjs"
# pymdownx.arithmatex in generic mode wraps inline math in \( \) and display math in \[ \].
MATH = re.compile(r'<(span|div) class="arithmatex">\\([(\[])(.*?)\\[)\]]</\1>', re.S)


def on_page_content(html, page, config, files):
    found = list(MATH.finditer(html))
    if not found:
        return html
    jobs = [{"tex": unescape(m.group(3)), "display": m.group(2) == "["} for m in found]
    run = subprocess.run(["node", str(SCRIPT)], input=json.dumps(jobs), capture_output=True,
                         text=True, encoding="utf-8", cwd=SCRIPT.parent.parent)
    if run.returncode:
        raise PluginError(f"{page.file.src_uri}: {run.stderr.strip()}")
    rendered = iter(json.loads(run.stdout))
    return MATH.sub(lambda m: wrap(m.group(1), next(rendered)), html)


def wrap(tag: str, html: str) -> str:
    # A wide display formula scrolls sideways: focusable, so the keyboard can scroll it too
    # (scroll-stops.js keeps the stop only on those that do scroll).
    focus = ' tabindex="0"' if tag == "div" else ""
    return f'<{tag} class="arithmatex"{focus}>{html}</{tag}>'

