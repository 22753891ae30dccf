"""lock-flight against independent oracles: scipy's rotations and angles for the motion, finite
differences of scipy's angles for the rates, scipy's exact orientation for the integrators'
errors, hand computations for the charts' geometry and the digits near the pole."""
import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings, strategies as st
from scipy.spatial.transform import Rotation

from tests.oracles import page_number
from widgets import api, attitude, charts, pole_digits
from widgets.lock_flight import PRESETS, TIMES

angle = st.floats(-180.0, 180.0)
middle = st.floats(-90.0, 90.0)
rate = st.floats(-90.0, 90.0)
starts = st.tuples(angle, middle, angle)
omegas = st.tuples(rate, rate, rate)
times = st.floats(0.0, 10.0)
DOCS = Path(__file__).parents[1] / "docs"


def scipy_angles(start, omega, t) -> np.ndarray:
    """The angles at t, degrees, as the contract defines them (scipy's lock warning silenced: the
    tests that need it ask for it)."""
    r0 = Rotation.from_euler("XYZ", start, degrees=True)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Gimbal lock detected")
        return (Rotation.from_rotvec(np.multiply.outer(np.atleast_1d(t), omega), degrees=True) * r0).as_euler(
            "XYZ", degrees=True)


number = page_number  # a number as the page prints it


def wrapped(a, b) -> np.ndarray:
    """a − b in degrees, wrapped into (−180°, 180°]."""
    return (np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0


def preset(key: str, **more) -> dict:
    start, omega = PRESETS[key]
    return {**{f"s{n + 1}": start[n] for n in range(3)}, **{f"w{n + 1}": omega[n] for n in range(3)}, **more}


def params(start, omega, t, dt="0.1") -> dict:
    return {**{f"s{n + 1}": start[n] for n in range(3)}, **{f"w{n + 1}": omega[n] for n in range(3)}, "t": t, "dt": dt}


@settings(max_examples=60, deadline=None)
@given(start=starts, omega=omegas, t=times)
def test_the_angles_shown_are_scipys(start, omega, t):
    data = api.call("lock-flight", params(start, omega, t))
    want = scipy_angles(start, omega, t)[0]
    got = [number(data["text"][f"angle-{n}"]) for n in (1, 2, 3)]
    assume(abs(abs(want[1]) - 90.0) > 1e-4)  # at the lock scipy's split of θ1 and θ3 is its own choice
    assert np.abs(wrapped(got, want)).max() <= 0.005 + 1e-9


@settings(max_examples=40, deadline=None)
@given(start=starts, omega=omegas)
def test_the_charted_angles_are_scipys_at_every_sample(start, omega):
    got = np.degrees(attitude.angles_of(attitude.orientations(start, omega, TIMES)))
    want = scipy_angles(start, omega, TIMES)
    away = np.abs(np.abs(want[:, 1]) - 90.0) > 1e-3
    assert np.abs(wrapped(got, want))[away].max() <= 1e-7
    assert np.abs(got[:, 1] - want[:, 1]).max() <= 1e-7  # the middle angle everywhere


def finite_difference(start, omega, t, h=1e-5) -> np.ndarray:
    before, after = scipy_angles(start, omega, [t - h, t + h])
    return wrapped(after, before) / (2 * h)


@settings(max_examples=80, deadline=None)
@given(start=starts, omega=omegas, t=st.floats(0.01, 9.99))
def test_the_rates_are_finite_differences_of_scipys_angles(start, omega, t):
    b = scipy_angles(start, omega, t)[0][1]
    assume(math.cos(math.radians(b)) > 0.05)
    got = attitude.rates_at(start, omega, [t])[0]
    assert np.allclose(got, finite_difference(start, omega, t), rtol=1e-5, atol=1e-4)


def test_the_rates_are_not_given_at_the_lock():
    data = api.call("lock-flight", preset("through", t=5.0))
    assert [data["text"][f"rate-{n}"] for n in (1, 2, 3)] == ["—"] * 3
    assert data["say"]["rates-note"] == "rates-lock"
    with pytest.warns(UserWarning, match="Gimbal lock detected"):  # scipy's own verdict: the lock
        (Rotation.from_rotvec([0.0, 0.0, 90.0], degrees=True) * Rotation.from_euler("x", 90, degrees=True)).as_euler("XYZ")
    assert api.call("lock-flight", preset("through", t=4.9))["say"]["rates-note"] == "rates-exact"


def test_a_near_misss_rates_peak_at_the_turns_rate_over_the_sine_of_the_miss():
    """A turn about the world z from (θ1, 0, 0) keeps θ1 + θ3's partner fixed: at 5 s, θ1 = 0 and
    θ̇3 = ω_z / cos θ2 = 18° / sin 0.5° (the closed form, by hand)."""
    data = api.call("lock-flight", preset("near"))
    assert number(data["text"]["peak-rate"]) == pytest.approx(18.0 / math.sin(math.radians(0.5)), rel=1e-4)
    assert number(data["text"]["peak-time"]) == pytest.approx(5.0, abs=0.01)
    # Finite differences of scipy's angles on a fine grid around 5 s never exceed the peak.
    dense = [np.abs(finite_difference(*PRESETS["near"], t, 1e-6)).max() for t in np.linspace(4.95, 5.05, 201)]
    assert max(dense) <= number(data["text"]["peak-rate"]) * (1 + 1e-4)
    assert max(dense) >= number(data["text"]["peak-rate"]) * (1 - 1e-3)


@settings(max_examples=30, deadline=None)
@given(start=starts, omega=omegas)
def test_the_peak_is_at_least_every_rate_on_a_finer_grid(start, omega):
    top, when = attitude.peak(start, omega, TIMES)
    fine = attitude.largest(attitude.rates_at(start, omega, np.linspace(0.0, 10.0, 4001)))
    assert top >= np.nanmax(fine) * (1 - 1e-9)
    assert attitude.largest(attitude.rates_at(start, omega, [when]))[0] == pytest.approx(top)


def test_the_presets_reach_the_lock_as_the_page_says():
    for key, closest in (("far", 30.0), ("near", 89.5), ("through", 90.0)):
        b = scipy_angles(*PRESETS[key], TIMES)[:, 1]
        assert b.max() == pytest.approx(closest, abs=1e-9)
        assert TIMES[np.argmax(b)] == 5.0
    far = api.call("lock-flight", preset("far"))
    assert number(far["text"]["peak-rate"]) < 21.0
    # Through the lock θ1 and θ3 jump by 180° at once: (90°, θ2, 0°) before, (−90°, θ2, 180°) after.
    before, after = scipy_angles(*PRESETS["through"], [4.99, 5.01])
    assert np.allclose(before[[0, 2]], [90.0, 0.0], atol=1e-6) and np.allclose(after[[0, 2]], [-90.0, 180.0], atol=1e-6)
    near = scipy_angles(*PRESETS["near"], [4.9, 5.1])
    assert near[0][0] == pytest.approx(74.47, abs=0.005) and near[1][0] == pytest.approx(-74.47, abs=0.005)


def integration_errors(start, omega, step) -> tuple:
    """Degrees between each integrated orientation and scipy's exact one at 10 s."""
    exact = Rotation.from_rotvec(10.0 * np.asarray(omega), degrees=True) * Rotation.from_euler("XYZ", start, degrees=True)
    out = []
    for q in attitude.integrated(tuple(start), tuple(omega), step, 10.0):
        got = Rotation.from_quat(np.roll(q, -1))  # scipy is scalar last
        out.append(math.degrees((got * exact.inv()).magnitude()))
    return tuple(out)


@settings(max_examples=25, deadline=None)
@given(start=starts, omega=omegas)
def test_both_integrators_are_fourth_order_away_from_the_lock(start, omega):
    b = scipy_angles(start, omega, np.linspace(0.0, 10.0, 2001))[:, 1]
    assume(np.cos(np.radians(b)).min() > 0.5 and np.linalg.norm(omega) > 10.0)
    coarse, fine = integration_errors(start, omega, 0.1), integration_errors(start, omega, 0.05)
    for c, f in zip(coarse, fine):
        assume(c > 1e-9)  # above rounding
        assert 8.0 <= c / f <= 32.0  # 2⁴ = 16 for a fourth-order method


def test_the_angles_integration_fails_near_the_lock_and_the_quaternions_does_not():
    near, through, far = (api.call("lock-flight", preset(k)) for k in ("near", "through", "far"))
    assert number(near["text"]["error-euler"]) > 1.0
    assert number(near["text"]["error-quaternion"]) < 1e-6
    assert integration_errors(*PRESETS["near"], 0.1)[0] == pytest.approx(number(near["text"]["error-euler"]), rel=0.05)
    # Through the lock the angles' error falls only about tenfold per tenfold step: first order.
    errors = [integration_errors(*PRESETS["through"], h)[0] for h in (0.1, 0.01, 0.001)]
    assert all(5.0 <= a / b <= 20.0 for a, b in zip(errors, errors[1:]))
    assert number(far["text"]["error-euler"]) < 1e-5
    # The quaternion's error does not depend on where the body starts (to the digits shown at 0.1 s;
    # at 0.01 s it nears rounding).
    assert len({api.call("lock-flight", preset(k))["text"]["error-quaternion"] for k in PRESETS}) == 1


def test_the_page_states_the_presets_numbers():
    near = api.call("lock-flight", preset("near"))
    peak = f"{round(number(near['text']['peak-rate'])):,}".replace(",", "{,}")
    for lang in ("zh", "en"):
        page = (DOCS / f"lock-flight.{lang}.md").read_text(encoding="utf-8")
        assert peak in page and "74.5°" in page and "$21°$" in page, lang
        through = [integration_errors(*PRESETS["through"], h)[0] for h in (0.1, 0.01, 0.001)]
        left, sep, right = ("(", ", ", ")") if lang == "en" else ("（", "、", "）")
        assert left + sep.join(f"${e:.{n}f}°$" for e, n in zip(through, (1, 2, 3))) + right in page, lang
        assert f"${integration_errors(*PRESETS['near'], 0.1)[0]:.1f}°$" in page
        far = integration_errors(*PRESETS["far"], 0.1)[0]
        assert f"{far / 10 ** math.floor(math.log10(far)):.1f} \\times 10^{{{math.floor(math.log10(far))}}}" in page


def path_points(d: str) -> list:
    return [tuple(map(float, p)) for p in re.findall(r"[ML](-?[\d.]+) (-?[\d.]+)", d)]


def test_a_curve_point_lands_where_a_hand_computation_puts_it():
    """The far preset's θ2 at t = 5 s is 30°. The box spans x 50 … 344 and y 10 … 164 of a
    360 × 200 viewBox: t = 5 is x = 50 + 294/2 = 197; 30° is y = 164 − 154 · 210/360 = 74.17."""
    data = api.call("lock-flight", preset("far", t=5.0))
    assert path_points(data["svg"]["angles-a2"]["d"])[200] == (197.0, 74.2)
    assert data["svg"]["angles-marker"]["x1"] == "197.0"
    # The near miss's rates reach 2062.67°/s: the axis runs to ±5000, 2500 at y = 164 − 154 · 3/4.
    near = api.call("lock-flight", preset("near"))
    assert [near["text"][f"rates-ytick-{i}"] for i in range(5)] == ["-5000", "-2500", "0", "2500", "5000"]
    assert near["svg"]["rates-ytick-3"]["y1"] == "48.5"
    # The pole-digits marker: the body 0.5° from the lock, at log10(π/360) on a 10⁻⁹ … 10⁻¹ axis.
    x = 50 + 294 * (math.log10(math.radians(0.5)) + 9) / 8
    assert float(near["svg"]["digits-marker"]["x1"]) == pytest.approx(x, abs=0.06)
    assert near["svg"]["digits-marker"]["visibility"] == "visible"


def test_the_quaternion_curves_never_jump():
    for key in PRESETS:
        q = attitude.orientations(*PRESETS[key], TIMES)
        assert np.abs(np.diff(q, axis=0)).max() < 0.02  # 18°/s for 25 ms moves a component ≤ 0.004
        want = Rotation.from_rotvec(np.multiply.outer(TIMES, PRESETS[key][1]), degrees=True) * \
            Rotation.from_euler("XYZ", PRESETS[key][0], degrees=True)
        assert np.allclose(np.abs(np.sum(np.roll(q, -1, axis=1) * want.as_quat(), axis=1)), 1.0)


def test_an_angle_that_wraps_is_a_jump_in_the_chart_and_its_description():
    data = api.call("lock-flight", preset("through"))
    assert data["text"]["jump-times"] == "5.03" and data["say"]["jumps"] == "jumps-some"
    assert len(path_points(data["svg"]["angles-a1"]["d"])) == 401 and data["svg"]["angles-a1"]["d"].count("M") == 2
    far = api.call("lock-flight", preset("far"))
    assert far["text"]["jump-times"] == "" and far["say"]["jumps"] == "jumps-none"


def test_float32_loses_the_ratio_of_the_epsilons_more_than_float64():
    ratio = np.finfo(np.float32).eps / np.finfo(np.float64).eps  # 2**29
    table = pole_digits.table()
    for form, far in (("atan2", slice(None)), ("asin", pole_digits.DISTANCES >= 1e-3)):
        r = table["float32", form][far] / table["float64", form][far] / ratio
        assert 0.1 <= r.min() and r.max() <= 10.0, form


def test_the_digits_follow_the_hand_estimates():
    d, eps = pole_digits.DISTANCES, np.finfo(np.float64).eps
    table = pole_digits.table()
    # Below about √ε, cos d rounds to 1, arcsin gives exactly π/2 and all of d is lost (d·1.15 at the
    # far end of the 16 rows).
    small = d * 1.15 ** 2 < 2 * eps
    assert np.allclose(table["float64", "asin"][small], d[small] * 1.15, rtol=1e-12)
    # Above it, the rounding of E13 costs at most ε/2 over sin d, plus half a unit in b's last place.
    mid = d >= 1e-7
    assert np.all(table["float64", "asin"][mid] <= eps / 2 / np.sin(d[mid]) + eps)
    assert np.all(table["float64", "asin"][mid] >= eps / 64 / d[mid])  # and it is not a lucky zero
    # The atan2 form stays within a unit of b's last place near π/2 (2.2 × 10⁻¹⁶) everywhere.
    assert table["float64", "atan2"].max() <= 2.3e-16
    assert table["float32", "atan2"].max() <= 1.2e-7


def test_the_thresholds_sit_where_the_libraries_put_them():
    data = api.call("lock-flight", {})
    x = lambda d: 50 + 294 * (math.log10(d) + 9) / 8
    assert float(data["svg"]["digits-threshold-scipy"]["x1"]) == pytest.approx(x(1e-7), abs=0.06)
    # three.js: |E13| ≥ 0.9999999, i.e. cos d ≥ 0.9999999.
    assert float(data["svg"]["digits-threshold-threejs"]["x1"]) == pytest.approx(x(math.acos(0.9999999)), abs=0.06)
    assert charts.sci(math.acos(0.9999999)) == "4.5\u00a0×\u00a010⁻⁴"


def test_the_thresholds_are_cited_from_the_sources_installed():
    """The files the page names hold the thresholds it states, in the versions the tests run."""
    root = Path(__file__).parents[1]
    euler_js = (root / "node_modules" / "three" / "src" / "math" / "Euler.js").read_text(encoding="utf-8")
    assert "setFromRotationMatrix" in euler_js and "Math.abs( m13 ) < 0.9999999" in euler_js
    import transforms3d.euler
    assert "_EPS4 = np.finfo(float).eps * 4.0" in Path(transforms3d.euler.__file__).read_text(encoding="utf-8")
    assert 4 * np.finfo(float).eps == pytest.approx(8.9e-16, rel=0.01)
    assert Rotation.__module__ == "scipy.spatial.transform._rotation"  # compiled from _rotation.pyx
    with pytest.warns(UserWarning, match="Gimbal lock detected"):
        Rotation.from_euler("XYZ", [0.0, math.pi / 2 - 0.9e-7, 0.0]).as_euler("XYZ")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Rotation.from_euler("XYZ", [0.0, math.pi / 2 - 1.1e-7, 0.0]).as_euler("XYZ")


def test_a_narrow_spike_between_samples_is_found():
    """Missing the lock by 0.01°, θ̇3 peaks at 18° / sin 0.01° (by hand) for well under a
    millisecond: far narrower than the 25 ms between samples."""
    top, when = attitude.peak((89.99, 0.0, 0.0), (0.0, 0.0, 18.0), TIMES)
    assert top == pytest.approx(18.0 / math.sin(math.radians(0.01)), rel=1e-4)
    assert when == pytest.approx(5.0, abs=1e-4)
    # Far from it the same turn peaks at 5 s too, where θ1 = 0 and θ2 = 30°: θ̇3 = 18° / cos 30°.
    assert attitude.peak((30.0, 0.0, 0.0), (0.0, 0.0, 18.0), TIMES)[0] == pytest.approx(18.0 / math.cos(math.radians(30)), rel=1e-6)


def test_rates_at_and_near_the_lock():
    at = attitude.rates(np.array([[math.pi / 2, math.pi / 2, 0.0]]), (0.0, 0.0, 18.0))
    assert np.isnan(at).all()
    near = attitude.rates(np.array([[0.0, math.pi / 2 - 1e-6, 0.0]]), (0.0, 0.0, 18.0))[0]
    # θ̇3 = ω_z cos θ1 / cos θ2 and θ̇1 = −θ̇3 sin θ2, by hand.
    assert near[2] == pytest.approx(18.0 / math.sin(1e-6), rel=1e-9)
    assert near[0] == pytest.approx(-near[2] * math.cos(1e-6), rel=1e-9) and near[1] == pytest.approx(0.0, abs=1e-9)
    assert attitude.locked(np.array([math.pi / 2 - 0.9e-7, -math.pi / 2 + 0.9e-7, math.pi / 2 - 1.1e-7])).tolist() == [True, True, False]


def test_a_body_at_rest_stays_at_its_start():
    q = attitude.orientations((10.0, 20.0, 30.0), (0.0, 0.0, 0.0), TIMES)
    want = Rotation.from_euler("XYZ", [10, 20, 30], degrees=True).as_quat()
    assert q.shape == (401, 4) and np.allclose(np.roll(q, -1, axis=1), want)
    assert np.all(attitude.rates_at((10.0, 20.0, 30.0), (0.0, 0.0, 0.0), [1.0]) == 0.0)


def test_the_readouts_in_words_by_hand():
    near = api.call("lock-flight", preset("near"))["text"]
    assert near["t"] == "5.00" and near["reach"] == "5000"
    # q0 = (cos 44.75°, sin 44.75°, 0, 0); half a turn about z later, (0, 0, sin 44.75°, cos 44.75°).
    assert near["q-start"] == "0.71, 0.70, 0.00, 0.00" and near["q-end"] == "0.00, 0.00, 0.70, 0.71"
    assert near["distance"] == charts.sci(math.radians(0.5)) == "8.7\u00a0×\u00a010⁻³"
    assert [near[f"angles-ytick-{i}"] for i in range(5)] == ["-180", "-90", "0", "90", "180"]
    assert [near[f"quaternion-ytick-{i}"] for i in range(5)] == ["-1", "-0.5", "0", "0.5", "1"]
    assert [near[f"angles-xtick-{i}"] for i in range(6)] == ["0", "2", "4", "6", "8", "10"]
    assert [near[f"digits-xtick-{i}"] for i in range(5)] == ["10⁻⁹", "10⁻⁷", "10⁻⁵", "10⁻³", "10⁻¹"]
    assert [near[f"digits-ytick-{i}"] for i in range(5)] == ["10⁻¹⁶", "10⁻¹²", "10⁻⁸", "10⁻⁴", "10⁰"]
    far = api.call("lock-flight", preset("far", t=0.0))
    assert far["text"]["range-2"] == "0.00° … 30.00°" and far["text"]["reach"] == "50"
    assert far["svg"]["digits-marker"]["visibility"] == "hidden"  # π/2 from the lock, off the scale
    # At the body's distance the errors are those of the hand estimate: ε/2 over sin d, and more.
    d, eps = math.radians(0.5), np.finfo(np.float64).eps
    assert 0 < number(near["now-float64-asin"]) <= eps / 2 / math.sin(d) + eps
    assert number(near["now-float32-asin"]) > 1e3 * number(near["now-float64-asin"])
    table = pole_digits.table()
    assert number(near["peak-float64-asin"]) == pytest.approx(table["float64", "asin"].max(), rel=0.05)


def test_the_digits_chart_spans_its_axes():
    svg = api.call("lock-flight", {})["svg"]
    for key in ("digits-float64-asin", "digits-float64-atan2", "digits-float32-asin", "digits-float32-atan2"):
        points = path_points(svg[key]["d"])
        assert len(points) == 81 and points[0][0] == 50.0 and points[-1][0] == 344.0, key
        assert all(10.0 <= y <= 164.0 for _, y in points), key
    # 10⁻¹⁶ on an axis from 10⁻¹⁷ to 1: a seventeenth of the way up.
    assert svg["digits-ytick-0"]["y1"] == f"{164 - 154 / 17:.1f}" and svg["digits-ytick-4"]["y1"] == "10.0"
    # The rates' axis: ±reach at the box's edges.
    assert svg["rates-ytick-0"]["y1"] == "164.0" and svg["rates-ytick-4"]["y1"] == "10.0"


def test_at_the_lock_the_angles_are_scipys_choice():
    """scipy sets θ3 = 0 at the lock and puts θ1 + θ3 in θ1: through the lock at 5 s, (90°, 90°, 0°)."""
    got = np.degrees(attitude.angles_of(attitude.orientations(*PRESETS["through"], [5.0])))[0]
    assert np.allclose(got, [90.0, 90.0, 0.0], atol=1e-9)
    assert np.allclose(got, scipy_angles(*PRESETS["through"], 5.0)[0], atol=1e-9)


def test_a_peak_at_the_start_of_the_run_is_found_there():
    """The near miss at half the speed (9°/s: closest at 10 s, then not for another 20 s), started
    1 ms after its closest approach: the rates fall from t = 0, and the peak is at 0 s, never at a
    time before the run."""
    omega = (0.0, 0.0, 9.0)
    start = tuple(scipy_angles(PRESETS["near"][0], omega, 10.001)[0])
    top, when = attitude.peak(start, omega, TIMES)
    assert when == 0.0
    assert top == pytest.approx(attitude.largest(attitude.rates_at(start, omega, [0.0]))[0])
