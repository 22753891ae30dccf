"""The rotated object drawn in every 3D figure: world axes, body axes and a box."""
import numpy as np

from .formatting import fmt
from .projection import View

# Half-sizes of the box standing for the rotated object, along body x, y, z.
BOX = np.array([0.62, 0.38, 0.14])
_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
# Each face: its body-axis name, and the four corner indices of _SIGNS in order.
_FACES = (
    ("x", (4, 5, 7, 6)), ("x", (0, 2, 3, 1)),
    ("y", (2, 6, 7, 3)), ("y", (0, 1, 5, 4)),
    ("z", (1, 3, 7, 5)), ("z", (0, 4, 6, 2)),
)


# Least distance, in SVG units, between the centres of a world axis's label and a body axis's.
LABEL_GAP = 26.0


def world_label(view: View, unit: np.ndarray, body_labels: np.ndarray) -> dict:
    """Where a world axis's label goes: past the axis's end, moved on along the axis as drawn until
    it is LABEL_GAP from every body axis's label (a body axis on a world axis, as at the lock,
    would put one label on the other)."""
    (cx, cy, _), (x, y, _) = view.project([np.zeros(3), 1.36 * unit])
    centre, start = np.array([cx, cy]), np.array([x, y])
    reach = float(np.hypot(*(start - centre)))
    ray = (start - centre) / reach if reach > 1e-9 else np.array([0.0, -1.0])  # seen end on: up
    t = reach
    for along, off in sorted(((float((b - centre) @ ray), b - centre) for b in body_labels), key=lambda c: c[0]):
        across = float(np.hypot(*(off - along * ray)))
        if across < LABEL_GAP and abs(t - along) < np.sqrt(LABEL_GAP ** 2 - across ** 2):
            t = along + np.sqrt(LABEL_GAP ** 2 - across ** 2)
    x, y = centre + t * ray
    return {"x": fmt(x, 2), "y": fmt(y, 2)}


def figure(e: np.ndarray, az: float, el: float, prefix: str = "") -> dict:
    """SVG attributes of world axes, body axes and the box rotated by E, keys led by `prefix`."""
    view = View(az, el)
    svg = {}
    body_labels = view.project(1.13 * e.T)[:, :2]
    for i, axis in enumerate("xyz"):
        unit = np.eye(3)[i]
        svg[f"{prefix}world-{axis}"] = view.segment(-1.25 * unit, 1.25 * unit)
        svg[f"{prefix}world-{axis}-label"] = world_label(view, unit, body_labels)
        tip = e[:, i]
        away = view.project([tip])[0, 2] < 0
        svg[f"{prefix}body-{axis}"] = {**view.segment(np.zeros(3), tip),
                                       "stroke-dasharray": "5 4" if away else "none"}
        svg[f"{prefix}body-{axis}-label"] = view.point(1.13 * tip)
    corners = (_SIGNS * BOX) @ e.T
    depth = view.project(corners)[:, 2]
    faces = sorted(_FACES, key=lambda f: depth[list(f[1])].mean())  # painter's order
    for slot, (axis, idx) in enumerate(faces):
        svg[f"{prefix}face-{slot}"] = {"points": view.polygon(corners[list(idx)]),
                                       "class": f"face face-{axis}"}
    return svg




def body_axes(e: np.ndarray, prefix: str = "") -> dict:
    """Where each body axis points, as world coordinates to 2 decimals, for the figure's
    description: columns of E, keys `{prefix}dir-x` etc."""
    return {f"{prefix}dir-{axis}": "(" + ", ".join(fmt(float(v), 2) for v in e[:, i]) + ")"
            for i, axis in enumerate("xyz")}
