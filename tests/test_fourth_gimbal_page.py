"""fourth-gimbal in a real Chromium: prerendered equals live equals CPython, and the rank it
reads follows θ and β as they are typed and stepped with the slider keys."""
import pytest

from tests.pages import assert_matches, fill, open_live, press

pytestmark = pytest.mark.page
NAME = "fourth-gimbal"
START = {"alpha": 30.0, "theta": 90.0, "beta": 20.0, "gamma": 40.0}


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_fourth_gimbal_follows_its_controls_and_equals_cpython(browser, site, lang):
    params = dict(START)
    page, widget, live = open_live(browser, site, lang, NAME, params)
    text = lambda got: {k: v[0] for k, v in got["text"].items()}
    assert (text(live)["rank3"], text(live)["rank"]) == ("2", "3")  # the fourth ring gives it back

    fill(page, widget, "beta", "90")
    params["beta"] = 90.0
    double = assert_matches(widget, NAME, params, "beta 90: locked again")
    assert text(double)["rank"] == "2" and "gl-locked" in double["svg"]["ring4-axis"][0]["class"]
    assert double["svg"]["ring4-pin"] != live["svg"]["ring4-pin"]

    press(page, widget, "beta", "ArrowLeft", 2)
    params["beta"] = 88.0
    near = assert_matches(widget, NAME, params, "beta 88")
    assert text(near)["rank"] == "3" and text(near)["beta-used"] == "88°"

    fill(page, widget, "theta", "60")
    press(page, widget, "gamma", "End")
    params.update(theta=60.0, gamma=180.0)
    free = assert_matches(widget, NAME, params, "theta 60, gamma 180")
    assert (text(free)["rank3"], text(free)["rank"]) == ("3", "3")
    assert free["matrices"]["E4"] != near["matrices"]["E4"]
