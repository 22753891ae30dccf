"""lock-flight in a real Chromium, both languages: prerendered equals live equals CPython; through
its presets, fields, select and a link, the angles are scipy's, the rates finite differences of
scipy's angles, the integrators' errors those of scipy's exact orientation; at the lock the page
says the rates are not defined; bad input gets its translated message and keeps every number."""
import re

import numpy as np
import pytest

from tests.pages import assert_matches, fill, messages, open_live, params_of, read, settle
from widgets import api
from tests.site_map import page_of
from tests.test_lock_flight import PRESETS, finite_difference, integration_errors, number, scipy_angles, wrapped

pytestmark = pytest.mark.page
NAME = "lock-flight"
START = {"s1": 89.5, "s2": 0.0, "s3": 0.0, "w1": 0.0, "w2": 0.0, "w3": 18.0, "t": 5.0, "dt": "0.1"}
# The atan2 form's errors near the pole are a few units in the last place: the platform's maths
# library decides them (Pyodide's differs from CPython's), so the browser draws its own.
OWN_TEXT = tuple(f"{kind}-float{bits}-atan2" for kind in ("peak", "now") for bits in (64, 32))
OWN_SVG = ("digits-float64-atan2", "digits-float32-atan2")
OWN = OWN_TEXT + OWN_SVG
SHOWN = """root => ({
  angles: [...root.querySelectorAll('[data-angles] [data-angle]')].map(e => e.textContent),
  rates: [...root.querySelectorAll('[data-rates] [data-rate]')].map(e => e.textContent),
  peak: root.querySelector('[data-peak-rate]').textContent, when: root.querySelector('[data-peak-time]').textContent,
  euler: root.querySelector('[data-error="euler"]').textContent,
  quaternion: root.querySelector('[data-error="quaternion"]').textContent,
})"""


def assert_scipys(widget, params: dict, label: str):
    """The angles at t are scipy's; the rates are finite differences of scipy's angles (away from
    the lock); the integrators' errors are those measured against scipy's exact orientation."""
    shown = widget.evaluate(SHOWN)
    start, omega = [params[f"s{n}"] for n in (1, 2, 3)], [params[f"w{n}"] for n in (1, 2, 3)]
    want = scipy_angles(start, omega, params["t"])[0]
    assert np.abs(wrapped([number(a) for a in shown["angles"]], want)).max() <= 0.005 + 1e-9, label
    if np.cos(np.radians(want[1])) > 0.05:
        fd = finite_difference(start, omega, params["t"])
        assert np.allclose([float(r) for r in shown["rates"]], fd, atol=0.005 + 1e-3), label
    for kind, error in zip(("euler", "quaternion"), integration_errors(start, omega, float(params["dt"]))):
        assert number(shown[kind]) == pytest.approx(error, rel=0.06), (label, kind)
    return shown


def assert_own_digits_near_cpythons(widget, params: dict):
    """The platform's own curves: the same distances, errors within a factor of 2 (2.7 px)."""
    state, data = read(widget), api.call(NAME, params)
    for key in OWN_TEXT:
        assert 0.5 <= number(state["text"][key][0]) / number(data["text"][key]) <= 2.0, key
    for key in OWN_SVG:
        shown, cpython = (np.array(re.findall(r"[ML](-?[\d.]+) (-?[\d.]+)", d), dtype=float)
                          for d in (state["svg"][key][0]["d"], data["svg"][key]["d"]))
        assert np.array_equal(shown[:, 0], cpython[:, 0]) and np.abs(shown[:, 1] - cpython[:, 1]).max() <= 2.7, key


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_lock_flight_follows_its_controls_with_scipys_numbers(browser, site, lang):
    page, widget, _ = open_live(browser, site, lang, NAME, START, OWN)
    assert_scipys(widget, START, "start")

    widget.locator('button[data-set]').nth(2).click()  # straight through: at 5 s, the lock
    settle(page)
    params = params_of(widget)
    assert (params["s1"], params["w3"]) == (PRESETS["through"][0][0], PRESETS["through"][1][2])
    assert_matches(widget, NAME, params, "through", OWN)
    shown = assert_scipys(widget, params, "through")
    t = messages(NAME, lang)
    assert shown["rates"] == ["—"] * 3 and t["rates-lock"] in widget.text_content()

    fill(page, widget, "t", "4.5")
    widget.locator('select[name="dt"]').select_option("0.01")
    fill(page, widget, "w1", "-12.5")
    settle(page)
    params = params_of(widget)
    assert (params["t"], params["dt"], params["w1"]) == (4.5, "0.01", -12.5)
    assert_matches(widget, NAME, params, "typed", OWN)
    assert_own_digits_near_cpythons(widget, params)
    assert assert_scipys(widget, params, "typed")["rates"] != ["—"] * 3
    assert t["rates-exact"] in widget.text_content()


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_link_sets_the_run_and_a_bad_value_keeps_the_default(site, lang):
    page = site.open(page_of(NAME, lang) + "?lock-flight-1.s1=30&lock-flight-1.w2=10&lock-flight-1.t=7.5&lock-flight-1.dt=0.01")
    widget = page.locator(f'[data-widget="{NAME}"]').first
    page.wait_for_function("() => document.querySelector('[data-widget=\"lock-flight\"] select[name=\"dt\"]').value === '0.01'")
    settle(page)
    params = {**START, "s1": 30.0, "w2": 10.0, "t": 7.5, "dt": "0.01"}
    assert params_of(widget) == params
    assert_matches(widget, NAME, params, "linked", OWN)
    assert_scipys(widget, params, "linked")
    # Each slider speaks its linked value in its own unit.
    t = messages(NAME, lang)
    for name, key, value in (("w2", "rate-valuetext", "10"), ("t", "t-valuetext", "7.5"), ("s1", "degrees-valuetext", "30")):
        assert widget.locator(f'input[type="range"][name="{name}"]').get_attribute("aria-valuetext") == t[key].format(value=value)

    page = site.open(page_of(NAME, lang) + "?lock-flight-1.dt=0.5&lock-flight-1.t=2")
    widget = page.locator(f'[data-widget="{NAME}"]').first
    settle(page)
    message = widget.locator('[data-role="message"]')
    assert message.is_visible() and message.text_content() == messages(NAME, lang)["link-unknown-value"].format(
        param="dt", value="0.5")
    assert params_of(widget)["dt"] == "0.1" and params_of(widget)["t"] == 2.0


@pytest.mark.parametrize("lang", ("zh", "en"))
def test_a_bad_value_gets_its_translated_message_and_every_number_stays(site, lang):
    page = site.open(page_of(NAME, lang))
    widget = page.locator(f'[data-widget="{NAME}"]').first
    settle(page)
    before = read(widget)
    message = widget.locator('[data-role="message"]')
    t = messages(NAME, lang)
    for name, text, key in (("w2", "", "input-w-empty"), ("w2", "100", "input-w-range"), ("t", "", "input-t-empty"),
                            ("t", "10.5", "input-t-range"), ("s2", "91", "input-range")):
        widget.locator(f'input[type="number"][name="{name}"]').fill(text)
        settle(page)
        lo, hi = {"w2": ("-90", "90"), "t": ("0", "10"), "s2": ("-90", "90")}[name]
        assert message.is_visible() and message.text_content() == t[key].replace("{lo}", lo).replace("{hi}", hi), text
        now = read(widget)
        assert {k: now[k] for k in ("matrices", "text", "svg")} == {k: before[k] for k in ("matrices", "text", "svg")}, text
        assert "NaN" not in widget.text_content()
        widget.locator(f'input[type="number"][name="{name}"]').fill(str(START[name]))
        settle(page)
