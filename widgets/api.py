"""The one entry point the worker and the build hook call: a widget name and its parameters."""
import importlib
import os
import pkgutil

from . import highlight
from .params import ParamError, validate


def _discover() -> dict:
    """Every module of this package that declares a widget: NAME, PARAMS and render()."""
    found = {}
    for info in sorted(pkgutil.iter_modules([os.path.dirname(__file__)]), key=lambda i: i.name):
        module = importlib.import_module(f"{__package__}.{info.name}")
        if hasattr(module, "NAME"):
            found[module.NAME] = module
    return found


WIDGETS = _discover()


def call(name: str, params: dict) -> dict:
    """The widget's data for `params`, or {"error": ...}; nothing outside WIDGETS is ever run."""
    if name not in WIDGETS:
        return {"error": {"code": "unknown-widget", "param": "", "value": str(name)}}
    # render() may refuse a combination that each parameter alone allows (a zero quaternion).
    try:
        data = WIDGETS[name].render(**validate(WIDGETS[name].PARAMS, dict(params)))
    except ParamError as err:
        return {"error": {"code": err.code, "param": err.param, "value": str(err.value)}}
    pieces = highlight.of(data)  # its programs, cut for colouring
    return {**data, "pieces": pieces} if pieces else data
