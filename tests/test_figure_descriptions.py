"""Every figure of every widget has a <desc> that says, in the page's language, where the body
axes point (and, where a figure can lock, whether it has), built from the same live data as
the rest of the widget."""
import re
from html import unescape

import numpy as np
import pytest
from hypothesis import given, strategies as st

from hooks import markup
from tests.pages import messages
from widgets import api
from widgets.rotations import euler_matrix
from widgets.scene import body_axes
from widgets.params import validate

FIGURE = re.compile(r'<svg class="gl-figure[^"]*"[^>]*aria-describedby="([^"]+)"[^>]*>(.*?)</svg>', re.S)
CHART = re.compile(r'<svg class="gl-chart"[^>]*aria-describedby="([^"]+)"[^>]*>(.*?)</svg>', re.S)
CJK = re.compile(r"[\u4e00-\u9fff]")
angle = st.floats(-180, 180, allow_nan=False)


def rendered(name: str, lang: str, given_params: dict):
    spec = api.WIDGETS[name].PARAMS
    params = validate(spec, given_params)
    data = api.WIDGETS[name].render(**params)
    return markup.render(name, params, data, spec, lang, "w1"), data


CASES = [(name, {}) for name in sorted(api.WIDGETS) if name != "figure-stepper"]
CASES += [("figure-stepper", {"figure": str(n)}) for n in range(1, 9)]


@pytest.mark.parametrize("lang", ["zh", "en"])
@pytest.mark.parametrize("name, given_params", CASES)
def test_every_figure_is_described_by_live_words_in_its_language(name, given_params, lang):
    html, data = rendered(name, lang, given_params)
    figures, charts = FIGURE.findall(html), CHART.findall(html)
    assert figures or charts, f"{name} draws no figure"
    t = messages(name, lang)
    for described_by, inner in figures:
        desc_id, *hint = described_by.split()
        assert hint == ["w1-hint"] and '<span id="w1-hint">' in html  # the visible hint: how to turn it
        live = described(name, desc_id, inner, data, t, lang)
        assert sorted(k[-5:] for k in live if k.endswith(("dir-x", "dir-y", "dir-z"))) == ["dir-x", "dir-y", "dir-z"]
    for described_by, inner in charts:  # a chart says what it shows with numbers, not only "a chart"
        assert len(described(name, described_by, inner, data, t, lang)) >= 2, (name, described_by)


def described(name, desc_id, inner, data, t, lang) -> dict:
    """The live values of the figure's <desc>, checked to be the widget's data in the page's words."""
    desc = re.search(rf'<desc id="{desc_id}">(.*?)</desc>', inner, re.S)
    assert desc, f"{name}: aria-describedby={desc_id} names no <desc> in the figure"
    body = desc.group(1)
    live = dict(re.findall(r'<span data-text="([^"]+)">([^<]*)</span>', body))
    for key, shown in live.items():
        assert shown == data["text"][key], (name, key)
    for key, shown in re.findall(r'<span data-say="([^"]+)">([^<]*)</span>', body):
        assert unescape(shown) == t[data["say"][key]], (name, key)
    words = unescape(re.sub(r"<[^>]+>", "", body))
    assert bool(CJK.search(words)) == (lang == "zh"), words
    return live


@given(angle, angle, angle)
def test_the_described_directions_are_the_columns_of_e(a1, a2, a3):
    e = euler_matrix("zyx", "intrinsic", np.radians([a1, a2, a3]))
    said = body_axes(e, "p-")
    for i, axis in enumerate("xyz"):
        numbers = [float(v) for v in said[f"p-dir-{axis}"].strip("()").split(", ")]
        assert np.allclose(numbers, e[:, i], atol=0.005 + 1e-12)
