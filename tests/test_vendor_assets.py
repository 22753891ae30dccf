"""hooks/vendor_assets after a build into a temporary site: every vendored file arrives unchanged,
once, at the site's root, and the files the worker checks say what it will find."""
import hashlib
import json
import zipfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from hooks import vendor_assets
from tests.conftest import ROOT, unzstd

PYODIDE = ROOT / "vendor" / "pyodide"
TEMML = ROOT / "node_modules" / "temml"
FONTSOURCE = ROOT / "node_modules" / "@fontsource"
# The files the worker may load (docs/assets/widgets/boot.js), by the names it asks for.
CORE = ["pyodide.js", "pyodide.asm.js", "pyodide.asm.wasm", "python_stdlib.zip"]
COMPRESSED = ["pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "snapshot.bin.zst",
              "numpy-files.zst"]
DECODER = "zstd-decoder.wasm"


@pytest.fixture
def build(tmp_path, monkeypatch):
    """Run the hook as mkdocs-static-i18n does: the root build, then each language in a subfolder."""
    monkeypatch.setattr(vendor_assets, "_site_root", None)

    def run(*site_dirs: Path):
        for site_dir in site_dirs:
            (site_dir / "assets" / "widgets").mkdir(parents=True)  # mkdocs has copied docs/assets/widgets/
            config = SimpleNamespace(site_dir=str(site_dir))
            vendor_assets.on_config(config)
            vendor_assets.on_post_build(config)

    return run


def files_under(folder: Path) -> dict:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def test_the_runtime_the_math_assets_and_licences_are_copied_into_the_sites_root(tmp_path, build):
    site = tmp_path / "site"
    build(site, site / "en")
    pyodide = site / "assets" / "pyodide"
    for name in CORE + COMPRESSED + [DECODER]:
        assert (pyodide / name).read_bytes() == (PYODIDE / name).read_bytes(), name
    assert (pyodide / "LICENSE.txt").read_bytes() == (ROOT / "licenses" / "pyodide-MPL-2.0.txt").read_bytes()
    zstddec = ROOT / "node_modules" / "zstddec" / "LICENSE"
    assert (pyodide / "zstd-decoder-LICENSE.txt").read_bytes() == zstddec.read_bytes()
    assert b"Zstandard" in zstddec.read_bytes()  # zstd's own BSD licence travels with zstddec's
    math = site / "assets" / "math"
    for name, source in {"temml.css": TEMML / "dist" / "Temml-Local.css", "Temml.woff2": TEMML / "dist" / "Temml.woff2",
                         "temml-LICENSE.txt": TEMML / "LICENSE",
                         "stix-two-text-latin-italic.woff2": FONTSOURCE / "stix-two-text/files/stix-two-text-latin-400-italic.woff2",
                         "stix-two-text-greek-italic.woff2": FONTSOURCE / "stix-two-text/files/stix-two-text-greek-400-italic.woff2",
                         "stix-two-math-LICENSE.txt": FONTSOURCE / "stix-two-math" / "LICENSE",
                         "stix-two-text-LICENSE.txt": FONTSOURCE / "stix-two-text" / "LICENSE"}.items():
        assert (math / name).read_bytes() == source.read_bytes(), name
    # The math font is cut down (tests/test_math_font.py checks what it keeps), never shipped whole.
    whole = FONTSOURCE / "stix-two-math/files/stix-two-math-latin-400-normal.woff2"
    assert 0 < (math / "stix-two-math.woff2").stat().st_size < whole.stat().st_size / 2
    # The language builds (here /en/) load the root's copy: none of their own.
    assert not (site / "en" / "assets" / "pyodide").exists() and not (site / "en" / "assets" / "math").exists()


def test_the_site_lockfile_and_boot_json_name_what_the_worker_will_find(tmp_path, build):
    site = tmp_path / "site"
    build(site)
    pyodide = site / "assets" / "pyodide"
    lock = json.loads((pyodide / "pyodide-lock.json").read_text(encoding="utf-8"))
    assert lock == json.loads((PYODIDE / "site-lock.json").read_text(encoding="utf-8"))
    wheel = pyodide / lock["packages"]["numpy"]["file_name"]
    assert hashlib.sha256(wheel.read_bytes()).hexdigest() == lock["packages"]["numpy"]["sha256"]
    # What the worker checks is each accelerator after it has inflated it, not the .zst bytes,
    # and the decoder as it is served.
    boot = json.loads((pyodide / "boot.json").read_text(encoding="utf-8"))
    assert boot == {**{name: hashlib.sha256(unzstd((PYODIDE / name).read_bytes())).hexdigest() for name in COMPRESSED},
                    DECODER: hashlib.sha256((PYODIDE / DECODER).read_bytes()).hexdigest()}


def test_the_widgets_zip_holds_each_module_unchanged_with_a_fixed_date(tmp_path, build):
    site = tmp_path / "site"
    build(site)
    with zipfile.ZipFile(site / "assets" / "widgets" / "widgets.zip") as z:
        infos = z.infolist()
        assert [i.filename for i in infos] == sorted(f"widgets/{p.name}" for p in (ROOT / "widgets").glob("*.py"))
        for info in infos:
            assert z.read(info) == (ROOT / info.filename).read_bytes(), info.filename
            assert info.date_time == (2024, 1, 1, 0, 0, 0) and info.compress_type == zipfile.ZIP_DEFLATED


def test_a_new_build_elsewhere_vendors_again_there(tmp_path, build):
    # `mkdocs serve` builds into a fresh temporary folder each time: that one is the new root.
    first, second = tmp_path / "one", tmp_path / "two"
    build(first, second, second / "en")
    assert (second / "assets" / "pyodide" / "boot.json").is_file()
    assert not (second / "en" / "assets" / "pyodide").exists()


def test_a_build_over_the_last_one_replaces_its_files(tmp_path, build):
    # `mkdocs build --dirty` keeps the last build's files: the hook writes over them.
    site = tmp_path / "site"
    build(site)
    (site / "assets" / "pyodide" / "boot.json").write_text("{}", encoding="utf-8")
    vendor_assets.on_post_build(SimpleNamespace(site_dir=str(site)))
    assert set(json.loads((site / "assets" / "pyodide" / "boot.json").read_text(encoding="utf-8"))) == {*COMPRESSED, DECODER}
