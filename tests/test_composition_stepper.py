"""composition-stepper's data: each step's poses, the axis in use, and intrinsic x-y′ = extrinsic y-x."""
import re
from html import escape

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from hooks.markup import composition_stepper as markup_module
from hooks.strings import STRINGS
from hooks.markup import render as render_markup
from widgets import api
from widgets.composition_stepper import NAME, PARAMS, body_y, poses, render
from widgets.formatting import fmt_angle, fmt_matrix
from tests.oracles import PX, ends, page_number, segment_of
from widgets.reproducible import fmt_difference

deg = st.floats(-180, 180, allow_nan=False)
frac = st.floats(0, 1, allow_nan=False)
CAMERA = {"az": 35.0, "el": 20.0}


def euler(seq: str, angles) -> np.ndarray:
    return Rotation.from_euler(seq, angles, degrees=True).as_matrix()


@settings(max_examples=100, deadline=None)
@given(a1=deg, a2=deg, t=frac)
def test_each_step_is_scipys_composition_at_fraction_t(a1, a2, t):
    start, first, second = (poses(a1, a2, n, t) for n in (0, 1, 2))
    assert (start["ext"] == np.eye(3)).all() and (start["int"] == np.eye(3)).all()
    assert np.allclose(first["ext"], euler("x", t * a1), atol=1e-12)
    assert (first["int"] == first["ext"]).all()
    # Upper case is intrinsic in scipy: X then the moved Y.
    assert np.allclose(second["ext"], euler("xy", [a1, t * a2]), atol=1e-12)
    assert np.allclose(second["int"], euler("XY", [a1, t * a2]), atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(a1=deg, a2=deg)
def test_intrinsic_xy_is_extrinsic_yx_with_the_angles_reversed(a1, a2):
    out = render(a1, a2, 2.0, 1.0, **CAMERA)
    intrinsic_xy = euler("XY", [a1, a2])
    assert np.allclose(intrinsic_xy, euler("yx", [a2, a1]), atol=1e-12)  # the oracle agrees
    shown = lambda name: np.array([float(c) for c in out["matrices"][name]]).reshape(3, 3)
    assert np.allclose(shown("Eint-xy"), intrinsic_xy, atol=5.1e-5)
    assert np.allclose(shown("Eext-yx"), intrinsic_xy, atol=5.1e-5)
    assert page_number(out["text"]["maxdiff"]) < 1e-12
    same_order = np.abs(intrinsic_xy - euler("xy", [a1, a2])).max()
    assert page_number(out["text"]["maxdiff-same"]) == pytest.approx(same_order, abs=5.1e-5, rel=0.05)


def test_the_same_order_differs_and_the_reversed_one_does_not_at_the_defaults():
    text = api.call(NAME, {})["text"]
    assert text["maxdiff-same"] == text["maxdiff-step"] == "0.4924"
    assert text["maxdiff"] == "1.1\u00a0×\u00a010⁻¹⁶"  # a rounding residue, not an exact zero


@settings(deadline=None)
@given(a1=deg, a2=deg, t=frac, step=st.sampled_from([0.0, 1.0, 2.0]))
def test_matrices_shown_are_the_formatted_poses(a1, a2, t, step):
    out = render(a1, a2, step, t, **CAMERA)
    e = poses(a1, a2, int(step), t)
    assert out["matrices"]["Eext"] == fmt_matrix(e["ext"])
    assert out["matrices"]["Eint"] == fmt_matrix(e["int"])
    diff = np.abs(e["ext"] - e["int"]).max()
    assert out["text"]["maxdiff-step"] == fmt_difference(diff)
    assert all(len(c) == 9 and "nan" not in "".join(c) for c in out["matrices"].values())


@settings(deadline=None)
@given(a1=deg)
def test_the_intrinsic_second_axis_is_where_x_carries_y(a1):
    y_moved = body_y(a1)
    assert np.allclose(y_moved, euler("x", a1) @ [0.0, 1.0, 0.0], atol=1e-15)
    # Turning about y′ leaves the body's y axis on it, whatever the second angle.
    assert np.allclose(poses(a1, 70.0, 2, 1.0)["int"][:, 1], y_moved, atol=1e-12)


@pytest.mark.parametrize("step, ext_axis, int_axis", [
    (0, (1, 0, 0), (1, 0, 0)), (1, (1, 0, 0), (1, 0, 0)), (2, (0, 1, 0), None)])
def test_highlighted_axis_is_the_one_the_step_turns_about(step, ext_axis, int_axis):
    a1 = 40.0
    out = render(a1, 50.0, float(step), 1.0, **CAMERA)
    for frame, axis in (("ext", ext_axis), ("int", int_axis)):
        axis = euler("x", a1) @ [0.0, 1.0, 0.0] if axis is None else np.array(axis, dtype=float)
        line = out["svg"][f"{frame}-axis"]
        assert ends(line) == pytest.approx(segment_of(-1.3 * axis, 1.3 * axis, **CAMERA), abs=PX)
        assert line["visibility"] == ("hidden" if step == 0 else "visible")
        assert out["svg"][f"{frame}-axis-label"]["visibility"] == line["visibility"]
    assert (out["text"]["ext-axis-name"], out["text"]["int-axis-name"]) == (("y", "y′") if step == 2 else ("x", "x"))


def test_axis_y_prime_tilts_with_a1_but_world_y_does_not():
    tilted = render(40.0, 50.0, 2.0, 1.0, **CAMERA)["svg"]
    flat = render(0.0, 50.0, 2.0, 1.0, **CAMERA)["svg"]
    assert tilted["int-axis"] != flat["int-axis"]
    assert tilted["ext-axis"] == flat["ext-axis"]


@pytest.mark.parametrize("step, say, r1, r2", [
    (0.0, ("step-0", "axis-none", "axis-none"), "0°", "0°"),
    (1.0, ("step-1", "axis-x", "axis-x"), "20°", "0°"),
    (1.4, ("step-1", "axis-x", "axis-x"), "20°", "0°"),  # a step between the marks is rounded
    (2.0, ("step-2", "axis-world-y", "axis-body-y"), "40°", "25°"),
])
def test_words_and_factor_angles_follow_the_step(step, say, r1, r2):
    out = render(40.0, 50.0, step, 0.5, **CAMERA)
    assert (out["say"]["step-label"], out["say"]["ext-axis"], out["say"]["int-axis"]) == say
    assert (out["text"]["r1"], out["text"]["r2"]) == (r1, r2)
    n = int(say[0][-1])
    assert [out["attrs"][f"form-{k}"]["class"] for k in range(3)] == [
        "gl-form" if k == n else "gl-form gl-form-off" for k in range(3)]


def test_every_message_python_may_choose_is_translated_and_handed_to_the_runtime():
    chosen = {v for step in (0.0, 1.0, 2.0) for v in render(40.0, 50.0, step, 1.0, **CAMERA)["say"].values()}
    assert chosen == set(markup_module.SAY_KEYS)
    for lang in ("zh", "en"):
        assert set(markup_module.SAY_KEYS) <= set(markup_module.STRINGS[lang])
    assert markup_module.STRINGS["zh"].keys() == markup_module.STRINGS["en"].keys()


def test_markup_in_each_language():
    data = api.call(NAME, {})
    params = {k: p.default for k, p in PARAMS.items()}
    cjk = re.compile(r"[\u4e00-\u9fff]")
    for lang in ("zh", "en"):
        html = render_markup(NAME, params, data, PARAMS, lang, "w1")
        assert 'data-animate="t" data-animate-on="step"' in html
        assert """data-nudge='{"step": -1}'""" in html and """data-nudge='{"step": 1}'""" in html
        # The step's sentence is the slider's valuetext, kept in step by the runtime (data-valuetext).
        sentence = escape(markup_module.STRINGS[lang][data["say"]["step-label"]])
        assert ('<input type="range" id="w1-step" name="step" min="0" max="2" step="1" value="2"'
                f' aria-valuetext="{sentence}" data-valuetext="step-label">') in html
        assert html.count('data-role="orbit"') == 2
        visible = re.sub(r"<[^>]+>|data-messages=\"[^\"]*\"", " ", html)
        assert bool(cjk.search(visible)) == (lang == "zh")
        assert STRINGS[lang]["reset-camera"] in html
        for name in ("Eext", "Eint", "Eint-xy", "Eext-yx"):
            table = re.search(rf'data-matrix="{name}".*?</table>', html, re.S).group(0)
            assert re.findall(r'<td data-cell="\d">(.*?)</td>', table) == data["matrices"][name]


def test_api_call_matches_render_with_defaults_and_refuses_unknown_params():
    defaults = {k: p.default for k, p in PARAMS.items()}
    assert defaults == {"a1": 40.0, "a2": 50.0, "step": 2.0, "t": 1.0, "az": 35.0, "el": 20.0}
    out = api.call(NAME, {})
    # Both frames at the last step: Ry(50°) Rx(40°) about world y, Rx(40°) Ry(50°) about y′.
    assert np.abs(np.array([float(c) for c in out["matrices"]["Eext"]]).reshape(3, 3)
                  - euler("xy", [40, 50])).max() <= 0.5e-4 + 1e-12
    assert np.abs(np.array([float(c) for c in out["matrices"]["Eint"]]).reshape(3, 3)
                  - euler("XY", [40, 50])).max() <= 0.5e-4 + 1e-12
    assert api.call(NAME, {"a3": 1})["error"]["code"] == "unknown-param"
    assert api.call(NAME, {"step": 3})["error"]["code"] == "out-of-range"
    assert fmt_angle(defaults["a1"]) == render(**defaults)["text"]["a1"]
