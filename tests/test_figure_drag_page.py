"""Dragging a figure. On a touch screen a vertical swipe that starts on a figure scrolls the page,
as it does in the margin, and a horizontal drag turns the figure (the camera, or the object of
euler-recovery). Touches go through Chromium's own input pipeline (CDP Input.dispatchTouchEvent),
so the page's touch-action decides, as it does for a finger. A mouse drags any way and selects no
text on the way."""
import pytest

from tests.pages import ARTICLE, params_of, settle
from tests.site_map import page_of

pytestmark = pytest.mark.page
WIDTH, HEIGHT = 375, 812
# The figures a finger can drag: a camera (orbit) and an object (arcball).
FIGURES = [("frame-explorer-1", '[data-role="orbit"]'), ("euler-recovery-1", '[data-role="arcball"]')]


@pytest.fixture
def browser_context_args(browser_context_args):
    return {**browser_context_args, "viewport": {"width": WIDTH, "height": HEIGHT}, "device_scale_factor": 1,
            "has_touch": True, "is_mobile": True}


def swipe(page, x: float, y: float, dx: float, dy: float, steps: int = 12):
    """One finger down at (x, y), moved by (dx, dy) in `steps` moves, then lifted."""
    cdp = page.context.new_cdp_session(page)
    point = lambda i: [{"x": x + dx * i / steps, "y": y + dy * i / steps}]
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": point(0)})
    for i in range(1, steps + 1):
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": point(i)})
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    cdp.detach()


def figure_state(page, wid: str, css: str) -> tuple:
    """What a drag would change: the camera or the quaternion the widget holds, and the drawing."""
    widget = page.locator(f"#{wid}")
    settle(page)
    return params_of(widget), widget.locator(css).inner_html()


def centre_of(page, wid: str, css: str) -> dict:
    figure = page.locator(f"#{wid} {css}")
    figure.evaluate("el => el.scrollIntoView({block: 'center', behavior: 'instant'})")
    box = figure.bounding_box()
    return {"x": box["x"] + box["width"] / 2, "y": box["y"] + box["height"] / 2}


def at_the_figure(site, page, lang: str, wid: str, css: str) -> tuple:
    """The figure's page open with it in the middle of the screen: its centre, its state, scrollY."""
    site.open(page_of(wid.rsplit("-", 1)[0], lang))
    at = centre_of(page, wid, css)
    return at, figure_state(page, wid, css), page.evaluate("() => scrollY")


@pytest.mark.parametrize("lang", ARTICLE)
@pytest.mark.parametrize("wid,css", FIGURES)
def test_a_vertical_swipe_on_a_figure_scrolls_the_page_and_leaves_the_figure(site, page, lang, wid, css):
    at, before, top = at_the_figure(site, page, lang, wid, css)
    swipe(page, at["x"], at["y"] + 100, 0, -250)
    page.wait_for_function("top => Math.abs(scrollY - top) > 100", arg=top)  # as far as in the margin
    assert figure_state(page, wid, css) == before


@pytest.mark.parametrize("lang", ARTICLE)
@pytest.mark.parametrize("wid,css", FIGURES)
def test_a_horizontal_drag_on_a_figure_turns_it_and_does_not_scroll(site, page, lang, wid, css):
    at, before, top = at_the_figure(site, page, lang, wid, css)
    swipe(page, at["x"] - 60, at["y"], 120, 0)
    after = figure_state(page, wid, css)
    assert after[1] != before[1]  # the drawing turned (and, for the object, its quaternion)
    assert page.evaluate("() => scrollY") == top


@pytest.mark.parametrize("wid,css", FIGURES)
def test_a_mouse_drag_turns_the_figure_either_way_and_selects_no_text(site, page, wid, css):
    site.open(page_of(wid.rsplit("-", 1)[0], "en"))
    at = centre_of(page, wid, css)
    for dx, dy in ((0, 80), (80, 0)):  # vertical and horizontal: a mouse never scrolls the page
        before = figure_state(page, wid, css)
        page.mouse.move(at["x"] - dx / 2, at["y"] - dy / 2)
        page.mouse.down()
        page.mouse.move(at["x"] + dx / 2, at["y"] + dy / 2, steps=8)
        page.mouse.up()
        assert figure_state(page, wid, css)[1] != before[1], (dx, dy)
        assert page.evaluate("() => getSelection().toString()") == ""
