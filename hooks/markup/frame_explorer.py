"""Markup of `frame-explorer`: order and frame, three angles, R1 R2 R3 and E, a 3D view."""
from widgets.rotations import FRAMES, PROPER_EULER, TAIT_BRYAN

from . import MESSAGE, angle_control, factor, matrix, orbit_view, root, select, text

NAME = "frame-explorer"
STRINGS = {"zh": {}, "en": {}}


def order_select(current: str, t: dict, uid: str) -> str:
    orders = [(t["sequence-tait-bryan"], [(s, "–".join(s)) for s in TAIT_BRYAN]),
              (t["sequence-proper"], [(s, "–".join(s)) for s in PROPER_EULER])]
    return select("order", orders, current, t["order"], uid)


def frame_select(current: str, t: dict, uid: str) -> str:
    return select("frame", [("", [(f, t[f]) for f in FRAMES])], current, t["frame"], uid)


def markup(params: dict, data: dict, spec: dict, t: dict, uid: str) -> str:
    d = data["text"]
    controls = [order_select(params["order"], t, uid), frame_select(params["frame"], t, uid)]
    for n in (1, 2, 3):
        name = f"a{n}"
        axis_html = f'<em>{text(name + "-axis", d[name + "-axis"])}</em>'
        controls.append(angle_control(name, n, params[name], spec[name], axis_html, t, uid))
    mats = [matrix(f"R{n}", data["matrices"][f"R{n}"],
                   f"R<sub>{n}</sub> = {factor(f'R{n}', d)}", t) for n in (1, 2, 3)]
    product = " ".join(factor(f"E-f{n}", d) for n in (1, 2, 3))
    mats.append(matrix("E", data["matrices"]["E"], f"E = {product}", t))
    camera = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}"}
    inner = (f'<div class="gl-body"><div class="gl-controls">{"".join(controls)}{MESSAGE}</div>'
             f'{orbit_view(data["svg"], d, t, uid, t["figure-title"])}</div>'
             f'<div class="gl-matrices">{"".join(mats)}</div>')
    return root(NAME, t, inner, camera)
