"""Faults the reader's browser may meet: each ends in a clear, translated message, the
prerendered numbers stay, and nothing spins forever."""
import json

import pytest
import zstandard

from tests.conftest import unzstd, wait_state
from tests.pages import ARTICLE, engine, engine_said, expected_matrices, matrices, settle, snapshot_judgement

pytestmark = [pytest.mark.page, pytest.mark.cold]
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}
# Files with no stand-in: each missing stops the boot.
ESSENTIAL = ["pyodide.js", "pyodide-lock.json", "widgets.zip", "worker.js", "boot.js"]
# Each build-time compressed file the worker boots from, and Pyodide's own file it falls back to.
FALLBACKS = {"pyodide.asm.wasm.zst": "pyodide.asm.wasm", "pyodide.asm.js.zst": "pyodide.asm.js",
             "python_stdlib-site.zip.zst": "python_stdlib.zip"}
# What a failed download makes the browser and Pyodide print: expected in these tests only.
EXPECTED_NOISE = [r"status of 404", r"HTTP 404", r"(?i)failed to (load|fetch)", r"(?i)numpy",
                  r"(?i)pyodide", r"(?i)integrity", r"(?i)wasm", r"(?i)networkerror", r"(?i)importscripts",
                  r"worker\.js net::ERR_FAILED", r"installing the standard library"]


def error_shown(page, lang, reason) -> str:
    """The page's status says why Python failed, in the page's language; the numbers stay."""
    status, msg = engine_said(page)
    assert status.startswith(msg["status-error"])
    assert msg[reason] in status
    assert ("无法" in status) == (lang == "zh")
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    return status


@pytest.fixture(params=list(ARTICLE))
def lang(request):
    return request.param


@pytest.mark.parametrize("name", ESSENTIAL + list(FALLBACKS.values()))
def test_each_vendored_file_answered_404(site, page, guard, lang, name):
    for noise in EXPECTED_NOISE:
        guard.allow(noise)
    # The file, and the accelerator it stands in for, if any.
    for gone in [name] + [accelerator for accelerator, fallback in FALLBACKS.items() if fallback == name]:
        page.route(f"**/{gone}", lambda r: r.fulfill(status=404, body="gone"))
    site.open(ARTICLE[lang], state="error")
    status = error_shown(page, lang, "error-load")
    assert engine(page).locator('[data-role="retry"]').is_visible()
    if name in FALLBACKS.values() or name == "widgets.zip":
        assert name in status  # the file is named


def damaged(fault):
    """A route handler answering with the file missing, not zstd, zstd cut short or garbled, or
    zstd of other bytes."""
    def answer(route):
        octets = {"content-type": "application/octet-stream"}
        if fault == "missing":
            route.fulfill(status=404, body="gone")
        elif fault == "corrupted":
            route.fulfill(status=200, body=b"\0" * 4096, headers=octets)
        elif fault == "cut short":  # the decoder's stream ends before the frame does
            body = route.fetch().body()
            route.fulfill(status=200, body=body[:len(body) // 2], headers=octets)
        elif fault == "garbled":  # a zstd frame header, then bytes that decode to nothing
            route.fulfill(status=200, body=route.fetch().body()[:16] + b"\xff" * 4096, headers=octets)
        else:  # inflates fine, to bytes that are not the ones boot.json names
            body = bytearray(unzstd(route.fetch().body()))
            body[len(body) // 2] ^= 1
            route.fulfill(status=200, body=zstandard.ZstdCompressor(level=1).compress(bytes(body)), headers=octets)
    return answer


@pytest.mark.parametrize("fault", ["missing", "corrupted", "cut short", "garbled", "other bytes"])
@pytest.mark.parametrize("accelerator", list(FALLBACKS))
def test_without_a_usable_compressed_file_python_boots_from_pyodides_own(site, page, guard, accelerator, fault):
    for noise in EXPECTED_NOISE:
        guard.allow(noise)
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    page.route(f"**/{accelerator}", damaged(fault))
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert FALLBACKS[accelerator] in requested
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    if accelerator == "python_stdlib-site.zip.zst":
        # The whole standard library, and no snapshot, which was made with the trimmed one.
        assert worker.evaluate("() => pyodide.runPython('import statistics; statistics.mean([1, 2])')") == 1.5
        assert not worker.evaluate("() => ArrayBuffer.isView(pyodide._api.config._loadSnapshot)")


@pytest.mark.parametrize("fault", ["missing", "corrupted"])
def test_without_zstds_decoder_python_boots_from_pyodides_own_files(site, page, guard, fault):
    for noise in EXPECTED_NOISE:
        guard.allow(noise)
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    page.route("**/zstd-decoder.wasm", damaged(fault))
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert set(FALLBACKS.values()) <= set(requested)  # no compressed file could be used
    assert "zstd-decoder.wasm" in requested


def test_a_host_that_decodes_the_zst_files_on_the_way_costs_nothing(site, page):
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))

    def decoded(route):  # what the worker sees when a host sends .zst with Content-Encoding: zstd
        route.fulfill(status=200, body=unzstd(route.fetch().body()))

    page.route("**/*.zst", decoded)
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert not set(FALLBACKS.values()) & set(requested)  # every accelerator was used
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    assert worker.evaluate("() => !('numpy' in pyodide.loadedPackages)")  # numpy came from its files


def test_a_corrupted_wheel_fails_the_integrity_check(site, page, guard, lang):
    for noise in EXPECTED_NOISE:
        guard.allow(noise)

    def corrupt(route):
        body = route.fetch().body()
        route.fulfill(status=200, body=body[:-1] + bytes([body[-1] ^ 1]),
                      headers={"content-type": "application/octet-stream"})

    page.route("**/numpy-files.zst", lambda r: r.fulfill(status=404, body="gone"))  # numpy then comes from its wheel
    page.route("**/numpy-*.whl", corrupt)
    site.open(ARTICLE[lang], state="error")
    assert "integrity" in error_shown(page, lang, "error-load")


def test_a_stalled_boot_times_out(site, page, guard, lang):
    for noise in EXPECTED_NOISE:
        guard.allow(noise)
    stalled = []
    page.route("**/pyodide.asm.wasm*", lambda r: stalled.append(r))  # never answered, compressed or not
    page.clock.install()
    page.goto(site.url + ARTICLE[lang])
    wait_state(page, "loading")
    page.clock.fast_forward("01:01")
    wait_state(page, "error")
    error_shown(page, lang, "error-timeout")
    for r in stalled:
        r.abort()


def test_no_webassembly(site, page, lang):
    page.add_init_script("delete globalThis.WebAssembly")
    site.open(ARTICLE[lang], state="error")
    error_shown(page, lang, "error-nowasm")
    assert engine(page).locator('[data-role="retry"]').is_hidden()


def test_without_javascript_the_article_math_and_numbers_are_readable(browser, server, lang):
    context = browser.new_context(java_script_enabled=False)
    page = context.new_page()
    page.goto(server + ARTICLE[lang])
    assert page.locator('math[display="block"]').count() >= 10 and page.locator("merror, .temml-error").count() == 0
    widgets = page.locator("[data-widget]")
    assert widgets.count() >= 1
    for i in range(widgets.count()):
        assert widgets.nth(i).get_attribute("data-state") == "static"
    explorer = page.locator('[data-widget="frame-explorer"]').first
    assert matrices(explorer) == expected_matrices(START)
    assert engine(page).locator('[data-role="status"]').is_visible()  # says the numbers are prerendered
    context.close()


def test_the_worker_refuses_anything_but_known_widgets_with_valid_parameters(site, page):
    site.open(ARTICLE["en"])
    answers = page.evaluate("""async () => {
        const base = new URL('.', document.querySelector('script[src*="widgets/runtime.js"]').src).href;
        const w = new Worker(base + 'worker.js');
        const ask = (msg) => new Promise((resolve, reject) => {
            w.onmessage = ({ data }) => resolve(data);
            w.onerror = (e) => reject(new Error(e.message || 'worker failed'));
            w.postMessage(msg);
        });
        const out = {};
        out.early = await ask({ type: 'call', id: 1, name: 'frame-explorer', params: {} });
        out.core = await new Promise((resolve) => { w.onmessage = ({ data }) => resolve(data); });  // it boots by itself
        out.eval = await ask({ type: 'eval', id: 2, code: '1+1' });
        out.unknown = await ask({ type: 'call', id: 3, name: '__import__', params: { name: 'os' } });
        out.inf = await ask({ type: 'call', id: 4, name: 'frame-explorer', params: { a1: Infinity } });
        out.nan = await ask({ type: 'call', id: 5, name: 'frame-explorer', params: { a1: NaN } });
        out.text = await ask({ type: 'call', id: 6, name: 'frame-explorer', params: { a1: "__import__('os')" } });
        out.range = await ask({ type: 'call', id: 7, name: 'frame-explorer', params: { a2: 1e6 } });
        out.extra = await ask({ type: 'call', id: 8, name: 'frame-explorer', params: { code: 'x' } });
        out.notdict = await ask({ type: 'call', id: 9, name: 'frame-explorer', params: 'os.system' });
        out.nested = await ask({ type: 'call', id: 11, name: 'frame-explorer', params: { a1: { toString: 1 } } });
        out.ok = await ask({ type: 'call', id: 10, name: 'frame-explorer', params: { a1: 30, a2: 90, a3: 20 } });
        // A link's state: only widgets.url_state's parse and link, each with its own arguments.
        out.stateFn = await ask({ type: 'state', id: 12, fn: '__import__', args: ['os'] });
        out.stateShape = await ask({ type: 'state', id: 13, fn: 'parse', args: ['?a=1', 'os'] });
        out.stateCount = await ask({ type: 'state', id: 14, fn: 'link', args: ['x', 'frame-explorer', {}] });
        out.stateOk = await ask({ type: 'state', id: 15, fn: 'parse',
                                  args: ['?e.a1=45&e.zoom=2', { e: 'frame-explorer' }] });
        w.terminate();
        return out;
    }""")
    assert answers["early"]["data"]["error"]["code"] == "not-ready"
    assert answers["core"]["type"] == "ready"
    assert answers["eval"]["data"]["error"]["code"] == "not-ready"
    assert answers["unknown"]["data"]["error"]["code"] == "unknown-widget"
    assert answers["inf"]["data"]["error"] == {"code": "not-a-number", "param": "a1", "value": "inf"}
    assert answers["nan"]["data"]["error"]["code"] == "not-a-number"
    assert answers["text"]["data"]["error"]["code"] == "not-a-number"
    assert answers["range"]["data"]["error"]["code"] == "out-of-range"
    assert answers["extra"]["data"]["error"]["code"] == "unknown-param"
    assert answers["notdict"]["data"]["error"]["code"] == "bad-message"
    assert answers["nested"]["data"]["error"]["code"] == "bad-message"
    assert answers["ok"]["data"]["matrices"] == expected_matrices(START)
    assert answers["stateFn"]["data"]["error"]["code"] == "not-ready"  # no such function: refused
    assert answers["stateShape"]["data"]["error"]["code"] == "bad-message"
    assert answers["stateCount"]["data"]["error"]["code"] == "bad-message"
    assert answers["stateOk"]["data"] == {"e": {"params": {"a1": 45}, "errors": [
        {"code": "unknown-param", "param": "zoom", "value": "2"}]}}


@pytest.mark.parametrize("fault", ["missing", "corrupted", "other bytes"])
@pytest.mark.parametrize("accelerator", ["snapshot.bin.zst", "numpy-files.zst"])
def test_without_a_usable_boot_accelerator_python_boots_without_it(site, page, guard, accelerator, fault):
    for noise in EXPECTED_NOISE + [r"(?i)snapshot", r"(?i)magic"]:
        guard.allow(noise)
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    page.route(f"**/{accelerator}", damaged(fault))
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    # numpy was written from its files, as bytecode in place of its sources, exactly when they
    # were usable; otherwise Pyodide installed its wheel.
    numpy_file = worker.evaluate("() => pyodide.runPython('import numpy; numpy.__file__')")
    assert numpy_file.endswith(".pyc") == (accelerator != "numpy-files.zst")
    assert worker.evaluate("() => 'numpy' in pyodide.loadedPackages") == (accelerator == "numpy-files.zst")
    # The snapshot holds numpy imported, so it needs numpy's files as well: with either unusable,
    # Python was initialised (after a restore that was given up, when the snapshot was fetched).
    assert not worker.evaluate("() => ArrayBuffer.isView(pyodide._api.config._loadSnapshot)")
    if "snapshot.bin.zst" not in requested:
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")


def restored(page) -> bool:
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    return worker.evaluate("() => ArrayBuffer.isView(pyodide._api.config._loadSnapshot)")


def test_a_snapshot_of_other_widgets_sources_is_not_used(site, page, guard):
    # A site built after widgets/ changed, without the setup that makes the snapshot again: its
    # widgets.zip holds sources the snapshot did not import. The live numbers are the new code's.
    import io
    import zipfile

    def changed(route):
        with zipfile.ZipFile(io.BytesIO(route.fetch().body())) as old:
            out = io.BytesIO()
            with zipfile.ZipFile(out, "w") as new:
                for info in old.infolist():
                    data = old.read(info)
                    new.writestr(info, data + b"\n# changed\n" if info.filename == "widgets/api.py" else data)
        route.fulfill(status=200, body=out.getvalue(), headers={"content-type": "application/zip"})

    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    page.route("**/widgets.zip", changed)
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert not restored(page)
    if "snapshot.bin.zst" not in requested:
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")
    assert snapshot_judgement(page) == "true"  # the build's fault, not the browser's: the next build's will do


def test_a_snapshot_whose_libraries_would_load_elsewhere_is_not_used(built, site, page, guard):
    # The snapshot's list says numpy's core library left the function table one entry longer than
    # this Pyodide makes it (boot.json names the changed file, so it passes the hash check): the
    # library's functions would sit at other addresses, so Python is initialised instead.
    import hashlib
    import struct

    pyodide = built[0] / "assets" / "pyodide"
    data = bytearray(unzstd((pyodide / "snapshot.bin.zst").read_bytes()))
    count = struct.unpack_from("<I", data, 4)[0]
    start = 12 + 4 * count
    length = struct.unpack_from("<I", data, start - 4)[0]
    imported = json.loads(data[start:start + length])
    imported["libraries"][-1]["table"] += 1
    listed = json.dumps(imported, separators=(",", ":")).encode()
    assert len(listed) <= -(-length // 4) * 4
    data[start - 4:start + -(-length // 4) * 4] = struct.pack("<I", len(listed)) + listed.ljust(-(-length // 4) * 4)
    hashes = json.loads((pyodide / "boot.json").read_text())
    hashes["snapshot.bin.zst"] = hashlib.sha256(data).hexdigest()
    page.route("**/boot.json", lambda r: r.fulfill(status=200, body=json.dumps(hashes),
                                                    headers={"content-type": "application/json"}))
    page.route("**/snapshot.bin.zst", lambda r: r.fulfill(status=200, body=zstandard.compress(bytes(data), 1),
                                                          headers={"content-type": "application/octet-stream"}))
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert not restored(page)
    if "snapshot.bin.zst" not in requested:
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")
    assert snapshot_judgement(page) == "false"  # this browser cannot use it: a later visit does not download it


def test_python_restored_from_the_snapshot_has_numpy_and_the_widgets_already_imported(site, page):
    site.open(ARTICLE["en"])
    if not restored(page):
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    # Imported before the snapshot was taken: their modules' code objects were never compiled
    # here, and numpy's core library answers from the address the snapshot recorded.
    probe = "import sys; [m in sys.modules for m in ('numpy', 'numpy.linalg', 'widgets.api', 'widgets.gimbals')]"
    assert worker.evaluate(f"() => pyodide.runPython({json.dumps(probe)}).toJs()") == [True] * 4
    inverse = "import numpy; numpy.linalg.inv(numpy.diag([2.0, 4.0])).tolist()"  # exact in binary
    assert worker.evaluate(f"() => pyodide.runPython({json.dumps(inverse)}).toJs()") == [[0.5, 0.0], [0.0, 0.25]]


def test_on_a_slow_link_python_initialises_instead_of_downloading_the_snapshot(site, page, context):
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    rate = 10e6 / 8  # 10 Mbit/s, where 6 MB of snapshot cost more than the CPU it saves
    cdp.send("Network.emulateNetworkConditions",
             {"offline": False, "latency": 40, "downloadThroughput": rate, "uploadThroughput": rate})
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    site.open(ARTICLE["en"])
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    assert "snapshot.bin.zst" not in requested and "numpy-files.zst" in requested
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    assert not worker.evaluate("() => ArrayBuffer.isView(pyodide._api.config._loadSnapshot)")


def set_slider(widget, name: str, value: float):
    widget.evaluate("""(w, [name, value]) => {
        const range = w.querySelector(`input[type="range"][name="${name}"]`);
        range.value = String(value);
        range.dispatchEvent(new Event("input", { bubbles: true }));
    }""", [name, value])


@pytest.mark.parametrize("death", ["uncaught error", "silent exit"])
def test_a_worker_that_dies_mid_session_is_restarted_by_the_next_input(site, page, guard, lang, death):
    guard.allow(r"boom")
    site.open(ARTICLE[lang])
    widget = page.locator('[data-widget="frame-explorer"]').first
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    # An error thrown in the worker reaches the page's onerror; self.close() ends it with no event.
    worker.evaluate("() => { setTimeout(() => { throw new Error('boom'); }); }" if death == "uncaught error"
                    else "() => { self.close(); }")
    if death == "silent exit":
        set_slider(widget, "a1", 40)  # answered by nobody: the call times out
    wait_state(page, "error")
    status, msg = engine_said(page)
    assert msg["error-crash"] in status
    assert ("计算线程" in status) == (lang == "zh")
    set_slider(widget, "a1", 50)  # the next input starts a new worker, which shows this input's numbers
    wait_state(page, "ready")
    settle(page)
    assert matrices(widget) == expected_matrices({**START, "a1": 50.0})
