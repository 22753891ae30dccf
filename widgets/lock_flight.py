"""`lock-flight`: a body starts at intrinsic x-y′-z″ angles (scipy's 'XYZ') and turns at a constant
angular velocity ω, given in world coordinates, for 10 s. Charts over the whole run, with a marker
at the time shown: the three angles, their exact rates J⁻¹ω, and the quaternion's components.
Beside them the same run integrated by RK4 with the step chosen, by the angles and by the
quaternion, and how far each ends from the exact orientation; and a chart of the digits of the
middle angle that survive near the pole (widgets.pole_digits), with the body's distance marked.
"""
import math

import numpy as np

from . import charts
from . import quaternion as quat
from .attitude import angles_of, integrated, locked, orientations, peak, rates
from .charts import Scale, polyline, sci, x_px, y_px
from .formatting import fmt, fmt_matrix
from .params import Angle, Choice, Number
from .pole_digits import DISTANCES, DTYPES, FORMS, errors, table
from .snippets import lock_flight as snippet

NAME = "lock-flight"

RATE = Number(-90.0, 90.0, 0.0)
PARAMS = {
    "s1": Angle(-180.0, 180.0, 89.5), "s2": Angle(-90.0, 90.0, 0.0), "s3": Angle(-180.0, 180.0, 0.0),
    "w1": RATE, "w2": RATE, "w3": Number(-90.0, 90.0, 18.0),
    "t": Number(0.0, 10.0, 5.0),
    "dt": Choice(("0.1", "0.01", "0.001"), "0.1"),
}
DURATION = 10.0
# Chart samples over the run: every 25 ms, so a sample falls on t = 5 s.
TIMES = np.linspace(0.0, DURATION, 401)
# Three runs under the same turn about the world's z (18°/s, a quarter turn by 5 s): the start's
# tilt a sets how close the body comes to b = 90° at 5 s, 90° − a, so the third passes through.
PRESETS = {
    "far": ((30.0, 0.0, 0.0), (0.0, 0.0, 18.0)),
    "near": ((89.5, 0.0, 0.0), (0.0, 0.0, 18.0)),
    "through": ((90.0, 0.0, 0.0), (0.0, 0.0, 18.0)),
}
TIME = Scale(0.0, DURATION)
ANGLE_SCALE = Scale(-180.0, 180.0)
UNIT_SCALE = Scale(-1.0, 1.0)
DISTANCE = Scale(1e-9, 1e-1, log=True)
ERROR = Scale(1e-17, 1.0, log=True)
# A jump between neighbouring samples larger than this is a wrap or a flip, not motion.
JUMP_DEG = 90.0
# Lock thresholds of libraries (the conventions page tests them): distance to the lock in radians.
THRESHOLDS = {"scipy": 1e-7, "threejs": math.acos(0.9999999)}


def time_ticks(prefix: str) -> tuple:
    return charts.ticks(prefix, "x", TIME, range(0, 11, 2), [f"{v}" for v in range(0, 11, 2)])


def time_chart(prefix: str, scale: Scale, series: dict, cut: dict) -> dict:
    x = x_px(TIME, TIMES)
    return {f"{prefix}-{name}": {"d": polyline(x, y_px(scale, values), cut.get(name))}
            for name, values in series.items()}


def digits_chart(distance: float) -> tuple:
    """The svg and texts of the pole-digits chart, its marker at the body's `distance` (rad)."""
    svg, text = charts.ticks("digits", "x", DISTANCE, [1e-9, 1e-7, 1e-5, 1e-3, 1e-1],
                             [charts.power_label(e) for e in (-9, -7, -5, -3, -1)])
    more_svg, more_text = charts.ticks("digits", "y", ERROR, [1e-16, 1e-12, 1e-8, 1e-4, 1.0],
                                       [charts.power_label(e) for e in (-16, -12, -8, -4, 0)])
    svg.update(more_svg)
    text.update(more_text)
    x = x_px(DISTANCE, DISTANCES)
    for (dtype, form), e in table().items():
        svg[f"digits-{dtype}-{form}"] = {"d": polyline(x, y_px(ERROR, np.clip(e, ERROR.lo, ERROR.hi)))}
    for library, d in THRESHOLDS.items():
        svg.update(charts.marker(f"digits-threshold-{library}", DISTANCE, d))
    svg.update(charts.marker("digits-marker", DISTANCE, distance))
    return svg, text


def render(s1, s2, s3, w1, w2, w3, t, dt) -> dict:
    start, omega = (s1, s2, s3), (w1, w2, w3)
    q = orientations(start, omega, TIMES)
    angles = angles_of(q)
    angle_rates = rates(angles, omega)
    top, top_time = peak(start, omega, TIMES)
    q_now = orientations(start, omega, [t])
    now = angles_of(q_now)[0]
    now_rates = rates(now, omega)
    lock_now = bool(locked(now[1]))
    degrees = np.degrees(angles)
    # as_euler gives ±180° for a half turn, by rounding; charted as one value, it does not jump.
    degrees[degrees <= -180.0 + 1e-9] = 180.0

    cut = {f"a{n + 1}": np.r_[False, np.abs(np.diff(degrees[:, n])) > JUMP_DEG] for n in range(3)}
    svg = time_chart("angles", ANGLE_SCALE, {f"a{n + 1}": degrees[:, n] for n in range(3)}, cut)
    finite = np.abs(angle_rates[np.isfinite(angle_rates)])
    reach = charts.nice_ceiling(max(float(finite.max(initial=0.0)), top, 1.0))
    rate_scale = Scale(-reach, reach)
    svg.update(time_chart("rates", rate_scale, {f"a{n + 1}": angle_rates[:, n] for n in range(3)}, {}))
    svg.update(time_chart("quaternion", UNIT_SCALE, {c: q[:, n] for n, c in enumerate("wxyz")}, {}))
    text = {}
    for prefix, scale, values in (("angles", ANGLE_SCALE, (-180, -90, 0, 90, 180)),
                                  ("rates", rate_scale, (-reach, -reach / 2, 0.0, reach / 2, reach)),
                                  ("quaternion", UNIT_SCALE, (-1.0, -0.5, 0.0, 0.5, 1.0))):
        tick_svg, tick_text = charts.ticks(prefix, "y", scale, values, [f"{v:g}" for v in values])
        x_svg, x_text = time_ticks(prefix)
        svg.update({**tick_svg, **x_svg, **charts.marker(f"{prefix}-marker", TIME, t)})
        text.update({**tick_text, **x_text})

    distance = float(np.pi / 2 - abs(now[1]))
    digits_svg, digits_text = digits_chart(distance)
    svg.update(digits_svg)
    text.update(digits_text)

    say = {"rates-note": "rates-lock" if lock_now else "rates-exact"}
    text.update({"t": fmt(t, 2), "peak-rate": fmt(top, 2), "peak-time": fmt(top_time, 2),
                 "reach": f"{reach:g}", "distance": sci(distance)})
    for n in range(3):
        text[f"angle-{n + 1}"] = fmt(math.degrees(now[n]), 2) + "°"
        text[f"rate-{n + 1}"] = "—" if lock_now else fmt(float(now_rates[n]), 2)
        text[f"range-{n + 1}"] = f"{fmt(degrees[:, n].min(), 2)}° … {fmt(degrees[:, n].max(), 2)}°"
    jumps = [fmt(TIMES[i], 2) for i in sorted(set().union(*(np.flatnonzero(c) for c in cut.values())))]
    text["jump-times"] = ", ".join(jumps)
    say["jumps"] = "jumps-some" if jumps else "jumps-none"
    text["q-start"] = ", ".join(fmt(v, 2) for v in q[0])
    text["q-end"] = ", ".join(fmt(v, 2) for v in q[-1])

    exact = q[-1]  # TIMES ends at DURATION
    by_angles, by_q = integrated(tuple(start), tuple(omega), float(dt), DURATION)
    text["error-quaternion"] = sci(math.degrees(float(quat.angle_between(by_q, exact)))) + "°"
    text["error-euler"] = sci(math.degrees(float(quat.angle_between(by_angles, exact)))) + "°"
    for name, dtype in DTYPES.items():
        for form in FORMS:
            text[f"now-{name}-{form}"] = sci(float(errors([max(distance, 1e-300)], dtype)[form][0]))
    text.update(digit_peaks())
    return {"matrices": {"E": fmt_matrix(quat.to_matrix(q_now[0]))}, "text": text, "svg": svg, "say": say,
            "code": {"python": snippet(start, omega, t)}}


def digit_peaks() -> dict:
    """The pole-digits chart in words: each curve's largest error."""
    return {f"peak-{dtype}-{form}": sci(float(e.max())) for (dtype, form), e in table().items()}
