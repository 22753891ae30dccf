// How the worker gets Python running (loaded by worker.js with importScripts): downloads, hash
// checks, decompression, the snapshot, and a fallback to Pyodide's own files for each. The
// files are made by scripts/make_boot_assets.mjs and compressed with zstd by
// scripts/fetch_pyodide.py; hooks/vendor_assets.py records in boot.json the sha256 of each one's
// bytes as used (after decompression), and of zstd's decoder, and a file is used only if it
// matches: otherwise Python boots from Pyodide's upstream file, more slowly. Files that checked
// out are kept inflated in Cache Storage for the next visit (the boot cache, below).
const indexURL = new URL("../pyodide/", self.location).href;
const widgetsURL = new URL("widgets.zip", self.location).href;
const SITE_PACKAGES = "/lib/python3.12/site-packages";
// Python as `python -OO`, as in the snapshot (scripts/make_boot_assets.mjs says why).
const PYTHON_ENV = { HOME: "/home/pyodide", PYTHONOPTIMIZE: "2" };
const CORE_URL = `${indexURL}pyodide.asm.wasm`;
const STDLIB_URL = `${indexURL}python_stdlib.zip`;
const CORE_ZST = "pyodide.asm.wasm.zst";
const SNAPSHOT_ZST = "snapshot.bin.zst";
const GLUE_ZST = "pyodide.asm.js.zst";
const realFetch = self.fetch.bind(self);
const fileName = (url) => url.split("/").pop();

// --- downloads, decompression, hash checks ---------------------------------------------------

let bootHashes = null; // boot.json, fetched once for every file
function expectedHash(name) {
  bootHashes ||= realFetch(`${indexURL}boot.json`).then((r) => (r.ok ? r.json() : {})).catch(() => ({}));
  return bootHashes.then((hashes) => hashes[name]);
}

async function sha256(bytes) {
  const digest = new Uint8Array(await crypto.subtle.digest("SHA-256", bytes));
  return [...digest].map((b) => b.toString(16).padStart(2, "0")).join("");
}

// zstd's streaming decoder (zstddec's WebAssembly build of zstd's own), fetched beside the
// first download and instantiated once, if its bytes are the ones boot.json names; otherwise
// no download is used and Python boots from Pyodide's own files. A visit that downloads
// nothing (the boot cache has every file) never fetches it.
let zstdDecoder = null;
function zstd() {
  zstdDecoder ||= Promise.all([realFetch(`${indexURL}zstd-decoder.wasm`), expectedHash("zstd-decoder.wasm")])
    .then(async ([response, want]) => {
      const bytes = response.ok ? await response.arrayBuffer() : null;
      if (!bytes || !want || (await sha256(bytes)) !== want) throw new Error("zstd-decoder.wasm: download or hash check failed");
      // Told when its memory grows: unzstd takes a fresh view of that memory at each use instead.
      const { instance } = await WebAssembly.instantiate(bytes, { env: { emscripten_notify_memory_growth() {} } });
      return instance.exports;
    });
  return zstdDecoder;
}

// A stream of zstd frames, decoded as it arrives (after zstd's streaming example,
// examples/streaming_decompression.c): each chunk is copied into the decoder's input buffer, and
// the output buffer is emptied until the chunk is used up and no output is pending. A damaged or
// cut-short file errors the stream.
function unzstd(z) {
  const ERROR = 0xffffff88; // ZSTD_isError: a result above (size_t)-ZSTD_error_maxCode
  const [inSize, outSize] = [z.ZSTD_DStreamInSize(), z.ZSTD_DStreamOutSize()];
  const [input, output] = [z.malloc(inSize), z.malloc(outSize)];
  const buffers = z.malloc(24); // ZSTD_inBuffer {src, size, pos}, then ZSTD_outBuffer {dst, size, pos}
  const dctx = z.ZSTD_createDCtx();
  const words = () => new Uint32Array(z.memory.buffer, buffers, 6);
  let left = 1; // ZSTD_decompressStream's hint: 0 once the frame is whole
  let freed = false;
  const free = () => { // once, however the stream ends: whole, errored or cancelled
    if (freed) return;
    freed = true;
    z.ZSTD_freeDCtx(dctx);
    for (const pointer of [input, output, buffers]) z.free(pointer);
  };
  const decode = (piece, controller) => {
    new Uint8Array(z.memory.buffer).set(piece, input);
    words().set([input, piece.length, 0, output, outSize, 0]);
    let produced;
    do {
      words()[5] = 0;
      left = z.ZSTD_decompressStream(dctx, buffers + 12, buffers) >>> 0;
      if (left > ERROR) throw new Error("zstd: damaged data");
      produced = words()[5];
      if (produced) controller.enqueue(new Uint8Array(z.memory.buffer, output, produced).slice());
    } while (words()[2] < piece.length || produced === outSize);
  };
  return new TransformStream({
    transform(chunk, controller) {
      try {
        for (let start = 0; start < chunk.length; start += inSize) decode(chunk.subarray(start, start + inSize), controller);
      } catch (err) {
        free();
        throw err;
      }
    },
    flush() {
      free();
      if (left !== 0) throw new Error("zstd: data cut short");
    },
    cancel: free,
  });
}

// What this boot's downloads have received from the host, and since when (its first request):
// the link's speed in Mbit/s, for the snapshot's judgement (snapshotPays).
const received = { bytes: 0, since: 0 };
function download(url) {
  received.since ||= performance.now();
  zstd().catch(() => null); // fetched beside the first download; a failure shows where it is used
  return realFetch(url);
}
function arrived(chunk) {
  received.bytes += chunk.length;
  return chunk;
}
const linkMbit = () => (received.bytes * 8) / (Math.max(performance.now() - received.since, 1) / 1000) / 1e6;

// The body of a .zst download, inflated as it arrives. A host that already decoded it (one that
// sends .zst files with Content-Encoding: zstd) gave the plain bytes: those pass through.
async function inflated(response) {
  const reader = response.body.getReader();
  const head = await reader.read();
  const body = new ReadableStream({
    start(controller) {
      if (head.done) controller.close();
      else controller.enqueue(arrived(head.value));
    },
    async pull(controller) {
      const { done, value } = await reader.read();
      if (done) controller.close();
      else controller.enqueue(arrived(value));
    },
    cancel: (reason) => reader.cancel(reason),
  });
  const ZSTD_MAGIC = [0x28, 0xb5, 0x2f, 0xfd];
  const compressed = !head.done && ZSTD_MAGIC.every((byte, i) => head.value[i] === byte);
  return compressed ? body.pipeThrough(unzstd(await zstd())) : body;
}

async function collect(stream) {
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// --- the boot cache: what a boot downloaded and checked, kept inflated for the next visit -------

// Cache Storage exists only in a secure context (https, localhost): elsewhere every visit
// downloads. Each file is kept under a URL that holds boot.json's hash for it, so that a new
// build's file is never mistaken for the old one.
const bootCache = self.caches ? caches.open("gimbal-boot").catch(() => null) : Promise.resolve(null);
const storedURL = (name, hash) => `${indexURL}${name.replace(/\.zst$/, "")}?sha256=${hash}`;
const downloaded = new Map(); // name -> inflated bytes that checked out, to keep after the boot

// The boot cache's copy of a file as boot.json names it now, or null; copies of other builds'
// files are dropped. On a first visit this only costs an empty lookup before the download.
async function storedResponse(name) {
  try {
    const cache = await bootCache;
    const copies = cache ? await cache.keys(storedURL(name, ""), { ignoreSearch: true }) : [];
    const want = copies.length && (await expectedHash(name));
    if (!want) return null; // nothing kept, or no boot.json to check a copy against (kept for later)
    const wanted = storedURL(name, want);
    await Promise.all(copies.filter((r) => r.url !== wanted).map((r) => cache.delete(r)));
    return (await cache.match(wanted)) || null;
  } catch {
    return null;
  }
}

// A damaged copy (its bytes no longer hash to boot.json's) is dropped: the file is downloaded
// again, and kept again after the boot.
async function dropStored(name) {
  try {
    await (await bootCache).delete(storedURL(name, await expectedHash(name)));
  } catch {
    // storage refused: the next boot's put replaces the copy
  }
}

// A file's bytes from the boot cache if they still hash to boot.json's, else null.
async function storedFile(name) {
  const response = await storedResponse(name);
  if (!response) return null;
  try {
    const bytes = new Uint8Array(await response.arrayBuffer());
    if ((await sha256(bytes)) === (await expectedHash(name))) return bytes;
  } catch {
    // unreadable: dropped below like a damaged one
  }
  await dropStored(name);
  return null;
}

// After a boot: each file it downloaded and checked, kept for the next visit (the core under the
// wasm MIME type, for compileStreaming), and any copy of a file no longer in boot.json dropped.
// Storage that is full or refused only means the next visit downloads again. The snapshot goes
// first, then the core: a reader who leaves before the end has kept what saves the most CPU.
const KEPT_FIRST = [SNAPSHOT_ZST, CORE_ZST];
const keptRank = (name) => (KEPT_FIRST.includes(name) ? KEPT_FIRST.indexOf(name) : KEPT_FIRST.length);
async function keepForNextVisit() {
  const cache = await bootCache;
  try {
    if (!cache || !downloaded.size) return;
    const hashes = await bootHashes;
    const current = new Set(Object.entries(hashes).map(([name, hash]) => storedURL(name, hash)).concat(JUDGED_URL));
    // All at once, as Blobs: the browser then reads them without this thread, which is busy with
    // the widgets' first calls.
    const puts = Promise.allSettled([...downloaded].sort(([a], [b]) => keptRank(a) - keptRank(b)).map(([name, bytes]) => {
      const type = name === CORE_ZST ? "application/wasm" : "application/octet-stream";
      return cache.put(storedURL(name, hashes[name]), new Response(new Blob([bytes], { type })));
    }));
    const stale = (await cache.keys()).filter((r) => !current.has(r.url));
    await Promise.allSettled([puts, ...stale.map((r) => cache.delete(r))]);
  } catch {
    // quota exceeded or storage refused: the reader loses nothing but the next visit's head start
  } finally {
    downloaded.clear();
  }
}

// --- downloads: each file from the boot cache, else from the host ------------------------------

// A build-time compressed file's bytes from the host if they are the ones boot.json names, else null.
async function downloadedFile(name) {
  try {
    const [response, want] = await Promise.all([download(indexURL + name), expectedHash(name)]);
    if (!response.ok || !want) return null;
    const bytes = await collect(await inflated(response));
    if ((await sha256(bytes)) !== want) return null;
    downloaded.set(name, bytes);
    return bytes;
  } catch {
    return null;
  }
}

async function checkedFile(name) {
  return (await storedFile(name)) || downloadedFile(name);
}

// --- accelerators: each replaces one of Pyodide's own steps, or returns null --------------------

// Python's core from the boot cache, compiled by compileStreaming from the Cache Storage response
// itself (under its own URL and the wasm MIME type) while its bytes are hashed; a damaged copy is
// dropped, and the core is then downloaded.
async function storedCore() {
  const response = await storedResponse(CORE_ZST);
  if (!response) return null;
  try {
    const [module, hash] = await Promise.all([
      WebAssembly.compileStreaming(response.clone()), response.arrayBuffer().then(sha256)]);
    if (hash === (await expectedHash(CORE_ZST))) return module;
  } catch {
    // not wasm at all: dropped below
  }
  await dropStored(CORE_ZST);
  return null;
}

// Python's core from the host, compiled while it is still being inflated (a stream of the decoded
// bytes, under the wasm MIME type whatever the host sent), and hash-checked on those same bytes.
async function downloadedCore() {
  try {
    const [response, want] = await Promise.all([download(`${CORE_URL}.zst`), expectedHash(CORE_ZST)]);
    if (!response.ok || !want) return null;
    const [toCompile, toHash] = (await inflated(response)).tee();
    const wasm = new Response(toCompile, { headers: { "content-type": "application/wasm" } });
    const [module, bytes] = await Promise.all([WebAssembly.compileStreaming(wasm), collect(toHash)]);
    if ((await sha256(bytes)) !== want) return null;
    downloaded.set(CORE_ZST, bytes);
    return module;
  } catch {
    return null;
  }
}

async function compiledCore() {
  return (await storedCore()) || downloadedCore();
}

// Pyodide's glue script, evaluated from its inflated bytes (loadPyodide then skips its own copy).
let linkAtGlue = null; // the link's speed when the glue had been downloaded, if it was
async function importCoreScript() {
  const script = await checkedFile(GLUE_ZST);
  if (!script) return; // loadPyodide imports pyodide.asm.js itself
  // Measured now: running the glue holds this thread, and with it the count of arriving bytes.
  if (downloaded.has(GLUE_ZST)) linkAtGlue = linkMbit();
  const url = URL.createObjectURL(new Blob([script], { type: "text/javascript" }));
  try {
    importScripts(url);
  } finally {
    URL.revokeObjectURL(url);
  }
}

// The snapshot trades 4.7 MB of download for seconds of CPU (Python's initialisation and the
// imports of numpy and the widgets, several times longer on a phone or a busy machine): it pays
// from about 20 Mbit/s up, but not on a slower link, nor when the reader's browser asks to save
// data. The link is judged once Pyodide's glue is in, by every byte this boot's downloads had
// received by then (counted as they arrive), since it asked for the first: whichever files
// shared the link, and whenever each began to arrive. That reads low, since the page's own files
// share the link at first and the first bytes come a round trip after the request (measured at
// 40 ms: 3-8 Mbit/s on a 10 Mbit/s link, 9-13 on 20, 17-27 on 40), hence a threshold of 12.
// (Judged by the glue's own speed instead, a host slow to start sending the core left the glue
// the whole link, and a 10 Mbit/s link looked fast enough.) A visit whose glue came from the
// boot cache cannot judge the link: it goes by the judgement of the last visit that could, kept
// in the boot cache. (Without it, a reader who left before the snapshot was kept, or whose kept
// copy was dropped, would never be given one again.)
const SNAPSHOT_PAYS_ABOVE_MBIT = 12;
const JUDGED_URL = `${indexURL}snapshot-pays`;
async function snapshotPays() {
  if (navigator.connection && navigator.connection.saveData) return false;
  if (linkAtGlue === null) return lastJudgement();
  const pays = linkAtGlue > SNAPSHOT_PAYS_ABOVE_MBIT;
  judge(pays);
  return pays;
}

async function lastJudgement() {
  try {
    const kept = await (await bootCache)?.match(JUDGED_URL);
    return Boolean(kept) && (await kept.text()) === "true";
  } catch {
    return false;
  }
}

async function judge(pays) {
  try {
    await (await bootCache)?.put(JUDGED_URL, new Response(String(pays)));
  } catch {
    // storage refused: the next visit that downloads the glue judges again
  }
}

// The snapshot from the boot cache whenever it is there (local bytes: restoring then beats
// initialising on any link), else downloaded only when it pays (judged once the glue came).
async function snapshotFile(stored, glue) {
  const kept = await stored;
  if (kept) return kept;
  await glue;
  return (await snapshotPays()) ? downloadedFile(SNAPSHOT_ZST) : null;
}

// The snapshot file's parts (its layout is described in scripts/make_boot_assets.mjs): the
// snapshot as Pyodide wrote it, all-zero pages put back, the dynamic libraries that were loaded
// when it was taken, and the digest of the widgets it imported.
function snapshotParts(file) {
  const PAGE = 65536;
  const words = new DataView(file.buffer, file.byteOffset);
  const [length, count] = [words.getUint32(0, true), words.getUint32(4, true)];
  const pages = new Uint32Array(file.buffer, file.byteOffset + 8, count);
  const listLength = words.getUint32(8 + 4 * count, true);
  const listStart = 12 + 4 * count;
  const { widgets, libraries } = JSON.parse(new TextDecoder().decode(file.subarray(listStart, listStart + listLength)));
  const memory = new Uint8Array(length);
  let offset = listStart + Math.ceil(listLength / 4) * 4;
  for (const page of pages) {
    const size = Math.min(PAGE, length - page * PAGE);
    memory.set(file.subarray(offset, offset + size), page * PAGE);
    offset += size;
  }
  return { memory, libraries, widgets };
}

// Are the widgets unpacked in the home folder the ones the snapshot imported? Digested as
// make_boot_assets.mjs digests their sources: each name, a NUL, its bytes, a NUL, in name order.
async function sameWidgets(py, digest) {
  const dir = "/home/pyodide/widgets";
  const names = py.FS.readdir(dir).filter((name) => name.endsWith(".py")).sort();
  const nul = new Uint8Array(1);
  const parts = names.flatMap((name) => [new TextEncoder().encode(name), nul, py.FS.readFile(`${dir}/${name}`), nul]);
  return (await sha256(await new Blob(parts).arrayBuffer())) === digest;
}

// numpy's files as make_boot_assets.mjs laid them out, written into Python's site-packages;
// returns the extension modules' paths.
function writeFiles(py, image) {
  const headLength = new DataView(image.buffer, image.byteOffset).getUint32(0, true);
  const files = JSON.parse(new TextDecoder().decode(image.subarray(4, 4 + headLength)));
  let offset = 4 + headLength;
  for (const [path, size] of files) {
    const full = `${SITE_PACKAGES}/${path}`;
    py.FS.mkdirTree(full.slice(0, full.lastIndexOf("/")));
    py.FS.writeFile(full, image.subarray(offset, offset + size));
    offset += size;
  }
  return files.map(([path]) => `${SITE_PACKAGES}/${path}`).filter((path) => path.endsWith(".so"));
}

// numpy's extension modules instantiated again where the restored Python expects them: Emscripten
// takes each one's memory and table addresses from the handle the snapshot recorded (its dso
// struct, in the restored memory), and the library's memory is then put back as the snapshot had
// it (instantiating wrote the library's initial data over it). A table that grew differently
// means the functions' addresses moved: the snapshot is then not used.
async function restoreLibraries(py, libraries, memory) {
  const module = py._module;
  const table = module.wasmTable;
  const flags = { loadAsync: true, nodelete: true, allowUndefined: true, global: false, fs: py.FS };
  const image = memory.subarray(new DataView(memory.buffer, memory.byteOffset).getUint32(4, true)); // after Pyodide's header
  const helper = movedCountArgs(module, module.HEAPU32[(libraries[0].handle + 20) >> 2]);
  for (const { path, handle, table: length } of libraries) {
    await module.loadDynamicLibrary(path, flags, {}, handle);
    if (table.length !== length) throw new Error(`${fileName(path)}: function table ${table.length}, not ${length}`);
    const [base, size] = [module.HEAPU32[(handle + 12) >> 2], module.HEAPU32[(handle + 16) >> 2]];
    module.HEAPU8.set(image.subarray(base, base + size), base);
  }
  helper();
}

// At start-up, where the browser can (not in Node, where the snapshot is made), Pyodide adds one
// function to the table, Python's count-args helper for calls through C function pointers, at
// the slot the first library will take. It is taken out of the way, and put back after the
// libraries (returned as a function to call then). Any other difference from the snapshot's
// table is refused.
function movedCountArgs(module, start) {
  const extra = module.wasmTable.length - start;
  if (extra === 0) return () => {};
  if (extra !== 1 || module._PyEM_CountArgsPtr !== start) throw new Error("function table differs from the snapshot's");
  const countArgs = module.getWasmTableEntry(start);
  return () => {
    const slot = module.getEmptyTableSlot();
    module.setWasmTableEntry(slot, countArgs);
    module._PyEM_CountArgsPtr = slot;
  };
}

// --- fallbacks: Pyodide's own files, and its own errors --------------------------------------

// A boot that failed is over: the worker stops at once, so that Pyodide, carrying on with a
// missing file, cannot throw stray errors afterwards. The page starts a new worker to retry.
function bootFailed(detail) {
  postMessage({ type: "boot-error", detail });
  self.close();
}

// A download of Pyodide's failed: the boot is reported failed, and Pyodide never hears back, so
// that it cannot carry on without the file (self.close() ends no code already running).
function stopped(detail) {
  bootFailed(detail);
  return new Promise(() => {});
}

// What Pyodide fetches goes through here: the core and the standard library come from the
// accelerators when they checked out, and the first failed download of its own is reported at
// once, naming the file (Pyodide can hang instead of failing on a missing or damaged file).
function routePyodideFetches(core, stdlib) {
  let booted = false;
  self.fetch = async (input, init) => {
    const url = String(input.url || input);
    if (url === CORE_URL && (await core)) return new Response(null);
    const trimmed = url === STDLIB_URL && (await stdlib);
    if (trimmed) return new Response(trimmed);
    let response;
    try {
      response = await realFetch(input, init);
    } catch (err) {
      if (booted) throw err;
      const why = init && init.integrity ? "integrity check or download failed" : "download failed";
      return stopped(`${fileName(url)}: ${why}`);
    }
    if (!response.ok && !booted) return stopped(`HTTP ${response.status} for ${fileName(response.url || url)}`);
    return response;
  };
  // Pyodide instantiates its core through this one call, and nothing else here uses it. Its own
  // download of the core is compiled as it streams if the host sent the wasm MIME type.
  const instantiateStreaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = async (source, imports) => {
    const module = await core;
    if (module) return { module, instance: await WebAssembly.instantiate(module, imports) };
    const response = await source;
    if (response.headers.get("content-type") === "application/wasm") return instantiateStreaming(response, imports);
    return WebAssembly.instantiate(await response.arrayBuffer(), imports);
  };
  return () => { booted = true; };
}

// numpy from its files when they came and check out (its extension modules load when `import
// numpy` opens them), otherwise from its wheel, by Pyodide.
async function installNumpy(py, files) {
  if (files) {
    for (const path of writeFiles(py, files)) await py._api.loadDynlib(path, false);
    return;
  }
  await py.loadPackage("numpy");
  // Pyodide only logs a package that failed to load; say so, instead of an ImportError later.
  if (!("numpy" in py.loadedPackages)) throw new Error("numpy did not load (download or integrity check failed)");
}

async function fetchBytes(url) {
  const response = await realFetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status} for ${fileName(url)}`);
  return response.arrayBuffer();
}

// --- the boot ------------------------------------------------------------------------------

// Python restored from the snapshot, with numpy and the widgets already imported (several times
// faster than initialising it and importing them), when it came and checks out, and only on the
// trimmed standard library it was made with, with numpy's files, and with the widgets it imported
// (a site built after a change to widgets/ without setup's `make` has others); otherwise null.
async function restoredPython(file, stdlib, numpyFiles, zip) {
  if (!file || !(await stdlib)) return null;
  try {
    const { memory, libraries, widgets } = snapshotParts(file);
    const py = await loadPyodide({ indexURL, _loadSnapshot: memory });
    const files = await numpyFiles;
    if (!files) return null; // not the snapshot's fault: it is kept
    writeFiles(py, files);
    await restoreLibraries(py, libraries, memory);
    py.unpackArchive(zip, "zip");
    if (await sameWidgets(py, widgets)) return py;
    await forget(); // another build's widgets: the next build's snapshot will do
  } catch {
    await Promise.all([forget(), judge(false)]); // this browser cannot use one: none is downloaded again
  }
  return null;
}

// A snapshot that was not used is not kept for the next visit.
async function forget() {
  downloaded.delete(SNAPSHOT_ZST);
  await dropStored(SNAPSHOT_ZST);
}

// Python initialised the ordinary way, numpy installed, the widgets unpacked; an error here is
// the boot's.
async function initialisedPython(numpyFiles, zip) {
  const py = await loadPyodide({ indexURL, env: PYTHON_ENV });
  await installNumpy(py, await numpyFiles);
  py.unpackArchive(zip, "zip");
  return py;
}

// Python with numpy and the widgets package: resolves to `widgets.api`'s PyProxy and Pyodide.
async function bootPython() {
  // Python's core, its glue and the standard library first: they are the critical path. numpy's
  // files follow once those are in, and download while Python initialises (a kept copy is read
  // at once: it takes nothing from the link).
  const core = compiledCore();
  const stdlib = checkedFile("python_stdlib-site.zip.zst");
  const booted = routePyodideFetches(core, stdlib);
  const afterCore = Promise.all([core, stdlib]);
  const numpyFiles = storedFile("numpy-files.zst")
    .then((kept) => kept || afterCore.then(() => downloadedFile("numpy-files.zst")));
  const archive = afterCore.then(() => fetchBytes(widgetsURL));
  importScripts(`${indexURL}pyodide.js`);
  const glue = importCoreScript();
  const snapshotRead = snapshotFile(storedFile(SNAPSHOT_ZST), glue); // a kept one is read while the glue runs
  const [snapshot, zip] = await Promise.all([snapshotRead, archive, glue]);
  const py = (await restoredPython(snapshot, stdlib, numpyFiles, zip)) || (await initialisedPython(numpyFiles, zip));
  const api = py.pyimport("widgets.api");
  booted();
  keepForNextVisit(); // after the boot, off its critical path
  return { py, api };
}
