"""Markup of `conjugation`: α about x and β about y′; the rotation about y′ by Rodrigues and
by conjugation, then R_y′(β)Rx(α) = Rx(α)Ry(β), with the pose and the axis y′ drawn."""
from html import escape

from . import MESSAGE, angle_control, attrs, matrix, orbit_view, root, text

NAME = "conjugation"

STRINGS = {
    "zh": {
        "angle-label": "{n}：绕 {axis} 轴转过的角",
        "axis": "转轴 y′ = Rx(α) e<sub>y</sub> =",
        "rodrigues": "罗德里格斯公式，绕单位向量 y′",
        "conjugate": "共轭：先撤销、再绕世界 y 轴转、再恢复",
        "inverse-note": "这里的 Rx(α)⁻¹ 取的是转置 Rx(α)ᵀ：旋转矩阵是正交矩阵，它的逆就是它的转置。",
        "maxdiff": "两种算法之差的最大绝对值（只剩舍入误差）：",
        "products": "代入乘积，逆矩阵消去：",
        "maxdiff-product": "两个乘积之差的最大绝对值：",
        "figure-title": "两次旋转后的物体坐标轴（红 x、绿 y、蓝 z）、灰色的世界坐标轴，以及高亮的轴 y′：物体的 y 轴始终落在它上面",
    },
    "en": {
        "angle-label": "{n}: angle about {axis}",
        "axis": "The axis y′ = Rx(α) e<sub>y</sub> =",
        "rodrigues": "Rodrigues' formula about the unit vector y′",
        "conjugate": "Conjugation: undo, turn about world y, redo",
        "inverse-note": "Here Rx(α)⁻¹ is computed as the transpose Rx(α)ᵀ: a rotation matrix is orthogonal, so its inverse is its transpose.",
        "maxdiff": "Largest |difference| between the two (rounding error only):",
        "products": "Substituted into the product, the inverse cancels:",
        "maxdiff-product": "Largest |difference| between the two products:",
        "figure-title": "The body axes after both rotations (x red, y green, z blue), the grey world axes and the highlighted axis y′, on which the body's y axis stays",
    },
}


def markup(params: dict, data: dict, spec: dict, t: dict, uid: str) -> str:
    d, m, svg = data["text"], data["matrices"], data["svg"]
    rx = f'R<sub>x</sub>({text("alpha", d["alpha"])})'
    ry = f'R<sub>y</sub>({text("beta", d["beta"])})'
    ryp = f'R<sub>y′</sub>({text("beta", d["beta"])})'
    controls = (angle_control("alpha", "α", params["alpha"], spec["alpha"], "<em>x</em>", t, uid)
                + angle_control("beta", "β", params["beta"], spec["beta"], "<em>y′</em>", t, uid)
                + f'<p>{t["axis"]} {text("axis", d["axis"])}</p>')
    view = orbit_view(svg, d, t, uid, t["figure-title"]).replace(
        "</svg>",
        f'<line data-svg="yp-axis" class="gl-turn-axis"{attrs(svg["yp-axis"])}/>'
        f'<text data-svg="yp-axis-label" class="gl-turn-axis-label"{attrs(svg["yp-axis-label"])}>y′</text></svg>')
    two_ways = (matrix("rodrigues", m["rodrigues"],
                       f'{escape(t["rodrigues"])}<br>{ryp} = I + sin(β) K + (1 − cos(β)) K<sup>2</sup>', t)
                + matrix("conjugate", m["conjugate"],
                         f'{escape(t["conjugate"])}<br>{ryp} = {rx} {ry} {rx}<sup>−1</sup>', t))
    products = (matrix("RypRx", m["RypRx"], f"{ryp} {rx}", t) + matrix("RxRy", m["RxRy"], f"{rx} {ry}", t))
    camera = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}"}
    inner = (f'<div class="gl-body"><div class="gl-controls">{controls}{MESSAGE}</div>{view}</div>'
             f'<div class="gl-matrices">{two_ways}</div>'
             f'<p>{escape(t["inverse-note"])}</p>'
             f'<p>{escape(t["maxdiff"])} {text("maxdiff", d["maxdiff"], "strong")}</p>'
             f'<p>{escape(t["products"])}</p><div class="gl-matrices">{products}</div>'
             f'<p>{escape(t["maxdiff-product"])} {text("maxdiff-product", d["maxdiff-product"], "strong")}</p>')
    return root(NAME, t, inner, camera)
