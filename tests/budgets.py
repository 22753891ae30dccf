"""Each page's weight budget (issue #28), and how a built page is weighed: the bytes of its HTML
and the number of its elements, counted by a parser, not by the browser, so that the figure is
what a first visit downloads and parses. `make bench` and tests/test_page_budgets.py share it."""
import html.parser
from pathlib import Path

# Every page's, the article's too, now that each formula is written once (as MathML).
HTML_BYTES, ELEMENTS = 400_000, 8_000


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
