"""The home page says how each kind of quantity is written; every number every widget shows on
every built page, in both languages, is written so: matrix and quaternion entries to four
decimals, angles to at most two, a difference too small for four decimals in powers of ten (never
1.1e-16), an exact zero difference as 0, and figure descriptions to two decimals."""
import re

import pytest

from tests.site_map import ADDRESSES, PAGES

LIVE = re.compile(r'<(\w+)[^>]*\bdata-(?:live|text)="([^"]+)"[^>]*>([^<]*)<')
CELL = re.compile(r'<td data-cell="[^"]+"[^>]*>([^<]*)</td>')
DESC = re.compile(r"<desc [^>]*>(.*?)</desc>", re.S)
SMALL = r"\d\.\d\u00a0×\u00a010[⁻¹²³⁴⁵⁶⁷⁸⁹⁰]+"  # 1.1 × 10⁻¹⁶, its spaces no-break
FOUR = r"-?\d+\.\d{4}"


def shown(built):
    """(page, key, text) of every live number and every matrix cell on every page."""
    site, _ = built
    for address in ADDRESSES:
        html = (site / address.lstrip("/") / "index.html").read_text(encoding="utf-8")
        for _, key, text in LIVE.findall(html):
            yield address, key, text
        for text in CELL.findall(html):
            yield address, "cell", text


def test_the_home_page_says_it_in_both_languages(built):
    site, _ = built
    for lang, words in (("en", "Each kind of quantity is written one way."), ("zh", "每一类量只用一种写法。")):
        assert words in (site / PAGES["index"][lang].lstrip("/") / "index.html").read_text(encoding="utf-8")


def test_every_number_shown_is_written_as_the_home_page_says(built):
    found = list(shown(built))
    cells = [text for _, key, text in found if key == "cell"]
    assert len(cells) > 300 and all(re.fullmatch(FOUR, c) for c in cells), [c for c in cells if not re.fullmatch(FOUR, c)]
    assert not [f for f in found if re.search(r"\d[eE][-+]?\d", f[2])], "e-notation"
    for address, key, text in found:
        for angle in re.findall(r"-?\d+(?:\.\d+)?°", text):  # each angle in it, outside a power of ten
            if not re.search(SMALL + "°", text):
                assert re.fullmatch(r"-?\d+(\.\d{1,2})?°", angle), (address, key, text)
        if key.startswith("maxdiff"):
            assert re.fullmatch(rf"0|{FOUR}|{SMALL}", text), (address, key, text)
        if key in ("q", "unit-q"):
            assert re.fullmatch(rf"\(({FOUR}, ){{3}}{FOUR}\)", text), (address, key, text)
    assert any(re.fullmatch(SMALL, text) for _, key, text in found if key.startswith("maxdiff"))  # one was seen


def test_figure_descriptions_round_to_two_decimals(built):
    site, _ = built
    numbers = [n for address in ADDRESSES
               for desc in DESC.findall((site / address.lstrip("/") / "index.html").read_text(encoding="utf-8"))
               for n in re.findall(r"-?\d+\.\d+", re.sub(r"<[^>]+>", "", desc))]
    assert len(numbers) > 100 and all(len(n.split(".")[1]) <= 2 for n in numbers), [n for n in numbers if len(n.split(".")[1]) > 2]
