# -*- coding: utf-8 -*-
"""Reading the code-neutral packing (harness/packing.py) into YADE, with YADE's own Python
(csv module only: Debian's python3 has no pandas). Imported by the slug scripts."""
import csv
import gzip

from yade import utils
from yade.wrapper import O
from yade.minieigenHP import Vector3


def read_packing(path):
    """sub-particle rows grouped by grain: [[{x, y, z, radius, vx, vy, vz}, ...], ...]"""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    grains = {}
    for r in rows:
        grains.setdefault(int(r["grain"]), []).append(r)
    return [grains[g] for g in sorted(grains)]


def load_grains(path, material, velocity=None):
    """one body per grain: a sphere, or a clump of its sub-spheres (exact mass and inertia).
    velocity: the same for every grain, else each grain's from the file. Returns body ids."""
    ids = []
    for subs in read_packing(path):
        spheres = [utils.sphere((s["x"], s["y"], s["z"]), s["radius"], material=material)
                   for s in subs]
        if len(spheres) == 1:
            bid = O.bodies.append(spheres[0])
        else:
            bid, _ = O.bodies.appendClumped(spheres)
        O.bodies[bid].state.vel = velocity if velocity is not None else Vector3(
            subs[0]["vx"], subs[0]["vy"], subs[0]["vz"])
        ids.append(bid)
    return ids
