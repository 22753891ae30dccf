"""How the long article renders at load (rendering.css): the parts off screen are skipped by
content-visibility, but no form field is ever inside a skipped part. Chrome's autofill asks
whether every field is focusable once the page has parsed, and a field in a skipped part makes
Chrome style and lay out that part there and then, one widget after another. Nor does the first
screen move while the page loads."""
import pytest

from tests.pages import ARTICLE
from tests.site_map import PAGES, WIDGET_PAGES

pytestmark = pytest.mark.page

# For each field: the nearest ancestor whose content-visibility is `auto`, if any.
FIELDS = """() => [...document.querySelectorAll('.md-content__inner :is(input, select, textarea)')].map(f => {
  let skipped = null;
  for (let a = f.parentElement; a && !a.classList.contains('md-content__inner'); a = a.parentElement)
    if (getComputedStyle(a).contentVisibility === 'auto') skipped = a.className || a.tagName;
  return { field: `${f.tagName} ${f.type} ${f.name}`, widget: f.closest('[data-widget]').dataset.widget, skipped };
})"""

# Every layout shift until the widgets are live, with the elements it moved.
SHIFTS = """window.__shifts = [];
new PerformanceObserver(list => { for (const e of list.getEntries()) __shifts.push({
  value: e.value, moved: e.sources.map(s => s.node && s.node.nodeType === 1 ? s.node.className : String(s.node && s.node.nodeName)),
}); }).observe({ type: 'layout-shift', buffered: true });"""

# For each widget: how many of its parts are skipped while off screen.
SKIPPED_PARTS = """() => [...document.querySelectorAll('[data-widget]')].map(w =>
  [w.dataset.widget, [...w.querySelectorAll('*')].filter(e => getComputedStyle(e).contentVisibility === 'auto').length])"""


# The article's own blocks around the widgets that are skipped while off screen.
BLOCKS = """() => [...document.querySelectorAll('.md-content__inner > :not(.gl-widget, .gl-engine)')]
  .filter(b => getComputedStyle(b).contentVisibility === 'auto').length"""


@pytest.fixture(scope="module", params=list(ARTICLE))
def seen(request, visit):
    """(lang, {page: its fields, skipped parts and skipped blocks} once its widgets are live): each
    page with widgets visited once, for the two tests below."""
    lang = request.param
    read = lambda page: {"fields": page.evaluate(FIELDS), "parts": page.evaluate(SKIPPED_PARTS), "blocks": page.evaluate(BLOCKS)}
    return lang, visit([PAGES[where][lang] for where in WIDGET_PAGES], read)


def test_no_form_field_is_inside_a_part_that_content_visibility_skips(seen):
    fields = [f for shown in seen[1].values() for f in shown["fields"]]
    assert len(fields) >= 70, fields  # every widget's sliders, number fields and selects
    assert [f for f in fields if f["skipped"]] == []


def test_each_widget_still_skips_its_figures_and_readouts_off_screen(seen):
    lang, read = seen
    parts = [part for shown in read.values() for part in shown["parts"]]
    assert len(parts) == 19  # every widget of every page
    assert [name for name, skipped in parts if skipped == 0] == []
    # And the article's own blocks around them are skipped too (the article is the longest page).
    assert read[ARTICLE[lang]]["blocks"] >= 90


@pytest.mark.parametrize("lang", ARTICLE)
def test_the_first_screen_does_not_move_while_it_loads(site, page, lang):
    page.add_init_script(SHIFTS)
    site.open(ARTICLE[lang])
    shifts = page.evaluate("__shifts")
    assert [s for s in shifts if any("gl-widget" in m for m in s["moved"])] == []
    # What moves is small: the engine's status folding to a dot, a web font's swap.
    assert sum(s["value"] for s in shifts) < 0.05, shifts


# Every change to the article's own list of children from the moment it has parsed: Material's
# components mount then, and swapping a child of the article restyles all of it.
SWAPS = """window.__swaps = [];
document.addEventListener('readystatechange', () => { if (document.readyState !== 'interactive') return;
  new MutationObserver(list => { for (const m of list) __swaps.push([...m.removedNodes, ...m.addedNodes].map(n => n.nodeName)); })
    .observe(document.querySelector('.md-content__inner'), { childList: true }); });"""

# Material's scroller round the plain table, its parent, the table, and the paragraph before it.
TABLE_BOXES = """() => { const sw = document.querySelector('.md-content__inner table:not([class])').closest('.md-typeset__scrollwrap');
  const box = e => { const r = e.getBoundingClientRect(); return { left: r.left, right: r.right, top: r.top, bottom: r.bottom }; };
  const block = sw.parentElement;
  return { rem: parseFloat(getComputedStyle(document.documentElement).fontSize), scroller: box(sw), parent: box(block),
           parentIsBlock: block.parentElement.classList.contains('md-content__inner'),
           table: box(sw.querySelector('table')), text: box(block.previousElementSibling),
           gapBefore: sw.getBoundingClientRect().top - block.previousElementSibling.getBoundingClientRect().bottom,
           marginBefore: Math.max(parseFloat(getComputedStyle(block.previousElementSibling).marginBottom), parseFloat(getComputedStyle(sw).marginTop)) }; }"""


@pytest.mark.parametrize("lang", ARTICLE)
def test_materials_table_scroller_swaps_in_without_touching_the_articles_children(site, page, lang):
    page.add_init_script(SWAPS)
    site.open(ARTICLE[lang])
    wrapped = page.locator(".md-content__inner > .gl-table > .md-typeset__scrollwrap > .md-typeset__table > table")
    assert wrapped.count() == page.locator(".md-content__inner table:not([class])").count() >= 2  # notation, conventions
    assert page.evaluate("__swaps") == []


@pytest.mark.parametrize("width", [1280, 375])
@pytest.mark.parametrize("lang", ARTICLE)
def test_the_plain_table_sits_where_materials_scroller_puts_it(site, page, lang, width):
    page.set_viewport_size({"width": width, "height": 800})
    site.open(ARTICLE[lang])
    # In view, the paragraph before the table and the table are laid out for real, as a reader sees them.
    page.evaluate("document.querySelector('.md-content__inner > .gl-table').previousElementSibling.scrollIntoView()")
    page.evaluate("() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    b = page.evaluate(TABLE_BOXES)
    assert b["parentIsBlock"]
    # The parent adds nothing: the scroller's margins collapse through it, above as below.
    assert (b["parent"]["top"], b["parent"]["bottom"]) == (b["scroller"]["top"], b["scroller"]["bottom"])
    assert b["gapBefore"] == pytest.approx(b["marginBefore"], abs=0.5)
    # Material's design: the scroller overhangs the text by 0.8rem on each side and pads the table by as much.
    assert b["scroller"]["left"] == pytest.approx(b["text"]["left"] - 0.8 * b["rem"], abs=0.5)
    assert b["scroller"]["right"] == pytest.approx(b["text"]["right"] + 0.8 * b["rem"], abs=0.5)
    assert b["table"]["left"] == pytest.approx(b["text"]["left"], abs=0.5)
