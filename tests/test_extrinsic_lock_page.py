"""extrinsic-lock in a real Chromium: prerendered equals live equals CPython, and driven through
its controls the lock highlight comes and goes with a2."""
import pytest

from tests.pages import assert_matches, fill, open_live, press

pytestmark = pytest.mark.page
NAME = "extrinsic-lock"
START = {"a1": 20.0, "a2": 90.0, "a3": 30.0}


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_extrinsic_lock_follows_its_controls_and_equals_cpython(browser, site, lang):
    params = dict(START)
    page, widget, live = open_live(browser, site, lang, NAME, params)
    assert "gl-locked" in live["svg"]["lock-line"][0]["class"]
    lock_line = widget.locator('[data-svg="lock-line"]')
    assert lock_line.is_visible()

    fill(page, widget, "a2", "45")
    params["a2"] = 45.0
    free = assert_matches(widget, NAME, params, "a2 45")
    assert "gl-locked" not in free["svg"]["lock-line"][0]["class"] and lock_line.is_hidden()

    press(page, widget, "a3", "ArrowRight", 5)
    params["a3"] = 35.0
    turned = assert_matches(widget, NAME, params, "a3 35")
    assert turned["svg"]["body-z"][0]["x2"] != free["svg"]["body-z"][0]["x2"]

    fill(page, widget, "a2", "-90")
    params["a2"] = -90.0
    minus = assert_matches(widget, NAME, params, "a2 -90")
    assert minus["text"]["combined"][0] == "15°" and minus["text"]["maxdiff"][0] == "0.0000"
    assert lock_line.is_visible()
