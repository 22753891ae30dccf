"""Each page's weight budget (issue #28), and how a built page is weighed: the bytes of its HTML
and the number of its elements, counted by a parser, not by the browser, so that the figure is
what a first visit downloads and parses. `make bench` and tests/test_page_budgets.py share it."""
import html.parser
from pathlib import Path

HTML_BYTES, ELEMENTS = 400_000, 8_000
# The article is the note's one page, and KaTeX writes each of its formulas twice (HTML and
# MathML): until its math is written once it has a ceiling of its own, a little above its size
# once the companion pages took section 0.4 (827 kB and 17,659 elements in Chinese, with the
# unseen copies that hold its steppers' lines at their tallest), so that it cannot grow unseen.
ARTICLE_HTML_BYTES, ARTICLE_ELEMENTS = 850_000, 18_000


def budget(name: str) -> tuple[int, int]:
    return (ARTICLE_HTML_BYTES, ARTICLE_ELEMENTS) if name == "article" else (HTML_BYTES, ELEMENTS)


class _Counter(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.elements = 0

    def handle_starttag(self, tag, attrs):
        self.elements += 1


def weigh(path: Path) -> tuple[int, int]:
    """(bytes, elements) of a built page."""
    data = path.read_bytes()
    counter = _Counter()
    counter.feed(data.decode("utf-8"))
    return len(data), counter.elements
