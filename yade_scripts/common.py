# -*- coding: utf-8 -*-
"""Shared by the YADE scripts, on YADE's own Python (csv module only: Debian's python3 has no
pandas): the parameter table, the code-neutral packing (harness/slug/packing.py), the
paper's contact law (ViscElMat + Law2_ScGeom_ViscElPhys_Basic, values from
harness/model/mapping.py), and the impact scenes' target, step loop, end test and outputs."""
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
    names in PARAM_TABLE, or (no table: a hand run) the script's defaults/<script>.table, the
    harness' own values for one smoke case (python -m harness hand-runs); columns in
    ``strings`` stay text, the others become floats."""
    if os.environ.get("PARAM_TABLE"):
        fname, line = os.environ["PARAM_TABLE"].rsplit(":", 1)
        lines = {int(line): utils.TableParamReader(fname).paramDict()[int(line)]}
    else:
        script = os.path.abspath(argv[0])
        default = os.path.join(os.path.dirname(script), "defaults",
                               os.path.basename(script).replace(".py", ".table"))
        lines = utils.TableParamReader(argv[1] if len(argv) > 1 else default).paramDict()
        if len(argv) <= 1:   # the defaults' input files lie beside their table
            for row in lines.values():
                for kk, v in row.items():
                    if kk in strings and os.path.isfile(os.path.join(os.path.dirname(default), v)):
                        row[kk] = os.path.join(os.path.dirname(default), v)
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


def load_halves(path, material):
    """the target's two halves, {"b": [facet ids], "u": [...]}, from the file of triangles"""
    halves = {"b": [], "u": []}
    with open(path) as f:
        for line in f:
            h, *v = line.split()
            v = [float(x) for x in v]
            halves[h].append(O.bodies.append(utils.facet(
                [v[0:3], v[3:6], v[6:9]], material=material, fixed=True)))
    return halves


def run_impact(p, halves, bodies, on_step=None, watch_extra=None):
    """step until the impact is over (see slug_impact.py), then write <description>.forces.csv
    (both halves' forces, every step), .watch.csv (kinetic energy and the deepest target
    overlap every watchEvery steps, for harness/run/watch.py; watch_extra() adds one
    column) and .final.csv (mass and velocity of every body); on_step() after each step"""
    facets = halves["b"] + halves["u"]
    n = Vector3(p["nx"], p["ny"], p["nz"])
    t = Vector3(0, p["nz"], -p["ny"])
    every, chunk = int(p["watchEvery"]), int(p["chunk"])
    rows, watch, finished = [], [], False
    for _ in range(int(p["maxChunks"])):
        for _ in range(chunk):
            O.step()
            fb = sum((O.forces.f(i) for i in halves["b"]), Vector3.Zero)
            fu = sum((O.forces.f(i) for i in halves["u"]), Vector3.Zero)
            rows.append((O.iter, fb[0], fb[1], fb[2], fu[0], fu[1], fu[2]))
            if O.iter % every == 0:
                deepest = max([i.geom.penetrationDepth for f in facets
                               for i in O.interactions.withBody(f) if i.isReal] or [0.0])
                watch.append((O.iter, utils.kineticEnergy(), deepest)
                             + ((watch_extra(),) if watch_extra else ()))
            if on_step:
                on_step()
        approach = max([-(O.bodies[b].state.vel.dot(n)) for b in bodies
                        if abs(O.bodies[b].state.pos[0]) < p["hw"]
                        and abs(O.bodies[b].state.pos.dot(t)) < p["hl"]
                        and O.bodies[b].state.pos.dot(n) > 0] or [0.0])
        load = sum(abs(v) for r in rows[-chunk:] for v in r[1:7]) * O.dt
        if load < p["impTol"] and (approach < p["vTol"] or O.time > p["tTail"]):
            finished = True
            break
    out = os.path.join(p["outdir"], p["description"])
    _write_csv(out + ".forces.csv", ["step", "fbx", "fby", "fbz", "fux", "fuy", "fuz"], rows)
    _write_csv(out + ".watch.csv", ["step", "ke", "overlap"]
               + (["bonds_broken"] if watch_extra else []), watch)
    _write_csv(out + ".final.csv", ["mass", "vx", "vy", "vz"],
               ((O.bodies[b].state.mass, *O.bodies[b].state.vel) for b in bodies))
    print("IMPACT OVER" if finished else "NOT FINISHED", p["description"], flush=True)
    return finished


def _write_csv(path, header, rows):
    with open(path, "w") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
