"""On a 375 px wide phone every widget fits: no horizontal page scroll, controls reachable and
large enough to touch (a snippet's copy button too, above its code), a stepper's buttons on one row,
and the figures meant to be compared side by side."""
from urllib.parse import urlparse

import pytest

from tests.conftest import ROOT
from tests.pages import ARTICLE, VISIBLE, show_every_block
from tests.site_map import PAGES, WIDGET_PAGES

pytestmark = pytest.mark.page
WIDTH = 375
TARGET = 24  # px, WCAG 2.5.8's minimum touch target


@pytest.fixture(scope="module")  # module-wide: the tests that share one visit (`seen`) use it too
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": WIDTH, "height": 812}, "device_scale_factor": 1}


# Each widget's box and each of its visible controls' boxes, and the page's scroll width.
BOXES = """() => { """ + VISIBLE + """
  const box = e => { const b = e.getBoundingClientRect(); return {x: b.x, width: b.width, height: b.height}; };
  const dot = document.querySelector('[data-role="engine"][data-state="ready"]');
  return {scrollWidth: document.documentElement.scrollWidth, dot: dot && box(dot),
    column: box(document.querySelector('.md-content__inner')),
    widgets: [...document.querySelectorAll('[data-widget]')].map(w => ({name: w.dataset.widget, box: box(w),
      controls: [...w.querySelectorAll('input, select, button')].filter(visible).map(c => ({html: c.outerHTML.slice(0, 70), box: box(c)}))}))};
}"""


OPEN_PYTHON = "() => document.querySelectorAll('details.gl-python').forEach(d => { d.open = true; })"
# Each Python snippet's copy button and the first line of its code, top and bottom.
CODE_BUTTONS = """() => [...document.querySelectorAll('.gl-code')].map(pre => {
  const button = pre.querySelector('.md-code__button').getBoundingClientRect();
  const text = document.createRange();
  text.selectNodeContents(pre.querySelector('code'));
  const line = text.getClientRects()[0];
  return {id: pre.querySelector('code').id, button: [button.top, button.bottom], line: [line.top, line.bottom]};
})"""


# The figures meant to be compared (the two products, linear against slerp): each figure's box, the
# height its labels are drawn at on screen, and the time slider's top where the widget has one.
COMPARED = """() => [...document.querySelectorAll('.gl-compare')].map(pair => ({
  widget: pair.closest('[data-widget]').dataset.widget,
  figures: [...pair.querySelectorAll('svg.gl-figure')].map(svg => {
    const b = svg.getBoundingClientRect();
    return {left: b.left, right: b.right, top: b.top, bottom: b.bottom,
      labels: [...svg.querySelectorAll('text.gl-body-label')].map(t => t.getBoundingClientRect().height)}; }),
  slider: pair.closest('[data-widget]').querySelector('input[type="range"][name="t"]')?.getBoundingClientRect().top ?? null,
}))"""


@pytest.fixture(scope="module", params=list(ARTICLE))
def seen(request, visit):
    """(lang, each page with widgets as laid out at 375 px, every block shown): each such page is
    visited once, for the two tests below; a full-page screenshot of each is kept in test-results/."""
    lang = request.param

    def read(page):
        show_every_block(page)  # an overflowing block would otherwise be clipped, not measured
        page.evaluate(OPEN_PYTHON)  # its code and copy button measured too
        where = next(w for w in WIDGET_PAGES if urlparse(page.url).path == PAGES[w][lang])
        shot = ROOT / "test-results" / f"mobile-{where}-{lang}.png"
        shot.parent.mkdir(exist_ok=True)
        return {"where": where, **page.evaluate(BOXES), "code": page.evaluate(CODE_BUTTONS),
                "compared": page.evaluate(COMPARED),
                "png": page.screenshot(path=str(shot), full_page=True)}

    return lang, list(visit([PAGES[where][lang] for where in WIDGET_PAGES], read).values())


def test_every_widget_fits_a_375px_screen(seen):
    for shown in seen[1]:
        assert shown["scrollWidth"] <= WIDTH, shown["where"]
        for widget in shown["widgets"]:
            box = widget["box"]
            assert box["x"] >= 0 and box["x"] + box["width"] <= WIDTH + 0.5, widget["name"]
            for control in widget["controls"]:
                c = control["box"]
                assert c["x"] >= 0 and c["x"] + c["width"] <= WIDTH + 0.5, control["html"]
        assert shown["png"][:8] == b"\x89PNG\r\n\x1a\n" and len(shown["png"]) > 50_000


def test_the_live_engines_dot_lies_in_the_margin_beside_the_column_over_no_widget(seen):
    for shown in seen[1]:
        dot, column = shown["dot"], shown["column"]
        assert dot and dot["width"] >= 8, shown["where"]  # still a dot a reader sees
        assert column["x"] + column["width"] <= dot["x"] and dot["x"] + dot["width"] <= WIDTH, (shown["where"], dot, column)
        assert all(w["box"]["x"] + w["box"]["width"] <= dot["x"] for w in shown["widgets"]), shown["where"]


def test_figures_meant_to_be_compared_stay_side_by_side_at_a_size_to_read(seen):
    pairs = [pair for shown in seen[1] for pair in shown["compared"]]
    assert sorted(pair["widget"] for pair in pairs) == ["commutativity", "interpolation"]
    for pair in pairs:
        first, second = pair["figures"]
        assert abs(first["top"] - second["top"]) <= 1 and first["right"] <= second["left"], pair["widget"]
        assert second["right"] <= WIDTH and first["left"] >= 0, pair["widget"]
        assert min(first["labels"] + second["labels"]) >= 12, pair["widget"]  # px on screen, as at full size
        if pair["slider"] is not None:  # the time slider and both figures on one screen of the phone
            assert first["bottom"] - pair["slider"] <= 812 - 100, pair["widget"]
    assert [pair["slider"] is not None for pair in pairs if pair["widget"] == "interpolation"] == [True]


def test_every_widget_control_is_large_enough_to_touch(seen):
    small = [(shown["where"], control["html"], control["box"]["width"], control["box"]["height"])
             for shown in seen[1] for widget in shown["widgets"] for control in widget["controls"]
             if control["box"]["height"] < TARGET or control["box"]["width"] < TARGET]
    assert small == [], small[:5]


def test_a_snippets_copy_button_sits_above_its_code_not_on_its_first_line(seen):
    codes = [code for shown in seen[1] for code in shown["code"]]
    assert len(codes) >= 10
    assert [c for c in codes if c["button"][1] > c["line"][0] + 0.5] == []


@pytest.mark.parametrize("lang", ARTICLE)
def test_stepper_buttons_share_one_row(site, page, lang):
    site.open(ARTICLE[lang])
    show_every_block(page)
    rows = page.locator(".gl-widget:has(button[data-nudge*='step'])")
    assert rows.count() >= 8
    for widget in rows.all():
        prev, nxt = (b.bounding_box() for b in widget.locator("button[data-nudge*='step']").all())
        assert abs(prev["y"] - nxt["y"]) < 1 and nxt["x"] > prev["x"] + prev["width"], (prev, nxt)
