"""euler-recovery in a real Chromium, both languages: prerendered equals live equals CPython,
the angles shown are scipy's, and it follows its fields, selects, 1° turns, the arrow keys and
a drag of the object (which turns the object, writing the new quaternion into the fields)."""
import math

import numpy as np
import pytest
from playwright.sync_api import expect
from scipy.spatial.transform import Rotation

from tests.site_map import page_of
from tests.pages import assert_matches, fill, messages, open_live, params_of, read, settle
from widgets import api

pytestmark = pytest.mark.page
NAME = "euler-recovery"
START = {"qw": 0.5, "qx": 0.5, "qy": 0.5, "qz": 0.5, "order": "xyz", "frame": "intrinsic"}


def shown_solution(widget, n: int) -> list:
    cells = widget.locator(f'[data-solution="{n}"] [data-angle]')
    assert cells.count() == 3
    return [float(c.removesuffix("°")) for c in cells.all_text_contents()]


def scipy_angles(params: dict) -> np.ndarray:
    q = [params["qx"], params["qy"], params["qz"], params["qw"]]  # scalar last
    seq = params["order"].upper() if params["frame"] == "intrinsic" else params["order"]
    return Rotation.from_quat(q).as_euler(seq, degrees=True)


def assert_scipys(widget, params: dict, label: str):
    """Solution 1 is scipy's as_euler, and solution 2 gives scipy the same matrix."""
    want = scipy_angles(params)
    got = shown_solution(widget, 1)
    assert np.abs((np.array(got) - want + 180) % 360 - 180).max() <= 0.005 + 1e-9, (label, got, want)
    seq = params["order"].upper() if params["frame"] == "intrinsic" else params["order"]
    q = [params["qx"], params["qy"], params["qz"], params["qw"]]
    other = Rotation.from_euler(seq, shown_solution(widget, 2), degrees=True).as_matrix()
    assert np.allclose(other, Rotation.from_quat(q).as_matrix(), atol=2e-4), label


def step(page, widget, label: str) -> dict:
    """After an action: the fields hold the new quaternion, and all shown is CPython's for them."""
    settle(page)
    params = params_of(widget)
    assert_matches(widget, NAME, params, label)
    return params


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_recovery_follows_its_controls_and_equals_cpython_and_scipy(browser, site, lang):
    page, widget, live = open_live(browser, site, lang, NAME, START)
    assert widget.get_attribute("data-lock") == "true"
    with pytest.warns(UserWarning, match="Gimbal lock detected"):
        want = scipy_angles(START)
    assert np.allclose(shown_solution(widget, 1), want, atol=0.005) and shown_solution(widget, 1)[2] == 0.0

    # One degree about world y takes the object off the lock; two back take it across: θ1 leaps.
    widget.locator("""button[data-turn='{"ty": 1}']""").click()
    params = step(page, widget, "+1° about y")
    assert widget.get_attribute("data-lock") == "false"
    assert_scipys(widget, params, "+1° about y")
    assert shown_solution(widget, 1) == [180.0, 89.0, -90.0]
    for _ in range(2):
        widget.locator("""button[data-turn='{"ty": -1}']""").click()
        settle(page)
    params = step(page, widget, "twice -1° about y")
    assert_scipys(widget, params, "twice -1° about y")
    assert shown_solution(widget, 1) == [0.0, 89.0, 90.0]

    # Another convention: the same quaternion, scipy's angles for it.
    widget.locator('select[name="order"]').select_option("zxz")
    widget.locator('select[name="frame"]').select_option("extrinsic")
    params = step(page, widget, "zxz extrinsic")
    assert params["order"] == "zxz" and params["frame"] == "extrinsic"
    assert_scipys(widget, params, "zxz extrinsic")
    assert widget.locator('[data-text="det-name"]').first.text_content() == "sin θ₂"

    # Typed components of any length are normalised.
    fill(page, widget, "qw", "2")
    fill(page, widget, "qz", "-3")
    params = step(page, widget, "typed")
    assert (params["qw"], params["qz"]) == (2.0, -3.0)
    assert_scipys(widget, params, "typed")

    # Dragging the object turns it: the fields change, and the angles are scipy's for them.
    before = params
    svg = widget.locator('svg[data-role="arcball"]')
    svg.hover()  # waits until the figure's centre takes the press (see the frame-explorer drag test)
    box = svg.bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.down()
    page.mouse.move(cx + 50, cy - 20, steps=6)
    page.mouse.up()
    params = step(page, widget, "dragged")
    assert [params[k] for k in ("qw", "qx", "qy", "qz")] != [before[k] for k in ("qw", "qx", "qy", "qz")]
    assert_scipys(widget, params, "dragged")
    # The camera stays: the world axes are where they were.
    assert read(widget)["svg"]["world-x"] == live["svg"]["world-x"]

    # The arrow keys on the focused figure turn the object too.
    svg.focus()
    page.keyboard.press("ArrowLeft")
    keyed = step(page, widget, "ArrowLeft")
    assert keyed != params
    assert_scipys(widget, keyed, "ArrowLeft")


# (the field, how the text goes in, the text, and the message key it must show)
BAD = {
    "empty": ("qx", "fill", "", "input-q-empty"),
    "out of range": ("qy", "fill", "5000", "input-q-range"),
    "below range": ("qw", "fill", "-1000.5", "input-q-range"),
    "typed letters": ("qz", "type", "abc", "input-bad"),
    "typed NaN": ("qz", "type", "NaN", "input-bad"),
}


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_bad_input_and_the_zero_quaternion_get_a_translated_message_never_nan(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    t = messages(NAME, lang)
    message = widget.locator('[data-role="message"]')
    start = read(widget)
    for case, (name, how, text, key) in BAD.items():
        field = widget.locator(f'input[name="{name}"]')
        field.fill("")
        if how == "fill":
            field.fill(text)
        else:
            field.press_sequentially(text)
        settle(page)
        assert message.is_visible(), case
        assert message.text_content() == t[key].replace("{lo}", "-1000").replace("{hi}", "1000"), case
        assert read(widget)["matrices"] == start["matrices"], case  # the last valid state stays
        field.fill("0.5")
        field.blur()
        settle(page)
        assert message.is_hidden(), case
    for name in ("qw", "qx", "qy"):
        fill(page, widget, name, "0")
    last_valid = read(widget)  # q = (0, 0, 0, 0.5): the identity
    fill(page, widget, "qz", "0")
    assert message.text_content() == t["refused-zero-quaternion"]
    after = read(widget)
    assert after["matrices"] == last_valid["matrices"] and after["text"] == last_valid["text"]
    assert "NaN" not in widget.text_content()
    fill(page, widget, "qx", "1")
    assert message.is_hidden()
    assert_matches(widget, NAME, params_of(widget), "after the zero quaternion")
    # q = (0, 1, 0, 0) is a half turn about x: scipy says (±180°, 0°, 0°).
    assert math.isclose(abs(Rotation.from_quat([1, 0, 0, 0]).as_euler("XYZ", degrees=True)[0]), 180.0)
    assert abs(shown_solution(widget, 1)[0]) == 180.0 and shown_solution(widget, 1)[1:] == [0.0, 0.0]


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_the_object_figure_is_described_live_with_its_lock_state(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    figure = widget.locator('svg[data-role="arcball"]')
    t = messages(NAME, lang)

    def described():
        data = api.call(NAME, params_of(widget))
        words = t["axes-desc"].format(x=data["text"]["dir-x"], y=data["text"]["dir-y"], z=data["text"]["dir-z"])
        # The figure's live description, then the hint that says how to turn it.
        return f"{words} {t[data['say']['lock-figure']]} {t['drag-hint']}"

    expect(figure).to_have_accessible_description(described())
    assert t["lock-at-figure"] in described()
    widget.locator("""button[data-turn='{"tz": 1}']""").click()
    settle(page)
    expect(figure).to_have_accessible_description(described())
    assert t["lock-near-figure"] in described()


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_link_carries_the_quaternion_and_the_sequence(site, lang):
    # The quaternion's fields have no slider: a link once set the order but dropped q silently.
    linked = {"qw": 0.3, "qx": 0.1, "qy": -0.2, "qz": 0.9, "order": "yxz", "frame": "extrinsic"}
    query = "&".join(f"euler-recovery-1.{k}={v}" for k, v in linked.items())
    page = site.open(f"{page_of(NAME, lang)}?{query}")
    widget = page.locator("#euler-recovery-1")
    settle(page)
    assert params_of(widget) == linked
    assert widget.locator('[data-role="message"]').is_hidden()
    q = [linked["qx"], linked["qy"], linked["qz"], linked["qw"]]
    shown = np.array([float(c) for c in widget.locator('[data-matrix="R"] [data-cell]').all_text_contents()])
    assert np.allclose(shown.reshape(3, 3), Rotation.from_quat(q).as_matrix(), atol=5.1e-5)
    assert_scipys(widget, linked, "from the link")
