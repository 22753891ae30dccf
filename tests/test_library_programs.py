"""Each program the conventions widget shows, run whole by its own library: SciPy, transforms3d and
Blender's mathutils in CPython, three.js in Node, Eigen, GLM and tf2 compiled with g++. For random
orientations, every sequence and frame (hence every sequence each library supports) and each lock,
what a program prints must be scipy's matrix for the reader's setting, to 1e-9 (mathutils computes
in single precision: 1e-6). Also the libraries' behaviour the page states: their lock thresholds,
Eigen's round trip, transforms3d's refusal of nested lists under numpy 2."""
import contextlib
import io
import json
import math
import re
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.conftest import ROOT
from widgets import api
from widgets.rotations import PROPER_EULER, SEQUENCES

TOLERANCE = {"blender": 1e-6}
RNG = np.random.default_rng(20261223)


def lock_angle(order: str) -> float:
    return 0.0 if order in PROPER_EULER else 90.0


def locked_in(seq: str, middle: float, outer: float = 20.0) -> tuple:
    """Angles in `seq` (this page's order and frame) of an orientation at the lock of scipy's
    convention `middle[0]`: built there, then re-read in seq by scipy."""
    conv, at = middle
    e = Rotation.from_euler(conv, [outer, at, 0.0], degrees=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # seq may itself be at its lock
        return tuple(e.as_euler(seq, degrees=True))


def cases() -> list:
    """(label, params): each sequence and frame with random angles and at its lock, and
    orientations at the locks of the conventions that re-express (three.js's and Blender's XYZ,
    setRPY's, Unity's) reached from other settings."""
    out = []
    for order in SEQUENCES:
        for frame in ("intrinsic", "extrinsic"):
            a = RNG.uniform(-180.0, 180.0, 3)
            out.append((f"{order}-{frame}-random", {"order": order, "frame": frame, "a1": a[0], "a2": a[1], "a3": a[2]}))
            out.append((f"{order}-{frame}-lock", {"order": order, "frame": frame, "a1": a[0], "a2": lock_angle(order) * (1 if a[1] > 0 else -1), "a3": a[2]}))
    for label, conv, seq, frame in (("threejs-lock", "XYZ", "zxz", "intrinsic"), ("blender-lock", "xyz", "yzy", "extrinsic"),
                                    ("ros-lock", "xyz", "yxz", "intrinsic"), ("unity-lock", "YXZ", "zyx", "extrinsic")):
        scipy_seq = seq.upper() if frame == "intrinsic" else seq
        a = locked_in(scipy_seq, (conv, 90.0))
        out.append((label, {"order": seq, "frame": frame, "a1": a[0], "a2": a[1], "a3": a[2]}))
    return out


CASES = cases()


def expected(params: dict) -> np.ndarray:
    seq = params["order"].upper() if params["frame"] == "intrinsic" else params["order"]
    return Rotation.from_euler(seq, [params["a1"], params["a2"], params["a3"]], degrees=True).as_matrix()


def program(key: str, params: dict, lang: str = "en") -> str:
    return api.call("conventions", {k: float(v) if k.startswith("a") else v for k, v in params.items()})["snippets"][key][lang]


def printed(text: str) -> np.ndarray:
    rows = [line.split() for line in text.strip().splitlines()]
    assert len(rows) == 3 and all(len(r) == 3 for r in rows), text
    assert all(len(v.split(".")[1]) >= 9 for r in rows for v in r), text
    return np.array(rows, dtype=float)


def check(key: str, outputs: dict):
    bad = [label for label, params in CASES
           if not np.allclose(printed(outputs[label]), expected(params), atol=TOLERANCE.get(key, 1e-9), rtol=0)]
    assert not bad, (key, bad)


def need(tool: str, package: str):
    if not shutil.which(tool):
        pytest.fail(f"{tool} is missing: install Debian's {package} (.ci/run does)")


def need_header(path: str, package: str):
    if not Path(path).exists():
        pytest.fail(f"{path} is missing: install Debian's {package} (.ci/run does)")


@pytest.mark.parametrize("key", ["scipy", "transforms3d", "blender"])
@pytest.mark.parametrize("lang", ["zh", "en"])
def test_each_python_program_prints_the_matrix_with_its_own_library(key, lang):
    outputs = {}
    for label, params in CASES:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(program(key, params, lang), f"<{key} {label}>", "exec"), {"__name__": "__main__"})
        outputs[label] = out.getvalue()
    check(key, outputs)


def test_the_installed_mathutils_reads_order_strings():
    # Built without -D__LITTLE_ENDIAN__ (the Makefile's), mathutils 3.3.0 refuses every order.
    from mathutils import Euler
    assert [Euler((0.0, 0.0, 0.0), o).order for o in ("XYZ", "ZYX")] == ["XYZ", "ZYX"]


def test_each_threejs_program_prints_the_matrix_in_node(tmp_path):
    need("node", "nodejs")
    # Beside node_modules, so that `import "three"` resolves as it does in a reader's project.
    where = Path(ROOT / ".pytest_cache" / "threejs")
    where.mkdir(parents=True, exist_ok=True)
    outputs = {}
    for n, (label, params) in enumerate(CASES):
        path = where / f"case{n}.mjs"
        path.write_text(program("threejs", params), encoding="utf-8")
        outputs[label] = subprocess.run(["node", str(path)], capture_output=True, text=True, check=True).stdout
    check("threejs", outputs)


def compile_all(key: str, tmp_path: Path, extra: str = "") -> dict:
    """Every case's program for `key` in one translation unit (each main renamed by the
    preprocessor, the text otherwise untouched), compiled once and run; its output per case."""
    need("g++", "g++")
    parts = []
    for n, (label, params) in enumerate(CASES):
        parts += [f"#define main case{n}", program(key, params), "#undef main"]
    calls = "\n".join(f'  case{n}(); std::printf("--\\n");' for n in range(len(CASES)))
    source = tmp_path / f"{key}.cpp"
    source.write_text("\n".join(parts) + f"\n#include <cstdio>\n{extra}\nint main() {{\n{calls}\n}}\n", encoding="utf-8")
    binary = tmp_path / key
    subprocess.run(["g++", "-std=c++17", "-O1", "-I/usr/include/eigen3", str(source), "-o", str(binary)], check=True)
    chunks = subprocess.run([str(binary)], capture_output=True, text=True, check=True).stdout.split("--\n")
    return {label: chunks[n] for n, (label, _) in enumerate(CASES)}


@pytest.mark.parametrize("key, header, package", [
    ("eigen", "/usr/include/eigen3/Eigen/Geometry", "libeigen3-dev"),
    ("glm", "/usr/include/glm/gtx/euler_angles.hpp", "libglm-dev"),
    ("ros", "/usr/include/tf2/LinearMath/Quaternion.h", "libtf2-dev"),
])
def test_each_cpp_program_prints_the_matrix_compiled_against_its_library(key, header, package, tmp_path):
    need_header(header, package)
    check(key, compile_all(key, tmp_path))


def test_eigens_round_trip_gives_the_other_triple_the_page_names(tmp_path):
    # Intrinsic z-y′-x″ (−30°, 20°, 10°): the other solution is (a1 + 180°, 180° − a2, a3 + 180°)
    # wrapped, (150°, 160°, −170°), and Eigen keeps its first angle in [0°, 180°].
    need_header("/usr/include/eigen3/Eigen/Geometry", "libeigen3-dev")
    source = tmp_path / "round.cpp"
    source.write_text("""#include <cstdio>
#include <Eigen/Geometry>
int main() {
  using namespace Eigen;
  const double d = EIGEN_PI / 180.0;
  const Matrix3d R = (AngleAxisd(-30 * d, Vector3d::UnitZ()) * AngleAxisd(20 * d, Vector3d::UnitY())
                      * AngleAxisd(10 * d, Vector3d::UnitX())).toRotationMatrix();
  const Vector3d e = R.eulerAngles(2, 1, 0) / d;
  std::printf("%.9f %.9f %.9f\\n", e[0], e[1], e[2]);
}
""", encoding="utf-8")
    subprocess.run(["g++", "-std=c++17", "-I/usr/include/eigen3", str(source), "-o", str(tmp_path / "round")], check=True)
    got = [float(v) for v in subprocess.run([str(tmp_path / "round")], capture_output=True, text=True, check=True).stdout.split()]
    assert np.allclose(got, [150.0, 160.0, -170.0], atol=1e-9)


def scipy_locked(middle_offset_rad: float) -> tuple:
    e = Rotation.from_euler("XYZ", [0.3, math.pi / 2 - middle_offset_rad, 0.4])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        angles = e.as_euler("XYZ")
    return any("Gimbal lock detected" in str(w.message) for w in caught), angles[2]


def test_scipy_treats_a_middle_angle_within_1e_7_rad_of_the_lock_as_locked():
    assert scipy_locked(0.5e-7) == (True, 0.0)
    warned, third = scipy_locked(2e-7)
    assert not warned and third != 0.0


def test_threejs_takes_its_lock_branch_within_0_026_degrees_of_90(tmp_path):
    need("node", "nodejs")
    where = Path(ROOT / ".pytest_cache" / "threejs")
    where.mkdir(parents=True, exist_ok=True)
    script = where / "threshold.mjs"
    # |m13| = cos(δ) for y = 90° − δ: the branch changes where cos δ = 0.9999999, δ ≈ 0.02562°.
    script.write_text("""import { Euler, MathUtils, Matrix4 } from "three";
for (const delta of [0.0250, 0.0262]) {
  const m = new Matrix4().makeRotationFromEuler(new Euler(0.3, MathUtils.degToRad(90 - delta), 0.4, "XYZ"));
  const e = new Euler().setFromRotationMatrix(m, "XYZ");
  console.log(delta, e.z);
}
""", encoding="utf-8")
    lines = subprocess.run(["node", str(script)], capture_output=True, text=True, check=True).stdout.split("\n")
    z = {float(a): float(b) for a, b in (line.split() for line in lines if line)}
    assert z[0.025] == 0.0 and abs(z[0.0262] - 0.4) < 1e-3
    assert math.degrees(math.acos(0.9999999)) == pytest.approx(0.0256, abs=1e-4)


def test_transforms3d_zeroes_the_third_angle_for_fixed_axes_and_the_first_for_moving_ones():
    from transforms3d.euler import euler2mat, mat2euler
    # At y = π/2 the cosine of the middle angle is ~6e-17: the lock branch, in either frame.
    assert mat2euler(euler2mat(0.1, math.pi / 2, 0.3, "rxyz"), "rxyz")[0] == 0.0
    assert mat2euler(euler2mat(0.1, math.pi / 2, 0.3, "sxyz"), "sxyz")[2] == 0.0
    near = euler2mat(0.1, math.pi / 2 - 1e-13, 0.3, "rxyz")  # cos ~1e-13 > 4 eps: the general branch
    assert mat2euler(near, "rxyz")[0] != 0.0
    assert 4 * np.finfo(float).eps == pytest.approx(8.9e-16, rel=1e-2)


def test_transforms3d_refuses_nested_lists_under_numpy_2():
    from transforms3d.euler import euler2mat, mat2euler
    with pytest.raises(ValueError, match="Unable to avoid copy"):
        mat2euler(euler2mat(0.1, 0.2, 0.3).tolist())


def test_the_versions_the_page_names_are_the_ones_tested_here():
    from importlib.metadata import version
    glm = Path("/usr/include/glm/detail/setup.hpp").read_text()
    eigen = Path("/usr/include/eigen3/Eigen/src/Core/util/Macros.h").read_text()
    installed = {
        "SciPy": version("scipy"), "transforms3d": version("transforms3d"), "mathutils": version("mathutils"),
        "three.js": json.loads((ROOT / "node_modules" / "three" / "package.json").read_text())["version"],
        "Eigen": ".".join(re.search(rf"#define EIGEN_{p}_VERSION (\d+)", eigen)[1] for p in ("WORLD", "MAJOR", "MINOR")),
        "GLM": ".".join(re.search(rf"#define GLM_VERSION_{p}\s+(\d+)", glm)[1] for p in ("MAJOR", "MINOR", "PATCH", "REVISION")),
        "tf2": subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libtf2-dev"], capture_output=True, text=True,
                              check=True).stdout.split("-")[0],
    }
    for lang in ("zh", "en"):
        page = (ROOT / "docs" / f"conventions.{lang}.md").read_text(encoding="utf-8")
        assert [f"{name} {v}" for name, v in installed.items() if f"{name} {v}" not in page] == [], lang
