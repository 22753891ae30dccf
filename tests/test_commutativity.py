"""commutativity's data: both products, their difference in closed form, and when they agree."""
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from hooks.markup import commutativity as markup_module
from hooks.markup import render as render_markup
from widgets import api
from widgets.commutativity import NAME, PARAMS, products, render
from widgets.formatting import fmt_matrix
from widgets.reproducible import fmt_difference
from tests.oracles import PX, ends, page_number, rotation, segment_of

CJK = re.compile(r"[\u4e00-\u9fff]")
SPECIAL = (0.0, 180.0, -180.0, 90.0, -90.0)
# Angles away from the special ones by more than rounding can hide (sin of 1e-6° is ~1.7e-8).
deg = st.one_of(st.sampled_from(SPECIAL), st.floats(-180, 180, allow_nan=False).filter(lambda a: abs(a) > 1e-6 or a == 0))
CAMERA = {"az": 35.0, "el": 20.0}


def closed_form_difference(theta: float, phi: float) -> np.ndarray:
    """Rx(θ)Rz(φ) − Rz(φ)Rx(θ), multiplied out by hand."""
    s, c = np.sin(np.radians(theta)), np.cos(np.radians(theta))
    S, C = np.sin(np.radians(phi)), np.cos(np.radians(phi))
    return np.array([[0.0, -S * (1 - c), -s * S],
                     [-S * (1 - c), 0.0, -s * (1 - C)],
                     [s * S, -s * (1 - C), 0.0]])


def cells(out, name) -> np.ndarray:
    return np.array([float(v) for v in out["matrices"][name]]).reshape(3, 3)


@settings(max_examples=150, deadline=None)
@given(theta=deg, phi=deg)
def test_products_are_scipys(theta, phi):
    xz, zx = products(theta, phi)
    # Intrinsic X then Z' is Rx Rz; intrinsic Z then X' is Rz Rx.
    assert np.allclose(xz, Rotation.from_euler("XZ", [theta, phi], degrees=True).as_matrix(), atol=1e-12)
    assert np.allclose(zx, Rotation.from_euler("ZX", [phi, theta], degrees=True).as_matrix(), atol=1e-12)


@settings(max_examples=150, deadline=None)
@given(theta=deg, phi=deg)
def test_difference_shown_is_the_closed_form(theta, phi):
    out = render(theta, phi, **CAMERA)
    want = closed_form_difference(theta, phi)
    xz, zx = products(theta, phi)
    assert np.allclose(xz - zx, want, atol=1e-12)
    assert out["matrices"]["diff"] == fmt_matrix(xz - zx)
    assert np.allclose(cells(out, "diff"), want, atol=5.1e-5)
    assert out["matrices"]["RxRz"] == fmt_matrix(xz) and out["matrices"]["RzRx"] == fmt_matrix(zx)
    assert page_number(out["text"]["maxdiff"]) == pytest.approx(np.abs(want).max(), abs=5.1e-5, rel=0.05)


def commute(theta: float, phi: float) -> bool:
    """From the closed form: all entries vanish iff θ = 0, φ = 0, or both are ±180°."""
    return theta == 0 or phi == 0 or (abs(theta) == 180 and abs(phi) == 180)


@settings(max_examples=200, deadline=None)
@given(theta=deg, phi=deg)
def test_they_commute_exactly_at_the_special_angles_only(theta, phi):
    out = render(theta, phi, **CAMERA)
    assert out["say"]["verdict"] == ("commute" if commute(theta, phi) else "differ")
    assert (out["text"]["maxdiff"] == "0") == commute(theta, phi)


@pytest.mark.parametrize("theta, phi, maxdiff, verdict", [
    (90.0, 90.0, "1.0000", "differ"), (0.0, 37.0, "0", "commute"), (-12.0, 0.0, "0", "commute"),
    (180.0, -180.0, "0", "commute"), (180.0, 90.0, "2.0000", "differ"), (30.0, 45.0, "0.3536", "differ"),
])
def test_examples(theta, phi, maxdiff, verdict):
    out = render(theta, phi, **CAMERA)
    assert (out["text"]["maxdiff"], out["say"]["verdict"]) == (maxdiff, verdict)


def test_the_article_example_quarter_turns():
    out = render(90.0, 90.0, **CAMERA)
    assert out["matrices"]["RxRz"] == fmt_matrix(np.array([[0, -1, 0], [0, 0, -1], [1, 0, 0]], dtype=float))
    assert out["matrices"]["RzRx"] == fmt_matrix(np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], dtype=float))


@settings(deadline=None)
@given(theta=deg, phi=deg)
def test_each_figure_draws_the_box_of_its_product(theta, phi):
    out = render(theta, phi, **CAMERA)
    # Rx(θ) Rz(φ) is intrinsic x then z′; Rz(φ) Rx(θ) intrinsic z then x′.
    for prefix, e in (("xz-", rotation("XZ", [theta, phi])), ("zx-", rotation("ZX", [phi, theta]))):
        for i, axis in enumerate("xyz"):
            line = out["svg"][f"{prefix}body-{axis}"]
            assert ends(line) == pytest.approx(segment_of(np.zeros(3), e[:, i], **CAMERA), abs=PX)


def test_messages_and_defaults():
    for lang in ("zh", "en"):
        assert set(markup_module.SAY_KEYS) <= set(markup_module.STRINGS[lang])
    assert markup_module.STRINGS["zh"].keys() == markup_module.STRINGS["en"].keys()
    defaults = {k: p.default for k, p in PARAMS.items()}
    assert defaults == {"theta": 90.0, "phi": 90.0, "az": 35.0, "el": 20.0}
    out = api.call(NAME, {})
    assert out["matrices"]["RxRz"] == ["0.0000", "-1.0000", "0.0000", "0.0000", "0.0000", "-1.0000",
                                       "1.0000", "0.0000", "0.0000"]
    assert (out["text"]["theta"], out["text"]["phi"], out["say"]["verdict"]) == ("90°", "90°", "differ")
    assert api.call(NAME, {"psi": 1})["error"]["code"] == "unknown-param"
    assert fmt_difference(0.0) == render(0.0, 10.0, **CAMERA)["text"]["maxdiff"]


def test_markup_in_each_language_holds_the_prerendered_state():
    data = api.call(NAME, {})
    params = {k: p.default for k, p in PARAMS.items()}
    for lang in ("zh", "en"):
        html = render_markup(NAME, params, data, PARAMS, lang, "w1")
        visible = re.sub(r"<[^>]+>|data-messages=\"[^\"]*\"", " ", html)
        assert bool(CJK.search(visible)) == (lang == "zh")
        assert html.count('data-role="orbit"') == 2 and 'data-az="35" data-el="20"' in html
        assert markup_module.STRINGS[lang]["differ"] in html
        for name in ("RxRz", "RzRx", "diff"):
            table = re.search(rf'data-matrix="{name}".*?</table>', html, re.S).group(0)
            assert re.findall(r'<td data-cell="\d">(.*?)</td>', table) == data["matrices"][name]
