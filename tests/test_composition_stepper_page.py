"""composition-stepper in a real Chromium: prerendered = live, the step animation, and settings
driven through the real controls, each equal to CPython, in both languages."""
import pytest

from tests.oracles import page_number
from tests.pages import ARTICLE, assert_shows, geometry, messages, prerendered, read, wait_and_check

pytestmark = pytest.mark.page
NAME = "composition-stepper"
START = {"a1": 40.0, "a2": 50.0, "step": 2.0}  # the shortcode's; t = 1 and the camera are defaults

# Records each text the first "r1" (the angle of the rotation in progress) shows.
WATCH_R1 = """root => {
  window.seenR1 = [];
  const el = root.querySelector('[data-text="r1"]');
  new MutationObserver(() => window.seenR1.push(el.textContent))
    .observe(el, {childList: true, characterData: true, subtree: true});
}"""


@pytest.fixture(params=("zh", "en"))
def lang(request):
    return request.param


def test_prerendered_equals_live_and_every_step_and_setting_matches_cpython(browser, site, lang):
    before = prerendered(browser, site.url + ARTICLE[lang], NAME)
    assert_shows(before, NAME, START, lang, "prerendered")
    page = site.open(ARTICLE[lang])
    widget = page.locator(f'[data-widget="{NAME}"]').first
    assert read(widget) == before
    t = messages(NAME, lang)
    params = dict(START)
    button = lambda key: widget.get_by_role("button", name=t[key], exact=True)
    slider = lambda name: widget.locator(f'input[type="range"][name="{name}"]')
    number = lambda name: widget.locator(f'input[type="number"][name="{name}"]')

    # Back to step 1: the first rotation is replayed from 0 to a1 over several frames.
    widget.evaluate(WATCH_R1)
    button("step-prev").click()
    params["step"] = 1.0
    state = wait_and_check(page, widget, NAME, params, lang, "animated to step 1")
    seen = [float(s.rstrip("°")) for s in page.evaluate("window.seenR1")]
    assert seen[-1] == 40.0 and seen == sorted(seen), seen
    assert len({s for s in seen if 0 < s < 40}) >= 2, seen
    assert slider("step").input_value() == "1"
    assert widget.locator('[data-say="step-label"]').text_content() == t["step-1"]
    assert geometry(state, "ext-axis") == geometry(state, "int-axis")  # both turn about x

    page.emulate_media(reduced_motion="reduce")  # from here on a step lands at once
    number("a1").fill("-30")
    params["a1"] = -30.0
    moved = wait_and_check(page, widget, NAME, params, lang, "typed a1 at step 1")
    assert geometry(moved, "int-body-y") != geometry(state, "int-body-y")

    button("step-prev").click()
    params["step"] = 0.0
    state = wait_and_check(page, widget, NAME, params, lang, "step 0")
    assert widget.locator('[data-say="ext-axis"]').text_content() == t["axis-none"]
    assert state["svg"]["ext-axis"][0]["visibility"] == "hidden"
    assert state["matrices"]["Eext"] == ["1.0000", "0.0000", "0.0000", "0.0000", "1.0000",
                                         "0.0000", "0.0000", "0.0000", "1.0000"]

    slider("step").press("End")
    for _ in range(5):
        slider("a2").press("ArrowRight")
    params.update(step=2.0, a2=55.0)
    state = wait_and_check(page, widget, NAME, params, lang, "End on step, arrows on a2")
    assert number("a2").input_value() == "55"
    assert widget.locator('[data-say="int-axis"]').text_content() == t["axis-body-y"]
    assert geometry(state, "int-axis") != geometry(state, "ext-axis")  # y′ has left world y
    assert widget.locator('[data-attrs="form-2"]').first.is_visible()
    assert widget.locator('[data-attrs="form-1"]').first.is_hidden()

    assert button("step-next").get_attribute("aria-disabled") == "true"  # already the last step
    button("step-next").click(force=True)  # a click all the same: it stays there
    state = wait_and_check(page, widget, NAME, params, lang, "next at the last step")
    assert slider("step").input_value() == "2"

    orbit = widget.locator('svg[data-role="orbit"]').nth(1)
    orbit.focus()
    for key in ("ArrowLeft", "ArrowLeft", "ArrowUp"):
        orbit.press(key)
    camera = {**params, "az": 45.0, "el": 25.0}
    turned = wait_and_check(page, widget, NAME, camera, lang, "camera from the keyboard")
    assert geometry(turned, "ext-world-y") != geometry(state, "ext-world-y")  # both figures follow
    button("reset-camera").click()
    wait_and_check(page, widget, NAME, params, lang, "camera reset")

    number("a2").fill("179.5")
    params["a2"] = 179.5
    state = wait_and_check(page, widget, NAME, params, lang, "fractional a2")
    assert page_number(state["text"]["maxdiff"][0]) < 1e-12 < page_number(state["text"]["maxdiff-same"][0])
