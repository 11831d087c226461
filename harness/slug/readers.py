"""What each code sees when it reads a packing: total mass, momentum, centroid and inertia of the
slug, from YADE clumps, LIGGGHTS ``fix rigid`` bodies and LAMMPS ``fix rigid/small`` bodies,
against the same numbers computed here from the file. One packing, one initial state."""
from __future__ import annotations

import json
import os
import re
import tempfile

import numpy as np

from ..run import codes
from ..model import vec
from .packing import Packing


def expected(path: str, v0: float) -> dict:
    """mass, momentum, centroid and inertia tensor (about the centroid) of the sub-spheres."""
    p = Packing.read(path)
    m = p.masses
    M = m.sum()
    C = (m[:, None] * p.pos).sum(axis=0) / M
    r = p.pos - C
    J = np.zeros((3, 3))
    for mi, ri, rad in zip(m, r, p.radius):
        J += (mi * (float(vec.dot(ri, ri)) * np.eye(3) - np.outer(ri, ri))
              + 0.4 * mi * rad * rad * np.eye(3))
    return {"n_bodies": p.n_grains, "mass": M, "momentum": [0.0, 0.0, -M * v0],
            "centroid": C.tolist(), "inertia": J.tolist()}


def _parse_checks(log: str) -> dict:
    vals = {}
    for key, nums in re.findall(r"^CHECK (\w+) (.+)$", log, re.M):
        vals[key] = [float(x) for x in nums.split()]
    return vals


def seen_by(code: str, path: str, v0: float = 100.0) -> dict:
    p = Packing.read(path)
    integrator = "sphere" if p.n_sub == p.n_grains else "rigid"
    with tempfile.TemporaryDirectory(prefix=f"check-{code}-") as work:
        if code == "yade":   # YADE's Python reads the sub-particle CSV (no pandas there)
            out, pk = os.path.join(work, "seen.json"), os.path.join(work, "packing.csv")
            p.write(pk)
            table = os.path.join(work, "check.table")
            with open(table, "w") as f:
                f.write(f"packing density vz out\n{pk} {float(p.density)!r} {-v0!r} {out}\n")
            codes.run("yade", ["-n", "-x", os.path.join(codes.YADE_SCRIPTS, "packing_check.py"),
                               table], cwd=work, log_path=os.path.join(work, "log"))
            return json.load(open(out))
        deck_dir = codes.LIGGGHTS_DECKS if code == "liggghts" else codes.LAMMPS_DECKS
        data = os.path.join(work, "packing.data")   # what `harness pack` writes beside it
        p.write_lammps_data(data, p.box(margin=3 * p.radius.max()),
                            style="hybrid granular molecular"
                            if code == "liggghts" else "hybrid sphere molecular",
                            ntypes=2 if code == "liggghts" else 1)
        args = ["-in", os.path.join(deck_dir, "in.packing_check"), "-log", "none", "-echo",
                "none"]
        extra = {"ghost_cut": repr(8 * float(p.radius.max()))} if code == "lammps" else {}
        out = os.path.join(work, "seen.txt")
        args += codes.var_args({"deck_dir": deck_dir, "data": os.path.abspath(data),
                                "integrator": integrator, "v0": v0, "out": out, **extra})
        res = codes.run(code, args, cwd=work, log_path=os.path.join(work, "log"))
        m = re.search(r"(\d+) rigid bodies", res.log)
        return {**from_checks(code, open(out).read(), p), "n_bodies": int(m.group(1)) if m
                else p.n_sub}


def from_checks(code: str, text: str, p: Packing) -> dict:
    """what a deck printed (its CHECK lines), as seen_by returns it"""
    c = _parse_checks(text)
    xx, yy, zz, xy, yz, xz = c["inertia_points"]
    J = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    # the codes' group inertia counts atoms as points: add each sphere's own 2/5 m r^2
    J += np.eye(3) * float((0.4 * p.masses * p.radius**2).sum())
    return {"code": code, "mass": c["mass"][0], "momentum": c["momentum"],
            "centroid": c["centroid"], "inertia": J.tolist()}
