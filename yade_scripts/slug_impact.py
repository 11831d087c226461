# -*- coding: utf-8 -*-
"""A slug of grains (spheres or clumps) hits a rigid target made of two halves of facets; the
force on each half is summed every step, so the transmitted momenta and J_T^y (eq. 3.1)
integrate exactly. No gravity.

Parameters come as a YADE parameter table, one case per line (yade-batch style):

    yade -n -x yade_scripts/slug_impact.py case.table
    yade -n -x yade_scripts/slug_impact.py      (by hand: defaults/slug_impact.table, a smoke
                                                 case; outputs in the working folder)

  description  case name; outputs go to <outdir>/<description>.forces.csv and .final.csv
  packing      code-neutral packing CSV (harness/slug/packing.py), already placed above the target
  halves       file with 4 triangles, one per line: half x1 y1 z1 x2 y2 z2 x3 y3 z3
  kn ks cn knW ksW cnW muP muT density    contact law, as harness/model/mapping.yade_values gives it
  vz           slug velocity along z (negative: towards the target)
  nx ny nz     target normal; the impact is over when over a whole chunk the target took an
               impulse below impTol (sum of the force components' magnitudes times dt) and no
               grain above it (within its half-width hw along x and half-length hl along the
               slope) approaches faster than vTol, or, once t > tTail (the slug's tail
               arrived), on the impulse alone
  dt chunk maxChunks outdir
  watchEvery   steps between two readings of the run watch (kinetic energy, deepest overlap)
  snapSteps    figures 5 and 7 only: at these steps (colon-separated), each sub-particle's grain,
               position and its grain's velocity go to <outdir>/snap.<step>.csv; "none": none
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x: argv[0] is this
from common import contact_law, load_grains, load_halves, run_impact, table_cases  # noqa: E402


def write_snapshot(path, grains):
    """grain, position of each sub-particle and the velocity of its grain (the clump's)."""
    with open(path, "w") as f:
        w = csv.writer(f)
        w.writerow(["grain", "x", "y", "z", "vx", "vy", "vz"])
        for k, b in enumerate(grains):
            body = O.bodies[b]
            members = [O.bodies[m] for m in body.shape.members] if body.isClump else [body]
            for s in members:
                w.writerow((k, *s.state.pos, *body.state.vel))


def run_case(p):
    O.reset()
    gmat, wmat = contact_law(p)
    halves = load_halves(p["halves"], wmat)
    grains = load_grains(p["packing"], gmat, Vector3(0, 0, p["vz"]))
    snaps = set() if p["snapSteps"] == "none" else {int(k) for k in p["snapSteps"].split(":")}

    def snapshot():
        if O.iter in snaps:
            write_snapshot(os.path.join(p["outdir"], "snap.%d.csv" % O.iter), grains)
    run_impact(p, halves, grains, on_step=snapshot if snaps else None)


def main():
    for p in table_cases(sys.argv, ("description", "packing", "halves", "outdir",
                                          "snapSteps")):
        run_case(p)


main()
