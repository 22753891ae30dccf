"""A reader whose browser asks to save data (navigator.connection.saveData): the article moves
no Python byte until a widget is touched; that widget then says Python is starting, and the
value the reader set is shown once Python is live; the page's one status says each step."""
import pytest

from tests.conftest import wait_state
from tests.pages import ARTICLE, engine_said, expected_matrices, matrices, settle

pytestmark = [pytest.mark.page, pytest.mark.cold]
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}
CONNECTION = "Object.defineProperty(Navigator.prototype, 'connection', { get: () => ({ saveData: %s }) });"
# Every state of the first frame explorer, with what the page's status says, in order.
RECORD = """() => {
  const root = document.querySelector('[data-widget="frame-explorer"]');
  const status = document.querySelector('[data-role="engine"] [data-role="status"]');
  window.__seen = [];
  const seen = new MutationObserver(() => {
    const now = [root.dataset.state, status.textContent];
    const last = __seen[__seen.length - 1];
    if (!last || last[0] !== now[0] || last[1] !== now[1]) __seen.push(now);
  });
  for (const el of [root, status.parentElement]) {
    seen.observe(el, { subtree: true, attributes: true, childList: true, characterData: true });
  }
}"""


def python_requests(requested):
    return [url for url in requested if "/assets/pyodide/" in url or "widgets/worker.js" in url or "boot.js" in url]


@pytest.mark.parametrize("lang", ARTICLE)
def test_under_save_data_python_starts_at_the_first_touch_and_keeps_the_value_set(site, page, lang):
    requested = []
    page.on("request", lambda r: requested.append(r.url))
    page.add_init_script(CONNECTION % "true")
    page.goto(site.url + ARTICLE[lang], wait_until="networkidle")
    widget = page.locator('[data-widget="frame-explorer"]').first
    # The async runtime may attach after the network is idle on a loaded machine: wait for its word.
    page.wait_for_function("() => document.querySelector('[data-role=\"engine\"]').dataset.state === 'static' &&"
                           " JSON.parse(document.querySelector('[data-role=\"engine\"]').dataset.messages)['status-save-data'] ==="
                           " document.querySelector('[data-role=\"engine\"] [data-role=\"status\"]').textContent")
    status, msg = engine_said(page)
    assert python_requests(requested) == []
    states = page.evaluate("() => [...document.querySelectorAll('[data-widget]')].map(w => w.dataset.state)")
    assert set(states) == {"static"}
    assert status == msg["status-save-data"]
    assert ("省流量" in msg["status-save-data"]) == (lang == "zh")
    assert matrices(widget) == expected_matrices(START)

    page.evaluate(RECORD)
    widget.locator('input[type="number"][name="a1"]').fill("50")  # typed while Python is not there yet
    wait_state(page, "ready")
    settle(page)
    assert matrices(widget) == expected_matrices({**START, "a1": 50.0})
    seen = page.evaluate("() => __seen")
    assert ["loading", msg["status-loading"]] in seen
    assert seen[-1] == ["ready", msg["status-ready"]]
    assert python_requests(requested)


def test_without_save_data_python_starts_with_no_touch(site, page):
    requested = []
    page.on("request", lambda r: requested.append(r.url))
    page.add_init_script(CONNECTION % "false")
    site.open(ARTICLE["en"])  # every widget goes live by itself
    assert any(url.endswith("/pyodide.asm.wasm.zst") for url in requested)

