// What makes the browser's Python boot fast, made once at setup, in Node, by the same Pyodide:
// Each file the browser fetches is compressed, so that a host that compresses nothing costs no
// more bytes: this script writes it gzipped (name.gz; Node 20 has no zstd), and
// scripts/fetch_pyodide.py recompresses it as zstd (name.zst), which the worker inflates with
// zstd's own decoder in WebAssembly. As served:
// - python_stdlib-site.zip.zst: the standard library trimmed to the modules that Pyodide's start-up,
//   its package loader, numpy and every widget import (traced below), as bytecode (Pyodide
//   ships sources, compiled at each import); the zip stores them, zstd compresses;
// - snapshot.bin.zst: a memory snapshot of Python initialised on that standard library, with numpy
//   and every widget imported and each widget called once, and the list of numpy's extension
//   modules (dynamic libraries) loaded when it was taken, which the worker instantiates again at
//   the same addresses after the restore (docs/assets/widgets/boot.js, restoreLibraries);
// - numpy-*-0site-*.whl: the upstream wheel without what the site never loads (extension
//   modules that neither numpy nor the widgets import, type stubs, C headers, tests), since
//   Pyodide unpacks and instantiates every file of a wheel;
// - site-lock.json: the site's lockfile, naming that wheel with its sha256 for Pyodide's
//   integrity check (hooks/vendor_assets.py serves it once the upstream wheel checks out);
// - numpy-files.zst: numpy as imported: that wheel's compiled modules, and the numpy modules the
//   trace saw imported as bytecode (the wheel ships only sources, and compiling them was most
//   of `import numpy` in the browser), which the worker writes straight into Python's file
//   system: unpacking the wheel in Python took longer than anything else after the restore.
//   The wheel is then not downloaded at all;
// - pyodide.asm.wasm.zst and pyodide.asm.js.zst: Pyodide's core and glue, compressed;
// - stdlib-site.json (not served): every module the trace saw imported, for the test that
//   fails when a widget imports one the trimmed standard library leaves out.
// Python runs as `python -OO` (no docstrings, no asserts) in the snapshot and in every boot of
// the worker (PYTHON_ENV, the same in boot.js): numpy's bytecode is compiled so, and numpy then
// skips the docstrings its bytecode no longer holds. The widgets read no docstring and assert
// nothing.
// Usage: node scripts/make_boot_assets.mjs <vendor/pyodide dir>
import { loadPyodide } from "pyodide";
import { createHash } from "crypto";
import { gzipSync } from "zlib";
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "fs";
import { tmpdir } from "os";
import { join, resolve } from "path";

const dir = resolve(process.argv[2]);
const indexURL = `${dir}/`;
const widgetsDir = resolve(import.meta.dirname, "..", "widgets");
const quiet = { messageCallback: () => {}, errorCallback: (m) => { throw new Error(m); } };
const PYTHON_ENV = { HOME: "/home/pyodide", PYTHONOPTIMIZE: "2" };
const SITE_PACKAGES = "/lib/python3.12/site-packages";
const widgetSources = readdirSync(widgetsDir).filter((n) => n.endsWith(".py")).sort();
// The digest of the widgets' sources the snapshot imports: each file's name, a NUL, its bytes, a
// NUL, in name order. The worker digests the widgets it unpacked so, and uses the snapshot only
// if the two agree (boot.js, sameWidgets).
const digest = createHash("sha256");
for (const name of widgetSources) digest.update(`${name}\0`).update(readFileSync(`${widgetsDir}/${name}`)).update("\0");
const widgetsDigest = digest.digest("hex");
const modules = (py) => new Set(py.pyimport("sys").modules.keys().toJs());

// Which standard-library modules do Pyodide's start-up and loader, numpy and the widgets import?
const probe = await loadPyodide({ indexURL, env: PYTHON_ENV });
await probe.loadPackage("numpy", quiet);
probe.pyimport("numpy");

// The widgets arrive as the worker gets them, a zip that Pyodide unpacks (in Python).
probe.FS.mkdirTree("/tmp/probe/widgets");
for (const name of widgetSources) {
  probe.FS.writeFile(`/tmp/probe/widgets/${name}`, readFileSync(`${widgetsDir}/${name}`));
}
probe.runPython(`
import os, zipfile
with zipfile.ZipFile("/tmp/widgets.zip", "w") as z:
    for name in os.listdir("/tmp/probe/widgets"):
        z.write(f"/tmp/probe/widgets/{name}", f"widgets/{name}")
`);
const widgetsZip = probe.FS.readFile("/tmp/widgets.zip");
// Every module of the package, every widget's first call, and each of its parameters refused, as
// a reader's bad input is; the widgets unpacked where the worker unpacks them (the home folder).
function importWidgets(py) {
  py.unpackArchive(widgetsZip, "zip");
  py.runPython(`
import importlib, pkgutil
import widgets.api
for module in pkgutil.iter_modules(widgets.__path__):  # the worker imports more than api
    importlib.import_module(f"widgets.{module.name}")
for name, widget in widgets.api.WIDGETS.items():
    widgets.api.call(name, {})
    for param in widget.PARAMS:
        widgets.api.call(name, {param: "?"})
`);
  try {
    py.runPython("1 / 0"); // a Python error that reaches JavaScript is formatted by the traceback module
  } catch {
    // expected
  }
}
importWidgets(probe);
// The trace: every module start-up, the package loader, numpy and the widgets imported.
const stdlibModules = modules(probe);
const lock = JSON.parse(readFileSync(`${dir}/pyodide-lock.json`, "utf8"));
const upstream = lock.packages.numpy.file_name;
const site = upstream.replace(/^(numpy-[^-]+)-/, "$1-0site-"); // a wheel build tag: same version
probe.FS.writeFile(`/tmp/${upstream}`, readFileSync(`${dir}/${upstream}`));
// Which of numpy's extension modules did numpy and the widgets load?
const extensions = probe.runPython(`
import base64, hashlib, io, os, sys, sysconfig, zipfile
site = sysconfig.get_paths()["purelib"]
loaded = {os.path.relpath(m.__file__, site) for m in list(sys.modules.values())
          if (getattr(m, "__file__", None) or "").endswith(".so")}
NOT_RUN = (".pyi", ".h", ".c", ".a", ".pxd", ".pyx", ".ini", ".pc", ".template", ".cfg")

def kept(name):
    if ".dist-info/" in name:
        return not name.endswith("RECORD")
    return not ("/tests/" in name or name.endswith(NOT_RUN) or (name.endswith(".so") and name not in loaded))

out, record = io.BytesIO(), []
with zipfile.ZipFile("/tmp/${upstream}") as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
    for info in src.infolist():
        if kept(info.filename):
            data = src.read(info)
            dst.writestr(info, data)
            digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
            record.append(f"{info.filename},sha256={digest},{len(data)}")
    dist_info = next(n for n in src.namelist() if n.endswith(".dist-info/RECORD"))
    record.append(f"{dist_info},,")
    dst.writestr(zipfile.ZipInfo(dist_info, (2024, 1, 1, 0, 0, 0)), "\\n".join(record) + "\\n")
open("/tmp/site.whl", "wb").write(out.getvalue())
sorted(loaded)
`).toJs();
const siteWheel = probe.FS.readFile("/tmp/site.whl");
writeFileSync(`${dir}/${site}`, siteWheel);
const sha256 = createHash("sha256").update(siteWheel).digest("hex");
const siteLock = { info: lock.info, packages: { numpy: { ...lock.packages.numpy, file_name: site, sha256 } } };
writeFileSync(`${dir}/site-lock.json`, JSON.stringify(siteLock));

// numpy as the trace saw it imported: the trimmed wheel's metadata and compiled modules, and each
// numpy module that was imported as unchecked-hash bytecode in its source's place (Python loads
// such a sourceless .pyc as the module; compiling the sources was most of `import numpy` in the
// browser), none of the sources. Layout, before compression: u32 LE length of a JSON list of
// [path relative to site-packages, size], that list, then the files' bytes in its order.
// docs/assets/widgets/boot.js (writeFiles) writes them into Python's file system.
const files = probe.runPython(`
import json, os, py_compile, struct, sys, sysconfig, zipfile
site = sysconfig.get_paths()["purelib"]
with zipfile.ZipFile("/tmp/site.whl") as wheel:
    files = [(name, wheel.read(name)) for name in wheel.namelist() if not name.endswith(".py")]
sources = sorted(m.__file__ for name, m in list(sys.modules.items())
                 if name.split(".")[0] == "numpy" and (getattr(m, "__file__", None) or "").endswith(".py"))
for source in sources:
    compiled = py_compile.compile(source, cfile="/tmp/module.pyc", doraise=True, optimize=2,
                                  invalidation_mode=py_compile.PycInvalidationMode.UNCHECKED_HASH)
    with open(compiled, "rb") as f:
        files.append((os.path.relpath(source, site) + "c", f.read()))
head = json.dumps([[path, len(data)] for path, data in files]).encode()
struct.pack("<I", len(head)) + head + b"".join(data for _, data in files)
`).toJs();
const numpyFiles = gzipSync(files, { level: 9 });
writeFileSync(`${dir}/numpy-files.gz`, numpyFiles);

// The standard library as the trace saw it imported: each module's bytecode (unchecked-hash .pyc,
// which zipimport loads with no source; without docstrings and asserts, as `python -OO` runs
// it), in a stored zip with fixed dates.
const stdlib = probe.runPython(`
import importlib.util, io, py_compile, sys, zipfile
ZIP = "/lib/python312.zip/"
out = io.BytesIO()
with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as dst:
    for name in sorted(${JSON.stringify([...stdlibModules])}):
        spec = getattr(sys.modules[name], "__spec__", None)
        origin = (spec and spec.origin) or ""
        if not origin.startswith(ZIP):
            continue
        path = origin[len(ZIP):]
        with open("/tmp/source.py", "wb") as f:
            f.write(spec.loader.get_data(origin))
        py_compile.compile("/tmp/source.py", cfile="/tmp/module.pyc", dfile=origin, doraise=True, optimize=2,
                           invalidation_mode=py_compile.PycInvalidationMode.UNCHECKED_HASH)
        with open("/tmp/module.pyc", "rb") as f:
            dst.writestr(zipfile.ZipInfo(path[:-3] + ".pyc", (2024, 1, 1, 0, 0, 0)), f.read())
out.getvalue()
`).toJs();
const gzipped = (bytes) => gzipSync(bytes, { level: 9 });
writeFileSync(`${dir}/python_stdlib-site.zip.gz`, gzipped(stdlib));
writeFileSync(`${dir}/stdlib-site.json`, JSON.stringify({ modules: [...stdlibModules].sort() }));

// A third of a snapshot's 64 KiB pages are all zeros: the file leaves them out, and says what the
// snapshot imported. Layout, all little-endian u32: total length, page count n, n page numbers,
// the length m of a JSON object, then those m bytes padded with spaces to a multiple of 4, then
// the pages' bytes. The object: {widgets: the widgets' digest, libraries: [{path, handle, table},
// in load order]}. docs/assets/widgets/boot.js (snapshotParts) reads it.
const PAGE = 65536;
function snapshotFile(snapshot, imported) {
  const kept = [];
  for (let start = 0; start < snapshot.length; start += PAGE) {
    if (snapshot.subarray(start, start + PAGE).some((byte) => byte !== 0)) kept.push(start / PAGE);
  }
  const list = JSON.stringify(imported);
  const json = Buffer.from(list.padEnd(Math.ceil(list.length / 4) * 4));
  const head = new Uint32Array([snapshot.length, kept.length, ...kept, list.length]);
  const pages = kept.map((k) => snapshot.subarray(k * PAGE, (k + 1) * PAGE));
  return Buffer.concat([new Uint8Array(head.buffer), json, ...pages]);
}

// numpy's files written into site-packages, as the worker writes them (boot.js, writeFiles);
// returns the extension modules' paths, in the order they are loaded.
function writeNumpyFiles(py, image) {
  const view = Buffer.from(image.buffer, image.byteOffset, image.length);
  const headLength = view.readUInt32LE(0);
  const files = JSON.parse(view.subarray(4, 4 + headLength).toString());
  let offset = 4 + headLength;
  for (const [path, size] of files) {
    const full = `${SITE_PACKAGES}/${path}`;
    py.FS.mkdirTree(full.slice(0, full.lastIndexOf("/")));
    py.FS.writeFile(full, view.subarray(offset, offset + size));
    offset += size;
  }
  return files.map(([path]) => `${SITE_PACKAGES}/${path}`).filter((path) => path.endsWith(".so"));
}

// The snapshot's Python: initialised on the trimmed standard library, numpy's extension modules
// loaded each with a handle (Emscripten's dso struct, in Python's memory and so in the snapshot),
// in which Emscripten records where it put the library's memory and functions: given the same
// handle after the restore, it instantiates the library at the same addresses. Then numpy and the
// widgets imported and called, and garbage collected. (Only .gz files are written beside
// Pyodide's: a snapshot.bin of an older setup stays usable by a checkout that still boots from it.)
const scratch = mkdtempSync(join(tmpdir(), "boot-assets-"));
writeFileSync(`${scratch}/python_stdlib-site.zip`, stdlib);
const py = await loadPyodide({ indexURL, stdLibURL: `${scratch}/python_stdlib-site.zip`, env: PYTHON_ENV, _makeSnapshot: true });
const DSO_SIZE = 64; // Emscripten's struct dso: its fields end at byte 36, the name is not used
const libraries = [];
for (const path of writeNumpyFiles(py, files)) {
  const handle = py._module._calloc(1, DSO_SIZE);
  await py._module.loadDynamicLibrary(path, { loadAsync: true, nodelete: true, allowUndefined: true, global: false, fs: py.FS }, {}, handle);
  libraries.push({ path, handle, table: py._module.wasmTable.length });
}
importWidgets(py);
py.runPython("import gc; gc.collect()");
writeFileSync(`${dir}/snapshot.bin.gz`, gzipped(snapshotFile(py.makeMemorySnapshot(), { widgets: widgetsDigest, libraries })));
rmSync(scratch, { recursive: true });
for (const name of ["pyodide.asm.wasm", "pyodide.asm.js"]) {
  writeFileSync(`${dir}/${name}.gz`, gzipped(readFileSync(`${dir}/${name}`)));
}
console.log(`make_boot_assets: snapshot.bin.gz with numpy and the widgets imported (${libraries.length} extension modules); `
  + `numpy-files.gz ${numpyFiles.length} bytes; `
  + `${site} keeps ${extensions.length} of numpy's extension modules; python_stdlib-site.zip ${stdlib.length} bytes before gzip`);
