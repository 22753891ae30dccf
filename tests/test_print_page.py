"""The article in print media, both languages: the figures, matrices and captions are printed,
the live controls and closed Python disclosures are not, a widget may break across pages instead
of leaving a hole, and the dark palette's pale colours give way to the light ones on paper."""
import pytest

from tests.pages import ARTICLE, VISIBLE, each_widget_page

pytestmark = pytest.mark.page


# What print media shows of a page, read in one call: its controls, the widgets' status lines and
# hints, the figures, matrices and captions (which are visible), and how each box may break across
# printed pages.
PRINTED = """() => { """ + VISIBLE + """
  const all = css => [...document.querySelectorAll(css)];
  const controls = all('.md-content input, .md-content select, .md-content button');
  return {
    controls: controls.length,
    shown: controls.filter(visible).map(el => el.outerHTML.slice(0, 80)),
    texts: all(".gl-widget [data-role='status'], .gl-widget .gl-hint").filter(visible).map(el => el.textContent),
    kept: Object.fromEntries(['svg:is(.gl-figure, .gl-chart)', '[data-matrix]', '.gl-widget figcaption'].map(
      kind => [kind, all(`.md-content ${kind}`).map(visible)])),
    split: all('.gl-widget, .gl-widget figure.gl-stepper').map(el => getComputedStyle(el).breakInside),
    whole: all('svg.gl-figure, svg.gl-chart, .gl-matrix-box').map(el => getComputedStyle(el).breakInside),
  };
}"""


@pytest.mark.parametrize("lang", ARTICLE)
def test_print_shows_figures_and_matrices_but_no_controls(site, page, lang):
    page.emulate_media(media="print")
    for where in each_widget_page(site, lang):
        printed = page.evaluate(PRINTED)
        assert printed["controls"] > (50 if where == "article" else 5), where
        assert printed["shown"] == [], printed["shown"][:5]
        assert printed["texts"] == [], printed["texts"]
        for kind, visible in printed["kept"].items():
            assert visible and all(visible), (where, kind)
        # Whole widgets may split between pages; only a figure or a matrix is kept in one piece.
        assert printed["split"] and set(printed["split"]) == {"auto"}, where
        assert printed["whole"] and set(printed["whole"]) == {"avoid"}, where


# The widgets' colours, as custom properties on the body (where Material's palette sets its scheme).
COLOURS = """() => Object.fromEntries(['--gl-x', '--gl-y', '--gl-z', '--gl-world', '--gl-world-text', '--gl-accent-text',
  '--gl-lock', '--gl-locked'].map(v => [v, getComputedStyle(document.body).getPropertyValue(v).trim()]))"""


@pytest.mark.parametrize("lang", ARTICLE)
def test_print_in_the_dark_palette_uses_the_light_palettes_colours_on_white_paper(site, page, lang):
    site.open(ARTICLE[lang])
    light = page.evaluate(COLOURS)
    page.evaluate("() => document.body.setAttribute('data-md-color-scheme', 'slate')")
    dark = page.evaluate(COLOURS)
    assert all(dark[v] != light[v] for v in light), (light, dark)  # the screen's dark palette differs
    page.emulate_media(media="print")
    assert page.evaluate(COLOURS) == light


@pytest.mark.parametrize("lang", ARTICLE)
def test_print_leaves_out_the_closed_python_disclosures_and_keeps_an_open_one(site, page, lang):
    site.open(ARTICLE[lang])
    disclosures = page.locator(".gl-widget details.gl-python")
    assert disclosures.count() >= 7  # one per widget of the article that shows matrices
    disclosures.first.evaluate("d => d.open = true")
    page.emulate_media(media="print")
    shown = [d.is_visible() for d in disclosures.all()]
    assert shown[0] and not any(shown[1:])
    code = disclosures.first.locator("code")
    assert code.is_visible() and "import numpy" in code.text_content()
