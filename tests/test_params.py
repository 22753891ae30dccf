"""Parameters: what the hook and the worker accept, and what they refuse."""
import math

import pytest

from widgets import api
from widgets.frame_explorer import PARAMS
from widgets.params import Number, ParamError, validate


def test_defaults_fill_what_is_not_given():
    assert validate(PARAMS, {}) == {k: p.default for k, p in PARAMS.items()}


@pytest.mark.parametrize("given, code", [
    ({"a1": "abc"}, "not-a-number"), ({"a1": "nan"}, "not-a-number"), ({"a1": math.nan}, "not-a-number"),
    ({"a1": math.inf}, "not-a-number"), ({"a1": "1e999"}, "not-a-number"), ({"a1": "1,5"}, "not-a-number"),
    ({"a1": True}, "not-a-number"), ({"a1": None}, "not-a-number"), ({"a1": 180.5}, "out-of-range"),
    ({"el": -91}, "out-of-range"), ({"order": "xxy"}, "unknown-value"), ({"frame": "Intrinsic"}, "unknown-value"),
    ({"zoom": 2}, "unknown-param"),
])
def test_bad_parameters_are_refused(given, code):
    with pytest.raises(ParamError) as err:
        validate(PARAMS, given)
    assert err.value.code == code
    assert err.value.param == next(iter(given))


@pytest.mark.parametrize("value, shown", [(math.inf, "inf"), (-math.inf, "-inf"), (math.nan, "nan")])
def test_a_value_that_is_no_finite_number_is_refused_showing_it(value, shown):
    assert api.call("frame-explorer", {"a1": value}) == {
        "error": {"code": "not-a-number", "param": "a1", "value": shown}}


def test_a_refusal_that_escapes_says_what_was_refused():
    with pytest.raises(ParamError, match=r"^out-of-range: a1=200\.0$"):
        validate(PARAMS, {"a1": 200.0})


def test_decimal_strings_and_numbers_are_accepted():
    p = validate(PARAMS, {"a1": "-12.5", "a2": 90, "a3": "+.5", "order": "zyz"})
    assert (p["a1"], p["a2"], p["a3"], p["order"]) == (-12.5, 90.0, 0.5, "zyz")


def test_api_refuses_unknown_widgets_and_bad_values_without_running_them():
    assert api.call("__import__", {})["error"]["code"] == "unknown-widget"
    assert api.call("frame-explorer", {"a1": "os.system('x')"})["error"] == {
        "code": "not-a-number", "param": "a1", "value": "os.system('x')"}


@pytest.mark.parametrize("value, code", [("abc", "not-a-number"), (math.nan, "not-a-number"),
                                         (True, "not-a-number"), (1.01, "out-of-range"), (-0.5, "out-of-range")])
def test_a_number_that_is_not_an_angle_is_checked_like_one(value, code):
    spec = {"t": Number(0.0, 1.0, 0.5)}
    assert validate(spec, {"t": " .25 "}) == {"t": 0.25} and validate(spec, {}) == {"t": 0.5}
    with pytest.raises(ParamError) as err:
        validate(spec, {"t": value})
    assert (err.value.code, err.value.param) == (code, "t")
