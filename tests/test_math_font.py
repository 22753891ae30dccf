"""The math font the site serves (hooks/math_font.py): a subset of STIX Two Math that still has
every character of every built formula, the MATH table that lays them out, and the same bytes
on every build."""
import html
import re
from pathlib import Path

from fontTools.pens.recordingPen import RecordingPen
from fontTools.ttLib import TTFont

from hooks import math_font
from tests.site_map import ADDRESSES

MATH = re.compile(r"<math\b.*?</math>", re.S)
TEXT = re.compile(r"<mtext>(.*?)</mtext>", re.S)


def served(built) -> TTFont:
    site, _ = built
    return TTFont(site / "assets" / "math" / "stix-two-math.woff2")


def formula_characters(built) -> set:
    """Every character of every formula on every page, but the words of \\text{} (set in the
    page's own font where the math font has none, as Chinese)."""
    site, _ = built
    found = set()
    for address in ADDRESSES:
        for formula in MATH.findall((site / address.lstrip("/") / "index.html").read_text(encoding="utf-8")):
            formula = TEXT.sub("", formula)
            found |= set(html.unescape(re.sub(r"<[^>]+>", "", formula)))
    return found - {"\n"}


def italic(c: str) -> int:
    """The code point browsers draw a one-letter <mi> with (MathML's math-auto: italic)."""
    if "a" <= c <= "z":
        return 0x1D44E + ord(c) - ord("a") if c != "h" else 0x210E
    if "A" <= c <= "Z":
        return 0x1D434 + ord(c) - ord("A")
    if "α" <= c <= "ω":
        return 0x1D6FC + ord(c) - ord("α")
    return ord(c)


def test_every_character_of_every_formula_is_in_the_served_font(built):
    found = formula_characters(built)
    assert {"θ", "π", "−", "⋅", "′"} <= found  # the formulas were read
    cmap = served(built).getBestCmap()
    assert sorted(c for c in found if ord(c) not in cmap) == []
    assert sorted(c for c in found if italic(c) not in cmap) == []


def test_the_served_font_keeps_the_math_table_and_the_stretched_brackets(built):
    font = served(built)
    assert "MATH" in font
    variants = font["MATH"].table.MathVariants
    cmap = font.getBestCmap()
    stretchy = set(variants.VertGlyphCoverage.glyphs)
    for bracket in "()[]|‖":
        assert cmap[ord(bracket)] in stretchy, bracket
    for record in variants.VertGlyphConstruction:
        for size in record.MathGlyphVariantRecord:
            assert size.VariantGlyph in font.getGlyphOrder()


def test_the_subset_is_the_same_bytes_on_every_build(built, tmp_path):
    again = tmp_path / "again.woff2"
    math_font.write_math_font(math_font.MATH_FONT, again)
    site, _ = built
    assert again.read_bytes() == (site / "assets" / "math" / "stix-two-math.woff2").read_bytes()


def outline(font: TTFont, code: int):
    """The drawing and the advance of the glyph `font` shows for the character `code`."""
    glyph = font.getGlyphSet()[font.getBestCmap()[code]]
    pen = RecordingPen()
    glyph.draw(pen)
    return pen.value, glyph.width


def test_the_readouts_font_draws_a_hyphen_as_the_source_fonts_minus_sign_and_the_digits_as_they_are(built):
    site, _ = built
    readout, source = TTFont(site / "assets" / "math" / "stix-two-readout.woff2"), TTFont(math_font.MATH_FONT)
    assert sorted(readout.getBestCmap()) == sorted(map(ord, "0123456789.- "))
    assert outline(readout, ord("-")) == outline(source, 0x2212) != outline(source, ord("-"))
    for c in "0123456789. ":
        assert outline(readout, ord(c)) == outline(source, ord(c)), c
