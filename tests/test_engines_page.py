"""Every page in Firefox ESR and WebKitGTK, in both languages: each widget goes live, its first
interaction (real key presses, a mouse click) shows scipy's numbers, a link's state is applied,
bad input gets its translated message, and nothing errs: no console error, no failed or
off-origin request, no CSP violation (reported to the watched server, tests/watched_site.py).

Chromium runs the rest of the page tests; these hold the other two engines to the same numbers.
"""
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from tests.engines import SELECT_ALL, launch
from tests.oracles import chain, rotation
from tests.pages import messages
from tests.site_map import PAGES, WIDGET_PAGES, page_of
from tests.watched_site import WatchedSite

# WebKitGTK's web process crashed once in CI, twenty page boots into one browser's session ("session
# deleted because of page crash or hang", the script call then unreadable). A test that meets a
# crashed browser runs once more, in a new one (pytest-rerunfailures); any other failure fails at once.
CRASHED = ["InvalidSessionIdException", "page crash", "Could not parse script result"]
pytestmark = [pytest.mark.page, pytest.mark.engines, pytest.mark.flaky(reruns=1, only_rerun=CRASHED)]
LANGS = ("zh", "en")
TEXT_PAGES = ("index", "no-escape")  # pages with no widget
LIVE_S = 120  # a cold boot in WebKitGTK on a loaded machine
SHOW_S = 30


def columns(m) -> list:
    """A figure-stepper's three body-axis readouts: the columns of the rotation, 2 decimals."""
    return ["(" + ", ".join(f"{v:.2f}".replace("-0.00", "0.00") for v in m[:, k]) + ")" for k in range(3)]


def q_matrix(w, x, y, z):
    return Rotation.from_quat([x, y, z, w]).as_matrix()  # scipy normalises; its order is scalar last


def slerp(start, end, t):
    return Slerp([0, 1], Rotation.from_euler("XYZ", [start, end], degrees=True))([t]).as_matrix()[0]


def lerp(start, end, t):
    return rotation("XYZ", np.add(start, np.multiply(t, np.subtract(end, start))))


S, E = [-70, 87, -80], [90, 87, 90]  # the article's interpolation keyframes
# One case per widget on the article: (its id, the field, the value typed or linked, the cells it
# must then show, from scipy with the article's other parameters written out here by hand).
# A figure-stepper case presses "previous" instead: its axes after the first rotation alone.
CASES = [
    ("frame-explorer-1", "a3", "45", {"E": rotation("XYZ", [30, 90, 45]), "R1": rotation("X", [30]),
                                      "R2": rotation("Y", [90]), "R3": rotation("Z", [45])}),
    ("commutativity-1", "theta", "30", {"RxRz": chain("xz", [30, 90]), "RzRx": chain("zx", [90, 30]),
                                       "diff": chain("xz", [30, 90]) - chain("zx", [90, 30])}),
    ("composition-stepper-1", "a2", "20", {"Eint": rotation("XY", [40, 20]), "Eext": rotation("xy", [40, 20]),
                                          "Eint-xy": rotation("XY", [40, 20]), "Eext-yx": rotation("yx", [20, 40])}),
    ("gimbal-lock-lab-1", "beta", "50", {"E": rotation("XYZ", [30, 90, 50]), "collapsed": chain("xy", [80, 90])}),
    ("fourth-gimbal-1", "gamma", "10", {"E4": chain("xyzx", [30, 90, 20, 10]), "collapsed": chain("xyx", [50, 90, 10])}),
    ("extrinsic-lock-1", "a1", "50", {"E": rotation("zyx", [50, 90, 30]), "collapsed": chain("xy", [80, 90])}),
    ("euler-recovery-1", "qw", "1", {"R": q_matrix(1, .5, .5, .5)}),
    ("interpolation-1", "t", "0.25", {"euler": lerp(S, E, .25), "slerp": slerp(S, E, .25)}),
    ("conventions-1", "a1", "45", {"R": rotation("ZYX", [45, 20, 10])}),
    # The near miss at 2.5 s: an eighth of a turn about the world's z after the start Rx(89.5°).
    ("lock-flight-1", "t", "2.5", {"E": chain("zx", [45, 89.5])}),
    ("conjugation-1", "beta", "60", {
        "rodrigues": chain("xyx", [30, 60, -30]), "conjugate": chain("xyx", [30, 60, -30]),
        "RypRx": chain("xyx", [30, 60, -30]) @ rotation("X", [30]), "RxRy": chain("xy", [30, 60])}),
]
# The figure-stepper placements with a rotation to step back from: (id, its first rotation).
STEPPERS = [("figure-stepper-2", rotation("X", [40])), ("figure-stepper-3", rotation("X", [40])),
            ("figure-stepper-4", np.eye(3)), ("figure-stepper-5", rotation("X", [30])),
            ("figure-stepper-6", np.eye(3)), ("figure-stepper-7", rotation("Z", [30])),
            ("figure-stepper-8", rotation("X", [30]))]
# The widgets of each page that has some (19 in all).
WIDGET_COUNT = {"article": 15, "recovery": 1, "interpolation": 1, "conventions": 1, "lock-flight": 1}


def on(where: str, lang: str, cases: list) -> list:
    """The cases, or steppers, whose widget is on that page."""
    return [c for c in cases if page_of(c[0].rsplit("-", 1)[0], lang) == PAGES[where][lang]]

STATES = "() => [...document.querySelectorAll('[data-widget]')].map(w => w.dataset.state)"
CELLS = """id => Object.fromEntries([...document.getElementById(id).querySelectorAll('[data-matrix]')].map(
  m => [m.dataset.matrix, [...m.querySelectorAll('[data-cell]')].map(c => c.textContent)]))"""
IDLE = "id => document.getElementById(id).getAttribute('aria-busy') !== 'true'"
TEXTS = """id => Object.fromEntries(['dir-x', 'dir-y', 'dir-z'].map(
  k => [k, document.getElementById(id).querySelector(`[data-text="${k}"]`).textContent]))"""
FIELD = """([id, name]) => { const f = document.getElementById(id).querySelector(`input[type="number"][name="${name}"]`);
  const m = document.getElementById(id).querySelector('[data-role="message"]');
  return {value: f.value, min: f.min, max: f.max, "input-range": f.dataset.sayRange || 'input-range',
          invalid: f.getAttribute('aria-invalid'), message: m.hidden ? null : m.textContent}; }"""


# A new browser for each test: an engine's tests spread over both xdist workers, and a crash (above)
# fails only the test it happened in.
@pytest.fixture(params=("firefox", "webkit"))
def engine(request, built):
    site = WatchedSite(built[0], probe=request.param == "webkit")
    browser = launch(request.param)
    browser.site = site
    yield browser
    browser.close()
    site.close()


@pytest.fixture
def watched(engine):
    """The engine, checked after each test: nothing erred, in the page or at the server."""
    engine.site.problems()
    yield engine
    problems = engine.errors(engine.site.url) + engine.site.problems()
    assert not problems, f"{engine.name}:\n" + "\n".join(problems)


def until(browser, check, what: str, wait_s: float = SHOW_S):
    """Poll (never sleep a fixed time) until check() is true; fail naming what was awaited."""
    deadline = time.monotonic() + wait_s
    while not check():
        assert time.monotonic() < deadline, f"{browser.name}: timed out waiting for {what}"
        time.sleep(0.05)


def open_live(browser, path: str, count: int):
    browser.goto(browser.site.url + path)
    try:
        until(browser, lambda: set(browser.call(STATES)) == {"ready"}, f"every widget of {path} to go live", LIVE_S)
    except AssertionError as late:
        status = browser.call("() => document.querySelector('[data-role=\"engine\"]').textContent.trim()")
        raise AssertionError(f"{late}\nstates: {browser.call(STATES)}\nstatus: {status}\n"
                             f"errors: {browser.errors(browser.site.url)}") from None
    states = browser.call(STATES)
    assert len(states) == count, states


def near(shown: dict, want: dict) -> bool:
    return set(want) <= set(shown) and all(
        np.allclose(np.array(shown[k], dtype=float), np.asarray(want[k]).ravel(), atol=5.1e-5, rtol=0) for k in want)


def assert_shows(browser, wid: str, want: dict, label: str):
    try:
        until(browser, lambda: browser.call(IDLE, wid) and near(browser.call(CELLS, wid), want), f"{wid} to show {label}")
    except AssertionError as late:
        inputs = browser.call("id => [...document.getElementById(id).querySelectorAll('input')].map(e => e.name + '=' + e.value)", wid)
        raise AssertionError(f"{late}\nidle: {browser.call(IDLE, wid)}\nshown: {browser.call(CELLS, wid)}\nfields: {inputs}") from None
    shown = browser.call(CELLS, wid)
    assert near(shown, want), (browser.name, wid, label, shown)
    assert not any(c.startswith("-0.0000") or "NaN" in c for cells in shown.values() for c in cells), shown


def type_into(browser, wid: str, name: str, text: str):
    """Select the field's text and type over it, key by key, as a reader would."""
    browser.keys(f'#{wid} input[type="number"][name="{name}"]', SELECT_ALL, text)


STEP = "id => document.getElementById(id).querySelector('input[type=\"range\"][name=\"step\"]').value"


def press_previous(browser, wid: str):
    """Click a figure's "previous" button. The page may still be laying out blocks that scrolled
    into view (content-visibility), which can move the button under the pointer: a click that
    moved no step is made again, and the step is read at once, so none is taken twice."""
    before = browser.call(STEP, wid)
    for _ in range(3):
        browser.click(f'#{wid} button[data-nudge=\'{{"step": -1}}\']')
        if browser.call(STEP, wid) != before:
            return
    raise AssertionError(f"{browser.name}: three clicks on {wid}'s previous button moved no step")


def first_interactions(browser, where: str, lang: str):
    """Each widget's first interaction (a typed value, a stepper's "previous") shows scipy's numbers."""
    for wid, name, value, want in on(where, lang, CASES):
        type_into(browser, wid, name, value)
        assert_shows(browser, wid, want, f"{name} = {value} typed")
        assert browser.call(FIELD, [wid, name])["message"] is None, wid
    for wid, first in on(where, lang, STEPPERS):
        press_previous(browser, wid)
        until(browser, lambda: browser.call(IDLE, wid) and list(browser.call(TEXTS, wid).values()) == columns(first),
              f"{wid} to step back")


# Bad input, typed key by key: letters in every widget's field (refused key by key, so nothing is
# applied on the way), and a time past the end of interpolation's [0, 1].
BAD = [(wid, name, "abc", "input-bad") for wid, name, _, _ in CASES] + [("interpolation-1", "t", "5", "input-range")]


def bad_input(browser, where: str, lang: str):
    """Bad input gets its translated message and keeps the numbers shown before it."""
    for wid, name, text, key in on(where, lang, BAD):
        before = browser.call(CELLS, wid)
        field = browser.call(FIELD, [wid, name])
        type_into(browser, wid, name, text)
        key = field[key] if key == "input-range" else key  # a quaternion's field has its own range message
        said = messages(wid.rsplit("-", 1)[0], lang)[key].replace("{lo}", field["min"]).replace("{hi}", field["max"])
        until(browser, lambda: browser.call(FIELD, [wid, name])["message"] == said, f"{wid}'s message for {text!r}")
        now = browser.call(FIELD, [wid, name])
        if key == "input-bad":  # refused keys never reach the field: it keeps its number, which is valid
            assert (now["value"], now["invalid"]) == (field["value"], None), wid
        else:  # a number out of range stays in the field, marked invalid
            assert (now["value"], now["invalid"]) == (text, "true"), wid
        assert browser.call(CELLS, wid) == before, wid
        type_into(browser, wid, name, field["value"])
        browser.keys(f'#{wid} input[type="number"][name="{name}"]', "Tab")  # leaving the field clears its message
        # Headless Firefox's document never has focus, so it fires no blur: there only the numbers are checked.
        if browser.call("() => document.hasFocus()"):
            until(browser, lambda: browser.call(FIELD, [wid, name])["message"] is None, f"{wid}'s message to go")
        until(browser, lambda: browser.call(IDLE, wid) and browser.call(CELLS, wid) == before, f"{wid} to show its numbers again")


def linked(browser, where: str, lang: str):
    """The page opened from a link that names every case's field (and each stepper's step 1) shows
    that state, as a new load."""
    cases, steppers = on(where, lang, CASES), on(where, lang, STEPPERS)
    query = "&".join([f"{wid}.{name}={value}" for wid, name, value, _ in cases] +
                     [f"{wid}.step=1" for wid, first in steppers if not np.allclose(first, np.eye(3))])
    open_live(browser, f"{PAGES[where][lang]}?{query}", WIDGET_COUNT[where])
    for wid, name, value, want in cases:
        assert_shows(browser, wid, want, f"{name} = {value} from the link")
        assert float(browser.call(FIELD, [wid, name])["value"]) == float(value), wid
    for wid, first in steppers:
        if not np.allclose(first, np.eye(3)):
            until(browser, lambda: list(browser.call(TEXTS, wid).values()) == columns(first), f"{wid} at step 1")


# One test per engine and language, two loads of each page: the reader's first interactions and
# bad input share a load (bad input is judged against the numbers shown just before it, whatever
# set them), and the link is a load of its own: a WebKitGTK load of a page with widgets is most of
# the test's time.
@pytest.mark.parametrize("lang", LANGS)
def test_every_widget_goes_live_answers_scipys_numbers_refuses_bad_input_and_takes_a_link(watched, lang):
    browser = watched
    for where in WIDGET_PAGES:
        open_live(browser, PAGES[where][lang], WIDGET_COUNT[where])
        first_interactions(browser, where, lang)
        bad_input(browser, where, lang)
        linked(browser, where, lang)


@pytest.mark.parametrize("lang", LANGS)
def test_a_text_page_loads_cleanly_and_starts_no_python(watched, lang):
    browser = watched
    for where in TEXT_PAGES:
        browser.goto(browser.site.url + PAGES[where][lang])
        assert browser.call("() => document.documentElement.lang") == lang
        assert browser.call("() => document.querySelectorAll('[data-widget]').length") == 0
    assert not [p for p in browser.site.requested() if "/assets/pyodide/" in p or "worker.js" in p]


def test_the_watch_catches_a_console_error_a_csp_violation_and_a_missing_file(engine):
    engine.site.problems()
    engine.goto(engine.site.url + PAGES["index"]["en"])
    engine.call("""() => { console.error('planted error');
      const s = document.createElement('script'); s.textContent = 'window.x = 1'; document.body.append(s);
      return fetch('/no-such-file').then(r => r.status); }""")
    until(engine, lambda: engine.site.httpd.csp_reports, "the CSP report")
    problems = engine.errors(engine.site.url) + engine.site.problems()
    assert any("planted error" in p for p in problems), problems
    assert any("CSP violation" in p and "inline" in p for p in problems), problems
    assert any(p.startswith("HTTP 404") and "/no-such-file" in p for p in problems), problems
