"""Material's search, as a reader uses it, over the indexes hooks/search_index.py writes, one per
language and in UTF-8: a word of the article, typed into the search box of a text page, finds the
article in the page's language, and only pages of that language; each page fetches its own
language's index only."""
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


# A word both languages' pages hold ("gimbal" is in the Chinese pages' own text too).
@pytest.mark.parametrize("lang", SEARCHES)
def test_a_search_lists_only_pages_of_the_pages_language_from_its_own_index(site, page, lang):
    start, _, article = SEARCHES[lang]
    indexes = []
    page.on("request", lambda r: "search_index" in r.url and indexes.append(r.url))
    page.goto(site.url + start)
    page.locator("input.md-search__input").fill("gimbal")
    results = page.locator(".md-search-result__item a")
    expect(results.first).to_be_attached(timeout=15_000)
    hrefs = results.evaluate_all("links => links.map(a => new URL(a.href).pathname)")
    assert article in hrefs and all(h.startswith("/en/") == (lang == "en") for h in hrefs), hrefs
    assert indexes == [site.url + ("/en" if lang == "en" else "") + "/search/search_index.json"]
