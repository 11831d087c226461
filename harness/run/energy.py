"""The energy budget of a bonded run (LAMMPS decks: lammps_decks/target_plate.in's ENERGY line,
the plugin's PLUGIN WORK line; docs/bond-mapping.md section 10; LIGGGHTS_Flexible_Fibers:
the BUDGET line of liggghts_decks/impact_run_bonded.in, from fix energy/budget of
liggghts_fork/energy_budget.patch).

Every term is measured on its own (none is the remainder):
    E_mech(0) = KE + E_bonds + E_contacts            (at the end, of what is left in the box)
              + W_dashpot + W_friction               (grain-grain, grain-target)
              + W_plastic                            (the plugin's connectors, per mode)
              + E_released                           (elastic energy of connectors when they broke)
              + E_out                                (grains deleted on leaving the box)
              - E_created                            (what a code puts in on its own: LIGGGHTS)
              + residual
The budget closes when |residual| <= ENERGY_TOL E_kin(0); a run whose budget stays open is
flagged like an open momentum balance. bpm/rotational gives no connector energies: its budget
is recorded, not judged."""
from __future__ import annotations

import re

ENERGY_TOL = 1e-2       # the 1% of the initial kinetic energy
MODES = ("tension", "bending", "twist")
_ENERGY = ("ke_trans", "ke_rot", "bonds_elastic", "contact_n_gg", "contact_t_gg",
           "contact_n_gt", "contact_t_gt", "dashpot_gg", "friction_gg", "dashpot_gt",
           "friction_gt", "mech0", "ke0", "out_mech", "out_plastic")


def _floats(line: str) -> list:
    return [float(v) for v in line.split()]


def from_log(log: str) -> dict | None:
    """the budget of one LAMMPS bonded run from its log; None when the deck printed none"""
    got = re.search(r"^ENERGY (.+)$", log, re.M)
    if not got:
        return None
    e = dict(zip(_ENERGY, _floats(got.group(1))))
    work = re.search(r"^PLUGIN WORK (.+)$", log, re.M)
    if work:
        v = _floats(work.group(1))
        e["released"] = v[0]
        e.update({f"plastic_{k}_live": v[1 + i] for i, k in enumerate(MODES)})
        e.update({f"plastic_{k}_broken": v[4 + i] for i, k in enumerate(MODES)})
    return budget(e, measured_release=bool(work))


# fix energy/budget's 24 elements (liggghts_fork/energy_budget.patch), then the deck's e_out
_LIGGGHTS = ("ke_trans", "ke_rot", "bond_axial", "bond_shear", "bond_bending", "bond_twist",
             "contact_n_gg", "contact_t_gg", "contact_n_gt", "contact_t_gt",
             "dashpot_n_gg", "dashpot_t_gg", "friction_gg", "dashpot_n_gt", "dashpot_t_gt",
             "friction_gt", "dashpot_bonds", "released_stress", "released_face",
             "created_by_setups", "mech0", "ke0", "mech_now", "created_by_reopened_contacts",
             "out_mech")
# energy LIGGGHTS_Flexible_Fibers creates by itself (measured by the fix, docs/code-facts.md):
# what a run's setup puts into the bonds (bond_gran advanced its springs again there until
# liggghts_fork/setup_bond_history.patch; now round-off), and the overlap a pair whose compressed
# connector breaks with its contact replaced (disableNormalContact 1) gets its contact back with
CREATED = ("created_by_setups", "created_by_reopened_contacts")


def from_liggghts_log(log: str) -> dict | None:
    """the budget of one LIGGGHTS_Flexible_Fibers bonded run from its log; None without one"""
    got = re.search(r"^BUDGET (.+)$", log, re.M)
    if not got:
        return None
    v = dict(zip(_LIGGGHTS, _floats(got.group(1))))
    e = {k: v[k] for k in ("ke_trans", "ke_rot", "contact_n_gg", "contact_t_gg", "contact_n_gt",
                           "contact_t_gt", "friction_gg", "friction_gt", "mech0", "ke0",
                           "out_mech", "dashpot_bonds")}
    e["bonds_elastic"] = sum(v[f"bond_{k}"] for k in ("axial", "shear", "bending", "twist"))
    e["dashpot_gg"] = v["dashpot_n_gg"] + v["dashpot_t_gg"]
    e["dashpot_gt"] = v["dashpot_n_gt"] + v["dashpot_t_gt"]
    e["released"] = v["released_stress"] + v["released_face"]
    e["out_plastic"] = 0.0
    return budget(e, measured_release=True, created={k: v[k] for k in CREATED})


def budget(e: dict, measured_release: bool, created: dict | None = None) -> dict:
    """the closed budget: every term over E_kin(0), and the residual; ``created``: energy the
    code put in by itself (a source beside E_mech(0), each measured)"""
    ke0 = e["ke0"]
    plastic = {k: e.get(f"plastic_{k}_live", 0.0) + e.get(f"plastic_{k}_broken", 0.0)
               for k in MODES}
    terms = {
        "kinetic_end": e["ke_trans"] + e["ke_rot"],
        "bonds_elastic_end": e["bonds_elastic"],
        "contacts_elastic_end": sum(e[k] for k in ("contact_n_gg", "contact_t_gg",
                                                   "contact_n_gt", "contact_t_gt")),
        "dashpot_grain_grain": e["dashpot_gg"], "dashpot_grain_target": e["dashpot_gt"],
        "friction_grain_grain": e["friction_gg"], "friction_grain_target": e["friction_gt"],
        **{f"plastic_{k}": plastic[k] for k in MODES},
        "released_by_broken": e.get("released", 0.0),
        "carried_out": e["out_mech"] + e["out_plastic"],
    }
    if "dashpot_bonds" in e:
        terms["dashpot_bonds"] = e["dashpot_bonds"]
    created = created or {}
    residual = e["mech0"] + sum(created.values()) - sum(terms.values())
    out = {"ke0_J": ke0, "mech0_over_ke0": e["mech0"] / ke0,
           **{f"{k}_over_ke0": v / ke0 for k, v in terms.items()},
           "plastic_work_over_ke0": sum(plastic.values()) / ke0,
           **{f"{k}_over_ke0": v / ke0 for k, v in created.items()},
           "residual_over_ke0": residual / ke0, "tolerance": ENERGY_TOL,
           "released_measured": measured_release}
    # bpm/rotational: no connector energy (its single() returns none, no log at failure), so
    # its residual is their sum: recorded, not judged
    out["closes"] = bool(abs(residual) <= ENERGY_TOL * ke0) if measured_release else None
    return out


# why a bonded run in these codes carries no budget (docs/code-facts.md)
NOT_MEASURED = {
    "yade": "YADE's ViscEl contact law tracks no dissipation (O.energy holds no dashpot or "
            "friction work), and summing their power over the interactions in the scene's "
            "Python every step would cost about 15 times the run (measured: 23 us an "
            "interaction a pass, some 2,000 interactions in a smoke slug, 3.2 ms a step)",
}


def verdict(b: dict | None) -> tuple[str, str]:
    """('', '') when the budget closes or cannot be judged, else ('unstable', why)"""
    if b is None or b["closes"] is None:
        return "", ""
    if not b["closes"]:
        return "unstable", (f"energy budget open: residual {b['residual_over_ke0']:+.2e} of the "
                            f"initial kinetic energy (allowed {ENERGY_TOL:g})")
    made = sum(b.get(f"{k}_over_ke0", 0.0) for k in CREATED)
    if made > ENERGY_TOL:
        return "unstable", (f"the code created {made:.2e} of the initial kinetic energy by "
                            f"itself (allowed {ENERGY_TOL:g}): " + ", ".join(
                                f"{k} {b.get(k + '_over_ke0', 0.0):.2e}" for k in CREATED))
    return "", ""
