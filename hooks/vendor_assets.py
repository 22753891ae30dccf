"""Copy the vendored runtime into the built site: Pyodide + numpy, Temml's CSS and the math fonts,
the widgets package as a zip, zstd's decoder, and the licences that travel with them.

A missing file or a numpy wheel whose sha256 differs from Pyodide's lockfile fails the build.
The worker boots from the accelerators (docs/assets/widgets/boot.js), each compressed with zstd
at setup; boot.json holds the sha256 of each one's bytes after decompression, and of the decoder,
which the worker checks.
The site serves the trimmed wheel that scripts/make_boot_assets.mjs derives from the checked
one, under the lockfile it writes beside it (site-lock.json), which names it with its sha256
for Pyodide to check in the browser; the build checks that sha256 too.
"""
import hashlib
import json
import shutil
import zipfile
from pathlib import Path

import zstandard
from mkdocs.exceptions import PluginError

from hooks import math_font

ROOT = Path(__file__).resolve().parent.parent
PYODIDE = ROOT / "vendor" / "pyodide"
TEMML = ROOT / "node_modules" / "temml"
CORE = ("pyodide.js", "pyodide.asm.js", "pyodide.asm.wasm", "python_stdlib.zip")
# Made by scripts/make_boot_assets.mjs; the worker uses each only if its hash is in boot.json,
# and otherwise the upstream file (CORE) or, for the last two, none.
ACCELERATORS = ("pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "snapshot.bin.zst",
                "numpy-files.zst")
DECODER = "zstd-decoder.wasm"  # zstddec's build of zstd's decoder (scripts/fetch_pyodide.py)
WHEELS = ("numpy",)
# Fixed timestamp so the zip's bytes depend only on the sources.
ZIP_DATE = (2024, 1, 1, 0, 0, 0)
_site_root = None


def require(path: Path) -> Path:
    if not path.is_file():
        raise PluginError(f"vendored file missing: {path} (run `make build`, which fetches it)")
    return path


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def inflated_sha256(path: Path) -> str:
    """The sha256 of a .zst file's content: what the worker uses, and checks."""
    return hashlib.sha256(zstandard.ZstdDecompressor().decompress(path.read_bytes())).hexdigest()


def checked(wheel: Path, want: str, lockfile: str) -> Path:
    got = sha256(require(wheel))
    if got != want:
        raise PluginError(f"{wheel.name}: sha256 {got} does not match {lockfile}'s {want}")
    return wheel


def site_lockfile(dest: Path) -> dict:
    """Check each upstream wheel against Pyodide's lockfile and its trimmed version against
    site-lock.json, copy the trimmed ones to `dest`, and return site-lock.json."""
    lock = json.loads(require(PYODIDE / "pyodide-lock.json").read_text(encoding="utf-8"))
    site = json.loads(require(PYODIDE / "site-lock.json").read_text(encoding="utf-8"))
    for pkg in WHEELS:
        checked(PYODIDE / lock["packages"][pkg]["file_name"], lock["packages"][pkg]["sha256"], "pyodide-lock.json")
        entry = site["packages"][pkg]
        shutil.copy2(checked(PYODIDE / entry["file_name"], entry["sha256"], "site-lock.json"), dest)
    return site


def write_widgets_zip(dest: Path):
    """widgets/*.py as the archive the worker unpacks and imports."""
    with zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as z:
        for src in sorted((ROOT / "widgets").glob("*.py")):
            info = zipfile.ZipInfo(f"widgets/{src.name}", ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, src.read_bytes())


def write_math_assets(math: Path):
    """Temml's stylesheet and its one font (script capitals), the subset math font, the readouts'
    font, the caption italic, and their licences."""
    math.mkdir(parents=True, exist_ok=True)
    shutil.copy2(require(TEMML / "dist" / "Temml-Local.css"), math / "temml.css")
    shutil.copy2(require(TEMML / "dist" / "Temml.woff2"), math / "Temml.woff2")
    shutil.copy2(require(TEMML / "LICENSE"), math / "temml-LICENSE.txt")
    math_font.write_math_font(require(math_font.MATH_FONT), math / "stix-two-math.woff2")
    math_font.write_readout_font(require(math_font.MATH_FONT), math / "stix-two-readout.woff2")
    for name, source in math_font.TEXT_ITALIC.items():
        shutil.copy2(require(source), math / name)
    for family in ("stix-two-math", "stix-two-text"):
        shutil.copy2(require(math_font.FONTSOURCE / family / "LICENSE"), math / f"{family}-LICENSE.txt")


def on_config(config):
    global _site_root
    # mkdocs-static-i18n rebuilds each further language into a subfolder: vendor once, at the root.
    if _site_root is None or not Path(config.site_dir).is_relative_to(_site_root):
        _site_root = Path(config.site_dir)


def on_post_build(config):
    if Path(config.site_dir) != _site_root:
        return
    assets = _site_root / "assets"
    pyodide = assets / "pyodide"
    pyodide.mkdir(parents=True, exist_ok=True)
    for name in CORE + ACCELERATORS + (DECODER,):
        shutil.copy2(require(PYODIDE / name), pyodide / name)
    (pyodide / "pyodide-lock.json").write_text(json.dumps(site_lockfile(pyodide)), encoding="utf-8")
    digests = {name: inflated_sha256(pyodide / name) for name in ACCELERATORS}
    digests[DECODER] = sha256(pyodide / DECODER)
    (pyodide / "boot.json").write_text(json.dumps(digests), encoding="utf-8")
    shutil.copy2(ROOT / "licenses" / "pyodide-MPL-2.0.txt", pyodide / "LICENSE.txt")
    shutil.copy2(require(ROOT / "node_modules" / "zstddec" / "LICENSE"), pyodide / "zstd-decoder-LICENSE.txt")
    write_math_assets(assets / "math")
    write_widgets_zip(assets / "widgets" / "widgets.zip")
