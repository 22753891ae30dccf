"""hooks/language_links.py on 404.html: the alternates go (Material would fetch a sitemap beside
each), the root-absolute links stay (the file is served at every missing address)."""
from hooks.language_links import on_post_template

HEAD = ('<head><link rel="alternate" href="/" hreflang="zh"><link rel="alternate" href="/en/" hreflang="en">'
        '</head><a href="/en/" hreflang="en" class="md-select__link">English</a>')


def test_404_loses_its_alternates_and_keeps_its_absolute_links():
    assert on_post_template(HEAD, "404.html", {}) == '<head></head><a href="/en/" hreflang="en" class="md-select__link">English</a>'


def test_other_templates_are_left_alone():
    assert on_post_template(HEAD, "sitemap.xml", {}) == HEAD
