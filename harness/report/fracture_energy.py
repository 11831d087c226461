"""The fracture report's energy sections: the bound (the least plastic work that fragments
a grain against its kinetic energy), the budget the plugin's runs measure, and the readings
study's verdicts with the bound of each reading beside them."""
from __future__ import annotations

import math
import os

import pandas as pd

from ..model.params import make_model
from ..studies.fracture import EPS_F, VBAR0
from .fracture_checks import PSI_200_COL, SHAPES
from .tables import md as _md


def budget_md(b: pd.DataFrame, what: str = "plugin") -> str:
    return _md(b) if len(b) else f"(no {what} run with a budget in the committed tables yet)"


def budget_note(b: pd.DataFrame) -> str:
    """what the measured budget says about the bound, from its numbers"""
    if not len(b):
        return ""
    w, fr, dp = b["plastic_work %"], b["friction %"], b["dashpots %"]
    return (f"Measured over these {len(b)} runs: the connectors' plastic work is "
            f"{w.min():.1f}-{w.max():.1f}% of the initial kinetic energy, friction "
            f"{fr.min():.0f}-{fr.max():.0f}% and the dashpots {dp.min():.0f}-{dp.max():.0f}%; the "
            f"largest residual is {b['energy_residual %'].abs().max():.2f}%. The bound above "
            f"gives the connectors all of it; in these runs they receive at most {w.max():.1f}%, "
            f"and at that share the psi the slug's energy pays for is that fraction of the "
            f"bound. Rows with equal numbers at larger eps_f are one run (no connector failed "
            f"at the smaller eps_f).")


def measured_budget(tables: dict) -> pd.DataFrame:
    """where the energy went in the LAMMPS plugin's plastic runs of Figs. 9 and 11 (the
    tables' budget columns, run/energy.py), in % of the initial kinetic energy"""
    cols = ["plastic_work", "friction", "dashpots", "kinetic_end", "energy_residual"]
    rows = []
    for fig in ("fig9", "fig11"):
        d = tables[fig]
        if "plastic_work_over_ke0" not in d:
            continue
        d = d[(d.connector == "plugin") & (d.failure == "plastic") & (d.status == "ok")
              & d.plastic_work_over_ke0.notna()]
        for _, r in d.sort_values(["vbar0", "eps_f"]).iterrows():
            rows.append({"grain": r.grain, "vbar0": r.vbar0, "eps_f": f"{100 * r.eps_f:g}%",
                         "psi %": 100 * r.psi,
                         **{f"{c} %": 100 * r[f"{c}_over_ke0"] for c in cols}})
    return pd.DataFrame(rows)


def measured_budget_limits(tables: dict) -> pd.DataFrame:
    """the same for LIGGGHTS' bond package (fix energy/budget, liggghts_fork/
    energy_budget.patch): the brittle and elastic limits of Figs. 9 and 11, with the energy the
    broken connectors held and what the code created by itself (run/energy.CREATED)"""
    cols = ["released", "friction", "dashpots", "kinetic_end", "created", "energy_residual"]
    rows = []
    for fig in ("fig9", "fig11"):
        d = tables[fig]
        if "created_over_ke0" not in d:
            continue
        d = d[(d.code == "liggghts") & (d.status == "ok") & d.energy_residual_over_ke0.notna()]
        for _, r in d.sort_values(["failure", "vbar0"]).iterrows():
            rows.append({"grain": r.grain, "connector": r.failure, "vbar0": r.vbar0,
                         "psi %": 100 * r.psi,
                         **{f"{c} %": 100 * r[f"{c}_over_ke0"] for c in cols}})
    return pd.DataFrame(rows)


def energy_bounds() -> pd.DataFrame:
    """the energy bound (bonds.energy_bound) of every shape, vbar0 and eps_f of the figures,
    under both readings of vbar0: section 4.1's v0 / sqrt(Y_b/rho_p) and the Appendix's
    v0 / sqrt(K_n/(d_p rho_p))"""
    from ..model.bonds import energy_bound
    rows = []
    for shape in SHAPES:
        for vb in VBAR0:
            m0 = make_model(grain=shape + "-bonded", vbar0=vb)
            contact = vb * math.sqrt(m0.Kn / (m0.d_p * m0.rho_p))
            for reading, v0 in (("yield (section 4.1)", m0.v0), ("contact (Appendix)", contact)):
                row = {"grain": shape, "vbar0": vb, "reading": reading, "v0": v0}
                for e in EPS_F:
                    b = energy_bound(make_model(grain=shape + "-bonded", v0=v0, eps_f=e))
                    row[f"psi_max at {100 * e:g}%"] = 100 * b["psi_max"]
                row["KE per grain (J)"] = f"{b['ke_grain_J']:.2e}"
                row[f"work to fragment at {100 * EPS_F[-1]:g}% (J)"] = \
                    f"{b['work_to_fragment_J']:.2e}"
                rows.append(row)
    return pd.DataFrame(rows)


def readings_table():
    """(the readings study's cases, their statements judged) from
    results/readings/readings.csv; (None, None) where it has not run"""
    from ..model.bonds import energy_bound
    from .fracture_checks import readings_checks
    from ..studies.readings import TABLE as path
    if not os.path.exists(path):
        return None, None
    r = pd.read_csv(path)
    return r, readings_checks(r, lambda shape, v0, e: energy_bound(
        make_model(grain=shape + "-bonded", v0=v0, eps_f=e))["psi_max"])


def readings(r, t) -> tuple:
    """the readings study's table judged statement by statement (readings_table's pair), and
    the sentence that sums it up"""
    if r is None:
        return "(the readings study has not run: `make readings`)", ""
    if not len(t):
        return "(no finished case in results/readings/readings.csv yet)", ""
    done = int((r.status == "ok").sum())
    parts = []
    for what, d in t.groupby("statement", sort=False):
        yes = [f"{u} unit, {y} yield, contact {c} ({g})" for g, u, y, c, v in
               zip(d.grain, d["vbar0 unit"], d["yield"], d["contact"], d.verdict)
               if v == "agrees"]
        parts.append(f"'{what}': " + ("; ".join(yes) if yes else "no reading"))
    from ..studies.readings import READINGS
    note = (f"Of the {len(READINGS)} readings ({done} of {len(r)} cases finished), the "
            "statements are "
            "reproduced by: " + ". ".join(parts) + ". Where the bound at 200% is below the "
            "paper's ~30%, no energy-conserving model under that reading can reach it.")
    return _md(t.drop(columns=PSI_200_COL)), note
