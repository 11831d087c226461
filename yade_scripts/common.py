# -*- coding: utf-8 -*-
"""Shared by the YADE scripts, on YADE's own Python (csv module only: Debian's python3 has no
pandas): the parameter table, the code-neutral packing (harness/packing.py) and the paper's
contact law (ViscElMat + Law2_ScGeom_ViscElPhys_Basic, values from harness/mapping.py)."""
import csv
import gzip
import math
import os

from yade import utils
from yade.wrapper import (O, ViscElMat, ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb,
                          Bo1_Facet_Aabb, InteractionLoop, Ig2_Sphere_Sphere_ScGeom,
                          Ig2_Facet_Sphere_ScGeom, Ip2_ViscElMat_ViscElMat_ViscElPhys,
                          Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator, MatchMaker)
from yade.minieigenHP import Vector3


def table_cases(argv, strings):
    """the cases of a YADE parameter table: every line of argv[1], or the one line yade-batch
    names in PARAM_TABLE; columns in ``strings`` stay text, the others become floats."""
    if os.environ.get("PARAM_TABLE"):
        fname, line = os.environ["PARAM_TABLE"].rsplit(":", 1)
        lines = {int(line): utils.TableParamReader(fname).paramDict()[int(line)]}
    else:
        lines = utils.TableParamReader(argv[1]).paramDict()
    for k in sorted(lines):
        yield {kk: (v if kk in strings else float(v)) for kk, v in lines[k].items()}


def contact_law(p):
    """grain and target materials and the engines of the paper's law, no gravity.

    ViscElMat holds absolute kn, ks, cn (N/m, N s/m); cs = 0: no tangential dashpot in
    eq. (2.2); friction per material pair through MatchMaker (grain-grain mu_p, grain-target
    mu_T). Targets are facets: their contact point sits mid-overlap, as in LIGGGHTS."""
    gmat = O.materials.append(ViscElMat(kn=p["kn"], ks=p["ks"], cn=p["cn"], cs=0.0,
                                        frictionAngle=math.atan(p["muP"]), density=p["density"]))
    wmat = O.materials.append(ViscElMat(kn=p["knW"], ks=p["ksW"], cn=p["cnW"], cs=0.0,
                                        frictionAngle=math.atan(p["muT"])))
    fa, fw = math.atan(p["muP"]), math.atan(p["muT"])
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
            [Ip2_ViscElMat_ViscElMat_ViscElPhys(
                frictAngle=MatchMaker(matches=((gmat, gmat, fa), (gmat, wmat, fw))))],
            [Law2_ScGeom_ViscElPhys_Basic()]),
        NewtonIntegrator(damping=0.0, gravity=(0, 0, 0)),
    ]
    O.dt = p["dt"]
    return gmat, wmat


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
