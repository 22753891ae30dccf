"""Expectations for the figures that share no code with widgets/: the camera built with scipy
from the viewing direction, world-to-SVG written out by hand, and geometric checks on the
drawn coordinates. Nothing here imports the package under test."""
import re

import numpy as np
from scipy.spatial.transform import Rotation

# A figure's viewBox is 320 px wide; a plain figure shows world points within 1.45 of the origin.
SIZE = 320.0
EXTENT = 1.45
# The body the figures draw: a box of these half-sizes along its own x, y and z.
BOX_HALF = np.array([0.62, 0.38, 0.14])
# Coordinates are written with 2 decimals: half a unit of the last one, and a little rounding.
PX = 0.0051


def camera(az: float, el: float) -> np.ndarray:
    """Rows: screen right, screen up, toward the viewer. The viewer sits at azimuth `az` about
    world z and elevation `el` above the xy-plane: the frame Rz(az) Ry(−el) carries x toward
    the viewer, and y (horizontal) to the right, so z stays up at el = 0."""
    frame = Rotation.from_euler("ZY", [az, -el], degrees=True).as_matrix()
    return np.stack([frame[:, 1], frame[:, 2], frame[:, 0]])


def to_svg(points, az: float, el: float, extent: float = EXTENT) -> np.ndarray:
    """(n, 3) world points to (n, 3): SVG x, SVG y (which grows downward), depth toward the viewer."""
    cam = np.asarray(points, dtype=float).reshape(-1, 3) @ camera(az, el).T
    scale = SIZE / 2.0 / extent
    return np.column_stack([SIZE / 2 + scale * cam[:, 0], SIZE / 2 - scale * cam[:, 1], cam[:, 2]])


def xy(point, az, el, extent=EXTENT) -> tuple:
    x, y, _ = to_svg([point], az, el, extent)[0]
    return x, y


def ends(attrs: dict) -> np.ndarray:
    """A drawn line's two ends, [[x1, y1], [x2, y2]]."""
    return np.array([[float(attrs["x1"]), float(attrs["y1"])], [float(attrs["x2"]), float(attrs["y2"])]])


def segment_of(a, b, az, el, extent=EXTENT) -> np.ndarray:
    """Where the line from world point a to b must be drawn, as `ends` reads it."""
    return to_svg([a, b], az, el, extent)[:, :2]


def polygon_points(points: str) -> np.ndarray:
    return np.array([[float(v) for v in p.split(",")] for p in points.split()])


def path_points(d: str) -> np.ndarray:
    """Every coordinate pair of an SVG path (M and L commands)."""
    pairs = re.findall(r"[ML](-?[\d.]+),(-?[\d.]+)", d)
    return np.array([[float(x), float(y)] for x, y in pairs]).reshape(-1, 2)


def rotation(seq: str, angles_deg) -> np.ndarray:
    """scipy's matrix: upper-case `seq` intrinsic (Rx Ry Rz for 'XYZ'), lower case extrinsic."""
    return Rotation.from_euler(seq, angles_deg, degrees=True).as_matrix().reshape(3, 3)


def chain(axes: str, angles_deg) -> np.ndarray:
    """Turns about moved axes in the order given, any number of them: R(axes[0]) R(axes[1]) ..."""
    out = np.eye(3)
    for axis, angle in zip(axes, angles_deg):
        out = out @ rotation(axis, [angle])
    return out


def circle_residue(points2d, centre, normal, radius, az, el, extent=EXTENT) -> float:
    """How far drawn points are from the circle of `radius` about `centre` in the plane
    perpendicular to `normal`: each point is written as centre + r (c u + s v) on screen, and
    the result is the largest | c² + s² − 1 | (0 for points on that circle, whatever u, v)."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    u = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    origin = to_svg([centre], az, el, extent)[0, :2]
    basis = to_svg([centre + radius * u, centre + radius * v], az, el, extent)[:, :2] - origin
    cs = np.linalg.solve(basis.T, (np.asarray(points2d) - origin).T)
    return float(np.abs((cs ** 2).sum(axis=0) - 1.0).max())


def circle_conditioning(normal, az, el) -> float:
    """A unit circle's shortest semi-axis on screen, in world units: 0 when seen edge-on."""
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    return float(abs(n @ camera(az, el)[2]))


_SUPER = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def page_number(text: str) -> float:
    """A number as the page prints it, read by hand: 2062.67, 0.4924, 9.1 × 10⁻⁸ (its spaces
    no-break), with or without its degree sign."""
    text = text.rstrip("°")
    if "×" in text:
        mantissa, power = text.split("\u00a0×\u00a010")
        return float(f"{mantissa}e{power.translate(_SUPER)}")
    return float(text)
