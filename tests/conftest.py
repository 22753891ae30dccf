"""Shared fixtures: one strict build of the real site, served on 127.0.0.1 on a free port,
and a guard that fails any page test on console errors, failed or off-origin requests."""
import fcntl
import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import zstandard
from hypothesis import Phase, settings

# A loaded 2-core machine makes timings meaningless; a fixed seed keeps CI reproducible.
settings.register_profile("project", deadline=None, derandomize=True)
# mutmut runs the tests once per mutant (thousands of times) and sets MUTANT_UNDER_TEST in every
# process it starts. There each property test tries at most MUTATION_EXAMPLES examples, and one that
# fails stops at its first failing example: shrinking it (seconds per failure) would only make a
# caught mutant look like a hung one (see tests/README.md).
MUTATION_EXAMPLES = 10
UNDER_MUTMUT = "MUTANT_UNDER_TEST" in os.environ
settings.register_profile("mutation", parent=settings.get_profile("project"), max_examples=MUTATION_EXAMPLES,
                          phases=(Phase.explicit, Phase.reuse, Phase.generate))
settings.load_profile("mutation" if UNDER_MUTMUT else "project")


def pytest_collection_modifyitems(items):
    # A test's own @settings(max_examples=N) overrides any profile, so the cap is put on each test.
    if not UNDER_MUTMUT:
        return
    for item in items:
        test = getattr(getattr(item, "obj", None), "__func__", getattr(item, "obj", None))
        own = getattr(test, "_hypothesis_internal_use_settings", None)
        if own is not None and own.max_examples > MUTATION_EXAMPLES:
            test._hypothesis_internal_use_settings = settings(own, max_examples=MUTATION_EXAMPLES)


ROOT = Path(__file__).resolve().parent.parent


def unzstd(data: bytes) -> bytes:
    """A boot file's content, read by zstd's reference decoder (the zstandard package)."""
    return zstandard.ZstdDecompressor().decompress(data)


# Flags for Debian's Chromium on a machine with no network (see design notes).
CHROMIUM_FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]
READY_TIMEOUT_MS = 90_000


def build_site(dest: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(dest)],
                          cwd=ROOT, env=env, capture_output=True, text=True, encoding="utf-8")


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """The strict build of the real site: (site directory, build log). Under pytest-xdist the
    first worker to get here builds it into the run's shared folder and the others wait for it."""
    if "PYTEST_XDIST_WORKER" not in os.environ:
        dest = tmp_path_factory.mktemp("site")
        return dest, checked(build_site(dest))
    shared = tmp_path_factory.getbasetemp().parent  # this run's folder, above each worker's own
    with open(shared / "site.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        dest, log = shared / "site", shared / "site.log"
        if not log.exists():
            log.write_text(checked(build_site(dest)), encoding="utf-8")
        return dest, log.read_text(encoding="utf-8")


def checked(run: subprocess.CompletedProcess) -> str:
    assert run.returncode == 0, f"mkdocs build --strict failed:\n{run.stderr}"
    return run.stderr


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def server(built):
    """Base URL of the built site, served on a port the OS picks."""
    site, _ = built
    handler = functools.partial(QuietHandler, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="session")
def browser_type_launch_args(browser_type_launch_args):
    # Debian's Chromium when it is on PATH, else the browser Playwright manages.
    args = {**browser_type_launch_args, "args": CHROMIUM_FLAGS}
    if shutil.which("chromium"):
        args["executable_path"] = shutil.which("chromium")
    return args


# Reached by a navigation at the end of each test in a shared context, to clear the origin's
# localStorage: a small file of the site that runs no script.
STORAGE_PAGE = "/sitemap.xml"


@pytest.fixture(scope="session")
def shared_contexts(browser):
    """One browser context per set of context options, kept for the worker's whole run: its HTTP
    cache and the site's boot cache make each later page boot Python warm (see `context`)."""
    kept = {}
    yield kept
    for context in kept.values():
        context.close()


def reset(context, origin: str):
    """Leave a shared context as a new one would be, but for its caches: no page, route, cookie,
    permission or localStorage entry of the test before (test_shared_context_page.py checks it)."""
    for page in context.pages:
        page.close()
    context.unroute_all(behavior="ignoreErrors")
    context.clear_cookies()
    context.clear_permissions()
    page = context.new_page()
    page.goto(origin + STORAGE_PAGE)
    page.evaluate("() => localStorage.clear()")
    page.close()


def shared(shared_contexts, browser, args: dict):
    """The worker's shared context for these context options, made on first use."""
    key = json.dumps(args, sort_keys=True, default=str)
    if key not in shared_contexts:
        shared_contexts[key] = browser.new_context(**args)
    return shared_contexts[key]


@pytest.fixture
def context(request, new_context, shared_contexts, browser, browser_context_args, server):
    """The test's browser context. A test or module marked `cold` gets a new one, as a reader's first
    visit does (nothing cached: its boot, its routes of boot files and the boot cache are what it
    checks); every other test shares one with the tests before it on this worker, reset after each."""
    if request.node.get_closest_marker("cold"):
        yield new_context()
        return
    context = shared(shared_contexts, browser, browser_context_args)
    yield context
    reset(context, server)


OFF_ORIGIN = re.compile(r"^(?!http://127\.0\.0\.1[:/])")


class Guard:
    """Everything a page did that a test did not expect: console errors, page errors,
    failed requests, HTTP errors and requests that leave 127.0.0.1."""

    def __init__(self):
        self.problems = []
        self.allowed = []

    def allow(self, pattern: str):
        self.allowed.append(re.compile(pattern))

    def note(self, text: str):
        if not any(p.search(text) for p in self.allowed):
            self.problems.append(text)


def watch(context, page) -> Guard:
    """A guard on everything the page does, and on every request of the context that leaves 127.0.0.1."""
    g = Guard()

    def refuse(r):
        g.note(f"off-origin request: {r.request.url}")
        r.abort()

    # Matched by a regular expression in Playwright's driver, so the site's own requests never
    # make the round trip to Python that a catch-all route costs each of them.
    context.route(OFF_ORIGIN, refuse)
    page.on("console", lambda m: m.type == "error" and g.note(f"console error: {m.text}"))
    page.on("pageerror", lambda e: g.note(f"page error: {e}"))
    page.on("requestfailed", lambda r: g.note(f"request failed: {r.url} {r.failure}"))
    page.on("response", lambda r: r.status >= 400 and g.note(f"HTTP {r.status}: {r.url}"))
    return g


@pytest.fixture
def guard(context, page):
    g = watch(context, page)
    yield g
    assert not g.problems, "\n".join(g.problems)


@pytest.fixture(scope="module")
def visit(shared_contexts, browser, browser_context_args, server):
    """For a module's fixture that reads pages once for several tests: visit(paths, read) opens each
    path in the worker's shared context (guarded as a test's page is), waits for its widgets to go
    live and returns {path: read(page)}. Only for reading: the tests then share what was read."""
    def run(paths, read):
        context = shared(shared_contexts, browser, browser_context_args)
        page = context.new_page()
        g = watch(context, page)
        try:
            out = {}
            for path in paths:
                page.goto(server + path)
                wait_state(page, "ready")
                out[path] = read(page)
                # Leaving while a font the reading made visible still loads would abort it (a failed request).
                page.evaluate("() => document.fonts.ready.then(() => true)")
        finally:
            reset(context, server)
        assert not g.problems, "\n".join(g.problems)
        return out
    return run


@pytest.fixture
def site(page, server, guard):
    """Open a page of the built site and wait for its widgets to reach a state."""
    class Site:
        url = server

        def open(self, path: str, state: str = "ready"):
            page.goto(server + path)
            wait_state(page, state)
            return page

    return Site()


def wait_state(page, state: str):
    page.wait_for_function(
        "s => [...document.querySelectorAll('[data-widget]')].every(w => w.dataset.state === s)",
        arg=state, timeout=READY_TIMEOUT_MS)
