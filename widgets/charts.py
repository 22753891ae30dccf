"""Line charts as SVG coordinates: a plot box in a fixed viewBox, a scale per axis (linear or
logarithmic), curves as path data in the box's pixels, ticks and a marker at one x. Python
computes every coordinate; the template draws what it is handed."""
import math
from typing import NamedTuple

import numpy as np

WIDTH, HEIGHT = 360.0, 200.0
# The plot box inside the viewBox: room on the left for the y ticks' labels, below for the x's.
LEFT, RIGHT, TOP, BOTTOM = 50.0, 16.0, 10.0, 36.0
BOX = (LEFT, TOP, WIDTH - RIGHT, HEIGHT - BOTTOM)
# What the template draws once: the box and where the axes' names go.
FRAME = {"box": {"x": f"{LEFT:g}", "y": f"{TOP:g}", "width": f"{WIDTH - RIGHT - LEFT:g}", "height": f"{HEIGHT - BOTTOM - TOP:g}"},
         "x-name": {"x": f"{(LEFT + WIDTH - RIGHT) / 2:g}", "y": f"{HEIGHT - 4:g}"},
         "y-name": {"x": "10", "y": f"{(TOP + HEIGHT - BOTTOM) / 2:g}",
                    "transform": f"rotate(-90 10 {(TOP + HEIGHT - BOTTOM) / 2:g})"}}
SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


class Scale(NamedTuple):
    lo: float
    hi: float
    log: bool = False

    def unit(self, v) -> np.ndarray:
        """Where v lies between lo (0) and hi (1), on this scale."""
        v = np.asarray(v, dtype=float)
        if self.log:  # of positive values only: the curves are clipped to the axis, a marker checked
            return (np.log10(v) - math.log10(self.lo)) / (math.log10(self.hi) - math.log10(self.lo))
        return (v - self.lo) / (self.hi - self.lo)


def x_px(scale: Scale, v) -> np.ndarray:
    return LEFT + scale.unit(v) * (WIDTH - RIGHT - LEFT)


def y_px(scale: Scale, v) -> np.ndarray:
    return HEIGHT - BOTTOM - scale.unit(v) * (HEIGHT - BOTTOM - TOP)


def polyline(x, y, cut=None) -> str:
    """Path data through the points (x, y) in pixels, lifted at a non-finite y and before each
    point i where cut[i] (a jump the curve must not bridge)."""
    parts, down = [], False
    for i, (px, py) in enumerate(zip(np.asarray(x, dtype=float), np.asarray(y, dtype=float))):
        if not math.isfinite(py):
            down = False
            continue
        parts.append(f"{'L' if down and not (cut is not None and cut[i]) else 'M'}{px:.1f} {py:.1f}")
        down = True
    return " ".join(parts)


def nice_ceiling(v: float) -> float:
    """The least of 1, 2 or 5 times a power of ten that is ≥ v (v > 0)."""
    power = 10.0 ** math.floor(math.log10(v))
    return next(m * power for m in (1.0, 2.0, 5.0, 10.0) if m * power >= v * (1 - 1e-12))


def power_label(exponent: int) -> str:
    """10 to a whole power, as printed: 10⁻⁹."""
    return "10" + str(exponent).translate(SUPERSCRIPT)


def sci(v: float, digits: int = 2) -> str:
    """A number to `digits` significant digits as printed: 6.9 × 10⁻⁶ (held together by no-break
    spaces, so that a line never parts 6.9 × from 10⁻⁶), but plainly from 0.01 to 999 (0.023, 1.8, 150)."""
    if v == 0.0:
        return "0"
    mantissa, exponent = f"{v:.{digits - 1}e}".split("e")
    power = int(exponent)
    if -2 <= power <= 2:
        return f"{float(mantissa + 'e' + exponent):.{max(0, digits - 1 - power)}f}"
    return f"{mantissa}\u00a0×\u00a0{power_label(power)}"


def ticks(prefix: str, axis: str, scale: Scale, values, labels) -> tuple:
    """The svg attributes and texts of an axis's ticks, keyed `prefix`-`axis`tick-i: each a
    grid line across the box and its label."""
    svg, text = {}, {}
    left, top, right, bottom = BOX
    for i, (v, label) in enumerate(zip(values, labels)):
        key = f"{prefix}-{axis}tick-{i}"
        if axis == "x":
            x = f"{float(x_px(scale, v)):.1f}"
            svg[key] = {"x1": x, "x2": x, "y1": f"{top:g}", "y2": f"{bottom:g}"}
            svg[key + "-label"] = {"x": x, "y": f"{bottom + 14:g}"}
        else:
            y = f"{float(y_px(scale, v)):.1f}"
            svg[key] = {"x1": f"{left:g}", "x2": f"{right:g}", "y1": y, "y2": y}
            svg[key + "-label"] = {"x": f"{left - 5:g}", "y": y}
        text[key] = label
    return svg, text


def marker(key: str, scale: Scale, v: float) -> dict:
    """A vertical line across the box at x = v, hidden when v is off the scale."""
    left, top, right, bottom = BOX
    inside = math.isfinite(v) and (v > 0 or not scale.log) and 0.0 <= float(scale.unit(v)) <= 1.0
    x = f"{float(x_px(scale, v)):.1f}" if inside else f"{left:g}"
    return {key: {"x1": x, "x2": x, "y1": f"{top:g}", "y2": f"{bottom:g}",
                  "visibility": "visible" if inside else "hidden"}}
