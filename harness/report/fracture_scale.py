"""The fracture report's study-scale section: the figures' sweeps at 1,750 grains under a reading
other than the default (results/<fig>/study/<reading>/<fig>.csv, LAMMPS plugin), the readings
study's psi statements judged again on the larger slug, and what the slug's size changes
against the smoke scale's readings study (results/readings/readings.csv)."""
from __future__ import annotations

import glob
import os

import numpy as np
import pandas as pd

from ..io import RESULTS, read_table
from ..studies.fracture import table_path
from ..model.params import make_model
from ..run.codes import CONNECTOR_NAMES
from . import fracture_checks
from .fracture_checks import HI, LO, PSI_200_COL, readings_checks
from .figures_fracture import PLASTIC_NAME
from .fracture_conclusion import _label
from .tables import md as _md

SCALE = "study"
VBAR0_PAPER = 0.226       # the paper's psi statements are about this curve
FIGS = {"fig9": "rod3", "fig11": "cube8"}


def tables() -> pd.DataFrame:
    """every reading's table at the study scale, the default's (the committed figure's) first,
    one frame ('figure' and 'reading', the folder's tag, '' for the default, added)"""
    out = []
    for fig in FIGS:
        own = table_path(fig, SCALE)   # the committed figure's, at the study scale
        for path in [own] * os.path.exists(own) + sorted(
                glob.glob(os.path.join(RESULTS, fig, SCALE, "*", fig + ".csv"))):
            d = pd.read_csv(path)
            tag = "" if path == own else os.path.basename(os.path.dirname(path))
            out.append(d.assign(figure=fig, reading=tag))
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
    return fracture_checks._pct(float(x)).rstrip("%")


def _band(x: pd.Series, fmt: str = "{:.1f}") -> str:
    return f"{fmt.format(x.min())}-{fmt.format(x.max())} ({len(x)})"


def rigid_drop(d: pd.DataFrame) -> dict:
    """{(shape, reading): (mean I_T/I0 of the plugin's plastic runs below eps_f = 10% at
    vbar0 = 0.226, the rigid grains' I_T/I0 at the same v0, their codes, v0)} at the study
    scale, one entry per reading whose rigid grains ran at that v0 (readings not mixed)"""
    out = {}
    for (fig, tag), f in d[d.status == "ok"].groupby(["figure", "reading"], sort=False):
        p = plastic(f)
        p = p[p.eps_f < 0.1]
        if not len(p):
            continue
        v0 = float(p.v0.iloc[0])
        rig = f[(f.failure == "rigid") & np.isclose(f.v0, v0)]
        if len(rig):
            out[FIGS[fig], tag] = (float(p.IT_over_I0.mean()), float(rig.IT_over_I0.mean()),
                                   ", ".join(sorted(rig.code.unique())), v0)
    return out


def overlap_notes(d: pd.DataFrame) -> list:
    """the runs flagged for a target overlap beyond the linear law's range, with the closed
    form for a lone intact grain at that v0 (bonds.intact_overlap) and the ok runs' deepest
    overlap at the same v0"""
    from ..model.bonds import intact_overlap
    from ..run.watch import OVERLAP_TOL
    if "max_target_overlap_over_dp" not in d:
        return []
    out = []
    deep = d[(d.status == "unstable") & (d.max_target_overlap_over_dp > 0.75 * OVERLAP_TOL)]
    for (fig, tag, v0), g in deep.groupby(["figure", "reading", "v0"], sort=False):
        shape = FIGS[fig]
        ok = d[(d.figure == fig) & (d.reading == tag) & np.isclose(d.v0, v0)
               & (d.status == "ok")]
        what = "; ".join(f"{_what(q)} {q.max_target_overlap_over_dp:.2f} d_p"
                         for _, q in g.iterrows())
        bound = intact_overlap(make_model(grain=shape + "-bonded", v0=float(v0)))
        out.append(f"{shape} at {v0:.1f} m/s ({_name(tag)}): flagged unstable for the depth "
                   f"a sub-particle went into the target ({what}; the linear law means nothing "
                   f"beyond {OVERLAP_TOL:g} d_p, and a sampled overlap is flagged below that by "
                   f"what the samples can miss, run.watch.overlap_tol): an intact grain there "
                   f"can reach {bound:.2f} d_p "
                   f"(v0 sqrt(m_grain/K_n), one sub-particle first, undamped), the fragmented "
                   f"ones' runs {ok.max_target_overlap_over_dp.max():.2f} d_p at most. The "
                   f"paper's contact law cannot carry intact {shape} grains at this speed: the "
                   f"large-eps_f end of this curve has no result at this v0.")
    return out


def _what(q) -> str:
    if q.failure == "rigid":
        return f"rigid ({q.code})"
    name = CONNECTOR_NAMES.get(q.connector, q.code)
    return f"{q.failure}{f' eps_f = {100 * q.eps_f:g}%' if q.failure == 'plastic' else ''} ({name})"


def summary(d: pd.DataFrame, t: pd.DataFrame, x: pd.DataFrame) -> list:
    """the section's sentences (and the conclusion's): what the study slug changes"""
    out = []
    for _, q in t.iterrows():
        sm = x[(x.grain == q.grain) & (x.reading == _label(q["vbar0 unit"], q["yield"],
                                                            q.contact))]
        at = sm[sm["eps_f (%)"] == f"{100 * (HI if '200' in q.statement else LO):g}"]
        smoke = at["psi smoke (%)"].iloc[0] if len(at) else "-"
        name = _label(q["vbar0 unit"], q["yield"], q.contact)
        out.append(f"{q.grain}, '{q.statement}' under {name}: "
                   f"{q.here} at the study scale"
                   + (f" (smoke {smoke}%)" if smoke != "-" else "")
                   + f": {q.verdict}.")
    out += overlap_notes(d)
    for (shape, tag), (it, rig, codes, v0) in rigid_drop(d).items():
        out.append(f"{shape}, {_name(tag)}: I_T/I0 {it:.3f} below eps_f = 10% against "
                   f"{rig:.3f} for rigid grains at the same v0 ({v0:.0f} m/s, {codes}): "
                   f"{100 * (it / rig - 1):+.1f}% (the paper about -10%).")
    return out


def _name(tag: str) -> str:
    """a reading folder's label as the report writes it (fracture_conclusion._label)"""
    from ..model.specs import READING_DEFAULTS
    from ..studies.fracture import reading_from_tag
    rd = {**READING_DEFAULTS, **dict(reading_from_tag(tag))}
    return _label(rd["vbar0_unit"], rd["bond_yield"], rd["bond_contact"])


# the conclusion's words for a plastic code and the limits judged beside it (the tables name
# the code as the figures' legends do: figures_fracture.PLASTIC_NAME)
PLASTIC_IN = {"lammps": "the LAMMPS plugin (its limits in LAMMPS bpm and LIGGGHTS bond_gran)",
              "yade": "YADE (its limits in YADE)"}


def verdict_line(f: pd.DataFrame, skip: tuple = ()) -> list:
    """the conclusion's sentence per reading and plastic code: how many of the figures'
    statements the study slug reproduces under it, which not; skip: the (reading, code) the
    conclusion's table gives already"""
    out = []
    for (name, code), g in f.groupby(["reading", "plastic"], sort=False):
        if (name, code) == skip:
            continue
        res = g[g.verdict != "not resolved"]
        head = (f"The figures' statements on the study slug (1,750 grains) under {name}, "
                f"every vbar0, in {PLASTIC_IN[code]}: ")
        if not len(res):
            out.append(head + "none resolved yet (too few of its cases run).")
            continue
        no = res[res.verdict == "differs"].paper
        out.append(head + f"{int((res.verdict == 'agrees').sum())} of {len(res)} resolved agree"
                   + (("; not: " + "; ".join(f"'{p}' ({h})" for p, h in
                                             zip(no, g.set_index('paper').loc[no, 'here'])))
                      if len(no) else "") + ".")
    return out


def section(r: pd.DataFrame | None, spread: dict | None = None, skip: tuple = ()) -> dict:
    """the template's values: 'table', 'checks', 'figures', 'notes' (sentences), 'counts';
    'frame': the psi statements judged, 'conclusion': sentences (for the conclusion, less
    verdict_line's skip)"""
    d = tables()
    if not len(d):
        return {"table": "(no study-scale sweep under another reading yet)", "checks": "",
                "figures": "", "notes": [], "counts": "", "frame": pd.DataFrame(), "cross": "",
                "conclusion": [], "step_gap": step_gap()}
    t, x = checks(d), against_smoke(d, r)
    f = figure_checks(d, spread or {})
    counts = "; ".join(f"{fig} under {_name(tag)}: {int((g.status == 'ok').sum())} of {len(g)} "
                       f"cases ok (refused {int((g.status == 'refused').sum())}, not run "
                       f"{int((g.status == 'not run').sum())})"
                       for (fig, tag), g in d.groupby(["figure", "reading"], sort=False))
    cross = cross_codes(d, spread or {})
    return {"table": _md(x) if len(x) else "(no plastic run at vbar0 = 0.226 yet)",
            "cross": _md(cross) if len(cross) else "(no case run in both plastic codes yet)",
            "checks": _md(t.drop(columns=["scale", PSI_200_COL])) if len(t) else "",
            "notes": summary(d, t, x),
            "figures": _md(f.drop(columns="codes_used").assign(
                plastic=f.plastic.map(PLASTIC_NAME))) if len(f) else "",
            "counts": counts, "frame": t,
            "conclusion": verdict_line(f, skip) if len(f) else [],
            "step_gap": step_gap()}


STEP_GAP = os.path.join(RESULTS, "experiments", "step_gap", "step_gap.csv")


def step_gap() -> dict:
    """results/experiments/step_gap (harness/studies/experiments.py): the same study case in
    YADE and the plugin at three steps, when their connectors broke. 'table': markdown;
    'words': the numbers the report's paragraph quotes ({} before the experiment ran)"""
    if not os.path.exists(STEP_GAP):
        return {"table": "", "words": {}}
    g = read_table(STEP_GAP)
    g = g[g.status == "ok"].sort_values(["code", "dt_over_te"], ascending=[False, False])
    g = g.assign(step=[f"t_e/{1 / x:.0f}" for x in g.dt_over_te],
                 during=g.n_bonds_broken - g.broken_after_tbar1)
    t = g[["connector", "step", "n_bonds_broken", "during", "broken_after_tbar1", "psi",
           "IT_over_I0", "tbar_end"]].rename(columns={
        "n_bonds_broken": "broken", "during": "broken by t v0/L = 1",
        "broken_after_tbar1": "broken after", "tbar_end": "run ends at t v0/L"})
    y, lm = g[g.code == "yade"], g[g.code == "lammps"]
    words = {"eps_f": f"{100 * g.eps_f.iloc[0]:g}%", "v0": f"{g.v0.iloc[0]:.1f}",
             "yade": "; ".join(f"{r.step}: {r.n_bonds_broken} broken, {r.broken_after_tbar1} "
                               "after" for r in y.itertuples()),
             "plugin": "; ".join(f"{r.step}: {r.n_bonds_broken}" for r in lm.itertuples()),
             "plugin_late": int(lm.broken_after_tbar1.sum()),
             "yade_during": _span(y.during), "plugin_during": _span(lm.during),
             "it_spread": f"{g.IT_over_I0.max() - g.IT_over_I0.min():.4f}",
             "same": bool(g.same_as_figure_run.dropna().astype(bool).all())}
    return {"table": _md(t), "words": words}


def _span(x: pd.Series) -> str:
    lo, hi = int(x.min()), int(x.max())
    return f"{lo}" if lo == hi else f"{lo}-{hi}"


def cross_codes(d: pd.DataFrame, spread: dict) -> pd.DataFrame:
    """YADE against the LAMMPS plugin (and the limits' pairs) on the study slug under the
    figures' own reading, case by case where both ran (fracture.cross_code; the noise is the
    figures' seed spread, as their checks take it)"""
    from .fracture import cross_code, without_plugin_elastic
    out = [cross_code(without_plugin_elastic(d[(d.figure == fig) & (d.reading == "")]),
                      shape, spread).assign(grain=shape)
           for fig, shape in FIGS.items() if ((d.figure == fig) & (d.reading == "")).any()]
    out = [o for o in out if len(o)]
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()


def in_default_unit(d: pd.DataFrame, shape: str, unit: str) -> pd.DataFrame:
    """d's rows at a figure vbar0's v0 under `unit` moved to that vbar0's v0 in section 4.1's
    unit, so that the figures' checks (fracture_checks, which find a vbar0 by its v0) read a
    table made under another velocity unit; the rigid rows at 100 m/s stay where they are"""
    from ..studies.fracture import VBAR0, v0_of
    d = d.copy()
    for vb in VBAR0:
        at = np.isclose(d.v0, v0_of(shape, vb, {"vbar0_unit": unit}))
        d.loc[at, "v0"] = v0_of(shape, vb)
    return d


def figure_checks(d: pd.DataFrame, spread: dict) -> pd.DataFrame:
    """the figures' statements (fracture_checks.paper_checks) on each reading's study-scale
    tables, the reading in each row, judged in each plastic code that ran on its own rows
    (column plastic: the LAMMPS plugin first, the most complete, then YADE where it is not
    refused) with that code's limits: a code part-way through its cases gives no result where
    it lacks them, not another code's; the noise is the figures' seed spread (spread)"""
    from .fracture import without_plugin_elastic
    from .fracture_checks import paper_checks
    out = []
    for tag, g in d.groupby("reading", sort=False):
        parts = {}
        for fig, shape in FIGS.items():
            f = g[g.figure == fig]
            unit = f.vbar0_unit.dropna()
            unit = next((u for u in unit if u), "yield")
            parts[fig] = without_plugin_elastic(in_default_unit(f, shape, unit)) if len(f) \
                else pd.DataFrame()
        ok = g[(g.status == "ok") & (g.failure == "plastic")]
        for code in [c for c in ("lammps", "yade") if (ok.code == c).any()]:
            c = paper_checks(parts["fig9"], parts["fig11"], pd.DataFrame(), spread,
                             plastic=code, end_codes=(code,))
            out.append(c.assign(reading=_name(tag), plastic=code))
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()
