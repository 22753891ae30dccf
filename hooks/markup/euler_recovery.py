"""Data of `euler-recovery`: a quaternion typed or the object dragged, any of the 24
conventions, and the Euler angles recovered: both solutions, their formulas, the lock."""
from widgets.euler_recovery import FAMILY_THIRDS, QUATERNION
from hooks.markup import sequence_choices

NAME = "euler-recovery"
SAY_KEYS = ("lock-at", "lock-near", "lock-far", "lock-at-figure", "lock-near-figure", "lock-far-figure",
            "input-q-empty", "input-q-range", "refused-zero-quaternion")
# The turn buttons: 1° either way about each world axis.
TURNS = [(axis, sign) for axis in "xyz" for sign in (1, -1)]
STRINGS = {
    "zh": {
        "title": "由四元数求欧拉角",
        "sentence-gap": "",
        "q-legend": "姿态：四元数 q = (w, x, y, z)，实部在前，长度任意但不为零",
        "q-w": "w（实部）",
        "q-x": "x 分量",
        "q-y": "y 分量",
        "q-z": "z 分量",
        "q-unit": "任意非零长度都可以，会先归一化：q/|q| = {q}。",
        "input-q-empty": "请输入一个数。",
        "input-q-range": "每个分量必须在 {lo} 到 {hi} 之间。",
        "refused-zero-quaternion": "四元数 (0, 0, 0, 0) 不代表任何旋转：至少要有一个分量不为零。",
        "turns": "把物体绕世界坐标轴转 1°：",
        "turn": "绕 {axis} 轴 {sign}1°",
        "figure-title": "按四元数摆放的物体（红 x、绿 y、蓝 z）与灰色的世界坐标轴；圆圈是拖动转球的边界",
        "drag-hint": "拖动物体即可转动它（视角保持不动），四个分量随之更新；聚焦图形后也可用方向键按步转动。",
        "matrix-caption": "{R}：{q} 对应的旋转矩阵",
        "solutions": "由 R 反求的欧拉角（解 1 就是 scipy 给出的那组）",
        "solution": "解",
        "solution-1": "解 1",
        "solution-2": "解 2",
        "theta-head": "θ{n}（绕 {axis}）",
        "formulas": "这组顺序下，由 R 的元素求角：",
        "lock-formula": "仍然确定的只有 {name} = {formula} = {value}；解 1 按 scipy 的做法取 θ₃ = 0。",
        "distance": "中间角 θ₂ 离它的奇异角 {singular} 还有 {distance}。",
        "det": "雅可比行列式 det J = {name} = {value}。",
        "rate": "物体以 1°/s 转动、转轴取最不利的方向时，三个角的变化率合起来（向量 θ̇ 的长度）可达 {rate}°/s，约按 1/|{name}| 增长。",
        "lock-at": "万向锁：θ₂ 正好处在奇异角上，第一与第三次旋转绕同一条直线进行，解不再唯一。",
        "lock-near": "接近万向锁：物体稍微一转，θ₁ 和 θ₃ 就可能大幅跳变；试试上面的 1° 按钮。",
        "lock-far": "远离万向锁：欧拉角随物体平稳变化。",
        "lock-at-figure": "此姿态处于万向锁。",
        "lock-near-figure": "此姿态接近万向锁。",
        "lock-far-figure": "此姿态远离万向锁。",
        "per-axis": "每组角各自的三个单轴四元数按本顺序相乘，都得到 q 或 −q（二者是同一旋转）：",
        "family": "在万向锁处，解构成一个单参数族：任取 θ₃ = t，θ₁ 由上面的组合确定。族中另外两员：",
    },
    "en": {
        "title": "Euler angles from a quaternion",
        "sentence-gap": " ",
        "q-legend": "Orientation: a quaternion q = (w, x, y, z), scalar first, of any non-zero length",
        "q-w": "w (scalar part)",
        "q-x": "x component",
        "q-y": "y component",
        "q-z": "z component",
        "q-unit": "Any non-zero length will do; it is normalised first: q/|q| = {q}.",
        "input-q-empty": "Enter a number.",
        "input-q-range": "Each component must lie between {lo} and {hi}.",
        "refused-zero-quaternion": "The quaternion (0, 0, 0, 0) is no rotation: give at least one component that is not zero.",
        "turns": "Turn the object by 1° about a world axis:",
        "turn": "{sign}1° about {axis}",
        "figure-title": "The object in the quaternion's orientation (x red, y green, z blue) and the grey world axes; the circle bounds the arcball you drag",
        "drag-hint": "Drag the object to turn it (the camera stays put) and the four components follow; with the figure focused, the arrow keys turn it in steps.",
        "matrix-caption": "{R}, the rotation matrix of {q}",
        "solutions": "Euler angles recovered from R (solution 1 is scipy's)",
        "solution": "Solution",
        "solution-1": "Solution 1",
        "solution-2": "Solution 2",
        "theta-head": "θ{n} (about {axis})",
        "formulas": "For this sequence, the angles from R's entries:",
        "lock-formula": "Only {name} = {formula} = {value} is still determined; solution 1 does as scipy does and sets θ₃ = 0.",
        "distance": "The middle angle θ₂ lies {distance} from its singular angle {singular}.",
        "det": "Jacobian determinant det J = {name} = {value}.",
        "rate": "Turning the object at 1°/s about the worst axis moves the three angles at {rate}°/s together (the length of the rate vector θ̇), growing like 1/|{name}|.",
        "lock-at": "Gimbal lock: θ₂ sits at its singular angle, the first and third rotations turn about one line, and the solution is no longer unique.",
        "lock-near": "Close to the lock: the slightest turn of the object can make θ₁ and θ₃ jump; try the 1° buttons above.",
        "lock-far": "Far from the lock: the angles follow the object smoothly.",
        "lock-at-figure": "This orientation is at gimbal lock.",
        "lock-near-figure": "This orientation is close to gimbal lock.",
        "lock-far-figure": "This orientation is far from gimbal lock.",
        "per-axis": "Each triple's three per-axis quaternions, multiplied in this convention's order, give q or −q (the same rotation):",
        "family": "At the lock the solutions form a one-parameter family: pick any θ₃ = t and θ₁ follows from the combination above. Two more members:",
    },
}


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    return {**sequence_choices(t), "components": QUATERNION, "turns": TURNS, "family_thirds": FAMILY_THIRDS[1:]}
