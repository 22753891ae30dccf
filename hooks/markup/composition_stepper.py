"""Markup of `composition-stepper`: two angles, a step control, extrinsic and intrinsic side by
side (figure, the axis in use, the matrix), then the identity intrinsic x-y′ = extrinsic y-x."""
import json
from html import escape

from . import MESSAGE, angle_control, attrs, figure_svg, matrix, root, say, text

NAME = "composition-stepper"
SAY_KEYS = ("step-0", "step-1", "step-2", "axis-none", "axis-x", "axis-world-y", "axis-body-y")

STRINGS = {
    "zh": {
        "step": "步骤",
        "step-prev": "上一步",
        "step-next": "下一步",
        "step-0": "第 0 步（共 2 步）：起始姿态，还没有做任何旋转。",
        "step-1": "第 1 步（共 2 步）：第一次旋转，绕 x 轴转 a1。",
        "step-2": "第 2 步（共 2 步）：第二次旋转，转 a2。绕的是哪一根 y？",
        "axis-none": "尚未旋转：物体坐标轴与世界坐标轴重合。",
        "axis-x": "绕 x 轴转动（高亮）：此时物体的 x 轴仍与世界的 x 轴重合，两种方式没有区别。",
        "axis-world-y": "绕世界的 y 轴转动（高亮）：第一次旋转没有移动这根轴。",
        "axis-body-y": "绕物体自己的 y′ 轴转动（高亮）：这是第一次旋转把 y 轴带到的位置。",
        "extrinsic-title": "外旋：绕固定的世界轴",
        "intrinsic-title": "内旋：绕物体自身的轴",
        "extrinsic-figure": "外旋的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的当前转轴",
        "intrinsic-figure": "内旋的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的当前转轴",
        "figures-hint": "拖动任一图形可同时转动两幅图的视角",
        "step-diff": "这一步两个矩阵之差的最大绝对值：",
        "identity-title": "同一个乘积的两种读法",
        "identity-intro": "下面按整角 a1、a2 计算。左边真的绕移动后的轴 y′ 转动（用罗德里格斯公式），右边按外旋规则先绕世界 y 轴、再绕世界 x 轴转动。",
        "int-xy": "内旋 x-y′",
        "ext-yx": "外旋 y-x，角度倒序",
        "maxdiff": "两者之差的最大绝对值（只剩舍入误差）：",
        "maxdiff-same": "对照：内旋 x-y′ 与同样顺序的外旋 x-y 之差的最大绝对值：",
    },
    "en": {
        "step": "Step",
        "step-prev": "Previous step",
        "step-next": "Next step",
        "step-0": "Step 0 of 2: the starting pose, before any rotation.",
        "step-1": "Step 1 of 2: the first rotation, about x by a1.",
        "step-2": "Step 2 of 2: the second rotation, by a2. But about which y?",
        "axis-none": "No rotation yet: the body axes coincide with the world axes.",
        "axis-x": "Turning about x (highlighted): the body's x axis still lies on the world's, so both ways agree.",
        "axis-world-y": "Turning about the world y axis (highlighted), which the first rotation did not move.",
        "axis-body-y": "Turning about the body's own y′ axis (highlighted): where the first rotation carried y.",
        "extrinsic-title": "Extrinsic: about the fixed world axes",
        "intrinsic-title": "Intrinsic: about the body's own axes",
        "extrinsic-figure": "Extrinsic: the body axes (x red, y green, z blue), the grey world axes and the highlighted axis in use",
        "intrinsic-figure": "Intrinsic: the body axes (x red, y green, z blue), the grey world axes and the highlighted axis in use",
        "figures-hint": "Drag either figure to orbit both cameras",
        "step-diff": "Largest |difference| between the two matrices at this step:",
        "identity-title": "One product, read two ways",
        "identity-intro": "At the full angles a1 and a2. On the left the second turn really is about the moved axis y′ (by Rodrigues' formula); on the right it follows the extrinsic rule: about world y first, then about world x.",
        "int-xy": "Intrinsic x-y′",
        "ext-yx": "Extrinsic y-x, angles reversed",
        "maxdiff": "Largest |difference| (rounding error only):",
        "maxdiff-same": "For contrast, intrinsic x-y′ against extrinsic x-y in the same order, largest |difference|:",
    },
}


def factor(axis_html: str, angle_key: str, d: dict) -> str:
    return f'R<sub>{axis_html}</sub>({text(angle_key, d[angle_key])})'


def caption(frame: str, d: dict, attrs_data: dict) -> str:
    """E at the current step, one formula per step; the runtime shows the current one."""
    rx, ry = factor("x", "r1", d), factor("y", "r2", d)
    last = f"{ry} {rx}" if frame == "ext" else f'{factor("y′", "r2", d)} {rx} = {rx} {ry}'
    forms = ("I", rx, last)
    parts = "".join(f'<span data-attrs="form-{k}"{attrs(attrs_data[f"form-{k}"])}>{form}</span>'
                    for k, form in enumerate(forms))
    return f'E<sub>{frame}</sub> = {parts}'


def axis_overlay(frame: str, svg: dict, d: dict) -> str:
    """The highlighted axis the current step turns about, with its name."""
    line = f'<line data-svg="{frame}-axis" class="gl-turn-axis"{attrs(svg[f"{frame}-axis"])}/>'
    label = (f'<text data-svg="{frame}-axis-label" data-text="{frame}-axis-name" class="gl-turn-axis-label"'
             f'{attrs(svg[f"{frame}-axis-label"])}>{escape(d[f"{frame}-axis-name"])}</text>')
    return line + label


def side(frame: str, data: dict, t: dict, uid: str) -> str:
    d, svg = data["text"], data["svg"]
    title = t["extrinsic-title" if frame == "ext" else "intrinsic-title"]
    fig = figure_svg(svg, d, t, uid, t["extrinsic-figure" if frame == "ext" else "intrinsic-figure"], f"{frame}-")
    fig = fig.replace("</svg>", axis_overlay(frame, svg, d) + "</svg>")  # drawn over the box
    name = "Eext" if frame == "ext" else "Eint"
    return (f'<div class="gl-side"><p class="gl-side-title">{escape(title)}</p>'
            f'<p class="gl-side-axis">{say(f"{frame}-axis", data["say"][f"{frame}-axis"], t)}</p>'
            f'<div class="gl-view">{fig}</div>'
            f'{matrix(name, data["matrices"][name], caption(frame, d, data["attrs"]), t)}</div>')


def stepper(params: dict, data: dict, spec, t: dict, uid: str) -> str:
    step = f'{params["step"]:g}'
    prev = json.dumps({"step": -1})
    nxt = json.dumps({"step": 1})
    return (f'<div class="gl-cs-step"><label for="{uid}-step">{escape(t["step"])}</label>'
            f'<div class="gl-cs-step-row">'
            f"<button type=\"button\" class=\"md-button\" data-nudge='{prev}'>{escape(t['step-prev'])}</button>"
            f'<input type="range" id="{uid}-step" name="step" min="{spec.lo:g}" max="{spec.hi:g}" step="1" value="{step}">'
            f"<button type=\"button\" class=\"md-button\" data-nudge='{nxt}'>{escape(t['step-next'])}</button></div>"
            f'<p class="gl-cs-step-say" aria-live="polite">{say("step-label", data["say"]["step-label"], t)}</p></div>')


def markup(params: dict, data: dict, spec: dict, t: dict, uid: str) -> str:
    d, m = data["text"], data["matrices"]
    controls = [angle_control("a1", 1, params["a1"], spec["a1"], "<em>x</em>", t, uid),
                angle_control("a2", 2, params["a2"], spec["a2"], "<em>y</em> / <em>y′</em>", t, uid),
                stepper(params, data, spec["step"], t, uid)]
    identity = (
        f'<div class="gl-identity"><p class="gl-side-title">{escape(t["identity-title"])}</p>'
        f'<p>{escape(t["identity-intro"])}</p><div class="gl-matrices">'
        + matrix("Eint-xy", m["Eint-xy"],
                 f'{escape(t["int-xy"])}: R<sub>y′</sub>({text("a2", d["a2"])}) R<sub>x</sub>({text("a1", d["a1"])})', t)
        + matrix("Eext-yx", m["Eext-yx"],
                 f'{escape(t["ext-yx"])}: R<sub>x</sub>({text("a1", d["a1"])}) R<sub>y</sub>({text("a2", d["a2"])})', t)
        + f'</div><p>{escape(t["maxdiff"])} {text("maxdiff", d["maxdiff"], "strong")}</p>'
        f'<p>{escape(t["maxdiff-same"])} {text("maxdiff-same", d["maxdiff-same"], "strong")}</p></div>')
    camera = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}",
              "data-animate": "t", "data-animate-on": "step"}
    inner = (f'<div class="gl-controls">{"".join(controls)}{MESSAGE}</div>'
             f'<div class="gl-pair">{side("ext", data, t, uid)}{side("int", data, t, uid)}</div>'
             f'<p class="gl-hint">{escape(t["figures-hint"])}'
             f' <button type="button" class="md-button gl-reset" data-role="reset-camera">'
             f'{escape(t["reset-camera"])}</button></p>'
             f'<p>{escape(t["step-diff"])} {text("maxdiff-step", d["maxdiff-step"], "strong")}</p>'
             f'{identity}')
    return root(NAME, t, inner, camera, say_keys=SAY_KEYS)
