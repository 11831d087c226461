# -*- coding: utf-8 -*-
"""The paper's beam connectors in YADE 2023.02a (docs/bond-mapping.md says how and what
cannot be represented).

Every sub-particle is its own ViscElMat sphere, so every ordinary contact, and the contact of
two sub-particles whose connector broke, follows the paper's law. Each connector is an
interaction made with createInteraction whose physics is replaced by a CohFrictPhys, run by
Law2_ScGeom6D_CohFrictPhys_CohesionMoment (incremental form) beside the ViscEl law:

  kn, ks, kr, ktw     the beam's axial, chord-shear, bending and twisting springs
  normalAdhesion      N_y (plastic mode: perfectly plastic in tension, in C++; unp is the
                      plastic stretch), shearAdhesion: none (Abaqus treats shear elastically)

Bending and twisting yield are not in 2023.02a's law: BondWatch (a PyRunner between the
interaction loop and the integrator) caps |M_b| at M_p and |M_t| at T_p, adds the excess back
as torque so the capped moment is what acts this step, and accumulates the plastic rotations.
It also breaks connectors: plastic mode when u_p/L + theta_p d/(2L) + phi_p d/(2 sqrt3 L)
reaches eps_f; brittle mode (LAMMPS bpm/rotational's rule, for the cross-check) when
F_r/N_y + |F_s|/V_p + |M_b|/M_p + |M_t|/T_p >= 1. A broken connector's interaction is erased;
the collider makes a ViscEl contact of the pair when the spheres next touch.
"""
import csv
import math

from yade.wrapper import (O, CohFrictPhys, PyRunner, Ig2_Sphere_Sphere_ScGeom6D,
                          Ig2_Facet_Sphere_ScGeom, Law2_ScGeom6D_CohFrictPhys_CohesionMoment)
from yade import utils
from yade.minieigenHP import Vector3

HUGE = 1e30


def read_bonds(path):
    """(i, j, breakable) rows of a packing's FILE.bonds.csv (sub-particle ids)"""
    with open(path) as f:
        return [(int(r["i"]), int(r["j"]), int(r["breakable"])) for r in csv.DictReader(f)]


def bonded_engines(facets=True):
    """the engines of common.contact_law with what connectors need: rotations in the
    sphere-sphere geometry (their moments) and their law beside the contact law (facets:
    the target's facet-sphere geometry too)"""
    loop = O.engines[2]
    loop.geomDispatcher.functors = [Ig2_Sphere_Sphere_ScGeom6D()] + (
        [Ig2_Facet_Sphere_ScGeom()] if facets else [])
    loop.lawDispatcher.functors = list(loop.lawDispatcher.functors) + [
        Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True)]


def free_bonded_scene(density, dt):
    """the engines of connectors alone (no target, and contacts so soft that none acts: the
    spheres of the bond checks touch only through their connectors); returns the material"""
    from common import contact_law
    mat, _ = contact_law({"kn": 1.0, "ks": 1.0, "cn": 0.0, "knW": 1.0, "ksW": 1.0, "cnW": 0.0,
                          "muP": 0.0, "muT": 0.0, "density": density, "dt": dt})
    bonded_engines(facets=False)
    return mat


def connector(a, b, p, tension=HUGE):
    """the connector between bodies a and b: an interaction whose physics is the beam's four
    springs (table columns kaB, ksB, krB, ktB), yielding in tension at ``tension`` (C++)"""
    inter = utils.createInteraction(a, b)
    inter.phys = CohFrictPhys(
        kn=p["kaB"], ks=p["ksB"], kr=p["krB"], ktw=p["ktB"], momentRotationLaw=True,
        cohesionBroken=False, fragile=False, normalAdhesion=tension,
        shearAdhesion=HUGE, unpMax=-1.0, tangensOfFrictionAngle=0.0,
        cohesionDisablesFriction=True, maxRollPl=-1.0, maxTwistPl=-1.0)
    return inter


def cap_moments(bd, ph, Mp, Tp):
    """perfectly plastic bending and twist: |M_b| capped at M_p and |M_t| at T_p, the excess
    given back as torque (the law applied -M to id1, +M to id2) so the capped moment acts this
    step, the plastic rotations accumulated in bd[6] (theta_p) and bd[7] (phi_p)"""
    Mb, Mt = ph.moment_bending, ph.moment_twist
    mb, mt = Mb.norm(), Mt.norm()
    if mb > Mp or mt > Tp:
        _cap(bd, ph, Mb, Mt, mb, mt, Mp, Tp)


def _cap(bd, ph, Mb, Mt, mb, mt, Mp, Tp):
    """cap_moments once the moments are read and one is above its plastic value"""
    excess = Vector3.Zero
    if mb > Mp:
        bd[6] += (mb - Mp) / ph.kr
        excess = Mb * (1.0 - Mp / mb)
        ph.moment_bending = Mb * (Mp / mb)
    if mt > Tp:
        bd[7] += (mt - Tp) / ph.ktw
        excess = excess + Mt * (1.0 - Tp / mt)
        ph.moment_twist = Mt * (Tp / mt)
    O.forces.addT(bd[0], excess)
    O.forces.addT(bd[1], -excess)


class BondWatch:
    """creates the connectors and applies the plasticity and failure YADE's law lacks"""

    def __init__(self, p, rows, body_of):
        self.p = p
        self.mode = p["bondFailure"]
        # [id1, id2, i, j, breakable, interaction, theta_p, phi_p, alive, physics]: the
        # physics kept, as the interaction is (the law never replaces it), since its lookup is
        # a third of the watch's cost
        self.bonds = []
        for i, j, brk in rows:
            a, b = body_of[i], body_of[j]
            inter = connector(a, b, p, p["Ny"] if (self.mode == "plastic" and brk) else HUGE)
            self.bonds.append([a, b, i, j, brk, inter, 0.0, 0.0, True, inter.phys])
        self.watched = [bd for bd in self.bonds if bd[4] and self.mode != "elastic"]
        self.live = list(self.watched)   # the watched connectors not broken yet
        self.n_broken = 0

    def engine(self):
        return PyRunner(command="bond_watch.step()", iterPeriod=1, label="bondWatchRunner")

    def step(self):
        # every connector every step, in Python: the loops read each value once (the watch
        # is most of a plastic run's cost); the arithmetic is cap_moments' and the rules'
        n_broken = self.n_broken
        if self.mode == "plastic":
            self._plastic()
        else:
            self._brittle()
        if self.n_broken != n_broken:
            self.live = [bd for bd in self.live if bd[8]]

    def _plastic(self):
        p = self.p
        Mp, Tp, L, d, eps_f = p["Mp"], p["Tp"], p["Lb"], p["db"], p["epsF"]
        s3 = math.sqrt(3.0)
        for bd in self.live:
            ph = bd[9]
            Mb, Mt = ph.moment_bending, ph.moment_twist
            mb, mt = Mb.norm(), Mt.norm()
            if mb > Mp or mt > Tp:
                _cap(bd, ph, Mb, Mt, mb, mt, Mp, Tp)
            if -ph.unp / L + bd[6] * d / (2 * L) + bd[7] * d / (2 * s3 * L) >= eps_f:
                self.breaks(bd)

    def _brittle(self):
        p = self.p
        Ny, Vp, Mp, Tp = p["Ny"], p["Vp"], p["Mp"], p["Tp"]
        for bd in self.live:
            ph = bd[9]
            n = bd[5].geom.normal
            if (-ph.normalForce.dot(n) / Ny + ph.shearForce.norm() / Vp
                    + ph.moment_bending.norm() / Mp + ph.moment_twist.norm() / Tp) >= 1.0:
                self.breaks(bd)

    def breaks(self, bd):
        bd[8] = False
        self.n_broken += 1
        O.interactions.erase(bd[0], bd[1])

    def write(self, path):
        """final bond state: i, j (packing ids), breakable, intact, plastic strain parts"""
        L, d = self.p["Lb"], self.p["db"]
        with open(path, "w") as f:
            w = csv.writer(f)
            w.writerow(["i", "j", "breakable", "intact", "u_p_over_L", "theta_p", "phi_p"])
            for a, b, i, j, brk, inter, th, phi, alive, _ in self.bonds:
                up = -inter.phys.unp / L if alive and inter.isReal else float("nan")
                w.writerow((i, j, brk, int(alive), up, th, phi))
