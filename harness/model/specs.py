"""The paper's table (section 2.4, and 2.1-2.3 for geometry and the slug): every parameter
with its default, unit, allowed range and source, the readings the paper leaves open as named
options, and the step bounds. harness/model/params.py builds the model from it; nothing derived is
typed here."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict


class ParameterError(ValueError):
    """A parameter is outside its allowed range. Raised before any code runs."""


# --------------------------------------------------------------------------------------
# The paper's table. Each entry: default, unit, allowed (lo, hi, lo_open, hi_open), source.
# --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Spec:
    default: Any
    unit: str
    lo: float | None
    hi: float | None
    lo_open: bool
    hi_open: bool
    source: str
    kind: type = float

    def range_text(self) -> str:
        lo = "-inf" if self.lo is None else repr(self.lo)
        hi = "inf" if self.hi is None else repr(self.hi)
        return f"{'(' if self.lo_open else '['}{lo}, {hi}{')' if self.hi_open else ']'}"

    def admits(self, v: float) -> bool:
        if not math.isfinite(v):
            return False
        if self.lo is not None and (v < self.lo or (self.lo_open and v == self.lo)):
            return False
        if self.hi is not None and (v > self.hi or (self.hi_open and v == self.hi)):
            return False
        return True


SPECS: Dict[str, Spec] = {
    # grains (section 2.4)
    "D": Spec(600e-6, "m", 0.0, None, True, True, "2.4: reference sphere diameter 600 um"),
    "rho_p": Spec(2700.0, "kg/m^3", 0.0, None, True, True, "2.4: sub-particle density"),
    "Kn": Spec(0.69e6, "N/m", 0.0, None, True, True, "2.4: normal spring constant"),
    "Ks_over_Kn": Spec(2.0 / 7.0, "-", 0.0, None, True, True, "2.4: Ks/Kn = 2/7"),
    "e": Spec(0.7, "-", 0.0, 1.0, True, False, "2.4: coefficient of restitution"),
    "mu_p": Spec(0.6, "-", 0.0, None, False, True, "2.4: sub-particle friction"),
    "mu_T": Spec(1.0, "-", 0.0, None, False, True, "2.4: target friction, varied 0..2"),
    # impact (sections 2, 3)
    "v0": Spec(100.0, "m/s", 0.0, None, True, True, "3: slug velocity 100 m/s"),
    "alpha": Spec(90.0, "deg", 0.0, 90.0, True, False, "2: target angle, 90 normal, 45 inclined"),
    # slug (sections 2, 2.3, 2.4)
    "slug_D": Spec(12.7e-3, "m", 0.0, None, True, True, "2: slug diameter 12.7 mm"),
    "slug_L": Spec(50e-3, "m", 0.0, None, True, True, "2: slug length 50 mm"),
    "volume_fraction": Spec(0.25, "-", 0.0, 0.64, True, False, "2.4: grain volume fraction"),
    # numerics (section 2.2: dt < t_e/10)
    "dt_over_te": Spec(0.1, "-", 0.0, None, True, True, "2.2: time step below t_e/10"),
    "seed": Spec(1, "-", 0, None, False, True, "packing seed (ours)", int),
}
# the paper's step, t_e/10, for every study that varies the step around it
PAPER_DT_OVER_TE = SPECS["dt_over_te"].default

# Interpretation options: where the paper admits more than one reading.
# value -> one-line meaning; the first listed is the default.
OPTIONS: Dict[str, Dict[str, str]] = {
    "normal_force": {
        "clipped": "F_n = max(0, Kn*delta + m_eff*gamma_n*d(delta)/dt): no tension at the end of a "
        "contact (what YADE always does; LIGGGHTS limitForce on; LAMMPS limit_damping)",
        "unclipped": "eq. (2.1) as written, including the small attractive force at the end of a "
        "contact (LIGGGHTS and LAMMPS only; YADE cannot do this)",
    },
    "damping": {
        "match_e": "gamma_n re-solved so that the grain-grain contact, under the chosen normal-force "
        "law, restitutes exactly e (identical to eq. 2.3 when unclipped)",
        "eq2.3": "gamma_n from eq. (2.3) as printed, whatever the clipping does to the restitution",
    },
    "target_damping": {
        "same_gamma": "eq. (2.1) read literally: the same gamma_n against the target, with m_eff = m_p "
        "(so the grain-target restitution is lower than e)",
        "same_e": "the target contact has its own gamma_n so that it restitutes e too",
    },
}

GRAIN_SHAPES = ("sphere", "rod2", "rod3", "rod4", "cube8")
# grains that fracture (section 4): the same sub-particles, joined by beam connectors
BONDED_GRAINS = ("rod2-bonded", "rod3-bonded", "rod4-bonded", "cube8-bonded")
ALL_GRAINS = GRAIN_SHAPES + BONDED_GRAINS

# the connector (section 4, eq. 4.1, appendix); these values and options exist only in the
# model of a bonded grain, so a rigid grain's record (and every cached rigid run) is unchanged
BOND_SPECS: Dict[str, Spec] = {
    "Kb_bar": Spec(10.0, "-", 0.0, None, True, True, "eq. 4.1: E_b A_b / (d_p K_n) = 10"),
    "dp_over_db": Spec(1.0, "-", 0.0, None, True, True, "4: d_p / d_b = 1"),
    "nu_b": Spec(0.17, "-", -1.0, 0.5, True, True, "4: connector Poisson ratio 0.17"),
    "eps_y": Spec(1e-3, "-", 0.0, None, True, True, "4: yield strain Y_b / E_b = 0.1%"),
    "eps_f": Spec(0.1, "-", 0.0, None, True, True, "4: plastic failure strain, varied (Figs 9-12)"),
}
BOND_OPTIONS: Dict[str, Dict[str, str]] = {
    "bond_shear": {
        "b31": "shear stiffness of one Abaqus B31 element (linear, one-point shear, slenderness "
        "factor 0.25): the paper's single Timoshenko element per connector",
        "timoshenko": "shear stiffness of the exact shear-flexible (Timoshenko) beam",
        "euler_bernoulli": "12 E I / L^3: no shear flexibility (2.7x stiffer in shear)",
        "parallel_bond": "G A / L on the chord slip, the parallel-bond spring (LIGGGHTS' "
        "bond_gran has only this one: 1.5x the B31 spring)",
    },
    "bond_failure": {
        "plastic": "elastic-perfectly plastic in tension (N_y), bending (M_p) and twist (T_p); "
        "fails at plastic strain eps_f (YADE's BondWatch; LAMMPS: the beam/plastic plugin)",
        "brittle": "elastic to failure, fails at the yield levels when F_r/N_y + |F_s|/V_p + "
        "|M_b|/M_p + |M_t|/T_p >= 1 (LAMMPS bpm/rotational's criterion; both codes): the "
        "eps_f -> 0 limit of the paper's connector",
        "elastic": "elastic, never fails (the appendix's calibration, Fig. A1)",
    },
    "bond_contact": {
        "replace": "while a connector lives it is the only force between its two sub-particles "
        "(YADE keeps one interaction per pair; LAMMPS overlay/pair no)",
        "sum": "connector and contact law act together (the paper, section 2.1; LAMMPS "
        "overlay/pair yes only)",
    },
    # the velocity unit of vbar0: the paper defines vbar0 twice (issue 16)
    "vbar0_unit": {
        "yield": "vbar0 = v0 / sqrt(Y_b / rho_p) (section 4.1; vbar0 = 0.226 is 20.0 m/s for "
        "rods)",
        "contact": "vbar0 = v0 / sqrt(K_n / (d_p rho_p)) (the Appendix's unit: its 0.13 is "
        "the 100 m/s of section 3; vbar0 = 0.226 is 177 m/s for rods)",
    },
    # where a connector starts to yield (issue 16): the paper's B31 beam with an elastic-
    # perfectly plastic material yields fibre by fibre; our connector per mode at once
    "bond_yield": {
        "hinge": "each mode yields as a whole at N_y, M_p, T_p (a plastic hinge; YADE's "
        "BondWatch and the plugin's default); fails on eps_p = u_p/L + theta_p d/2L + "
        "phi_p d/(2 sqrt3 L)",
        "fibre": "the section's fibres are elastic-perfectly plastic: bending yields first at "
        "the elastic moment (0.59 M_p), axial force and bending interact; fails on the "
        "outermost fibre's equivalent plastic strain (plus twist's); the LAMMPS plugin only",
    },
    # LAMMPS only; its default follows bond_failure (LAMMPS_BOND_DEFAULT), not the first listed
    "lammps_bond": {
        "plugin": "LAMMPS runs the connectors with our beam/plastic plugin (lammps_plugin/, "
        "docs/bond-mapping.md section 8): plastic as YADE's BondWatch, or elastic (never "
        "failing); the default for bond_failure = plastic",
        "bpm": "LAMMPS runs the connectors with bond_style bpm/rotational: brittle (its linear "
        "failure rule) or elastic; the default for bond_failure = brittle, elastic",
    },
}
# the readings of the paper that issue 16 names, in the order their tags are spelled, and each
# one's default (the first listed): one place for every table, figure and check that fills them
READING_NAMES = ("vbar0_unit", "bond_yield", "bond_contact")
READING_DEFAULTS = {n: next(iter(BOND_OPTIONS[n])) for n in READING_NAMES}


def with_reading_columns(df):
    """a table with every reading's column: one from before a reading had its column ran
    under that reading's default"""
    return df.assign(**{n: d for n, d in READING_DEFAULTS.items() if n not in df})


# the LAMMPS bond style each failure model gets unless lammps_bond is given; a summary's record
# leaves lammps_bond out where it is this default and the code is not LAMMPS (Model.record), so
# that the keys of cases that never chose it stay as they were
LAMMPS_BOND_DEFAULT = {"plastic": "plugin", "brittle": "bpm", "elastic": "bpm"}
LAMMPS_BOND_ALLOWED = {"plastic": ("plugin",), "brittle": ("bpm",), "elastic": ("bpm", "plugin")}
WHY_NOT_LAMMPS_BOND = {"plastic": "bpm/rotational has no plastic strain",
                        "brittle": "the plugin has no brittle rule: that is bpm/rotational's"}
# the paper's step bound t_e/10 sits above half the bond's critical step (rods: 0.61 of it),
# and t_e/20 (0.31 of it) is not enough either: measured, a YADE smoke slug of bonded rods gains
# kinetic energy (x1000 after 45,000 steps) at t_e/20 and is stable at t_e/40, once grains spin
# fast after rebounding (YADE's incremental shear spring is rotated with the contact each step;
# LAMMPS, whose shear comes from the quaternions, is stable at t_e/20). Bonded grains default to
# t_e/40 in both codes, so that the two codes run the same step
BONDED_DT_OVER_TE = 0.025

# a time step is refused above this fraction of the critical step (see dt_critical)
DT_SAFETY = 0.5
