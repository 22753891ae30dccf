"""The "Python" snippet of each widget: run as a script, it computes what the widget shows."""
import ast
import re
import contextlib
import io
import warnings

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st
from scipy.spatial.transform import Rotation, Slerp

from widgets import api, quaternion, recovery, snippets
from widgets.conventions import LIBRARIES
from widgets.gimbals import SNAP_DEG
from widgets.rotations import SEQUENCES

angles = st.floats(-180.0, 180.0, allow_nan=False)
# Near the lock too, where the gimbal widgets snap the middle angle to ±90°.
gimbal_angles = st.one_of(angles, st.floats(88.0, 92.0), st.floats(-92.0, -88.0), st.sampled_from((90.0, -90.0)))
START = {"order": "xyz", "frame": "intrinsic", "a1": 30.0, "a2": 90.0, "a3": 20.0}


def run(script: str) -> tuple:
    """The script's variables and what it printed, run as a fresh module would be."""
    namespace, out = {"__name__": "__main__"}, io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(script, "<snippet>", "exec"), namespace)
    return namespace, out.getvalue()


def numbers(printed: str) -> list:
    """The numbers a script printed, as written: numpy's brackets dropped. Written as the page
    writes them (four decimals, no -0, no exponent), the matrices' are the page's cells."""
    words = printed.replace("[", " ").replace("]", " ").split()
    assert all(re.fullmatch(r"-?\d+\.\d{4}", w) and w != "-0.0000" for w in words), printed
    return words


def imported(script: str) -> set:
    found = set()
    for node in ast.walk(ast.parse(script)):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            found.add(node.module)
    return found


def shown(cells: list) -> np.ndarray:
    return np.array([float(c) for c in cells]).reshape(3, 3)


@settings(max_examples=60)
@given(order=st.sampled_from(SEQUENCES), frame=st.sampled_from(("intrinsic", "extrinsic")),
       a1=angles, a2=angles, a3=angles)
def test_frame_explorer_snippet_computes_E_as_scipy_and_the_widget_do(order, frame, a1, a2, a3):
    params = {**START, "order": order, "frame": frame, "a1": a1, "a2": a2, "a3": a3}
    data = api.call("frame-explorer", params)
    seq = order.upper() if frame == "intrinsic" else order  # scipy: upper case is intrinsic
    oracle = Rotation.from_euler(seq, [a1, a2, a3], degrees=True).as_matrix()
    for lang, script in data["code"]["python"].items():
        ns, printed = run(script)
        assert isinstance(ns["E"], np.ndarray) and ns["E"].shape == (3, 3), lang
        assert np.abs(ns["E"] - oracle).max() <= 1e-12, lang
        for i, (axis, angle) in enumerate(zip(order, (a1, a2, a3))):
            single = Rotation.from_euler(axis, angle, degrees=True).as_matrix()
            assert np.abs(ns[f"R{i + 1}"] - single).max() <= 1e-12, (lang, i)
            assert np.abs(ns[f"R{i + 1}"] - shown(data["matrices"][f"R{i + 1}"])).max() <= 5e-5 + 1e-12
        assert np.abs(ns["E"] - shown(data["matrices"]["E"])).max() <= 5e-5 + 1e-12, lang
        assert numbers(printed) == data["matrices"]["E"], lang
        assert (ns["a1"], ns["a2"], ns["a3"]) == (a1, a2, a3), "the live values, unrounded"


def test_the_snippet_uses_numpy_and_scipy_only_and_the_right_sequence_string():
    for frame, seq in (("intrinsic", '"ZYX"'), ("extrinsic", '"zyx"')):
        for lang, script in api.call("frame-explorer", {"order": "zyx", "frame": frame})["code"]["python"].items():
            assert imported(script) == {"numpy", "scipy.spatial.transform"}, lang
            assert f"Rotation.from_euler({seq}, [a1, a2, a3], degrees=True)" in script, lang
            assert ("E = R1 @ R2 @ R3" if frame == "intrinsic" else "E = R3 @ R2 @ R1") in script


@pytest.mark.parametrize("frame, zh, en", [("intrinsic", "内旋", "intrinsic"), ("extrinsic", "外旋", "extrinsic")])
def test_the_frame_explorer_snippet_opens_with_the_order_and_frame_it_computes(frame, zh, en):
    scripts = api.call("frame-explorer", {"order": "zyx", "frame": frame})["code"]["python"]
    assert f"# 旋转顺序 z–y–x，{zh}；" in scripts["zh"]
    assert f"# Order z–y–x, {en}; " in scripts["en"]


@pytest.mark.parametrize("frame, zh, en", [("intrinsic", "内旋", "intrinsic"), ("extrinsic", "外旋", "extrinsic")])
def test_the_euler_recovery_snippet_says_what_it_recovers_and_defines_no_rotation_helper(frame, zh, en):
    scripts = api.call("euler-recovery", {"order": "zxz", "frame": frame})["code"]["python"]
    assert f"# 由四元数求欧拉角：顺序 z–x–z，{zh}。" in scripts["zh"]
    assert f"# Euler angles from a quaternion: order z–x–z, {en}. " in scripts["en"]
    assert "# 页面上的四元数分量，未经舍入。" in scripts["zh"]
    assert "# The quaternion's components on the page, unrounded." in scripts["en"]
    assert all("def " not in script for script in scripts.values()), "scipy does it all: no R() to define"


@pytest.mark.parametrize("theta, beta, notes", [
    (89.0, 20.0, ["The slider reads 89.0, within 1.5° of ±90, so the widget snaps it to 90.0, as here."]),
    (45.0, -91.0, ["The slider reads -91.0, within 1.5° of ±90, so the widget snaps it to -90.0, as here."]),
    (45.0, 20.0, []),
])
def test_the_fourth_gimbal_snippet_notes_each_angle_it_snapped_and_only_those(theta, beta, notes):
    script = api.call("fourth-gimbal", {"theta": theta, "beta": beta})["code"]["python"]["en"]
    assert [line[2:] for line in script.splitlines() if line.startswith("# The slider reads")] == notes


@pytest.mark.parametrize("widget, middle", [("gimbal-lock-lab", "theta"), ("extrinsic-lock", "a2")])
@pytest.mark.parametrize("value, notes", [
    (89.0, ["The slider reads 89.0, within 1.5° of ±90, so the widget snaps it to 90.0, as here."]),
    (45.0, []),
])
def test_the_locking_snippets_note_a_snapped_middle_angle_and_only_then(widget, middle, value, notes):
    script = api.call(widget, {middle: value})["code"]["python"]["en"]
    assert [line[2:] for line in script.splitlines() if line.startswith("# The slider reads")] == notes


@pytest.mark.parametrize("step", [0, 1, 2])
def test_the_composition_stepper_snippet_names_its_step(step):
    scripts = api.call("composition-stepper", {"step": step})["code"]["python"]
    assert f"；第 {step} 步，进度 t。" in scripts["zh"] and f"; step {step}, progress t." in scripts["en"]


def test_both_languages_hold_the_same_code_and_differ_only_in_comments():
    def code(script):
        """The program without its comments and docstrings."""
        tree = ast.parse(script)
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef) and isinstance(node.body[0], ast.Expr):
                node.body = node.body[1:]
        return ast.dump(tree)
    texts = api.call("frame-explorer", START)["code"]["python"]
    assert set(texts) == {"zh", "en"}
    assert code(texts["zh"]) == code(texts["en"])
    assert any("\u4e00" <= ch <= "\u9fff" for ch in texts["zh"])
    assert not any("\u4e00" <= ch <= "\u9fff" for ch in texts["en"])


def euler(seq: str, *degrees) -> np.ndarray:
    """scipy's matrix for `seq` (one angle per axis; a single axis takes a scalar, not a stack)."""
    return Rotation.from_euler(seq, degrees if len(degrees) > 1 else degrees[0], degrees=True).as_matrix()


def locked(deg: float) -> float:
    """The article's lock snap: ±90° when within SNAP_DEG of it."""
    return next((lock for lock in (90.0, -90.0) if abs(deg - lock) < SNAP_DEG), deg)


def sign(middle: float) -> int:
    return 1 if middle >= 0 else -1


def commutativity(p):
    xz, zx = euler("XZ", p["theta"], p["phi"]), euler("ZX", p["phi"], p["theta"])
    return {"RxRz": xz, "RzRx": zx, "diff": xz - zx}


def gimbal_lock_lab(p):
    t = locked(p["theta"])
    return {"E": euler("XYZ", p["alpha"], t, p["beta"]), "collapsed": euler("XY", p["alpha"] + sign(t) * p["beta"], t)}


def extrinsic_lock(p):
    a2 = locked(p["a2"])
    return {"E": euler("zyx", p["a1"], a2, p["a3"]), "collapsed": euler("XY", p["a3"] + sign(a2) * p["a1"], a2)}


def fourth_gimbal(p):
    t, b = locked(p["theta"]), locked(p["beta"])
    return {"E4": euler("XYZ", p["alpha"], t, b) @ euler("x", p["gamma"]),
            "collapsed": euler("XYX", p["alpha"] + sign(t) * b, t, p["gamma"])}


def conjugation(p):
    y_prime = euler("x", p["alpha"])[:, 1]
    about = Rotation.from_rotvec(np.radians(p["beta"]) * y_prime).as_matrix()
    return {"rodrigues": about, "conjugate": about, "RypRx": about @ euler("x", p["alpha"]),
            "RxRy": euler("XY", p["alpha"], p["beta"])}


def composition_stepper(p):
    a1, a2, t, n = p["a1"], p["a2"], p["t"], int(p["step"])
    now = {0: (np.eye(3), np.eye(3)), 1: (euler("x", t * a1),) * 2,
           2: (euler("xy", a1, t * a2), euler("XY", a1, t * a2))}[n]  # world y after x; body y′ after x
    return {"Eext": now[0], "Eint": now[1], "Eint-xy": euler("XY", a1, a2), "Eext-yx": euler("XY", a1, a2)}


def euler_recovery(p):
    return {"R": Rotation.from_quat([p["qx"], p["qy"], p["qz"], p["qw"]]).as_matrix()}


def interpolation(p):
    start, end = [p[f"s{n}"] for n in (1, 2, 3)], [p[f"e{n}"] for n in (1, 2, 3)]
    keys = Rotation.from_euler("XYZ", [start, end], degrees=True)
    return {"euler": euler("XYZ", *np.add(start, p["t"] * np.subtract(end, start))),
            "slerp": Slerp([0, 1], keys)([p["t"]]).as_matrix()[0]}


def lock_flight(p):
    start, omega = [p[f"s{n}"] for n in (1, 2, 3)], [p[f"w{n}"] for n in (1, 2, 3)]
    turned = Rotation.from_rotvec(p["t"] * np.asarray(omega), degrees=True) * Rotation.from_euler("XYZ", start, degrees=True)
    return {"E": turned.as_matrix()}


rate = st.floats(-90.0, 90.0)
# Runs whose time shown is off the lock (there scipy warns, and the rates are not defined).
lock_flights = st.fixed_dictionaries({"s1": angles, "s2": st.floats(-90.0, 90.0), "s3": angles, "w1": rate, "w2": rate,
                                      "w3": rate, "t": st.floats(0.0, 10.0)}).filter(
    lambda p: abs(lock_flight(p)["E"][0, 2]) < 0.9999)
component = st.floats(-1.0, 1.0, allow_nan=False)
# Quaternions off the lock of x-y′-z″ (there scipy warns, which the test's strictness turns into an error).
quaternions = st.fixed_dictionaries({"qw": component, "qx": component, "qy": component, "qz": component}).filter(
    lambda p: np.hypot.reduce(list(p.values())) > 0.1
    and abs(euler_recovery(p)["R"][0, 2]) < 0.999)

# Each widget that shows matrices: its parameters drawn at random, and scipy's matrices for them.
ORACLES = {
    "commutativity": (st.fixed_dictionaries({"theta": angles, "phi": angles}), commutativity),
    "gimbal-lock-lab": (st.fixed_dictionaries({"alpha": angles, "theta": gimbal_angles, "beta": angles}),
                        gimbal_lock_lab),
    "extrinsic-lock": (st.fixed_dictionaries({"a1": angles, "a2": gimbal_angles, "a3": angles}), extrinsic_lock),
    "fourth-gimbal": (st.fixed_dictionaries({"alpha": angles, "theta": gimbal_angles, "beta": gimbal_angles,
                                             "gamma": angles}), fourth_gimbal),
    "conjugation": (st.fixed_dictionaries({"alpha": angles, "beta": angles}), conjugation),
    "composition-stepper": (st.fixed_dictionaries({"a1": angles, "a2": angles, "step": st.sampled_from((0.0, 1.0, 2.0)),
                                                   "t": st.floats(0.0, 1.0)}), composition_stepper),
    "euler-recovery": (quaternions, euler_recovery),
    "interpolation": (st.fixed_dictionaries({**{f"{k}{n}": angles for k in "se" for n in (1, 2, 3)},
                                             "t": st.floats(0.0, 1.0)}), interpolation),
    "lock-flight": (lock_flights, lock_flight),
}


def test_every_widget_that_shows_matrices_has_a_snippet():
    with_matrices = {name for name in api.WIDGETS if api.call(name, {}).get("matrices")}
    # conventions has a program per library instead, run by tests/test_library_programs.py.
    assert with_matrices == set(ORACLES) | {"frame-explorer", "conventions"}
    assert all("code" in api.call(name, {}) for name in with_matrices - {"conventions"})
    assert "code" not in api.call("conventions", {}) and set(api.call("conventions", {})["snippets"]) == set(LIBRARIES)


@pytest.mark.parametrize("name", sorted(ORACLES))
def test_each_snippet_computes_the_widgets_matrices_as_scipy_does(name):
    strategy, oracle = ORACLES[name]

    @settings(max_examples=25)
    @given(params=strategy)
    def check(params):
        data = api.call(name, params)
        expected = oracle(params)
        assert set(expected) == set(data["matrices"])
        for lang, script in data["code"]["python"].items():
            assert imported(script) <= {"numpy", "scipy.spatial.transform"}, lang
            ns, printed = run(script)
            for matrix, want in expected.items():
                got = ns[matrix.replace("-", "_")]
                assert np.abs(got - want).max() <= 1e-12, (lang, matrix)
                assert np.abs(got - shown(data["matrices"][matrix])).max() <= 5e-5 + 1e-12, (lang, matrix)
                assert " ".join(data["matrices"][matrix]) in " ".join(numbers(printed)), (lang, matrix)

    check()


def wrapped(deg):
    return (np.asarray(deg) + 180.0) % 360.0 - 180.0


@settings(max_examples=80)
@example(q=[0.0, 0.0, 1.0, 2.5050760253406863e-08], order="yxy", frame="intrinsic")  # 5e-8 rad from the lock
@given(q=st.one_of(
           st.lists(st.floats(-2.0, 2.0), min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 1e-3),
           # At the lock: the middle angle at its singular value.
           st.tuples(st.floats(-180, 180), st.floats(-180, 180)).map(
               lambda a: list(np.roll(Rotation.from_euler("XYZ", [a[0], 90.0, a[1]], degrees=True).as_quat(), 1)))),
       order=st.sampled_from(SEQUENCES), frame=st.sampled_from(("intrinsic", "extrinsic")))
def test_euler_recovery_snippet_assigns_the_angles_and_the_matrix(q, order, frame):
    """For the euler-recovery widget (its render() is to return this as code.python)."""
    qw, qx, qy, qz = (float(v) for v in q)
    shown_matrix = quaternion.to_matrix(quaternion.normalise([qw, qx, qy, qz]))
    solution = recovery.recover(order, frame, shown_matrix)
    seq = order.upper() if frame == "intrinsic" else order
    for lang, script in snippets.euler_recovery(qw, qx, qy, qz, order, frame).items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # scipy's "Gimbal lock detected"
            ns, _ = run(script)
        assert np.abs(ns["R"] - shown_matrix).max() <= 1e-12, lang
        # At the lock scipy sets the third angle to 0 once the middle one is within 1e-7 rad of its
        # singular value, so the angles give the matrix back only to that distance there.
        tolerance = 2e-7 if solution.lock else 1e-12
        assert np.abs(Rotation.from_euler(seq, ns["angles"], degrees=True).as_matrix() - shown_matrix).max() <= tolerance
        if not solution.lock:
            assert np.abs(wrapped(ns["angles"] - np.array(solution.angles))).max() <= 1e-6, lang


@pytest.mark.parametrize("name", sorted({n for n in api.WIDGETS if "code" in api.call(n, {})}))
def test_each_snippet_is_laid_out_as_pep_8_asks_and_its_helpers_say_what_they_do(name):
    for lang, script in api.call(name, {})["code"]["python"].items():
        # Two blank lines around a function, never three; no trailing blanks.
        assert "\n\n\n\n" not in script and not script.endswith("\n\n"), (name, lang)
        assert all(line == line.rstrip() for line in script.splitlines()), (name, lang)
        for helper in snippets.HELPERS:
            if f"def {helper}(" in script:
                assert f'"""{snippets.COMMENTS[lang][helper + "-doc"]}"""' in script, (name, lang, helper)


def test_a_snippet_prints_one_matrix_plainly_and_several_one_per_paragraph_in_the_pages_format():
    for lang in ("zh", "en"):
        one = snippets.frame_explorer("xyz", "intrinsic", 30.0, 40.0, 50.0)[lang]
        assert one.endswith(f"\n{snippets.PRINTED}\n    print(E)\n"), lang
        lab = api.call("gimbal-lock-lab", {})["code"]["python"][lang]
        last = lab.rstrip("\n").splitlines()[-1]
        assert last.startswith("    print(") and last.endswith(", sep='\\n\\n')") and last.count(",") >= 2, last



@settings(max_examples=30, deadline=None)
@given(params=lock_flights)
def test_lock_flight_snippet_prints_scipys_angles_and_rates_that_turn_at_omega(params):
    """Its angles are scipy's at t, and stepping them by h times its rates turns the body by h ω
    (scipy's rotations, to first order); the page shows the same rates."""
    data = api.call("lock-flight", params)
    turned = Rotation.from_matrix(lock_flight(params)["E"])
    omega = [params[f"w{n}"] for n in (1, 2, 3)]
    for lang, script in data["code"]["python"].items():
        ns, printed = run(script)
        assert np.abs(ns["angles"] - turned.as_euler("XYZ", degrees=True)).max() <= 1e-9, lang
        h = 1e-7
        moved = Rotation.from_euler("XYZ", ns["angles"] + h * ns["rates"], degrees=True)
        assert np.allclose(np.degrees((moved * turned.inv()).as_rotvec()) / h, omega, atol=1e-3 * (1 + np.abs(ns["rates"]).max()))
        assert np.allclose([float(data["text"][f"rate-{n}"]) for n in (1, 2, 3)], ns["rates"], atol=0.005 + 1e-9)
        assert np.allclose([float(n) for n in numbers(printed)], [*ns["E"].ravel(), *ns["angles"], *ns["rates"]], atol=5e-5, rtol=0), lang
