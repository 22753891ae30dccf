"""euler-recovery's data: what it shows is scipy's for the quaternion typed; a drag and a turn
move the object as the arcball and the rotation vector say; bad input is refused by name."""
import contextlib
import io
import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from widgets import api
from widgets.euler_recovery import BALL, PARAMS, QUATERNION, VIEW, per_axis
from widgets.projection import camera_basis
from widgets.rotations import FRAMES, SEQUENCES

component = st.floats(-1, 1, allow_nan=False)
quaternion = st.tuples(component, component, component, component).filter(lambda q: math.hypot(*q) > 0.05)
deg = st.floats(-180, 180, allow_nan=False)
NAME = "euler-recovery"


def call(q, **more):
    return api.call(NAME, {**dict(zip(QUATERNION, q)), **more})


def degrees_shown(text: str) -> float:
    assert text.endswith("°") and re.fullmatch(r"-?\d+\.\d\d", text[:-1]), text
    return float(text[:-1])


def scipy_rotation(q):
    w, x, y, z = q
    return Rotation.from_quat([x, y, z, w])  # scalar last


@settings(max_examples=60)
@given(q=quaternion, order=st.sampled_from(SEQUENCES), frame=st.sampled_from(FRAMES))
def test_matrix_and_solution_1_are_scipys_for_the_quaternion_typed(q, order, frame):
    out = call(q, order=order, frame=frame)
    r = scipy_rotation(q)
    assert np.allclose([float(c) for c in out["matrices"]["R"]], r.as_matrix().reshape(-1), atol=5e-5 + 1e-12)
    if out["root"]["data-lock"] == "true":
        return
    want = r.as_euler(order.upper() if frame == "intrinsic" else order, degrees=True)
    shown = [degrees_shown(out["text"][f"s1-a{n}"]) for n in (1, 2, 3)]
    assert np.abs((np.array(shown) - want + 180) % 360 - 180).max() <= 0.005 + 1e-9
    other = [degrees_shown(out["text"][f"s2-a{n}"]) for n in (1, 2, 3)]
    seq = order.upper() if frame == "intrinsic" else order
    assert np.allclose(Rotation.from_euler(seq, other, degrees=True).as_matrix(), r.as_matrix(), atol=2e-4)
    flat = [v for v in out["text"].values()] + out["matrices"]["R"]
    assert not any("nan" in v.lower() for v in flat)


def test_the_default_is_the_lock_of_x_y_z_where_only_the_sum_is_determined():
    out = api.call(NAME, {})
    assert out["root"] == {"data-lock": "true"} and out["say"]["lock"] == "lock-at"
    with pytest.warns(UserWarning, match="Gimbal lock detected"):
        want = scipy_rotation((0.5, 0.5, 0.5, 0.5)).as_euler("XYZ", degrees=True)
    shown = [degrees_shown(out["text"][f"s1-a{n}"]) for n in (1, 2, 3)]
    assert np.allclose(shown, want, atol=0.005) and shown[2] == 0.0
    assert out["text"]["combination-name"] == "θ₁ + θ₃" and out["text"]["combination"] == "90.00°"
    assert out["text"]["rate"] == "∞" and out["text"]["distance"] == "0.00°"
    assert "gl-hidden" not in out["attrs"]["at-lock"]["class"] and "gl-hidden" in out["attrs"]["off-lock"]["class"]
    # Each family row, built from its own per-axis quaternions, is the same quaternion.
    assert len({out["text"][f"q{r}"] for r in (1, 2, 3, 4)}) == 1
    assert [out["text"][f"q3-f{s}"] for s in (1, 2, 3)] == ["45.00°", "90.00°", "45.00°"]
    assert [out["text"][f"qf{s}-axis"] for s in (1, 2, 3)] == ["x", "y", "z"]
    extrinsic = api.call(NAME, {"frame": "extrinsic"})["text"]  # E = R3 R2 R1: q3 q2 q1
    assert [extrinsic[f"qf{s}-axis"] for s in (1, 2, 3)] == ["z", "y", "x"]


@given(alpha=deg, beta=deg)
def test_at_the_lock_the_per_axis_quaternion_depends_on_alpha_plus_beta_alone(alpha, beta):
    q = per_axis("xyz", "intrinsic", (alpha, 90.0, beta))
    assert np.allclose(q, per_axis("xyz", "intrinsic", (alpha + beta, 90.0, 0.0)), atol=1e-12)
    want = Rotation.from_euler("XYZ", [alpha, 90.0, beta], degrees=True).as_quat()
    assert min(np.abs(np.roll(q, -1) - want).max(), np.abs(np.roll(q, -1) + want).max()) < 1e-12


@settings(max_examples=40)
@given(a=st.tuples(deg, deg, deg), order=st.sampled_from(SEQUENCES), frame=st.sampled_from(FRAMES))
def test_per_axis_quaternions_compose_in_the_conventions_order(a, order, frame):
    seq = order.upper() if frame == "intrinsic" else order
    want = Rotation.from_euler(seq, a, degrees=True).as_matrix()
    q = per_axis(order, frame, a)
    assert np.allclose(scipy_rotation(q).as_matrix(), want, atol=1e-12)


def moved(out, q):
    """The quaternion the fields hold after a gesture (the one typed when it did nothing)."""
    return np.array([float(out["inputs"][k]) for k in QUATERNION]) if "inputs" in out else np.array(q)


@settings(max_examples=30)
@given(q=quaternion, v=st.tuples(*[st.floats(-20, 20)] * 3))
def test_a_turn_is_the_rotation_vector_about_world_axes_applied_after(q, v):
    out = call(q, tx=v[0], ty=v[1], tz=v[2])
    want = (Rotation.from_rotvec(np.radians(v)) * scipy_rotation(q)).as_matrix()
    assert np.allclose(scipy_rotation(moved(out, q)).as_matrix(), want, atol=5e-6)
    assert all(re.fullmatch(r"-?\d\.\d{6}", s) for s in out.get("inputs", {}).values())


def ball_point(x, y):
    """The world point of the arcball's sphere under SVG pixel (x, y), by hand."""
    basis = camera_basis(35.0, 20.0)
    right, up = (x - 160) / (VIEW.scale * BALL), (160 - y) / (VIEW.scale * BALL)
    r = math.hypot(right, up)
    cam = [right / r, up / r, 0.0] if r >= 1 else [right, up, math.sqrt(1 - r * r)]
    return basis.T @ np.array(cam)


@settings(max_examples=30)
@given(q=quaternion, p=st.tuples(*[st.floats(20, 300)] * 4))
def test_a_drag_turns_the_point_under_the_press_to_the_point_under_the_pointer(q, p):
    out = call(q, x0=p[0], y0=p[1], x1=p[2], y1=p[3])
    a, b = ball_point(p[0], p[1]), ball_point(p[2], p[3])
    if np.linalg.norm(np.cross(a, b)) < 1e-6:
        return
    turn = scipy_rotation(moved(out, q)) * scipy_rotation(q).inv()
    assert np.allclose(turn.apply(a), b, atol=1e-5)
    assert np.allclose(turn.as_rotvec() @ a, 0, atol=1e-5) or np.isclose(np.linalg.norm(turn.as_rotvec()), 0)


def test_what_a_gesture_draws_is_what_its_fields_then_give():
    dragged = call((0.5, 0.5, 0.5, 0.5), x0=160, y0=160, x1=190, y1=140, order="zyz")
    fields = {k: float(v) for k, v in dragged.pop("inputs").items()}
    assert api.call(NAME, {**fields, "order": "zyz"}) == dragged
    assert "inputs" not in api.call(NAME, {})  # no gesture: the fields are left as typed


def test_a_one_degree_turn_out_of_the_lock_makes_the_angles_jump():
    up, down = call((0.5, 0.5, 0.5, 0.5), ty=1.0), call((0.5, 0.5, 0.5, 0.5), ty=-1.0)
    assert up["root"]["data-lock"] == down["root"]["data-lock"] == "false"
    a = [degrees_shown(up["text"][f"s1-a{n}"]) for n in (1, 2, 3)]
    b = [degrees_shown(down["text"][f"s1-a{n}"]) for n in (1, 2, 3)]
    assert np.allclose(a, [180.0, 89.0, -90.0], atol=0.01) and np.allclose(b, [0.0, 89.0, 90.0], atol=0.01)
    assert up["say"]["lock"] == "lock-near"


@settings(max_examples=30)
@given(middle=st.floats(-89.9, 89.9), a1=deg, a3=deg)
def test_the_largest_angle_rate_grows_like_one_over_cos_theta2(middle, a1, a3):
    # x-y′-z″: J = Rx(a1) [e_x, e_y, Ry(θ2) e_z]; its smallest singular value is √(1 − |sin θ2|).
    q = np.roll(Rotation.from_euler("XYZ", [a1, middle, a3], degrees=True).as_quat(), 1)
    out = call(q)
    s = math.sin(math.radians(middle))
    assert math.isclose(float(out["text"]["rate"]), 1 / math.sqrt(1 - abs(s)), abs_tol=0.006)
    assert math.isclose(float(out["text"]["det"]), math.cos(math.radians(middle)), abs_tol=6e-5)
    assert out["text"]["det-name"] == "cos θ₂"


def test_the_determinant_is_named_with_its_sign_cos_for_tait_bryan_sin_for_proper_euler():
    names = {(o, f): api.call(NAME, {"order": o, "frame": f})["text"]["det-name"] for o in ("xyz", "zyx", "zxz")
             for f in FRAMES}
    assert names == {("xyz", "intrinsic"): "cos θ₂", ("xyz", "extrinsic"): "cos θ₂",
                     ("zyx", "intrinsic"): "−cos θ₂", ("zyx", "extrinsic"): "−cos θ₂",
                     ("zxz", "intrinsic"): "−sin θ₂", ("zxz", "extrinsic"): "sin θ₂"}


@settings(max_examples=30)
@given(q=quaternion, order=st.sampled_from(SEQUENCES), frame=st.sampled_from(FRAMES))
def test_the_determinant_shown_is_its_name_evaluated_at_the_middle_angle(q, order, frame):
    out = call(q, order=order, frame=frame)
    middle = math.radians(degrees_shown(out["text"]["s1-a2"]))
    name = out["text"]["det-name"]
    value = (math.cos if "cos" in name else math.sin)(middle) * (-1 if name.startswith("−") else 1)
    assert math.isclose(float(out["text"]["det"]), value, abs_tol=2e-4)


@pytest.mark.parametrize("given_params, code", [
    ({"qw": 0, "qx": 0, "qy": 0, "qz": 0}, "zero-quaternion"),
    ({"qw": "0", "qx": "0.0", "qy": "-0", "qz": ".0"}, "zero-quaternion"),
    ({"qx": "abc"}, "not-a-number"), ({"qy": "nan"}, "not-a-number"), ({"qz": math.inf}, "not-a-number"),
    ({"qw": 1001}, "out-of-range"), ({"x1": 1e9}, "out-of-range"), ({"ty": 200}, "out-of-range"),
    ({"order": "xxz"}, "unknown-value"),
])
def test_bad_input_is_refused_with_a_code_never_a_nan(given_params, code):
    assert api.call(NAME, given_params)["error"]["code"] == code


def test_tiny_nonzero_quaternions_are_accepted_and_normalised():
    out = api.call(NAME, {"qw": 1e-300, "qx": 0, "qy": 0, "qz": 0})
    assert out["matrices"]["R"] == ["1.0000", "0.0000", "0.0000", "0.0000", "1.0000", "0.0000",
                                    "0.0000", "0.0000", "1.0000"]
    assert set(PARAMS) == {*QUATERNION, "order", "frame", "x0", "y0", "x1", "y1", "tx", "ty", "tz"}


@pytest.mark.parametrize("q, order, frame", [((0.5, 0.5, 0.5, 0.5), "xyz", "intrinsic"), ((0.9, -0.1, 0.3, 0.2), "zxz", "extrinsic")])
def test_the_snippet_assigns_scipys_angles_and_the_matrix(q, order, frame):
    out = call(q, order=order, frame=frame)
    locked = out["root"]["data-lock"] == "true"
    for lang, script in out["code"]["python"].items():
        namespace = {"__name__": "__main__"}
        if locked:
            with pytest.warns(UserWarning, match="Gimbal lock detected"), contextlib.redirect_stdout(io.StringIO()):
                exec(compile(script, "<snippet>", "exec"), namespace)
        else:
            with contextlib.redirect_stdout(io.StringIO()):
                exec(compile(script, "<snippet>", "exec"), namespace)
        shown = [degrees_shown(out["text"][f"s1-a{n}"]) for n in (1, 2, 3)]
        assert np.abs((namespace["angles"] - shown + 180) % 360 - 180).max() <= 0.005 + 1e-9, lang
        assert np.allclose(namespace["R"], [[float(c) for c in out["matrices"]["R"][3 * r:3 * r + 3]] for r in range(3)],
                           atol=5e-5 + 1e-12), lang
