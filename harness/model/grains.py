"""Grain geometry: sub-particle layout of each shape in its body frame, mass and inertia.

Section 2.1 of the paper: a rod of aspect ratio Phi is a line of n = Phi touching spheres of
diameter d_p = D / Phi^(1/3); a cube is a simple-cubic block of n = 8 spheres, d_p = D / 2.
"""
from __future__ import annotations

import math

import numpy as np

from . import vec


def body_offsets(shape: str, d_p: float) -> np.ndarray:
    """(n, 3) sub-particle centres relative to the grain centroid, body frame.

    Rods lie along x; the cube's faces are normal to x, y, z.
    """
    if shape == "sphere":
        return np.zeros((1, 3))
    if shape.startswith("rod"):
        n = int(shape[3:])
        x = (np.arange(n) - (n - 1) / 2.0) * d_p
        return np.column_stack([x, np.zeros(n), np.zeros(n)])
    if shape == "cube8":
        h = d_p / 2.0
        return np.array([[sx * h, sy * h, sz * h] for sx in (-1, 1) for sy in (-1, 1)
                         for sz in (-1, 1)], dtype=float)
    raise ValueError(f"unknown grain shape {shape!r}")


def subparticle_positions(shape: str, d_p: float, cents, quats) -> np.ndarray:
    """(n_grains * n_sub, 3) sub-particle centres, grain by grain, of grains at ``cents``
    oriented by ``quats`` (w, x, y, z): how a slug is built, and how a stored one is read"""
    off = body_offsets(shape, d_p)
    cents = np.asarray(cents, float)
    if len(off) == 1:
        return (cents[:, None, :] + np.zeros((len(cents), 1, 3))).reshape(-1, 3)
    R = np.stack([quat_to_matrix(q) for q in quats])
    return (cents[:, None, :] + vec.rotate(off[None, :, :], R)).reshape(-1, 3)


def inertia_tensor(offsets: np.ndarray, d_p: float, rho: float) -> np.ndarray:
    """exact inertia tensor about the centroid of non-overlapping spheres (solid sphere plus
    parallel-axis term for each)."""
    m = math.pi / 6.0 * d_p**3 * rho
    own = 0.4 * m * (d_p / 2.0) ** 2
    J = np.zeros((3, 3))
    for r in offsets:
        J += own * np.eye(3) + m * (float(vec.dot(r, r)) * np.eye(3) - np.outer(r, r))
    return J


def quat_to_matrix(q) -> np.ndarray:
    """rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = vec.unit(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat(R: np.ndarray) -> np.ndarray:
    """unit quaternion (w, x, y, z) of a rotation matrix (inverse of quat_to_matrix)."""
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2.0
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return vec.unit([w, x, y, z])


def quat_between(a, b) -> np.ndarray:
    """unit quaternion (w, x, y, z) rotating direction a onto direction b."""
    a = vec.unit(a)
    b = vec.unit(b)
    c = float(vec.dot(a, b))
    if c < -1 + 1e-12:  # opposite: any perpendicular axis
        axis = np.cross(a, [1, 0, 0] if abs(a[0]) < 0.9 else [0, 1, 0])
        return np.array([0.0, *vec.unit(axis)])
    return vec.unit([1.0 + c, *np.cross(a, b)])
