"""Markup of `gimbal-lock-lab`: α, θ, β with nudges, the rings, E beside its collapsed form,
the degree-of-freedom meter and the trace of the body axes."""
import json
from html import escape

from . import MESSAGE, angle_control, attrs, axes_desc, matrix, root, say, svg_root, text

NAME = "gimbal-lock-lab"
SAYS = ("snap-on", "snap-off", "agree-exact", "agree-shown", "agree-no", "nudge-sum", "nudge-diff",
        "nudge-free", "rings-locked", "rings-free", "dof-full", "dof-near", "dof-locked",
        "trace-locked", "trace-free")
STRINGS = {
    "zh": {
        "sentence-gap": "",
        "angle-label": "{n}：{axis}",
        "axis-alpha": "绕 {axis} 轴（外环）",
        "axis-theta": "绕 {axis} 轴（中环）",
        "axis-beta": "绕 {axis} 轴（内环）",
        "theta-used": "实际使用的中间角 θ：{value}。",
        "snap-on": "它离 ±90° 不到 1.5°，所以按恰好 ±90° 计算。",
        "snap-off": "按设定值计算；离 ±90° 不到 1.5° 时，会吸附到恰好 ±90°。",
        "nudge-against": "让 α 与 β 反向转动：",
        "nudge-together": "让 α 与 β 同向转动：",
        "nudge-up-down": "α +10°，β −10°",
        "nudge-down-up": "α −10°，β +10°",
        "nudge-up-up": "α +10°，β +10°",
        "nudge-down-down": "α −10°，β −10°",
        "nudge-sum": "θ = 90° 时，E 只取决于 α + β：反向转动两个角，E 保持不变；同向转动则会改变它。",
        "nudge-diff": "θ = −90° 时，E 只取决于 α − β：同向转动两个角，E 保持不变；反向转动则会改变它。",
        "nudge-free": "此时 α 和 β 绕不同的轴转动物体，上面每个按钮都会改变 E。",
        "sums": "α + β = {sum}，α − β = {diff}。",
        "collapsed": "两个因子：",
        "collapsed-label": "两个因子的乘积 Rx(α ± β) Ry(θ)，3 乘 3 矩阵",
        "maxdiff": "两个矩阵对应元素之差的最大绝对值：{value}。",
        "agree-exact": "两者相等，差别只在浮点舍入的量级。",
        "agree-shown": "两者在显示的四位小数内一致，但并不精确相等。",
        "agree-no": "两者不相等：不在万向锁上时，E 不能写成这两个因子的乘积。",
        "rings-title": "三个嵌套的万向环：外环绕世界 x 轴，中环绕 y′，内环绕 z″。每个环画成垂直于自身转轴的圆，"
                       "小圆点标出下一根轴固定在这个环上的位置；转轴重合的两个环用粗线画出。",
        "rings-locked": "外环（轴 x）与内环（轴 z″）的转轴重合，两个环落在同一平面内，图中用粗线标出。",
        "rings-free": "三个环的转轴指向三个不同的方向。",
        "dof-head": "自由度计",
        "dof-intro": "雅可比矩阵 J 的三列，是每个角以单位速率转动时物体的角速度（世界坐标）："
                     "{wa} = x，{wt} = y′，{wb} = z″。它的秩就是此刻还能独立转动的方向数。",
        "sv": "J 的奇异值",
        "sv-meter": "奇异值 σ{k}",
        "rank-line": "秩（大于 10⁻⁹ 的奇异值个数）：{rank}；|cos θ| = {cos}；det J = {det}。",
        "dof-full": "3 个独立方向：完全自由。",
        "dof-near": "接近锁死：有一个方向几乎丢失（|cos θ| < 0.1）。",
        "dof-locked": "锁死：只剩 2 个方向。",
        "trace-head": "α 与 β 扫遍一周时，物体的轴能指向哪里",
        "trace-title": "单位球面上的点：θ 保持不变、α 和 β 每隔 15° 取遍一周时，物体 z 轴（蓝）与 x 轴（红）的端点；"
                       "大圆点是当前的姿态，淡色的点在球的背面。",
        "trace-count": "{combos} 种 (α, β) 组合中，不同朝向的个数：{orientations}；物体 z 轴所指的不同方向的个数：{zpoints}。",
        "trace-locked": "z 轴被钉在世界 x 轴上：所有组合都把它送到同一个点。",
        "trace-free": "z 轴描出一个绕世界 x 轴、半径为 |cos θ| 的圆：β 从不移动它，只有 α 能。",
    },
    "en": {
        "sentence-gap": " ",
        "angle-label": "{n}: {axis}",
        "axis-alpha": "about {axis} (outer ring)",
        "axis-theta": "about {axis} (middle ring)",
        "axis-beta": "about {axis} (inner ring)",
        "theta-used": "Middle angle θ used: {value}.",
        "snap-on": "It lies within 1.5° of ±90°, so the lab uses exactly ±90°.",
        "snap-off": "Used as set; within 1.5° of ±90° it would snap to exactly ±90°.",
        "nudge-against": "Turn α and β against each other:",
        "nudge-together": "Turn α and β together:",
        "nudge-up-down": "α +10°, β −10°",
        "nudge-down-up": "α −10°, β +10°",
        "nudge-up-up": "α +10°, β +10°",
        "nudge-down-down": "α −10°, β −10°",
        "nudge-sum": "At θ = 90°, E depends only on α + β: turning the two against each other leaves E unchanged, "
                     "turning them together changes it.",
        "nudge-diff": "At θ = −90°, E depends only on α − β: turning the two together leaves E unchanged, "
                      "turning them against each other changes it.",
        "nudge-free": "Here α and β turn the body about different axes, so each of these buttons changes E.",
        "sums": "α + β = {sum}, α − β = {diff}.",
        "collapsed": "Two factors: ",
        "collapsed-label": "the two-factor product Rx(α ± β) Ry(θ), 3 by 3 matrix",
        "maxdiff": "Largest difference between corresponding entries: {value}.",
        "agree-exact": "The two are equal, up to floating-point rounding.",
        "agree-shown": "They agree to the four decimals shown, but not exactly.",
        "agree-no": "They differ: away from the lock, E is not the product of these two factors.",
        "rings-title": "Three nested gimbal rings: the outer one turns about world x, the middle one about y′, the inner "
                       "one about z″. Each ring is drawn as a circle at right angles to its own axis; a dot marks where "
                       "the next axle is fixed to it. Two rings that share an axis are drawn thick.",
        "rings-locked": "The outer ring (axis x) and the inner ring (axis z″) share one axis and lie in one plane; "
                        "both are drawn thick.",
        "rings-free": "The three ring axes point in three different directions.",
        "dof-head": "Degree-of-freedom meter",
        "dof-intro": "The Jacobian J has as its columns the body's angular velocity, in world coordinates, when each "
                     "angle turns at unit rate: {wa} = x, {wt} = y′, {wb} = z″. Its rank is the number of independent "
                     "directions the body can still turn in.",
        "sv": "Singular values of J",
        "sv-meter": "singular value σ{k}",
        "rank-line": "Rank (singular values above 10⁻⁹): {rank}; |cos θ| = {cos}; det J = {det}.",
        "dof-full": "3 independent directions: full freedom.",
        "dof-near": "Nearly locked: one direction is almost lost (|cos θ| < 0.1).",
        "dof-locked": "Locked: only 2 directions.",
        "trace-head": "Where the body axes can point as α and β sweep the full circle",
        "trace-title": "Points on the unit sphere: the tips of the body z axis (blue) and x axis (red) with θ held and "
                       "α and β taking every 15° round the circle; the large dots are the current pose, faint dots lie "
                       "behind the sphere.",
        "trace-count": "Different orientations among the {combos} combinations of α and β: {orientations}. "
                       "Different directions of the body z axis: {zpoints}.",
        "trace-locked": "The body z axis is pinned to world x: every combination puts it on the same point.",
        "trace-free": "The body z axis traces a circle of radius |cos θ| about world x: β never moves it, only α does.",
    },
}
ANGLES = (("alpha", "α", "x", "axis-alpha"), ("theta", "θ", "y′", "axis-theta"), ("beta", "β", "z″", "axis-beta"))
NUDGES = (("nudge-against", ((10, -10, "nudge-up-down"), (-10, 10, "nudge-down-up"))),
          ("nudge-together", ((10, 10, "nudge-up-up"), (-10, -10, "nudge-down-down"))))
RING_LABELS = ("x", "y′", "z″")
OMEGAS = {key: f"ω<sub>{letter}</sub>" for key, letter in (("wa", "α"), ("wt", "θ"), ("wb", "β"), ("wg", "γ"))}


def fill(template: str, parts: dict) -> str:
    """Escaped `template` with each {key} replaced by the HTML in `parts`."""
    out = escape(template)
    for key, html in parts.items():
        out = out.replace("{" + key + "}", html)
    return out


def nudge_button(da: float, db: float, label: str) -> str:
    deltas = json.dumps({"alpha": da, "beta": db})
    return f'<button type="button" class="md-button"{attrs({"data-nudge": deltas})}>{escape(label)}</button>'


def ring_figure(svg: dict, labels, uid: str, title: str, desc: str, prefix: str = "ring") -> str:
    """Nested rings: backs first, then axles, fronts, pins and axle labels on top."""
    n = range(1, len(labels) + 1)
    el = lambda tag, key, body="": (f'<{tag} data-svg="{key}"{attrs(svg[key])}>{escape(body)}</{tag}>')
    parts = [el("path", f"{prefix}{k}-back") for k in n]
    parts += [el("line", f"{prefix}{k}-axis") for k in n]
    parts += [el("path", f"{prefix}{k}-front") for k in n]
    parts += [f'<circle data-svg="{prefix}{k}-pin" r="4.5"{attrs(svg[f"{prefix}{k}-pin"])}></circle>' for k in n]
    parts += [el("text", f"{prefix}{k}-label", labels[k - 1]) for k in n]
    return svg_root("".join(parts), uid, title, desc)


def sv_table(data: dict, n: int, top: str, t: dict) -> str:
    """The Jacobian's singular values, each as a number and a <meter> from 0 to `top`."""
    rows = "".join(
        f'<tr><th scope="row">σ<sub>{k}</sub></th><td><meter data-attrs="sv{k}-meter" min="0" max="{top}"'
        f'{attrs(data["attrs"][f"sv{k}-meter"])} aria-label="{escape(t["sv-meter"].format(k=k))}"></meter></td>'
        f'<td>{text(f"sv{k}", data["text"][f"sv{k}"])}</td></tr>' for k in range(1, n + 1))
    return f'<table class="gl-sv"><caption>{escape(t["sv"])}</caption><tbody>{rows}</tbody></table>'


def trace_figure(data: dict, t: dict, uid: str) -> str:
    svg = data["svg"]
    parts = [f'<circle data-svg="trace-sphere" class="gl-sphere"{attrs(svg["trace-sphere"])}></circle>']
    for axis in "xyz":
        key = f"trace-world-{axis}"
        parts.append(f'<line data-svg="{key}" class="gl-world"{attrs(svg[key])}></line>')
        parts.append(f'<text data-svg="{key}-label" class="gl-world-label"{attrs(svg[key + "-label"])}>{axis}</text>')
    for side in ("back", "front"):
        for axis in "xz":
            key = f"trace-{axis}-{side}"
            parts.append(f'<path data-svg="{key}" class="gl-dots gl-dots-{side} gl-{axis}"{attrs(svg[key])}></path>')
    for axis in "xz":
        key = f"trace-{axis}-tip"
        parts.append(f'<circle data-svg="{key}" class="gl-tip gl-{axis}" r="5.5"{attrs(svg[key])}></circle>')
    desc = f'{say("trace", data["say"]["trace"], t)} {axes_desc(data["text"], t)}'
    return svg_root("".join(parts), uid, t["trace-title"], desc)


def markup(params: dict, data: dict, spec: dict, t: dict, uid: str) -> str:
    d, s = data["text"], data["say"]
    gap = t["sentence-gap"]
    live = lambda key: text(key, d[key])
    strong = lambda key: f"<strong>{live(key)}</strong>"
    controls = []
    for name, letter, axis, what in ANGLES:
        axis_html = fill(t[what], {"axis": f"<em>{axis}</em>"})
        controls.append(angle_control(name, letter, params[name], spec[name], axis_html, t, uid))
    controls.append(f'<p class="gl-readout">{fill(t["theta-used"], {"value": strong("theta-used")})}'
                    f'{gap}{say("snap", s["snap"], t)}</p>')
    for group, buttons in NUDGES:
        controls.append(f'<p class="gl-nudges" role="group" aria-label="{escape(t[group])}">'
                        f'<span>{escape(t[group])}</span> '
                        + " ".join(nudge_button(da, db, t[label]) for da, db, label in buttons) + "</p>")
    controls.append(f'<p class="gl-readout">{fill(t["sums"], {"sum": live("sum"), "diff": live("diff")})}'
                    f'{gap}{say("nudge", s["nudge"], t)}</p>')
    controls.append(MESSAGE)
    rings_desc = f'{say("rings", s["rings"], t)} {axes_desc(d, t)}'
    view = (f'<div class="gl-view">{ring_figure(data["svg"], RING_LABELS, uid + "-rings", t["rings-title"], rings_desc)}'
            f'<p class="gl-hint">{escape(t["figure-hint"])} <button type="button" class="md-button gl-reset"'
            f' data-role="reset-camera">{escape(t["reset-camera"])}</button></p>'
            f'<p class="gl-readout" aria-live="polite">{say("rings", s["rings"], t)}</p></div>')
    m = data["matrices"]
    collapsed = f'{escape(t["collapsed"])}R<sub>x</sub>(α {live("sign")} β) R<sub>y</sub>(θ)'
    mats = (f'<div class="gl-matrices">'
            f'{matrix("E", m["E"], "E = R<sub>x</sub>(α) R<sub>y</sub>(θ) R<sub>z</sub>(β)", t)}'
            f'{matrix("collapsed", m["collapsed"], collapsed, {**t, "matrix-label": t["collapsed-label"]})}</div>'
            f'<p class="gl-readout">{fill(t["maxdiff"], {"value": strong("maxdiff")})}'
            f'{gap}{say("agree", s["agree"], t)}</p>')
    meter = (f'<section class="gl-dof"><p class="gl-subhead">{escape(t["dof-head"])}</p>'
             f'<p>{fill(t["dof-intro"], OMEGAS)}</p>{sv_table(data, 3, "1.4143", t)}'
             f'<p class="gl-readout">{fill(t["rank-line"], {"rank": strong("rank"), "cos": live("cos"), "det": live("det")})}</p>'
             f'<p class="gl-readout gl-verdict" aria-live="polite">{say("dof", s["dof"], t)}</p></section>')
    counts = fill(t["trace-count"], {k: live(k) for k in ("combos", "orientations", "zpoints")})
    trace = (f'<section class="gl-trace"><p class="gl-subhead">{escape(t["trace-head"])}</p>'
             f'<div class="gl-body"><div class="gl-view">{trace_figure(data, t, uid + "-trace")}</div>'
             f'<div class="gl-controls"><p>{counts}</p><p>{say("trace", s["trace"], t)}</p></div></div></section>')
    camera = {"data-az": f"{params['az']:g}", "data-el": f"{params['el']:g}"}
    inner = (f'<div class="gl-body"><div class="gl-controls">{"".join(controls)}</div>{view}</div>'
             f'{mats}{meter}{trace}')
    return root(NAME, t, inner, camera, say_keys=SAYS)
