"""hooks/subresource_integrity on a small built site: which tags get an integrity attribute, and
that it is the sha384 of the very file the tag loads."""
import base64
import hashlib
import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

from hooks import subresource_integrity
from tests.conftest import ROOT


def sha384(data: bytes) -> str:
    return "sha384-" + base64.b64encode(hashlib.sha384(data).digest()).decode()


def small_site(root: Path) -> Path:
    """A site with a script and a stylesheet at its root, and a file beside it that is outside it."""
    site = root / "site"
    (site / "en" / "article").mkdir(parents=True)
    (site / "assets").mkdir()
    (site / "assets" / "app.js").write_bytes(b"console.log('app');\n")
    (site / "assets" / "style.css").write_bytes(b"body { margin: 0 }\n")
    (root / "outside.js").write_bytes(b"alert(1)\n")
    return site


def test_each_script_and_stylesheet_of_the_site_gets_the_sha384_of_its_file(tmp_path):
    site = small_site(tmp_path)
    page = site / "en" / "article" / "index.html"
    js, css = sha384(b"console.log('app');\n"), sha384(b"body { margin: 0 }\n")
    html = ('<script src="../../assets/app.js?v=2" defer></script>'
            '<link rel="stylesheet" href="../../assets/style.css">'
            '<link class="x" rel="stylesheet" href="../../assets/style.css" media="print">')
    assert subresource_integrity.add_integrity(html, page, site) == (
        f'<script src="../../assets/app.js?v=2" integrity="{js}" defer></script>'
        f'<link rel="stylesheet" href="../../assets/style.css" integrity="{css}">'
        f'<link class="x" rel="stylesheet" href="../../assets/style.css" integrity="{css}" media="print">')


def test_tags_that_load_nothing_of_the_site_or_are_already_pinned_are_left_alone(tmp_path):
    site = small_site(tmp_path)
    page = site / "index.html"
    untouched = [
        '<link rel="icon" href="assets/app.js">',  # not a stylesheet: a browser ignores integrity there
        '<script src="assets/app.js" integrity="sha384-given"></script>',
        '<script src="assets/missing.js"></script>',
        '<script src="../outside.js"></script>',  # a file, but not one of the site's
        '<script src="https://example.org/app.js"></script>',
        '<script>inline()</script>',
    ]
    for tag in untouched:
        assert subresource_integrity.add_integrity(tag, page, site) == tag


def test_after_the_build_every_page_of_the_site_is_rewritten(tmp_path):
    site = small_site(tmp_path)
    pages = {site / "index.html": "assets/app.js", site / "en" / "article" / "index.html": "../../assets/app.js"}
    for page, url in pages.items():
        page.write_text(f'<p>第一页</p><script src="{url}"></script>', encoding="utf-8")
    subresource_integrity.on_post_build(SimpleNamespace(site_dir=str(site)))
    pinned = sha384(b"console.log('app');\n")
    for page, url in pages.items():
        assert page.read_text(encoding="utf-8") == f'<p>第一页</p><script src="{url}" integrity="{pinned}"></script>'


# What a build does on a machine whose locale is ASCII: the pages are UTF-8 whatever the locale says.
REWRITE_IN_ASCII_LOCALE = """
import sys
from types import SimpleNamespace
from hooks import subresource_integrity
subresource_integrity.on_post_build(SimpleNamespace(site_dir=sys.argv[1]))
"""


def test_pages_are_read_and_written_as_utf_8_under_an_ascii_locale_too(tmp_path):
    site = small_site(tmp_path)
    page = site / "index.html"
    page.write_bytes('<p>万向锁</p><script src="assets/app.js"></script>'.encode("utf-8"))
    subresource_integrity.on_post_build(SimpleNamespace(site_dir=str(site)))
    pinned = page.read_bytes()
    page.write_bytes('<p>万向锁</p><script src="assets/app.js"></script>'.encode("utf-8"))
    env = {**os.environ, "LC_ALL": "C", "PYTHONCOERCECLOCALE": "0", "PYTHONUTF8": "0"}
    run = subprocess.run([sys.executable, "-c", REWRITE_IN_ASCII_LOCALE, str(site)], cwd=ROOT, env=env,
                         capture_output=True, text=True, encoding="utf-8")
    assert run.returncode == 0, run.stderr
    assert page.read_bytes() == pinned and "万向锁".encode("utf-8") in pinned
