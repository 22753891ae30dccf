"""conventions in CPython: each library's row, read the way that library's documentation reads it
and composed with scipy (never through widgets/), is the orientation the reader set; its lock
flag is scipy's own gimbal-lock warning for that convention; and what a row says matches whether
its numbers are the reader's own."""
import math
import re
import warnings

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st
from scipy.spatial.transform import Rotation

from widgets import api
from widgets.conventions import LIBRARIES
from widgets.rotations import PROPER_EULER, SEQUENCES

# Unity's z is this page's −z (the widget's stated choice): M in Unity's axes is P M P here.
P = np.diag([1.0, 1.0, -1.0])
# Angles near and at each kind of lock, as well as anywhere.
ANGLE = st.one_of(st.floats(-180.0, 180.0), st.sampled_from([-180.0, -90.0, 0.0, 90.0, 180.0, 89.99999]))
SETTINGS = st.fixed_dictionaries({"order": st.sampled_from(SEQUENCES), "frame": st.sampled_from(["intrinsic", "extrinsic"]),
                                  "a1": ANGLE, "a2": ANGLE, "a3": ANGLE})


def scipy_seq(order: str, frame: str) -> str:
    return order.upper() if frame == "intrinsic" else order


def oracle(params: dict) -> np.ndarray:
    return Rotation.from_euler(scipy_seq(params["order"], params["frame"]),
                               [params["a1"], params["a2"], params["a3"]], degrees=True).as_matrix()


def shown_row(params: dict, key: str) -> dict:
    """A row as the widget sends it: its convention and its numbers (read back from the program,
    which holds them unrounded), with the names it gives them."""
    data = api.call("conventions", params)
    program = data["snippets"][key]["en"]
    return {"convention": data["text"][f"{key}-convention"],
            "names": [data["text"][f"{key}-name-{n}"] for n in (1, 2, 3)],
            "shown": [data["text"][f"{key}-angle-{n}"] for n in (1, 2, 3)],
            "angles": numbers_in(key, program), "program": program,
            "lock": data["attrs"][f"{key}-row"]["data-lock"] == "true",
            "note": data["say"][f"{key}-note"]}


CALL = {
    "scipy": r"from_euler\(\"\w+\", \[(.*?)\]",
    "transforms3d": r"np\.radians\(\[(.*?)\]\)",
    "blender": r"for a in \((.*?)\)\]",
    "threejs": r"new Euler\((.*?), \"",
    "eigen": r"AngleAxisd\((\S+) \* d",
    "glm": r"glm::eulerAngle\w+\((.*)\);",
    "ros": r"setRPY\((.*)\);",
    "unity": r"Quaternion\.Euler\((.*?)\)\)",
    "matlab": r"deg2rad\(\[(.*?)\]\)",
}


def numbers_in(key: str, program: str) -> list:
    found = re.findall(CALL[key], program)
    text = ", ".join(found)
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", text)]


def composed(key: str, row: dict) -> np.ndarray:
    """The row's orientation, read as each library's documentation says, composed by scipy."""
    conv, a = row["convention"], row["angles"]
    if key == "scipy":
        return Rotation.from_euler(conv, a, degrees=True).as_matrix()
    if key == "transforms3d":  # 'r' rotating axes (intrinsic), 's' static (extrinsic)
        return Rotation.from_euler(conv[1:].upper() if conv[0] == "r" else conv[1:], a, degrees=True).as_matrix()
    if key in ("threejs", "blender"):  # numbers always x, y, z; three.js intrinsic, Blender extrinsic
        by_axis = dict(zip("xyz", a))
        seq = conv.upper() if key == "threejs" else conv.lower()
        return Rotation.from_euler(seq, [by_axis[c.lower()] for c in conv], degrees=True).as_matrix()
    if key == "eigen":  # eulerAngles(i, j, k): R = AngleAxis(a0, e_i) AngleAxis(a1, e_j) AngleAxis(a2, e_k)
        seq = "".join("XYZ"[int(i)] for i in re.findall(r"\d", conv))
        return Rotation.from_euler(seq, a, degrees=True).as_matrix()
    if key == "glm":  # eulerAngleZYX(t1, t2, t3) = Rz(t1) Ry(t2) Rx(t3)
        return Rotation.from_euler(conv[len("eulerAngle"):], a, degrees=True).as_matrix()
    if key == "matlab":  # eul2rotm: intrinsic, angles in the sequence's order
        return Rotation.from_euler(conv, a, degrees=True).as_matrix()
    if key == "ros":  # setRPY(roll, pitch, yaw): fixed x, then y, then z
        return Rotation.from_euler("xyz", a, degrees=True).as_matrix()
    if key == "unity":  # Euler(x, y, z): z about z, then x about x, then y about y, fixed axes
        x, y, z = a
        return P @ Rotation.from_euler("zxy", [z, x, y], degrees=True).as_matrix() @ P
    raise AssertionError(key)


def site_terms(key: str, row: dict) -> str:
    """The row's convention as a scipy sequence string, for the lock oracle."""
    conv = row["convention"]
    return {"scipy": conv, "transforms3d": conv[1:].upper() if conv[0] == "r" else conv[1:],
            "threejs": conv, "blender": conv.lower(), "matlab": conv, "ros": "xyz", "unity": "YXZ",
            "eigen": "".join("XYZ"[int(i)] for i in re.findall(r"\d", conv)),
            "glm": conv[len("eulerAngle"):]}[key]


def scipy_says_locked(seq: str, e) -> bool:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        Rotation.from_matrix(e).as_euler(seq)
    return any("Gimbal lock" in str(w.message) for w in caught)


@pytest.mark.parametrize("key", LIBRARIES)
@settings(max_examples=60, deadline=None)
@given(params=SETTINGS)
@example(params={"order": "zyx", "frame": "intrinsic", "a1": 30.0, "a2": 20.0, "a3": 10.0})
@example(params={"order": "yxz", "frame": "intrinsic", "a1": 40.0, "a2": 90.0, "a3": -25.0})  # Unity's lock
@example(params={"order": "zxz", "frame": "extrinsic", "a1": 30.0, "a2": 0.0, "a3": 10.0})
def test_each_row_read_as_its_library_documents_it_is_the_orientation_set(key, params):
    row = shown_row(params, key)
    assert np.allclose(composed(key, row), oracle(params), atol=1e-9)
    for number, shown in zip(row["angles"], row["shown"]):
        assert shown == f"{number:.2f}".replace("-0.00", "0.00") + "°"


@pytest.mark.parametrize("key", LIBRARIES)
@settings(max_examples=40, deadline=None)
@given(params=SETTINGS)
@example(params={"order": "yxz", "frame": "intrinsic", "a1": 40.0, "a2": 90.0, "a3": -25.0})
@example(params={"order": "xyz", "frame": "extrinsic", "a1": 10.0, "a2": -90.0, "a3": 5.0})
@example(params={"order": "zxz", "frame": "intrinsic", **dict(zip(("a1", "a2", "a3"), (
    Rotation.from_euler("XYZ", [20.0, 90.0, 0.0], degrees=True).as_euler("ZXZ", degrees=True))))})  # three.js's lock
@example(params={"order": "yzy", "frame": "extrinsic", **dict(zip(("a1", "a2", "a3"), (
    Rotation.from_euler("xyz", [20.0, 90.0, 0.0], degrees=True).as_euler("yzy", degrees=True))))})  # Blender's and setRPY's
def test_a_row_is_flagged_at_the_lock_exactly_when_scipy_warns_of_one_in_its_convention(key, params):
    row = shown_row(params, key)
    assert row["lock"] == scipy_says_locked(site_terms(key, row), oracle(params))
    data = api.call("conventions", params)
    assert data["attrs"][f"{key}-row"]["data-lock"] in ("true", "false")
    assert data["say"][f"{key}-lock"] == ("row-lock" if row["lock"] else "row-no-lock")


@pytest.mark.parametrize("order", SEQUENCES)
@pytest.mark.parametrize("frame", ["intrinsic", "extrinsic"])
@pytest.mark.parametrize("middle", [17.0, 120.0])  # 120°: outside the range a recovery would give back
def test_a_row_says_it_re_expresses_exactly_when_its_numbers_are_not_the_readers(order, frame, middle):
    params = {"order": order, "frame": frame, "a1": 31.0, "a2": middle, "a3": -43.0}
    given_ = sorted([31.0, middle, -43.0])
    for key in LIBRARIES:
        row = shown_row(params, key)
        same = sorted(row["angles"]) == given_
        assert row["note"] == f"{key}-{'same' if same else 'reexpressed'}", key
    # Which rows must re-express, from what each library can write:
    proper = order in PROPER_EULER
    fixed_xyz = (order, frame) in (("xyz", "extrinsic"), ("zyx", "intrinsic"))
    assert shown_row(params, "threejs")["note"].endswith("reexpressed") == proper
    assert shown_row(params, "blender")["note"].endswith("reexpressed") == proper
    assert shown_row(params, "ros")["note"].endswith("reexpressed") == (not fixed_xyz)
    assert shown_row(params, "unity")["note"] == "unity-reexpressed"


def test_the_opening_setting_is_written_as_the_page_says():
    # Intrinsic z-y′-x″ (30°, 20°, 10°): five libraries take (30, 20, 10), three take (10, 20, 30).
    params = {"order": "zyx", "frame": "intrinsic", "a1": 30.0, "a2": 20.0, "a3": 10.0}
    rows = {key: shown_row(params, key) for key in LIBRARIES}
    assert {k for k, r in rows.items() if r["angles"] == [30.0, 20.0, 10.0]} == {"scipy", "transforms3d", "eigen", "glm", "matlab"}
    assert {k for k, r in rows.items() if r["angles"] == [10.0, 20.0, 30.0]} == {"threejs", "blender", "ros"}
    assert sorted(rows["unity"]["angles"]) != [10.0, 20.0, 30.0]
    assert (rows["threejs"]["convention"], rows["blender"]["convention"], rows["transforms3d"]["convention"]) == ("ZYX", "XYZ", "rzyx")
    assert rows["eigen"]["convention"] == "eulerAngles(2, 1, 0)"
    # The two fixed conventions go by their call's name.
    assert (rows["ros"]["convention"], rows["unity"]["convention"]) == ("setRPY", "Quaternion.Euler")


@pytest.mark.parametrize("frame, names", [("intrinsic", ["z", "y\u2032", "x\u2033"]), ("extrinsic", ["z", "y", "x"])])
def test_the_angle_labels_name_the_moved_axes_of_an_intrinsic_sequence(frame, names):
    text = api.call("conventions", {"order": "zyx", "frame": frame})["text"]
    assert [text[f"a{n}-axis"] for n in (1, 2, 3)] == names


def test_unity_turning_by_90_about_y_carries_forward_to_right():
    # Unity's manual: left-handed, y up, z forward, x right; a positive turn about y carries forward
    # to right. Forward is this page's −z and right its +x under the widget's mirror.
    params = {"order": "yxz", "frame": "intrinsic", "a1": -90.0, "a2": 0.0, "a3": 0.0}
    row = shown_row(params, "unity")
    assert np.allclose(row["angles"], [0.0, 90.0, 0.0])
    assert np.allclose(oracle(params) @ [0.0, 0.0, -1.0], [1.0, 0.0, 0.0])


def test_matlab_reading_reproduces_the_examples_printed_in_its_documentation():
    # eul2rotm's page: eul2rotm([0 pi/2 0]) and eul2rotm([0 pi/2 pi/2], 'ZYZ'), as printed there.
    zyx = Rotation.from_euler("ZYX", [0.0, math.pi / 2, 0.0]).as_matrix()
    zyz = Rotation.from_euler("ZYZ", [0.0, math.pi / 2, math.pi / 2]).as_matrix()
    assert np.allclose(zyx, [[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    assert np.allclose(zyz, [[0, 0, 1], [1, 0, 0], [0, 1, 0]])


def test_no_row_shows_a_number_that_is_not_one_even_at_every_lock():
    for order in SEQUENCES:
        middle = 0.0 if order in PROPER_EULER else 90.0
        for frame in ("intrinsic", "extrinsic"):
            data = api.call("conventions", {"order": order, "frame": frame, "a1": 180.0, "a2": middle, "a3": -180.0})
            shown = [v for k, v in data["text"].items() if "-angle-" in k] + data["matrices"]["R"]
            assert all(re.fullmatch(r"-?\d+\.\d+°?", v) and not v.startswith("-0.00") for v in shown), (order, frame)


@pytest.mark.parametrize("order", SEQUENCES)
@pytest.mark.parametrize("frame", ["intrinsic", "extrinsic"])
def test_each_row_names_its_numbers_as_its_librarys_call_does(order, frame):
    params = {"order": order, "frame": frame, "a1": 31.0, "a2": 17.0, "a3": -43.0}
    fixed = {"scipy": ["a1", "a2", "a3"], "transforms3d": ["ai", "aj", "ak"], "threejs": ["x", "y", "z"],
             "blender": ["x", "y", "z"], "unity": ["x", "y", "z"], "ros": ["roll", "pitch", "yaw"]}
    for key in LIBRARIES:
        row = shown_row(params, key)
        # Eigen's factors, GLM's t1 t2 t3 and MATLAB's eul: each the angle about its sequence's letter.
        assert row["names"] == fixed.get(key, list(site_terms(key, row).lower())), key


def test_a_programs_numbers_are_written_short_and_exactly():
    from widgets.library_snippets import number
    assert [number(v) for v in (30.0, -125.5, 1.0, -0.0, -1e-11, 1.03299594612345)] == [
        "30.0", "-125.5", "1.0", "0.0", "0.0", "1.0329959461"]
