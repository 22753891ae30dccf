"""The site's pages as the tests know them, written out by hand (not read from mkdocs.yml): each
page's address in each language, and the page of each widget that is not on the article."""

PAGES = {
    "index": {"zh": "/", "en": "/en/"},
    "article": {"zh": "/article/", "en": "/en/article/"},
    "recovery": {"zh": "/recovery/", "en": "/en/recovery/"},
    "interpolation": {"zh": "/interpolation/", "en": "/en/interpolation/"},
    "no-escape": {"zh": "/no-escape/", "en": "/en/no-escape/"},
    "conventions": {"zh": "/conventions/", "en": "/en/conventions/"},
    "lock-flight": {"zh": "/lock-flight/", "en": "/en/lock-flight/"},
}
# Reading order: the navigation's, and the previous / next links'.
ORDER = ["index", "article", "recovery", "interpolation", "no-escape", "conventions", "lock-flight"]
# The companion pages took section 0.4 of the article, with these widgets.
COMPANIONS = ["recovery", "interpolation", "no-escape"]
# The pages written beyond the note from the start, not moved from the article.
BEYOND = ["conventions", "lock-flight"]
HOME = {"euler-recovery": "recovery", "interpolation": "interpolation", "conventions": "conventions", "lock-flight": "lock-flight"}
WIDGET_PAGES = ["article", "recovery", "interpolation", "conventions", "lock-flight"]


def page_of(widget: str, lang: str) -> str:
    """The address of the page that holds `widget`, in `lang`."""
    return PAGES[HOME.get(widget, "article")][lang]

# Every page's address, each language in turn (zh first), in reading order.
ADDRESSES = [PAGES[name][lang] for lang in ("zh", "en") for name in ORDER]
