"""The site as any static host serves it: from a sub-path, under its Content-Security-Policy."""
import re
import subprocess
import sys

import pytest

from tests.conftest import wait_state
from tests.pages import ARTICLE, rendered_text
from tests.site_map import ADDRESSES, PAGES as SITE

pytestmark = [pytest.mark.page, pytest.mark.cold]
PAGES = ADDRESSES


@pytest.fixture(scope="module")
def subpath_server(built, tmp_path_factory):
    """`python -m http.server` serving a folder in which the site sits at /gimbal/."""
    site, _ = built
    top = tmp_path_factory.mktemp("host")
    (top / "gimbal").symlink_to(site, target_is_directory=True)
    proc = subprocess.Popen([sys.executable, "-u", "-m", "http.server", "0", "--bind", "127.0.0.1"],
                            cwd=top, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    port = re.search(r"port (\d+)", proc.stdout.readline()).group(1)
    yield f"http://127.0.0.1:{port}/gimbal"
    proc.terminate()
    proc.wait()
    proc.stdout.close()


@pytest.mark.parametrize("lang", ARTICLE)
def test_served_from_a_sub_path_by_plain_http_server(page, guard, subpath_server, lang):
    page.goto(subpath_server + ARTICLE[lang])
    wait_state(page, "ready")
    other = "/en/article/" if lang == "zh" else "/article/"
    page.locator(".md-header__option .md-select").hover()
    page.locator(".md-select__link", has_text="English" if lang == "zh" else "中文").click()
    page.wait_for_url(subpath_server + other)
    wait_state(page, "ready")


def test_an_old_link_is_forwarded_within_the_sub_path(page, guard, subpath_server):
    guard.allow(r"request failed: \S+/article/ net::ERR_ABORTED")  # the forwarding stops the old page's download
    page.goto(f"{subpath_server}/article/#apollo-11", wait_until="commit")
    page.wait_for_url(f"{subpath_server}{SITE['no-escape']['zh']}#apollo-11", wait_until="load")


# One visit of each page for both checks: its policy and what it blocked while the page went live
# and then showed every block, and the text a reader sees once every block is shown.
@pytest.mark.parametrize("path", PAGES)
def test_every_page_has_a_strict_csp_blocks_nothing_and_shows_no_nan_undefined_or_object(site, page, path):
    violations = []
    page.on("console", lambda m: "Content Security Policy" in m.text and violations.append(m.text))
    site.open(path)
    policy = page.locator('meta[http-equiv="Content-Security-Policy"]').get_attribute("content")
    script_src = re.search(r"script-src ([^;]+)", policy).group(1).split()
    assert "'unsafe-inline'" not in script_src and "'unsafe-eval'" not in script_src
    assert not re.search(r"https?:", policy)
    text = rendered_text(page, "body")
    for bad in ("NaN", "undefined", "[object Object]"):
        assert bad not in text
    assert violations == []


def test_a_csp_violation_is_reported_and_blocked(site, page, guard):
    guard.allow(r"Content Security Policy")
    site.open(ARTICLE["en"])
    result = page.evaluate("""() => new Promise((resolve) => {
        document.addEventListener('securitypolicyviolation',
            (e) => resolve({ blocked: e.violatedDirective, ran: window.__injected === true }), { once: true });
        const s = document.createElement('script');
        s.textContent = 'window.__injected = true';
        document.body.appendChild(s);
    })""")
    assert result == {"blocked": "script-src-elem", "ran": False}
    assert page.evaluate("() => window.__injected") is None
    off = page.evaluate("""() => fetch('http://127.0.0.2:9/x').then(() => 'fetched', e => 'refused')""")
    assert off == "refused"


def test_each_boot_file_is_downloaded_once_and_no_upstream_fallback_at_all(site, page):
    requested = []
    page.on("request", lambda r: requested.append(r.url.rsplit("/", 1)[-1]))
    site.open(ARTICLE["en"])
    boot = ["pyodide.asm.wasm.zst", "pyodide.asm.js.zst", "python_stdlib-site.zip.zst", "numpy-files.zst", "boot.json",
            "zstd-decoder.wasm", "widgets.zip"]
    assert {name: requested.count(name) for name in boot} == dict.fromkeys(boot, 1)  # the worker's requests are seen too
    assert requested.count("snapshot.bin.zst") <= 1  # fetched on a fast link only
    assert not {"pyodide.asm.wasm", "pyodide.asm.js", "python_stdlib.zip"} & set(requested)
    assert not [name for name in requested if name.endswith(".whl")]  # numpy came as files, not again as a wheel


def test_a_host_that_sends_wasm_under_another_mime_type_still_goes_live(site, page, guard):
    guard.allow(r"status of 404")
    guard.allow(r"HTTP 404")

    def octet_stream(route):
        response = route.fetch()
        route.fulfill(response=response, headers={**response.headers, "content-type": "application/octet-stream"})

    # The compressed core is compiled under the right type whatever the host says; Pyodide's own
    # file, its fallback, is compiled from its bytes.
    page.route("**/pyodide.asm.wasm.zst", lambda r: r.fulfill(status=404, body="gone"))
    page.route("**/pyodide.asm.wasm", octet_stream)
    site.open(ARTICLE["en"])
    widget = page.locator('[data-widget="frame-explorer"]').first
    assert widget.get_attribute("data-state") == "ready"
