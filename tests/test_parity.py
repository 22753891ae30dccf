"""zh and en stay in step: same pages, sections, equations, widgets and admonitions."""
import re

import pytest

from tests.conftest import ROOT

DOCS = ROOT / "docs"
PAGES = sorted(p.name.removesuffix(".zh.md") for p in DOCS.glob("*.zh.md"))
CJK = re.compile(r"[\u3400-\u9fff\uff01-\uff5e\u3000-\u303f]")
# The site's own name is there on purpose.
EN_MAY_QUOTE = ("万向锁",)


def source(page, lang):
    return (DOCS / f"{page}.{lang}.md").read_text(encoding="utf-8")


def headings(md):
    return re.findall(r"^(#{2,6}) .*?(\{#[a-z0-9-]+\})?\s*$", md, re.M)


def display_math(md):
    return re.findall(r"^\$\$\n(.*?)\n\$\$$", md, re.M | re.S)


def shortcodes(md):
    return re.findall(r"<!-- md:widget .*? -->", md)


def tables(md):
    """Each pipe table as rows of cells, each cell reduced to its inline math (the words differ)."""
    blocks = re.findall(r"(?:^\|.*\|[ \t]*\n?)+", md, re.M)
    return [[[re.findall(r"\$[^$\n]+\$", cell) for cell in row.strip().strip("|").split("|")]
             for row in block.strip().splitlines()] for block in blocks]


def prose(md):
    """Paragraphs of text: no front matter, math blocks, code, shortcodes, headings ids or link targets."""
    md = re.sub(r"\A---\n.*?\n---\n", "", md, flags=re.S)
    md = re.sub(r"^\$\$\n.*?\n\$\$$", "", md, flags=re.M | re.S)
    md = re.sub(r"```.*?```", "", md, flags=re.S)
    md = re.sub(r"<!--.*?-->|\$[^$\n]+\$|\{#[^}]+\}|\]\([^)]*\)|`[^`]*`|https?://\S+", "", md)
    return [p.strip() for p in re.split(r"\n\s*\n", md) if re.search(r"[A-Za-z\u4e00-\u9fff]{2}", p)]


def test_every_page_exists_in_both_languages():
    assert PAGES
    assert sorted(p.name.removesuffix(".en.md") for p in DOCS.glob("*.en.md")) == PAGES
    assert not [p for p in DOCS.glob("*.md") if not re.search(r"\.(zh|en)\.md$", p.name)]


@pytest.mark.parametrize("page", PAGES)
def test_same_sections_in_the_same_order_each_with_an_id(page):
    zh, en = headings(source(page, "zh")), headings(source(page, "en"))
    assert zh == en
    assert all(anchor for _, anchor in zh), "every section needs an explicit {#id} to be compared"


@pytest.mark.parametrize("page", PAGES)
def test_same_display_equations(page):
    assert display_math(source(page, "zh")) == display_math(source(page, "en"))


@pytest.mark.parametrize("page", PAGES)
def test_same_widgets_with_the_same_parameters(page):
    assert shortcodes(source(page, "zh")) == shortcodes(source(page, "en"))


@pytest.mark.parametrize("page", PAGES)
def test_same_tables_row_by_row_with_the_same_math_in_each_cell(page):
    zh, en = tables(source(page, "zh")), tables(source(page, "en"))
    assert zh == en
    assert [[len(row) for row in table] for table in zh] == [[len(table[0])] * len(table) for table in zh]


def test_the_notation_table_gives_each_angle_its_axis_symbols_and_ring():
    table = tables(source("article", "en"))[0]
    assert len(table) == 2 + 3 and len(table[0]) == 5  # header, rule, pitch, roll, yaw
    assert [row[1][0] for row in table[2:]] == ["$x$", "$y$", "$z$"]
    assert [row[2] for row in table[2:]] == [[r"$\theta_1$", r"$\alpha$"], [r"$\theta_2$", r"$\theta$"],
                                             [r"$\theta_3$", r"$\beta$"]]
    assert [row[3] for row in table[2:]] == [["$a_3$", r"$\alpha$"], ["$a_2$"], ["$a_1$", r"$\beta$"]]
    assert [row[4] for row in table[2:]] == [["$R_x$"], ["$R_y$"], ["$R_z$"]]


def front_matter(md):
    found = re.match(r"\A---\n(.*?)\n---\n", md, re.S)
    return found.group(1) if found else ""


@pytest.mark.parametrize("page", PAGES)
def test_same_front_matter(page):
    assert front_matter(source(page, "zh")) == front_matter(source(page, "en"))


@pytest.mark.parametrize("page", PAGES)
def test_same_admonitions(page):
    kinds = lambda md: re.findall(r"^\s*(?:!!!|\?\?\?\+?) (\w+)", md, re.M)
    assert kinds(source(page, "zh")) == kinds(source(page, "en"))


@pytest.mark.parametrize("page", PAGES)
def test_nothing_left_untranslated(page):
    untranslated = [p for p in prose(source(page, "zh")) if not CJK.search(p)]
    assert untranslated == []
    en = source(page, "en")
    for quoted in EN_MAY_QUOTE:
        en = en.replace(quoted, "")
    assert CJK.findall(en) == []


def widget_strings():
    from hooks.markup import MODULES
    from hooks.strings import STRINGS
    yield "shared", STRINGS
    for name, module in MODULES.items():
        yield name, module.STRINGS


@pytest.mark.parametrize("name, strings", list(widget_strings()), ids=lambda v: v if isinstance(v, str) else "")
def test_every_widget_label_message_and_caption_is_translated(name, strings):
    assert set(strings["zh"]) == set(strings["en"])
    # Chinese text, unless the string is only symbols, numbers or formula letters.
    untranslated = [k for k, v in strings["zh"].items() if re.search(r"[A-Za-z]{3}", re.sub(r"\{[a-z_]+\}", "", v))
                    and not CJK.search(v)]
    assert untranslated == []
    assert [k for k, v in strings["en"].items() if CJK.search(v)] == []
