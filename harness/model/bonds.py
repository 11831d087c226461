"""The paper's beam connector (section 4, appendix) as a DEM bond: stiffnesses, strengths,
which sub-particles are joined, and the bond modes the time step must resolve.

Each connector is one beam of circular section d_b and length L = d_p between the centres of
two touching sub-particles, built in at both ends (Abaqus B31, elastic-perfectly plastic, Young's
modulus E_b, Poisson nu_b, yield strain Y_b/E_b, plastic failure strain eps_f). Its size is set by
eq. (4.1), Kb_bar = E_b A_b / (d_p K_n), and d_p/d_b.

A linear beam between two rigid spheres is exactly a bond with four springs acting on the
relative motion of the two ends (docs/bond-mapping.md derives it):

  axial    F_n = k_a u,          k_a  = E A / L
  shear    F_s = k_s (delta_t - L theta_avg)   (the chord rotation; YADE's ks and LAMMPS's Ks
                                   both act on this measure), k_s from the beam theory chosen
  bending  M_b = k_b dtheta_b,   k_b  = E I / L
  twist    M_t = k_t dtheta_t,   k_t  = G J / L

Strengths (fibre yield at Y_b = eps_y E_b): N_y = Y A (axial), M_p = Y d^3/6 (fully plastic
bending moment), T_p = (Y/sqrt 3) pi d^3/12 (fully plastic torque), V_p = 2 M_p / L (the shear a
built-in beam carries when both ends are plastic: Abaqus treats transverse shear elastically, so
shear is limited by the end moments). Plastic strain of the connector from the plastic parts of
its end displacements (one element, uniform strain): u_p / L + theta_p d / (2 L) +
phi_p d / (2 sqrt(3) L); it fails when that reaches eps_f.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np

from .grains import body_offsets

SHEAR_THEORIES = ("b31", "timoshenko", "euler_bernoulli", "parallel_bond")


@dataclass(frozen=True)
class Beam:
    L: float          # length = d_p (centre to centre of touching sub-particles)
    d: float          # section diameter d_b
    E: float
    nu: float
    eps_y: float
    eps_f: float
    shear: str = "b31"

    @property
    def A(self) -> float:
        return math.pi * self.d ** 2 / 4.0

    @property
    def I(self) -> float:  # noqa: E743 (second moment of area, the beam's own name)
        return math.pi * self.d ** 4 / 64.0

    @property
    def J(self) -> float:
        return 2.0 * self.I

    @property
    def G(self) -> float:
        return self.E / (2.0 * (1.0 + self.nu))

    @property
    def kappa(self) -> float:
        """Cowper's shear coefficient of a solid circular section"""
        return 6.0 * (1.0 + self.nu) / (7.0 + 6.0 * self.nu)

    # ---- stiffnesses --------------------------------------------------------------------
    @property
    def k_axial(self) -> float:
        return self.E * self.A / self.L

    @property
    def k_shear(self) -> float:
        """force per unit chord shear (delta_t - L theta_avg) of one element of the theory"""
        eb = 12.0 * self.E * self.I / self.L ** 3
        if self.shear == "euler_bernoulli":
            return eb
        if self.shear == "timoshenko":   # exact shear-flexible beam
            phi = 12.0 * self.E * self.I / (self.kappa * self.G * self.A * self.L ** 2)
            return eb / (1.0 + phi)
        if self.shear == "parallel_bond":   # a shear spring of the section on the chord slip
            return self.G * self.A / self.L
        if self.shear == "b31":
            # Abaqus B31: one linear element, one-point shear integration, with the
            # slenderness compensation factor 0.25: k = f_p kappa G A / L
            f_p = 1.0 / (1.0 + 0.25 * self.L ** 2 * self.A / (12.0 * self.I))
            return f_p * self.kappa * self.G * self.A / self.L
        raise ValueError(f"bond shear theory {self.shear!r}: allowed {', '.join(SHEAR_THEORIES)}")

    @property
    def k_bend(self) -> float:
        return self.E * self.I / self.L

    @property
    def k_twist(self) -> float:
        return self.G * self.J / self.L

    # ---- strengths ----------------------------------------------------------------------
    @property
    def Y(self) -> float:
        return self.eps_y * self.E

    @property
    def N_y(self) -> float:
        return self.Y * self.A

    @property
    def M_p(self) -> float:
        return self.Y * self.d ** 3 / 6.0

    @property
    def T_p(self) -> float:
        return self.Y / math.sqrt(3.0) * math.pi * self.d ** 3 / 12.0

    @property
    def V_p(self) -> float:
        return 2.0 * self.M_p / self.L

    # ---- the energy a connector takes to fail ---------------------------------------------
    def plastic_work_per_strain(self) -> dict:
        """plastic work per unit of the failure measure eps_p = u_p/L + theta_p d/(2L) +
        phi_p d/(2 sqrt3 L), each mode alone at its yield level: axial N_y L, a bending hinge
        M_p 2L/d, twist T_p 2 sqrt3 L/d [J]"""
        return {"axial": self.N_y * self.L, "bending": self.M_p * 2.0 * self.L / self.d,
                "twist": self.T_p * 2.0 * math.sqrt(3.0) * self.L / self.d}

    def least_work_to_fail(self, eps_f: float | None = None) -> float:
        """the least plastic work that takes one connector to eps_f (the cheapest mode; the
        elastic energy, below eps_y/eps_f of it, left out) [J]"""
        return (self.eps_f if eps_f is None else eps_f) * min(
            self.plastic_work_per_strain().values())

    def record(self) -> dict:
        return {"L": self.L, "d_b": self.d, "E_b": self.E, "G_b": self.G, "nu_b": self.nu,
                "A_b": self.A, "I_b": self.I, "J_b": self.J, "shear_theory": self.shear,
                "k_axial": self.k_axial, "k_shear": self.k_shear, "k_bend": self.k_bend,
                "k_twist": self.k_twist, "Y_b": self.Y, "N_y": self.N_y, "M_p": self.M_p,
                "T_p": self.T_p, "V_p": self.V_p, "eps_y": self.eps_y, "eps_f": self.eps_f}


# ------------------------------------------------------------------------------------------
# which sub-particles a grain's connectors join (indices into grains.body_offsets)
# ------------------------------------------------------------------------------------------
def topology(shape: str) -> List[Tuple[int, int, int]]:
    """(i, j, breakable) of every connector of a grain.

    Rods: each sphere to the next, all breakable (the paper's rods, section 4.2). Cubes
    (2x2x2): the 12 edges; the 4 edges along body x are the breakable beams of the paper's
    Fig. 10 and the other 8 stay intact, so a fully broken cube is two 2x2 flakes."""
    off = body_offsets(shape, 1.0)
    n = len(off)
    if shape.startswith("rod"):
        return [(k, k + 1, 1) for k in range(n - 1)]
    if shape == "cube8":
        out = []
        for i in range(n):
            for j in range(i + 1, n):
                diff = np.abs(off[j] - off[i]) > 1e-9
                if diff.sum() == 1:
                    out.append((i, j, int(diff[0])))
        return out
    raise ValueError(f"grain shape {shape!r} has no connectors (bonded: rods and cube8)")


def fragments(n_sub: int, intact: List[Tuple[int, int]]) -> List[List[int]]:
    """connected groups of a grain's sub-particles joined by the intact bonds"""
    parent = list(range(n_sub))

    def root(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for i, j in intact:
        parent[root(i)] = root(j)
    groups = {}
    for k in range(n_sub):
        groups.setdefault(root(k), []).append(k)
    return sorted(groups.values())


def ellipsoid_aspect_ratio(offsets: np.ndarray, d_p: float) -> float:
    """aspect ratio (longest / shortest semi-axis) of the ellipsoid with the same second
    moments of volume as the spheres (each sphere's own ( d_p/2)^2/5 included)"""
    c = offsets - offsets.mean(axis=0)
    S = (c.T @ c) / len(c) + np.eye(3) * (d_p / 2.0) ** 2 / 5.0
    w = np.linalg.eigvalsh(S)
    return float(math.sqrt(w[-1] / w[0]))


# ------------------------------------------------------------------------------------------
# the bond modes of a whole grain, for the critical time step
# ------------------------------------------------------------------------------------------
def stiffness_matrix(offsets: np.ndarray, bonds, beam: Beam, k_compression: float = 0.0
                     ) -> np.ndarray:
    """(6n, 6n) linear stiffness of the grain's bonds (dofs: u_x, u_y, u_z, theta_x, theta_y,
    theta_z per sphere). k_compression: a contact spring acting with the axial one (the
    paper's beam + contact sum), added as the stiffer, compressive, branch."""
    n = len(offsets)
    K = np.zeros((6 * n, 6 * n))
    ka = beam.k_axial + k_compression
    for i, j, _ in bonds:
        d = offsets[j] - offsets[i]
        L = float(np.linalg.norm(d))
        nrm = d / L
        # relative displacement at the midpoint: (u_j + th_j x (-n L/2)) - (u_i + th_i x (n L/2))
        B = np.zeros((6, 6 * n))

        def skew(v):
            return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        # th x a = -skew(a) th
        B[0:3, 6 * j:6 * j + 3] = np.eye(3)
        B[0:3, 6 * j + 3:6 * j + 6] = skew(nrm * L / 2.0)
        B[0:3, 6 * i:6 * i + 3] = -np.eye(3)
        B[0:3, 6 * i + 3:6 * i + 6] = skew(nrm * L / 2.0)
        B[3:6, 6 * j + 3:6 * j + 6] = np.eye(3)
        B[3:6, 6 * i + 3:6 * i + 6] = -np.eye(3)
        P = np.outer(nrm, nrm)
        D = np.zeros((6, 6))
        D[0:3, 0:3] = ka * P + beam.k_shear * (np.eye(3) - P)
        D[3:6, 3:6] = beam.k_twist * P + beam.k_bend * (np.eye(3) - P)
        K += B.T @ D @ B
    return K


def omega_max(offsets: np.ndarray, bonds, beam: Beam, m_p: float, d_p: float,
              k_compression: float = 0.0) -> float:
    """highest natural frequency of the free bonded grain (rad/s)"""
    n = len(offsets)
    I_p = m_p * d_p ** 2 / 10.0
    minv = np.tile([1 / m_p] * 3 + [1 / I_p] * 3, n)
    K = stiffness_matrix(offsets, bonds, beam, k_compression)
    s = np.sqrt(minv)
    w2 = np.linalg.eigvalsh(s[:, None] * K * s[None, :])
    return float(math.sqrt(max(w2.max(), 0.0)))


# ------------------------------------------------------------------------------------------
# a packing's connectors and, after a run, its fragments
# ------------------------------------------------------------------------------------------
def _grain_members(p):
    """the sub-particle ids of each grain, in file order"""
    order = np.argsort(p.grain, kind="stable")
    starts = np.searchsorted(p.grain[order], np.arange(p.n_grains + 1))
    return [order[starts[g]:starts[g + 1]] for g in range(p.n_grains)]


def connect(p):
    """the packing with every grain's connectors (packing.bonds: sub-particle ids i, j,
    breakable). Each sub-particle is matched to its place in the grain's body frame
    (grains.body_offsets) through the grain's orientation, so the cube's breakable edges are
    the ones along each grain's own body x."""
    from dataclasses import replace
    if p.centroids is None or p.quats is None:
        raise ValueError("the packing has no grain orientations (FILE.grains.csv): bonds need them")
    d_p = 2.0 * float(p.radius[0])
    off = body_offsets(p.shape, d_p)
    top = topology(p.shape)
    rows = []
    from .grains import quat_to_matrix
    for g, ids in enumerate(_grain_members(p)):
        local = (p.pos[ids] - p.centroids[g]) @ quat_to_matrix(p.quats[g])
        dist = np.linalg.norm(local[:, None, :] - off[None, :, :], axis=2)
        slot = dist.argmin(axis=1)
        if len(set(slot)) != len(off) or dist[np.arange(len(ids)), slot].max() > 1e-6 * d_p:
            raise ValueError(f"grain {g}: its sub-particles do not match a {p.shape} "
                             "in its recorded orientation")
        at = {int(s): int(i) for s, i in zip(slot, ids)}
        rows += [(at[a], at[b], brk) for a, b, brk in top]
    return replace(p, bonds=np.array(rows, int).reshape(-1, 3))


# the fewest failed connectors that leave a grain in more than one piece (psi counts those):
# one of a rod's; a cube splits only when its four breakable beams have all failed (its
# other edges never fail, section 4.1)
LEAST_FAILURES_TO_FRAGMENT = {"rod": 1, "cube8": 4}


def energy_bound(m) -> dict:
    """the energy bound of a bonded case: each grain's kinetic energy against the least plastic
    work that fragments it (LEAST_FAILURES_TO_FRAGMENT connectors taken to eps_f in their
    cheapest mode), and the largest psi that energy allows if all of it went into those
    connectors and nothing into the contacts' dashpots, friction or the rebound"""
    ke = 0.5 * m.m_grain * m.v0 ** 2
    n = LEAST_FAILURES_TO_FRAGMENT["rod" if m.shape.startswith("rod") else m.shape]
    w = n * m.beam.least_work_to_fail()
    return {"ke_grain_J": ke, "work_to_fragment_J": w, "psi_max": min(1.0, ke / w)}


def intact_overlap(m) -> float:
    """the target overlap (in d_p) an intact grain reaches alone: all of its energy into one
    sub-particle's linear spring, undamped, no rotation, v0 sqrt(m_grain / K_n) (linear in
    v0). For a lone grain a bound (the dashpot and the grain's turning make it shallower); in
    a slug the grains behind can push one deeper (tests/test_bonds.py)"""
    return m.v0 * math.sqrt(m.m_grain / m.Kn) / m.d_p


def fragment_counts(p, intact_mask) -> np.ndarray:
    """pieces each grain is in, given which of p.bonds are intact"""
    intact = p.bonds[np.asarray(intact_mask, bool)]
    per = {}
    for i, j, _ in intact:
        per.setdefault(int(p.grain[i]), []).append((int(i), int(j)))
    out = np.zeros(p.n_grains, int)
    for g, members in enumerate(_grain_members(p)):
        ids = [int(k) for k in members]
        loc = {k: n for n, k in enumerate(ids)}
        out[g] = len(fragments(len(ids), [(loc[i], loc[j]) for i, j in per.get(g, [])]))
    return out
