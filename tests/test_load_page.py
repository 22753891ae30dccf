"""A thousand rapid inputs on every widget of the article: the last one wins, what is shown
afterwards is exactly what CPython computes for the final state, and memory stays bounded:
no PyProxy is left alive in the worker, and the page's heap does not grow."""
import pytest

from tests.pages import assert_shows, params_of, read, settle

pytestmark = pytest.mark.page
INPUTS = 1000

# Fire INPUTS input events at the widget's first slider, as fast as the page can.
HAMMER = """([index, n]) => {
  const root = document.querySelectorAll('[data-widget]')[index];
  const range = root.querySelector('input[type="range"]');  // none in a static figure
  const lo = Number(range?.min), hi = Number(range?.max), step = Number(range?.step) || 1;
  for (let i = 0; range && i < n; i++) {
    range.value = String(lo + ((i * 7 * step) % (hi - lo + step)));
    range.dispatchEvent(new Event('input', { bubbles: true }));
  }
}"""


def test_a_thousand_rapid_inputs_on_every_widget_end_in_the_cpython_state(site, page):
    page.emulate_media(reduced_motion="reduce")  # a stepper's animation jumps to its end
    site.open("/en/article/")
    widgets = page.locator("[data-widget]")
    count = widgets.count()
    assert count >= 10
    heap_before = page.evaluate("() => performance.memory.usedJSHeapSize")
    worker = next(w for w in page.workers if "widgets/worker.js" in w.url)
    # Pyodide's own bookkeeping: every PyProxy made from now on, until it is destroyed.
    worker.evaluate("() => pyodide._module.enable_pyproxy_allocation_tracing()")
    for index in range(count):
        widget = widgets.nth(index)
        page.evaluate(HAMMER, [index, INPUTS])
        settle(page)
        name = widget.get_attribute("data-widget")
        assert_shows(read(widget), name, params_of(widget), "en", f"{name} #{index}")
    assert worker.evaluate("() => pyodide._module.pyproxy_alloc_map.size") == 0, "PyProxies left alive"
    growth = page.evaluate("() => performance.memory.usedJSHeapSize") - heap_before
    assert growth < 50 * 2**20, f"page heap grew by {growth / 2**20:.1f} MiB"
