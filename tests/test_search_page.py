"""Material's search, as a reader uses it, over the index hooks/search_index.py rewrites as
UTF-8: a word of the article, typed into the search box of a text page, finds the article in
either language."""
import re

import pytest
from playwright.sync_api import expect

pytestmark = pytest.mark.page
# (page, a word the article's title holds, where the article is)
SEARCHES = {"zh": ("/", "欧拉角", "/article/"), "en": ("/en/", "gimbal", "/en/article/")}


@pytest.mark.parametrize("lang", SEARCHES)
def test_a_word_of_the_article_finds_it(site, page, lang):
    start, word, article = SEARCHES[lang]
    page.goto(site.url + start)
    page.locator("input.md-search__input").fill(word)
    first = page.locator(".md-search-result__item a").first
    expect(first).to_have_attribute("href", re.compile(re.escape(article)))
    assert word.lower() in first.inner_text().lower()
