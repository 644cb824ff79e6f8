"""Rotation helpers for compiled kernels: quaternions (w, x, y, z), rotation matrices, exp/log maps.

Every helper writes into an output argument or returns scalars, so kernels allocate nothing per
call (DESIGN.md, "Performance facts" 1). A quaternion p maps body to global: x_g = R(p) x_b.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

# fastmath without the no-NaN/no-Inf assumptions, so that isfinite checks keep working.
JIT = dict(cache=True, nogil=True, fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})


@nb.njit(**JIT)
def quat_to_matrix(p: np.ndarray, out: np.ndarray) -> None:
    """Rotation matrix of a unit quaternion p = (w, x, y, z) into out (3x3)."""
    w, x, y, z = p[0], p[1], p[2], p[3]
    out[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    out[0, 1] = 2.0 * (x * y - w * z)
    out[0, 2] = 2.0 * (x * z + w * y)
    out[1, 0] = 2.0 * (x * y + w * z)
    out[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    out[1, 2] = 2.0 * (y * z - w * x)
    out[2, 0] = 2.0 * (x * z - w * y)
    out[2, 1] = 2.0 * (y * z + w * x)
    out[2, 2] = 1.0 - 2.0 * (x * x + y * y)


@nb.njit(**JIT)
def matrix_to_quat(r: np.ndarray, out: np.ndarray) -> None:
    """Unit quaternion (w >= 0) of a rotation matrix (Shepperd's method)."""
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        out[0] = 0.25 * s
        out[1] = (r[2, 1] - r[1, 2]) / s
        out[2] = (r[0, 2] - r[2, 0]) / s
        out[3] = (r[1, 0] - r[0, 1]) / s
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        out[0] = (r[2, 1] - r[1, 2]) / s
        out[1] = 0.25 * s
        out[2] = (r[0, 1] + r[1, 0]) / s
        out[3] = (r[0, 2] + r[2, 0]) / s
    elif r[1, 1] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        out[0] = (r[0, 2] - r[2, 0]) / s
        out[1] = (r[0, 1] + r[1, 0]) / s
        out[2] = 0.25 * s
        out[3] = (r[1, 2] + r[2, 1]) / s
    else:
        s = 2.0 * math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        out[0] = (r[1, 0] - r[0, 1]) / s
        out[1] = (r[0, 2] + r[2, 0]) / s
        out[2] = (r[1, 2] + r[2, 1]) / s
        out[3] = 0.25 * s
    if out[0] < 0.0:
        for i in range(4):
            out[i] = -out[i]


@nb.njit(**JIT)
def quat_rotate_increment(p: np.ndarray, tx: float, ty: float, tz: float, out: np.ndarray) -> None:
    """out = p * exp(theta), theta a rotation vector in the body frame; out is normalised."""
    angle2 = tx * tx + ty * ty + tz * tz
    if angle2 < 1e-4:
        # cos(a/2) and sin(a/2)/a as series in a^2 (truncation below 1e-16 for a < 0.01 rad)
        c = 1.0 - angle2 / 8.0 * (1.0 - angle2 / 48.0 * (1.0 - angle2 / 120.0))
        s = 0.5 * (1.0 - angle2 / 24.0 * (1.0 - angle2 / 80.0 * (1.0 - angle2 / 168.0)))
    else:
        angle = math.sqrt(angle2)
        c = math.cos(0.5 * angle)
        s = math.sin(0.5 * angle) / angle
    qw, qx, qy, qz = c, s * tx, s * ty, s * tz
    w = p[0] * qw - p[1] * qx - p[2] * qy - p[3] * qz
    x = p[0] * qx + p[1] * qw + p[2] * qz - p[3] * qy
    y = p[0] * qy - p[1] * qz + p[2] * qw + p[3] * qx
    z = p[0] * qz + p[1] * qy - p[2] * qx + p[3] * qw
    n = math.sqrt(w * w + x * x + y * y + z * z)
    out[0] = w / n
    out[1] = x / n
    out[2] = y / n
    out[3] = z / n


@nb.njit(**JIT)
def rotation_exp(tx: float, ty: float, tz: float, out: np.ndarray) -> None:
    """Rotation matrix exp(skew(theta)) into out (3x3); see exp_tuple."""
    r = exp_tuple(tx, ty, tz)
    for i in range(3):
        for j in range(3):
            out[i, j] = r[3 * i + j]


@nb.njit(**JIT)
def rotation_exps(theta: np.ndarray, out: np.ndarray) -> None:
    """out[k] = exp(skew(theta[k])) for rotation vectors theta (k, 3), out (k, 3, 3)."""
    for k in range(theta.shape[0]):
        rotation_exp(theta[k, 0], theta[k, 1], theta[k, 2], out[k])


# 3x3 matrices as 9-tuples (row-major) for kernels: tuples live in registers, while stores into
# scratch arrays force the compiler to reload every other array (it cannot rule out aliasing).
@nb.njit(**JIT)
def load3x3(a: np.ndarray, k: int) -> tuple:
    m = a[k]
    return (m[0, 0], m[0, 1], m[0, 2], m[1, 0], m[1, 1], m[1, 2], m[2, 0], m[2, 1], m[2, 2])


@nb.njit(**JIT)
def mul(a: tuple, b: tuple) -> tuple:
    """a b."""
    return (a[0] * b[0] + a[1] * b[3] + a[2] * b[6], a[0] * b[1] + a[1] * b[4] + a[2] * b[7],
            a[0] * b[2] + a[1] * b[5] + a[2] * b[8],
            a[3] * b[0] + a[4] * b[3] + a[5] * b[6], a[3] * b[1] + a[4] * b[4] + a[5] * b[7],
            a[3] * b[2] + a[4] * b[5] + a[5] * b[8],
            a[6] * b[0] + a[7] * b[3] + a[8] * b[6], a[6] * b[1] + a[7] * b[4] + a[8] * b[7],
            a[6] * b[2] + a[7] * b[5] + a[8] * b[8])


@nb.njit(**JIT)
def mul_tn(a: tuple, b: tuple) -> tuple:
    """a^T b."""
    return (a[0] * b[0] + a[3] * b[3] + a[6] * b[6], a[0] * b[1] + a[3] * b[4] + a[6] * b[7],
            a[0] * b[2] + a[3] * b[5] + a[6] * b[8],
            a[1] * b[0] + a[4] * b[3] + a[7] * b[6], a[1] * b[1] + a[4] * b[4] + a[7] * b[7],
            a[1] * b[2] + a[4] * b[5] + a[7] * b[8],
            a[2] * b[0] + a[5] * b[3] + a[8] * b[6], a[2] * b[1] + a[5] * b[4] + a[8] * b[7],
            a[2] * b[2] + a[5] * b[5] + a[8] * b[8])


@nb.njit(**JIT)
def mul_vec(a: tuple, x: float, y: float, z: float) -> tuple:
    """a v."""
    return (a[0] * x + a[1] * y + a[2] * z, a[3] * x + a[4] * y + a[5] * z, a[6] * x + a[7] * y + a[8] * z)


@nb.njit(**JIT)
def mul_tvec(a: tuple, x: float, y: float, z: float) -> tuple:
    """a^T v."""
    return (a[0] * x + a[3] * y + a[6] * z, a[1] * x + a[4] * y + a[7] * z, a[2] * x + a[5] * y + a[8] * z)


@nb.njit(**JIT)
def log_tuple(r: tuple) -> tuple:
    """Rotation vector theta of a rotation matrix R (9-tuple), R = exp(skew(theta)), angle below pi:
    theta = angle / (2 sin(angle)) vee(R - R^T). Below 0.01 rad the factor is the series
    1/2 (1 + a^2/6 + 7 a^4/360) in a^2 = asin(s)^2 ~ s^2 + s^4/3, s = |vee| / 2 (truncation below
    1e-16), which avoids the trigonometric calls of the general case."""
    vx = r[7] - r[5]
    vy = r[2] - r[6]
    vz = r[3] - r[1]
    s2 = 0.25 * (vx * vx + vy * vy + vz * vz)
    cos_angle = 0.5 * (r[0] + r[4] + r[8] - 1.0)
    if s2 < 1e-4 and cos_angle > 0.0:
        a2 = s2 + s2 * s2 / 3.0
        factor = 0.5 * (1.0 + a2 / 6.0 + 7.0 * a2 * a2 / 360.0)
    else:
        cos_angle = min(1.0, max(-1.0, cos_angle))
        angle = math.acos(cos_angle)
        factor = 0.5 * angle / math.sin(angle)
    return factor * vx, factor * vy, factor * vz


@nb.njit(**JIT)
def exp_tuple(tx: float, ty: float, tz: float) -> tuple:
    """exp(skew(theta)) as a 9-tuple (Rodrigues); series of sin(a)/a and (1 - cos a)/a^2 below
    a = 0.01 rad (truncation below 1e-16)."""
    angle2 = tx * tx + ty * ty + tz * tz
    if angle2 < 1e-4:
        a = 1.0 - angle2 / 6.0 * (1.0 - angle2 / 20.0 * (1.0 - angle2 / 42.0))
        b = 0.5 - angle2 / 24.0 * (1.0 - angle2 / 30.0 * (1.0 - angle2 / 56.0))
    else:
        angle = math.sqrt(angle2)
        a = math.sin(angle) / angle
        b = (1.0 - math.cos(angle)) / angle2
    return (1.0 - b * (ty * ty + tz * tz), -a * tz + b * tx * ty, a * ty + b * tx * tz,
            a * tz + b * tx * ty, 1.0 - b * (tx * tx + tz * tz), -a * tx + b * ty * tz,
            -a * ty + b * tx * tz, a * tx + b * ty * tz, 1.0 - b * (tx * tx + ty * ty))
