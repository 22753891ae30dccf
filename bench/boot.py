"""Boot and update benchmark: the built site against a naive Pyodide page, in one run.

Usage: .venv/bin/python bench/boot.py [--runs N] [--link-runs M] [--links 10,40] [--hosts plain,gzip]
       [--no-local] [--no-phone] [--no-pages]   (make bench)
Prints a table of median / min / max over N runs, and each figure's ratio to the naive page;
then every page's HTML size, element count, longest task and blocking time while it loads, cold
at 1x CPU, each beside its budget (tests/budgets.py), and the next page's boot after the article.
The naive page (bench/naive.html) loads Pyodide on the main thread, then numpy, then makes
the same widgets.api call; both are served by the same local server.
First-visit rows: an empty cache over a throttled link (DevTools network emulation, 40 ms
latency, which also throttles the worker's requests), M runs each, from two hosts: one that
sends no Content-Encoding, and one that gzips every response whose request asks for it; the
phone row adds a 4x CPU slowdown at 10 Mbit/s.
"""
import argparse
import functools
import gzip
import http.server
import os
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from tests.budgets import ELEMENTS, HTML_BYTES, weigh  # noqa: E402
from tests.conftest import CHROMIUM_FLAGS, build_site  # noqa: E402
from tests.site_map import ORDER, PAGES, WIDGET_PAGES  # noqa: E402

WIDGET_PAGE, TEXT_PAGE, NAIVE_PAGE = "/article/", "/", "/bench-naive/"
# The companion pages with widgets, whose first visits are weighed against the naive page too.
COMPANION_WIDGET_PAGES = [PAGES[name]["zh"] for name in WIDGET_PAGES if name != "article"]
LONGEST_TASK_MS, BLOCKING_MS = 100, 150  # per-page budgets while loading (issue #28)
READY_TIMEOUT_MS = 120_000
DRAG_HZ, DRAG_SECONDS, SINGLE_INPUTS = 60, 2, 30
REVISIT_AFTER_MS = 3000  # time for the browser to write its code caches after a first visit
LATENCY_MS, PHONE_CPU, PHONE_MBIT = 40, 4, 10
FIRST_VISIT_TIMEOUT_MS = 300_000

# Installed before any page script: when each widget turned ready, and every long task.
PROBE = """
window.__bench = { ready: [], longtasks: [], fcp: null, shift: 0 };
new PerformanceObserver((list) => {
  for (const e of list.getEntries()) if (!e.hadRecentInput) __bench.shift += e.value;
}).observe({ type: "layout-shift", buffered: true });
new PerformanceObserver((list) => {
  for (const e of list.getEntries()) if (e.name === "first-contentful-paint") __bench.fcp = e.startTime;
}).observe({ type: "paint", buffered: true });
new PerformanceObserver((list) => {
  for (const e of list.getEntries()) __bench.longtasks.push([e.startTime, e.duration]);
}).observe({ type: "longtask", buffered: true });
new MutationObserver(() => {
  for (const w of document.querySelectorAll("[data-widget]")) {
    if (w.dataset.state === "ready" && !w.__benchReady) {
      w.__benchReady = true;
      __bench.ready.push(performance.now());
    }
  }
}).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-state"] });
"""

# One input on the a1 slider, resolved with [time to DOM update, time to the next frame].
INPUT_ONE = """
(value) => new Promise((resolve) => {
  const root = document.querySelector('[data-widget="frame-explorer"], [data-widget="naive"]');
  const range = root.querySelector('input[type="range"][name="a1"]');
  const cell = root.querySelector('[data-matrix="E"] [data-cell="4"]');
  const t0 = performance.now();
  const mo = new MutationObserver(() => {
    mo.disconnect();
    const t1 = performance.now();
    requestAnimationFrame(() => resolve([t1 - t0, performance.now() - t0]));
  });
  mo.observe(cell, { childList: true, characterData: true, subtree: true });
  range.value = String(value);
  range.dispatchEvent(new Event("input", { bubbles: true }));
})
"""

# A slider dragged at `hz` for `seconds`: each input's latency to the next DOM update, and
# the backlog from the last input to the final state on screen.
DRAG = """
([hz, seconds]) => new Promise((resolve) => {
  const root = document.querySelector('[data-widget="frame-explorer"], [data-widget="naive"]');
  const range = root.querySelector('input[type="range"][name="a1"]');
  const cell = root.querySelector('[data-matrix="E"] [data-cell="4"]');
  const waiting = [], latencies = [];
  let painted = 0;  // the frame after the latest DOM update
  new MutationObserver(() => {
    const now = performance.now();
    while (waiting.length) latencies.push(now - waiting.shift());
    requestAnimationFrame(() => { painted = performance.now(); });
  }).observe(cell, { childList: true, characterData: true, subtree: true });
  const total = hz * seconds;
  let sent = 0;
  const tick = () => {
    range.value = String(-170 + (sent * 3) % 340);
    waiting.push(performance.now());
    range.dispatchEvent(new Event("input", { bubbles: true }));
    if (++sent < total) return setTimeout(tick, 1000 / hz);
    const last = performance.now();
    const settle = () => {
      if (root.getAttribute("aria-busy") === "true" || waiting.length || painted < last) return requestAnimationFrame(settle);
      requestAnimationFrame(() => resolve({ latencies, backlog: painted - last }));
    };
    settle();
  };
  tick();
})
"""


class Counting(http.server.SimpleHTTPRequestHandler):
    """A static host: cacheable for 10 minutes, like GitHub Pages; counts every body sent."""
    served = []

    def end_headers(self):
        self.send_header("Cache-Control", "public, max-age=600")
        super().end_headers()

    def copyfile(self, source, outputfile):
        self.send_body(source.read(), outputfile)

    def send_body(self, data, outputfile):
        self.served.append(len(data))
        try:
            outputfile.write(data)
        except (BrokenPipeError, ConnectionResetError):
            pass  # a tab closed while it was still downloading (before a revisit)

    def log_message(self, *args):
        pass


class Gzipping(Counting):
    """A host that gzips (level 6, like nginx's gzip on) every file whose request accepts it."""
    served = []
    cache = {}

    def do_GET(self):
        path = self.translate_path(self.path)
        if os.path.isdir(path) and self.path.split("?")[0].endswith("/"):
            path = os.path.join(path, "index.html")
        if "gzip" not in self.headers.get("Accept-Encoding", "") or not os.path.isfile(path):
            return super().do_GET()
        if path not in self.cache:
            with open(path, "rb") as f:
                self.cache[path] = gzip.compress(f.read(), 6)
        body = self.cache[path]
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", "gzip")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.send_body(body, self.wfile)


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def all_ready(page):
    page.wait_for_function("() => document.querySelectorAll('[data-widget]').length === __bench.ready.length",
                           timeout=READY_TIMEOUT_MS)


def load(context, url, visit):
    """Navigation-relative times: first paint, first widget ready, all ready; long tasks.
    visit: "cold" (an empty cache), "warm" (the same tab loads the page again), or "revisit"
    (a new tab, a while after a first visit, in a profile on disk: its code caches are kept)."""
    context.add_init_script(PROBE)
    page = context.new_page()
    if visit != "cold":
        page.goto(url)
        all_ready(page)
    if visit == "revisit":
        page.wait_for_timeout(REVISIT_AFTER_MS)
        page.close()
        page = context.new_page()
    page.goto(url)
    all_ready(page)
    page.wait_for_function("() => __bench.fcp !== null")
    b = page.evaluate("""() => ({ ...__bench,
        prerendered: !!document.querySelector('[data-widget][data-state] [data-cell]') &&
                     document.querySelector('[data-cell]').textContent !== '' })""")
    ready = sorted(b["ready"])
    tasks = [d for start, d in b["longtasks"] if start <= ready[-1]]
    numbers = b["fcp"] if b["prerendered"] else ready[0]
    out = {"paint": numbers, "first": ready[0], "all": ready[-1],
           "longest": max(tasks, default=0.0), "tbt": sum(max(0.0, d - 50) for d in tasks),
           "shift": b["shift"]}
    return out, page


def inputs(page):
    single = [page.evaluate(INPUT_ONE, v) for v in range(-150, -150 + 10 * SINGLE_INPUTS, 10)]
    drag = page.evaluate(DRAG, [DRAG_HZ, DRAG_SECONDS])
    return {"input_dom_p50": percentile([s[0] for s in single], 0.5),
            "input_dom_p95": percentile([s[0] for s in single], 0.95),
            "input_paint_p50": percentile([s[1] for s in single], 0.5),
            "input_paint_p95": percentile([s[1] for s in single], 0.95),
            "drag_p50": percentile(drag["latencies"], 0.5),
            "drag_p95": percentile(drag["latencies"], 0.95),
            "drag_backlog": drag["backlog"]}


def serve(site, handler):
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(handler, directory=str(site)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}"


def first_visit(context, url, mbit, cpu, served):
    """An empty cache over a throttled link: ms to the first widget ready, and bytes sent."""
    context.add_init_script(PROBE)
    page = context.new_page()
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    rate = mbit * 1e6 / 8
    cdp.send("Network.emulateNetworkConditions",
             {"offline": False, "latency": LATENCY_MS, "downloadThroughput": rate, "uploadThroughput": rate})
    if cpu > 1:
        cdp.send("Emulation.setCPUThrottlingRate", {"rate": cpu})
    served.clear()
    page.goto(url, wait_until="commit")
    page.wait_for_function("() => __bench.ready.length > 0", timeout=FIRST_VISIT_TIMEOUT_MS, polling=100)
    return min(page.evaluate("() => __bench.ready")), sum(served)


def local_rows(p, launch, base, runs, add):
    """Localhost: cold, warm and revisit loads, long tasks and input latency, N runs."""
    browser = p.chromium.launch(**launch)
    for _ in range(runs):
        for who, path in (("site", WIDGET_PAGE), ("naive", NAIVE_PAGE)):
            for visit in ("cold", "warm", "revisit"):
                # Playwright's contexts are incognito, with no code cache: a revisit needs a real profile.
                profile = tempfile.mkdtemp(prefix="gimbal-profile-") if visit == "revisit" else None
                context = p.chromium.launch_persistent_context(profile, **launch) if profile else browser.new_context()
                times, page = load(context, base + path, visit)
                for key in ("paint", "first", "all"):
                    add(f"{visit} {key}", who, times[key])
                if visit == "cold":
                    add("boot longest task", who, times["longest"])
                    add("boot total blocking", who, times["tbt"])
                    add("boot layout shift", who, times["shift"])
                    for key, value in inputs(page).items():
                        add(key, who, value)
                context.close()
                if profile:
                    shutil.rmtree(profile)
    browser.close()


def page_load(context, url):
    """A cold load at 1x CPU: the longest main-thread task and the total blocking time from the
    navigation until the page has loaded and every widget it has is live."""
    context.add_init_script(PROBE)
    page = context.new_page()
    page.goto(url, wait_until="load")
    all_ready(page)
    page.wait_for_timeout(200)  # a task still running at the last widget's ready is reported when it ends
    b = page.evaluate("() => ({ ...__bench, loaded: performance.timing.loadEventEnd - performance.timing.navigationStart })")
    until = max([b["loaded"], *b["ready"]])
    tasks = [d for start, d in b["longtasks"] if start <= until]
    return max(tasks, default=0.0), sum(max(0.0, d - 50) for d in tasks)


def page_rows(p, launch, base, site, runs, add):
    """Every page in both languages, cold: its weight, longest task and blocking time."""
    browser = p.chromium.launch(**launch)
    for _ in range(runs):
        for name in ORDER:
            for lang in ("zh", "en"):
                path = PAGES[name][lang]
                context = browser.new_context()
                longest, blocking = page_load(context, base + path)
                context.close()
                add(("longest", path), name, longest)
                add(("blocking", path), name, blocking)
    for name in ORDER:
        for lang in ("zh", "en"):
            size, elements = weigh(site / PAGES[name][lang].lstrip("/") / "index.html")
            add(("weight", PAGES[name][lang]), name, (size, elements))
    browser.close()


def next_page_rows(p, launch, base, runs, add):
    """The reader goes on from the article to the next page by its footer link: how soon that
    page's first widget is live, against the same page opened cold in a new context."""
    browser = p.chromium.launch(**launch)
    path = PAGES[WIDGET_PAGES[1]]["zh"]
    for _ in range(runs):
        context = browser.new_context()
        context.add_init_script(PROBE)
        page = context.new_page()
        page.goto(base + WIDGET_PAGE)
        all_ready(page)
        with page.expect_navigation(wait_until="load"):
            page.click("a.md-footer__link--next")
        assert page.url.endswith(path), page.url
        all_ready(page)
        add(("next", path), "followed", min(page.evaluate("() => __bench.ready")))
        context.close()
        context = browser.new_context()
        times, page = load(context, base + path, "cold")
        add(("next", path), "cold", times["first"])
        context.close()
    browser.close()


def link_rows(p, launch, hosts, links, phone, runs, add):
    """First visits over throttled links, per host, site and naive page alternating."""
    browser = p.chromium.launch(**launch)
    conditions = [(f"{mbit} Mbit/s", mbit, 1) for mbit in links]
    if phone:
        conditions.append((f"phone: {PHONE_CPU}x CPU, {PHONE_MBIT} Mbit/s", PHONE_MBIT, PHONE_CPU))
    for _ in range(runs):
        for host, (base, served) in hosts.items():
            for label, mbit, cpu in conditions:
                key = f"first visit {label}, {host} host (ms)"
                for who, path in (("site", WIDGET_PAGE), ("naive", NAIVE_PAGE)):
                    context = browser.new_context()
                    ms, sent = first_visit(context, base + path, mbit, cpu, served)
                    context.close()
                    add(key, who, ms)
                    if cpu == 1 and mbit == links[0]:
                        add(f"bytes on the wire, first visit, {host} host", who, sent)
                if cpu == 1:  # each companion page with widgets, against this run's naive page
                    for path in COMPANION_WIDGET_PAGES:
                        context = browser.new_context()
                        add(f"{key}, {path}", "site", first_visit(context, base + path, mbit, cpu, served)[0])
                        context.close()
                        add(f"{key}, {path}", "naive", ms)
            context = browser.new_context()
            served.clear()
            context.new_page().goto(base + TEXT_PAGE, wait_until="load")
            context.close()
            add(f"bytes on the wire, text-only page, {host} host", "site", sum(served))
    browser.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="localhost runs")
    parser.add_argument("--link-runs", type=int, default=3, help="runs of each throttled first visit")
    parser.add_argument("--links", default="10,40", help="link speeds in Mbit/s, comma-separated")
    parser.add_argument("--hosts", default="plain,gzip", help="plain (no Content-Encoding) and/or gzip")
    parser.add_argument("--no-local", action="store_true", help="skip the localhost rows")
    parser.add_argument("--no-phone", action="store_true", help="skip the phone row")
    parser.add_argument("--no-pages", action="store_true", help="skip the per-page and next-page rows")
    args = parser.parse_args()

    site = Path(tempfile.mkdtemp(prefix="gimbal-bench-"))
    builds = []
    for _ in range(min(args.runs, 3)):
        t0 = time.perf_counter()
        run = build_site(site)
        builds.append(time.perf_counter() - t0)
        if run.returncode:
            sys.exit(run.stderr)
    (site / "bench-naive").mkdir()
    for name in ("naive.html", "naive.js"):
        shutil.copy2(ROOT / "bench" / name, site / "bench-naive" / name.replace("naive.html", "index.html"))

    handlers = {"plain": Counting, "gzip": Gzipping}
    servers = {host: serve(site, handlers[host]) for host in args.hosts.split(",")}
    hosts = {host: (base, handlers[host].served) for host, (_, base) in servers.items()}
    rows = {}  # (figure, page) -> list of values
    add = lambda key, who, v: rows.setdefault((key, who), []).append(v)
    with sync_playwright() as p:
        exe = shutil.which("chromium")
        launch = {"executable_path": exe, "args": CHROMIUM_FLAGS} if exe else {}
        local = next(iter(hosts.values()))[0]
        if not args.no_local:
            local_rows(p, launch, local, args.runs, add)
        if not args.no_pages:
            page_rows(p, launch, local, site, args.runs, add)
            next_page_rows(p, launch, local, args.runs, add)
        if args.link_runs:
            links = [int(x) for x in args.links.split(",")]
            link_rows(p, launch, hosts, links, not args.no_phone, args.link_runs, add)
    for httpd, _ in servers.values():
        httpd.shutdown()
        httpd.server_close()
    shutil.rmtree(site)
    report(rows, args, builds)


LABELS = {
    "cold paint": "cold: first paint of the numbers (ms)", "cold first": "cold: first widget ready (ms)",
    "cold all": "cold: all widgets ready (ms)", "warm paint": "warm: first paint of the numbers (ms)",
    "warm first": "warm: first widget ready (ms)", "warm all": "warm: all widgets ready (ms)",
    "revisit paint": "revisit, new tab: first paint of the numbers (ms)",
    "revisit first": "revisit, new tab: first widget ready (ms)", "revisit all": "revisit, new tab: all widgets ready (ms)",
    "boot longest task": "boot: longest main-thread task (ms)", "boot total blocking": "boot: total blocking time (ms)",
    "boot layout shift": "boot: cumulative layout shift, until all ready",
    "input_dom_p50": "input -> DOM update, p50 (ms)", "input_dom_p95": "input -> DOM update, p95 (ms)",
    "input_paint_p50": "input -> next frame, p50 (ms)", "input_paint_p95": "input -> next frame, p95 (ms)",
    "drag_p50": "drag 60/s: input -> DOM update, p50 (ms)", "drag_p95": "drag 60/s: input -> DOM update, p95 (ms)",
    "drag_backlog": "drag 60/s: last input -> final state painted (ms)",
}


def report(rows, args, builds):
    print(f"Benchmark: localhost {args.runs} runs, first visits {args.link_runs} runs each (median / min / max), "
          f"site {WIDGET_PAGE} vs naive page, same server and run; first visits at {LATENCY_MS} ms latency")
    head = f"{'figure':60} {'site median':>12} {'min':>10} {'max':>10} {'naive median':>13} {'ratio':>7}"
    print(head)
    print("-" * len(head))
    link_keys = [key for key, who in rows if who == "site" and key not in LABELS]
    for key in [k for k in LABELS if (k, "site") in rows] + list(dict.fromkeys(link_keys)):
        site = rows[(key, "site")]
        naive = rows.get((key, "naive"))
        med = statistics.median(site)
        places = 4 if key == "boot layout shift" else 1  # a layout-shift score is a fraction
        label = LABELS.get(key, key)
        if key.startswith("bytes"):
            site, med, places = [v / 1e6 for v in site], med / 1e6, 2
            naive = [v / 1e6 for v in naive] if naive else None
            label += " (MB)"
        ratio = f"{med / statistics.median(naive):.2f}" if naive and statistics.median(naive) else "-"
        nmed = f"{statistics.median(naive):.{places}f}" if naive else "-"
        print(f"{label:60} {med:12.{places}f} {min(site):10.{places}f} {max(site):10.{places}f} {nmed:>13} {ratio:>7}")
    print(f"{'build time, mkdocs build --strict (s), N=' + str(len(builds)):60} {statistics.median(builds):12.2f}"
          f" {min(builds):10.2f} {max(builds):10.2f} {'-':>13} {'-':>7}")
    if not args.no_pages:
        report_pages(rows, args)


def report_pages(rows, args):
    print(f"\nEvery page, cold at 1x CPU, median of {args.runs} (budget in brackets; 'over' marks a figure past it)")
    head = (f"{'page':22} {'HTML kB':>16} {'elements':>18} {'longest task (ms)':>20} {'blocking (ms)':>16}")
    print(head)
    print("-" * len(head))
    mark = lambda value, most: "" if value <= most else " over"
    for name in ORDER:
        for lang in ("zh", "en"):
            path = PAGES[name][lang]
            (size, elements), = rows[(("weight", path), name)]
            longest = statistics.median(rows[(("longest", path), name)])
            blocking = statistics.median(rows[(("blocking", path), name)])
            most_bytes, most_elements = HTML_BYTES, ELEMENTS
            print(f"{path:22} {size / 1e3:7.0f} ({most_bytes / 1e3:3.0f}){mark(size, most_bytes):5}"
                  f" {elements:7,} ({most_elements:,}){mark(elements, most_elements):5}"
                  f" {longest:8.1f} ({LONGEST_TASK_MS}){mark(longest, LONGEST_TASK_MS):5}"
                  f" {blocking:7.1f} ({BLOCKING_MS}){mark(blocking, BLOCKING_MS):5}")
    for figure, who in list(rows):
        if isinstance(figure, tuple) and figure[0] == "next" and who == "followed":
            path = figure[1]
            followed, cold = statistics.median(rows[(figure, who)]), statistics.median(rows[(figure, "cold")])
            print(f"\nnext page {path}, reached by the article's next link: first widget ready in {followed:.0f} ms "
                  f"(median; opened cold in a new context: {cold:.0f} ms; ratio {followed / cold:.2f})")


if __name__ == "__main__":
    main()
