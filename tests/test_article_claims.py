"""Sentences of the article and the widgets' strings that state a number or a convention, each
checked against an independent computation (scipy, a Hamilton product written out here, or a
dense sampling), in both languages."""
import math
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hooks.markup import MODULES
from tests.site_map import ORDER
from widgets import api
from widgets.interpolation import PRESETS

ROOT = Path(__file__).resolve().parent.parent
# The article and its companion pages, one text per language.
PAGE = {lang: {page: (ROOT / "docs" / f"{page}.{lang}.md").read_text(encoding="utf-8") for page in ORDER}
        for lang in ("zh", "en")}
ARTICLE = {lang: "\n".join(PAGE[lang].values()) for lang in ("zh", "en")}


def hamilton(p, q):
    """The Hamilton product of two scalar-first quaternions (ij = k)."""
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def about(axis: str, degrees: float) -> np.ndarray:
    half = math.radians(degrees) / 2
    return np.array([math.cos(half)] + [math.sin(half) * (a == axis) for a in "xyz"])


def test_the_rate_readout_is_the_length_of_the_rate_vector_for_the_worst_unit_turn():
    # At θ2 = 89° of x-y′-z″: J by finite differences of scipy's rotations, then |J⁻¹ω| over a
    # dense set of unit turns ω (1°/s about every direction of a Fibonacci sphere).
    angles = np.radians([0.0, 89.0, 0.0])
    base = Rotation.from_euler("XYZ", angles)
    h = 1e-7
    jac = np.column_stack([(Rotation.from_euler("XYZ", angles + h * np.eye(3)[k]) * base.inv()).as_rotvec() / h
                           for k in range(3)])
    n = 200_000
    z = 1 - 2 * (np.arange(n) + 0.5) / n
    phi = np.arange(n) * math.pi * (3 - math.sqrt(5))
    omegas = np.column_stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z])
    rates = np.linalg.solve(jac, omegas.T).T  # θ̇ for each unit ω
    worst_length = np.linalg.norm(rates, axis=1).max()
    worst_single = np.abs(rates).max()
    q = base.as_quat()
    shown = float(api.call("euler-recovery", {"qw": q[3], "qx": q[0], "qy": q[1], "qz": q[2]})["text"]["rate"])
    assert abs(shown - worst_length) < 0.01, (shown, worst_length)
    # The largest single angle's rate is another number (1/cos 89° = 57.30), so the label must
    # name the length of θ̇, not "the largest rate".
    assert abs(worst_single - 1 / math.cos(math.radians(89))) < 0.01 and shown - worst_single > 20
    strings = MODULES["euler-recovery"].STRINGS
    assert "θ̇" in strings["en"]["rate"] and "length" in strings["en"]["rate"]
    assert "θ̇" in strings["zh"]["rate"] and "长度" in strings["zh"]["rate"]


def test_at_the_lock_a_member_whose_angle_wrapped_gives_minus_q_the_same_rotation():
    # θ1 + θ3 = 150° at θ2 = 90°: the member θ3 = 0 and the member θ3 = −90°, whose θ1 = 240°
    # is wrapped to −120°, compose opposite quaternions.
    first = hamilton(hamilton(about("x", 150), about("y", 90)), about("z", 0))
    wrapped = hamilton(hamilton(about("x", -120), about("y", 90)), about("z", -90))
    assert np.allclose(wrapped, -first, atol=1e-12)
    assert np.allclose(wrapped, [-0.1830127, -0.6830127, -0.1830127, -0.6830127], atol=1e-6)
    assert "gives $q$ or $-q$" in ARTICLE["en"] and "给出的都是 $q$ 或 $-q$" in ARTICLE["zh"]


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_figure_5_calls_the_twice_moved_z_axis_z_double_prime(lang):
    module = MODULES["figure-stepper"]
    for text in (module.CAPTIONS[lang]["5"], module.STRINGS[lang]["lock-label-5"], module.STRINGS[lang]["fig5-locked"]):
        assert "z″" in text and "z′" not in text, (lang, text)


def turned(path) -> float:
    """The angle a sampled path of rotations turns through, in degrees."""
    return math.degrees(sum((b * a.inv()).magnitude() for a, b in zip(path[:-1], path[1:])))


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_the_presets_are_described_with_their_own_values(lang):
    text = PAGE[lang]["interpolation"][PAGE[lang]["interpolation"].index("2\\Omega"):]
    pairs = re.findall(r"\$\((-?\d+)°, (-?\d+)°, (-?\d+)°\)\$[^$]*?\$\((-?\d+)°, (-?\d+)°, (-?\d+)°\)\$", text)
    described = {(tuple(map(float, p[:3])), tuple(map(float, p[3:]))) for p in pairs}
    assert described == set(PRESETS.values())
    for start, end in PRESETS.values():
        a, b = (Rotation.from_euler("XYZ", x, degrees=True) for x in (start, end))
        apart = math.degrees((b * a.inv()).magnitude())
        linear = turned([Rotation.from_euler("XYZ", np.add(start, t * np.subtract(end, start)), degrees=True)
                         for t in np.linspace(0, 1, 20_001)])
        assert f"${apart:.2f}°$" in text, (start, end, apart)
        assert f"${linear:.2f}°$" in text, (start, end, linear)


CONVENTIONS = {
    "en": ["right-handed", "columns", "active", "anticlockwise", "Hamilton's, $ij = k$", "q\\,\\mathbf{v}\\,q^{-1}",
           "world coordinates"],
    "zh": ["右手系", "列向量", "主动", "逆时针", "哈密顿约定，$ij = k$", "q\\,\\mathbf{v}\\,q^{-1}", "用世界坐标表示"],
}


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_the_conventions_table_states_each_convention_once(lang):
    table = re.search(r"^\| (?:Convention|约定) \|.*?(?=\n\n)", ARTICLE[lang], re.M | re.S).group(0)
    rows = table.splitlines()[2:]
    assert len(rows) == 6
    for phrase in CONVENTIONS[lang]:
        assert table.count(phrase) == 1, (lang, phrase)


def test_theta2_from_atan2_survives_the_lock_where_arcsin_does_not():
    # Within 1e-4 rad of the lock, through a quaternion → matrix round trip (scipy's).
    rng = np.random.default_rng(7)
    n = 100_000
    t2 = math.pi / 2 - rng.uniform(0, 1e-4, n)
    e = Rotation.from_quat(Rotation.from_euler("XYZ", np.column_stack(
        [rng.uniform(-3, 3, n), t2, rng.uniform(-3, 3, n)])).as_quat()).as_matrix()
    robust = np.arctan2(e[:, 0, 2], np.hypot(e[:, 0, 0], e[:, 0, 1]))
    assert np.abs(robust - t2).max() < 1e-12
    outside = np.abs(e[:, 0, 2]) > 1
    assert outside.any()  # arcsin has no value there
    inside = ~outside
    assert np.abs(np.arcsin(e[inside, 0, 2]) - t2[inside]).max() > 1e-9
