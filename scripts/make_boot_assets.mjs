// What makes the browser's Python boot fast, made once at setup, in Node, by the same Pyodide:
// - snapshot.bin: a memory snapshot of Python initialised, with the standard-library modules
//   that numpy and the package loader import already imported (numpy itself is a dynamic
//   library and cannot be in a snapshot; the worker loads it after the restore);
// - numpy-*-0site-*.whl: the upstream wheel without what the site never loads (extension
//   modules that neither numpy nor the widgets import, type stubs, C headers, tests), since
//   Pyodide unpacks and instantiates every file of a wheel;
// - site-lock.json: the site's lockfile, naming that wheel with its sha256 for Pyodide's
//   integrity check (hooks/vendor_assets.py serves it once the upstream wheel checks out);
// - numpy-files.gz: that wheel's files with numpy's modules compiled to bytecode (the wheel
//   ships only sources, and compiling them was most of `import numpy` in the browser), which
//   the worker writes straight into Python's file system: unpacking the wheel in Python took
//   longer than anything else after the restore. The wheel is then not downloaded at all.
// Usage: node scripts/make_boot_assets.mjs <vendor/pyodide dir>
import { loadPyodide } from "pyodide";
import { createHash } from "crypto";
import { gzipSync } from "zlib";
import { readdirSync, readFileSync, writeFileSync } from "fs";
import { resolve } from "path";

const dir = resolve(process.argv[2]);
const indexURL = `${dir}/`;
const widgetsDir = resolve(import.meta.dirname, "..", "widgets");
const quiet = { messageCallback: () => {}, errorCallback: (m) => { throw new Error(m); } };
const modules = (py) => new Set(py.pyimport("sys").modules.keys().toJs());

// Which standard-library modules do loading and importing numpy pull in?
const probe = await loadPyodide({ indexURL });
const before = modules(probe);
await probe.loadPackage("numpy", quiet);
probe.pyimport("numpy");
const needed = [...modules(probe)].filter((m) => !before.has(m) && m.split(".")[0] !== "numpy").sort();

// Which of numpy's extension modules do numpy and every widget's first call load?
probe.FS.mkdirTree("/tmp/probe/widgets");
for (const name of readdirSync(widgetsDir).filter((n) => n.endsWith(".py"))) {
  probe.FS.writeFile(`/tmp/probe/widgets/${name}`, readFileSync(`${widgetsDir}/${name}`));
}
const lock = JSON.parse(readFileSync(`${dir}/pyodide-lock.json`, "utf8"));
const upstream = lock.packages.numpy.file_name;
const site = upstream.replace(/^(numpy-[^-]+)-/, "$1-0site-"); // a wheel build tag: same version
probe.FS.writeFile(`/tmp/${upstream}`, readFileSync(`${dir}/${upstream}`));
const extensions = probe.runPython(`
import base64, hashlib, io, os, sys, sysconfig, zipfile
sys.path.insert(0, "/tmp/probe")
import widgets.api
for name in widgets.api.WIDGETS:
    widgets.api.call(name, {})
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

// numpy installed: the trimmed wheel's files, and the modules that `import numpy` loads as
// unchecked-hash .pyc files (Python uses them without comparing the source's timestamp, which
// writing the files resets). Layout, gzip-compressed: u32 LE length of a JSON list of
// [path relative to site-packages, size], that list, then the files' bytes in its order.
// docs/assets/widgets/worker.js (writeFiles) writes them into Python's file system.
const files = probe.runPython(`
import importlib.util, json, os, py_compile, struct, sys, sysconfig, zipfile
site = sysconfig.get_paths()["purelib"]
with zipfile.ZipFile("/tmp/site.whl") as wheel:
    files = [(name, wheel.read(name)) for name in wheel.namelist()]
sources = sorted(m.__file__ for name, m in list(sys.modules.items())
                 if name.split(".")[0] == "numpy" and (getattr(m, "__file__", None) or "").endswith(".py"))
for source in sources:
    compiled = py_compile.compile(source, cfile="/tmp/module.pyc", doraise=True,
                                  invalidation_mode=py_compile.PycInvalidationMode.UNCHECKED_HASH)
    with open(compiled, "rb") as f:
        files.append((os.path.relpath(importlib.util.cache_from_source(source), site), f.read()))
head = json.dumps([[path, len(data)] for path, data in files]).encode()
struct.pack("<I", len(head)) + head + b"".join(data for _, data in files)
`).toJs();
const numpyFiles = gzipSync(files, { level: 9 });
writeFileSync(`${dir}/numpy-files.gz`, numpyFiles);

// A third of a snapshot's 64 KiB pages are all zeros: the file leaves them out. Layout, all
// little-endian u32: total length, page count n, n page numbers; then those pages' bytes.
// docs/assets/widgets/worker.js (withZeroPages) puts them back.
const PAGE = 65536;
function withoutZeroPages(snapshot) {
  const kept = [];
  for (let start = 0; start < snapshot.length; start += PAGE) {
    if (snapshot.subarray(start, start + PAGE).some((byte) => byte !== 0)) kept.push(start / PAGE);
  }
  const head = new Uint32Array([snapshot.length, kept.length, ...kept]);
  const pages = kept.map((k) => snapshot.subarray(k * PAGE, (k + 1) * PAGE));
  return Buffer.concat([new Uint8Array(head.buffer), ...pages]);
}

const py = await loadPyodide({ indexURL, _makeSnapshot: true });
for (const name of needed) {
  try {
    py.pyimport(name);
  } catch {
    // A module that only imports once numpy is there (none expected): it is imported later.
  }
}
writeFileSync(`${dir}/snapshot.bin`, withoutZeroPages(py.makeMemorySnapshot()));
console.log(`make_boot_assets: ${needed.length} modules preimported in snapshot.bin; numpy-files.gz ${numpyFiles.length} bytes; `
  + `${site} keeps ${extensions.length} of numpy's extension modules`);
