"""The site's math fonts: STIX Two Math, cut down at build time to the characters formulas use,
and STIX Two Text's italic for the letters of the widgets' captions (hooks/vendor_assets.py
copies them into assets/math/).

The subset keeps every character a formula on these pages can show: Basic Latin, Latin-1,
Greek, the spacing accents, the punctuation, letterlike, arrow and operator blocks, the italic,
bold and bold italic letters that browsers substitute for <mi> (MathML's math-auto and
mathvariant) and the sans-serif ones of \\mathsf. With them go the glyphs the font's MATH table
builds on: larger sizes and the pieces of stretched brackets, which fontTools' subsetter keeps
by closure. tests/test_math_font.py checks that every
character of every built formula is in the subset.

The widgets' matrix readouts get a font of their own from the same source: its digits, point and
space, with the hyphen-minus drawn as the minus sign (U+2212), as in the typeset matrices, while
the text stays ASCII, so that a copied cell still reads as a number in Python.
"""
from pathlib import Path

from fontTools import subset
from fontTools.ttLib import TTFont

FONTSOURCE = Path(__file__).resolve().parent.parent / "node_modules" / "@fontsource"
# Fontsource's "latin" file of STIX Two Math is the whole font (its CSS only limits its range).
MATH_FONT = FONTSOURCE / "stix-two-math" / "files" / "stix-two-math-latin-400-normal.woff2"
TEXT_ITALIC = {f"stix-two-text-{part}-italic.woff2": FONTSOURCE / "stix-two-text" / "files" / f"stix-two-text-{part}-400-italic.woff2"
               for part in ("latin", "greek")}
KEPT = ((0x20, 0x7E), (0xA0, 0xFF), (0x131, 0x131), (0x237, 0x237), (0x2C6, 0x2DD), (0x391, 0x3A9), (0x3B1, 0x3C9),
        (0x3D1, 0x3D1), (0x3D5, 0x3D5), (0x3F5, 0x3F5), (0x2000, 0x206F), (0x2100, 0x214F),
        (0x2190, 0x21FF), (0x2200, 0x22FF), (0x2308, 0x230B), (0x27E8, 0x27E9),
        (0x1D400, 0x1D49B),  # bold, italic, bold italic Latin
        (0x1D5A0, 0x1D5D3),  # sans-serif Latin (\mathsf: the transpose's T)
        (0x1D6A8, 0x1D755))  # bold, italic, bold italic Greek


def kept_characters() -> list[int]:
    return [c for first, last in KEPT for c in range(first, last + 1)]


def write_math_font(source: Path, dest: Path):
    """The subset of `source` as WOFF2 at `dest`; the same bytes for the same font (no new timestamp)."""
    font = TTFont(source, recalcTimestamp=False)
    options = subset.Options()
    options.layout_features = ["*"]  # script-size alternates (ssty), flattened accents, ...
    options.name_IDs = ["*"]  # the licence and the font's names stay
    options.notdef_outline = True
    options.flavor = "woff2"
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=kept_characters())
    subsetter.subset(font)
    font.flavor = "woff2"
    font.save(dest)


READOUT_CHARACTERS = "0123456789.- "


def write_readout_font(source: Path, dest: Path):
    """The readouts' font at `dest`: READOUT_CHARACTERS of `source`, '-' drawn as '−'."""
    font = TTFont(source, recalcTimestamp=False)
    options = subset.Options()
    options.name_IDs = ["*"]
    options.notdef_outline = True
    options.flavor = "woff2"
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[ord(c) for c in READOUT_CHARACTERS] + [0x2212])
    subsetter.subset(font)
    for table in font["cmap"].tables:
        if table.isUnicode():
            table.cmap[ord("-")] = table.cmap[0x2212]
            del table.cmap[0x2212]
    font.flavor = "woff2"
    font.save(dest)
