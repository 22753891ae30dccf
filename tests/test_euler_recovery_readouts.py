"""euler-recovery's written readouts: each formula shown, evaluated on the matrix, gives scipy's
angle; the unit quaternion, the axis names, the lock's words and classes, the rate and the rim
are what a hand computation says."""
import math
import re
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.oracles import EXTENT, SIZE
from widgets import api
from widgets.rotations import FRAMES, SEQUENCES

NAME = "euler-recovery"
SUBSCRIPT = str.maketrans("₁₂₃", "123")


def call(q, **more) -> dict:
    return api.call(NAME, {**dict(zip(("qw", "qx", "qy", "qz"), q)), **more})


def entry(term: str, e: np.ndarray) -> float:
    """`R₂₃` or `−R₂₃` (1-based row and column of the matrix R shown) read from e."""
    match = re.fullmatch(r"(−?)R([₁₂₃])([₁₂₃])", term.strip())
    assert match, term
    row, col = (int(d.translate(SUBSCRIPT)) - 1 for d in match.groups()[1:])
    return (-1.0 if match.group(1) else 1.0) * e[row, col]


def evaluate(formula: str, e: np.ndarray) -> float:
    """The degrees a shown formula (`atan2(a, b)`, `asin(a)`, `acos(a)`) gives on e."""
    name, args = re.fullmatch(r"(atan2|asin|acos)\((.*)\)", formula).groups()
    values = [entry(a, e) for a in args.split(",")]
    return math.degrees({"atan2": math.atan2, "asin": math.asin, "acos": math.acos}[name](*values))


def same_angle(a: float, b: float, tol: float = 1e-6) -> bool:
    return abs((a - b + 180.0) % 360.0 - 180.0) <= tol


def scipy_seq(order: str, frame: str) -> str:
    return order.upper() if frame == "intrinsic" else order  # scipy: upper case is intrinsic


def as_q(rotation: Rotation) -> tuple:
    x, y, z, w = rotation.as_quat()  # scalar last
    return w, x, y, z


@pytest.mark.parametrize("frame", FRAMES)
@pytest.mark.parametrize("order", SEQUENCES)
def test_each_formula_shown_gives_scipys_angle_on_the_matrix(order, frame):
    rotation = Rotation.from_euler(scipy_seq(order, frame), [35.0, 50.0, -120.0], degrees=True)
    text = call(as_q(rotation), order=order, frame=frame)["text"]
    e, want = rotation.as_matrix(), rotation.as_euler(scipy_seq(order, frame), degrees=True)
    for n in (1, 2, 3):
        assert same_angle(evaluate(text[f"f-a{n}"], e), want[n - 1]), (n, text[f"f-a{n}"])


@pytest.mark.parametrize("frame", FRAMES)
@pytest.mark.parametrize("order", SEQUENCES)
@pytest.mark.parametrize("side", [0, 1])
def test_at_either_lock_the_lock_formula_gives_the_first_angle_scipy_keeps(order, frame, side):
    # Tait–Bryan orders lock at ±90°, proper Euler ones at 0° and 180°.
    middle = (90.0, -90.0)[side] if order[0] != order[2] else (0.0, 180.0)[side]
    rotation = Rotation.from_euler(scipy_seq(order, frame), [35.0, middle, -20.0], degrees=True)
    out = call(as_q(rotation), order=order, frame=frame)
    assert out["root"] == {"data-lock": "true"}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's "Gimbal lock detected": it sets the third angle to 0
        first = rotation.as_euler(scipy_seq(order, frame), degrees=True)[0]
    assert same_angle(evaluate(out["text"]["f-lock"], rotation.as_matrix()), first), out["text"]["f-lock"]


@pytest.mark.parametrize("frame, names", [("intrinsic", ["z", "x′", "y″"]), ("extrinsic", ["z", "x", "y"])])
def test_the_axes_are_named_as_the_article_names_them(frame, names):
    text = call((1.0, 0.0, 0.0, 0.0), order="zxy", frame=frame)["text"]
    assert [text[f"axis-{n}"] for n in (1, 2, 3)] == names


def test_the_unit_quaternion_is_written_with_four_decimals():
    # (2, 2, 2, 2) has length 4: each component is 0.5.
    assert call((2.0, 2.0, 2.0, 2.0))["text"]["unit-q"] == "(0.5000, 0.5000, 0.5000, 0.5000)"
    assert call((3.0, 0.0, -4.0, 0.0))["text"]["unit-q"] == "(0.6000, 0.0000, -0.8000, 0.0000)"


@pytest.mark.parametrize("pitch, name", [(90.0, "θ₁ + θ₃"), (-90.0, "θ₁ − θ₃")])
def test_the_lock_names_the_sum_at_plus_90_and_the_difference_at_minus_90(pitch, name):
    # E(α, ±90°, β) = Rx(α ± β) Ry(±90°): only the sum, or only the difference, is determined.
    rotation = Rotation.from_euler("XYZ", [30.0, pitch, 20.0], degrees=True)
    out = call(as_q(rotation))
    assert out["text"]["combination-name"] == name
    assert out["say"] == {"lock": "lock-at", "lock-figure": "lock-at-figure"}
    assert out["attrs"] == {"at-lock": {"class": "gl-at-lock"}, "off-lock": {"class": "gl-off-lock gl-hidden"}}


@pytest.mark.parametrize("middle, state", [(60.0, "lock-far"), (85.0, "lock-near")])
def test_off_the_lock_the_words_say_how_far_and_the_lock_panel_hides(middle, state):
    rotation = Rotation.from_euler("XYZ", [10.0, middle, 20.0], degrees=True)
    out = call(as_q(rotation))
    assert out["say"] == {"lock": state, "lock-figure": state + "-figure"}
    assert out["attrs"] == {"at-lock": {"class": "gl-at-lock gl-hidden"}, "off-lock": {"class": "gl-off-lock"}}
    # The largest angle rate, 1 / √(1 − |sin θ₂|) (see test_euler_recovery), written with 2 decimals.
    assert out["text"]["rate"] == f"{1 / math.sqrt(1 - math.sin(math.radians(middle))):.2f}"


def test_the_arcball_rim_is_drawn_around_the_figures_centre():
    rim = call((1.0, 0.0, 0.0, 0.0))["svg"]["rim"]
    # The ball's radius is 1.2 world units, drawn at the figures' scale (SIZE / 2 per EXTENT).
    assert rim == {"cx": f"{SIZE / 2:.2f}", "cy": f"{SIZE / 2:.2f}", "r": f"{SIZE / 2 / EXTENT * 1.2:.2f}"}


def test_a_zero_quaternion_is_refused_naming_qw_and_zero():
    assert call((0.0, 0.0, 0.0, 0.0)) == {"error": {"code": "zero-quaternion", "param": "qw", "value": "0"}}


@pytest.mark.parametrize("order, middle, distance", [
    ("xyz", 0.5, "89.50°"), ("xyz", -0.5, "89.50°"),   # Tait–Bryan: the nearer of ±90°
    ("zxz", 90.5, "89.50°"), ("zxz", 89.5, "89.50°"),  # proper Euler: the nearer of 0° and 180°
])
def test_the_distance_to_the_lock_is_to_the_nearer_singular_middle_angle(order, middle, distance):
    rotation = Rotation.from_euler(order.upper(), [20.0, middle, 30.0], degrees=True)
    assert call(as_q(rotation), order=order)["text"]["distance"] == distance


@pytest.mark.parametrize("order, frame", [("xyz", "intrinsic"), ("zyx", "extrinsic"), ("zxz", "intrinsic")])
def test_off_the_lock_the_combination_shown_is_its_name_evaluated(order, frame):
    rotation = Rotation.from_euler(scipy_seq(order, frame), [20.0, 50.0, 30.0], degrees=True)
    text = call(as_q(rotation), order=order, frame=frame)["text"]
    a1, a3 = (float(text[f"s1-a{n}"][:-1]) for n in (1, 3))
    value = a1 + a3 if text["combination-name"] == "θ₁ + θ₃" else a1 - a3
    assert same_angle(float(text["combination"][:-1]), value, 0.011)
