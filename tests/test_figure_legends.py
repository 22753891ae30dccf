"""The sphere plots (interpolation's paths, gimbal-lock-lab's trace) have a legend with a sample of
each kind of mark they draw, in both languages."""
from html.parser import HTMLParser

import pytest

from hooks import markup
from hooks.markup import MODULES
from widgets import api
from widgets.params import validate

AXES = {"gl-x", "gl-y", "gl-z"}


class Marks(HTMLParser):
    """The classes of each mark (path or circle) drawn in a sphere plot, and of each legend swatch's
    mark, with the legend's visible names."""

    def __init__(self):
        super().__init__()
        self.svg, self.in_plot, self.in_legend = None, False, 0
        self.plotted, self.samples, self.names = set(), set(), []

    def handle_starttag(self, tag, attrs):
        cls = frozenset((dict(attrs).get("class") or "").split())
        if tag == "circle" and "gl-sphere" in cls:
            self.in_plot = True
        elif tag == "p" and "gl-legend" in cls:
            self.in_legend = 1
        elif self.in_legend and tag == "span" and "gl-key" in cls:
            self.names.append("")
        elif tag in ("path", "circle", "line") and cls & {"gl-path", "gl-dots", "gl-tip"}:
            (self.samples if self.in_legend else self.plotted if self.in_plot else set()).add(cls)

    def handle_endtag(self, tag):
        if tag == "svg":
            self.in_plot = False
        elif tag == "p" and self.in_legend:
            self.in_legend = 0

    def handle_data(self, data):
        if self.in_legend and self.names:
            self.names[-1] += data


def kind(cls: frozenset) -> tuple:
    """What a reader tells marks apart by: the mark, its axis's colour, and whether it lies behind."""
    mark = next(iter(cls & {"gl-path", "gl-dots", "gl-tip"}))
    return mark, next(iter(cls & AXES), None), bool(cls & {"gl-path-back", "gl-dots-back"})


@pytest.mark.parametrize("lang", ["zh", "en"])
@pytest.mark.parametrize("name", ["interpolation", "gimbal-lock-lab"])
def test_each_sphere_plot_has_a_legend_of_every_kind_of_mark_it_draws(name, lang):
    spec = api.WIDGETS[name].PARAMS
    params = validate(spec, {})
    marks = Marks()
    marks.feed(markup.render(name, params, api.WIDGETS[name].render(**params), spec, lang, "w1"))
    assert marks.plotted and marks.samples
    front = {kind(c) for c in marks.plotted if not kind(c)[2]}
    sampled = {kind(c) for c in marks.samples}
    assert front <= sampled, front - sampled  # each mark in front, in its colour
    assert any(k[2] for k in map(kind, marks.plotted)) and any(k[2] for k in sampled)  # and what lies behind
    strings = MODULES[name].STRINGS[lang]
    assert [n.strip() for n in marks.names] == [strings[k] for k in strings if k.startswith("legend-")]
