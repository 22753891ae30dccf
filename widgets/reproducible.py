"""Rotation arithmetic that yields the same bits in CPython and in Pyodide.

The widgets that compare two ways of computing one rotation show the rounding residue
(e.g. 2.2e-16). numpy's sin/cos and BLAS-backed `@` differ by an ulp between the build
machine and the browser (measured: about 3% of sin/cos values, and most 3×3 products), so
the residue would too. Here every value comes from single IEEE-754 operations in a fixed
order: the same in both places, so the prerendered page equals the live one.
"""
import math

import numpy as np

from .charts import sci
from .formatting import fmt
from .rotations import axis_matrix

_DEG = math.pi / 180.0
# fdlibm's minimax kernels on [-π/4, π/4] (k_sin.c, k_cos.c), error below one ulp.
_S = (-1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04,
      2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10)
_C = (4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05,
      -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11)


def _kernel_sin(x: float) -> float:
    z = x * x
    w = z * z
    r = _S[1] + z * (_S[2] + z * _S[3]) + z * w * (_S[4] + z * _S[5])
    return x + z * x * (_S[0] + z * r)


def _kernel_cos(x: float) -> float:
    z = x * x
    w = z * z
    r = z * (_C[0] + z * (_C[1] + z * _C[2])) + w * w * (_C[3] + z * (_C[4] + z * _C[5]))
    hz = 0.5 * z
    w = 1.0 - hz
    return w + (((1.0 - w) - hz) + z * r)


def sin_cos_deg(deg: float) -> tuple:
    """(sin, cos) of an angle in degrees; exact at multiples of 90°."""
    d = math.remainder(float(deg), 360.0)  # exact, in [-180, 180]
    q = round(d / 90.0)
    x = (d - 90.0 * q) * _DEG  # d - 90q is exact (Sterbenz), |x| <= π/4
    s, c = _kernel_sin(x), _kernel_cos(x)
    return ((s, c), (c, -s), (-s, -c), (-c, s))[q % 4]


def rot_deg(axis: str, deg: float) -> np.ndarray:
    """Rotation by `deg` degrees about the world axis `axis`, as rotations.rot lays it out."""
    return axis_matrix(axis, *sin_cos_deg(deg))


def matmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b for 3×3 matrices, each entry summed left to right with no fused operations."""
    return a[:, 0:1] * b[0:1, :] + a[:, 1:2] * b[1:2, :] + a[:, 2:3] * b[2:3, :]


def rodrigues(axis, deg: float) -> np.ndarray:
    """Rotation by `deg` degrees about the unit vector `axis`: I + sin K + (1 − cos) K²."""
    ux, uy, uz = (float(v) for v in axis)
    k = np.array([[0.0, -uz, uy], [uz, 0.0, -ux], [-uy, ux, 0.0]])
    s, c = sin_cos_deg(deg)
    return np.eye(3) + s * k + (1.0 - c) * matmul(k, k)


def largest_difference(a: np.ndarray, b: np.ndarray) -> float:
    """max |a_ij − b_ij|."""
    return float(np.max(np.abs(a - b)))


def fmt_difference(x: float) -> str:
    """A size ≥ 0 as shown: '0' when exact, 4 decimals when they show it, else as the page writes
    a small number: 2.2 × 10⁻¹⁶."""
    if x == 0.0:
        return "0"
    if x >= 0.00005:
        return fmt(x)
    return sci(x)
