"""From the parameter model to each code's own input values.

The physics is one law (params.Model); the codes differ only in how they are told it:

* YADE ViscElMat holds per-*material* kn, ks, cn; a contact gets a1*a2/(a1+a2) of the two
  materials' values (measured, see docs/code-facts.md and tests/test_verification.py; the docstring's
  2*a1*a2/(a1+a2) is not what runs). Grain values are therefore doubled, and the target's are
  solved so that the grain-target contact gets the paper's value. Friction is per material pair
  through MatchMaker. YADE always clips the normal force at zero.
* LIGGGHTS hooke/stiffness takes per-type-pair values (type 1 grain, type 2 target) and, with
  absolute_damping on, the dashpot coefficient c = m_eff gamma_n itself: that keeps the
  sub-particle m_eff of eq. (2.1) inside rigid bodies (relative damping would use the body mass).
  limitForce on/off is the clip.
* LAMMPS pair granular: hooke with ``damping velocity`` (absolute coefficient), tangential
  linear_history with no tangential dashpot; ``limit_damping`` is the clip.
"""
from __future__ import annotations

from .params import Model, ParameterError

# a target dashpot "infinitely" larger than the grain's makes YADE's a*b/(a+b) return the grain's
_YADE_HUGE = 1e20


def _yade_partner(own: float, want: float, what: str) -> float:
    """x such that own*x/(own+x) == want (YADE's combination of two materials)."""
    if abs(want - own) <= 1e-12 * own:  # equal up to rounding: the target adds nothing
        return own * _YADE_HUGE
    if want > own:
        raise ParameterError(f"{what}: YADE's a*b/(a+b) material rule cannot make the grain-target "
                             f"value {want:.4g} exceed the grain material's {own:.4g}")
    return own * want / (own - want)


def yade_values(m: Model) -> dict:
    """ViscElMat values for the grain and target materials, and the friction coefficients."""
    if not m.clipped:
        raise ParameterError("option normal_force = unclipped cannot run in YADE: "
                             "Law2_ScGeom_ViscElPhys_Basic always clips the normal force at zero;"
                             " allowed for yade: clipped")
    kn, ks, cn = 2.0 * m.Kn, 2.0 * m.Ks, 2.0 * m.damping_coefficient("grain")
    return {
        "kn": kn, "ks": ks, "cn": cn,
        "knW": _yade_partner(kn, m.Kn, "Kn"),
        "ksW": _yade_partner(ks, m.Ks, "Ks"),
        "cnW": _yade_partner(cn, m.damping_coefficient("target"), "target dashpot"),
        "muP": m.mu_p, "muT": m.mu_T, "density": m.rho_p,
    }


def liggghts_vars(m: Model) -> dict:
    """-var overrides for liggghts_decks/contact_law.in."""
    return {
        "kn_gg": m.Kn, "kn_gt": m.Kn, "kt_gg": m.Ks, "kt_gt": m.Ks,
        "cn_gg": m.damping_coefficient("grain"), "cn_gt": m.damping_coefficient("target"),
        "mu_p": m.mu_p, "mu_T": m.mu_T, "clip": "on" if m.clipped else "off",
    }


def lammps_vars(m: Model) -> dict:
    """-var overrides for lammps_decks/contact_law.in (pair granular and fix wall/gran)."""
    return {
        "kn": m.Kn, "kt": m.Ks,
        "cn_gg": m.damping_coefficient("grain"), "cn_gt": m.damping_coefficient("target"),
        "mu_p": m.mu_p, "mu_T": m.mu_T, "clip": "limit_damping" if m.clipped else "",
    }


def for_code(code: str, m: Model) -> dict:
    return {"yade": yade_values, "liggghts": liggghts_vars, "lammps": lammps_vars}[code](m)


def yade_bond_values(m: Model) -> dict:
    """columns of yade_scripts/bonded_impact.py: the connector (params.Model.beam) as a
    CohFrictPhys, and what BondWatch needs for yield and failure"""
    if m.options["bond_contact"] != "replace":
        raise ParameterError("option bond_contact = sum cannot run in YADE: one interaction per "
                             "pair, so a connector replaces the contact of its two spheres while "
                             "it lives; allowed for yade: replace")
    b = m.beam
    return {"bondFailure": m.options["bond_failure"], "kaB": b.k_axial, "ksB": b.k_shear,
            "krB": b.k_bend, "ktB": b.k_twist, "Ny": b.N_y, "Mp": b.M_p, "Tp": b.T_p,
            "Vp": b.V_p, "epsF": b.eps_f, "Lb": b.L, "db": b.d}


# the cube's intact edges break only this many times above the beams' thresholds: finite,
# because bpm/rotational sizes its ghost cutoff from the largest threshold / stiffness
LAMMPS_INTACT_FACTOR = 100.0


# the deck of each LAMMPS bond style (the option lammps_bond)
LAMMPS_BOND_DECK = {"bpm": "in.bonded_impact", "plugin": "in.bonded_impact_plugin"}


def lammps_bond_vars(m: Model) -> dict:
    """-var overrides of the bonded deck of the option lammps_bond (LAMMPS_BOND_DECK; params:
    plugin for bond_failure = plastic, bpm for brittle and elastic unless chosen):

    * bpm (lammps_decks/in.bonded_impact): bpm/rotational's springs (K_r axial, K_s shear,
      K_t twist, K_b bending: that order) and breaking thresholds (F_r, F_s, tau_t, tau_b: the
      yield levels, the eps_f -> 0 limit of the paper's connector), or never breaking;
    * plugin (lammps_decks/in.bonded_impact_plugin): the beam/plastic plugin's bond_coeff
      values (harness/run/plugin.bond_values: plastic, or elastic and unbreakable; the cube's
      intact edges always are); the runner adds the built plugin's path (-var plugin)."""
    fail, style = m.options["bond_failure"], m.options["lammps_bond"]
    overlay = m.options["bond_contact"] == "sum"
    if style == "plugin":
        from ..run.plugin import bond_values
        return {**bond_values(m), "lj12": 1.0 if overlay else 0.0,
                "bond_yield": m.options["bond_yield"]}
    if fail == "plastic":   # params refuses the pair; kept for models built without it
        raise ParameterError("option bond_failure = plastic cannot run in LAMMPS bpm/rotational: "
                             "it is elastic up to a force/torque threshold, with no plastic "
                             "strain; allowed: lammps_bond = plugin")
    b = m.beam
    return {"b_kr": b.k_axial, "b_ks": b.k_shear, "b_kt": b.k_twist, "b_kb": b.k_bend,
            "b_fr": b.N_y, "b_fs": b.V_p, "b_tt": b.T_p, "b_tb": b.M_p,
            "intact_factor": LAMMPS_INTACT_FACTOR, "break": "no" if fail == "elastic" else "yes",
            "overlay": "yes" if overlay else "no", "lj12": 1.0 if overlay else 0.0}


# the cube's intact edges and the elastic limit: thresholds no stress reaches (bond_gran has
# no "never breaks" setting; its ghost cutoff does not depend on them)
LIGGGHTS_NEVER_PA = 1e30


def liggghts_bond_vars(m: Model) -> dict:
    """-var overrides of liggghts_decks/in.bonded_impact: the paper's connector as a
    LIGGGHTS_Flexible_Fibers bond_style gran bond (docs/bond-mapping.md section 5).

    bond_gran's section is a disc of radius ro min(r1, r2): ro = d_b / d_p gives the beam's
    A, I, J; its Young's and shear moduli are the beam's E and G, so the axial (E A/L),
    bending (E I/L) and twist (G J/L) springs are the beam's; its shear spring is G A/L on the
    tangential slip (no 12 E I/L^3 term, no shear-bending coupling: 1.5 times the B31 chord
    spring). It breaks (style 1) when |F_n|/A + |M_b| r/I reaches sigma_c or |F_t|/A +
    |M_t| r/J reaches tau_c: with sigma_c = Y_b and tau_c = Y_b/sqrt(3) (von Mises in pure
    shear), the brittle limit breaks at the first fibre's yield (axial N_y as ours, bending at
    the elastic moment 0.59 M_p, twist at 0.75 T_p; compression counts). No plasticity:
    bond_failure = plastic is refused."""
    fail = m.options["bond_failure"]
    if fail == "plastic":
        raise ParameterError("option bond_failure = plastic cannot run in LIGGGHTS: bond_style "
                             "gran is elastic up to a stress threshold, with no plastic strain; "
                             "allowed for liggghts: brittle, elastic (plastic: yade, lammps)")
    b = m.beam
    never = LIGGGHTS_NEVER_PA
    sigma, tau = (b.Y, b.Y / 3 ** 0.5) if fail == "brittle" else (never, never)
    return {"b_ro": b.d / b.L, "b_E": b.E, "b_G": b.G, "b_sigma": sigma, "b_tau": tau,
            "b_sigma2": never, "b_tau2": never,
            "contact": 1 if m.options["bond_contact"] == "replace" else 0}
