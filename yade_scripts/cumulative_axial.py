# -*- coding: utf-8 -*-
"""Experiment (make exp-cumulative-axial), not the figures' connector: YADE's plastic
connector with the axial part of the paper's elastic-perfectly plastic beam read more fully,
to test why our psi falls so much faster with eps_f than the paper's.

    yade -n -x yade_scripts/cumulative_axial.py yade_scripts/bonded_impact.py case.table

Against yade_scripts/bonds.py (BondWatch.step, replaced here for this run only):
  - compressive yield: a connector's axial force is capped at N_y in compression as well as in
    tension (the plastic set unp moves, as YADE's C++ moves it in tension), the excess force
    taken back off both spheres;
  - the contact alongside the connector (the paper sums them): while the spheres overlap, a
    linear spring K_n un pushes them apart, so a yielded connector cannot let them pass
    through each other;
  - cumulative axial plastic strain: |d unp| summed over every step, in tension and
    compression (Abaqus' equivalent plastic strain), instead of the net tensile set.
Bending and twist are as in bonds.py (already cumulative). Failure: sum/L + theta_p d/(2L) +
phi_p d/(2 sqrt3 L) >= eps_f.
"""
import math
import os
import sys

from yade.wrapper import O

HERE = os.path.dirname(os.path.abspath(sys.argv[0]))
sys.path.insert(0, HERE)
import bonds  # noqa: E402
import wrapping  # noqa: E402

ACC = {}    # id(bond entry) -> [cumulative |d unp|, unp last step]


def step(self):
    p = self.p
    Mp, Tp, L, d, Ny = p["Mp"], p["Tp"], p["Lb"], p["db"], p["Ny"]
    Kn = p["kn"] / 2.0   # the table's kn is the material's: two in series give the paper's K_n
    for bd in self.watched:
        if not bd[8]:
            continue
        inter = bd[5]
        ph, geom = inter.phys, inter.geom
        acc = ACC.setdefault(id(bd), [0.0, 0.0])
        n = geom.normal
        un = geom.penetrationDepth
        fn = ph.normalForce.dot(n)               # > 0: compression
        if fn > Ny:                              # compressive yield (tension: in C++)
            ph.unp = un - Ny / ph.kn
            ph.normalForce = n * Ny
            excess = n * (fn - Ny)
            O.forces.addF(bd[0], excess)         # the law put -F on id1, +F on id2
            O.forces.addF(bd[1], -excess)
        if un > 0.0:                             # the contact alongside the connector
            fc = n * (Kn * un)
            O.forces.addF(bd[0], -fc)
            O.forces.addF(bd[1], fc)
        acc[0] += abs(ph.unp - acc[1])
        acc[1] = ph.unp
        bonds.cap_moments(bd, ph, Mp, Tp)
        eps = acc[0] / L + bd[6] * d / (2 * L) + bd[7] * d / (2 * math.sqrt(3.0) * L)
        if eps >= p["epsF"]:
            self.breaks(bd)


if True:   # (yade -x runs this file as __main__)
    bonds.BondWatch.step = step
    wrapping.run_scene(sys.argv[1:], globals())
