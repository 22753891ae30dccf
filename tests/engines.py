"""Firefox ESR and WebKitGTK, driven with one small interface for the cross-engine page tests.

Playwright's own Firefox and WebKit builds cannot be downloaded here, and Debian's browsers speak
only the standard protocols: Firefox ESR WebDriver BiDi (no geckodriver needed, so it is spoken
directly over its websocket), WebKitGTK classic WebDriver (Debian's WebKitWebDriver, through
Selenium, its MiniBrowser under Xvfb). Each engine offers the same calls: `goto`, `call` (a
JS function's JSON result), `keys` (real key presses into an element), `click` (the mouse) and
`errors`, beside `close`; `resize` and `screenshot` serve bench/math_screenshots.py.
"""
import base64
import json
import os
import re
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path

from websockets.sync.client import connect

FIREFOX = "/usr/bin/firefox-esr"
WEBKIT_DRIVER = "/usr/bin/WebKitWebDriver"
# MiniBrowser lives under the multiarch library folder (x86_64-linux-gnu, aarch64-linux-gnu, ...).
MINIBROWSER_GLOB = "/usr/lib/*/webkit2gtk-4.1/MiniBrowser"
WAIT_S = 120

# WebDriver's code points for the keys the tests press.
KEY = {"Tab": "\ue004", "Control": "\ue009"}
SELECT_ALL = "SelectAll"  # Control+A: a field's whole text selected, so the next key replaces it

# Seen once from Firefox, on a 39 kB page whose MathML is whole, and not when that test ran again:
# taken to be logged while Firefox lays out a page still being parsed, with an <msup> whose second
# child has not arrived. The built MathML's children are checked whole, by test_build.py's test of
# every MathML element's arity, so this one message is not counted here.
INCOMPLETE_MATHML = re.compile(r"Invalid markup: Incorrect number of children for <m\w+/> tag\.")


class EngineMissing(Exception):
    """An engine that is not installed: the message names the Debian package that brings it."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _function(source: str) -> str:
    """A JS function that takes its arguments as JSON and returns its result as JSON: both protocols
    then carry plain strings."""
    return f"async (...args) => JSON.stringify(await ({source})(...args.map(a => JSON.parse(a))))"


class Firefox:
    """Firefox ESR over WebDriver BiDi: console errors come from `log.entryAdded`, every request
    of the page and its worker from `network.beforeRequestSent`."""

    name = "firefox"

    def __init__(self):
        if not os.path.exists(FIREFOX):
            raise EngineMissing(f"{FIREFOX} not found: apt-get install firefox-esr")
        self.profile = tempfile.mkdtemp(prefix="gl-firefox-")
        # Nothing of Firefox's own (updates, telemetry, captive portal checks) leaves the machine.
        prefs = {"app.update.enabled": False, "network.captive-portal-service.enabled": False,
                 "datareporting.policy.dataSubmissionEnabled": False, "toolkit.telemetry.enabled": False,
                 "browser.safebrowsing.update.enabled": False, "network.connectivity-service.enabled": False}
        Path(self.profile, "user.js").write_text(
            "".join(f'user_pref("{k}", {json.dumps(v)});\n' for k, v in prefs.items()), encoding="utf-8")
        port = _free_port()
        # Its output goes to a file, read for the server's address: a pipe nobody drains could fill.
        self.log = Path(self.profile, "firefox.log")
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(
                [FIREFOX, "--headless", "--no-remote", "--profile", self.profile, "--remote-debugging-port", str(port)],
                stdout=log, stderr=log)
        self.ws = None
        try:
            self.ws = connect(f"{self._listening(port)}/session", max_size=None, open_timeout=WAIT_S).__enter__()
            self.next_id = 0
            self.events = []
            self.command("session.new", capabilities={})
            self.context = self.command("browsingContext.getTree")["contexts"][0]["context"]
            self.command("session.subscribe", events=["log.entryAdded", "network.beforeRequestSent"])
        except BaseException:
            self.close()
            raise

    def _listening(self, port: int) -> str:
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline and self.proc.poll() is None:
            found = re.search(r"WebDriver BiDi listening on (ws://\S+)", self.log.read_text(errors="replace"))
            if found:
                return found.group(1)
            time.sleep(0.05)
        raise RuntimeError(f"firefox-esr did not start its WebDriver BiDi server on port {port}")

    def command(self, method: str, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv(timeout=WAIT_S))
            if msg.get("type") == "event":
                self.events.append(msg)
            elif msg.get("id") == self.next_id:
                if msg.get("type") == "error":
                    raise RuntimeError(f"{method}: {msg.get('error')}: {msg.get('message')}")
                return msg["result"]

    def goto(self, url: str):
        self.command("browsingContext.navigate", context=self.context, url=url, wait="complete")

    def call(self, source: str, *args):
        result = self.command("script.callFunction", functionDeclaration=_function(source), awaitPromise=True,
                              target={"context": self.context},
                              arguments=[{"type": "string", "value": json.dumps(a)} for a in args])
        if result["type"] == "exception":
            raise RuntimeError(result["exceptionDetails"]["text"])
        return json.loads(result["result"]["value"])

    def resize(self, width: int, height: int):
        self.command("browsingContext.setViewport", context=self.context, viewport={"width": width, "height": height})

    def screenshot(self, css: str) -> bytes:
        """A PNG of the first element `css` selects, scrolled into view."""
        node = self.command("script.evaluate", expression=f"document.querySelector({json.dumps(css)})",
                            awaitPromise=False, target={"context": self.context})["result"]
        shot = self.command("browsingContext.captureScreenshot", context=self.context,
                            origin="document", clip={"type": "element", "element": {"sharedId": node["sharedId"]}})
        return base64.b64decode(shot["data"])

    def _focus(self, css: str):
        assert self.call("s => { const e = document.querySelector(s); e.scrollIntoView({block: 'center', behavior: 'instant'}); e.focus(); return document.activeElement === e; }", css), css

    def keys(self, css: str, *presses: str):
        """Focus `css`, then press each key: SELECT_ALL, a name of KEY, or text typed character by character."""
        self._focus(css)
        actions = []
        for p in presses:
            down = [KEY["Control"], "a"] if p == SELECT_ALL else [KEY[p]] if p in KEY else None
            if down:
                actions += [{"type": "keyDown", "value": c} for c in down] + [{"type": "keyUp", "value": c} for c in reversed(down)]
            else:
                actions += [a for c in p for a in ({"type": "keyDown", "value": c}, {"type": "keyUp", "value": c})]
        self.command("input.performActions", context=self.context,
                     actions=[{"type": "key", "id": "keyboard", "actions": actions}])
        self.command("input.releaseActions", context=self.context)

    def click(self, css: str):
        """A mouse click at the middle of `css` (scrolled into view first)."""
        node = self.command("script.callFunction", awaitPromise=False, target={"context": self.context},
                            functionDeclaration="s => { const e = document.querySelector(s); e.scrollIntoView({block: 'center', behavior: 'instant'}); return e; }",
                            resultOwnership="root", arguments=[{"type": "string", "value": css}])["result"]
        origin = {"type": "element", "element": {"sharedId": node["sharedId"]}}
        self.command("input.performActions", context=self.context, actions=[{
            "type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"},
            "actions": [{"type": "pointerMove", "x": 0, "y": 0, "origin": origin},
                        {"type": "pointerDown", "button": 0}, {"type": "pointerUp", "button": 0}]}])
        self.command("input.releaseActions", context=self.context)

    def errors(self, origin: str) -> list:
        self.call("() => 0")  # every event sent so far has arrived
        found = []
        for e in self.events:
            p = e["params"]
            if e["method"] == "log.entryAdded" and p.get("level") == "error":
                if not INCOMPLETE_MATHML.fullmatch(p.get("text") or ""):
                    found.append(f"console error: {p.get('text')}")
            elif e["method"] == "network.beforeRequestSent":
                url = p["request"]["url"]
                if not (url.startswith(origin + "/") or url.startswith(("data:", "blob:"))):
                    found.append(f"off-origin request: {url}")
        self.events.clear()
        return found

    def close(self):
        try:
            if self.ws:
                self.ws.close()
        finally:
            self.proc.kill()
            self.proc.wait()
            shutil.rmtree(self.profile, ignore_errors=True)


class WebKit:
    """WebKitGTK's MiniBrowser through WebKitWebDriver. Classic WebDriver has no console log:
    the watched server's probe script (tests/watched_site.py) records errors in the page."""

    name = "webkit"

    def __init__(self):
        from selenium import webdriver
        from selenium.webdriver.webkitgtk.options import Options
        from selenium.webdriver.webkitgtk.service import Service

        browsers = sorted(Path("/").glob(MINIBROWSER_GLOB.lstrip("/")))
        if not os.path.exists(WEBKIT_DRIVER) or not browsers:
            raise EngineMissing(f"{WEBKIT_DRIVER} or MiniBrowser not found: apt-get install webkit2gtk-driver")
        self.xvfb, display = self._display()
        self.driver = None
        options = Options()
        options.binary_location = str(browsers[0])
        options.add_argument("--automation")
        try:
            self.driver = webdriver.WebKitGTK(options=options, service=Service(
                executable_path=WEBKIT_DRIVER, env={**os.environ, "DISPLAY": display}))
            self.driver.set_script_timeout(WAIT_S)
            self.driver.set_page_load_timeout(WAIT_S)
        except BaseException:
            self.close()
            raise

    @staticmethod
    def _display():
        """The display MiniBrowser opens its window on: the session's own, or an Xvfb of its own."""
        if os.environ.get("DISPLAY"):
            return None, os.environ["DISPLAY"]
        if not shutil.which("Xvfb"):
            raise EngineMissing("MiniBrowser needs a display and Xvfb is not installed: apt-get install xvfb")
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        return xvfb, f":{xvfb.stdout.readline().strip()}"

    def goto(self, url: str):
        self.driver.get(url)

    def resize(self, width: int, height: int):
        self.driver.set_window_size(width, height)

    def screenshot(self, css: str) -> bytes:
        from selenium.webdriver.common.by import By
        return self.driver.find_element(By.CSS_SELECTOR, css).screenshot_as_png

    def call(self, source: str, *args):
        script = f"const done = arguments[arguments.length - 1]; ({_function(source)})(...[...arguments].slice(0, -1)).then(done, e => done(JSON.stringify({{'__error': String(e)}})));"
        out = json.loads(self.driver.execute_async_script(script, *[json.dumps(a) for a in args]))
        if isinstance(out, dict) and "__error" in out:
            raise RuntimeError(out["__error"])
        return out

    def keys(self, css: str, *presses: str):
        assert self.call("s => { const e = document.querySelector(s); e.scrollIntoView({block: 'center', behavior: 'instant'}); e.focus(); return document.activeElement === e; }", css), css
        from selenium.webdriver.common.action_chains import ActionChains
        chain = ActionChains(self.driver)
        for p in presses:
            if p == SELECT_ALL:
                chain.key_down(KEY["Control"]).send_keys("a").key_up(KEY["Control"])
            else:
                chain.send_keys(KEY.get(p, p))
        chain.perform()

    def click(self, css: str):
        """A mouse click at the middle of `css` (scrolled into view first)."""
        from selenium.webdriver.common.by import By
        self.call("s => { document.querySelector(s).scrollIntoView({block: 'center', behavior: 'instant'}); return true; }", css)
        self.driver.find_element(By.CSS_SELECTOR, css).click()

    def errors(self, origin: str) -> list:
        found = [f"console error: {p}" for p in self.call("() => window.__probe ? window.__probe.splice(0) : ['the probe did not run']")]
        resources = self.call("() => performance.getEntriesByType('resource').map(e => e.name)")
        return found + [f"off-origin request: {u}" for u in resources if not u.startswith(origin + "/")]

    def close(self):
        try:
            if self.driver:
                self.driver.quit()
        finally:
            if self.xvfb:
                self.xvfb.kill()
                self.xvfb.wait()
                self.xvfb.stdout.close()


ENGINES = {"firefox": Firefox, "webkit": WebKit}


def launch(name: str):
    """The engine, or a failure that names the Debian package to install (never a silent skip)."""
    try:
        return ENGINES[name]()
    except EngineMissing as missing:
        raise AssertionError(f"{name} is needed by the cross-engine page tests: {missing}") from None
