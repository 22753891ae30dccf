"""gimbal-lock-lab in a real Chromium: prerendered equals live equals CPython, and driven through
its controls (typed angles, slider keys, the nudge buttons) it keeps equal to CPython."""
import pytest

from tests.pages import assert_matches, fill, nudge, open_live, press, read, settle

pytestmark = pytest.mark.page
NAME = "gimbal-lock-lab"
START = {"alpha": 30.0, "theta": 90.0, "beta": 20.0}
AGAINST, AGAINST_BACK = '{"alpha": 10, "beta": -10}', '{"alpha": -10, "beta": 10}'
TOGETHER = '{"alpha": 10, "beta": 10}'


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_lab_follows_its_controls_and_equals_cpython(browser, site, lang):
    params = dict(START)
    page, widget, live = open_live(browser, site, lang, NAME, params)

    # At the lock, turning α and β against each other moves the rings but not E.
    nudge(page, widget, AGAINST)
    params.update(alpha=40.0, beta=10.0)
    after = assert_matches(widget, NAME, params, "nudged at the lock")
    assert after["inputs"]["alpha"] == "40" and after["inputs"]["beta"] == "10"
    assert after["matrices"]["E"] == live["matrices"]["E"]
    assert after["svg"]["ring1-pin"][0]["cx"] != live["svg"]["ring1-pin"][0]["cx"]  # the outer ring turned
    assert after["text"]["rank"][0] == "2" and after["text"]["maxdiff"][0] == "0.0000"

    # Off the lock the same button changes E.
    fill(page, widget, "theta", "60")
    params["theta"] = 60.0
    off = assert_matches(widget, NAME, params, "theta 60")
    nudge(page, widget, AGAINST_BACK)
    params.update(alpha=30.0, beta=20.0)
    moved = assert_matches(widget, NAME, params, "nudged at 60")
    assert moved["matrices"]["E"] != off["matrices"]["E"]
    assert moved["text"]["maxdiff"][0] != "0.0000"

    # Near the lock, then into the snap with the slider's arrow keys.
    fill(page, widget, "theta", "88")
    params["theta"] = 88.0
    near = assert_matches(widget, NAME, params, "theta 88")
    assert near["text"]["theta-used"][0] == "88°" and near["text"]["rank"][0] == "3"
    press(page, widget, "theta", "ArrowRight")
    params["theta"] = 89.0
    snapped = assert_matches(widget, NAME, params, "theta 89, snapped")
    assert snapped["text"]["theta-used"][0] == "90°" and snapped["text"]["zpoints"][0] == "1"
    assert "gl-locked" in snapped["svg"]["ring3-front"][0]["class"]

    # At -90° it is α − β that counts: turning them together leaves E as it was.
    fill(page, widget, "theta", "-90")
    params["theta"] = -90.0
    minus = assert_matches(widget, NAME, params, "theta -90")
    nudge(page, widget, TOGETHER)
    params.update(alpha=40.0, beta=30.0)
    together = assert_matches(widget, NAME, params, "together at -90")
    assert together["matrices"]["E"] == minus["matrices"]["E"]
    assert together["svg"]["trace-x-tip"] == minus["svg"]["trace-x-tip"]
    assert read(widget)["matrices"]["collapsed"] == minus["matrices"]["collapsed"]

    # Both figures share one camera: an arrow key on either orbits both; reset brings it home.
    widget.locator('svg[data-role="orbit"]').nth(1).press("ArrowLeft")
    settle(page)
    params["az"] = 40.0
    orbited = assert_matches(widget, NAME, params, "camera az 40")
    assert orbited["svg"]["ring1-axis"] != together["svg"]["ring1-axis"]
    assert orbited["svg"]["trace-world-x"] != together["svg"]["trace-world-x"]
    assert orbited["matrices"] == together["matrices"]
    widget.locator('[data-role="reset-camera"]').click()
    settle(page)
    assert read(widget) == together
