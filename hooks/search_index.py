"""Material's search index written as UTF-8 instead of ASCII.

Its search plugin escapes every non-ASCII character (\\uXXXX: six bytes for a Chinese character
that UTF-8 spells in three), and the browser fetches the index on a first visit to any page.
The same JSON in UTF-8 is about a third smaller (311 -> 212 kB for this site).
"""
import json
from pathlib import Path

from mkdocs.plugins import event_priority


@event_priority(-100)  # after Material's search plugin has written the index
def on_post_build(config):
    path = Path(config.site_dir) / "search" / "search_index.json"
    if path.is_file():  # the root build's; mkdocs-static-i18n's language builds write none
        index = json.loads(path.read_text(encoding="utf-8"))
        path.write_text(json.dumps(index, ensure_ascii=False, separators=(",", ":")), encoding="utf-8")
