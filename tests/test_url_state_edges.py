"""The link reader at its edges: a refused value at the edge of shortening (40 characters are
shown whole, the 41st is where the ellipsis starts), and keys that are almost a widget's."""
import pytest

from widgets.url_state import parse


@pytest.mark.parametrize("length, shown", [(39, "x" * 39), (40, "x" * 40), (41, "x" * 40 + "…")])
def test_a_refused_value_is_shown_whole_up_to_40_characters(length, shown):
    got = parse("explorer.a1=" + "x" * length, {"explorer": "frame-explorer"})["explorer"]
    assert got["errors"] == [{"code": "not-a-number", "param": "a1", "value": shown}]


def test_a_key_with_a_second_dot_is_an_unknown_parameter_of_the_widget_before_the_first():
    got = parse("?explorer.a1.x=5", {"explorer": "frame-explorer", "explorer.a1": "frame-explorer"})
    assert got == {"explorer": {"params": {}, "errors": [{"code": "unknown-param", "param": "a1.x", "value": "5"}]}}


def test_only_the_question_mark_is_taken_off_the_front_of_a_query():
    # Ids are lower case (widget_shortcodes): "Xa" names no widget, though "a" does.
    assert parse("?Xa.a1=5", {"a": "frame-explorer"}) == {}
    assert parse("?a.a1=5", {"a": "frame-explorer"}) == {"a": {"params": {"a1": 5.0}, "errors": []}}
