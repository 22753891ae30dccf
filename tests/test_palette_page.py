"""Switching between light and dark animates nothing, by mouse or by keyboard. Material's own
rule for that was keyed on an attribute its palette also sets as the page loads, which restyled
the whole page in the longest task; hooks/palette_switch.py took it out, and palette-switch.js
with rendering.css put the same rule on a class that only a switch sets."""
import pytest

pytestmark = pytest.mark.page

HOME = {"zh": "/", "en": "/en/"}

# Seen from a listener that runs after Material's own (bubbling, on window): the scheme it has
# just set, and the transitions of a link at that moment. Material's palette reads the computed
# style there, so a transition that survives this moment is one the reader sees.
WATCH = """() => {
  window.__switches = [];
  addEventListener('change', () => {
    const link = document.querySelector('.md-content a');
    __switches.push({ scheme: document.body.dataset.mdColorScheme,
                      duration: getComputedStyle(link).transitionDuration });
  });
}"""
AT_REST = "() => getComputedStyle(document.querySelector('.md-content a')).transitionDuration"
SETTLED = "() => !document.body.classList.contains('gl-palette-switching')"


def toggle(page):
    return page.locator("form[data-md-component=palette] label:not([hidden])")


def switch(site, page, lang, scheme, act) -> list:
    """What the listener saw while `act` switched the palette from `scheme`, once it is over."""
    page.emulate_media(color_scheme=scheme, reduced_motion="no-preference")
    site.open(HOME[lang])
    page.evaluate(WATCH)
    rest = page.evaluate(AT_REST)
    assert rest not in ("", "0s"), rest  # a link does animate its colour at rest
    act()
    page.wait_for_function(SETTLED)
    assert page.evaluate(AT_REST) == rest  # and animates again once the switch is over
    return page.evaluate("__switches")


@pytest.mark.parametrize("lang", HOME)
def test_a_click_on_the_palette_toggle_switches_the_scheme_with_nothing_animated(site, page, lang):
    assert switch(site, page, lang, "light", toggle(page).click) == [{"scheme": "slate", "duration": "0s"}]
    toggle(page).click()
    page.wait_for_function(SETTLED)
    assert page.evaluate("__switches")[1] == {"scheme": "default", "duration": "0s"}


@pytest.mark.parametrize("lang", HOME)
def test_enter_on_the_palette_toggle_switches_the_scheme_with_nothing_animated(site, page, lang):
    def enter():
        page.locator("form[data-md-component=palette] input").first.focus()  # as Tab lands on it
        page.keyboard.press("Enter")

    assert switch(site, page, lang, "dark", enter) == [{"scheme": "default", "duration": "0s"}]
