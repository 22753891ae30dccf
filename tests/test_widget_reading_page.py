"""What a reader sees and hears of the widgets: matrices between brackets, captions in the
article's math type, matrices named by their captions, 3D views that say how to turn them; both
languages, read from Chromium's layout, fonts and accessibility tree."""
import re

import pytest

from tests.pages import ARTICLE, VISIBLE, show_every_block
from tests.site_map import PAGES, WIDGET_PAGES

pytestmark = pytest.mark.page
HINT = {"zh": "方向键", "en": "arrow keys"}
# Internal matrix keys a reader used to hear (#16); now each name is the caption's own words.
INTERNAL = ("RypRx", "Eext-yx", "diff", "rodrigues", "conjugate")


def accessible(page, selector: str) -> list:
    """Chromium's accessible name and description of every element matching `selector`."""
    cdp = page.context.new_cdp_session(page)
    cdp.send("DOM.enable")
    cdp.send("Accessibility.enable")
    root = cdp.send("DOM.getDocument", {"depth": -1})["root"]["nodeId"]
    out = []
    for node in cdp.send("DOM.querySelectorAll", {"nodeId": root, "selector": selector})["nodeIds"]:
        backend = cdp.send("DOM.describeNode", {"nodeId": node})["node"]["backendNodeId"]
        ax = cdp.send("Accessibility.getPartialAXTree", {"backendNodeId": backend, "fetchRelatives": False})["nodes"][0]
        out.append({"role": ax["role"]["value"], "name": ax.get("name", {}).get("value", ""),
                    "description": ax.get("description", {}).get("value", "")})
    return out


def platform_fonts(page, selector: str) -> set:
    """The font families Chromium really drew the first `selector`'s text with."""
    cdp = page.context.new_cdp_session(page)
    cdp.send("DOM.enable")
    cdp.send("CSS.enable")
    root = cdp.send("DOM.getDocument", {"depth": -1})["root"]["nodeId"]
    node = cdp.send("DOM.querySelector", {"nodeId": root, "selector": selector})["nodeId"]
    fonts = cdp.send("CSS.getPlatformFontsForNode", {"nodeId": node})["fonts"]
    return {f["familyName"] for f in fonts if f["glyphCount"]}


# Each matrix's brackets (its box's ::before and ::after borders), its own sides and heights.
BRACKETS = """() => [...document.querySelectorAll('[data-matrix]')].map(table => {
      const box = table.parentElement, side = (which) => getComputedStyle(box, which);
      const px = (style, edge) => parseFloat(style[`border${edge}Width`]) * (style[`border${edge}Style`] !== 'none');
      const [open, close] = [side('::before'), side('::after')];
      const own = getComputedStyle(table);
      return {
        open: ['Top', 'Left', 'Bottom', 'Right'].map(e => px(open, e)),
        close: ['Top', 'Left', 'Bottom', 'Right'].map(e => px(close, e)),
        tableSides: [px(own, 'Left'), px(own, 'Right')],
        height: [box.getBoundingClientRect().height, table.getBoundingClientRect().height],
      };
    })"""


CAPTIONS = """() => [...document.querySelectorAll('[data-matrix]')].map(m =>
  m.closest('figure').querySelector('figcaption').innerText.replace(/\\s+/g, ' ').trim())"""
HINTS = """() => { """ + VISIBLE + """
  return [...document.querySelectorAll(".gl-hint [id$='-hint']")].map(e => [visible(e), e.innerText]); }"""


def seen_on(page) -> dict:
    """What three of the tests read of one page's widgets, every block laid out."""
    show_every_block(page)
    return {"brackets": page.evaluate(BRACKETS),
            "keys": page.evaluate("() => [...document.querySelectorAll('[data-matrix]')].map(m => m.dataset.matrix)"),
            "captions": page.evaluate(CAPTIONS), "names": accessible(page, "[data-matrix]"),
            "views": accessible(page, '[data-role="orbit"]'), "hints": page.evaluate(HINTS)}


@pytest.fixture(scope="module", params=["zh", "en"])
def seen(request, visit):
    """(lang, what each page with widgets shows in it): every such page is visited once, for the three tests below."""
    lang = request.param
    read = visit([PAGES[where][lang] for where in WIDGET_PAGES], seen_on)
    return lang, {kind: [x for page in read.values() for x in page[kind]] for kind in next(iter(read.values()))}


def test_every_matrix_is_drawn_between_brackets_not_bars(seen):
    found = seen[1]["brackets"]
    assert len(found) >= 20
    for m in found:
        top, left, bottom, right = m["open"]
        assert top >= 1 and left >= 1 and bottom >= 1 and right == 0, m  # "["
        top, left, bottom, right = m["close"]
        assert top >= 1 and right >= 1 and bottom >= 1 and left == 0, m  # "]"
        assert m["tableSides"] == [0, 0], m  # no determinant bars
        assert m["height"][0] >= m["height"][1] > 0, m  # the brackets span the whole matrix


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_captions_are_set_in_the_math_fonts_italic_letters_upright_digits(site, page, lang):
    site.open(ARTICLE[lang])
    show_every_block(page)  # every block laid out, none skipped by content-visibility
    box = '[data-widget="frame-explorer"] figure:has([data-matrix="E"]) figcaption .gl-math'
    page.evaluate("document.fonts.ready.then(() => true)")
    # "E = Rx(30°) …": the letters in STIX Two Text's italic, the digits and signs in STIX Two Math.
    assert {"STIX Two Text", "STIX Two Math"} <= platform_fonts(page, box)
    assert platform_fonts(page, f'{box} [data-text="E-f1-axis"]') == {"STIX Two Text"}
    assert platform_fonts(page, f'{box} [data-text="E-f1-angle"]') == {"STIX Two Math"}
    # The font the article's formulas use (no other font file was fetched: the guard).
    assert platform_fonts(page, ".arithmatex math mi") == {"STIX Two Math"}
    style = page.locator(box).first.evaluate("el => getComputedStyle(el).fontStyle")
    assert style == "normal"  # STIX Two Text's own italic, never a slanted roman


def test_every_matrix_is_named_by_its_caption_in_the_page_language(seen):
    lang, read = seen
    keys, captions = read["keys"], read["captions"]
    names = [re.sub(r"\s+", " ", n["name"]).strip() for n in read["names"]]
    assert len(keys) >= 20
    assert names == captions
    for name in names:
        assert "3 by 3" not in name and "3 乘 3" not in name  # the old generic label
    assert not [n for n in names for key in INTERNAL if re.search(rf"(?<![\w-]){key}(?![\w-])", n)]
    worded = [n for n in names if re.search(r"[\u4e00-\u9fff]", n)]
    assert bool(worded) == (lang == "zh")  # captions with words speak the page's language


def test_every_3d_view_says_the_arrow_keys_turn_it(seen):
    lang, read = seen
    for view in read["views"]:
        assert view["role"] == "image" and view["name"], view
        assert HINT[lang] in view["description"], view
    for visible, text in read["hints"]:
        assert visible and HINT[lang] in text
    assert len(read["views"]) > 10 and len(read["hints"]) >= 10
