"""Data of `interpolation`: two keyframes as x-y′-z″ angles, the time t, and the object moved
by linear angles and by slerp side by side, with the paths of its axes and how far each turns."""
from widgets.interpolation import PRESETS

NAME = "interpolation"
STRINGS = {
    "zh": {
        "legend": "图例：",
        "legend-x": "物体 x 轴端点的路径",
        "legend-y": "物体 y 轴端点的路径",
        "legend-z": "物体 z 轴端点的路径",
        "legend-back": "虚线、淡色：在球的背面",
        "title": "逐角线性插值与 slerp",
        "sentence-gap": "",
        "angle-label": "θ{n}：{axis}",
        "axis-label": "绕 {axis} 轴",
        "start": "起始关键帧（内旋 x-y′-z″，单位：度）",
        "end": "结束关键帧（内旋 x-y′-z″，单位：度）",
        "t-label": "时间 t（0 到 1）",
        "t-valuetext": "t = {value}",
        "input-t-empty": "请输入 0 到 1 之间的时间 t。",
        "input-t-range": "时间 t 必须在 {lo} 到 {hi} 之间。",
        "presets": "预设的关键帧：",
        "preset-plain": "普通的一对",
        "preset-near-lock": "两帧都接近 θ2 = 90°",
        "preset-across-lock": "从万向锁附近绕过",
        "now": "t = {t} 时，线性插值的角度为 ({a1}, {a2}, {a3})。",
        "turns": "两个关键帧相距 {geodesic}（测地线角，即最短的转法）。在 t 从 0 到 1 的过程中，slerp 共转过 {slerp}，对角度线性插值的路径共转过 {lin}。",
        "lin-title": "对三个角分别线性插值：t 时刻的物体（红 x、绿 y、蓝 z），以及三根物体轴的端点在单位球面上走过的路径",
        "slerp-title": "球面线性插值（slerp）：t 时刻的物体（红 x、绿 y、蓝 z），以及三根物体轴的端点在单位球面上走过的路径",
        "lin-caption": "线性插值角度",
        "slerp-caption": "球面线性插值（slerp）",
        "lin-turn": "这条路径总共转过 {turn}。",
        "slerp-turn": "这条路径总共转过 {turn}，正是两帧之间的测地线角。",
        "euler-matrix": "{E}：角度线性插值",
        "slerp-matrix": "{E}：slerp",
    },
    "en": {
        "legend": "Legend:",
        "legend-x": "path of the body x axis's tip",
        "legend-y": "path of the body y axis's tip",
        "legend-z": "path of the body z axis's tip",
        "legend-back": "dashed and faint: behind the sphere",
        "title": "Angles interpolated one by one against slerp",
        "sentence-gap": " ",
        "angle-label": "θ{n}: {axis}",
        "axis-label": "about {axis}",
        "start": "Start keyframe (intrinsic x-y′-z″, in degrees)",
        "end": "End keyframe (intrinsic x-y′-z″, in degrees)",
        "t-label": "Time t (0 to 1)",
        "t-valuetext": "t = {value}",
        "input-t-empty": "Enter a time t between 0 and 1.",
        "input-t-range": "The time t must lie between {lo} and {hi}.",
        "presets": "Preset keyframes:",
        "preset-plain": "An ordinary pair",
        "preset-near-lock": "Both near θ2 = 90°",
        "preset-across-lock": "Skirting the lock",
        "now": "At t = {t} the linearly interpolated angles are ({a1}, {a2}, {a3}).",
        "turns": "The keyframes lie {geodesic} apart (the geodesic angle, the shortest way round). As t runs from 0 to 1, slerp turns {slerp} in all, and the linear path of the angles turns {lin}.",
        "lin-title": "Each angle interpolated linearly: the object at time t (x red, y green, z blue) and the paths its three body axes' tips trace on the unit sphere",
        "slerp-title": "Spherical linear interpolation (slerp): the object at time t (x red, y green, z blue) and the paths its three body axes' tips trace on the unit sphere",
        "lin-caption": "Angles linear",
        "slerp-caption": "Slerp",
        "lin-turn": "This path turns {turn} in all.",
        "slerp-turn": "This path turns {turn} in all, the geodesic angle between the keyframes.",
        "euler-matrix": "{E}, angles linear",
        "slerp-matrix": "{E}, slerp",
    },
}
SAY_KEYS = ("t-valuetext", "input-t-empty", "input-t-range")


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    presets = [(key, {**{f"s{n + 1}": s[n] for n in range(3)}, **{f"e{n + 1}": e[n] for n in range(3)}})
               for key, (s, e) in PRESETS.items()]
    return {"presets": presets}
