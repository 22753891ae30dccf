"""conjugation's data: R_y′(β) by Rodrigues equals Rx(α)Ry(β)Rx(α)⁻¹, and R_y′(β)Rx(α) = Rx(α)Ry(β)."""
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from hooks.markup import render as render_markup
from hooks.markup.conjugation import STRINGS
from widgets import api
from widgets.conjugation import NAME, PARAMS, matrices, render
from widgets.formatting import fmt_matrix
from tests.oracles import PX, ends, page_number, rotation, segment_of, xy

deg = st.floats(-180, 180, allow_nan=False)
CAMERA = {"az": 35.0, "el": 20.0}


def rx(a):
    return Rotation.from_euler("x", a, degrees=True).as_matrix()


def ry(b):
    return Rotation.from_euler("y", b, degrees=True).as_matrix()


@settings(max_examples=200, deadline=None)
@given(alpha=deg, beta=deg)
def test_rodrigues_about_y_prime_equals_the_conjugate(alpha, beta):
    m = matrices(alpha, beta)
    assert np.allclose(m["axis"], rx(alpha) @ [0.0, 1.0, 0.0], atol=1e-15)
    assert np.linalg.norm(m["axis"]) == pytest.approx(1.0, abs=1e-15)
    oracle = Rotation.from_rotvec(np.radians(beta) * m["axis"]).as_matrix()
    assert np.allclose(m["rodrigues"], oracle, atol=1e-12)
    assert np.allclose(m["conjugate"], rx(alpha) @ ry(beta) @ np.linalg.inv(rx(alpha)), atol=1e-12)
    assert np.abs(m["rodrigues"] - m["conjugate"]).max() < 1e-12
    assert page_number(render(alpha, beta, **CAMERA)["text"]["maxdiff"]) < 1e-12


@settings(max_examples=200, deadline=None)
@given(alpha=deg, beta=deg)
def test_the_appendix_identity(alpha, beta):
    m = matrices(alpha, beta)
    intrinsic = Rotation.from_euler("XY", [alpha, beta], degrees=True).as_matrix()
    assert np.allclose(m["RypRx"], intrinsic, atol=1e-12)
    assert np.allclose(m["RxRy"], intrinsic, atol=1e-12)
    assert page_number(render(alpha, beta, **CAMERA)["text"]["maxdiff-product"]) < 1e-12


@settings(deadline=None)
@given(alpha=deg, beta=deg)
def test_matrices_shown_are_the_formatted_math(alpha, beta):
    out = render(alpha, beta, **CAMERA)
    m = matrices(alpha, beta)
    assert out["matrices"] == {k: fmt_matrix(m[k]) for k in ("rodrigues", "conjugate", "RypRx", "RxRy")}
    s, c = np.sin(np.radians(alpha)), np.cos(np.radians(alpha))
    assert [float(v) for v in out["text"]["axis"].strip("()").split(", ")] == pytest.approx([0.0, c, s], abs=5.1e-5)


@settings(deadline=None)
@given(alpha=deg, beta=deg)
def test_the_figure_draws_y_prime_and_the_body_y_axis_lies_on_it(alpha, beta):
    out = render(alpha, beta, **CAMERA)
    y_prime = rx(alpha)[:, 1]
    assert ends(out["svg"]["yp-axis"]) == pytest.approx(segment_of(-1.3 * y_prime, 1.3 * y_prime, **CAMERA), abs=PX)
    label = out["svg"]["yp-axis-label"]
    assert (float(label["x"]), float(label["y"])) == pytest.approx(xy(-1.4 * y_prime, **CAMERA), abs=PX)
    # The body drawn is Rx(α) Ry(β), intrinsic x then y′; its y axis lies on y′ whatever β.
    pose = rotation("XY", [alpha, beta])
    assert np.allclose(pose[:, 1], y_prime, atol=1e-12)
    for i, axis in enumerate("xyz"):
        assert ends(out["svg"][f"body-{axis}"]) == pytest.approx(segment_of(np.zeros(3), pose[:, i], **CAMERA), abs=PX)


def test_defaults_and_examples():
    defaults = {k: p.default for k, p in PARAMS.items()}
    assert defaults == {"alpha": 30.0, "beta": 45.0, "az": 35.0, "el": 20.0}
    out = api.call(NAME, {})
    assert (out["text"]["alpha"], out["text"]["beta"]) == ("30°", "45°")
    assert out["text"]["axis"] == "(0.0000, 0.8660, 0.5000)"
    assert out["text"]["maxdiff"] == "1.1\u00a0×\u00a010⁻¹⁶" and out["text"]["maxdiff-product"] == "5.6\u00a0×\u00a010⁻¹⁷"
    assert render(0.0, 45.0, **CAMERA)["text"]["maxdiff"] == "0"  # y′ is y itself: both ways coincide
    assert api.call(NAME, {"gamma": 1})["error"]["code"] == "unknown-param"


def test_markup_in_each_language_holds_the_prerendered_state():
    data = api.call(NAME, {})
    params = {k: p.default for k, p in PARAMS.items()}
    assert STRINGS["zh"].keys() == STRINGS["en"].keys()
    for lang in ("zh", "en"):
        html = render_markup(NAME, params, data, PARAMS, lang, "w1")
        visible = re.sub(r"<[^>]+>|data-messages=\"[^\"]*\"", " ", html)
        assert bool(re.search(r"[\u4e00-\u9fff]", visible)) == (lang == "zh")
        assert 'data-svg="yp-axis"' in html and html.count('data-role="orbit"') == 1
        for name in ("rodrigues", "conjugate", "RypRx", "RxRy"):
            table = re.search(rf'data-matrix="{name}".*?</table>', html, re.S).group(0)
            assert re.findall(r'<td data-cell="\d">(.*?)</td>', table) == data["matrices"][name]
