"""How many digits of the middle angle survive near the pole. For x-y′-z″ angles the first row of
E is (cos b cos c, −cos b sin c, sin b); at b = 90° − d it is (sin d cos c, −sin d sin c, cos d).
The row is written exactly (to the last bit) in float64, rounded to the precision studied, and b
is recovered two ways in that precision: arcsin(E13), and atan2(E13, hypot(E11, E12)).

arcsin's slope 1/√(1 − x²) is 1/sin d there, so the rounding of E13 (ε/2) costs ε/(2d); once d is
below about √ε, E13 rounds to 1 and all of d is lost. The atan2 form reads sin d from E11 and E12,
which keep their relative precision, and stays near ε throughout.
"""
import functools

import numpy as np

FORMS = ("asin", "atan2")
DTYPES = {"float64": np.float64, "float32": np.float32}
# Distances to the lock in radians, the chart's x.
DISTANCES = np.logspace(-9, -1, 81)
# Each error is the largest of 16 nearby rows: d stretched by up to 15 % and the third angle
# spread round the circle. One rounding can happen to be exact; sixteen rarely all are.
STRETCH = 1.0 + 0.01 * np.arange(16)
THIRD = np.linspace(0.0, 2 * np.pi, 16, endpoint=False) + 0.3


def errors(distances, dtype) -> dict:
    """{form: |b recovered − b| in radians, the largest of the 16 nearby rows, per distance}."""
    d = np.asarray(distances, dtype=float)[:, None] * STRETCH[None, :]
    c = THIRD[None, :]
    e11, e12, e13 = (np.asarray(v, dtype=dtype) for v in (np.sin(d) * np.cos(c), -np.sin(d) * np.sin(c),
                                                            np.cos(d) * np.ones_like(c)))
    recovered = {"asin": np.arcsin(e13), "atan2": np.arctan2(e13, np.hypot(e11, e12))}
    # π/2 − b is exact in float64 for b near π/2 (Sterbenz); float64's π/2 is off by 6 × 10⁻¹⁷, below
    # the 1.1 × 10⁻¹⁶ that any float64 b near π/2 may be off by.
    return {form: np.max(np.abs((np.pi / 2 - b.astype(float)) - d), axis=1) for form, b in recovered.items()}


@functools.lru_cache(maxsize=1)
def table() -> dict:
    """{(dtype name, form): errors over DISTANCES}. The same for every setting: computed once."""
    return {(name, form): e for name, dtype in DTYPES.items() for form, e in errors(DISTANCES, dtype).items()}
