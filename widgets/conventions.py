"""`conventions`: one orientation, as each library writes it.

The reader sets an orientation as in frame-explorer (three angles, one of 12 sequences, intrinsic
or extrinsic). Each library's row names the convention it uses for that orientation, its three
numbers in the order its call takes them, and a program that builds the orientation with that
library and prints this site's matrix (active, column vectors, right-handed).

Every convention is read in this site's terms: a sequence and a frame, with the library's numbers
in its own argument order. A library that cannot write the sequence chosen (three.js and Blender
have no proper Euler orders; ROS's setRPY and Unity have one order each) re-expresses the same
orientation in its own convention, with the angles widgets.recovery finds.
"""
from typing import NamedTuple

import numpy as np

from .formatting import fmt, fmt_matrix
from .frame_explorer import axis_names
from .library_snippets import program
from .params import Angle, Choice
from .scene import body_axes, figure
from .recovery import is_tait_bryan, recover, wrap
from .rotations import FRAMES, SEQUENCES, euler_matrix

NAME = "conventions"

PARAMS = {
    "order": Choice(SEQUENCES, "zyx"),
    "frame": Choice(FRAMES, "intrinsic"),
    "a1": Angle(-180.0, 180.0, 30.0),
    "a2": Angle(-180.0, 180.0, 20.0),
    "a3": Angle(-180.0, 180.0, 10.0),
    "az": Angle(-180.0, 180.0, 35.0),
    "el": Angle(-90.0, 90.0, 20.0),
}

LIBRARIES = ("scipy", "transforms3d", "threejs", "eigen", "glm", "blender", "ros", "unity", "matlab")


class Row(NamedTuple):
    convention: str   # the library's own name for it: 'XYZ', 'rxyz', 'eulerAngles(2, 1, 0)', …
    names: tuple      # what the library calls its three numbers, in the order its call takes them
    angles: tuple     # those numbers, in degrees
    seq: str          # the convention in this site's terms: a sequence …
    frame: str        # … and a frame
    reexpressed: bool  # the numbers are another triple than the reader's, in the library's own convention


def as_intrinsic(order: str, frame: str, angles: tuple) -> tuple:
    """The same rotation as an intrinsic sequence: extrinsic (a1, a2, a3) about i, j, k is
    intrinsic (a3, a2, a1) about k, j, i."""
    return (order, tuple(angles)) if frame == "intrinsic" else (order[::-1], tuple(angles[::-1]))


def as_extrinsic(order: str, frame: str, angles: tuple) -> tuple:
    return (order, tuple(angles)) if frame == "extrinsic" else (order[::-1], tuple(angles[::-1]))


def by_axis(seq: str, angles: tuple) -> tuple:
    """Tait–Bryan angles placed by the axis each turns about: (x, y, z)."""
    return tuple(angles[seq.index(axis)] for axis in "xyz")


def recovered(seq: str, frame: str, e) -> tuple:
    return tuple(float(a) for a in recover(seq, frame, e).angles)


def rows(order: str, frame: str, angles: tuple, e) -> dict:
    """Each library's Row for the orientation e, set by `angles` in (order, frame)."""
    i_seq, i_angles = as_intrinsic(order, frame, angles)
    x_seq, x_angles = as_extrinsic(order, frame, angles)
    tait_bryan = is_tait_bryan(order)
    indices = "eulerAngles({}, {}, {})".format(*("xyz".index(a) for a in i_seq))
    out = {
        "scipy": Row(order.upper() if frame == "intrinsic" else order, ("a1", "a2", "a3"), tuple(angles),
                     order, frame, False),
        "transforms3d": Row(("r" if frame == "intrinsic" else "s") + order, ("ai", "aj", "ak"), tuple(angles),
                            order, frame, False),
        "eigen": Row(indices, tuple(i_seq), i_angles, i_seq, "intrinsic", False),
        "glm": Row("eulerAngle" + i_seq.upper(), tuple(i_seq), i_angles, i_seq, "intrinsic", False),
        "matlab": Row(i_seq.upper(), tuple(i_seq), i_angles, i_seq, "intrinsic", False),
    }
    # three.js: intrinsic Tait–Bryan orders only, its numbers always x, y, z.
    if tait_bryan:
        out["threejs"] = Row(i_seq.upper(), ("x", "y", "z"), by_axis(i_seq, i_angles), i_seq, "intrinsic", False)
    else:
        out["threejs"] = Row("XYZ", ("x", "y", "z"), recovered("xyz", "intrinsic", e), "xyz", "intrinsic", True)
    # Blender: its 'XYZ' is extrinsic, Tait–Bryan only, numbers x, y, z.
    if tait_bryan:
        out["blender"] = Row(x_seq.upper(), ("x", "y", "z"), by_axis(x_seq, x_angles), x_seq, "extrinsic", False)
    else:
        out["blender"] = Row("XYZ", ("x", "y", "z"), recovered("xyz", "extrinsic", e), "xyz", "extrinsic", True)
    # ROS tf2's setRPY: roll about the fixed x, then pitch about y, then yaw about z.
    same = x_seq == "xyz"
    out["ros"] = Row("setRPY", ("roll", "pitch", "yaw"), x_angles if same else recovered("xyz", "extrinsic", e),
                     "xyz", "extrinsic", not same)
    out["unity"] = unity_row(e)
    return {key: out[key] for key in LIBRARIES}


# Unity's axes are left-handed (x right, y up, z forward); this page's x and y are Unity's, and
# its z is Unity's −z. A matrix M in Unity's coordinates is P M P here, P = diag(1, 1, −1).
MIRROR = np.diag([1.0, 1.0, -1.0])


def unity_row(e) -> Row:
    """Quaternion.Euler(x, y, z) turns z about z, then x about x, then y about y, all fixed axes:
    M = Ry(y) Rx(x) Rz(z) in Unity's coordinates, so P M P = Ry(−y) Rx(−x) Rz(z) here. Hence
    Unity's numbers are (−β, −α, γ) where this page's intrinsic y-x′-z″ angles are (α, β, γ)."""
    alpha, beta, gamma = recovered("yxz", "intrinsic", e)
    return Row("Quaternion.Euler", ("x", "y", "z"), (wrap(-beta), wrap(-alpha), gamma), "yxz", "intrinsic", True)


def lock_of(row: Row, e) -> bool:
    """Whether the orientation sits at the lock of the row's convention."""
    return recover(row.seq, row.frame, e).lock


def render(order, frame, a1, a2, a3, az, el) -> dict:
    angles = (a1, a2, a3)
    e = euler_matrix(order, frame, np.radians(angles))
    text, attrs, say, snippets = {}, {}, {}, {}
    for n, name in enumerate(axis_names(order, frame)):
        text[f"a{n + 1}-axis"] = name
    for key, row in rows(order, frame, angles, e).items():
        text[f"{key}-convention"] = row.convention
        for n in range(3):
            text[f"{key}-name-{n + 1}"] = row.names[n]
            text[f"{key}-angle-{n + 1}"] = fmt(row.angles[n], 2) + "°"
        lock = lock_of(row, e)
        attrs[f"{key}-row"] = {"data-lock": "true" if lock else "false"}
        say[f"{key}-note"] = f"{key}-{'reexpressed' if row.reexpressed else 'same'}"
        say[f"{key}-lock"] = "row-lock" if lock else "row-no-lock"
        snippets[key] = program(key, row)
    text.update(body_axes(e))
    return {"matrices": {"R": fmt_matrix(e)}, "text": text, "attrs": attrs, "say": say, "svg": figure(e, az, el),
            "snippets": snippets}
