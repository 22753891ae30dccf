"""The site's trimmed standard library and numpy files follow the widgets: every module they
import must be in the import trace they were cut to, or a reader would meet an ImportError that
no page test happened to trigger."""
import json
import subprocess
import sys

from tests.conftest import ROOT, unzstd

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
    # zstd (scripts/fetch_pyodide.py) in fewer bytes than the best level of zlib's deflate; the
    # two smaller files stand for all five.
    import gzip

    for name in ("pyodide.asm.js.zst", "python_stdlib-site.zip.zst"):
        packed = (ROOT / "vendor" / "pyodide" / name).read_bytes()
        assert len(packed) < 0.9 * len(gzip.compress(unzstd(packed), 9)), name


def test_no_boot_file_asks_the_readers_decoder_for_more_than_an_8_mib_window():
    # The worker's zstd decoder holds a frame's whole window in its memory (a phone's too).
    import zstandard

    for name in ("pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "numpy-files.zst",
                 "snapshot.bin.zst"):
        frame = zstandard.get_frame_parameters((ROOT / "vendor" / "pyodide" / name).read_bytes())
        assert frame.window_size <= 8 << 20, name
