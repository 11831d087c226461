"""The scene of a slug impact (the paper's section 3): the target, its two halves and the slug
placed above it, in the frame every code shares.

Frame: the slug moves along -z at v0; the target plane passes through the origin with normal
n = (0, cos a, sin a) (a = alpha: 90 deg normal impact, 45 deg inclined). In-plane axes:
x (width) and t = (0, sin a, -cos a), along which the grains flow downhill ("positive y" in the
paper). The target is split at t = 0 into a bottom half (t < 0, "b") and an upper half
(t > 0, "u") for J_T^y (eq. 3.1).
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..model.grains import body_offsets
from ..model import vec

# target sizes of the paper: width x length along the slope
TARGET = {"normal": (50e-3, 50e-3), "inclined": (50e-3, 100e-3)}


def frame(alpha_deg: float):
    a = math.radians(alpha_deg)
    n = np.array([0.0, math.cos(a), math.sin(a)])
    t = np.array([0.0, math.sin(a), -math.cos(a)])
    return n, t


def target_size(alpha_deg: float):
    return TARGET["normal"] if abs(alpha_deg - 90.0) < 1e-9 else TARGET["inclined"]


def half_triangles(alpha_deg: float):
    """two triangles per half: {"b": [...], "u": [...]} of 3 vertices each."""
    n, t = frame(alpha_deg)
    W, Lt = target_size(alpha_deg)
    ex = np.array([1.0, 0.0, 0.0])
    out = {}
    for name, (w0, w1) in {"b": (-Lt / 2, 0.0), "u": (0.0, Lt / 2)}.items():
        c = [ex * -W / 2 + t * w0, ex * W / 2 + t * w0, ex * W / 2 + t * w1, ex * -W / 2 + t * w1]
        out[name] = [(c[0], c[1], c[2]), (c[0], c[2], c[3])]
    return out


def write_stl(path: str, tris, normal) -> None:
    lines = ["solid half"]
    for tri in tris:
        lines += [f"facet normal {normal[0]!r} {normal[1]!r} {normal[2]!r}", "outer loop"]
        lines += [f"vertex {float(v[0])!r} {float(v[1])!r} {float(v[2])!r}" for v in tri]
        lines += ["endloop", "endfacet"]
    lines.append("endsolid half")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def place_slug(pos: np.ndarray, radius: float, alpha_deg: float, gap: float) -> np.ndarray:
    """translate the slug along z so that its closest sub-particle is ``gap`` from the plane."""
    n, _ = frame(alpha_deg)
    dist = vec.dot(pos, n) - radius        # signed distance of each surface to the plane
    shift = gap - dist.min()
    return pos + np.array([0.0, 0.0, shift / n[2]])


GAP_OVER_DP = 0.5       # slug starts this far (in d_p) from the target


def prepare(grain: str, alpha: float, scale: str, model, work: str, packing=None):
    """the packing of the case, moving at v0, placed above the target; files for the code.

    packing: a given packing (e.g. one grain, harness/slug/packing.single_grain) instead of the
    slug of the scale; bonded grains get their connectors (harness/model/bonds.connect)."""
    from ..model import bonds
    from ..slug import build as slug
    from ..slug.packing import Packing
    if packing is None:
        spec = slug.spec_for(model.shape, scale, model.seed)
        src = slug.get(spec, progress=lambda s: None)
        p = Packing.read(src)
    else:
        p, src = packing, "given"
        ext = np.ptp(p.pos, axis=0) + 2 * p.radius.max()
        spec = GivenSpec(slug_D=float(max(ext[0], ext[1])), slug_L=float(ext[2]),
                         seed=model.seed)
    if model.bonded:
        p = bonds.connect(p)
    r = p.radius[0]
    p.pos = place_slug(p.pos, r, alpha, GAP_OVER_DP * 2 * r)
    p.vel = np.tile([0.0, 0.0, -model.v0], (p.n_sub, 1))
    n, _ = frame(alpha)
    halves = half_triangles(alpha)
    files = {}
    for h, tris in halves.items():
        files[h] = os.path.join(work, f"half_{h}.stl")
        write_stl(files[h], tris, n)
    allv = np.vstack([p.pos] + [np.array(t).reshape(-1, 3) for t in halves.values()])
    box = list(zip(allv.min(axis=0) - 8 * r, allv.max(axis=0) + 8 * r))  # slug and target
    return spec, src, p, files, box


def target_rows(alpha: float) -> np.ndarray:
    """rows x, t, n: lab vectors to the target's frame (LAMMPS' scenes run in it); ``@ R``
    takes a row vector of that frame back to the lab's"""
    n, t = frame(alpha)
    return np.vstack([[1.0, 0.0, 0.0], t, n])


@dataclass(frozen=True)
class GivenSpec:
    """the size of a given packing, where a slug's spec would be"""
    slug_D: float
    slug_L: float
    seed: int

    def key(self):
        return None


MS_STRETCH = 0.25 / 0.16  # multisphere slugs: inserted at volume fraction 0.16, not 0.25


def _prime_at_least(n: int) -> int:
    """LIGGGHTS' random seeds must be primes above 10000."""
    while any(n % k == 0 for k in range(2, int(n ** 0.5) + 1)):
        n += 1
    return n


def multisphere_scene(grain: str, alpha: float, spec, model, work: str, box) -> dict:
    """-var values of in.slug_impact_multisphere: the grain template (exact mass and inertia of
    harness/model/grains.py) and the insertion cylinder, of the slug's diameter and MS_STRETCH times
    its length, whose lowest rim point is GAP_OVER_DP d_p from the target."""
    from ..model.grains import inertia_tensor
    m = model
    off = body_offsets(grain, m.d_p)
    J = inertia_tensor(off, m.d_p, m.rho_p)
    spheres = " ".join(f"{float(c)!r}" for row in off for c in (*row, m.d_p / 2))
    # three different primes: LIGGGHTS refuses a template, distribution and insertion that
    # share a seed
    s_t = _prime_at_least(10007 + 1000 * spec.seed)
    s_d = _prime_at_least(s_t + 1)
    seed = _prime_at_least(s_d + 1)
    template = os.path.join(work, "template.in")
    with open(template, "w") as f:
        f.write(f"fix pts all particletemplate/multisphere {s_t} atom_type 1 density constant "
                f"{m.rho_p!r} nspheres {len(off)} ntry 1000000 spheres {spheres} type 1 "
                f"mass {m.m_grain!r} inertia_tensor "
                + " ".join(repr(float(J[i, j])) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)))
                + " use_density\n"
                f"fix pdd all particledistribution/discrete {s_d} 1 pts 1.0\n")
    n, _ = frame(alpha)
    R, Lz = spec.slug_D / 2, spec.slug_L * MS_STRETCH
    zs0 = (GAP_OVER_DP * m.d_p + R * n[1]) / n[2]          # rim point (0, -R, zs0) at the gap
    zs1 = zs0 + Lz
    (x0, x1), (y0, y1), (z0, z1) = box
    r = m.d_p / 2
    lo = [min(x0, -R - 8 * r), min(y0, -R - 8 * r), min(z0, zs0 - 8 * r)]
    hi = [max(x1, R + 8 * r), max(y1, R + 8 * r), max(z1, zs1 + 8 * r)]
    top = R * n[1] + zs1 * n[2]                              # farthest rim point from the plane
    return {"template": template, "n_grains": spec.model.n_grains, "seed": seed, "v0": m.v0,
            "rs": R, "zs0": zs0, "zs1": zs1, "stretch": MS_STRETCH,
            "xlo": lo[0], "xhi": hi[0], "ylo": lo[1], "yhi": hi[1], "zlo": lo[2], "zhi": hi[2],
            "t_tail": top / n[2] / m.v0 + 2 * spec.slug_D / m.v0,
            "box": list(zip(lo, hi))}


SNAP_DTBAR = 0.02       # snapshots (figures 5, 7) every 0.02 L/v0; the nearest kept per asked time


def contact_time(alpha: float, v0: float, d_p: float) -> float:
    """the instant of first contact (t = 0 of the paper's normalised time): the slug starts
    GAP_OVER_DP d_p from the plane and closes on it at v0 sin(alpha)."""
    return GAP_OVER_DP * d_p / (v0 * frame(alpha)[0][2])


def read_snapshots(code: str, work: str):
    """{step: DataFrame(grain, x, y, z, vx, vy, vz)} of the snapshot files in ``work``; the
    velocity is the grain's (the mean of its sub-particles' for LIGGGHTS rigid bodies)."""
    out = {}
    for f in os.listdir(work):
        m = re.match(r"snap\.(\d+)\.(dump|csv)$", f)
        if not m:
            continue
        path = os.path.join(work, f)
        if code == "liggghts":
            a = np.loadtxt(path, skiprows=9, ndmin=2)
            df = pd.DataFrame(a[:, 1:], columns=["grain", "x", "y", "z", "vx", "vy", "vz"])
            df["grain"] = df.grain.astype(int) - 1
            for c in ("vx", "vy", "vz"):
                df[c] = df.groupby("grain")[c].transform("mean")
        else:
            df = pd.read_csv(path)
        out[int(m.group(1))] = df
    return out
