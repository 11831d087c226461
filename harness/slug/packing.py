"""The code-neutral packing: grains, their sub-particles and bonds, written once, read by every code.

Files (``FILE`` is what the user names):

* ``FILE``            CSV, one row per sub-particle:
                      ``id, grain, x, y, z, radius, vx, vy, vz`` (SI units; ``id`` from 0).
                      A rigid grain's velocity and spin are those of its sub-particles; ``grain``
                      groups them. Readable by pandas and by YADE's own Python (csv module).
* ``FILE.grains.csv`` CSV ``grain, cx, cy, cz, qw, qx, qy, qz``: centroid and orientation
                      (unit quaternion rotating harness/model/grains.py's body frame: rods along x,
                      cube faces normal to the axes); present for built slugs.
* ``FILE.bonds.csv``  CSV ``i, j, breakable`` (sub-particle ids); present only with bonds.
* ``FILE.json``       sidecar: shape, counts, density, provenance (seed, build parameters ...).

A built slug at rest is stored as its grains (the cache and results/packings):
``STEM.grains.csv.gz`` (the columns of FILE.grains.csv, gzip) and ``STEM.json``; its
sub-particles are derived from the shape's layout (grains.subparticle_positions) when it is
read. The build placed them with the same layout but in another order of operations, so about
1% of the coordinates differ from the derived ones in their last bit; ``STEM.residual.npz``
holds those differences (exact, as the difference of two close doubles is), so the stored slug
reads back bit for bit: a chaotic slug's rerun gives the committed run's numbers.

Writers for the codes' own formats (LIGGGHTS/LAMMPS ``read_data`` files) live here too, so that
every code starts from the identical state.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

from ..model.grains import body_offsets, quat_to_matrix, subparticle_positions
from ..model import vec
from ..io import atomic_write, csv_fault, json_fault, write_gz

COLUMNS = ("id", "grain", "x", "y", "z", "radius", "vx", "vy", "vz")
GRAIN_COLUMNS = ("grain", "cx", "cy", "cz", "qw", "qx", "qy", "qz")
STORED = ".grains.csv.gz"       # a stored packing: STEM + STORED, with STEM.json beside it


def stem(path: str) -> str:
    """STEM of a stored packing's path (its sidecar is STEM.json)"""
    return path[:-len(STORED)] if path.endswith(STORED) else path


def sidecar_path(path: str) -> str:
    return stem(path) + ".json" if path.endswith(STORED) else path + ".json"


@dataclass
class Packing:
    grain: np.ndarray                    # (N,) grain index of each sub-particle
    pos: np.ndarray                      # (N, 3)
    radius: np.ndarray                   # (N,)
    vel: np.ndarray                      # (N, 3)
    density: float
    shape: str
    bonds: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), int))  # i, j, breakable
    meta: Dict[str, Any] = field(default_factory=dict)
    centroids: Optional[np.ndarray] = None   # (n_grains, 3)
    quats: Optional[np.ndarray] = None       # (n_grains, 4) w, x, y, z

    @property
    def n_sub(self) -> int:
        return len(self.radius)

    @property
    def n_grains(self) -> int:
        return int(self.grain.max()) + 1 if len(self.grain) else 0

    @property
    def masses(self) -> np.ndarray:
        return np.pi / 6.0 * (2 * self.radius) ** 3 * self.density

    def sidecar(self) -> Dict[str, Any]:
        return {"shape": self.shape, "n_grains": self.n_grains, "n_subparticles": self.n_sub,
                "n_bonds": int(len(self.bonds)), "density": self.density,
                "mass": float(self.masses.sum()), **self.meta}

    # ---------------- code-neutral files -------------------------------------------------
    def write(self, path: str) -> None:
        rows = [COLUMNS] + [
            (i, int(self.grain[i]), *map(_num, self.pos[i]), _num(self.radius[i]),
             *map(_num, self.vel[i])) for i in range(self.n_sub)]
        atomic_write(path, "\n".join(",".join(map(str, r)) for r in rows) + "\n")
        if self.centroids is not None:
            atomic_write(path + ".grains.csv", "grain,cx,cy,cz,qw,qx,qy,qz\n" + "".join(
                f"{g}," + ",".join(map(_num, (*self.centroids[g], *self.quats[g]))) + "\n"
                for g in range(self.n_grains)))
        if len(self.bonds):
            atomic_write(path + ".bonds.csv", "i,j,breakable\n" + "".join(
                f"{i},{j},{b}\n" for i, j, b in self.bonds))
        atomic_write(path + ".json", json.dumps(self.sidecar(), indent=2, default=float) + "\n")

    def store(self, stem_: str) -> str:
        """the packing as its grains (STEM.grains.csv.gz, STEM.json); returns the path read()
        takes. Only a slug at rest without connectors is stored so (connectors are made from
        the shape's layout when a case runs: harness/model/bonds.connect)."""
        if self.centroids is None or len(self.bonds) or np.any(self.vel):
            raise ValueError("only a built slug at rest, without connectors, is stored as grains")
        residual = self.pos - subparticle_positions(self.shape, 2 * self.radius[0],
                                                    self.centroids, self.quats)
        if np.abs(residual).max(initial=0.0) > 1e-12:
            raise ValueError("the sub-particles are not the grains' layout: not stored as grains")
        text = ",".join(GRAIN_COLUMNS) + "\n" + "".join(
            f"{g}," + ",".join(map(_num, (*self.centroids[g], *self.quats[g]))) + "\n"
            for g in range(self.n_grains))
        path = stem_ + STORED
        write_gz(path, text)
        if np.any(residual):
            with open(stem_ + ".residual.part", "wb") as f:
                np.savez_compressed(f, residual=residual)
            os.replace(stem_ + ".residual.part", stem_ + ".residual.npz")
        atomic_write(stem_ + ".json", json.dumps({**self.sidecar(), "stored": "grains"},
                                                 indent=2, default=float) + "\n")
        return path

    @classmethod
    def _read_stored(cls, path: str, side: dict) -> "Packing":
        import gzip
        with gzip.open(path, "rt") as f:
            g = np.loadtxt(f, delimiter=",", skiprows=1, ndmin=2)
        cents, quats = g[:, 1:4], g[:, 4:8]
        shape, d_p = side["shape"], side["d_p"]
        n_sub = len(body_offsets(shape, d_p))
        pos = subparticle_positions(shape, d_p, cents, quats)
        if os.path.exists(stem(path) + ".residual.npz"):
            with np.load(stem(path) + ".residual.npz") as z:
                pos = pos + z["residual"]
        meta = {k: v for k, v in side.items() if k not in (
            "shape", "n_grains", "n_subparticles", "n_bonds", "density", "mass", "stored")}
        return cls(grain=np.repeat(np.arange(len(cents)), n_sub), pos=pos,
                   radius=np.full(len(pos), d_p / 2), vel=np.zeros_like(pos),
                   density=side["density"], shape=shape, meta=meta, centroids=cents,
                   quats=quats)

    @classmethod
    def read(cls, path: str) -> "Packing":
        with open(sidecar_path(path)) as f:
            side = json.load(f)
        if path.endswith(STORED):
            return cls._read_stored(path, side)
        a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        bonds = np.zeros((0, 3), int)
        if os.path.exists(path + ".bonds.csv"):
            bonds = np.loadtxt(path + ".bonds.csv", delimiter=",", skiprows=1, ndmin=2).astype(int)
        meta = {k: v for k, v in side.items() if k not in (
            "shape", "n_grains", "n_subparticles", "n_bonds", "density", "mass")}
        cents = quats = None
        if os.path.exists(path + ".grains.csv"):
            g = np.loadtxt(path + ".grains.csv", delimiter=",", skiprows=1, ndmin=2)
            cents, quats = g[:, 1:4], g[:, 4:8]
        return cls(grain=a[:, 1].astype(int), pos=a[:, 2:5], radius=a[:, 5], vel=a[:, 6:9],
                   density=side["density"], shape=side["shape"], bonds=bonds, meta=meta,
                   centroids=cents, quats=quats)

    @staticmethod
    def fault(path: str):
        """None if the packing at path reads whole, else (the file at fault, why): its sidecar
        is a JSON object and each CSV has its header, the sidecar's number of rows and no cut
        last line (a truncated file would otherwise load as a smaller packing)."""
        side, why = json_fault(sidecar_path(path))
        if side is None:
            return sidecar_path(path), why or "absent"
        if path.endswith(STORED):
            why = csv_fault(path, side.get("n_grains"), len(GRAIN_COLUMNS))
            return (path, why) if why else None
        files = [(path, side.get("n_subparticles"), len(COLUMNS))]
        if os.path.exists(path + ".grains.csv"):
            files.append((path + ".grains.csv", side.get("n_grains"), 8))
        if side.get("n_bonds") or os.path.exists(path + ".bonds.csv"):
            files.append((path + ".bonds.csv", side.get("n_bonds"), 3))
        for f, rows, cols in files:
            why = csv_fault(f, rows, cols)
            if why:
                return f, why
        return None

    def box(self, margin: float):
        """((xlo, xhi), (ylo, yhi), (zlo, zhi)) around every sub-particle, plus margin."""
        lo, hi = self.pos.min(axis=0) - margin, self.pos.max(axis=0) + margin
        return list(zip(lo, hi))

    # ---------------- LIGGGHTS / LAMMPS read_data --------------------------------------------
    def write_lammps_data(self, path: str, box, *, style: str, ntypes: int = 1,
                          omega=None) -> None:
        """A ``read_data`` file (``omega``: the sub-particles' spins, n x 3; default none).
        ``style``:

        * ``granular``                   LIGGGHTS spheres: id type diameter density x y z
        * ``hybrid granular molecular``  LIGGGHTS rigid grains: id type x y z diameter density mol
        * ``sphere``                     LAMMPS spheres: id type diameter density x y z
        * ``hybrid sphere molecular``    LAMMPS rigid grains: id type x y z diameter density mol
        * ``bpm/sphere``                 LAMMPS bonded grains: id mol type diameter density x y z,
                                         and a Bonds section (bond type 1 breakable, 2 intact)
        * ``hybrid granular bond/gran``  LIGGGHTS_Flexible_Fibers bonded grains: the rigid grains'
                                         Atoms lines and the same Bonds section
        Molecule ids are grain index + 1, which ``fix rigid ... molecule`` turns into bodies.
        """
        (x0, x1), (y0, y1), (z0, z1) = ((_num(a), _num(b)) for a, b in box)
        d = [_num(2.0 * r) for r in self.radius]
        rho = _num(self.density)
        # the title line must stay short: LIGGGHTS' read_data aborts on a long one
        lines = [f"# {self.shape} packing, {self.n_grains} grains, {self.n_sub} sub-particles "
                 "(harness/slug/packing.py)", "",
                 f"{self.n_sub} atoms", f"{ntypes} atom types"]
        bonded = style in ("bpm/sphere", "hybrid granular bond/gran")
        if style == "bpm/sphere":
            lines += [f"{len(self.bonds)} bonds", "2 bond types", "6 extra bond per atom",
                      "24 extra special per atom"]
        elif bonded:   # the fork sizes its per-atom bond arrays from the file
            lines += [f"{len(self.bonds)} bonds", "2 bond types"]
        lines += ["",
                 f"{x0} {x1} xlo xhi", f"{y0} {y1} ylo yhi", f"{z0} {z1} zlo zhi",
                 "", "Atoms", ""]
        for i in range(self.n_sub):
            x, y, z = (_num(c) for c in self.pos[i])
            if style in ("granular", "sphere"):
                lines.append(f"{i + 1} 1 {d[i]} {rho} {x} {y} {z}")
            elif style == "bpm/sphere":
                lines.append(f"{i + 1} {int(self.grain[i]) + 1} 1 {d[i]} {rho} {x} {y} {z}")
            elif style in ("hybrid granular molecular", "hybrid sphere molecular",
                           "hybrid granular bond/gran"):
                lines.append(f"{i + 1} 1 {x} {y} {z} {d[i]} {rho} "
                             f"{int(self.grain[i]) + 1}")
            else:
                raise ValueError(f"unknown data style {style!r}")
        lines += ["", "Velocities", ""]
        spin = (["0 0 0"] * self.n_sub if omega is None else
                [" ".join(_num(w) for w in row) for row in np.asarray(omega, float)])
        lines += [f"{i + 1} {' '.join(_num(v) for v in self.vel[i])} {spin[i]}"
                  for i in range(self.n_sub)]
        if bonded and len(self.bonds):
            lines += ["", "Bonds", ""]
            lines += [f"{k + 1} {1 if brk else 2} {i + 1} {j + 1}"
                      for k, (i, j, brk) in enumerate(self.bonds)]
        atomic_write(path, "\n".join(lines) + "\n")


def _num(x) -> str:
    """shortest text that reads back to the same double (quaternions and positions need it)."""
    return repr(float(x))


def single_grain(shape: str, d_p: float, density: float, centroid, quat, velocity,
                 meta: Dict[str, Any] | None = None) -> Packing:
    """one grain, placed and oriented, moving rigidly at ``velocity``."""
    R = quat_to_matrix(quat)
    pos = np.asarray(centroid, float) + vec.rotate(body_offsets(shape, d_p), R)
    n = len(pos)
    return Packing(grain=np.zeros(n, int), pos=pos, radius=np.full(n, d_p / 2.0),
                   vel=np.tile(np.asarray(velocity, float), (n, 1)), density=density,
                   shape=shape, meta=dict(meta or {}),
                   centroids=np.asarray(centroid, float).reshape(1, 3),
                   quats=vec.unit(quat).reshape(1, 4))


def concat(parts: List[Packing]) -> Packing:
    """several packings of the same density as one (grain and sub-particle ids renumbered)."""
    off, goff, grains, bonds = 0, 0, [], []
    for p in parts:
        grains.append(p.grain + goff)
        if len(p.bonds):
            bonds.append(p.bonds + [off, off, 0])
        off += p.n_sub
        goff += p.n_grains
    shapes = {p.shape for p in parts}
    return Packing(grain=np.concatenate(grains), pos=np.vstack([p.pos for p in parts]),
                   radius=np.concatenate([p.radius for p in parts]),
                   vel=np.vstack([p.vel for p in parts]), density=parts[0].density,
                   shape=shapes.pop() if len(shapes) == 1 else "mixed",
                   bonds=np.vstack(bonds) if bonds else np.zeros((0, 3), int),
                   meta=dict(parts[0].meta))
