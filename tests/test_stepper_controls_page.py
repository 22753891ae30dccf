"""The figure steppers' Previous/Next buttons, animated as a reader sees them: no false error
however fast they are clicked, disabled (and said to be) at either end, and each step told to
assistive technology."""
import json

import pytest
from playwright.sync_api import expect

from hooks.markup.figure_stepper import STRINGS
from tests.pages import ARTICLE, settle

pytestmark = pytest.mark.page

# Every text the widget's message line shows, and every worker call (aria-busy set), from now on.
WATCH = """root => {
  const seen = root.__seen = { messages: [], calls: 0 };
  const message = root.querySelector('[data-role="message"]');
  new MutationObserver(() => {
    if (message.textContent) seen.messages.push(message.textContent);
  }).observe(message, { childList: true, characterData: true, subtree: true });
  new MutationObserver(() => {
    if (root.getAttribute('aria-busy') === 'true') seen.calls += 1;
  }).observe(root, { attributes: true, attributeFilter: ['aria-busy'] });
}"""


def figure(page, fig: str):
    return page.locator(f'[data-widget="figure-stepper"]:has(select[name="figure"] option[value="{fig}"])')


def buttons(widget):
    prev, nxt = widget.locator("button[data-nudge]").all()
    assert json.loads(prev.get_attribute("data-nudge")) == {"step": -1}
    return prev, nxt


def disabled(button) -> bool:
    return button.evaluate("b => b.disabled || b.getAttribute('aria-disabled') === 'true'")


@pytest.mark.parametrize("lang", ARTICLE)
def test_fifty_animated_clicks_show_no_error(site, page, lang):
    page.emulate_media(reduced_motion="no-preference")
    site.open(ARTICLE[lang])
    widget = figure(page, "3")
    prev, nxt = buttons(widget)
    widget.evaluate(WATCH)
    for i in range(50):
        (prev if i % 4 < 2 else nxt).click()  # 2 -> 1 -> 0 -> 1 -> 2 ...
    settle(page)
    seen = widget.evaluate("root => root.__seen")
    assert seen["calls"] > 0
    assert seen["messages"] == [], f"{lang}: {seen['messages'][:3]}"
    assert widget.get_attribute("data-state") == "ready"
    assert widget.locator('input[name="step"]').input_value() == "0"  # 50 = 12 full rounds + 2 back


@pytest.mark.parametrize("lang", ARTICLE)
def test_steppers_are_disabled_at_either_end_and_next_never_replays(site, page, lang):
    page.emulate_media(reduced_motion="no-preference")
    site.open(ARTICLE[lang])
    widget = figure(page, "2")
    prev, nxt = buttons(widget)
    slider = widget.locator('input[name="step"]')
    assert slider.input_value() == "2"  # a figure opens at its last step
    assert disabled(nxt) and not disabled(prev)
    widget.evaluate(WATCH)
    nxt.focus()
    page.keyboard.press("Enter")
    settle(page)
    assert widget.evaluate("root => root.__seen.calls") == 0, "Next on the last step replayed the step"
    assert page.evaluate("() => document.activeElement.dataset.nudge") == '{"step": 1}', "focus was lost"
    prev.click()
    prev.click()
    settle(page)
    assert slider.input_value() == "0"
    assert disabled(prev) and not disabled(nxt)
    nxt.click()
    settle(page)
    assert not disabled(prev) and not disabled(nxt)
    slider.focus()
    page.keyboard.press("End")
    settle(page)
    assert disabled(nxt) and not disabled(prev)


@pytest.mark.parametrize("lang", ARTICLE)
def test_each_step_is_announced_and_is_the_sliders_valuetext(browser, site, page, lang):
    t = STRINGS[lang]
    static = browser.new_context(java_script_enabled=False).new_page()
    static.goto(site.url + ARTICLE[lang])
    assert figure(static, "2").locator('input[name="step"]').get_attribute("aria-valuetext") == t["fig2-step2"]
    static.context.close()

    page.emulate_media(reduced_motion="reduce")  # one update per step: no frame of an animation in between
    site.open(ARTICLE[lang])
    widget = figure(page, "2")
    say = widget.locator(".gl-step-say:not([data-reserve])")
    assert say.get_attribute("aria-live") == "polite"
    prev, _ = buttons(widget)
    slider = widget.locator('input[name="step"]')
    for k in (1, 0):
        prev.click()
        settle(page)
        expect(say).to_have_text(t[f"fig2-step{k}"])
        expect(slider).to_have_attribute("aria-valuetext", t[f"fig2-step{k}"])
