"""`euler-recovery`: an orientation (a quaternion typed, or the object dragged) and its Euler
angles in any of the 24 conventions: both solutions, the formulas, the distance from the lock,
how fast the angles must move, and at the lock the family of solutions.

A drag (x0, y0) → (x1, y1) in the figure's SVG pixels turns the object by the arcball; a turn
(tx, ty, tz), a rotation vector in degrees about the world axes, turns it by a fixed step. Both
act on the quaternion given, and the result is handed back (`inputs`) for the four fields,
rounded as the fields show it, so that what is drawn is exactly what the fields then hold.
"""
import math

import numpy as np

from . import quaternion as quat
from .formatting import fmt, fmt_matrix
from .frame_explorer import axis_names
from .params import Angle, Choice, Number, ParamError
from .projection import View
from .recovery import (atan2_text, family, formulas, jacobian, jacobian_sign, lock_formula, middle_text,
                       recover)
from .rotations import FRAMES, SEQUENCES, TAIT_BRYAN, product_order
from .scene import body_axes, figure
from .snippets import euler_recovery as snippet

NAME = "euler-recovery"

COMPONENT = Number(-1000.0, 1000.0, 0.5)
PIXEL = Number(-10000.0, 10000.0, 0.0)
PARAMS = {
    "qw": COMPONENT, "qx": COMPONENT, "qy": COMPONENT, "qz": COMPONENT,
    "order": Choice(SEQUENCES, "xyz"),
    "frame": Choice(FRAMES, "intrinsic"),
    "x0": PIXEL, "y0": PIXEL, "x1": PIXEL, "y1": PIXEL,
    "tx": Angle(-180.0, 180.0, 0.0), "ty": Angle(-180.0, 180.0, 0.0), "tz": Angle(-180.0, 180.0, 0.0),
}
QUATERNION = ("qw", "qx", "qy", "qz")
# A drag or a turn is a gesture, not a state: a link carries its result, the quaternion.
UNLINKED = ("x0", "y0", "x1", "y1", "tx", "ty", "tz")
# The object is seen from a fixed camera: dragging turns the object, not the view.
AZ, EL = 35.0, 20.0
VIEW = View(AZ, EL)
# The arcball: a sphere of this radius (world units) round the object, drawn as its rim.
BALL = 1.2
# Decimals of the quaternion fields after a drag or a turn.
FIELD_DECIMALS = 6
# Within this many degrees of the lock the angles swing hard (1/cos 10° ≈ 5.8).
NEAR_DEG = 10.0
# The family members shown at the lock besides solution 1 (a3 = 0): a3 = 45° and −90°.
FAMILY_THIRDS = (0.0, 45.0, -90.0)


def arcball(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    """The quaternion turning the sphere point under SVG pixel (x0, y0) to the one under
    (x1, y1), about the world axis perpendicular to both (Shoemake's arcball, single angle);
    a point outside the rim is taken onto it."""
    def on_ball(x, y):
        cam = np.array([(x - VIEW.centre) / VIEW.scale / BALL, (VIEW.centre - y) / VIEW.scale / BALL, 0.0])
        r2 = cam[0] ** 2 + cam[1] ** 2
        if r2 >= 1.0:
            cam[:2] /= math.sqrt(r2)
        else:
            cam[2] = math.sqrt(1.0 - r2)
        return VIEW.basis.T @ cam  # camera (right, up, toward) to world

    a, b = on_ball(x0, y0), on_ball(x1, y1)
    axis = np.cross(a, b)
    length = float(np.linalg.norm(axis))
    if length < 1e-12:
        return quat.IDENTITY
    return quat.about(axis / length, math.atan2(length, float(a @ b)))


def turn(tx: float, ty: float, tz: float) -> np.ndarray:
    """The quaternion of the rotation vector (tx, ty, tz) in degrees, about world axes."""
    v = np.radians([tx, ty, tz])
    angle = float(np.linalg.norm(v))
    return quat.IDENTITY if angle == 0.0 else quat.about(v / angle, angle)


def per_axis(order: str, frame: str, angles_deg) -> np.ndarray:
    """The quaternion composed of one quaternion per elementary rotation, in the convention's
    order: q1 q2 q3 intrinsic, q3 q2 q1 extrinsic (as the matrices multiply)."""
    parts = [quat.about(np.eye(3)["xyz".index(a)], math.radians(d)) for a, d in zip(order, angles_deg)]
    first, second, third = (parts[i] for i in product_order(frame))
    return quat.product(quat.product(first, second), third)


def angle_text(deg: float) -> str:
    """An angle as the solutions show it: always 2 decimals."""
    return fmt(deg, 2) + "°"


def vector_text(v, decimals: int = 4) -> str:
    return "(" + ", ".join(fmt(float(x), decimals) for x in v) + ")"


def combination_text(sign: int) -> str:
    return "θ₁ + θ₃" if sign > 0 else "θ₁ − θ₃"


def render(qw, qx, qy, qz, order, frame, x0, y0, x1, y1, tx, ty, tz) -> dict:
    given = np.array([qw, qx, qy, qz])
    try:
        q = quat.normalise(given)
    except ValueError:
        raise ParamError("zero-quaternion", "qw", "0") from None
    gesture = (x0, y0) != (x1, y1) or (tx, ty, tz) != (0.0, 0.0, 0.0)
    inputs = {}
    if gesture:
        moved = quat.product(turn(tx, ty, tz), quat.product(arcball(x0, y0, x1, y1), q))
        inputs = {name: fmt(float(v), FIELD_DECIMALS) for name, v in zip(QUATERNION, moved)}
        given = np.array([float(v) for v in inputs.values()])
        q = quat.normalise(given)
    e = quat.to_matrix(q)
    sol = recover(order, frame, e)
    names = axis_names(order, frame)
    f = formulas(order, frame)

    text = {"unit-q": vector_text(q)}
    for n in range(3):
        text[f"axis-{n + 1}"] = names[n]
        text[f"s1-a{n + 1}"] = angle_text(sol.angles[n])
        text[f"s2-a{n + 1}"] = angle_text(sol.other[n])
    text["f-a1"] = atan2_text(f["a1"])
    text["f-a2"] = middle_text(order, frame)
    text["f-a3"] = atan2_text(f["a3"])
    text["f-lock"] = atan2_text(lock_formula(order, frame, sol.angles[1]))
    text["combination-name"] = combination_text(sol.sign)
    text["combination"] = angle_text(sol.combination)
    text["singular"] = angle_text(sol.middle_singular)
    text["distance"] = fmt(sol.distance, 2) + "°"

    jac = jacobian(order, frame, sol.angles)
    sign = "" if jacobian_sign(order, frame) > 0 else "−"
    text["det-name"] = sign + ("cos θ₂" if order in TAIT_BRYAN else "sin θ₂")
    text["det"] = fmt(float(np.linalg.det(jac)))
    smallest = float(np.linalg.svd(jac, compute_uv=False)[-1])
    text["rate"] = "∞" if sol.lock else fmt(1.0 / smallest, 2)

    # Each row: a solution, its per-axis quaternions in product order, and what they compose to.
    rows = [sol.angles, sol.other] + family(sol, FAMILY_THIRDS[1:])
    slots = product_order(frame)
    for s, i in enumerate(slots, start=1):
        text[f"qf{s}-axis"] = order[i]
    for r, angles in enumerate(rows, start=1):
        for s, i in enumerate(slots, start=1):
            text[f"q{r}-f{s}"] = angle_text(angles[i])
        text[f"q{r}"] = vector_text(per_axis(order, frame, angles))
    text.update(body_axes(e))

    if sol.lock:
        state = "lock-at"
    elif sol.distance < NEAR_DEG:
        state = "lock-near"
    else:
        state = "lock-far"
    svg = figure(e, AZ, EL)
    svg["rim"] = {"cx": fmt(VIEW.centre, 2), "cy": fmt(VIEW.centre, 2), "r": fmt(VIEW.scale * BALL, 2)}
    out = {
        "matrices": {"R": fmt_matrix(e)},
        "text": text,
        "say": {"lock": state, "lock-figure": state + "-figure"},
        "attrs": {"at-lock": {"class": "gl-at-lock" + ("" if sol.lock else " gl-hidden")},
                  "off-lock": {"class": "gl-off-lock" + (" gl-hidden" if sol.lock else "")}},
        "root": {"data-lock": "true" if sol.lock else "false"},
        "svg": svg,
        "code": {"python": snippet(*(float(v) for v in given), order, frame)},
    }
    if inputs:
        out["inputs"] = inputs
    return out
