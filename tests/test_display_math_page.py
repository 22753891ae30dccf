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


# A matrix readout's cells and a typeset matrix's numbers: the family the browser drew each with,
# and each minus sign's advance in ems of its own font size.
MINUS = """() => {
  const advance = (node, at) => {
    const r = document.createRange(); r.setStart(node, at); r.setEnd(node, at + 1);
    return r.getBoundingClientRect().width / parseFloat(getComputedStyle(node.parentElement).fontSize);
  };
  const cell = [...document.querySelectorAll('[data-widget="frame-explorer"] table.gl-matrix td')].find(td => td.textContent.startsWith('-'));
  const mo = [...document.querySelectorAll('.md-typeset math mo')].find(mo => mo.textContent === '−');
  return {cell: cell.textContent, readout: advance(cell.firstChild, 0), typeset: advance(mo.firstChild, 0),
          hyphen: (() => { const s = document.createElement('span'); s.textContent = '-'; mo.closest('p, div').append(s);
                          const a = advance(s.firstChild, 0); s.remove(); return a; })()};
}"""


def drawn_family(cdp, selector: str) -> str:
    root = cdp.send("DOM.getDocument")["root"]["nodeId"]
    node = cdp.send("DOM.querySelector", {"nodeId": root, "selector": selector})["nodeId"]
    return cdp.send("CSS.getPlatformFontsForNode", {"nodeId": node})["fonts"][0]["familyName"]


@pytest.mark.parametrize("lang", ARTICLE)
def test_matrix_readouts_are_set_in_the_typeset_matrices_font_with_their_minus_sign(site, page, lang):
    site.open(ARTICLE[lang] + "#frame-explorer-1")
    show_every_block(page)
    page.evaluate("() => document.fonts.ready")
    cdp = page.context.new_cdp_session(page)
    cdp.send("DOM.enable")
    cdp.send("CSS.enable")
    readout = drawn_family(cdp, '[data-widget="frame-explorer"] table.gl-matrix td')
    assert readout == drawn_family(cdp, ".md-typeset math mn") == "STIX Two Math"
    minus = page.evaluate(MINUS)
    assert minus["cell"] == "-0.5000"  # R1 = Rx(30°): −sin 30°, its text ASCII, so a copied cell reads as a number
    # Drawn as the formulas' minus sign, which is wider than a hyphen (0.57 em against 0.33 em in STIX Two).
    assert minus["readout"] == pytest.approx(minus["typeset"], rel=0.02)
    assert minus["hyphen"] < 0.8 * minus["typeset"]
