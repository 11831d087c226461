# -*- coding: utf-8 -*-
"""Grains that fracture (section 4): bonded sub-particles hit the rigid target.

The scene of slug_impact.py (two halves of facets, forces every step, no gravity, the same end
test) with every sub-particle its own sphere and the connectors of bonds.py between them; the
rigid-grain scene keeps none of this machinery.

    yade -n -x yade_scripts/bonded_impact.py case.table

Columns: those of slug_impact.py (snapSteps is ignored), and
  bonds        the packing's FILE.bonds.csv (i, j, breakable)
  bondFailure  plastic | brittle | elastic (harness/params.py BOND_OPTIONS)
  kaB ksB krB ktB    axial, shear, bending, twisting springs of one connector
  Ny Mp Tp Vp        its yield force, plastic moment, plastic torque, plastic shear
  epsF Lb db         plastic failure strain, connector length and section diameter
Outputs: <description>.forces.csv, .final.csv (one row per sphere) and .bonds.csv (the final
state of every connector).
"""
import csv
import os
import sys

from yade import utils
from yade.wrapper import Ig2_Sphere_Sphere_ScGeom6D, Ig2_Facet_Sphere_ScGeom, \
    Law2_ScGeom6D_CohFrictPhys_CohesionMoment

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x: argv[0] is this
from common import contact_law, read_packing, table_cases  # noqa: E402
from bonds import BondWatch, read_bonds  # noqa: E402

bond_watch = None   # the PyRunner calls bond_watch.step()


def load_spheres(path, material, velocity):
    """every sub-particle its own sphere: {packing id: body id} (the bonds name packing ids)"""
    body_of = {}
    for subs in read_packing(path):
        for s in subs:
            bid = O.bodies.append(utils.sphere((s["x"], s["y"], s["z"]), s["radius"],
                                               material=material))
            O.bodies[bid].state.vel = velocity
            body_of[int(s["id"])] = bid
    return body_of


def run_case(p):
    global bond_watch
    O.reset()
    gmat, wmat = contact_law(p)
    # the contact law's engines, with rotations in the sphere-sphere geometry (the connectors'
    # moments need them) and the connectors' law beside the contact law
    loop = O.engines[2]
    loop.geomDispatcher.functors = [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Facet_Sphere_ScGeom()]
    loop.lawDispatcher.functors = list(loop.lawDispatcher.functors) + [
        Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True)]
    halves = {"b": [], "u": []}
    with open(p["halves"]) as f:
        for line in f:
            h, *v = line.split()
            v = [float(x) for x in v]
            halves[h].append(O.bodies.append(utils.facet(
                [v[0:3], v[3:6], v[6:9]], material=wmat, fixed=True)))
    body_of = load_spheres(p["packing"], gmat, Vector3(0, 0, p["vz"]))
    spheres = [body_of[k] for k in sorted(body_of)]
    bond_watch = BondWatch(p, read_bonds(p["bonds"]), body_of)
    if bond_watch.watched:   # plasticity and failure between the law and the integrator
        O.engines = O.engines[:-1] + [bond_watch.engine(), O.engines[-1]]
    facets = halves["b"] + halves["u"]
    n = Vector3(p["nx"], p["ny"], p["nz"])
    t = Vector3(0, p["nz"], -p["ny"])
    rows = []
    finished = False
    for chunk in range(int(p["maxChunks"])):
        for _ in range(int(p["chunk"])):
            O.step()
            fb = sum((O.forces.f(i) for i in halves["b"]), Vector3.Zero)
            fu = sum((O.forces.f(i) for i in halves["u"]), Vector3.Zero)
            # the run watch (harness/impact.py): kinetic energy every step, deepest target
            # overlap every 5th step, as in slug_impact.py
            deepest = max([i.geom.penetrationDepth for f in facets
                           for i in O.interactions.withBody(f) if i.isReal] or [0.0]) \
                if O.iter % 5 == 0 else 0.0
            rows.append((O.iter, fb[0], fb[1], fb[2], fu[0], fu[1], fu[2],
                         utils.kineticEnergy(), deepest, bond_watch.n_broken))
        approach = max([-(O.bodies[b].state.vel.dot(n)) for b in spheres
                        if abs(O.bodies[b].state.pos[0]) < p["hw"]
                        and abs(O.bodies[b].state.pos.dot(t)) < p["hl"]
                        and O.bodies[b].state.pos.dot(n) > 0] or [0.0])
        load = sum(abs(v) for r in rows[-int(p["chunk"]):] for v in r[1:7]) * O.dt
        if load < p["impTol"] and (approach < p["vTol"] or O.time > p["tTail"]):
            finished = True
            break
    out = os.path.join(p["outdir"], p["description"])
    with open(out + ".forces.csv", "w") as f:
        w = csv.writer(f)
        w.writerow(["step", "fbx", "fby", "fbz", "fux", "fuy", "fuz", "ke", "overlap",
                    "bonds_broken"])
        w.writerows(rows)
    with open(out + ".final.csv", "w") as f:
        w = csv.writer(f)
        w.writerow(["mass", "vx", "vy", "vz"])
        w.writerows((O.bodies[b].state.mass, *O.bodies[b].state.vel) for b in spheres)
    bond_watch.write(out + ".bonds.csv")
    print("IMPACT OVER" if finished else "NOT FINISHED", p["description"], flush=True)


def main():
    for p in table_cases(sys.argv, ("description", "packing", "halves", "outdir",
                                    "snapSteps", "bonds", "bondFailure")):
        run_case(p)


main()
