"""The fracture report's study-scale section: the figures' sweeps at 1,750 grains under a reading
other than the default (results/<fig>/study/<reading>/<fig>.csv, LAMMPS plugin), the readings
study's psi statements judged again on the larger slug, and what the slug's size changes
against the smoke scale's readings study (results/readings/readings.csv)."""
from __future__ import annotations

import glob
import os

import numpy as np
import pandas as pd

from ..io import RESULTS
from ..model.params import make_model
from .fracture_checks import HI, LO, readings_checks
from .fracture_conclusion import _label
from .tables import md as _md

SCALE = "study"
VBAR0_PAPER = 0.226       # the paper's psi statements are about this curve
FIGS = {"fig9": "rod3", "fig11": "cube8"}


def tables() -> pd.DataFrame:
    """every reading's table at the study scale, one frame ('figure' and 'reading' added)"""
    out = []
    for fig in FIGS:
        for path in sorted(glob.glob(os.path.join(RESULTS, fig, SCALE, "*", fig + ".csv"))):
            d = pd.read_csv(path)
            out.append(d.assign(figure=fig, reading=os.path.basename(os.path.dirname(path))))
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()


def plastic(d: pd.DataFrame, seed: int | None = 1) -> pd.DataFrame:
    """the plugin's plastic runs at the paper's vbar0 (seed 1 unless None), as
    fracture_checks.readings_checks reads them"""
    p = d[(d.code == "lammps") & (d.connector == "plugin") & (d.failure == "plastic")
          & np.isclose(d.vbar0, VBAR0_PAPER)]
    return p[p.seed == seed] if seed is not None else p


def checks(d: pd.DataFrame) -> pd.DataFrame:
    """the psi statements on the study slug, with the same criteria and energy bound as the
    readings study's"""
    from ..model.bonds import energy_bound
    p = plastic(d)
    if not len(p):
        return pd.DataFrame()
    t = readings_checks(p, lambda shape, v0, e: energy_bound(
        make_model(grain=shape + "-bonded", v0=v0, eps_f=e))["psi_max"])
    return t.assign(scale=SCALE)


def against_smoke(d: pd.DataFrame, r: pd.DataFrame | None) -> pd.DataFrame:
    """per reading, shape and eps_f at vbar0 = 0.226: psi and I_T/I0 at the smoke scale (the
    readings study) and at the study scale (seed 1; seeds 2-3 where run give the band)"""
    rows = []
    p, allseeds = plastic(d), plastic(d, None)
    for (grain, unit, yld, cont), g in p.groupby(["grain", "vbar0_unit", "bond_yield",
                                                  "bond_contact"], sort=False):
        s = pd.DataFrame() if r is None else r[
            (r.grain == grain) & (r.vbar0_unit == unit) & (r.bond_yield == yld)
            & (r.bond_contact == cont) & (r.status == "ok")]
        for e, q in g.sort_values("eps_f").groupby("eps_f", sort=True):
            q = q.iloc[0]
            sm = s[np.isclose(s.eps_f, e)] if len(s) else s
            band = allseeds[(allseeds.grain == grain) & np.isclose(allseeds.eps_f, e)
                            & (allseeds.status == "ok")
                            & (allseeds.vbar0_unit == unit) & (allseeds.bond_yield == yld)
                            & (allseeds.bond_contact == cont)]
            ok = q.status == "ok"
            rows.append({
                "grain": grain.replace("-bonded", ""), "reading": _label(unit, yld, cont),
                "eps_f (%)": f"{100 * e:g}",
                "psi smoke (%)": _pct(sm.psi.iloc[0]) if len(sm) else "-",
                "psi study (%)": _pct(q.psi) if ok else "-",
                "psi seeds 1-3 (%)": _band(100 * band.psi) if len(band) > 1 else "",
                "I_T/I0 smoke": float(sm.IT_over_I0.iloc[0]) if len(sm) else np.nan,
                "I_T/I0 study": float(q.IT_over_I0) if ok else np.nan,
                "I_T/I0 seeds 1-3": _band(band.IT_over_I0, "{:.4f}") if len(band) > 1 else "",
                "budget residual": f"{q.energy_residual_over_ke0:.1e}" if ok else "-",
                "status": q.status})
    return pd.DataFrame(rows)


def _pct(x) -> str:
    return f"{100 * float(x):.1f}"


def _band(x: pd.Series, fmt: str = "{:.1f}") -> str:
    return f"{fmt.format(x.min())}-{fmt.format(x.max())} ({len(x)})"


def rigid_drop(d: pd.DataFrame) -> dict:
    """{shape: (mean I_T/I0 of the plugin's plastic runs below eps_f = 10% at vbar0 = 0.226,
    the rigid grains' I_T/I0 at the same v0, its code)} at the study scale"""
    out = {}
    for fig, shape in FIGS.items():
        f = d[(d.figure == fig) & (d.status == "ok")]
        p = plastic(f)
        p = p[p.eps_f < 0.1]
        if not len(p):
            continue
        v0 = float(p.v0.iloc[0])
        rig = f[(f.failure == "rigid") & np.isclose(f.v0, v0)]
        if len(rig):
            out[shape] = (float(p.IT_over_I0.mean()), float(rig.IT_over_I0.mean()),
                          ", ".join(sorted(rig.code.unique())), v0)
    return out


def summary(d: pd.DataFrame, t: pd.DataFrame, x: pd.DataFrame) -> list:
    """the section's sentences (and the conclusion's): what the study slug changes"""
    out = []
    for _, q in t.iterrows():
        sm = x[(x.grain == q.grain) & (x.reading == _label(q["vbar0 unit"], q["yield"],
                                                            q.contact))]
        at = sm[sm["eps_f (%)"] == f"{100 * (HI if '200' in q.statement else LO):g}"]
        smoke = at["psi smoke (%)"].iloc[0] if len(at) else "-"
        out.append(f"{q.grain}, '{q.statement}' under {_label(q['vbar0 unit'], q['yield'], q.contact)}: "
                   f"{q.here} at the study scale"
                   + (f" (smoke {smoke}%)" if smoke != "-" else "")
                   + f": {q.verdict}.")
    for shape, (it, rig, codes, v0) in rigid_drop(d).items():
        out.append(f"{shape}: I_T/I0 {it:.3f} below eps_f = 10% against {rig:.3f} for rigid "
                   f"grains at the same v0 ({v0:.0f} m/s, {codes}): {100 * (it / rig - 1):+.1f}% "
                   f"(the paper about -10%).")
    return out


def section(r: pd.DataFrame | None) -> dict:
    """the template's values: 'table', 'checks', 'notes' (sentences), 'counts'; 'frame': the
    statements judged (for the conclusion)"""
    d = tables()
    if not len(d):
        return {"table": "(no study-scale sweep under another reading yet)", "checks": "",
                "notes": [], "counts": "", "frame": pd.DataFrame()}
    t, x = checks(d), against_smoke(d, r)
    counts = "; ".join(f"{fig} {tag}: {int((g.status == 'ok').sum())} of {len(g)} cases ok "
                       f"(refused {int((g.status == 'refused').sum())}, not run "
                       f"{int((g.status == 'not run').sum())})"
                       for (fig, tag), g in d.groupby(["figure", "reading"], sort=False))
    return {"table": _md(x) if len(x) else "(no plastic run at vbar0 = 0.226 yet)",
            "checks": _md(t.drop(columns="scale")) if len(t) else "", "notes": summary(d, t, x),
            "counts": counts, "frame": t}
