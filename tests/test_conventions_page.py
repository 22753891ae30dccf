"""conventions in a real Chromium, both languages: prerendered equals live equals CPython; through
its selects, fields and a link, the matrix is scipy's and each library's row, composed by scipy
as that library documents it (tests/test_conventions.py), is the same orientation; a row at its
convention's lock says so; bad input gets its translated message and keeps every number."""
import numpy as np
import pytest

from tests.pages import assert_matches, fill, matrices, messages, open_live, params_of, settle
from tests.site_map import page_of
from tests.test_conventions import composed, oracle
from widgets.conventions import LIBRARIES

pytestmark = pytest.mark.page
NAME = "conventions"
START = {"order": "zyx", "frame": "intrinsic", "a1": 30.0, "a2": 20.0, "a3": 10.0}

# What a row shows, read from the page: its convention, its numbers (2 decimals) and its program.
ROWS = """root => Object.fromEntries([...root.querySelectorAll('[data-library]')].map(row => [row.dataset.library, {
  convention: row.querySelector('[data-convention]').textContent,
  angles: [...row.querySelectorAll('[data-angle]')].map(a => a.textContent),
  program: row.querySelector('code[data-code]').textContent,
  language: row.querySelector('code[data-code]').dataset.code,
  lock: row.dataset.lock,
  note: row.querySelector('.gl-library-note').textContent.trim(),
}]))"""
LANGUAGE = {"scipy": "python", "transforms3d": "python", "blender": "python", "threejs": "javascript",
            "eigen": "cpp", "glm": "cpp", "ros": "cpp", "unity": "csharp", "matlab": "matlab"}


def assert_rows_are_the_orientation(widget, params: dict, label: str):
    shown = np.array([float(c) for c in matrices(widget)["R"]]).reshape(3, 3)
    assert np.allclose(shown, oracle(params), atol=5e-5 + 1e-12), label
    rows = widget.evaluate(ROWS)
    assert sorted(rows) == sorted(LIBRARIES), label
    from tests.test_conventions import numbers_in
    for key, row in rows.items():
        assert row["language"] == LANGUAGE[key], (label, key)
        angles = numbers_in(key, row["program"])  # the program's unrounded numbers …
        assert [f"{a:.2f}".replace("-0.00", "0.00") + "°" for a in angles] == row["angles"], (label, key)  # … as shown
        composed_here = composed(key, {"convention": row["convention"], "angles": angles})
        assert np.allclose(composed_here, oracle(params), atol=1e-9), (label, key)
    return rows


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_conventions_follows_its_controls_and_every_row_is_scipys_orientation(browser, site, lang):
    page, widget, _ = open_live(browser, site, lang, NAME, START)
    assert_rows_are_the_orientation(widget, START, "start")

    fill(page, widget, "a1", "-125.5")
    widget.locator('select[name="frame"]').select_option("extrinsic")
    settle(page)
    params = params_of(widget)
    assert (params["a1"], params["frame"]) == (-125.5, "extrinsic")
    assert_matches(widget, NAME, params, "extrinsic")
    assert_rows_are_the_orientation(widget, {**START, "a1": -125.5, "frame": "extrinsic"}, "extrinsic")

    # A proper Euler sequence: three.js and Blender re-express it, and say so in the page's words.
    widget.locator('select[name="order"]').select_option("zxz")
    settle(page)
    params = params_of(widget)
    assert_matches(widget, NAME, params, "zxz")
    rows = assert_rows_are_the_orientation(widget, {**START, "a1": -125.5, "frame": "extrinsic", "order": "zxz"}, "zxz")
    t = messages(NAME, lang)
    assert rows["threejs"]["note"] == t["threejs-reexpressed"] and rows["blender"]["note"] == t["blender-reexpressed"]
    assert rows["threejs"]["convention"] == "XYZ"

    # At zxz's lock (middle 0°) every row of that sequence is flagged, and Unity's is not.
    fill(page, widget, "a2", "0")
    rows = assert_rows_are_the_orientation(widget, {"order": "zxz", "frame": "extrinsic", "a1": -125.5, "a2": 0.0, "a3": 10.0}, "lock")
    assert {k for k, r in rows.items() if r["lock"] == "true"} == {"scipy", "transforms3d", "eigen", "glm", "matlab"}
    assert t["row-lock"] in rows["eigen"]["note"] and t["row-lock"] not in rows["unity"]["note"]


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_link_sets_the_orientation_and_a_bad_value_keeps_the_default(site, lang):
    page = site.open(page_of(NAME, lang) + "?conventions-1.order=yxz&conventions-1.a2=90&conventions-1.a1=40")
    widget = page.locator(f'[data-widget="{NAME}"]').first
    params = {**START, "order": "yxz", "a1": 40.0, "a2": 90.0}
    page.wait_for_function("() => document.querySelector('[data-widget=\"conventions\"] select[name=\"order\"]').value === 'yxz'")
    settle(page)
    assert_matches(widget, NAME, params_of(widget), "linked")
    rows = assert_rows_are_the_orientation(widget, params, "linked")
    assert rows["unity"]["lock"] == "true"  # intrinsic y-x′-z″ at 90° is Unity's lock

    page = site.open(page_of(NAME, lang) + "?conventions-1.order=abc&conventions-1.a3=12")
    widget = page.locator(f'[data-widget="{NAME}"]').first
    settle(page)
    message = widget.locator('[data-role="message"]')
    assert message.is_visible() and message.text_content() == messages(NAME, lang)["link-unknown-value"].format(
        param="order", value="abc")
    assert params_of(widget)["order"] == "zyx" and params_of(widget)["a3"] == 12.0


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_bad_angle_gets_its_translated_message_and_every_number_stays(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    before = widget.evaluate(ROWS), matrices(widget)
    message = widget.locator('[data-role="message"]')
    t = messages(NAME, lang)
    for text, key in (("", "input-empty"), ("400", "input-range")):
        widget.locator('input[type="number"][name="a2"]').fill(text)
        settle(page)
        assert message.is_visible(), text
        assert message.text_content() == t[key].replace("{lo}", "-180").replace("{hi}", "180"), text
        assert (widget.evaluate(ROWS), matrices(widget)) == before and "NaN" not in widget.text_content()
