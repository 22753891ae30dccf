"""Data of `conventions`: one orientation set as in frame-explorer, and each library's row: its
name for the convention, its three numbers in its call's order, and a program to copy."""
from widgets.conventions import LIBRARIES
from widgets.library_snippets import LANGUAGE
from hooks.markup import sequence_choices

NAME = "conventions"
# Each row's note: the same numbers under the library's name, or the orientation re-expressed.
# (scipy's and the others that can write every setting are never re-expressed; Unity always is.)
NOTES = {key: ("same",) for key in LIBRARIES} | {"threejs": ("same", "reexpressed"), "blender": ("same", "reexpressed"),
                                                "ros": ("same", "reexpressed"), "unity": ("reexpressed",)}
SAY_KEYS = tuple(f"{key}-{kind}" for key in LIBRARIES for kind in NOTES[key]) + ("row-lock", "row-no-lock")
# What each library is and the call its numbers go to, as the row's heading shows it.
LIBRARY_NAMES = {"scipy": "SciPy", "transforms3d": "transforms3d", "threejs": "three.js", "eigen": "Eigen",
                 "glm": "GLM", "blender": "Blender (mathutils)", "ros": "ROS tf2", "unity": "Unity",
                 "matlab": "MATLAB"}
CALLS = {"scipy": "Rotation.from_euler(seq, [a1, a2, a3])", "transforms3d": "euler2mat(ai, aj, ak, axes)",
         "threejs": "new Euler(x, y, z, order)", "eigen": "AngleAxisd(·) * AngleAxisd(·) * AngleAxisd(·)",
         "glm": "eulerAngleXYZ(t1, t2, t3) …", "blender": "Euler((x, y, z), order)",
         "ros": "tf2::Quaternion::setRPY(roll, pitch, yaw)", "unity": "Quaternion.Euler(x, y, z)",
         "matlab": "eul2rotm(eul, sequence)"}
LANGUAGE_NAMES = {"python": "Python", "javascript": "JavaScript (Node)", "cpp": "C++", "csharp": "C#",
                  "matlab": "MATLAB"}
STRINGS = {
    "zh": {
        "title": "同一个姿态，在各个库的约定里",
        "figure-title": "按所设姿态摆放的物体（红 x、绿 y、蓝 z）与灰色的世界坐标轴",
        "matrix-caption": "{R}：本页约定下的姿态（主动旋转，列向量，右手系）",
        "libraries": "同一个姿态在各个库中的写法",
        "convention": "约定：",
        "program": "程序（{language}）",
        "program-hint": "完整的程序：用这个库构造该姿态，逐行打印本页的 R（12 位小数）。",
        "row-lock": "这个姿态正处在该约定的万向锁上：第一、三个角只剩一个组合是确定的。",
        "row-no-lock": "",
        "scipy-same": "与上面的设置完全相同。",
        "transforms3d-same": "同样的三个角，只是约定的名字不同。",
        "threejs-same": "同一组角，按 x、y、z 的位置传入；外旋的顺序在 three.js 里写作反过来的内旋顺序。",
        "threejs-reexpressed": "three.js 没有经典欧拉角的顺序：这里用它的默认顺序 XYZ 重新表示同一个姿态。",
        "eigen-same": "内旋的顺序就是乘积的顺序；外旋时顺序和角都反过来。",
        "glm-same": "函数名里的字母就是内旋的顺序；外旋时顺序和角都反过来。",
        "blender-same": "同一组角，按 x、y、z 的位置传入；Blender 的顺序是外旋，内旋的顺序要反过来写。",
        "blender-reexpressed": "Blender 没有经典欧拉角的顺序：这里用它的默认顺序 XYZ（外旋）重新表示同一个姿态。",
        "ros-same": "同一组角：setRPY 就是绕固定轴的 x–y–z，也就是内旋的 z–y′–x″。",
        "ros-reexpressed": "setRPY 只有一种顺序（绕固定轴的 x–y–z）：这里是同一个姿态在这个顺序下的三个角。",
        "unity-reexpressed": "Unity 只有一种顺序，而且是左手系：这里是同一个姿态在它的坐标系和顺序下的三个角。",
        "matlab-same": "eul2rotm 是内旋；外旋时序列和角都反过来。旧版本（如 R2021a）只接受 ZYX、ZYZ、XYZ。",
    },
    "en": {
        "title": "One orientation in each library's convention",
        "figure-title": "The object in the orientation set (x red, y green, z blue) and the grey world axes",
        "matrix-caption": "{R}, the orientation in this page's terms (active, column vectors, right-handed)",
        "libraries": "The same orientation as each library writes it",
        "convention": "Convention:",
        "program": "Program ({language})",
        "program-hint": "A whole program: it builds this orientation with the library and prints this page's R row by row (12 decimals).",
        "row-lock": "This orientation sits at this convention's gimbal lock: of its first and third angles only one combination is determined.",
        "row-no-lock": "",
        "scipy-same": "Exactly the setting above.",
        "transforms3d-same": "The same three angles under another name for the convention.",
        "threejs-same": "The same angles, passed in the places of x, y and z; an extrinsic order is written in three.js as the reversed intrinsic one.",
        "threejs-reexpressed": "three.js has no proper Euler orders: the same orientation, re-expressed in its default order XYZ.",
        "eigen-same": "The product's order is the intrinsic order; an extrinsic one reverses the axes and the angles.",
        "glm-same": "The function's letters are the intrinsic order; an extrinsic one reverses the axes and the angles.",
        "blender-same": "The same angles, passed in the places of x, y and z; Blender's orders are extrinsic, so an intrinsic order is written reversed.",
        "blender-reexpressed": "Blender has no proper Euler orders: the same orientation, re-expressed in its default order XYZ (extrinsic).",
        "ros-same": "The same angles: setRPY is x–y–z about fixed axes, which is intrinsic z–y′–x″.",
        "ros-reexpressed": "setRPY has one order only (x–y–z about fixed axes): these are the same orientation's angles in it.",
        "unity-reexpressed": "Unity has one order only, and left-handed axes: these are the same orientation's angles in its axes and order.",
        "matlab-same": "eul2rotm is intrinsic; an extrinsic setting reverses the sequence and the angles. Older releases (R2021a, say) take only ZYX, ZYZ and XYZ.",
    },
}


def context(params: dict, data: dict, spec: dict, t: dict) -> dict:
    libraries = [{"key": key, "name": LIBRARY_NAMES[key], "call": CALLS[key], "language": LANGUAGE[key],
                  "language_name": LANGUAGE_NAMES[LANGUAGE[key]]} for key in LIBRARIES]
    return {**sequence_choices(t), "libraries": libraries}
