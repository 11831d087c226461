# -*- coding: utf-8 -*-
"""Load a code-neutral packing as YADE clumps and report what YADE sees: mass, momentum,
centroid and inertia of the whole slug (tests/test_slug.py::test_every_code_sees_the_same_slug:
every code starts from the same state).

    yade -n -x yade_scripts/packing_check.py TABLE      (columns: packing density vz out)
    yade -n -x yade_scripts/packing_check.py            (a hand run: defaults/packing_check.table,
                                                          the smoke rods' packing)

Every grain becomes a clump of its sub-spheres (O.bodies.appendClumped: exact mass and inertia
of non-overlapping members), or a plain sphere for one-sphere grains, moving at (0, 0, VZ).
"""
import json
import sys

import os  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))  # yade -x: argv[0] is this script
from common import load_grains, table_cases  # noqa: E402

p = next(table_cases(sys.argv, ("description", "packing", "out")))
packing, vz, out = p["packing"], p["vz"], p["out"]
mat = O.materials.append(ViscElMat(density=p["density"]))
ids = load_grains(packing, mat, Vector3(0, 0, vz))
M = sum(O.bodies[b].state.mass for b in ids)
P = sum((O.bodies[b].state.mass * O.bodies[b].state.vel for b in ids), Vector3.Zero)
C = sum((O.bodies[b].state.mass * O.bodies[b].state.pos for b in ids), Vector3.Zero) / M
J = Matrix3.Zero
for b in ids:
    st = O.bodies[b].state
    R = st.ori.toRotationMatrix()
    Jb = R * Matrix3(st.inertia[0], 0, 0, 0, st.inertia[1], 0, 0, 0, st.inertia[2]) * R.transpose()
    r = st.pos - C
    J += Jb + st.mass * (r.dot(r) * Matrix3.Identity - r.outer(r))
json.dump({"code": "yade", "n_bodies": len(ids), "mass": M, "momentum": list(P),
           "centroid": list(C), "inertia": [[J[i, j] for j in range(3)] for i in range(3)]},
          open(out, "w"))
