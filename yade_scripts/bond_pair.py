# -*- coding: utf-8 -*-
"""Two spheres joined by one connector (yade_scripts/bonds.py), free in space: the stiffness
check of the connector. Started in one of its modes, the pair vibrates at that mode's
frequency, from which the harness reads the spring back (harness/studies/bond_checks.py).

    yade -n -x yade_scripts/bond_pair.py pair.table

Columns: description outdir d_p density kaB ksB krB ktB dt nsteps mode amp
  mode   axial (relative velocity amp along the axis), bending (spins +-amp about y),
         twist (spins +-amp about the axis x), shear (transverse velocities +-amp/2 along y
         and the spin about z that cancels their angular momentum: the chord-shear mode)
Writes <outdir>/<description>.csv: step, separation, relative spin about x, about y,
relative velocity along y.
"""
import csv
import os
import sys

from yade import utils
from yade.wrapper import O

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from common import table_cases  # noqa: E402
from bonds import connector, free_bonded_scene  # noqa: E402


def run_case(p):
    O.reset()
    gmat = free_bonded_scene(p["density"], p["dt"])
    r = p["d_p"] / 2
    a = O.bodies.append(utils.sphere((0, 0, 0), r, material=gmat))
    b = O.bodies.append(utils.sphere((p["d_p"], 0, 0), r, material=gmat))
    connector(a, b, p)
    w = p["amp"]
    if p["mode"] == "axial":
        O.bodies[a].state.vel, O.bodies[b].state.vel = (-w / 2, 0, 0), (w / 2, 0, 0)
    elif p["mode"] == "bending":
        O.bodies[a].state.angVel, O.bodies[b].state.angVel = (0, w, 0), (0, -w, 0)
    elif p["mode"] == "twist":
        O.bodies[a].state.angVel, O.bodies[b].state.angVel = (w, 0, 0), (-w, 0, 0)
    elif p["mode"] == "shear":
        I = O.bodies[a].state.inertia[2]
        spin = -O.bodies[a].state.mass * (w / 2) * p["d_p"] / (2 * I)
        O.bodies[a].state.vel, O.bodies[b].state.vel = (0, -w / 2, 0), (0, w / 2, 0)
        O.bodies[a].state.angVel = O.bodies[b].state.angVel = (0, 0, spin)
    else:
        raise ValueError("mode %s: allowed axial, bending, twist, shear" % p["mode"])
    rows = []
    for _ in range(int(p["nsteps"])):
        O.step()
        sa, sb = O.bodies[a].state, O.bodies[b].state
        rows.append((O.iter, (sb.pos - sa.pos).norm(), sb.angVel[0] - sa.angVel[0],
                     sb.angVel[1] - sa.angVel[1], sb.vel[1] - sa.vel[1]))
    with open(os.path.join(p["outdir"], p["description"] + ".csv"), "w") as f:
        wr = csv.writer(f)
        wr.writerow(["step", "separation", "spin_x", "spin_y", "vrel_y"])
        wr.writerows(rows)


for p in table_cases(sys.argv, ("description", "outdir", "mode")):
    run_case(p)
