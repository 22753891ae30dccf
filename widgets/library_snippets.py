"""The programs of the `conventions` widget: one per library, whole, that builds the orientation
with that library's own call and prints this site's matrix (active, column vectors,
right-handed) row by row, 12 decimals (Unity's floats: 9). One text per page language: only the
comments differ. tests/test_library_programs.py runs each one that can run here."""

LANGS = ("zh", "en")
# The language of each library's program: the value of its <code data-code=…>.
LANGUAGE = {"scipy": "python", "transforms3d": "python", "blender": "python", "threejs": "javascript",
            "eigen": "cpp", "glm": "cpp", "ros": "cpp", "unity": "csharp", "matlab": "matlab"}

COMMENTS = {
    "zh": {
        "scipy": "# scipy：大写序列是内旋，小写是外旋；三个角按施加的顺序给出。",
        "transforms3d": "# transforms3d：axes 的首字母 r 表示绕转动后的轴（内旋），s 表示绕固定轴（外旋）；角度用弧度。",
        "blender": "# Blender 的 mathutils：'XYZ' 是绕固定轴依次转 x、y、z（外旋）；三个数总按 x、y、z 给出；单精度。",
        "threejs": "// three.js：Euler 的顺序是内旋，只有 6 种 Tait–Bryan 顺序；三个数总按 x、y、z 给出，弧度。",
        "threejs-matrix": "// elements 按列存放",
        "eigen": "// Eigen：AngleAxisd 的乘积从左到右就是内旋的顺序；R.eulerAngles(i, j, k) 反求时第一个角落在 [0, π]。",
        "glm": "// glm：eulerAngleXYZ(t1, t2, t3) = Rx(t1) Ry(t2) Rz(t3)，即内旋；矩阵按列存放，m[列][行]。",
        "ros": "// ROS tf2：setRPY(roll, pitch, yaw) 依次绕固定的 x、y、z 轴转动，即 Rz(yaw) Ry(pitch) Rx(roll)。",
        "unity": "// Unity：Quaternion.Euler(x, y, z) 绕固定轴先转 z、再转 x、最后转 y；坐标系是左手系（z 朝前）。",
        "unity-mirror": "// 本页的 z 轴是 Unity 的 −z 轴：R = P m P，P = diag(1, 1, −1)。",
        "matlab": "% MATLAB 的 eul2rotm（Robotics System Toolbox）：内旋，角按序列顺序给出，弧度。",
        "matlab-passive": "% 注意：angle2dcm（Aerospace Toolbox）返回的是被动的方向余弦矩阵，即这里 R 的转置。",
    },
    "en": {
        "scipy": "# scipy: an upper-case sequence is intrinsic, lower case extrinsic; the angles in the order applied.",
        "transforms3d": "# transforms3d: axes starting with r turn about moved axes (intrinsic), with s about fixed ones (extrinsic); radians.",
        "blender": "# Blender's mathutils: 'XYZ' turns about the fixed x, then y, then z (extrinsic); the numbers always x, y, z; single precision.",
        "threejs": "// three.js: an Euler order is intrinsic, Tait–Bryan orders only; the numbers always x, y, z, in radians.",
        "threejs-matrix": "// elements are stored column by column",
        "eigen": "// Eigen: a product of AngleAxisd, left to right, is the intrinsic order; R.eulerAngles(i, j, k) gives back a first angle in [0, π].",
        "glm": "// glm: eulerAngleXYZ(t1, t2, t3) = Rx(t1) Ry(t2) Rz(t3), intrinsic; matrices are column-major, m[column][row].",
        "ros": "// ROS tf2: setRPY(roll, pitch, yaw) turns about the fixed x, y and z in turn: Rz(yaw) Ry(pitch) Rx(roll).",
        "unity": "// Unity: Quaternion.Euler(x, y, z) turns about fixed axes, z first, then x, then y; its axes are left-handed (z forward).",
        "unity-mirror": "// This page's z is Unity's -z: R = P m P with P = diag(1, 1, -1).",
        "matlab": "% MATLAB's eul2rotm (Robotics System Toolbox): intrinsic, the angles in sequence order, radians.",
        "matlab-passive": "% Beware: angle2dcm (Aerospace Toolbox) returns the passive direction cosine matrix, the transpose of this R.",
    },
}

PY_PRINT = ['for row in R:', '    print(" ".join(f"{v:.12f}" for v in row))']
CPP_ROWS = '  for (int i = 0; i < 3; ++i) std::printf("%.12f %.12f %.12f\\n", {}, {}, {});'


def number(value: float) -> str:
    """A number to 10 decimals, trailing zeros dropped (30.0, -125.5, 1.0329959461), never '-0.0'.
    10⁻¹⁰° moves no entry of R by 10⁻¹¹; and a re-expressed angle, which CPython and Pyodide may
    compute one bit apart, prints the same in both."""
    text = f"{float(value):.10f}".rstrip("0")
    text = text + "0" if text.endswith(".") else text
    return "0.0" if float(text) == 0.0 else text


def _scipy(row, c):
    return [c["scipy"], "from scipy.spatial.transform import Rotation", "",
            f'R = Rotation.from_euler("{row.convention}", [{", ".join(map(number, row.angles))}], degrees=True).as_matrix()',
            *PY_PRINT]


def _transforms3d(row, c):
    return [c["transforms3d"], "import numpy as np", "from transforms3d.euler import euler2mat", "",
            f'R = euler2mat(*np.radians([{", ".join(map(number, row.angles))}]), axes="{row.convention}")',
            *PY_PRINT]


def _blender(row, c):
    return [c["blender"], "from math import radians", "from mathutils import Euler", "",
            f'R = Euler([radians(a) for a in ({", ".join(map(number, row.angles))})], "{row.convention}").to_matrix()',
            *PY_PRINT]


def _threejs(row, c):
    args = ", ".join(f"MathUtils.degToRad({number(a)})" for a in row.angles)
    return [c["threejs"], 'import { Euler, MathUtils, Matrix4 } from "three";', "",
            f'const e = new Euler({args}, "{row.convention}");',
            f"const m = new Matrix4().makeRotationFromEuler(e).elements; {c['threejs-matrix']}",
            "for (let i = 0; i < 3; i++) {",
            '  console.log([0, 1, 2].map((j) => m[4 * j + i].toFixed(12)).join(" "));', "}"]


def _eigen(row, c):
    factors = [f"AngleAxisd({number(a)} * d, Vector3d::Unit{axis.upper()}())" for axis, a in zip(row.seq, row.angles)]
    return [c["eigen"], "#include <cstdio>", "#include <Eigen/Geometry>", "", "int main() {",
            "  using namespace Eigen;", "  const double d = EIGEN_PI / 180.0;",
            f"  const Matrix3d R = ({factors[0]}", f"                    * {factors[1]}",
            f"                    * {factors[2]}).toRotationMatrix();",
            CPP_ROWS.format("R(i, 0)", "R(i, 1)", "R(i, 2)"), "  return 0;", "}"]


def _glm(row, c):
    args = ", ".join(f"glm::radians({number(a)})" for a in row.angles)
    return [c["glm"], "#include <cstdio>", "#define GLM_ENABLE_EXPERIMENTAL", "#include <glm/gtx/euler_angles.hpp>", "",
            "int main() {", f"  const glm::dmat4 m = glm::{row.convention}({args});",
            CPP_ROWS.format("m[0][i]", "m[1][i]", "m[2][i]"), "  return 0;", "}"]


def _ros(row, c):
    args = ", ".join(f"{number(a)} * d" for a in row.angles)
    return [c["ros"], "#include <cmath>", "#include <cstdio>", "#include <tf2/LinearMath/Matrix3x3.h>",
            "#include <tf2/LinearMath/Quaternion.h>", "", "int main() {", "  const double d = std::acos(-1.0) / 180.0;",
            "  tf2::Quaternion q;", f"  q.setRPY({args});", "  const tf2::Matrix3x3 R(q);",
            CPP_ROWS.format("R[i][0]", "R[i][1]", "R[i][2]"), "  return 0;", "}"]


def _unity(row, c):
    args = ", ".join(f"{number(a)}f" for a in row.angles)
    cells = " ".join(f"{{p[i] * m[i, {j}] * p[{j}]:F9}}" for j in range(3))
    return [c["unity"], "using UnityEngine;", "", "public class PrintRotation : MonoBehaviour", "{",
            "    void Start()", "    {", f"        Matrix4x4 m = Matrix4x4.Rotate(Quaternion.Euler({args}));",
            f"        {c['unity-mirror']}", "        float[] p = { 1f, 1f, -1f };",
            "        for (int i = 0; i < 3; i++)", f'            Debug.Log($"{cells}");', "    }", "}"]


def _matlab(row, c):
    return [c["matlab"], c["matlab-passive"],
            f'R = eul2rotm(deg2rad([{" ".join(map(number, row.angles))}]), "{row.convention}");',
            'fprintf("%.12f %.12f %.12f\\n", R.\');']


BUILDERS = {"scipy": _scipy, "transforms3d": _transforms3d, "blender": _blender, "threejs": _threejs,
            "eigen": _eigen, "glm": _glm, "ros": _ros, "unity": _unity, "matlab": _matlab}


def program(library: str, row) -> dict:
    """The library's whole program for `row` (widgets.conventions.Row), in each page language."""
    return {lang: "\n".join(BUILDERS[library](row, COMMENTS[lang])) + "\n" for lang in LANGS}
