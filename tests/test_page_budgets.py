"""No page of the built site goes over its budget of HTML bytes and elements (tests/budgets.py)."""
import pytest

from tests.budgets import ELEMENTS, HTML_BYTES, weigh
from tests.site_map import PAGES


@pytest.mark.parametrize("lang", ["zh", "en"])
@pytest.mark.parametrize("name", PAGES)
def test_each_page_is_within_its_html_and_element_budget(built, name, lang):
    site, _ = built
    size, elements = weigh(site / PAGES[name][lang].lstrip("/") / "index.html")
    assert size <= HTML_BYTES, f"{PAGES[name][lang]}: {size:,} bytes of HTML, over its budget of {HTML_BYTES:,}"
    assert elements <= ELEMENTS, f"{PAGES[name][lang]}: {elements:,} elements, over its budget of {ELEMENTS:,}"


def test_the_weighing_counts_every_element_and_byte(tmp_path):
    page = tmp_path / "index.html"
    page.write_text("<!doctype html><html><body><p>两<b>x</b></p><br><svg><path/></svg></body></html>", encoding="utf-8")
    assert weigh(page) == (len(page.read_bytes()), 7)  # html body p b br svg path
    assert (HTML_BYTES, ELEMENTS) == (400_000, 8_000)  # issue #28's, for every page
