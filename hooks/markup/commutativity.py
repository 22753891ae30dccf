"""Markup of `commutativity`: θ about x and φ about z, both products, their difference, the
largest entry of it, a verdict, and the box posed by each product."""
from html import escape

from . import MESSAGE, angle_control, figure_svg, matrix, root, say, text

NAME = "commutativity"
SAY_KEYS = ("commute", "differ")

STRINGS = {
    "zh": {
        "angle-label": "{n}：绕 {axis} 轴转过的角",
        "diff": "两者之差",
        "maxdiff": "差矩阵中绝对值最大的元素：",
        "commute": "两个乘积完全相同：在这组角度下，两次旋转可以交换顺序。",
        "differ": "两个乘积不同：交换两次旋转的顺序，得到的是另一个姿态。",
        "xz-figure": "按 Rx(θ)Rz(φ) 摆放的物体：物体坐标轴（红 x、绿 y、蓝 z）与灰色的世界坐标轴",
        "zx-figure": "按 Rz(φ)Rx(θ) 摆放的物体：物体坐标轴（红 x、绿 y、蓝 z）与灰色的世界坐标轴",
        "figures-hint": "拖动任一图形可同时转动两幅图的视角",
    },
    "en": {
        "angle-label": "{n}: angle about {axis}",
        "diff": "Their difference",
        "maxdiff": "Largest absolute entry of the difference:",
        "commute": "The two products are identical: at these angles the two rotations commute.",
        "differ": "The two products differ: swapping the two rotations gives another pose.",
        "xz-figure": "The box posed by Rx(θ)Rz(φ): body axes (x red, y green, z blue) and the grey world axes",
        "zx-figure": "The box posed by Rz(φ)Rx(θ): body axes (x red, y green, z blue) and the grey world axes",
        "figures-hint": "Drag either figure to orbit both cameras",
    },
}


def markup(params: dict, data: dict, spec: dict, t: dict, uid: str) -> str:
    d, m, svg = data["text"], data["matrices"], data["svg"]
    rx = f'R<sub>x</sub>({text("theta", d["theta"])})'
    rz = f'R<sub>z</sub>({text("phi", d["phi"])})'
    controls = (angle_control("theta", "θ", params["theta"], spec["theta"], "<em>x</em>", t, uid)
                + angle_control("phi", "φ", params["phi"], spec["phi"], "<em>z</em>", t, uid))
    views = "".join(
        f'<div class="gl-view">{figure_svg(svg, d, t, uid, t[f"{key}-figure"], f"{key}-")}'
        f'<p class="gl-hint">{product}</p></div>'
        for key, product in (("xz", rx + " " + rz), ("zx", rz + " " + rx)))
    mats = (matrix("RxRz", m["RxRz"], f"{rx} {rz}", t) + matrix("RzRx", m["RzRx"], f"{rz} {rx}", t)
            + matrix("diff", m["diff"], f'{escape(t["diff"])}: {rx} {rz} − {rz} {rx}', t))
    camera = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}"}
    inner = (f'<div class="gl-controls">{controls}{MESSAGE}</div>'
             f'<div class="gl-pair">{views}</div>'
             f'<p class="gl-hint">{escape(t["figures-hint"])}'
             f' <button type="button" class="md-button gl-reset" data-role="reset-camera">'
             f'{escape(t["reset-camera"])}</button></p>'
             f'<div class="gl-matrices">{mats}</div>'
             f'<p>{escape(t["maxdiff"])} {text("maxdiff", d["maxdiff"], "strong")}</p>'
             f'<p aria-live="polite">{say("verdict", data["say"]["verdict"], t)}</p>')
    return root(NAME, t, inner, camera, say_keys=SAY_KEYS)
