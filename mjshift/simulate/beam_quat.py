"""Vector and quaternion arithmetic on stacked component arrays, for the beam model.

A vector field is an array of shape (3, ...) (rows x, y, z) and a quaternion field one of shape (4, ...)
(rows w, x, y, z), so every operation is a handful of whole-array numpy operations over all bonds or voxels of a
batch at once. Quaternions are unit quaternions; ``rotate(q, v)`` is q v q*, the rotation that takes a voxel's
body frame to the world frame when q is the voxel's orientation.
"""

from __future__ import annotations

import numpy as np

ANTIPARALLEL = 1e-7
"""align_to_x: a vector within about this angle (rad) of -x counts as antiparallel (turned half a circle about +y)."""


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(3, ...) a x b of two (3, ...) vector fields."""
    return np.stack((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]))


def norm(v: np.ndarray) -> np.ndarray:
    """(...) Euclidean length of a (3, ...) vector field."""
    return np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def conj(q: np.ndarray) -> np.ndarray:
    """(4, ...) the conjugate (inverse rotation) of a (4, ...) unit quaternion field."""
    return np.concatenate((q[:1], -q[1:]))


def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(4, ...) Hamilton product a b of two (4, ...) quaternion fields (rotate by b, then by a)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.stack(
        (
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        )
    )


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(3, ...) q v q*: the vectors v (3, ...) rotated by the unit quaternions q (4, ...), shapes broadcasting."""
    qv = q[1:]
    t = 2.0 * cross(qv, v)
    return v + q[0] * t + cross(qv, t)


def rotation_vector(q: np.ndarray) -> np.ndarray:
    """(3, ...) axis times angle (rad) of the unit quaternions q (4, ...); the angle lies in [0, 2 pi]."""
    s = norm(q[1:])
    nonzero = s > 0.0
    factor = np.where(nonzero, 2.0 * np.arctan2(s, q[0]) / np.where(nonzero, s, 1.0), 2.0)
    return q[1:] * factor


def align_to_x(v: np.ndarray) -> np.ndarray:
    """(4, ...) the shortest rotation that turns each nonzero vector of v (3, ...) onto the +x axis.

    Half-way quaternion (1 + cos theta, n x e_x) normalised; a vector along -x turns half a circle about +y,
    as in the original code.
    """
    n = v / norm(v)
    w = 1.0 + n[0]
    length = np.sqrt(w * w + n[1] * n[1] + n[2] * n[2])
    antiparallel = length < ANTIPARALLEL
    safe = np.where(antiparallel, 1.0, length)
    zero = np.zeros_like(w)
    half_turn = np.stack((zero, zero, np.ones_like(w), zero))
    q = np.stack((w, zero, n[2], -n[1])) / safe
    return np.where(antiparallel, half_turn, q)
