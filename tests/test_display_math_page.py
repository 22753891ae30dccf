"""No display equation scrolls sideways on a desktop: each fits the text column (phones may scroll)."""
import pytest

from tests.pages import ARTICLE, show_every_block

pytestmark = pytest.mark.page


@pytest.mark.parametrize("width", [1024, 1280])
@pytest.mark.parametrize("lang", ARTICLE)
def test_every_display_equation_fits_the_column(site, page, lang, width):
    page.set_viewport_size({"width": width, "height": 900})
    site.open(ARTICLE[lang])
    show_every_block(page)
    sizes = page.evaluate("""() => [...document.querySelectorAll('.md-typeset math[display="block"]')].map(d => ({
        text: d.textContent.trim().slice(0, 60),
        scroll: d.parentElement.scrollWidth, client: d.parentElement.clientWidth, wide: d.scrollWidth }))""")
    assert len(sizes) >= 18
    assert [s for s in sizes if s["scroll"] > s["client"] or s["wide"] > s["client"]] == []
