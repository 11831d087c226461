# -*- coding: utf-8 -*-
"""Grains that fracture (section 4): bonded sub-particles hit the rigid target.

The scene of slug_impact.py (two halves of facets, forces every step, no gravity, the same end
test) with every sub-particle its own sphere and the connectors of bonds.py between them; the
rigid-grain scene keeps none of this machinery.

    yade -n -x yade_scripts/bonded_impact.py case.table

Columns: those of slug_impact.py (snapSteps is ignored), and
  bonds        the packing's FILE.bonds.csv (i, j, breakable)
  bondFailure  plastic | brittle | elastic (harness/model/specs.py BOND_OPTIONS)
  kaB ksB krB ktB    axial, shear, bending, twisting springs of one connector
  Ny Mp Tp Vp        its yield force, plastic moment, plastic torque, plastic shear
  epsF Lb db         plastic failure strain, connector length and section diameter
Outputs: <description>.forces.csv, .watch.csv, .final.csv (one row per sphere) and .bonds.csv
(the final state of every connector). By hand: `yade -n -x yade_scripts/bonded_impact.py` runs
defaults/bonded_impact.table (a smoke case).
"""
import os
import sys

from yade import utils

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x: argv[0] is this
from common import contact_law, load_halves, read_packing, run_impact, table_cases  # noqa: E402
from bonds import BondWatch, bonded_engines, read_bonds  # noqa: E402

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
    bonded_engines()
    halves = load_halves(p["halves"], wmat)
    body_of = load_spheres(p["packing"], gmat, Vector3(0, 0, p["vz"]))
    spheres = [body_of[k] for k in sorted(body_of)]
    bond_watch = BondWatch(p, read_bonds(p["bonds"]), body_of)
    if bond_watch.watched:   # plasticity and failure between the law and the integrator
        O.engines = O.engines[:-1] + [bond_watch.engine(), O.engines[-1]]
    run_impact(p, halves, spheres, watch_extra=lambda: bond_watch.n_broken)
    bond_watch.write(os.path.join(p["outdir"], p["description"]) + ".bonds.csv")


def main():
    for p in table_cases(sys.argv, ("description", "packing", "halves", "outdir",
                                    "snapSteps", "bonds", "bondFailure")):
        run_case(p)


main()
