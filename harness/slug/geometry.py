"""The geometry of a slug's build: grains placed at random in the container, rigid bodies
fitted back to their sub-particles (Kabsch), the expansion to the slug's diameter, overlaps
found and separated, and the rods' order parameter (harness/slug/build.py builds with them)."""
from __future__ import annotations

import math
from typing import Dict, Optional

import numpy as np

from ..model.grains import body_offsets, matrix_to_quat, quat_to_matrix, subparticle_positions
from ..model.params import Model


class BuildError(RuntimeError):
    """a slug that the construction could not build as specified"""


# --------------------------------------------------------------------------------------------
# step (i): random, non-overlapping; aligned (the paper) or randomly oriented
# --------------------------------------------------------------------------------------------
ROD_TO_Z = np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0]], float)  # body x (rod axis) -> z


def aligned_offsets(grain: str, d_p: float) -> np.ndarray:
    """sub-particle offsets of a grain aligned with the slug axis: rods along z, cube faces
    normal to x, y, z."""
    off = body_offsets(grain, d_p)
    return off @ ROD_TO_Z.T if grain.startswith("rod") else off


def random_quat(rng) -> np.ndarray:
    """uniform random rotation (Shoemake)."""
    u1, u2, u3 = rng.random(3)
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    return np.array([a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2),
                     b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)])


def random_placed(m: Model, n: int, R_c: float, L_i: float, rng, orientation: str):
    """n grains placed one by one at random in the cylinder of radius R_c, 0 < z < L_i, no
    sub-particle overlapping another or the container; all aligned with the slug axis (the
    paper's step i) or each randomly oriented. Returns the (n, k, 3) sub-particle positions."""
    base = aligned_offsets(m.grain, m.d_p)
    r = m.d_p / 2.0
    reach = float(np.linalg.norm(base, axis=1).max()) + r   # bounding radius of a grain
    cell = 2.0 * reach                                     # further apart: never touch
    grid: Dict[tuple, list] = {}
    pos = np.zeros((n, len(base), 3))
    placed, attempts = 0, 0
    while placed < n:
        attempts += 1
        if attempts > 200 * n:
            raise BuildError(f"step (i): only {placed} of {n} grains placed at random")
        off = base if orientation == "aligned" else base @ quat_to_matrix(random_quat(rng)).T
        ext = np.abs(off).max(axis=0) + r
        rho_max = R_c - (np.hypot(off[:, 0], off[:, 1]).max() + r)
        if rho_max <= 0:
            raise BuildError("container narrower than a grain")
        u = rng.random(3)
        rho, phi = rho_max * math.sqrt(u[0]), 2 * math.pi * u[1]
        c = np.array([rho * math.cos(phi), rho * math.sin(phi),
                      ext[2] + u[2] * (L_i - 2 * ext[2])])
        key = tuple((c // cell).astype(int))
        near = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                for j in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), ())]
        mine = c + off
        if near:
            d = mine[None, :, None, :] - pos[near][:, None, :, :]
            if np.min(np.einsum("...k,...k", d, d)) < (2 * r) ** 2:
                continue
        pos[placed] = mine
        grid.setdefault(key, []).append(placed)
        placed += 1
    return pos


# --------------------------------------------------------------------------------------------
# steps (ii)-(iii) in LIGGGHTS
# --------------------------------------------------------------------------------------------


def kabsch(off: np.ndarray, rel: np.ndarray) -> np.ndarray:
    """rotation R minimising |rel - off R^T| (rel, off: (k, 3), centred)."""
    H = off.T @ rel
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(Vt.T @ U.T))
    return Vt.T @ np.diag([1.0, 1.0, d]) @ U.T


def rigid_fit(m: Model, pos: np.ndarray, grain: np.ndarray):
    """centroid and orientation (quaternion) of every grain from its sub-particle positions."""
    off = body_offsets(m.grain, m.d_p)
    n = grain.max() + 1
    k = len(off)
    P = pos.reshape(n, k, 3) if np.all(grain == np.repeat(np.arange(n), k)) else None
    if P is None:
        raise BuildError("sub-particles are not grouped by grain in order")
    cents = P.mean(axis=1)
    quats = np.zeros((n, 4))
    quats[:, 0] = 1.0
    if k > 1:
        for i in range(n):
            quats[i] = matrix_to_quat(kabsch(off, P[i] - cents[i]))
    return cents, quats


def expanded(m: Model, cents, quats, scale: float):
    """sub-particle positions after the affine expansion of the centroids by ``scale``."""
    return subparticle_positions(m.grain, m.d_p, scale * np.asarray(cents), quats)


def extents(pos: np.ndarray, r: float):
    """slug diameter and length spanned by the sub-particles' outer surfaces."""
    return 2.0 * (np.hypot(pos[:, 0], pos[:, 1]).max() + r), np.ptp(pos[:, 2]) + 2.0 * r


def scale_for_diameter(m, cents, quats, D):
    lo, hi = 1.0, 3.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if extents(expanded(m, cents, quats, mid), m.d_p / 2)[0] < D:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def overlaps(pos: np.ndarray, grain: np.ndarray, d: float):
    """every overlapping pair of sub-particles of different grains: (i, j, depth), i < j."""
    keys = np.floor(pos / d).astype(int)
    grid: Dict[tuple, list] = {}
    for i, k in enumerate(map(tuple, keys)):
        grid.setdefault(k, []).append(i)
    out = []
    for k, members in grid.items():
        near = np.array([j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                         for j in grid.get((k[0] + dx, k[1] + dy, k[2] + dz), ())])
        a = np.array(members)
        dd = np.linalg.norm(pos[a][:, None, :] - pos[near][None, :, :], axis=2)
        hit = (grain[a][:, None] != grain[near][None, :]) & (dd < d) & \
            (a[:, None] < near[None, :])
        for ia, jb in zip(*np.nonzero(hit)):
            out.append((int(a[ia]), int(near[jb]), float(d - dd[ia, jb])))
    return out


def max_overlap(pos: np.ndarray, grain: np.ndarray, d: float) -> float:
    """deepest overlap between sub-particles of different grains, as a fraction of d."""
    return max((depth for _, _, depth in overlaps(pos, grain, d)), default=0.0) / d


def separate(m: Model, cents: np.ndarray, quats: np.ndarray, max_iter: int = 200):
    """translate overlapping grains apart, rigidly, until no two touch.

    The affine expansion moves centroids apart, but two crossed rods (or a rod across a cube
    edge) can still overlap after it, their centroids being far apart while two of their
    sub-particles are not. Each overlapping pair is pushed apart along its sub-particles' line
    of centres, half the depth (plus a hair) each; a few sweeps remove every overlap. Spheres
    never need it. Returns the new centroids, the sweeps taken and the largest shift."""
    cents = cents.copy()
    start = cents.copy()
    d = m.d_p
    gidx = np.repeat(np.arange(len(cents)), m.n_sub)
    for sweep in range(max_iter):
        pos = expanded(m, cents, quats, 1.0)
        pairs = overlaps(pos, gidx, d)
        if not pairs:
            return cents, sweep, float(np.linalg.norm(cents - start, axis=1).max())
        push = np.zeros_like(cents)
        for i, j, depth in pairs:
            n = (pos[j] - pos[i]) / np.linalg.norm(pos[j] - pos[i])
            step = 0.5 * (depth + 1e-6 * d) * n
            push[gidx[i]] -= step
            push[gidx[j]] += step
        cents += push
    raise BuildError(f"overlaps left after {max_iter} separation sweeps")


def order_parameter(m: Model, quats) -> Optional[float]:
    """S = <P2(cos theta)> of the rod axes against the slug axis: 1 aligned, 0 isotropic,
    -1/2 all perpendicular. None for spheres and cubes."""
    if not m.grain.startswith("rod"):
        return None
    axes = np.stack([quat_to_matrix(q)[:, 0] for q in quats])
    c = axes[:, 2]
    return float(np.mean(1.5 * c * c - 0.5))


# --------------------------------------------------------------------------------------------
