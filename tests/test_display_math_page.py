"""No display equation scrolls sideways on a desktop: each fits the text column (phones may scroll);
and a display equation is a tab stop only where it scrolls."""
import contextlib

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from tests.pages import ARTICLE, show_every_block

pytestmark = pytest.mark.page

# Once the page's ResizeObserver has seen every formula: those that scroll, and those that are tab stops.
STOPS = """() => {
  const all = [...document.querySelectorAll('.md-content div.arithmatex')];
  return { all: all.length, scroll: all.filter(d => d.scrollWidth > d.clientWidth + 1).length,
           wrong: all.filter(d => (d.scrollWidth > d.clientWidth + 1) !== (d.getAttribute('tabindex') === '0'))
                     .map(d => d.textContent.trim().slice(0, 40)) };
}"""


@pytest.mark.parametrize("width", [375, 1024, 1280])
@pytest.mark.parametrize("lang", ARTICLE)
def test_every_display_equation_fits_a_desktop_column_and_is_a_tab_stop_only_where_it_scrolls(site, page, lang, width):
    page.set_viewport_size({"width": width, "height": 900})
    site.open(ARTICLE[lang])
    show_every_block(page)
    with contextlib.suppress(PlaywrightTimeout):  # the observer reports a frame after layout
        page.wait_for_function(f"() => ({STOPS})().wrong.length === 0", timeout=10_000)
    stops = page.evaluate(STOPS)
    assert stops["all"] >= 18 and stops["wrong"] == [], stops
    if width < 1024:
        assert stops["scroll"] >= 1, "a phone's column is narrower than some formula: its stop is checked too"
        return
    sizes = page.evaluate("""() => [...document.querySelectorAll('.md-typeset math[display="block"]')].map(d => ({
        text: d.textContent.trim().slice(0, 60),
        scroll: d.parentElement.scrollWidth, client: d.parentElement.clientWidth, wide: d.scrollWidth }))""")
    assert len(sizes) >= 18
    assert [s for s in sizes if s["scroll"] > s["client"] or s["wide"] > s["client"]] == []
