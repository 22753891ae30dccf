"""Replace `<!-- md:widget NAME key=value ... -->` with the widget, prerendered in CPython,
and load the widget runtime on the pages that have one; `<!-- md:picture NAME key=value ... -->`
with a still picture of one of its figures, drawn in CPython, which loads nothing.

An unknown widget, parameter or value fails the build, naming the page. Each widget gets an
`id` that a link may name (`?<id>.<param>=<value>`, `#<id>`): `id=...` in the shortcode, else
its name and its rank among the widgets of that name on the page (`frame-explorer-2`), so it is
the same in every language and does not move when another kind of widget is added.
"""
import re

from mkdocs.exceptions import PluginError
from mkdocs.utils import get_relative_url

from hooks import markup
from widgets import api
from widgets.params import ParamError, validate

SHORTCODE = re.compile(r"<!-- md:widget ([a-z-]+)((?: [a-z0-9]+=[^\s]+)*) -->")
PICTURE = re.compile(r"<!-- md:picture ([a-z-]+)((?: [a-z0-9]+=[^\s]+)*) -->")
RUNTIME = "assets/widgets/runtime.js"
WORKER = "assets/widgets/worker.js"
STATE = "assets/widgets/state.js"
# No dot: a link's key is `<id>.<param>`.
WIDGET_ID = re.compile(r"[a-z][a-z0-9-]*")
CHARSET = '<meta charset="utf-8">'
# Where the Worker cannot be made (file://, say), the runtime tries again and reports why. Under
# Save-Data no worker starts here: the runtime starts one when the reader touches a widget.
# It also marks <html> at once (gl-script; gl-starting unless the reader saves data), so that the
# page's status, until the async runtime speaks, says what a reader with JavaScript is getting
# (partials/engine.html, widgets.css) and never asks them to enable it.
EARLY_WORKER = ('const html=document.documentElement;html.classList.add("gl-script");'
                'try{if(navigator.connection&&navigator.connection.saveData)throw 0;html.classList.add("gl-starting");'
                'const worker=new Worker("WORKER_URL"),said=[];'
                'worker.onmessage=worker.onerror=(e)=>{e.preventDefault();said.push(e)};'
                'window.gimbalWorker={worker,said}}catch{}')


def page_language(page, config) -> str:
    # mkdocs-static-i18n tags each file with its locale; the theme language is the fallback.
    return getattr(page.file, "locale", None) or config.theme["language"]


def widget_id(name: str, given: dict, counts: dict, taken: set, where: str) -> str:
    """The widget's id (`id=` removed from `given`); a malformed or repeated one fails the build."""
    counts[name] = counts.get(name, 0) + 1
    uid = given.pop("id", f"{name}-{counts[name]}")
    if not WIDGET_ID.fullmatch(uid):
        raise PluginError(f"{where}: widget {name!r}: id {uid!r} must be lower-case letters, digits and '-'")
    if uid in taken:
        raise PluginError(f"{where}: widget {name!r}: id {uid!r} is already used on this page")
    taken.add(uid)
    return uid


def validated(name: str, given: dict, where: str, kind: str) -> dict:
    """A shortcode's parameters, validated as the widget's; a bad one fails the build, naming the page."""
    try:
        return validate(api.WIDGETS[name].PARAMS, given)
    except ParamError as err:
        raise PluginError(f"{where}: {kind} {name!r}: {err.code} {err.param}={err.value!r}") from err


def render(match, lang: str, counts: dict, taken: set, where: str) -> str:
    name, raw = match.group(1), match.group(2)
    if name not in api.WIDGETS:
        raise PluginError(f"{where}: unknown widget {name!r} in {match.group(0)!r}")
    given = dict(pair.split("=", 1) for pair in raw.split())
    uid = widget_id(name, given, counts, taken, where)
    params = validated(name, given, where, "widget")
    data = api.WIDGETS[name].render(**params)
    return markup.render(name, params, data, api.WIDGETS[name].PARAMS, lang, uid)


def picture(match, lang: str, taken: set, where: str) -> str:
    name, raw = match.group(1), match.group(2)
    if name not in api.WIDGETS or not markup.has_picture(name):
        raise PluginError(f"{where}: no picture of {name!r} in {match.group(0)!r}")
    uid = f"{name}-picture"
    if uid in taken:
        raise PluginError(f"{where}: a second picture of {name!r}: a page has one of each")
    taken.add(uid)
    params = validated(name, dict(pair.split("=", 1) for pair in raw.split()), where, "picture")
    data = api.WIDGETS[name].render(**params)
    return markup.render(name, params, data, api.WIDGETS[name].PARAMS, lang, uid, "picture-{}.html")


def on_page_content(html, page, config, files):
    lang = page_language(page, config)
    counts = {}
    # The page's own ids (headings) are taken too: a link's #<id> must find the widget.
    taken = set(re.findall(r'\bid="([^"]+)"', html))

    def widget(match):
        # The page's one engine status comes with its first widget, in reading order.
        status = "" if counts else markup.engine_status(lang)
        return status + render(match, lang, counts, taken, page.file.src_uri)

    html = PICTURE.sub(lambda match: picture(match, lang, taken, page.file.src_uri), html)
    return SHORTCODE.sub(widget, html)


def on_page_markdown(markdown, page, config, files):
    # A shortcode the pattern does not match would vanish as a comment: fail instead.
    for line in markdown.splitlines():
        if "md:widget" in line and line.strip().startswith("<!--") and not SHORTCODE.search(line):
            raise PluginError(f"{page.file.src_uri}: malformed widget shortcode {line.strip()!r}")
        if "md:picture" in line and line.strip().startswith("<!--") and not PICTURE.search(line):
            raise PluginError(f"{page.file.src_uri}: malformed picture shortcode {line.strip()!r}")
    return markdown


def on_post_page(output, page, config):
    # Early in <head>: Python's worker starts before the article is parsed, and keeps what it
    # says (a failed boot) until the async runtime takes it over. A text-only page gets neither.
    if "data-widget=" not in output:
        return output
    worker = get_relative_url(WORKER, page.url)
    # state.js is deferred; the async runtime waits for it before it attaches the widgets.
    tags = (f'<script>{EARLY_WORKER.replace("WORKER_URL", worker)}</script>'
            f'<script src="{get_relative_url(STATE, page.url)}" defer></script>'
            f'<script src="{get_relative_url(RUNTIME, page.url)}" async></script>')
    return output.replace(CHARSET, CHARSET + tags, 1)
