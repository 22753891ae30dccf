"""The browser context that page tests share on a worker (conftest.context) is reset completely
between tests: what one test leaves behind never reaches the next, but for the caches."""
import pytest

from tests.conftest import reset

pytestmark = pytest.mark.page
PLANTED = "/assets/widgets/widgets.css"


STORAGE = "() => [Object.entries(localStorage), sessionStorage.length]"


def test_the_reset_leaves_no_page_route_cookie_permission_or_storage_but_keeps_the_caches(browser, context, page, server):
    page.goto(server + "/")
    page.evaluate("""async () => {
        localStorage.setItem('left', 'behind');
        sessionStorage.setItem('left', 'behind');
        await (await caches.open('kept-by-a-test')).put('/kept', new Response('kept'));
    }""")
    context.add_cookies([{"name": "left", "value": "behind", "url": server}])
    context.grant_permissions(["clipboard-read"], origin=server)
    context.route(f"**{PLANTED}", lambda r: r.fulfill(status=200, body="planted"))
    context.new_page()
    assert page.evaluate("u => fetch(u).then(r => r.text())", PLANTED) == "planted"

    reset(context, server)

    assert context.pages == []
    assert context.cookies() == []
    fresh = context.new_page()
    fresh.goto(server + "/")
    new = browser.new_context()  # what a first visit finds (the palette Material writes on load)
    first = new.new_page()
    first.goto(server + "/")
    assert fresh.evaluate(STORAGE) == first.evaluate(STORAGE)
    assert ["left", "behind"] not in fresh.evaluate(STORAGE)[0]
    new.close()
    assert fresh.evaluate("() => navigator.permissions.query({name: 'clipboard-read'}).then(p => p.state)") == "prompt"
    assert fresh.evaluate("u => fetch(u).then(r => r.text())", PLANTED) != "planted"
    assert fresh.evaluate("() => caches.open('kept-by-a-test').then(c => c.match('/kept')).then(r => r && r.text())") == "kept"
    fresh.evaluate("() => caches.delete('kept-by-a-test')")
