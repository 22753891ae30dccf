"""WCAG AA contrast, from the colours Chromium computed, in both languages and both palettes:
widget buttons hovered and focused, the inline message, the focus ring and the figures' labels;
the locked gimbal rings told from the x ring by hue and width, not by a shade."""
import colorsys

import pytest

from tests.contrast import contrast, contrasts
from tests.pages import ARTICLE, each_widget_page, settle, show_every_block

pytestmark = pytest.mark.page
TEXT, GRAPHIC = 4.5, 3.0  # AA for body-size text; for a focus indicator


@pytest.fixture(params=["light", "dark"])
def scheme(request, page):
    page.emulate_media(color_scheme=request.param)
    return request.param


def open_article(site, page, lang, scheme):
    site.open(ARTICLE[lang])
    show_every_block(page)
    assert page.locator("body").get_attribute("data-md-color-scheme") == ("slate" if scheme == "dark" else "default")


@pytest.mark.parametrize("lang", ARTICLE)
def test_widget_buttons_keep_readable_text_when_hovered_and_focused(site, page, lang, scheme):
    # Material's buttons fade to their hover colours (125 ms): with reduced motion they change at
    # once, so the colour read just after the mouse arrives is the hovered one, not one on the way.
    page.emulate_media(reduced_motion="reduce")
    checked = 0
    for where in each_widget_page(site, lang):
        show_every_block(page)
        assert page.locator("body").get_attribute("data-md-color-scheme") == ("slate" if scheme == "dark" else "default")
        checked += buttons_are_readable(page, where)
    assert checked >= 20


# The middle of button i, scrolled into view, and nothing else there: where the mouse hovers it.
CENTRE = """i => { const b = document.querySelector(`[data-contrast-check="${i}"]`);
  b.scrollIntoView({block: 'center', behavior: 'instant'});
  const r = b.getBoundingClientRect(), x = r.x + r.width / 2, y = r.y + r.height / 2;
  if (!b.contains(document.elementFromPoint(x, y))) throw new Error(`covered: ${b.outerHTML.slice(0, 80)}`);
  return [x, y]; }"""


def buttons_are_readable(page, where: str) -> int:
    """Every enabled widget button on the page at rest, hovered and focused; how many there were.
    A disabled button (a stepper at its end) is exempt from contrast (WCAG 1.4.3). Read in one
    call per state (a query and a read per button and state were most of this test's time); only
    hovering needs the mouse on each button in turn."""
    buttons = page.locator(".gl-widget .md-button:visible:not([aria-disabled='true'])")
    labels = [f"{where}: {t!r} #{i}" for i, t in enumerate(buttons.all_text_contents())]
    for label, got in zip(labels, contrasts(buttons)):
        assert got >= TEXT, f"{label} at rest"
    buttons.evaluate_all("els => els.forEach((el, i) => { el.dataset.contrastCheck = i; })")
    for i, label in enumerate(labels):
        button = page.locator(f'[data-contrast-check="{i}"]')  # found at once, where :visible is not
        page.mouse.move(*page.evaluate(CENTRE, i))
        assert button.evaluate("el => el.matches(':hover')"), f"{label} not under the mouse"
        assert contrast(button) >= TEXT, f"{label} hovered"
    page.mouse.move(0, 0)
    focused = contrasts(buttons, focus=True)
    for label, got in zip(labels, focused):
        assert got >= TEXT, f"{label} focused"
    return len(labels)


@pytest.mark.parametrize("lang", ARTICLE)
def test_message_focus_ring_and_figure_labels_meet_aa(site, page, lang, scheme):
    open_article(site, page, lang, scheme)
    explorer = page.locator('[data-widget="frame-explorer"]').first
    explorer.locator('input[type="number"][name="a1"]').fill("999")
    settle(page)  # a typed number is judged after a pause
    message = explorer.locator('[data-role="message"]')
    assert message.is_visible() and message.text_content()
    assert contrast(message) >= TEXT, "inline message"

    # Reached by the keyboard, so that the ring is the one a keyboard reader sees.
    page.locator('[data-widget="frame-explorer"] select[name="order"]').first.focus()
    for _ in range(12):
        page.keyboard.press("Tab")
        focused = page.locator(":focus")
        if not focused.evaluate("el => !!el.closest('.gl-widget')"):
            break
        assert focused.evaluate("el => el.matches(':focus-visible') && getComputedStyle(el).outlineStyle !== 'none'")
        ring = contrast(focused, "outlineColor", own_background=False)
        assert ring >= GRAPHIC, f"focus ring of {focused.evaluate('el => el.outerHTML.slice(0, 80)')}: {ring:.2f}"

    labels = page.locator("svg.gl-figure text")
    kinds = set()
    for i in range(labels.count()):
        label = labels.nth(i)
        if not label.evaluate("el => getComputedStyle(el).display !== 'none' && el.textContent.trim() !== ''"):
            continue
        kinds.add(label.get_attribute("class").split()[0])
        got = contrast(label, "fill")
        assert got >= TEXT, f"{label.get_attribute('class')} {label.text_content()!r}: {got:.2f}"
    assert {"gl-world-label", "gl-body-label", "gl-rot-label", "gl-ring-label"} <= kinds


@pytest.mark.parametrize("lang", ARTICLE)
def test_locked_rings_differ_from_the_x_ring_in_hue_and_width(site, page, lang, scheme):
    open_article(site, page, lang, scheme)
    rings = page.locator('[data-widget="fourth-gimbal"] svg.gl-figure').first
    read = """el => { const s = getComputedStyle(el);
                      return [s.stroke.match(/[\\d.]+/g).slice(0, 3).map(Number), parseFloat(s.strokeWidth)]; }"""
    (locked, locked_width), (x, x_width) = (rings.locator(sel).first.evaluate(read) for sel in
                                            ("path.gl-ring.gl-locked:not(.gl-ring-back)",
                                             "path.gl-ring.gl-x:not(.gl-locked, .gl-ring-back)"))
    hue = lambda rgb: colorsys.rgb_to_hsv(*(c / 255 for c in rgb))[0] * 360
    apart = abs(hue(locked) - hue(x)) % 360
    assert min(apart, 360 - apart) >= 60, (locked, x)  # another hue, not a shade of the same red
    assert locked_width >= 1.5 * x_width


def open_first_snippet(site, page, lang, scheme):
    """The article's first Python disclosure, opened as a reader opens it."""
    open_article(site, page, lang, scheme)
    snippet = page.locator(".gl-widget details.gl-python").first
    snippet.locator("summary").click()
    return snippet


@pytest.mark.parametrize("lang", ARTICLE)
def test_the_snippets_copy_button_can_be_seen_at_rest_hovered_and_focused(site, page, lang, scheme):
    snippet = open_first_snippet(site, page, lang, scheme)
    button = snippet.locator(".md-code__button")
    # Its icon is painted in its text colour (a mask over currentcolor).
    assert contrast(button) >= GRAPHIC, "at rest"
    button.hover()
    assert contrast(button) >= GRAPHIC, "hovered"
    page.mouse.move(0, 0)
    snippet.locator("summary").focus()
    page.keyboard.press("Tab")
    assert page.evaluate("() => document.activeElement.matches('.md-code__button')")
    assert contrast(button) >= GRAPHIC, "focused"


@pytest.mark.parametrize("lang", ARTICLE)
def test_each_colour_of_a_coloured_program_is_readable_on_the_code_background(site, page, lang, scheme):
    snippet = open_first_snippet(site, page, lang, scheme)
    code = snippet.locator('code[data-code="python"]')
    classes = code.evaluate("c => [...new Set([...c.querySelectorAll('span')].map(s => s.className))]")
    assert {"c1", "kn", "k", "s2", "mf", "sd"} <= set(classes), classes  # a comment, words, strings, numbers
    low = {cls: round(contrast(code.locator(f"span.{cls}").first), 2) for cls in classes}
    assert {cls: r for cls, r in low.items() if r < TEXT} == {}, low
