"""The page a static host answers for a missing address (404.html), in a real Chromium: it speaks
both languages, links to both home pages, and asks for nothing that is not there."""
import re

import pytest

pytestmark = pytest.mark.page


def test_a_missing_address_is_answered_in_both_languages_with_both_home_pages(page, server, guard, built):
    site, _ = built
    missing = f"{server}/en/article/no-such-section/"
    body = (site / "404.html").read_bytes()
    # As a host does: the missing address itself answers 404 with the site's 404.html.
    page.route(missing, lambda route: route.fulfill(status=404, body=body, content_type="text/html"))
    guard.allow(re.escape(f"HTTP 404: {missing}"))
    # Chromium logs that answer too, as "(Not Found)"; the test server's own 404s, for anything
    # else the page asked for, say "(File not found)" and still fail the test.
    guard.allow(re.escape("status of 404 (Not Found)"))
    page.goto(missing)
    page.wait_for_load_state("networkidle")  # Material's own requests (once a sitemap per language) are done
    zh = page.locator('article p[lang="zh"] a')
    en = page.locator('article p[lang="en"] a')
    assert zh.text_content() == "回到中文首页" and en.text_content() == "Back to the English home page"
    for link, lang in ((zh, "zh"), (en, "en")):
        target = link.evaluate("a => a.href")
        home = page.context.new_page()
        try:
            assert home.goto(target).status == 200
            assert home.locator("html").get_attribute("lang") == lang
        finally:
            home.close()
