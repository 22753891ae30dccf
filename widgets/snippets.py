"""The Python a widget shows under "Python": a script, numpy and scipy only, that computes the
matrices on screen from the live values, unrounded, each assigned to the matrix's name (with
`_` for `-`) and printed. One text per page language: only the comments differ."""
from .gimbals import SNAP_DEG, lock_sign, snap

LANGS = ("zh", "en")
IMPORTS = "import numpy as np\nfrom scipy.spatial.transform import Rotation\n"

# The article's elementary rotations, which every snippet defines.
ROTATION = '''def R(axis, degrees):
    """{doc}"""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    if axis == "x":
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == "y":
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
'''

# The rotation about a unit axis, for the widgets that turn about a moved axis such as y′.
RODRIGUES = '''def about(axis, degrees):
    """{doc}"""
    ux, uy, uz = axis
    K = np.array([[0.0, -uz, uy], [uz, 0.0, -ux], [-uy, ux, 0.0]])
    r = np.radians(degrees)
    return np.eye(3) + np.sin(r) * K + (1.0 - np.cos(r)) * (K @ K)
'''

HELPERS = {"R": ROTATION, "about": RODRIGUES}

# numpy's own printing would show a rounding residue as 5.75e-17: the page's format instead.
PRINTED = 'with np.printoptions(formatter={"float_kind": lambda v: f"{0.0 if round(v, 4) == 0 else v:7.4f}"}):'

COMMENTS = {
    "zh": {
        "R-doc": "绕世界坐标轴 axis 旋转 degrees 度（右手系，列向量，矩阵左乘）。",
        "about-doc": "绕单位向量 axis 旋转 degrees 度（罗德里格斯公式 I + sin r K + (1 − cos r) K²）。",
        "values": "# 页面上的数值（角度单位为度），未经舍入。",
        "snapped": "# 滑块上是 {given}，离 ±90 不到 {snap}°，组件把它吸附到了 {used}，这里也一样。",
        "scipy": "# scipy 的约定：序列字符串大写（\"XYZ\"）是内旋，小写（\"xyz\"）是外旋；角度按施加的顺序给出。",
        "fe-head": "# 旋转顺序 {order}，{frame}；a1、a2、a3 依次是第 1、2、3 次旋转的角度。",
        "intrinsic": "内旋",
        "extrinsic": "外旋",
        "fe-intrinsic": "# 本文的写法：内旋按施加的顺序相乘，E = R1 R2 R3。",
        "fe-extrinsic": "# 本文的写法：外旋按施加的逆序相乘，E = R3 R2 R1。",
        "co-head": "# 两次旋转换个顺序，结果一般不同：Rx(θ) Rz(φ) 与 Rz(φ) Rx(θ)。",
        "lab-head": "# E(α, θ, β) = Rx(α) Ry(θ) Rz(β)，即内旋 x–y′–z″；θ = ±90° 时它塌缩成两个因子。",
        "collapse": "# 万向锁处（θ = ±90°）的两因子形式：外层与内层的角只以和（+90°）或差（−90°）出现。",
        "el-head": "# 外旋 z–y–x：先绕世界 z 轴转 a1，再绕世界 y 轴转 a2，最后绕世界 x 轴转 a3。",
        "el-collapse": "# a2 = ±90° 时：E = Rx(a3 ± a1) Ry(a2)，a1 与 a3 转的是同一根轴。",
        "fg-head": "# 第四个平衡环：E4 = Rx(α) Ry(θ) Rz(β) Rx(γ)，最内层绕 x‴ 轴。",
        "fg-collapse": "# θ = ±90° 时前三个环锁住：E4 = Rx(α ± β) Ry(θ) Rx(γ)，γ 补回丢掉的方向。",
        "cj-head": "# 绕转动后的轴 y′ = Rx(α) e_y 转 β：直接用罗德里格斯公式，或用共轭 Rx(α) Ry(β) Rx(α)⁻¹。",
        "cs-head": "# 先绕 x 轴转 a1，再绕世界 y 轴（外旋）或物体自身的 y′ 轴（内旋）转 a2；第 {step} 步，进度 t。",
        "cs-full": "# 两次旋转都做完时：内旋 x–y′ 等于外旋 y–x，即 Rx(a1) Ry(a2)。",
        "er-head": "# 由四元数求欧拉角：顺序 {order}，{frame}。四元数的实部在前（qw），可以不是单位长度。",
        "er-values": "# 页面上的四元数分量，未经舍入。",
        "printed": "# 打印的写法与页面上的矩阵相同：保留四位小数，0 不写成 -0。",
        "er-quat": "# scipy 的四元数实部在后：[qx, qy, qz, qw]；from_quat 会先把它归一化。",
        "er-angles": ("# 按施加顺序的三个角（度），即页面上的解 1。万向锁处 scipy 会发出警告，\n"
                      "# 并把第三个角设为 0，本页也是这样选的。"),
        "ip-head": "# 两个关键帧（内旋 x–y′–z″，即 scipy 的 \"XYZ\"），时刻 t：角度线性插值对比 slerp。",
        "ip-linear": "# 每个角分别线性插值：s + t·(e − s)。",
        "ip-slerp": "# slerp：沿两个单位四元数之间的大圆弧前进。",
        "lf-head": "# 从内旋 x–y′–z″ 角（scipy 的 \"XYZ\"）s1、s2、s3 出发，以世界坐标中的角速度 w1、w2、w3（度/秒）匀速转动，看 t 秒时的角度及其变化率。",
        "lf-exact": "# t 时刻的姿态：先转到起始姿态，再绕 ω 的方向转过 |ω|·t。",
        "lf-rates": "# ω = J θ̇，J 的三列是三次转动各自的转轴（在世界坐标中）；解出 θ̇。在万向锁处 det J = cos b = 0，变化率没有定义。",
    },
    "en": {
        "R-doc": "Rotation by `degrees` about the world axis `axis` (right-handed, column vectors, matrix on the left).",
        "about-doc": "Rotation by `degrees` about the unit vector `axis` (Rodrigues: I + sin r K + (1 - cos r) K²).",
        "values": "# The values on the page (angles in degrees), unrounded.",
        "snapped": "# The slider reads {given}, within {snap}° of ±90, so the widget snaps it to {used}, as here.",
        "scipy": "# scipy's convention: an upper-case sequence (\"XYZ\") is intrinsic, lower case (\"xyz\") extrinsic; angles in the order applied.",
        "fe-head": "# Order {order}, {frame}; a1, a2, a3 are the angles of the first, second and third rotation.",
        "intrinsic": "intrinsic",
        "extrinsic": "extrinsic",
        "fe-intrinsic": "# The article's way: intrinsic rotations multiply in the order applied, E = R1 R2 R3.",
        "fe-extrinsic": "# The article's way: extrinsic rotations multiply in reverse order, E = R3 R2 R1.",
        "co-head": "# Two rotations in the other order usually give another result: Rx(θ) Rz(φ) against Rz(φ) Rx(θ).",
        "lab-head": "# E(α, θ, β) = Rx(α) Ry(θ) Rz(β), intrinsic x–y′–z″; at θ = ±90° it collapses to two factors.",
        "collapse": "# The two-factor form at the lock (θ = ±90°): the outer and inner angles only appear as a sum (+90°) or difference (−90°).",
        "el-head": "# Extrinsic z–y–x: about world z by a1, then world y by a2, then world x by a3.",
        "el-collapse": "# At a2 = ±90°: E = Rx(a3 ± a1) Ry(a2), and a1 and a3 turn about the same axis.",
        "fg-head": "# A fourth gimbal: E4 = Rx(α) Ry(θ) Rz(β) Rx(γ), the innermost ring about x‴.",
        "fg-collapse": "# At θ = ±90° the first three rings lock: E4 = Rx(α ± β) Ry(θ) Rx(γ), and γ gives the lost direction back.",
        "cj-head": "# A turn by β about the moved axis y′ = Rx(α) e_y: by Rodrigues' formula, or as the conjugate Rx(α) Ry(β) Rx(α)⁻¹.",
        "cs-head": "# About x by a1, then by a2 about world y (extrinsic) or the body's own y′ (intrinsic); step {step}, progress t.",
        "cs-full": "# With both rotations done: intrinsic x–y′ equals extrinsic y–x, that is Rx(a1) Ry(a2).",
        "er-head": "# Euler angles from a quaternion: order {order}, {frame}. The quaternion is scalar first (qw), of any length.",
        "er-values": "# The quaternion's components on the page, unrounded.",
        "printed": "# Printed as the page writes its matrices: four decimals, and 0 never as -0.",
        "er-quat": "# scipy's quaternions are scalar last: [qx, qy, qz, qw]; from_quat normalises it first.",
        "er-angles": ("# The three angles in the order applied (degrees): solution 1 on the page. At the lock scipy\n"
                      "# warns and sets the third angle to 0, which is the page's choice too."),
        "ip-head": "# Two keyframes (intrinsic x–y′–z″, scipy's \"XYZ\") and the time t: angles interpolated linearly against slerp.",
        "ip-linear": "# Each angle linearly: s + t·(e − s).",
        "ip-slerp": "# Slerp: along the great arc between the two unit quaternions.",
        "lf-head": "# From intrinsic x–y′–z″ angles (scipy's \"XYZ\") s1, s2, s3, a turn at the constant angular velocity w1, w2, w3 (degrees per second, world axes): the angles and their rates at t seconds.",
        "lf-exact": "# The orientation at t: the start, then a turn by |ω|·t about ω's direction.",
        "lf-rates": "# ω = J θ̇, where J's columns are the three turns' axes in world coordinates; solve for θ̇. At the lock det J = cos b = 0 and the rates are not defined.",
    },
}


def number(value: float) -> str:
    """The value exactly as Python reads it back: no rounding."""
    return repr(float(value))


def script(head: str, values: dict, body: list, shown: list, lang: str, snapped=(), helpers=("R",),
           note="values") -> str:
    """A whole snippet: `head` comment, imports, `values` assigned (with a note for each of
    `snapped`, (name, value on the slider)) under the comment `note`, the `helpers` (R(), about()), the `body` lines (a
    line "{key}" is that comment in `lang`), then everything in `shown` printed."""
    c = COMMENTS[lang]
    fill = lambda line: c[line[1:-1]] if line.startswith("{") else line
    lines = [head, IMPORTS, c[note],
             f"{', '.join(values)} = {', '.join(number(v) for v in values.values())}"]
    for name, given in snapped:
        used = values[name]
        lines.append(c["snapped"].format(given=number(given), used=number(used), snap=f"{SNAP_DEG:g}"))
    for helper in helpers:
        lines += ["", "", HELPERS[helper].format(doc=c[helper + "-doc"]).rstrip("\n")]
    lines += ["", "", *(fill(line) for line in body), "", c["printed"], PRINTED,
              f"    print({', '.join(shown)}, sep='\\n\\n')" if len(shown) > 1 else f"    print({shown[0]})"]
    return "\n".join(lines) + "\n"


def each_lang(build) -> dict:
    return {lang: build(lang) for lang in LANGS}


def frame_explorer(order: str, frame: str, a1: float, a2: float, a3: float) -> dict:
    """R1 R2 R3 and E built the article's way and by scipy; E printed."""
    seq = order.upper() if frame == "intrinsic" else order
    body = [f'R1, R2, R3 = R("{order[0]}", a1), R("{order[1]}", a2), R("{order[2]}", a3)',
            "{fe-" + frame + "}",
            "E = R1 @ R2 @ R3" if frame == "intrinsic" else "E = R3 @ R2 @ R1",
            "",
            "{scipy}",
            f'E_scipy = Rotation.from_euler("{seq}", [a1, a2, a3], degrees=True).as_matrix()',
            "assert np.allclose(E, E_scipy)"]
    head = lambda lang: COMMENTS[lang]["fe-head"].format(order="–".join(order), frame=COMMENTS[lang][frame])
    return each_lang(lambda lang: script(head(lang), {"a1": a1, "a2": a2, "a3": a3}, body, ["E"], lang))


def commutativity(theta: float, phi: float) -> dict:
    body = ['RxRz = R("x", theta) @ R("z", phi)',
            'RzRx = R("z", phi) @ R("x", theta)',
            "diff = RxRz - RzRx",
            "",
            "{scipy}",
            'assert np.allclose(RxRz, Rotation.from_euler("XZ", [theta, phi], degrees=True).as_matrix())']
    return each_lang(lambda lang: script(COMMENTS[lang]["co-head"], {"theta": theta, "phi": phi}, body,
                                         ["RxRz", "RzRx", "diff"], lang))


def _locked_chain(head: str, collapse: str, values: dict, outer: str, middle: str, inner: str,
                  scipy: str) -> dict:
    """E = Rx(outer) Ry(middle) Rz(inner) and its collapse Rx(outer ± inner) Ry(middle), the middle
    angle snapped as the widget snaps it: gimbal-lock-lab's and extrinsic-lock's script."""
    used = snap(values[middle])
    sign = "+" if lock_sign(used) > 0 else "-"
    body = [f'E = R("x", {outer}) @ R("y", {middle}) @ R("z", {inner})',
            "{" + collapse + "}",
            f'collapsed = R("x", {outer} {sign} {inner}) @ R("y", {middle})',
            "",
            "{scipy}",
            f"assert np.allclose(E, {scipy})"]
    snapped = [(middle, values[middle])] if used != values[middle] else []
    return each_lang(lambda lang: script(COMMENTS[lang][head], {**values, middle: used},
                                         body, ["E", "collapsed"], lang, snapped))


def gimbal_lock_lab(alpha: float, theta: float, beta: float) -> dict:
    return _locked_chain("lab-head", "collapse", {"alpha": alpha, "theta": theta, "beta": beta},
                         "alpha", "theta", "beta",
                         'Rotation.from_euler("XYZ", [alpha, theta, beta], degrees=True).as_matrix()')


def extrinsic_lock(a1: float, a2: float, a3: float) -> dict:
    return _locked_chain("el-head", "el-collapse", {"a1": a1, "a2": a2, "a3": a3}, "a3", "a2", "a1",
                         'Rotation.from_euler("zyx", [a1, a2, a3], degrees=True).as_matrix()')


def fourth_gimbal(alpha: float, theta: float, beta: float, gamma: float) -> dict:
    theta_used, beta_used = snap(theta), snap(beta)
    sign = "+" if lock_sign(theta_used) > 0 else "-"
    body = ['E4 = R("x", alpha) @ R("y", theta) @ R("z", beta) @ R("x", gamma)',
            "{fg-collapse}",
            f'collapsed = R("x", alpha {sign} beta) @ R("y", theta) @ R("x", gamma)',
            "",
            "{scipy}",
            'three = Rotation.from_euler("XYZ", [alpha, theta, beta], degrees=True)',
            'assert np.allclose(E4, (three * Rotation.from_euler("x", gamma, degrees=True)).as_matrix())']
    snapped = [(name, given) for name, given, used in (("theta", theta, theta_used), ("beta", beta, beta_used))
               if used != given]
    values = {"alpha": alpha, "theta": theta_used, "beta": beta_used, "gamma": gamma}
    return each_lang(lambda lang: script(COMMENTS[lang]["fg-head"], values, body, ["E4", "collapsed"], lang, snapped))


def conjugation(alpha: float, beta: float) -> dict:
    body = ['Rx, Ry = R("x", alpha), R("y", beta)',
            "y_prime = Rx[:, 1]",
            "rodrigues = about(y_prime, beta)",
            "conjugate = Rx @ Ry @ Rx.T",
            "RypRx = rodrigues @ Rx",
            "RxRy = Rx @ Ry",
            "",
            'assert np.allclose(rodrigues, Rotation.from_rotvec(np.radians(beta) * y_prime).as_matrix())']
    return each_lang(lambda lang: script(COMMENTS[lang]["cj-head"], {"alpha": alpha, "beta": beta}, body,
                                         ["rodrigues", "conjugate", "RypRx", "RxRy"], lang, helpers=("R", "about")))


def composition_stepper(a1: float, a2: float, step: int, t: float) -> dict:
    current = {0: ["Eext = Eint = np.eye(3)"],
               1: ['Eext = Eint = R("x", t * a1)'],
               2: ['Eext = R("y", t * a2) @ R("x", a1)', 'Eint = about(R("x", a1)[:, 1], t * a2) @ R("x", a1)']}[step]
    body = [*current,
            "",
            "{cs-full}",
            'Eint_xy = about(R("x", a1)[:, 1], a2) @ R("x", a1)',
            'Eext_yx = R("x", a1) @ R("y", a2)',
            'assert np.allclose(Eint_xy, Rotation.from_euler("XY", [a1, a2], degrees=True).as_matrix())']
    head = lambda lang: COMMENTS[lang]["cs-head"].format(step=step)
    return each_lang(lambda lang: script(head(lang), {"a1": a1, "a2": a2, "t": t}, body,
                                         ["Eext", "Eint", "Eint_xy", "Eext_yx"], lang, helpers=("R", "about")))


def euler_recovery(qw: float, qx: float, qy: float, qz: float, order: str, frame: str) -> dict:
    """The matrix R of the quaternion and scipy's angles of it, assigned to `angles`."""
    seq = order.upper() if frame == "intrinsic" else order
    body = ["{er-quat}",
            "rotation = Rotation.from_quat([qx, qy, qz, qw])",
            "R = rotation.as_matrix()",
            "",
            "{scipy}",
            "{er-angles}",
            f'angles = rotation.as_euler("{seq}", degrees=True)']
    head = lambda lang: COMMENTS[lang]["er-head"].format(order="–".join(order), frame=COMMENTS[lang][frame])
    values = {"qw": qw, "qx": qx, "qy": qy, "qz": qz}
    return each_lang(lambda lang: script(head(lang), values, body, ["R", "angles"], lang, helpers=(),
                                         note="er-values"))


def interpolation(start, end, t: float) -> dict:
    """The orientation at t with the angles linear (built the article's way and by scipy), and
    scipy's Slerp between the keyframes; both printed."""
    body = ["from scipy.spatial.transform import Slerp",
            "",
            "{ip-linear}",
            "a1, a2, a3 = s1 + t * (e1 - s1), s2 + t * (e2 - s2), s3 + t * (e3 - s3)",
            'euler = R("x", a1) @ R("y", a2) @ R("z", a3)',
            'assert np.allclose(euler, Rotation.from_euler("XYZ", [a1, a2, a3], degrees=True).as_matrix())',
            "",
            "{ip-slerp}",
            'keyframes = Rotation.from_euler("XYZ", [[s1, s2, s3], [e1, e2, e3]], degrees=True)',
            "slerp = Slerp([0, 1], keyframes)([t]).as_matrix()[0]"]
    values = {**{f"s{n + 1}": v for n, v in enumerate(start)}, **{f"e{n + 1}": v for n, v in enumerate(end)}, "t": t}
    return each_lang(lambda lang: script(COMMENTS[lang]["ip-head"], values, body, ["euler", "slerp"], lang))


def lock_flight(start, omega, t: float) -> dict:
    """The orientation and angles at t by scipy, and the angles' rates from ω by solving ω = J θ̇
    with J built from the turns' axes (the page uses the closed form)."""
    body = ["{lf-exact}",
            "w = np.radians([w1, w2, w3])",
            'R0 = Rotation.from_euler("XYZ", [s1, s2, s3], degrees=True)',
            "turned = Rotation.from_rotvec(t * w) * R0",
            "E = turned.as_matrix()",
            'a, b, c = turned.as_euler("XYZ")',
            "angles = np.degrees([a, b, c])",
            "",
            "{lf-rates}",
            "J = np.array([[1.0, 0.0, np.sin(b)],",
            "              [0.0, np.cos(a), -np.sin(a) * np.cos(b)],",
            "              [0.0, np.sin(a), np.cos(a) * np.cos(b)]])",
            "rates = np.degrees(np.linalg.solve(J, w))"]
    values = {**{f"s{n + 1}": v for n, v in enumerate(start)}, **{f"w{n + 1}": v for n, v in enumerate(omega)}, "t": t}
    return each_lang(lambda lang: script(COMMENTS[lang]["lf-head"], values, body, ["E", "angles", "rates"], lang, helpers=()))
