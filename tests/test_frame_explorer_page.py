"""frame-explorer in a real Chromium: live, driven through its controls, equal to CPython."""
import re

import pytest

from tests.pages import ARTICLE, engine, engine_said, expected_matrices, matrices, read, settle

pytestmark = pytest.mark.page
LANGS = ("zh", "en")
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}


@pytest.fixture(params=LANGS)
def lang(request):
    return request.param


@pytest.fixture
def explorer(site, lang):
    page = site.open(ARTICLE[lang])
    return page, page.locator('[data-widget="frame-explorer"]').first


def test_goes_live_and_says_so_in_the_page_language(explorer, lang):
    page, widget = explorer
    assert widget.get_attribute("data-state") == "ready"
    status, msg = engine_said(page)
    assert status == msg["status-ready"]
    assert ("已就绪" in status) if lang == "zh" else status.startswith("Live")
    assert engine(page).locator('[data-role="retry"]').is_hidden()


def test_the_page_has_one_status_for_python_and_every_widget_its_state(explorer, lang):
    page, _ = explorer
    widgets = page.locator("[data-widget]")
    assert widgets.count() >= 10
    assert [widgets.nth(k).get_attribute("data-state") for k in range(widgets.count())] == ["ready"] * widgets.count()
    status, msg = engine_said(page)
    regions = page.locator('[role="status"], [aria-live]')
    said = [regions.nth(k).text_content() for k in range(regions.count())]
    engine_words = [msg[k] for k in ("status-loading", "status-ready", "status-error")]
    assert [s for s in said if any(s.startswith(w) for w in engine_words)] == [status]  # said once
    assert engine(page).locator('[role="status"]').count() == 1
    assert page.locator('[data-widget] [role="status"]').count() == 0
    # True of every widget, figure 1 too, which has no slider; and in view wherever the reader is.
    assert not re.search(r"slider|滑块", status)
    page.mouse.wheel(0, 20000)
    assert engine(page).is_visible() and engine(page).evaluate("e => getComputedStyle(e).position") == "fixed"


def test_every_cell_matches_cpython_across_settings_driven_by_the_controls(explorer):
    page, widget = explorer
    params = dict(START)

    def check(label):
        settle(page)
        assert matrices(widget) == expected_matrices(params), label

    check("prerendered start")
    number = lambda name: widget.locator(f'input[type="number"][name="{name}"]')
    slider = lambda name: widget.locator(f'input[type="range"][name="{name}"]')

    number("a1").fill("-45")
    params["a1"] = -45.0
    check("typed a1")
    assert slider("a1").input_value() == "-45"

    for _ in range(3):
        slider("a2").press("ArrowRight")
    params["a2"] = 93.0
    check("arrow keys on a2")
    assert number("a2").input_value() == "93"

    widget.locator('select[name="frame"]').select_option("extrinsic")
    params["frame"] = "extrinsic"
    check("extrinsic")

    widget.locator('select[name="order"]').select_option("zxz")
    params["order"] = "zxz"
    check("order zxz")

    number("a3").fill("12.5")
    params["a3"] = 12.5
    check("fractional a3")

    slider("a1").press("Home")
    params["a1"] = -180.0
    check("Home on a1")

    widget.locator('select[name="order"]').select_option("yzx")
    widget.locator('select[name="frame"]').select_option("intrinsic")
    params.update(order="yzx", frame="intrinsic")
    check("order yzx intrinsic")

    slider("a2").press("End")
    slider("a3").press("ArrowLeft")
    params.update(a2=180.0, a3=12.0)
    check("End on a2, ArrowLeft on a3")

    number("a2").fill("-0.001")
    params["a2"] = -0.001
    check("tiny negative angle: no -0.0000")
    assert not any(c == "-0.0000" for cells in matrices(widget).values() for c in cells)


def test_axis_labels_follow_the_order_and_frame(explorer):
    page, widget = explorer
    label = lambda n: widget.locator(f'[data-text="a{n}-axis"]').first.text_content()
    assert [label(n) for n in (1, 2, 3)] == ["x", "y′", "z″"]
    widget.locator('select[name="order"]').select_option("zyx")
    widget.locator('select[name="frame"]').select_option("extrinsic")
    settle(page)
    assert [label(n) for n in (1, 2, 3)] == ["z", "y", "x"]
    product = widget.locator('figure:has([data-matrix="E"]) > figcaption').text_content()  # the matrix's caption
    assert re.sub(r"\s+", "", product) == "E=Rx(20°)Ry(90°)Rz(30°)"


def test_prerendered_state_equals_the_live_state(browser, site, lang):
    static = browser.new_context(java_script_enabled=False)
    static_page = static.new_page()
    static_page.goto(site.url + ARTICLE[lang])
    prerendered = static_page.locator('[data-widget="frame-explorer"]').first
    assert prerendered.get_attribute("data-state") == "static"
    before = read(prerendered)
    static.close()
    page = site.open(ARTICLE[lang])
    assert read(page.locator('[data-widget="frame-explorer"]').first) == before
    assert before["matrices"] == expected_matrices(START)


def enter(page, field, how: str, text: str):
    """"fill" sets the value at once, "type" goes key by key, "paste" through the real clipboard and Ctrl+V."""
    if how == "fill":
        field.fill(text)
    elif how == "type":
        field.press_sequentially(text)
    else:
        page.evaluate("t => navigator.clipboard.writeText(t)", text)
        field.focus()
        page.keyboard.press("Control+V")


# (how it is entered, the text, the message it must show, the a1 left on screen).
BAD = {
    "empty": ("fill", "", "input-empty", 30.0),
    "typed abc": ("type", "abc", "input-bad", 30.0),
    "typed NaN": ("type", "NaN", "input-bad", 30.0),
    "pasted abc": ("paste", "abc", "input-bad", 30.0),
    "pasted NaN": ("paste", "NaN", "input-bad", 30.0),
    "pasted Infinity": ("paste", "Infinity", "input-bad", 30.0),
    "pasted -Infinity": ("paste", "-Infinity", "input-bad", 30.0),
    "pasted 1e999": ("paste", "1e999", "input-unreadable", 30.0),  # a number, but past any double
    "typed 1e309": ("type", "1e309", "input-unreadable", 30.0),
    "typed 1e308": ("type", "1e308", "input-range", 30.0),  # the largest power of ten a double holds
    "out of range": ("fill", "200", "input-range", 30.0),
    "below range": ("fill", "-180.5", "input-range", 30.0),
    "typed spaces": ("type", "   ", "input-bad", 30.0),
    "typed +": ("type", "+", "input-unreadable", 30.0),
    "typed --5": ("type", "--5", "input-unreadable", 30.0),
    "pasted 0x10": ("paste", "0x10", "input-bad", 30.0),
    "pasted 10 kB of digits": ("paste", "1" * 10_000, "input-unreadable", 30.0),
    "pasted 10 kB of text": ("paste", "gimbal " * 1500, "input-bad", 30.0),
    # Accepted: full-width digits are the digits the reader meant; 1e-400 is 0 in floating point.
    "pasted full-width 45": ("paste", "４５", None, 45.0),
    "pasted 1e-400": ("paste", "1e-400", None, 0.0),
}


def test_bad_input_shows_its_message_and_keeps_the_last_valid_state(explorer, context, site):
    page, widget = explorer
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=site.url)
    messages = widget.evaluate("w => JSON.parse(w.dataset.messages)")
    field = widget.locator('input[type="number"][name="a1"]')
    message = widget.locator('[data-role="message"]')
    for case, (how, text, key, a1) in BAD.items():
        field.fill("")
        enter(page, field, how, text)
        settle(page)
        if key is None:
            assert message.is_hidden() and field.get_attribute("aria-invalid") is None, case
            assert matrices(widget) == expected_matrices({**START, "a1": a1}), case
            continue
        assert message.is_visible(), case
        assert message.text_content() == messages[key].replace("{lo}", "-180").replace("{hi}", "180"), case
        assert field.get_attribute("aria-invalid") == ("true" if a1 == START["a1"] else None), case
        assert matrices(widget) == expected_matrices({**START, "a1": a1}), case
        assert "NaN" not in widget.text_content() and "Infinity" not in widget.text_content(), case
        field.fill("30")  # a valid value, and leaving the field, clear the message
        field.blur()
        settle(page)
        assert message.is_hidden() and field.get_attribute("aria-invalid") is None, case
        assert matrices(widget) == expected_matrices(START), case


# A decimal comma, ASCII or full-width, typed or pasted: (how, text, the a1 it means).
COMMA = {
    "typed 1,5": ("type", "1,5", 1.5),
    "typed 12,5 (not 125)": ("type", "12,5", 12.5),
    "typed -12，5": ("type", "-12，5", -12.5),
    "pasted 1,5": ("paste", "1,5", 1.5),
    "pasted 12，5": ("paste", "12，5", 12.5),
}


def test_a_decimal_comma_typed_or_pasted_is_the_decimal_point_it_means(explorer, context, site):
    page, widget = explorer
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=site.url)
    messages = widget.evaluate("w => JSON.parse(w.dataset.messages)")
    field = widget.locator('input[type="number"][name="a1"]')
    message = widget.locator('[data-role="message"]')
    for case, (how, text, a1) in COMMA.items():
        field.fill("")
        enter(page, field, how, text)
        settle(page)
        assert field.input_value() == str(a1), case
        assert matrices(widget) == expected_matrices({**START, "a1": a1}), case
        field.blur()
        settle(page)
        assert message.is_hidden() and field.get_attribute("aria-invalid") is None, case
        assert matrices(widget) == expected_matrices({**START, "a1": a1}), case
    # A comma hides no other problem: 200,5 is out of range, and says so after the field is left.
    field.fill("")
    enter(page, field, "type", "200,5")
    field.blur()
    settle(page)
    assert field.input_value() == "200.5"
    assert message.is_visible() and message.text_content() == messages["input-range"].replace(
        "{lo}", "-180").replace("{hi}", "180")
    last = list(COMMA.values())[-1][2]  # nothing typed on the way to 200.5 ("2", "20") was applied
    assert matrices(widget) == expected_matrices({**START, "a1": last})


def test_dragging_the_figure_orbits_the_camera_and_reset_restores_it(explorer):
    page, widget = explorer
    svg = widget.locator('svg[data-role="orbit"]')
    home = read(widget)["svg"]
    # hover() waits until the centre hits the figure: just after a scroll, the block can still be
    # skipped by content-visibility, and a press there lands on the widget's box instead.
    svg.hover()
    box = svg.bounding_box()
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 60, box["y"] + box["height"] / 2 + 20, steps=5)
    page.mouse.up()
    settle(page)
    moved = read(widget)
    assert moved["svg"]["world-y"] != home["world-y"] and moved["svg"]["world-z"] != home["world-z"]
    assert moved["matrices"] == expected_matrices(START)  # the camera never changes the math
    widget.locator('[data-role="reset-camera"]').click()
    settle(page)
    assert read(widget)["svg"] == home


# Every state of the matrix E that differs from the one shown now, recorded (a MutationObserver).
RECORD_CELLS = """w => {
  const cells = () => [...w.querySelectorAll('[data-matrix="E"] [data-cell]')].map(c => c.textContent).join('|');
  const first = cells();
  window.__cells = [];
  new MutationObserver(() => { if (cells() !== first) window.__cells.push(cells()); })
    .observe(w, {subtree: true, childList: true, characterData: true});
}"""


def test_a_number_typed_key_by_key_is_judged_whole_and_never_applied_halfway(explorer):
    page, widget = explorer
    messages = widget.evaluate("w => JSON.parse(w.dataset.messages)")
    field = widget.locator('input[type="number"][name="a1"]')
    message = widget.locator('[data-role="message"]')
    before = matrices(widget)
    widget.evaluate(RECORD_CELLS)
    field.select_text()
    field.press_sequentially("181", delay=60)  # 1 and 18 are in range on the way; 181 is not
    settle(page)
    assert message.text_content() == messages["input-range"].replace("{lo}", "-180").replace("{hi}", "180")
    assert field.get_attribute("aria-invalid") == "true"
    assert page.evaluate("() => window.__cells") == [] and matrices(widget) == before


def test_the_message_follows_the_fields_text_without_leaving_it(explorer):
    page, widget = explorer
    messages = widget.evaluate("w => JSON.parse(w.dataset.messages)")
    field = widget.locator('input[type="number"][name="a1"]')
    message = widget.locator('[data-role="message"]')
    field.select_text()
    field.press_sequentially("abc")  # refused key by key, with their reason
    assert message.text_content() == messages["input-bad"]
    field.select_text()
    field.press_sequentially("45")
    settle(page)
    assert message.is_hidden() and field.get_attribute("aria-invalid") is None
    assert matrices(widget) == expected_matrices({**START, "a1": 45.0})
    assert page.evaluate("() => document.activeElement.name") == "a1"  # still in the field
