"""Every id the article had before its section 0.4 went to companion pages still names
something: on the article, or on the page its forwarding script sends that id to."""
import json
import posixpath
import re

import pytest
from mkdocs.exceptions import PluginError

from hooks import moved_anchors
from tests.conftest import ROOT
from tests.site_map import BEYOND, COMPANIONS, PAGES

# The ids in the article's content as it was built before the split (commit 02641c2), each language.
BEFORE = json.loads((ROOT / "tests" / "article_ids_before_pages.json").read_text(encoding="utf-8"))
FORWARD = re.compile(r"<script>\(\(\)=>\{const moved=(\{.*?\});")


def ids(html: str) -> set:
    return set(re.findall(r'\bid="([^"]+)"', html[html.find("<article"):html.find("</article>")]))


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_every_old_id_of_the_article_is_on_it_or_forwarded_to_a_page_that_has_it(built, lang):
    site, _ = built
    article = PAGES["article"][lang]
    html = (site / article.lstrip("/") / "index.html").read_text(encoding="utf-8")
    forward = json.loads(FORWARD.search(html).group(1))
    assert len(BEFORE[lang]) == 197
    here, lost = ids(html), []
    for old in BEFORE[lang]:
        if old in here:
            assert old not in forward, old  # one link, one place
            continue
        target = posixpath.normpath(posixpath.join(article, forward.get(old, "none"))) + "/"
        page = site / target.lstrip("/") / "index.html"
        if not (page.is_file() and old in ids(page.read_text(encoding="utf-8"))):
            lost.append((old, target))
    assert lost == []
    # What went: section 0.4's subsections and its two widgets, each to the page that reads it now.
    assert {k: v for k, v in forward.items() if not re.match(r"(euler-recovery|interpolation)-1.", k)} == {
        "recover-angles": "../recovery/", "quaternions": "../recovery/", "euler-recovery-1": "../recovery/",
        "interpolation": "../interpolation/", "interpolation-1": "../interpolation/",
        "no-escape": "../no-escape/", "apollo-11": "../no-escape/"}


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_only_the_article_forwards_and_each_companion_page_says_where_it_came_from(built, lang):
    site, _ = built
    for name, paths in PAGES.items():
        html = (site / paths[lang].lstrip("/") / "index.html").read_text(encoding="utf-8")
        assert bool(FORWARD.search(html)) == (name == "article"), name
    for name in COMPANIONS:
        assert "moved_from: article.md" in (ROOT / "docs" / f"{name}.{lang}.md").read_text(encoding="utf-8")
    for name in BEYOND:  # written for the site: nothing of the article's to forward there
        assert "moved_from" not in (ROOT / "docs" / f"{name}.{lang}.md").read_text(encoding="utf-8")


class Page:
    def __init__(self, src_uri, url, meta=None):
        self.file = type("File", (), {"src_uri": src_uri, "locale": "en"})()
        self.url, self.meta = url, meta or {}


def test_an_id_on_both_the_old_page_and_the_page_that_took_it_fails_the_build():
    moved_anchors.on_pre_build({})
    moved_anchors.on_page_content('<h1 id="t">T</h1><h2 id="apollo-11">A</h2>',
                                  Page("no-escape.en.md", "en/no-escape/", {"moved_from": "article.md"}), {}, None)
    page = '<head><meta charset="utf-8"></head><body><h2 id="{}">x</h2></body>'
    out = moved_anchors.on_post_page(page.format("t"), Page("article.en.md", "en/article/"), {})
    # The title is the companion's own; the section is forwarded, relative to the article.
    assert '{"apollo-11":"../no-escape/"}' in out and out.index("const moved") < out.index("<body")
    with pytest.raises(PluginError, match="apollo-11"):
        moved_anchors.on_post_page(page.format("apollo-11"), Page("article.en.md", "en/article/"), {})
    moved_anchors.on_pre_build({})
