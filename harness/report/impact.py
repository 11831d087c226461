"""``make report``: the cross-code report of the rigid-grain impacts (Figs. 6 and 8) ->
results/report.md (templates/impact_report.md.j2) and results/report.csv.

Per case: YADE and LIGGGHTS momenta (mean over the packing seeds run), their difference, the
seed spread (so a difference is judged against sampling noise), and the paper's stated value.

Noise: for a case run on several seeds in both codes, the standard error of the difference
of the means, sqrt(s_Y^2/n_Y + s_L^2/n_L). Where a case has one seed only, the spread of the
same grain, target and quantity at mu_T = 1 (where the seeds are run) stands in for it,
and the table says so. Codes "agree within noise" when |difference| <= 2 noise. A spread
counts from MIN_SPREAD_SEEDS packings on: two give a standard deviation of one degree of
freedom, below a sixth of the true one one time in eight (P(chi^2_1 < 1/36) = 0.13), three
one time in 37 (P(chi^2_2 < 2/36) = 0.027).
"""
from __future__ import annotations

import argparse
import datetime
import math
import os
import sys

import jinja2
import numpy as np
import pandas as pd

from . import figures_impact as fi
from ..model import paper, params
from ..studies import sweep
from ..run import scene
from ..io import atomic_write, out_path
from .verification import TEMPLATES, markdown_table
from ..slug.build import SCALE_NAMES

QUANT = {"IT_over_I0": "I_T/I0", "IT_z_over_I0": "I_T^z/I0", "IT_y_over_I0": "I_T^y/I0",
         "JT_y_over_I0": "J_T^y/I0", "IT_z_minus_y_over_I0": "(I_T^z-I_T^y)/I0"}
MIN_SPREAD_SEEDS = 3
FIG_QUANT = {90.0: ["IT_over_I0", "JT_y_over_I0"],
             45.0: ["IT_over_I0", "IT_z_over_I0", "IT_y_over_I0", "IT_z_minus_y_over_I0"]}


def _stated(grain, alpha, mu, q):
    for s in paper.STATED:
        if s["grain"] == grain and s["alpha"] == alpha and s["quantity"] == q and \
                (s["mu_T"] is None or s["mu_T"] == mu):
            return s["value"], s["kind"]
    return None, None


def _sd(agg, code, grain, alpha, mu, q):
    r = agg[(agg.code == code) & (agg.grain == grain) & (agg.alpha == alpha) & (agg.mu_T == mu)]
    if not len(r):
        return np.nan, np.nan, 0
    r = r.iloc[0]
    return r[q], r.get(q + "_std", np.nan), int(r.n_seeds)


def _spread(n: int) -> bool:
    """whether n packings' standard deviation is one to judge by (MIN_SPREAD_SEEDS)"""
    return n >= MIN_SPREAD_SEEDS


def compare(agg: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for (grain, alpha, mu), _ in agg.groupby(["grain", "alpha", "mu_T"]):
        for q in FIG_QUANT[alpha]:
            (y, sy, ny), (li, sl, nl) = (_sd(agg, c, grain, alpha, mu, q) for c in sweep.CODES)
            if _spread(ny) and _spread(nl):
                noise, how = math.sqrt(sy**2 / ny + sl**2 / nl), f"seeds {ny}+{nl}"
            else:  # the mu_T = 1 spread of this grain and target stands in
                _, sy1, ny1 = _sd(agg, "yade", grain, alpha, 1.0, q)
                _, sl1, nl1 = _sd(agg, "liggghts", grain, alpha, 1.0, q)
                if _spread(ny1) and _spread(nl1):
                    noise = math.sqrt(sy1**2 / max(ny, 1) + sl1**2 / max(nl, 1))
                    how = "spread at mu_T = 1"
                elif _spread(max(ny1, nl1)):
                    # one code ran packings 2 and 3: the spread is the scene's (same packings,
                    # same law), so it stands in for the other's too (at the study scale,
                    # where both ran them, the two codes' spreads agree: rms ratio 1.19)
                    s1 = sy1 if _spread(ny1) else sl1
                    noise = s1 * math.sqrt(1 / max(ny, 1) + 1 / max(nl, 1))
                    how = f"{'yade' if _spread(ny1) else 'liggghts'} spread for both"
                else:
                    noise, how = np.nan, "no spread measured"
            diff = li - y
            if not (np.isfinite(y) and np.isfinite(li)):
                verdict = "one code missing"
            elif not np.isfinite(noise):
                verdict = "no spread measured"
            elif abs(diff) <= 2 * noise:
                verdict = "agree within noise"
            else:
                verdict = f"differ ({abs(diff) / noise:.1f} noise)"
            pv, kind = _stated(grain, alpha, mu, q)
            rows.append({"grain": grain, "Phi": paper.PHI[grain], "alpha": alpha, "mu_T": mu,
                         "quantity": QUANT[q], "yade": y, "yade_std": sy, "yade_seeds": ny,
                         "liggghts": li, "liggghts_std": sl, "liggghts_seeds": nl,
                         "liggghts_minus_yade": diff, "noise": noise, "noise_from": how,
                         "verdict": verdict, "paper": pv, "paper_kind": kind})
    return pd.DataFrame(rows)


def multisphere(agg: pd.DataFrame, df: pd.DataFrame) -> pd.DataFrame:
    """LIGGGHTS multisphere bodies (own insertion) against LIGGGHTS fix rigid bodies (the
    shared packings), mu_T = 1, per grain and target: means over seeds, the standard error
    of their difference, a verdict as for the codes."""
    rows = []
    ms = df[(df.code == sweep.MULTISPHERE) & (df.status == "ok")]
    for (grain, alpha), _ in ms.groupby(["grain", "alpha"]):
        for q in FIG_QUANT[alpha]:
            r, sr, nr = _sd(agg, "liggghts", grain, alpha, 1.0, q)
            m, sm, nm = _sd(agg, sweep.MULTISPHERE, grain, alpha, 1.0, q)
            noise = (math.sqrt(sr**2 / nr + sm**2 / nm) if _spread(nr) and _spread(nm)
                     else np.nan)
            d = m - r
            verdict = ("no spread measured" if not np.isfinite(noise) else
                       "agree within noise" if abs(d) <= 2 * noise else
                       f"differ ({abs(d) / noise:.1f} noise)")
            rows.append({"grain": grain, "alpha": alpha, "quantity": QUANT[q],
                         "fix rigid (packing)": _pm(r, sr, nr),
                         "multisphere (insertion)": _pm(m, sm, nm),
                         "ms - rigid": f"{d:+.4f}",
                         "noise": f"{noise:.4f}" if np.isfinite(noise) else "-",
                         "verdict": verdict})
    return pd.DataFrame(rows)


# what a scale's set of cases leaves out (sweep._in_set), said where the rows show it
CASE_SET = {"paper": (
    "The paper scale's set: LIGGGHTS every case, YADE the mu_T = 1 cases of packing 1 (both "
    "targets, every shape; its runs cost several times LIGGGHTS': Cost, below), so the other rows are "
    "LIGGGHTS alone (\"one code missing\"); at the study scale both codes run every case "
    "(results/report_study.md).")}


def scale_check() -> str:
    """the scale-check cases (sweep.scale_cases) that have run: momenta and cost by scale."""
    df = fi.summaries(sweep.scale_cases())
    if not len(df):
        return ("The scale check has not run (`make scale-check`: the same cases at smoke, "
                "study and paper scale).")
    df = df[df.status == "ok"]
    t = df[["code", "grain", "scale", "n_grains", "IT_over_I0", "IT_z_minus_y_over_I0",
            "wall_s"]].sort_values(["grain", "code", "n_grains"])
    lines = []
    for (code, grain), d in df.groupby(["code", "grain"]):
        by = d.set_index("scale")
        if {"study", "paper"} <= set(by.index):
            dI = by.IT_over_I0["study"] - by.IT_over_I0["paper"]
            dZ = by.IT_z_minus_y_over_I0["study"] - by.IT_z_minus_y_over_I0["paper"]
            cost = by.wall_s["paper"] / by.wall_s["study"]
            lines.append(f"- {code} {grain}: study minus paper {dI:+.4f} in I_T/I0, {dZ:+.4f} in "
                         f"(I_T^z - I_T^y)/I0; the paper scale costs {cost:.0f} times more")
    why = ("\n\nWhat the scale changes (study minus paper) and what the paper scale costs:\n\n"
           + "\n".join(lines)) if lines else ""
    return ("The same scenes (45 deg target, mu_T = 1, packing seed 1) at the three scales. The "
            f"committed Figs. 5-8 and report.md are at the {sweep.DEFAULT_SCALE} scale; the study "
            "scale (6.35 x 25 mm, 1750 grains, an eighth of the paper's slug at the paper's "
            "grain size; results/figN/study/, report_study.md) is the cheaper setting, smoke the "
            "CI case. `make scale-check` runs them.\n\n" + markdown_table(t) + why)


def _largest(msd: pd.DataFrame) -> str:
    d = msd["ms - rigid"].astype(float).abs()
    r = msd.loc[d.idxmax()]
    return f"{r['ms - rigid']} I0 ({r.quantity}, {r.grain}, alpha {r.alpha:g})"


def _pm(v, s, n) -> str:
    """mean, and its seed spread (sample standard deviation, number of seeds) where measured"""
    if not np.isfinite(v):
        return "-"
    return f"{v:.4f}" + (f" ± {s:.4f} ({n})" if n > 1 and np.isfinite(s) else "")


def _table(cmp: pd.DataFrame, alpha: float) -> str:
    c = cmp[cmp.alpha == alpha].copy()
    pm = _pm
    c["YADE"] = [pm(r.yade, r.yade_std, r.yade_seeds) for r in c.itertuples()]
    c["LIGGGHTS"] = [pm(r.liggghts, r.liggghts_std, r.liggghts_seeds) for r in c.itertuples()]
    c["L - Y"] = [f"{v:+.4f}" if np.isfinite(v) else "-" for v in c.liggghts_minus_yade]
    c["noise"] = [f"{v:.4f}" if np.isfinite(v) else "-" for v in c.noise]
    c["paper"] = [("-" if v is None or (isinstance(v, float) and np.isnan(v)) else
                   f"{v:.3g}" + (" (~)" if k == "approx" else "")) for v, k in
                  zip(c.paper, c.paper_kind)]
    c = c.sort_values(["mu_T", "Phi", "grain"])
    return markdown_table(c[["grain", "mu_T", "quantity", "YADE", "LIGGGHTS", "L - Y", "noise",
                  "noise_from", "verdict", "paper"]])


def write(scale: str, seeds) -> str:
    cases = sweep.fig6_cases(scale, seeds) + sweep.fig8_cases(scale, seeds)
    df = fi.summaries(cases)
    if not len(df):
        raise SystemExit(f"report: no runs at {scale} scale (make fig6 fig8 runs them)")
    agg = fi.aggregate(df)
    cmp = compare(agg)
    stem = "report" if scale == sweep.DEFAULT_SCALE else f"report_{scale}"
    out = out_path(stem + ".md")
    atomic_write(out_path(stem + ".csv"), cmp.to_csv(index=False,
                                                                     float_format="%.6g"))
    ok = df[df.status == "ok"]
    # the frictionless split, eq. (3.4), per code
    fl = ok[(ok.alpha == 45.0) & (ok.mu_T == 0.0)]
    split = paper.frictionless_split(45.0)
    fr = pd.DataFrame([{"code": r.code, "grain": r.grain,
                        "I_T^z/I0": r.IT_z_over_I0, "I_T^y/I0": r.IT_y_over_I0,
                        "I_T/I0": r.IT_over_I0,
                        "I_T/I0 - 0.707": r.IT_over_I0 - split["IT_over_I0"],
                        "I_T^y/I_T^z - 1": r.IT_y_over_I0 / r.IT_z_over_I0 - 1}
                       for r in fl.itertuples()])
    cost = ok.groupby(["code", "grain"]).agg(runs=("wall_s", "size"),
                                             mean_wall_s=("wall_s", "mean"),
                                             n_grains=("n_grains", "first"),
                                             worst_balance=("balance", "max")).reset_index()
    msd = multisphere(agg, df)
    ins = ok[ok.code == sweep.MULTISPHERE]
    m = params.make_model()
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), trim_blocks=False)
    text = env.get_template("impact_report.md.j2").render(
        date=datetime.date.today().isoformat(), scale=scale, seeds=list(seeds), stem=stem,
        sub="" if scale == sweep.DEFAULT_SCALE else f"{scale}/",
        n_runs=len(df), n_ok=len(ok), excluded=markdown_table(df[df.status != "ok"][
            ["code", "grain", "alpha", "mu_T", "seed", "status", "reason"]]) if (
            df.status != "ok").any() else "",
        versions=sorted(set(zip(ok.code, ok.code_version))),
        n_grains=sorted(set(ok.n_grains.dropna().astype(int))),
        dt=float(ok[ok.grain == "sphere"].dt.iloc[0] if (ok.grain == "sphere").any() else ok.dt.iloc[0]),
        options=m.options, table90=_table(cmp, 90.0), table45=_table(cmp, 45.0),
        frictionless=markdown_table(fr) if len(fr) else "(not run)", cost=markdown_table(cost),
        verdicts=cmp.verdict.value_counts().to_dict(), trends=paper.TRENDS,
        cube_ratio=paper.CUBE_OVER_SPHERE_FRICTION, ours_ratio=_cube_ratio(agg),
        fig6_mu=sweep.FIG6_MU, fig8_mu=sweep.FIG8_MU, snap=sweep.SNAP_TBAR,
        multisphere=markdown_table(msd) if len(msd) else "(not run)", stretch=scene.MS_STRETCH,
        ms_summary=(f"Within noise: {int((msd.verdict == 'agree within noise').sum())} of "
                    f"{len(msd)} rows; the largest difference {_largest(msd)}.")
        if len(msd) else "",
        scale_text=scale_check(),
        make_scale="" if scale == sweep.DEFAULT_SCALE else f" SCALE={scale}",
        case_set=CASE_SET.get(scale, ""),
        multisphere_in_set=any(c.code == sweep.MULTISPHERE for c in cases),
        ms_vf=(float(ins.ms_vf.min()), float(ins.ms_vf.max())) if len(ins) else None)
    atomic_write(out, text)
    return out


def _cube_ratio(agg) -> dict:
    out = {}
    for code in sweep.CODES:
        q = "IT_z_minus_y_over_I0"
        cu, _, _ = _sd(agg, code, "cube8", 45.0, 1.0, q)
        sp, _, _ = _sd(agg, code, "sphere", 45.0, 1.0, q)
        out[code] = cu / sp if np.isfinite(cu) and np.isfinite(sp) and sp else float("nan")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="cross-code report of Figs. 6 and 8")
    ap.add_argument("--scale", default=sweep.DEFAULT_SCALE, choices=SCALE_NAMES)
    ap.add_argument("--seeds", type=int, nargs="+", default=list(sweep.SPREAD_SEEDS))
    args = ap.parse_args(argv)
    print(f"report: {write(args.scale, tuple(args.seeds))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
