"""The home page shows what the site is about before a word of the article: a still picture of
gimbal-lock-lab's rings at the lock, drawn at build time, that loads no script and links to the
live lab."""
import re

import numpy as np
import pytest

from tests.site_map import PAGES

FIGURE = re.compile(r'<figure class="gl-picture" id="gimbal-lock-lab-picture">(.*?)</figure>', re.S)


def attrs(tag: str) -> dict:
    return dict(re.findall(r'([a-z0-9-]+)="([^"]*)"', tag))


def element(html: str, kind: str, key: str) -> dict:
    return attrs(re.search(rf'<{kind} data-svg="{key}"[^>]*>', html).group(0))


@pytest.mark.parametrize("lang", ["zh", "en"])
def test_the_home_page_shows_the_rings_at_the_lock_as_a_still_picture_linked_to_the_live_lab(built, lang):
    site, _ = built
    home = (site / PAGES["index"][lang].lstrip("/") / "index.html").read_text(encoding="utf-8")
    figures = FIGURE.findall(home)
    assert len(figures) == 1
    picture = figures[0]
    svg = attrs(re.search(r"<svg[^>]*>", picture).group(0))
    assert svg["role"] == "img" and "tabindex" not in svg and "data-role" not in svg  # a picture, not a control
    assert "data-widget" not in home and "runtime.js" not in home and "worker.js" not in home  # loads nothing
    assert re.search(r"<title[^>]*>[^<]+</title>", picture) and "<desc" in picture
    assert len(re.findall(r'data-svg="ring\d-front"', picture)) == 3
    # The lock, as drawn: the outer and the inner ring's axles lie on one line through the centre,
    # and both rings are marked locked.
    ends = [np.array([[float(a["x1"]), float(a["y1"])], [float(a["x2"]), float(a["y2"])]])
            for a in (element(picture, "line", "ring1-axis"), element(picture, "line", "ring3-axis"))]
    direction = ends[0][1] - ends[0][0]
    for point in (*ends[1], (160.0, 160.0)):
        offset = point - ends[0][0]
        assert abs(direction[0] * offset[1] - direction[1] * offset[0]) / np.hypot(*direction) < 0.05
    for key in ("ring1-front", "ring3-front"):
        assert "gl-locked" in element(picture, "path", key)["class"].split()
    assert "gl-locked" not in element(picture, "path", "ring2-front")["class"].split()
    # Its caption's link lands on the lab in the article, in the same language.
    href = re.search(r'<figcaption>.*?<a href="([^"]+)">', picture, re.S).group(1)
    path, anchor = href.split("#")
    article = (site / PAGES["index"][lang].lstrip("/") / path / "index.html").read_text(encoding="utf-8")
    assert (PAGES["index"][lang] + path) == PAGES["article"][lang]
    assert f'id="{anchor}"' in article and 'data-widget="gimbal-lock-lab"' in article
    # Its words are not the home page's in the search index, which leads a search to the article.
    index = (site / PAGES["index"][lang].lstrip("/") / "search" / "search_index.json").read_text(encoding="utf-8")
    said = re.sub(r"<[^>]+>", "", re.search(r"<figcaption>(.*?)</a>", picture, re.S).group(1)).strip()
    assert said and said not in index and "data-search-exclude" not in home
