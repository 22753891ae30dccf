"""HTML of each widget, filled with its prerendered first state.

This module holds the shared pieces; each widget's own markup is a module of this package
with NAME, STRINGS ({lang: {key: text}}) and markup(params, data, spec, t, uid).
"""
import importlib
import json
import pkgutil
from html import escape

from ..strings import RUNTIME_KEYS, STRINGS

AXIS_CLASS = {"x": "gl-x", "y": "gl-y", "z": "gl-z"}


def attrs(d: dict) -> str:
    return "".join(f' {k}="{escape(str(v))}"' for k, v in d.items())


def text(key: str, value: str, tag: str = "span") -> str:
    """An element whose text the runtime replaces from the widget's `text` data."""
    return f'<{tag} data-text="{key}">{escape(value)}</{tag}>'


def matrix(name: str, cells: list, caption: str, t: dict) -> str:
    """A 3×3 matrix as a table of 9 `data-cell` elements, row-major."""
    rows = "".join(
        "<tr>" + "".join(f'<td data-cell="{3 * r + c}">{escape(cells[3 * r + c])}</td>'
                         for c in range(3)) + "</tr>"
        for r in range(3))
    label = escape(t["matrix-label"].format(name=name))
    return (f'<figure class="gl-matrix-box"><figcaption>{caption}</figcaption>'
            f'<table class="gl-matrix" data-matrix="{name}" aria-label="{label}">'
            f'<tbody>{rows}</tbody></table></figure>')


def factor(prefix: str, data: dict) -> str:
    """R<sub>axis</sub>(angle), with both parts live."""
    return (f'<span class="gl-factor">R<sub>{text(prefix + "-axis", data[prefix + "-axis"])}</sub>'
            f'({text(prefix + "-angle", data[prefix + "-angle"])})</span>')


def select(name: str, options: list, current: str, label: str, uid: str) -> str:
    opts = "".join(
        (f'<optgroup label="{escape(group)}">' if group else "")
        + "".join(f'<option value="{v}"{" selected" if v == current else ""}>{escape(shown)}</option>'
                  for v, shown in items)
        + ("</optgroup>" if group else "")
        for group, items in options)
    return (f'<label class="gl-choice" for="{uid}-{name}">{escape(label)}</label>'
            f'<select id="{uid}-{name}" name="{name}">{opts}</select>')


def angle_control(name: str, n: int, value: float, spec, axis_html: str, t: dict, uid: str) -> str:
    """A range slider and a number field for one angle, sharing `name`."""
    label = escape(t["angle-label"]).replace("{n}", str(n)).replace("{axis}", axis_html)
    shown = f"{value:g}"
    common = {"name": name, "min": f"{spec.lo:g}", "max": f"{spec.hi:g}", "value": shown}
    valuetext = t["degrees-valuetext"].format(value=shown)
    return (f'<div class="gl-angle"><label id="{uid}-{name}-label" for="{uid}-{name}">{label}</label>'
            f'<input type="range" id="{uid}-{name}"{attrs(common)} step="1"'
            f' aria-valuetext="{escape(valuetext)}">'
            f'<input type="number"{attrs(common)} step="any" inputmode="decimal"'
            f' aria-labelledby="{uid}-{name}-label">'
            f'<span class="gl-unit" aria-hidden="true">°</span></div>')


def axes_desc(values: dict, t: dict, prefix: str = "") -> str:
    """The sentence saying where the body axes point, its three directions live
    (widgets.scene.body_axes, keyed with `prefix`)."""
    sentence = escape(t["axes-desc"])
    for axis in "xyz":
        key = f"{prefix}dir-{axis}"
        sentence = sentence.replace(f"{{{axis}}}", text(key, values[key]))
    return sentence


def figure_svg(svg: dict, values: dict, t: dict, uid: str, title: str, prefix: str = "", more: str = "") -> str:
    """The 3D view of widgets.scene.figure: faces first (painter's slots), then world and
    body axes with their labels; `prefix` as given to figure(), `values` the widget's text
    data, `more` any further live description."""
    parts = []
    for slot in range(6):
        key = f"{prefix}face-{slot}"
        parts.append(f'<polygon data-svg="{key}"{attrs(svg[key])}/>')
    for kind in ("world", "body"):
        for axis in "xyz":
            key = f"{prefix}{kind}-{axis}"
            parts.append(f'<line data-svg="{key}" class="gl-{kind} {AXIS_CLASS[axis]}"{attrs(svg[key])}/>')
            parts.append(f'<text data-svg="{key}-label" class="gl-{kind}-label {AXIS_CLASS[axis]}"'
                         f'{attrs(svg[key + "-label"])}>{axis}</text>')
    desc = axes_desc(values, t, prefix) + (" " + more if more else "")
    return svg_root("".join(parts), uid + prefix, title, desc)


def svg_root(inner: str, uid: str, title: str, desc: str, orbit: bool = True) -> str:
    """An SVG figure with a <title> and a live <desc> (HTML: its spans are updated like any
    other; the parser reads a desc's content as HTML); draggable to orbit the widget's camera
    when `orbit`."""
    role = ' data-role="orbit" tabindex="0"' if orbit else ""
    return (f'<svg class="gl-figure{" gl-orbit" if orbit else ""}"{role} viewBox="0 0 320 320" role="img"'
            f' aria-labelledby="{uid}-fig-title" aria-describedby="{uid}-fig-desc">'
            f'<title id="{uid}-fig-title">{escape(title)}</title><desc id="{uid}-fig-desc">{desc}</desc>'
            f'{inner}</svg>')


def say(key: str, message_key: str, t: dict, tag: str = "span") -> str:
    """An element whose text is one of the widget's translated messages, chosen by Python."""
    return f'<{tag} data-say="{key}">{escape(t[message_key])}</{tag}>'


def runtime_messages(t: dict, keys=()) -> str:
    return json.dumps({k: t[k] for k in (*RUNTIME_KEYS, *keys)}, ensure_ascii=False)


def root(name: str, t: dict, inner: str, extra: dict = None, say_keys=()) -> str:
    """The widget's root: its DOM contract, runtime messages (plus `say_keys`, the messages
    Python may choose for data-say elements), status line and retry button."""
    return (
        f'<div class="gl-widget" data-widget="{name}" data-state="static"'
        f' data-messages="{escape(runtime_messages(t, say_keys))}"{attrs(extra or {})}>'
        f'<p class="gl-status"><span data-role="status" role="status">{escape(t["status-static"])}</span>'
        f' <button type="button" class="md-button" data-role="retry" hidden>{escape(t["retry"])}</button></p>'
        f'{inner}</div>'
    )


# Where a widget explains refused input; the runtime fills it.
MESSAGE = '<p class="gl-message" data-role="message" aria-live="polite" hidden></p>'


def orbit_view(svg: dict, values: dict, t: dict, uid: str, title: str) -> str:
    """A draggable 3D figure with its hint and reset button."""
    return (f'<div class="gl-view">{figure_svg(svg, values, t, uid, title)}'
            f'<p class="gl-hint">{escape(t["figure-hint"])}'
            f' <button type="button" class="md-button gl-reset" data-role="reset-camera">'
            f'{escape(t["reset-camera"])}</button></p></div>')


def _load() -> dict:
    found = {}
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        found[module.NAME] = module
    return found


MODULES = _load()


def render(name: str, params: dict, data: dict, spec: dict, lang: str, uid: str) -> str:
    module = MODULES[name]
    t = {**STRINGS[lang], **module.STRINGS[lang]}
    return module.markup(params, data, spec, t, uid)


