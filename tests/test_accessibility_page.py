"""axe-core on every page, both languages, light and dark: no serious or critical violation; every
widget named in the accessibility tree; the sliders operable and announced; a step spoken once, and the lock note in a live region; a focused
figure's whole focus ring."""
import base64
import re

import pytest
from playwright.sync_api import expect

from tests.conftest import ROOT
from tests.pages import ARTICLE, messages, settle, show_every_block
from tests.site_map import ADDRESSES, PAGES as SITE

pytestmark = pytest.mark.page
AXE = (ROOT / "node_modules" / "axe-core" / "axe.min.js").read_text(encoding="utf-8")
PAGES = ADDRESSES
PAGE_OF_ONE_WIDGET = SITE["interpolation"]


@pytest.mark.parametrize("scheme", ["light", "dark"])
@pytest.mark.parametrize("path", PAGES)
def test_no_serious_or_critical_axe_violations_and_every_widget_named(site, page, path, scheme):
    page.emulate_media(color_scheme=scheme)
    page.add_init_script(AXE)  # injected by the browser, not as a page script: the CSP stays on
    site.open(path)
    expected = "slate" if scheme == "dark" else "default"
    assert page.locator("body").get_attribute("data-md-color-scheme") == expected
    # Every block laid out, as a reader scrolling by sees it: in a block that content-visibility
    # skips, Material's buttons have not yet faded (125 ms) from the light scheme's colours.
    show_every_block(page)
    page.wait_for_function("() => document.getAnimations().every(a => !(a instanceof CSSTransition))")
    result = page.evaluate("() => axe.run(document, { resultTypes: ['violations'] })")
    bad = [f"{v['id']} ({v['impact']}): {v['help']} — " + "; ".join(
               f"{n['target'][0]} ({n['failureSummary']})" for n in v["nodes"][:4])
           for v in result["violations"] if v["impact"] in ("serious", "critical")]
    assert bad == [], "\n".join(bad)
    if scheme == "light":
        assert_every_widget_is_named(page)


def assert_every_widget_is_named(page):
    """As Chromium's accessibility tree has it: each widget a group named by its visible title
    (in the page's language), each figure-stepper a figure named by its caption."""
    lang = page.evaluate("() => document.documentElement.lang")
    cdp = page.context.new_cdp_session(page)
    try:
        document = cdp.send("DOM.getDocument", {"depth": 0})["root"]["nodeId"]
        roots = cdp.send("DOM.querySelectorAll", {"nodeId": document, "selector": "[data-widget]"})["nodeIds"]
        for node, (name, title) in zip(roots, page.evaluate(
                "() => [...document.querySelectorAll('[data-widget]')].map(w => [w.dataset.widget, w.querySelector('.gl-title')?.innerText])")):
            if name == "figure-stepper":
                node = cdp.send("DOM.querySelector", {"nodeId": node, "selector": "figure"})["nodeId"]
            tree = cdp.send("Accessibility.getPartialAXTree", {"nodeId": node, "fetchRelatives": False})["nodes"][0]
            role, said = tree["role"]["value"], tree["name"]["value"]
            if name == "figure-stepper":
                label = messages(name, lang)["figure-label"]
                assert role == "figure" and re.match(re.escape(label).replace(r"\{n\}", r"\d+"), said), (name, role, said)
            else:
                assert (role, said) == ("group", messages(name, lang)["title"]) and title == said, (name, role, said, title)
    finally:
        cdp.detach()


def test_sliders_are_operable_and_announced_in_the_page_language(site, page):
    page = site.open("/article/")
    slider = page.locator('[data-widget="frame-explorer"] input[type="range"][name="a1"]').first
    slider.focus()
    for key, value in (("ArrowRight", "31"), ("PageUp", None), ("Home", "-180"), ("End", "180")):
        slider.press(key)
        if value:
            assert slider.input_value() == value
    assert slider.get_attribute("aria-valuetext") == "180 度"
    outline = slider.evaluate("el => getComputedStyle(el).outlineStyle")
    assert outline != "none"  # a visible focus ring
    matrix = page.locator('[data-widget="frame-explorer"] [data-matrix="E"]').first
    caption = page.locator(f'#{matrix.get_attribute("aria-labelledby")}')
    caption.scroll_into_view_if_needed()  # read as a reader sees it: on screen, no longer skipped
    expect(caption).to_have_text(re.compile(r"^E = R"), use_inner_text=True)  # named by its caption


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_a_step_is_spoken_once_and_the_lock_note_is_announced(site, page, lang):
    page = site.open(ARTICLE[lang])
    said = messages("figure-stepper", lang)
    widget = page.locator("#figure-stepper-5")
    slider = widget.locator('input[type="range"][name="step"]')
    region = widget.locator(".gl-step-say:not([data-reserve])")
    note = widget.locator(".gl-lock-note:not([data-reserve])")
    assert note.get_attribute("aria-live") == "polite" and note.text_content() == said["fig5-locked"]
    assert region.get_attribute("aria-live") == "polite"
    slider.focus()  # the slider speaks the step itself (its valuetext); the region is silent
    assert region.get_attribute("aria-live") == "off"
    slider.press("ArrowLeft")
    expect(region).to_have_text(said["fig5-step1"])  # the step animates: its first call is a frame away
    settle(page)
    assert slider.get_attribute("aria-valuetext") == said["fig5-step1"]
    assert note.text_content() == ""  # the lock is undone, and the note, a live region, says so by going
    previous = widget.locator('button[data-nudge=\'{"step": -1}\']')
    previous.focus()  # a button says nothing of the step: the region speaks again
    assert region.get_attribute("aria-live") == "polite"
    previous.press("Enter")
    expect(region).to_have_text(said["fig5-step0"])


# The share of each edge strip of a PNG (base64) whose pixels are near `rgb`: [top, right, bottom, left].
RING_ON_EDGES = """async ([png, rgb, strip]) => {
  const bytes = Uint8Array.from(atob(png), c => c.charCodeAt(0));
  const bitmap = await createImageBitmap(new Blob([bytes], {type: 'image/png'}));
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d');
  ctx.drawImage(bitmap, 0, 0);
  const {data, width, height} = ctx.getImageData(0, 0, bitmap.width, bitmap.height);
  const near = (x, y) => { const i = 4 * (y * width + x); return rgb.every((v, k) => Math.abs(data[i + k] - v) < 40); };
  const share = (points) => points.filter(([x, y]) => near(x, y)).length / points.length;
  const along = (n, f) => Array.from({length: n}, (_, i) => f(i));
  const edge = (xy) => share(along(strip, s => xy(s)).flat());
  return [
    edge(s => along(width, x => [x, s])), edge(s => along(height, y => [width - 1 - s, y])),
    edge(s => along(width, x => [x, height - 1 - s])), edge(s => along(height, y => [s, y])),
  ];
}"""


def test_a_focused_figure_shows_its_whole_focus_ring(site, page):
    page = site.open(ARTICLE["en"])
    figure = page.locator('#frame-explorer-1 svg[data-role="orbit"]')  # a single figure in its view
    figure.scroll_into_view_if_needed()
    figure.evaluate("el => el.focus({focusVisible: true})")
    assert figure.evaluate("el => el.matches(':focus-visible')")
    ring = figure.evaluate("el => getComputedStyle(el).outlineColor")  # rgb(r, g, b)
    rgb = [int(v) for v in re.findall(r"\d+", ring)[:3]]
    box = figure.bounding_box()
    png = page.screenshot(clip={"x": box["x"] - 6, "y": box["y"] - 6, "width": box["width"] + 12, "height": box["height"] + 12})
    edges = page.evaluate(RING_ON_EDGES, [base64.b64encode(png).decode(), rgb, 12])
    # Each side's strip holds the ring along most of its length (its corners are rounded).
    assert all(share > 0.8 / 12 for share in edges), edges


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_the_engine_dot_says_what_it_is_to_a_pointer_resting_on_it(site, page, lang):
    page = site.open(PAGE_OF_ONE_WIDGET[lang])
    dot = page.locator('[data-role="engine"]')
    said = messages("frame-explorer", lang)["status-ready"]
    assert dot.get_attribute("data-state") == "ready" and dot.get_attribute("title") == said
    box = dot.bounding_box()
    assert box["width"] < 20 and box["height"] < 20  # folded to the dot
