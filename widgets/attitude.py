"""A body turning at a constant angular velocity, and its intrinsic x-y′-z″ angles (scipy's 'XYZ')
over time: the exact motion, the angles' rates from ω, and the motion integrated from ω two
ways, by its three angles and by its quaternion.

With E = Rx(a) Ry(b) Rz(c), the world angular velocity is ω = ȧ x + ḃ Rx(a) y + ċ Rx(a) Ry(b) z,
that is ω = J θ̇ with the columns of J
    (1, 0, 0),  (0, cos a, sin a),  (sin b, −sin a cos b, cos a cos b),
and det J = cos b. Solved for θ̇:
    ḃ = cos a ωy + sin a ωz,   ċ = (−sin a ωy + cos a ωz) / cos b,   ȧ = ωx − sin b ċ.
"""
import functools
import math

import numpy as np

from . import quaternion as quat
from .interpolation import keyframe_quaternion
from .recovery import LOCK_EPS, recover


def orientations(start_deg, omega_deg, ts) -> np.ndarray:
    """Quaternions of the body at the times ts: q(t) = q_ω(t) q0, the turn by |ω| t about ω's
    axis after the start. A product of continuous factors, so the curve never jumps to −q."""
    q0 = keyframe_quaternion(start_deg)
    omega = np.radians(np.asarray(omega_deg, dtype=float))
    speed = float(np.linalg.norm(omega))
    ts = np.asarray(ts, dtype=float)
    if speed == 0.0:
        return np.broadcast_to(q0, (*ts.shape, 4)).copy()
    return quat.product(quat.about(omega / speed, speed * ts), q0)


def angles_of(q) -> np.ndarray:
    """The x-y′-z″ angles in radians of a stack of quaternions, as scipy's as_euler('XYZ') gives
    them: b in [−90°, 90°]; at a lock (b within LOCK_EPS of ±90°) c = 0 and a carries the rest."""
    e = quat.to_matrix(q)
    b = np.arctan2(e[..., 0, 2], np.hypot(e[..., 0, 0], e[..., 0, 1]))
    a = np.arctan2(-e[..., 1, 2], e[..., 2, 2])
    c = np.arctan2(-e[..., 0, 1], e[..., 0, 0])
    out = np.stack([a, b, c], axis=-1)
    for i in np.flatnonzero(locked(b)):
        out[i] = np.radians(recover("xyz", "intrinsic", e[i]).angles)
    return out


def locked(b) -> np.ndarray:
    return np.abs(np.abs(b) - np.pi / 2) < LOCK_EPS


def rates(angles, omega_deg) -> np.ndarray:
    """θ̇ = J⁻¹ ω in degrees per second, for angles in radians of shape (..., 3); NaN at a lock,
    where J is singular and the angles' rates are not defined."""
    wx, wy, wz = np.radians(np.asarray(omega_deg, dtype=float))
    a, b = angles[..., 0], angles[..., 1]
    lock = locked(b)
    c_dot = (-np.sin(a) * wy + np.cos(a) * wz) / np.cos(b)  # cos b is never 0 (see integrated)
    out = np.degrees(np.stack([wx - np.sin(b) * c_dot, np.cos(a) * wy + np.sin(a) * wz, c_dot], axis=-1))
    out[lock] = np.nan
    return out


def rates_at(start_deg, omega_deg, ts) -> np.ndarray:
    return rates(angles_of(orientations(start_deg, omega_deg, ts)), omega_deg)


def largest(r) -> np.ndarray:
    """The largest |rate| of each sample; NaN at a lock (fmax skips a NaN, nanmax warns of it)."""
    return np.fmax.reduce(np.abs(r), axis=-1)


def peak(start_deg, omega_deg, ts, rounds: int = 6) -> tuple:
    """(largest |rate| over the run in degrees per second, its time): the largest sample, then
    five times a finer look around it (a near miss's spike can fall between samples)."""
    size = largest(rates_at(start_deg, omega_deg, ts))
    k = int(np.nanargmax(size))
    t, half = float(ts[k]), float(ts[1] - ts[0])
    for _ in range(rounds):
        near = np.clip(np.linspace(t - half, t + half, 41), ts[0], ts[-1])
        size = largest(rates_at(start_deg, omega_deg, near))
        t, half = float(near[int(np.nanargmax(size))]), half / 10
    return float(np.nanmax(size)), t


def _angle_rates(state, w) -> tuple:
    a, b, _ = state
    sa, ca, sb, cb = math.sin(a), math.cos(a), math.sin(b), math.cos(b)
    c_dot = (-sa * w[1] + ca * w[2]) / cb
    return (w[0] - sb * c_dot, ca * w[1] + sa * w[2], c_dot)


def _quaternion_rates(q, w) -> tuple:
    """q̇ = ½ (0, ω) q for ω in world coordinates."""
    qw, qx, qy, qz = q
    return (0.5 * (-w[0] * qx - w[1] * qy - w[2] * qz), 0.5 * (w[0] * qw + w[1] * qz - w[2] * qy),
            0.5 * (w[1] * qw + w[2] * qx - w[0] * qz), 0.5 * (w[2] * qw + w[0] * qy - w[1] * qx))


def _unit(q) -> tuple:
    n = math.sqrt(sum(v * v for v in q))
    return tuple(v / n for v in q)


def rk4(f, y, w, h: float, steps: int, after=None) -> tuple:
    """`steps` classic Runge–Kutta steps of y' = f(y, w), each followed by `after` (if any).
    Plain floats: at 10,000 steps numpy's per-call cost would dominate."""
    for _ in range(steps):
        k1 = f(y, w)
        k2 = f(tuple(v + h / 2 * k for v, k in zip(y, k1)), w)
        k3 = f(tuple(v + h / 2 * k for v, k in zip(y, k2)), w)
        k4 = f(tuple(v + h * k for v, k in zip(y, k3)), w)
        y = tuple(v + h / 6 * (p + 2 * q + 2 * r + s) for v, p, q, r, s in zip(y, k1, k2, k3, k4))
        if after:
            y = after(y)
    return y


@functools.lru_cache(maxsize=16)
def integrated(start_deg: tuple, omega_deg: tuple, step: float, duration: float) -> tuple:
    """The body at `duration` integrated from ω with a fixed step by RK4 two ways, as quaternions:
    (stepping the three angles by θ̇ = J⁻¹ω; stepping q by q̇ = ½ (0, ω) q and renormalising).
    Cached: moving only the time shown does not integrate again."""
    w = tuple(math.radians(v) for v in omega_deg)
    steps = round(duration / step)
    # cos b is never 0 in floating point (π/2 is irrational; the float nearest it has a cosine of
    # 6 × 10⁻¹⁷), so even through the lock each step's rate is finite, if wild.
    angles = rk4(_angle_rates, tuple(math.radians(v) for v in start_deg), w, step, steps)
    by_angles = keyframe_quaternion(np.degrees(angles))
    by_q = rk4(_quaternion_rates, tuple(keyframe_quaternion(start_deg)), w, step, steps, _unit)
    return by_angles, np.array(by_q)
