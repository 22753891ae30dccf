"""The site's trimmed standard library and numpy files follow the widgets: every module they
import must be in the import trace they were cut to, or a reader would meet an ImportError that
no page test happened to trigger."""
import json
import subprocess
import sys

from tests.conftest import ROOT

TRACE = ROOT / "vendor" / "pyodide" / "stdlib-site.json"

# In CPython: the modules that importing every module of the widgets package and calling each
# widget, with its defaults and with each parameter refused, add to those that numpy imports.
IMPORTED_BY_WIDGETS = """
import importlib, json, pkgutil, sys
import numpy
before = set(sys.modules)
import widgets.api
for module in pkgutil.iter_modules(widgets.__path__):
    importlib.import_module(f"widgets.{module.name}")
for name, widget in widgets.api.WIDGETS.items():
    widgets.api.call(name, {})
    for param in widget.PARAMS:
        widgets.api.call(name, {param: "?"})
print(json.dumps(sorted(set(sys.modules) - before)))
"""


def test_every_module_the_widgets_import_is_in_the_trace_the_site_was_trimmed_to():
    run = subprocess.run([sys.executable, "-c", IMPORTED_BY_WIDGETS], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    imported = {m for m in json.loads(run.stdout) if m.split(".")[0] != "widgets"}
    # Modules CPython builds in but Pyodide ships as files are in the trace too, by their name.
    traced = set(json.loads(TRACE.read_text())["modules"])
    missing = sorted(imported - traced)
    assert not missing, (f"the widgets import {missing}, which the site's trimmed Python leaves out: "
                         "run `make build` (scripts/make_boot_assets.mjs traces the imports again)")
    assert {"encodings", "zipfile", "widgets.api", "widgets.url_state"} <= traced  # the trace saw start-up, the loader and the widgets


def test_the_boot_files_are_smaller_than_gzip_9_would_make_them():
    # zopfli (scripts/fetch_pyodide.py) writes gzip that any inflater reads, in fewer bytes than
    # the best level of zlib's own deflate; the two smaller files stand for all five.
    import gzip
    import zlib

    for name in ("pyodide.asm.js.gz", "python_stdlib-site.zip.gz"):
        packed = (ROOT / "vendor" / "pyodide" / name).read_bytes()
        content = zlib.decompress(packed, wbits=31)  # a gzip member, read by zlib, not by zopfli
        assert len(packed) < len(gzip.compress(content, 9)), name
