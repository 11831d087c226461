# -*- coding: utf-8 -*-
"""A free rod of three spheres joined by two connectors (CohFrictPhys, elastic), set vibrating
in bending: the energy check of YADE's connector law (docs/bond-mapping.md).

    yade -n -x yade_scripts/bond_rod_vibration.py case.table
    yade -n -x yade_scripts/bond_rod_vibration.py   (by hand: defaults/bond_rod_vibration.table,
                                                     the smoke rods' connector at 0.05 rad)

The table (harness/studies/bond_checks.rod_vibration writes it from the parameter model):
  description outdir the output: <outdir>/<description>.txt
  d_p density        the sub-particles
  kaB ksB krB ktB    the connector's axial, shear, bending and twisting springs
  dt steps amp       the step, the number of steps, and the end spheres' initial spin over
                     the bending frequency (about the bending angle in rad)
Nothing dissipates, so the kinetic energy can never exceed its initial value (all the energy);
prints and writes one line: "KE_MAX_OVER_KE0 <value>". Measured in YADE 2023.02a
(tests/test_bonded.py): at most 1 at 2e-3 rad (the plastic connector's largest elastic
rotation) at t_e/80, x1.03 at t_e/40; 0.02-0.05 rad gains energy without bound, the faster
the larger the step.
"""
import math
import os
import sys

from yade import utils
from yade.wrapper import O
from yade.minieigenHP import Vector3

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from common import table_cases  # noqa: E402
from bonds import connector, free_bonded_scene  # noqa: E402

p = next(table_cases(sys.argv, ("description", "outdir")))
d, steps, amp = p["d_p"], int(p["steps"]), p["amp"]
mat = free_bonded_scene(p["density"], p["dt"])
ids = [O.bodies.append(utils.sphere((k * d, 0, 0), d / 2, material=mat)) for k in range(3)]
for a, b in ((0, 1), (1, 2)):
    connector(ids[a], ids[b], p)
w_b = math.sqrt(2 * p["krB"] / O.bodies[ids[0]].state.inertia[0])
O.bodies[ids[0]].state.angVel = Vector3(0, 0, amp * w_b)
O.bodies[ids[2]].state.angVel = Vector3(0, 0, -amp * w_b)
O.bodies[ids[1]].state.angVel = Vector3(0.5 * amp * w_b, 0, 0)
ke0 = utils.kineticEnergy()
top = 1.0
for _ in range(steps // 100):
    O.run(100, True)
    ke = utils.kineticEnergy() / ke0
    top = ke if not ke <= top else top   # NaN counts as the largest
print("KE_MAX_OVER_KE0 %r" % top)
with open(os.path.join(p["outdir"], p["description"] + ".txt"), "w") as f:
    f.write("KE_MAX_OVER_KE0 %r\n" % top)
