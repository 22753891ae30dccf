"""The prerendered controls as a reader meets them: the order menu's groups and labels, the frame
menu without a group, interpolation's preset buttons and the messages a locked figure can say."""
import json
import re
from html import unescape
from types import SimpleNamespace

import pytest

from hooks import widget_shortcodes


def prerendered(shortcode: str, lang: str = "en") -> str:
    page = SimpleNamespace(file=SimpleNamespace(locale=lang, src_uri=f"article.{lang}.md"))
    return widget_shortcodes.on_page_content(shortcode, page, None, None)


def menu(html: str, name: str) -> str:
    return re.search(rf'<select id="[^"]+-{name}" name="{name}">(.*?)</select>', html, re.S).group(1)


def options(menu_html: str) -> list:
    return [(v, unescape(shown)) for v, shown in re.findall(r'<option value="([^"]+)"[^>]*>([^<]*)</option>', menu_html)]


@pytest.mark.parametrize("widget", ["frame-explorer", "euler-recovery"])
def test_the_order_menu_groups_tait_bryan_and_proper_euler_sequences_spelt_with_dashes(widget):
    orders = menu(prerendered(f"<!-- md:widget {widget} -->"), "order")
    groups = re.findall(r'<optgroup label="([^"]+)">(.*?)</optgroup>', orders, re.S)
    assert [label for label, _ in groups] == ["Tait–Bryan", "Proper Euler"]
    tait_bryan = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"]
    proper = ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
    assert options(groups[0][1]) == [(s, f"{s[0]}–{s[1]}–{s[2]}") for s in tait_bryan]
    assert options(groups[1][1]) == [(s, f"{s[0]}–{s[1]}–{s[2]}") for s in proper]


@pytest.mark.parametrize("widget", ["frame-explorer", "euler-recovery"])
@pytest.mark.parametrize("lang, shown", [("en", ["Intrinsic", "Extrinsic"]), ("zh", ["内旋", "外旋"])])
def test_the_frame_menu_is_two_options_in_no_group(widget, lang, shown):
    frames = menu(prerendered(f"<!-- md:widget {widget} -->", lang), "frame")
    assert "<optgroup" not in frames
    assert [value for value, _ in options(frames)] == ["intrinsic", "extrinsic"]
    assert all(label.startswith(word) for (_, label), word in zip(options(frames), shown, strict=True))


def test_each_interpolation_preset_sets_both_keyframes_angle_by_angle():
    html = prerendered("<!-- md:widget interpolation -->")
    sets = [json.loads(unescape(s)) for s in re.findall(r"data-set='([^']*)'", html)]
    # As their buttons say: an ordinary pair, both keyframes near θ2 = 90°, a pair that skirts the lock.
    assert sets == [
        {"s1": 0.0, "s2": 0.0, "s3": 0.0, "e1": 60.0, "e2": 30.0, "e3": 45.0},
        {"s1": -70.0, "s2": 87.0, "s3": -80.0, "e1": 90.0, "e2": 87.0, "e3": 90.0},
        {"s1": 80.0, "s2": 75.0, "s3": 90.0, "e1": -90.0, "e2": 86.0, "e3": -80.0},
    ]


def messages(html: str) -> dict:
    found = {}
    for raw in re.findall(r'data-messages="([^"]*)"', html):
        found.update(json.loads(unescape(raw)))
    return found


@pytest.mark.parametrize("figure", ["5", "7"])
def test_a_figure_that_locks_can_say_so_and_take_it_back(figure):
    said = messages(prerendered(f"<!-- md:widget figure-stepper figure={figure} -->"))
    assert said[f"fig{figure}-locked"].startswith("Marked in red: the body's z axis")
    assert said["lock-none"] == ""


def test_a_figure_that_never_locks_carries_no_lock_message():
    said = messages(prerendered("<!-- md:widget figure-stepper figure=3 -->"))
    assert not any("locked" in key for key in said) and "lock-none" not in said
