"""A control never moves under the reader's pointer or finger: stepping a figure, crossing the
extrinsic lock's snap band or refusing a typed value changes the sentences above the buttons and
the figure, and each line keeps the height of its tallest message (the message line its own), so
neither the buttons nor the figure move. Both
languages, on a 375 px phone and at 1280 px."""
import pytest

from tests.pages import ARTICLE, fill, settle

pytestmark = pytest.mark.page

# Where the buttons, the step slider and the figure of a widget are, relative to the widget's own
# top: blocks above it that content-visibility had skipped may still take their real height as
# they near the viewport (scroll anchoring keeps the reader's view where it was), and that is not
# the widget moving its controls.
BOXES = """root => { const top = root.getBoundingClientRect().top;
  return [...root.querySelectorAll('button[data-nudge], input[name="step"], svg.gl-figure')].map(el => {
    const r = el.getBoundingClientRect();
    return [el.tagName, Math.round((r.top - top) * 2) / 2, Math.round(r.left * 2) / 2, Math.round(r.height * 2) / 2];
  });
}"""


@pytest.fixture(params=[375, 1280], ids=["375px", "1280px"])
def browser_context_args(request, browser_context_args):
    return {**browser_context_args, "viewport": {"width": request.param, "height": 812}}


@pytest.mark.parametrize("lang", ARTICLE)
@pytest.mark.parametrize("fig", ["2", "5"])
def test_stepping_a_figure_moves_neither_its_buttons_nor_its_figure(site, page, lang, fig):
    page.emulate_media(reduced_motion="reduce")
    site.open(ARTICLE[lang])
    widget = page.locator(f'[data-widget="figure-stepper"]:has(select[name="figure"] option[value="{fig}"])')
    slider = widget.locator('input[name="step"]')
    slider.scroll_into_view_if_needed()
    last = int(slider.get_attribute("max"))
    slider.press("Home")
    settle(page)
    home = widget.evaluate(BOXES)
    assert len(home) == 4, home  # previous, the slider, next, the figure
    texts = set()
    for step in range(1, last + 1):
        slider.press("ArrowRight")
        settle(page)
        assert widget.evaluate(BOXES) == home, f"figure {fig}, step {step}"
        texts.add(widget.locator(".gl-step-say:not([data-reserve])").text_content())
    assert len(texts) == last  # the sentence did change at every step


@pytest.mark.parametrize("lang", ARTICLE)
def test_crossing_the_snap_band_or_a_refused_value_does_not_move_the_extrinsic_figure(site, page, lang):
    site.open(ARTICLE[lang])
    widget = page.locator('[data-widget="extrinsic-lock"]')
    widget.scroll_into_view_if_needed()
    verdict = widget.locator(".gl-verdict:not([data-reserve])")
    locked, where = verdict.text_content(), widget.evaluate(BOXES)
    for a2, is_locked in (("45", False), ("89", True), ("-20", False)):
        fill(page, widget, "a2", a2)
        settle(page)
        assert (verdict.text_content() == locked) == is_locked, a2
        assert widget.evaluate(BOXES) == where, f"a2 = {a2}"
    message = widget.locator('[data-role="message"]')
    for a2, refused in (("abc", True), ("200", True), ("30", False)):  # a refusal, said and taken back
        field = widget.locator('input[type="number"][name="a2"]')
        field.fill("")
        field.press_sequentially(a2)
        field.blur()
        settle(page)
        assert message.is_visible() == refused, a2
        assert widget.evaluate(BOXES) == where, f"a2 = {a2}"
