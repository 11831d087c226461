"""The fracture report: Figs. 9, 11, 12 and A1 in both codes, every cross-code difference with
its yardstick and cause, and each of the paper's statements of section 4.2 and the appendix
checked against our numbers -> results/fracture_report.md (and fracture_report.csv).

    python -m harness fracture-report          (make fracture-report; reads results/fig*/)

It runs nothing: the tables of `make fig9 fig11 figA1` are its input, so it can be regenerated
while a sweep is in progress (missing cases are listed as missing).
"""
from __future__ import annotations

import argparse
import datetime
import math
import os
import sys

import numpy as np
import pandas as pd

from .figures_fracture import who
from ..studies.fracture import (A1_V_OVER_KN, EPS_F, RIGID_REF_V0, SPREAD_EPS_F, TABLE_SCALE,
                                VBAR0, table_path, table_scale)
from .fracture_checks import NOISE_K, SHAPES, at_vbar0, paper_checks
from .tables import md as _md
from .fracture_conclusion import markdown as conclusion_md
from . import fracture_scale
from .fracture_energy import (budget_md, budget_note, energy_bounds, measured_budget,
                              measured_budget_limits, readings, readings_table)
from ..io import REPO, RESULTS, atomic_write, out_path
from ..model.params import BONDED_DT_OVER_TE, make_model
from ..run import energy

TEMPLATES = os.path.join(REPO, "templates")
Q = {"IT_over_I0": "I_T/I0", "IT_z_minus_y_over_I0": "(I_T^z - I_T^y)/I0", "psi": "psi"}
# the seed spread of the same scene (results/error_vs_runtime at the figures' scale): the
# yardstick of a cross-code difference (two codes are two realisations of a chaotic impact)
EVR_SCENE = {"rod3": "inclined rods Phi = 3", "cube8": "inclined cubes",
             "bonded": "inclined bonded rods Phi = 3, brittle"}

WHY = {
    "brittle": "the same springs (measured to 1e-9 in both, make bond-checks) and the same "
               "linear-sum failure rule at the same yield levels; left: leap-frog (YADE) "
               "against velocity Verlet (LAMMPS), the plate as two facets against a block "
               "region, and the chaos of the slug. YADE's own step error on the brittle "
               "bonded scene (0.002-0.006 I0 between t_e/20 and t_e/160 on the smoke slug, "
               "results/error_vs_runtime) is of the size of the noise: a brittle difference "
               "just outside it is within that step error (on the smoke slug every one was)",
    "elastic": "YADE's CohFrictPhys moments gain energy at finite rotations "
               "(yade_scripts/bond_rod_vibration.py, tests/test_bonded.py): its elastic limit "
               "is refused in slugs (the smoke slug's runs that passed the watch still carried "
               "some of that drift); LAMMPS' and LIGGGHTS' are the elastic limit of the figures",
    "rigid": "YADE clumps against LIGGGHTS fix rigid on the same packing: the rigid-grain "
             "report (results/report_study.md) finds them within noise at the study scale; "
             "here a single packing at the bonded step, so one realisation of the chaos each",
}


# the verdicts' plastic code at the figures' scale: the LAMMPS plugin (every case of the
# rods at the study scale, budgets closed; YADE's plastic psi is biased up by its step,
# fracture_scale.step_gap) with its LAMMPS limits (bpm); YADE and LIGGGHTS' limits beside
# them where both ends ran. YADE's own verdicts: the study section (fracture_scale)
PLASTIC, END_CODES, WHERE_RUN = "lammps", ("lammps",), ("yade", "liggghts")
PLASTIC_WORDS = ("the LAMMPS plugin's plastic connectors with LAMMPS' limits, YADE's and "
                 "LIGGGHTS' beside them where both ends ran")


def read(fig: str) -> pd.DataFrame:
    """a figure's whole table (every connector; empty when not made yet)"""
    path = table_path(fig)
    return pd.read_csv(path) if os.path.exists(path) else pd.DataFrame()


def without_plugin_elastic(d: pd.DataFrame) -> pd.DataFrame:
    """a table without the plugin's elastic rows: the code comparisons are of each code's
    default connector (bpm/rotational for LAMMPS' elastic limit); two_lammps compares those"""
    return d[who(d) != "lammps plugin"] if len(d) else d


def two_lammps(tables: dict) -> pd.DataFrame:
    """the same elastic springs in LAMMPS' two implementations, case by case: bpm/rotational
    against the beam/plastic plugin in its elastic mode, in the figures' elastic cases
    (tables: figure -> whole table) and in the stability map's (v0 = 100 m/s, Kb_bar 10 to
    1000, each step)"""
    rows = []
    keys = ["grain", "vbar0", "Kb_bar", "dp_over_db"]
    for fig, d in tables.items():
        if not len(d):
            continue
        d = d.assign(who=who(d))
        el = d[(d.failure == "elastic") & d.who.isin(("lammps", "lammps plugin"))]
        for k, g in el.groupby(keys, dropna=False):
            a, b = g[g.who == "lammps"], g[g.who == "lammps plugin"]
            if len(a) and len(b):
                rows.append(_pair(fig, dict(zip(keys, k)), a.iloc[0], b.iloc[0]))
    st = os.path.join(RESULTS, "stability", "runs.csv")
    if os.path.exists(st):
        d = pd.read_csv(st)
        d = d[d.code == "lammps"]
        for kb in (10, 100, 1000):
            a = d[d.variant == f"connectors Kb_bar {kb}"]
            b = d[d.variant == f"plugin elastic Kb_bar {kb}"]
            for r in a.itertuples():
                m = b[np.isclose(b.dt_over_dtcrit, r.dt_over_dtcrit, rtol=1e-4)]
                if len(m) and (r.status == "ok" or m.iloc[0].status == "ok"):
                    rows.append(_pair("stability", {"grain": "rod3-bonded", "vbar0": float("nan"),
                                                    "Kb_bar": kb, "dp_over_db": 1.0,
                                                    "dt/dt_crit": r.dt_over_dtcrit},
                                      a.loc[r.Index], m.iloc[0]))
    return pd.DataFrame(rows)


def _range(x: pd.Series) -> str:
    x = x.dropna()
    return f"{x.min():+.4f} to {x.max():+.4f} ({len(x)} cases)" if len(x) else "(none ok)"


def _pair(fig, key, a, b) -> dict:
    row = {"figure": fig, **key, "bpm": a.status, "plugin": b.status}
    both = a.status == "ok" and b.status == "ok"
    for q in ("IT_over_I0", "IT_z_minus_y_over_I0"):
        row[f"{Q[q]} bpm"] = a[q] if a.status == "ok" else float("nan")
        row[f"{Q[q]} plugin"] = b[q] if b.status == "ok" else float("nan")
        row[f"{Q[q]} plugin - bpm"] = b[q] - a[q] if both else float("nan")
    return row


def two_lammps_summary(two: pd.DataFrame) -> str:
    """the differences of two_lammps: their mean against its standard error (an offset
    between the implementations), their spread against what two independent realisations
    of the same case would give (sqrt 2 times one implementation's own spread over the
    stable steps of one case in the stability map: the chaos of the scene)"""
    if not len(two):
        return "(not run yet)"
    dd = two["I_T/I0 plugin - bpm"].dropna()
    st = two[two.figure == "stability"]
    own = [g[f"I_T/I0 {impl}"].dropna() for impl in ("bpm", "plugin")
           for _, g in st.groupby("Kb_bar")]
    own = [v - v.mean() for v in own if len(v) > 1]
    n_own = sum(len(v) - 1 for v in own)
    sd_own = math.sqrt(sum(float((v ** 2).sum()) for v in own) / n_own) if n_own else math.nan
    se = float(dd.std(ddof=1)) / math.sqrt(len(dd)) if len(dd) > 1 else math.nan
    same = bool((two.bpm == two.plugin).all())
    text = (f"Over the {len(dd)} cases both ran ok, plugin - bpm in I_T/I0 is "
            f"{dd.mean():+.4f} +- {se:.4f} (standard error) on average, from {dd.min():+.4f} "
            f"to {dd.max():+.4f}, standard deviation {dd.std(ddof=1):.4f}; one "
            f"implementation's own spread over the stable steps of one case is {sd_own:.4f} "
            f"(pooled over Kb_bar and both implementations), so two independent realisations "
            f"would differ by about {math.sqrt(2) * sd_own:.4f}. On single grains the two "
            "agree to 1e-6-2e-4 I0 (tests/test_bonded.py, docs/bond-mapping.md section 9). "
            + ("Both are stable and unstable at the same steps in every case. " if same else
               "Where their status differs, the table says so. "))
    if not (math.isfinite(se) and math.isfinite(sd_own)):
        return text + "Verdict: not resolved until the stability map has both."
    offset = abs(dd.mean()) <= 2 * se
    ratio = float(dd.std(ddof=1)) / (math.sqrt(2) * sd_own)
    return text + (f"Verdict: {'no' if offset else 'an'} offset between the implementations "
                   f"({'within' if offset else 'beyond'} 2 standard errors); their case-to-case "
                   f"differences are {ratio:.1f} times what the chaos alone gives"
                   + (" (each row is one realisation; a row made on another machine is another "
                      "realisation of the same case: docs/code-facts.md)." if ratio > 1
                      else "."))


def seed_spread(tables: dict | None = None, scale: str = TABLE_SCALE) -> dict:
    """(scene key, code, quantity) -> sample std over packing seeds 1-3 at the figures' scale:
    the rigid scenes' from results/error_vs_runtime; the bonded rods' from the figures' own
    plastic rows at vbar0 = 0.226 on packings 1-3 (bonded_spread) where the error study has
    none at this scale. tables: figure -> its table (read when None)"""
    path = os.path.join(RESULTS, "error_vs_runtime", "errors.csv")
    out = {}
    if os.path.exists(path):
        e = pd.read_csv(path)
        e = e[e.scale == scale]
        for key, scene in EVR_SCENE.items():
            for code, d in e[e.scene == scene].groupby("code"):
                for q in Q:
                    col = f"{q}_seed_spread"
                    if col in d and d[col].notna().any():
                        out[(key, code, q)] = float(d[col].dropna().iloc[0])
    if not any(k[0] == "bonded" for k in out):
        out.update(bonded_spread((tables or {}).get("fig9", read("fig9"))))
    return out


def scale_bias(scale: str = TABLE_SCALE) -> dict | None:
    """rigid rods Phi = 3 on the 45 deg target (mu_T = 1, packing 1) at this scale against the
    paper's slug, mean over YADE and LIGGGHTS (results/runs/<scale>/, the rigid report's scale
    check): {'IT': I_T/I0 difference, 'ZY': (I_T^z - I_T^y)/I0 difference}, None if not run"""
    from ..io import read_json
    diffs = {"IT": [], "ZY": []}
    for code in ("yade", "liggghts"):
        s = [read_json(os.path.join(RESULTS, "runs", sc, f"{code}_rod3_a45_mu1_seed1",
                                    "summary.json")) for sc in (scale, "paper")]
        if not all(x and x.get("status") == "ok" for x in s):
            continue
        diffs["IT"].append(s[0]["IT_over_I0"] - s[1]["IT_over_I0"])
        diffs["ZY"].append((s[0]["IT_z_over_I0"] - s[0]["IT_y_over_I0"])
                           - (s[1]["IT_z_over_I0"] - s[1]["IT_y_over_I0"]))
    return {k: float(np.mean(v)) for k, v in diffs.items()} if diffs["IT"] else None


def own_spreads(d: pd.DataFrame) -> dict:
    """plastic code -> {quantity: the largest sample std over packings 1-3 among the eps_f at
    which it ran all three at vbar0 = 0.226 (fracture.SPREAD_EPS_F)}; only codes that did"""
    out = {}
    if not len(d) or "seed" not in d:
        return out
    p = at_vbar0(d[(d.failure == "plastic") & (d.status == "ok")], VBAR0[-1], "rod3")
    for code, g in p.groupby("code"):
        for q in Q:
            sd = [x[q].std(ddof=1) for _, x in g.groupby("eps_f") if x.seed.nunique() >= 3]
            if sd:
                out.setdefault(code, {})[q] = float(max(sd))
    return out


def bonded_spread(d: pd.DataFrame) -> dict:
    """("bonded", code, quantity) -> each plastic code's own spread (own_spreads); a code
    without its own (YADE part-way) takes the plugin's"""
    own = own_spreads(d)
    own.setdefault("yade", own.get("lammps", {}))
    return {("bonded", code, q): sd for code, qs in own.items() for q, sd in qs.items()}


def spread_source(scale: str = TABLE_SCALE, d9: pd.DataFrame | None = None) -> str:
    """the words for where the bonded scene's seed spread came from (seed_spread): which
    plastic codes ran packings 1-3 themselves (own_spreads of Fig. 9's table)"""
    if scale == "smoke":
        return "the brittle bonded rods at vbar0 = 0.226 (results/error_vs_runtime)"
    own = sorted(own_spreads(d9 if d9 is not None else pd.DataFrame()))
    if own == ["lammps", "yade"]:
        who = "the plugin's and YADE's own"
    elif own == ["lammps"]:
        who = "the plugin's, standing in for YADE's too"
    else:
        who = " and ".join({"lammps": "the plugin's", "yade": "YADE's"}[c] for c in own)
    return ("the plastic rods at vbar0 = 0.226 on packings 1-3 (the largest spread among "
            f"eps_f = {', '.join(f'{100 * e:g}%' for e in SPREAD_EPS_F)}; "
            f"{who or 'none run yet'})")


def limits_table(df, shape) -> pd.DataFrame:
    rows = []
    for vb in VBAR0:
        at = at_vbar0(df, vb, shape)
        for failure, codes in (("rigid", ("yade", "liggghts")),
                               ("brittle", ("yade", "lammps", "liggghts")),
                               ("elastic", ("yade", "lammps", "liggghts"))):
            for code in codes:
                r = at[(at.failure == failure) & (at.code == code)]
                if not len(r):
                    rows.append({"vbar0": vb, "grains": failure, "code": code,
                                 "status": "missing"})
                    continue
                r = r.iloc[0]
                ok = r.status == "ok"
                rows.append({"vbar0": vb, "grains": failure, "code": code, "status": r.status,
                             **{Q[q]: (r[q] if ok else float("nan")) for q in Q}})
    return pd.DataFrame(rows)


def plastic_wide(df, shape, code="yade") -> pd.DataFrame:
    """eps_f x vbar0 -> I_T/I0, (I_T^z - I_T^y)/I0, psi of one code's plastic connectors"""
    pl = df[(df.failure == "plastic") & (df.code == code)] if len(df) else df
    rows = []
    for vb in VBAR0:
        at = at_vbar0(pl, vb, shape)
        for e in EPS_F:
            r = at[np.isclose(at.eps_f, e)]
            st = r.iloc[0].status if len(r) else "missing"
            rows.append({"vbar0": vb, "eps_f": f"{100 * e:g}%", "status": st,
                         **{Q[q]: (r.iloc[0][q] if st == "ok" else float("nan")) for q in Q}})
    return pd.DataFrame(rows)


def cross_code(df, shape, spread) -> pd.DataFrame:
    rows = []
    if not len(df):
        return pd.DataFrame()
    # LIGGGHTS' brittle rule is bond_gran's (first-fibre stresses), not the others' sum of
    # ratios, and its shear spring G A/L: its limits differ by the rule, not only by noise
    pairs = (("brittle", "yade", "lammps"), ("elastic", "yade", "lammps"),
             ("brittle", "lammps", "liggghts"), ("elastic", "lammps", "liggghts"),
             ("rigid", "yade", "liggghts"))
    # the plastic connector: YADE against the LAMMPS plugin at each eps_f
    pairs += tuple(("plastic", "yade", "lammps", e) for e in EPS_F)
    for vb in VBAR0:
        at = at_vbar0(df, vb, shape)
        for failure, a, b, *eps in pairs:
            sel = (at.failure == failure) & (at.status == "ok")
            if eps:
                sel &= np.isclose(at.eps_f, eps[0])
            ra, rb = at[sel & (at.code == a)], at[sel & (at.code == b)]
            if not (len(ra) and len(rb)):
                continue
            key = shape if failure == "rigid" else ("bonded" if shape == "rod3" else shape)
            for q in (Q if failure != "rigid" else list(Q)[:2]):
                va, vb_ = float(ra.iloc[0][q]), float(rb.iloc[0][q])
                # the rigid scenes ran in YADE and LIGGGHTS, the bonded one in YADE and LAMMPS;
                # cubes' connectors take the rigid cubes' spread as a proxy
                sa = spread.get((key, a, q))
                sb = spread.get((key, b if key == "bonded" or failure == "rigid" else
                                 "liggghts", q))
                if sb is None and key == "bonded" and b == "liggghts":
                    sb = spread.get((key, "lammps", q))   # LAMMPS' bonded spread as proxy
                noise = (NOISE_K * math.hypot(sa, sb) if sa is not None and sb is not None
                         else float("nan"))
                src = (f"bonded rods ({TABLE_SCALE}), t_e/40" if key == "bonded" else
                       f"rigid {shape}, t_e/10" if key == shape and failure == "rigid" else
                       f"rigid {shape} (proxy), t_e/10")
                verdict = ("-" if not math.isfinite(noise) else
                           "within noise" if abs(vb_ - va) <= noise else "outside noise")
                rows.append({"vbar0": vb, "grains": failure + (f" {100 * eps[0]:g}%" if eps
                                                              else ""), "codes": f"{b} - {a}",
                             "quantity": Q[q], "first": va, "second": vb_,
                             "difference": vb_ - va, "noise": noise,
                             "noise from": src, "verdict": verdict})
    return pd.DataFrame(rows)


def fragmentation_words(d9: pd.DataFrame) -> dict:
    """the numbers "Where we differ" quotes, from the rods' table: where the plugin's psi at
    vbar0 = 0.226 passes 30% (log-interpolated in eps_f) and the hinge-length factor n that
    would move it to 200%; the brittle limits' I_T/I0 (LAMMPS, LIGGGHTS) and the rigid rods'
    at the same v0s; the relative fall of (I_T^z - I_T^y)/I0 from the elastic to the brittle
    limit (LAMMPS); the brittle limits' loss of I_T/I0 against the rigid rods (cost) and
    their psi"""
    out = {"eps_30": None, "n_hinge": None, "brittle_it": "-", "rigid_it": "-", "zy_fall": "-",
           "cost": "-", "brittle_psi": "-"}
    if not len(d9):
        return out
    ok = d9[d9.status == "ok"]
    p = at_vbar0(ok[(ok.failure == "plastic") & (ok.code == "lammps") & (ok.seed == 1)],
                 VBAR0[-1], "rod3").sort_values("eps_f")
    for (e0, p0), (e1, p1) in zip(zip(p.eps_f, p.psi), list(zip(p.eps_f, p.psi))[1:]):
        if p0 >= 0.3 > p1:
            out["eps_30"] = float(math.exp(math.log(e0) + (p0 - 0.3) / (p0 - p1)
                                           * (math.log(e1) - math.log(e0))))
            out["n_hinge"] = max(EPS_F) / out["eps_30"]
            break

    def span(x):
        x = x.dropna()
        return f"{x.min():.3f}-{x.max():.3f}" if len(x) else "-"
    br = ok[(ok.failure == "brittle") & ok.code.isin(("lammps", "liggghts"))]
    out["brittle_it"] = span(br.IT_over_I0)
    out["rigid_it"] = span(ok[(ok.failure == "rigid") & ok.v0.isin(br.v0)].IT_over_I0)
    rig = {v0: _rigid_at(ok, v0) for v0 in set(br.v0)}
    cost = [100 * (1 - b.IT_over_I0 / rig[b.v0]) for _, b in br.iterrows()
            if math.isfinite(rig[b.v0])]
    out["cost"] = f"{min(cost):.1f}-{max(cost):.1f}%" if cost else "-"
    out["brittle_psi"] = (f"{100 * br.psi.min():.0f}-{100 * br.psi.max():.0f}%" if len(br)
                          else "-")
    el = ok[(ok.failure == "elastic") & (ok.code == "lammps") & (who(ok) == "lammps")]
    bl = br[br.code == "lammps"]
    if len(el) and len(bl):
        falls = [1 - b.IT_z_minus_y_over_I0 / e.IT_z_minus_y_over_I0.iloc[0]
                 for _, b in bl.iterrows() for e in [el[np.isclose(el.v0, b.v0)]] if len(e)]
        if falls:
            out["zy_fall"] = f"{100 * min(falls):.0f}-{100 * max(falls):.0f}%"
    return out


def _rigid_at(d: pd.DataFrame, v0: float) -> float:
    """the rigid grains' I_T/I0 at v0, the mean over the codes that ran them"""
    r = d[(d.failure == "rigid") & (d.status == "ok") & np.isclose(d.v0, v0)] if len(d) else d
    return float(r.IT_over_I0.mean()) if len(r) else float("nan")


def write() -> str:
    import jinja2
    tables = {f: read(f) for f in ("fig9", "fig11", "figA1")}
    d9, d11, dA1 = (without_plugin_elastic(tables[f]) for f in ("fig9", "fig11", "figA1"))
    spread = seed_spread(tables)
    r_cases, r_checks = readings_table()
    readings_md = readings(r_cases, r_checks)
    # the conclusion's table is the figures' own reading in PLASTIC at the figures' scale:
    # the study section's sentence for that pair would repeat it
    skip = (fracture_scale._name(""), PLASTIC) if TABLE_SCALE == fracture_scale.SCALE else ()
    study = fracture_scale.section(r_cases, spread, skip)
    budget = measured_budget(tables)
    two = two_lammps(tables)
    m = make_model(grain="rod3-bonded")
    a1_scale = table_scale("figA1")    # Fig. A1 on its own slug: that slug's noise
    checks = paper_checks(d9, d11, dA1, spread, dA1_plugin=tables["figA1"], plastic=PLASTIC,
                          end_codes=END_CODES, where_run=WHERE_RUN,
                          a1_spread=seed_spread(tables, a1_scale) if a1_scale != TABLE_SCALE
                          else None)
    xc = {s: cross_code(d, s, spread) for s, d in (("rod3", d9), ("cube8", d11))}
    allx = pd.concat([x.assign(shape=s) for s, x in xc.items() if len(x)], ignore_index=True) \
        if any(len(x) for x in xc.values()) else pd.DataFrame()
    atomic_write(out_path("fracture_report.csv"),
                 pd.concat([allx.assign(table="cross_code"),
                            checks.assign(table="paper"),
                            two.assign(table="two_lammps")], ignore_index=True)
                 .to_csv(index=False, float_format="%.6g"))
    counts = {}
    for s, d in (("rod3", d9), ("cube8", d11), ("A1", dA1)):
        counts[s] = (int((d.status == "ok").sum()), len(d)) if len(d) else (0, 0)
    versions = sorted({v for d in (d9, d11, dA1) if len(d) for v in d.code_version.dropna()})
    exp = os.path.join(RESULTS, "experiments", "cumulative_axial", "cumulative_axial.csv")
    exp = pd.read_csv(exp) if os.path.exists(exp) else pd.DataFrame()
    if len(exp):
        exp = exp.assign(eps_f=[f"{100 * e:g}%" for e in exp.eps_f])[
            ["eps_f", "status", "psi_net_axial", "psi", "IT_over_I0_net_axial", "IT_over_I0"]]
        exp.columns = ["eps_f", "status", "psi (Fig. 9)", "psi (cumulative axial)",
                       "I_T/I0 (Fig. 9)", "I_T/I0 (cumulative axial)"]
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES))
    text = env.get_template("fracture_report.md.j2").render(
        date=datetime.date.today().isoformat(), versions=versions, counts=counts,
        n_grains=sorted({int(n) for d in (d9, d11) if len(d) for n in d.n_grains.dropna()}),
        dt=BONDED_DT_OVER_TE, vbar0=VBAR0, eps_f=[f"{100 * e:g}%" for e in EPS_F],
        v0={s: [make_model(grain=s + "-bonded", vbar0=vb).v0 for vb in VBAR0] for s in SHAPES},
        E_b={s: make_model(grain=s + "-bonded").beam.E for s in SHAPES},
        m=m, a1_v=A1_V_OVER_KN, noise_k=NOISE_K, why=WHY, scale=TABLE_SCALE,
        spread_from=spread_source(TABLE_SCALE, d9), spread=spread, bias=scale_bias(),
        frag=fragmentation_words(d9),
        n_packings=sorted({int(x) for x in d9.seed.dropna()}) if len(d9) and "seed" in d9
        else [1],
        limits={s: _md(limits_table(d, s)) if len(d) else "(not run)"
                for s, d in (("rod3", d9), ("cube8", d11))},
        plastic={s: _md(plastic_wide(d, s)) if len(d) else "(not run)"
                 for s, d in (("rod3", d9), ("cube8", d11))},
        plastic_lammps={s: _md(plastic_wide(d, s, "lammps"))
                        if len(d) and ((d.code == "lammps") & (d.failure == "plastic")).any()
                        else "(not run yet)" for s, d in (("rod3", d9), ("cube8", d11))},
        cross={s: _md(x) for s, x in xc.items()},
        a1=_md(dA1[["code", "Kb_bar", "dp_over_db", "status", "IT_over_I0",
                    "IT_z_minus_y_over_I0"]]) if len(dA1) else "(not run)",
        two_lammps=_md(two), two_lammps_why=two_lammps_summary(two),
        two_lammps_figures=_range(two[two.figure != "stability"]["I_T/I0 plugin - bpm"])
        if len(two) else "(not run yet)",
        checks=_md(checks.drop(columns="codes_used", errors="ignore")),   # the conclusion's
        cumulative=_md(exp) if len(exp) else "",
        max_dpsi=float((exp["psi (cumulative axial)"] - exp["psi (Fig. 9)"]).abs().max())
        if len(exp) else float("nan"),
        bounds=_md(energy_bounds()), budget=budget_md(budget),
        budget_liggghts=budget_md(measured_budget_limits(tables), "LIGGGHTS"),
        readings=readings_md[0], readings_note=readings_md[1], study=study,
        conclusion=conclusion_md(checks, r_cases, r_checks, _rigid_at(d9, RIGID_REF_V0),
                                study["frame"], study["conclusion"], scale=TABLE_SCALE,
                                plastic=PLASTIC_WORDS),
        budget_note=budget_note(budget),
        not_measured=energy.NOT_MEASURED,
        n_agree=int((checks.verdict == "agrees").sum()) if len(checks) else 0,
        n_checks=int((checks.verdict != "not resolved").sum()) if len(checks) else 0,
        n_statements=len(checks))
    out = out_path("fracture_report.md")
    atomic_write(out, text)
    return out


def main(argv=None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    print(f"fracture report: {write()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
