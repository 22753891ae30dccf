"""HTML of each widget, filled with its prerendered first state.

Each widget is a module of this package, with NAME, STRINGS ({lang: {key: text}}), optionally
SAY_KEYS and context(params, data, spec, t) -> dict (what its template needs beyond the shared
context that render() builds), and a Jinja template, templates/<NAME>.html, built from the
macros in templates/partials/.
"""
import importlib
import json
import pkgutil
from pathlib import Path

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup, escape

from widgets import highlight
from widgets.rotations import FRAMES, PROPER_EULER, TAIT_BRYAN

from ..strings import ENGINE_KEYS, RUNTIME_KEYS, STRINGS

TEMPLATES = Path(__file__).parent / "templates"


def fill(template: str, **parts) -> Markup:
    """Escaped `template` with each {key} replaced by its part (HTML if Markup, else escaped)."""
    out = escape(template)
    for key, part in parts.items():
        out = out.replace("{" + key + "}", escape(part))
    return out


def sequence_choices(t: dict) -> dict:
    """The `order` and `frame` choices of a widget that takes any of the 24 conventions, grouped
    and named in the page's language."""
    orders = [(t["sequence-tait-bryan"], [(s, "–".join(s)) for s in TAIT_BRYAN]),
              (t["sequence-proper"], [(s, "–".join(s)) for s in PROPER_EULER])]
    return {"orders": orders, "frames": [("", [(f, t[f]) for f in FRAMES])]}


def runtime_messages(t: dict, keys=()) -> str:
    return json.dumps({k: t[k] for k in (*RUNTIME_KEYS, *keys)}, ensure_ascii=False)


def engine_messages(t: dict) -> str:
    return json.dumps({k: t[k] for k in ENGINE_KEYS}, ensure_ascii=False)


# Autoescape on: every string Python hands over is text unless it is Markup from a macro.
ENV = Environment(loader=FileSystemLoader(TEMPLATES), autoescape=True, trim_blocks=True,
                  lstrip_blocks=True, undefined=StrictUndefined)
ENV.filters["fill"] = fill
ENV.filters["g"] = lambda number: f"{number:g}"
ENV.globals["runtime_messages"] = runtime_messages
ENV.globals["engine_messages"] = engine_messages


def _load() -> dict:
    found = {}
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        found[module.NAME] = module
    return found


MODULES = _load()


def render(name: str, params: dict, data: dict, spec: dict, lang: str, uid: str, template: str = "{}.html") -> str:
    """The widget's HTML; with `template` "picture-{}.html", its still picture (see picture())."""
    module = MODULES[name]
    t = {**STRINGS[lang], **module.STRINGS[lang]}
    shared = {"name": name, "t": t, "uid": uid, "lang": lang, "params": params, "data": data, "spec": spec,
              "say_keys": getattr(module, "SAY_KEYS", ()), "cut": highlight.of(data)}
    if "az" in params:
        shared["camera"] = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}"}
    derived = getattr(module, "context", None)
    context = {**shared, **(derived(params, data, spec, t) if derived else {})}
    return ENV.get_template(template.format(name)).render(context)


def has_picture(name: str) -> bool:
    """Whether the widget has a still picture: one of its figures, drawn at build time, that no
    script updates, for a page that has no widget (the home page)."""
    return (TEMPLATES / f"picture-{name}.html").exists()


def engine_status(lang: str) -> str:
    """The page's one status of its Python engine, shared by all its widgets."""
    return ENV.get_template("partials/engine.html").render(t=STRINGS[lang])
