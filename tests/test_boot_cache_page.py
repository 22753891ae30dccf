"""The boot cache: the files a boot downloaded and checked, kept inflated in Cache Storage under
their boot.json hash, so that the next visit downloads none of them. A damaged, stale or refused
copy costs the reader nothing: the file is downloaded again, and no error is shown."""
import hashlib

import pytest

from tests.conftest import unzstd, wait_state
from tests.pages import ARTICLE, expected_matrices, matrices, snapshot_judgement

pytestmark = [pytest.mark.page, pytest.mark.cold]
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}
# Every file the worker keeps; the snapshot only when the link was judged fast enough for it.
KEPT = ["pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "numpy-files.zst",
        "snapshot.bin.zst"]

# Resolves once the worker has stored what it downloaded (it empties its list when done).
STORED = "async () => { while (downloaded.size) await new Promise((r) => setTimeout(r, 20)); }"
CACHE_URLS = "async () => (await (await caches.open('gimbal-boot')).keys()).map((r) => r.url).sort()"
ENTRY_SHA256 = """async (url) => {
    const bytes = await (await caches.match(url)).arrayBuffer();
    return [...new Uint8Array(await crypto.subtle.digest('SHA-256', bytes))]
        .map((b) => b.toString(16).padStart(2, '0')).join('');
}"""
# One byte of a stored copy flipped, as a disk or an interrupted write might leave it.
DAMAGE = """async (url) => {
    const cache = await caches.open('gimbal-boot');
    const stored = await cache.match(url);
    const bytes = new Uint8Array(await stored.arrayBuffer());
    bytes[bytes.length >> 1] ^= 1;
    await cache.put(url, new Response(bytes, { headers: stored.headers }));
}"""
PUT = """async ([url, text]) => (await caches.open('gimbal-boot')).put(url, new Response(text))"""
DROP = """async (url) => (await caches.open('gimbal-boot')).delete(url)"""
RESTORED = "() => ArrayBuffer.isView(pyodide._api.config._loadSnapshot)"


def inflated_sha256(built, name: str) -> str:
    site, _ = built
    return hashlib.sha256(unzstd((site / "assets" / "pyodide" / name).read_bytes())).hexdigest()


def stored_url(server, built, name: str) -> str:
    """Where the boot cache keeps a file: its inflated name and the sha256 of its bytes."""
    return f"{server}/assets/pyodide/{name.removesuffix('.zst')}?sha256={inflated_sha256(built, name)}"


def judged_url(server) -> str:
    """Where the boot cache keeps whether the last visit that measured the link judged that the
    snapshot pays."""
    return f"{server}/assets/pyodide/snapshot-pays"


def worker_of(page):
    return next(w for w in page.workers if "widgets/worker.js" in w.url)


def downloads(page) -> list:
    """The names of the .zst files the page's worker requests from now on."""
    requested = []
    page.on("request", lambda r: r.url.endswith(".zst") and requested.append(r.url.rsplit("/", 1)[-1]))
    return requested


def visit(page, url: str):
    """A visit to the article: live, the numbers right, and what the worker downloaded stored."""
    page.goto(url)
    wait_state(page, "ready")
    assert matrices(page.locator('[data-widget="frame-explorer"]').first) == expected_matrices(START)
    worker_of(page).evaluate(STORED)


def test_a_revisit_downloads_none_of_the_files_the_first_visit_kept(site, page, server, built):
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert set(KEPT[:4]) <= set(first)  # the snapshot too, if the link was judged fast
    kept = page.evaluate(CACHE_URLS)
    assert kept == sorted([stored_url(server, built, name) for name in first] + [judged_url(server)])
    for url in set(kept) - {judged_url(server)}:  # the bytes as the worker used them, after decompression
        assert page.evaluate(ENTRY_SHA256, url) == url.rsplit("=", 1)[1]
    assert snapshot_judgement(page) == str("snapshot.bin.zst" in first).lower()
    again = downloads(page)
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    visit(page, server + ARTICLE["zh"])
    assert again == []
    assert "zstd-decoder.wasm" not in requested  # nothing to decode, so no decoder either
    assert worker_of(page).evaluate(RESTORED) == ("snapshot.bin.zst" in first)  # kept: used whatever the link


@pytest.mark.parametrize("name", KEPT)
def test_a_damaged_copy_is_dropped_and_the_reader_sees_no_error(site, page, server, built, name):
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    if name not in first:
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")
    url = stored_url(server, built, name)
    page.evaluate(DAMAGE, url)
    assert page.evaluate(ENTRY_SHA256, url) != inflated_sha256(built, name)
    again = downloads(page)
    visit(page, server + ARTICLE["en"])  # the guard fails the test on any console error
    assert again == [name]  # only the damaged file, downloaded again and kept again
    assert page.evaluate(ENTRY_SHA256, url) == inflated_sha256(built, name)
    # Python restored from the snapshot: for the snapshot itself, the downloaded one (this visit's
    # glue was local, so it went by the first visit's judgement of the link).
    assert worker_of(page).evaluate(RESTORED)


def test_a_reader_who_left_before_the_snapshot_was_kept_is_given_it_on_the_next_visit(site, page, server, built):
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    if "snapshot.bin.zst" not in first:
        pytest.skip("the link to this machine was judged too slow for the snapshot (a loaded machine)")
    url = stored_url(server, built, "snapshot.bin.zst")
    page.evaluate(DROP, url)  # every other file kept: the tab closed while the snapshot was being written
    again = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert again == ["snapshot.bin.zst"]
    assert worker_of(page).evaluate(RESTORED)
    assert page.evaluate(ENTRY_SHA256, url) == inflated_sha256(built, "snapshot.bin.zst")


def throttle(context, page, mbit: float):
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    rate = mbit * 1e6 / 8
    cdp.send("Network.emulateNetworkConditions",
             {"offline": False, "latency": 40, "downloadThroughput": rate, "uploadThroughput": rate})
    return cdp


def test_a_fast_link_is_given_the_snapshot(site, page, context, server):
    throttle(context, page, 100)  # well above the 20 Mbit/s the snapshot pays from
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert "snapshot.bin.zst" in first
    assert snapshot_judgement(page) == "true"
    assert worker_of(page).evaluate(RESTORED)


def test_a_link_judged_slow_is_remembered_by_a_visit_that_cannot_judge_it(site, page, context, server):
    cdp = throttle(context, page, 10)  # 10 Mbit/s: the snapshot does not pay
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert "snapshot.bin.zst" not in first
    assert snapshot_judgement(page) == "false"
    # Unthrottled now, but the glue comes from the boot cache, so this visit cannot see the link.
    cdp.send("Network.emulateNetworkConditions",
             {"offline": False, "latency": 0, "downloadThroughput": -1, "uploadThroughput": -1})
    again = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert again == []
    assert not worker_of(page).evaluate(RESTORED)


def test_copies_from_another_build_are_dropped(site, page, server, built):
    page.goto(server + "/assets/pyodide/boot.json")  # the same origin, and no script of its own
    stale_core = f"{server}/assets/pyodide/pyodide.asm.wasm?sha256={'0' * 64}"
    gone_file = f"{server}/assets/pyodide/a-file-of-an-older-build.bin?sha256={'1' * 64}"
    page.evaluate(PUT, [stale_core, "not this build's core"])
    page.evaluate(PUT, [gone_file, "no longer in boot.json"])
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert "pyodide.asm.wasm.zst" in first
    kept = sorted([stored_url(server, built, name) for name in first] + [judged_url(server)])
    assert page.evaluate(CACHE_URLS) == kept


def worker_starting_with(page, script: str):
    """The worker, with `script` run before its own code (what a browser would differ in)."""
    def answer(route):
        body = script + "\n" + route.fetch().text()
        route.fulfill(status=200, body=body, headers={"content-type": "text/javascript"})
    page.route("**/widgets/worker.js", answer)


def test_storage_that_refuses_only_costs_the_next_visit_its_head_start(site, page, server):
    # Storage that is full (or refused by the browser's settings) rejects every put.
    worker_starting_with(page, "Cache.prototype.put = () => Promise.reject("
                               "new DOMException('full', 'QuotaExceededError'));")
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert set(KEPT[:4]) <= set(first)
    assert page.evaluate(CACHE_URLS) == []
    again = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert set(KEPT[:4]) <= set(again)


def test_without_cache_storage_every_visit_downloads(site, page, server):
    # Cache Storage exists only in a secure context: on a plain-http host that is not localhost,
    # the worker has no `caches` at all.
    worker_starting_with(page, "Object.defineProperty(self, 'caches', { value: undefined });")
    for _ in range(2):
        requested = downloads(page)
        visit(page, server + ARTICLE["en"])
        assert set(KEPT[:4]) <= set(requested)
    assert page.evaluate(CACHE_URLS) == []


def test_without_boot_json_the_kept_copies_wait_for_a_visit_that_can_check_them(site, page, guard, server):
    guard.allow(r"status of 404")
    guard.allow(r"HTTP 404")
    first = downloads(page)
    visit(page, server + ARTICLE["en"])
    kept = page.evaluate(CACHE_URLS)
    page.route("**/boot.json", lambda r: r.fulfill(status=404, body="gone"))
    unchecked = []
    page.on("request", lambda r: unchecked.append(r.url.rsplit("/", 1)[-1]))
    visit(page, server + ARTICLE["en"])  # nothing can be checked: Pyodide's own files are used
    assert {"pyodide.asm.wasm", "pyodide.asm.js", "python_stdlib.zip"} <= set(unchecked)
    assert page.evaluate(CACHE_URLS) == kept
    page.unroute("**/boot.json")
    again = downloads(page)
    visit(page, server + ARTICLE["en"])
    assert again == [] and set(KEPT[:4]) <= set(first)
