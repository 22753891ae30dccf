"""The widgets' programs cut into coloured pieces (widgets.highlight): the pieces put back together
are the program, each piece is what its class says (checked by hand on each language), and every
class is one that Material's stylesheet colours."""
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from widgets import api
from widgets.highlight import pieces
from widgets.library_snippets import LANGUAGE

LANGUAGES = sorted(set(LANGUAGE.values()))


def every_program():
    """(language, text) of each program each widget shows at its defaults, in both languages."""
    for name in api.WIDGETS:
        data = api.call(name, {})
        for key, texts in data.get("code", {}).items():
            yield from ((key, text) for text in texts.values())
        for key, texts in data.get("snippets", {}).items():
            yield from ((LANGUAGE[key], text) for text in texts.values())


def test_every_program_is_cut_into_pieces_that_join_back_into_it():
    programs = list(every_program())
    assert {language for language, _ in programs} == set(LANGUAGES) and len(programs) >= 30
    for language, text in programs:
        cut = pieces(text, language)
        assert "".join(part for _, part in cut) == text
        assert all(part for _, part in cut)  # no empty piece
        assert not any(a[0] == b[0] == "" for a, b in zip(cut, cut[1:]))  # plain text in one piece


@settings(deadline=None)
@given(text=st.text(st.characters(codec="utf-8"), max_size=200), language=st.sampled_from(LANGUAGES))
def test_any_text_joins_back_from_its_pieces(text, language):
    assert "".join(part for _, part in pieces(text, language)) == text


def coloured(text, language):
    return [(cls, part) for cls, part in pieces(text, language) if cls]


@pytest.mark.parametrize("language, text, expected", [
    ("python", 'import numpy as np\n# x1 = 2\nx1 = f"{a}" + 3.5e-2', [
        ("kn", "import"), ("kn", "as"), ("c1", "# x1 = 2"), ("s2", 'f"{a}"'), ("mf", "3.5e-2")]),
    ("python", 'def R(axis):\n    """Doc, "quoted"."""\n    return None', [
        ("k", "def"), ("nf", "R"), ("sd", '"""Doc, "quoted"."""'), ("k", "return"), ("kc", "None")]),
    ("javascript", 'const m = new Matrix4(); // cols\nconsole.log("a");', [
        ("k", "const"), ("k", "new"), ("c1", "// cols"), ("nb", "console"), ("s2", '"a"')]),
    ("cpp", '#include <cstdio>\nint main() { return 0; } // 0', [
        ("cp", "#include <cstdio>"), ("kt", "int"), ("k", "return"), ("mf", "0"), ("c1", "// 0")]),
    ("csharp", 'float[] p = { 1f, -1f };\nDebug.Log($"{p[0]:F9}");', [
        ("kt", "float"), ("mf", "1f"), ("mf", "1f"), ("s2", '$"{p[0]:F9}"')]),
    # MATLAB's R.' is a transpose, not a string that runs to the end of the line.
    ("matlab", "% note\nfprintf(\"%.12f\\n\", R.');", [("c1", "% note"), ("s2", '"%.12f\\n"')]),
])
def test_each_piece_is_what_its_class_says(language, text, expected):
    assert coloured(text, language) == expected


def test_every_class_is_one_materials_stylesheet_colours_inside_highlight(built):
    site, _ = built
    css = "".join(path.read_text(encoding="utf-8") for path in (site / "assets" / "stylesheets").glob("main.*.min.css"))
    styled = set(re.findall(r"\.highlight \.([a-z0-9]+)[,{]", css))
    assert {"c1", "k", "s2", "mf"} <= styled  # the stylesheet was read
    used = {cls for language, text in every_program() for cls, _ in pieces(text, language) if cls}
    assert used and used <= styled, used - styled
