"""Material's search index, one per language, written as UTF-8.

- mkdocs-static-i18n merges both languages' pages into one index at search/search_index.json: a
  search from a Chinese page listed English pages too, and every reader's first visit fetched
  both languages. Each language now has its own index. The default language's stays at search/;
  another language's goes to <locale>/search/, and that language's pages name their own folder
  as the site's base in Material's __config, which is where Material fetches the index from and
  what it resolves each result's location against (212 kB for both -> 122 kB zh, 90 kB en).
- Material's search plugin escapes every non-ASCII character (\\uXXXX: six bytes for a Chinese
  character that UTF-8 spells in three). The same JSON in UTF-8 is about a third smaller.
"""
import json
import posixpath
import re
from pathlib import Path

from mkdocs.plugins import event_priority

BASE = re.compile(r'(<script id="__config" type="application/json">\{[^<]*?"base": ")([^"]*)(")')


def write(path: Path, index: dict):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(index, ensure_ascii=False, separators=(",", ":")), encoding="utf-8")


def split(index: dict, locale: str) -> tuple[dict, dict]:
    """The index without `locale`'s pages, and `locale`'s own, located from its folder."""
    prefix = f"{locale}/"
    mine = [{**d, "location": d["location"][len(prefix):]} for d in index["docs"] if d["location"].startswith(prefix)]
    rest = [d for d in index["docs"] if not d["location"].startswith(prefix)]
    return {**index, "docs": rest}, {**index, "docs": mine}


def rebase(site: Path, locale: str):
    """Each page of `locale` names its language's folder as Material's base."""
    root = site / locale
    for page in root.rglob("*.html"):
        base = posixpath.relpath(root.as_posix(), page.parent.as_posix())
        html = page.read_text(encoding="utf-8")
        page.write_text(BASE.sub(lambda m: m.group(1) + base + m.group(3), html, count=1), encoding="utf-8")


@event_priority(-100)  # after Material's search plugin, and mkdocs-static-i18n, have written the index
def on_post_build(config):
    site = Path(config.site_dir)
    path = site / "search" / "search_index.json"
    if not path.is_file():  # a language build's: mkdocs-static-i18n writes the index at the end
        return
    index = json.loads(path.read_text(encoding="utf-8"))
    for language in config.plugins["i18n"].config.languages:
        if language.default or not language.build:
            continue
        index, own = split(index, language.locale)
        if own["docs"]:  # an earlier pass of this hook has already moved them
            write(site / language.locale / "search" / "search_index.json", own)
            rebase(site, language.locale)
    write(path, index)
