"""Language links that work from any host and sub-path.

mkdocs-static-i18n writes root-absolute links ("/en/article/"); they are made relative to the
page. The <head> alternates are dropped: Material fetches a sitemap.xml beside each of them,
which 404s for every page but the home page, and the switcher already links page to page.
"""
import posixpath
import re

HEAD_ALTERNATE = re.compile(r'\s*<link rel="alternate" href="[^"]*" hreflang="[^"]*">')
SWITCHER_LINK = re.compile(r'(<a href=")(/[^"]*)(" hreflang="[^"]*" class="md-select__link">)')


def relative(target: str, page_url: str) -> str:
    here = posixpath.dirname("/" + page_url) if not page_url.endswith("/") else "/" + page_url
    rel = posixpath.relpath(target, here)
    return rel + "/" if target.endswith("/") and rel != "." else ("./" if rel == "." else rel)


def on_post_page(output, page, config):
    output = HEAD_ALTERNATE.sub("", output)
    return SWITCHER_LINK.sub(lambda m: m.group(1) + relative(m.group(2), page.url) + m.group(3), output)


def on_post_template(output, template_name, config):
    # 404.html is served at every missing address, so its links stay root-absolute; its alternates
    # go, as on the pages.
    return HEAD_ALTERNATE.sub("", output) if template_name == "404.html" else output
