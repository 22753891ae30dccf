"""Links into the article keep working after companion pages took sections out of it.

A companion page names the page its sections came from in its front matter
(`moved_from: article.md`). Every id it holds but its title's (its headings, its widgets and their parts) was
that page's before, so the old page's <head> gets a script, first of its scripts, that sends an
address naming one of them (`#apollo-11`, or `?euler-recovery-1.qw=0.3` with no fragment) on to
the page that holds it now, query and fragment kept. It replaces the address, so the back
button does not return to it. An id both pages hold fails the build: one link, two places.

mkdocs renders every page's content before it writes any page, so the companions' ids are
known by the time the old page is written.
"""
import json
import re

from mkdocs.exceptions import PluginError
from mkdocs.utils import get_relative_url

CHARSET = '<meta charset="utf-8">'
ID = re.compile(r'\bid="([^"]+)"')
TITLE = re.compile(r"<h1\b[^>]*>")
# Object.hasOwn: a fragment such as #constructor must not find Object's own properties.
FORWARD = ('<script>(()=>{{const moved={moved};let id="";try{{id=decodeURIComponent(location.hash.slice(1))}}'
           'catch{{}}let to=Object.hasOwn(moved,id)?moved[id]:"";'
           'if(!to&&!location.hash)for(const key of new URLSearchParams(location.search).keys()){{'
           'const w=key.split(".")[0];if(Object.hasOwn(moved,w)){{to=moved[w];break}}}}'
           'if(to)location.replace(to+location.search+location.hash)}})()</script>')

moved = {}  # (source page's src_uri, locale) -> {id: the page that holds it now}


def locale(page) -> str:
    return getattr(page.file, "locale", "") or ""


def on_pre_build(config):
    moved.clear()  # mkdocs serve rebuilds in the same process


def on_page_content(html, page, config, files):
    source = page.meta.get("moved_from")
    if source:
        here = moved.setdefault((source, locale(page)), {})
        # Its title is its own: the old page keeps one too (a Chinese title's id is "_1" on both).
        here.update({i: page for i in ID.findall(TITLE.sub("", html))})
    return html


def on_post_page(output, page, config):
    # mkdocs-static-i18n gives each language's copy of article.md the same src_uri.
    forward = moved.get((page.file.src_uri.replace(f".{locale(page)}.", "."), locale(page)))
    if not forward:
        return output
    body = output[output.find("<body"):]
    both = sorted(set(ID.findall(body)) & set(forward))
    if both:
        raise PluginError(f"{page.file.src_uri}: ids {both} are on a page that took them from it too")
    targets = {i: get_relative_url(p.url, page.url) for i, p in forward.items()}
    script = FORWARD.format(moved=json.dumps(targets, separators=(",", ":"), sort_keys=True))
    return output.replace(CHARSET, CHARSET + script, 1)
