# -*- coding: utf-8 -*-
"""Two-body contact cases (verification suite): spheres or rigid clumps against each other or a
fixed plane, with the paper's linear spring-dashpot law (ViscElMat, Law2_ScGeom_ViscElPhys_Basic).

Parameters come the YADE way, as a parameter table (one case per line, ``description`` column;
see yade.utils.TableParamReader). Run every line in one process:

    yade -n -x yade_scripts/contact_cases.py cases.table

or one line per process with ``yade-batch cases.table yade_scripts/contact_cases.py``
(yade-batch sets PARAM_TABLE). Table columns (SI units):

  description  case name; the trajectory (CSV) goes to <outdir>/<description>.traj
  packing      code-neutral packing CSV (harness/slug/packing.py): sub-particles with grain ids
  wall         1: a fixed target in the plane z = 0 is the second body; 0: two grains.
               The target is one large facet, as the slug targets are facets too: a facet puts
               the contact point in the middle of the overlap (a utils.wall puts it on the plane,
               which changes the friction lever arm by half the overlap)
  kn ks cn     grain material values (already doubled for YADE's a*b/(a+b) combination)
  knW ksW cnW  target material values
  muP muT      friction coefficients grain-grain and grain-target (MatchMaker per pair)
  dt nSteps    time step and steps to run
  outdir       folder for the trajectories

Each trajectory row: time, force on grain 0 (minus that on the wall, or on grain 1), and the
position, velocity and angular velocity of grain 0 (and of grain 1 in a pair).
"""
import csv
import os
import sys

from yade import utils

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x: argv[0] is this script
from common import contact_law, load_grains, table_cases  # noqa: E402


def run_case(p):
    O.reset()
    gmat, wmat = contact_law(p)
    other = None
    if p["wall"]:
        L = 20e-3  # one triangle containing a 20 mm disc around the origin: no edge is touched
        other = O.bodies.append(utils.facet([(-L, -L, 0), (2 * L, -L, 0), (-L, 2 * L, 0)],
                                            material=wmat, fixed=True))
    grain_ids = load_grains(p["packing"], gmat)  # rigid grains: clumps, exact mass, inertia
    if other is None:
        other = grain_ids[1]
    tracked = grain_ids[:2]
    rows = []
    for step in range(int(p["nSteps"])):
        O.step()
        f = -O.forces.f(other)  # force on grain 0 (the wall or grain 1 takes the reaction)
        row = [O.time, f[0], f[1], f[2]]
        for b in tracked:
            st = O.bodies[b].state
            row += list(st.pos) + list(st.vel) + list(st.angVel)
        rows.append(row)
    head = ["t", "fx", "fy", "fz"]
    for k in range(len(tracked)):
        head += [c + str(k) for c in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")]
    out = os.path.join(p["outdir"], p["description"] + ".traj")
    with open(out + ".part", "w") as f:
        w = csv.writer(f)
        w.writerow(head)
        w.writerows(rows)
    os.replace(out + ".part", out)


def main():
    for p in table_cases(sys.argv, ("description", "packing", "outdir")):
        run_case(p)
        print("case done:", p["description"], flush=True)


main()
