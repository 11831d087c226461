"""The tables and figure of ``make bench`` from its kept runs (harness/studies/bench.py times them):
medians per code, grain and scale, the fitted scaling with the grain count, the tuning
and profile tables, and cost.png."""
from __future__ import annotations

import json
import os

import numpy as np
import pandas as pd

from ..io import RESULTS

GROUP = ["code", "grain", "scale", "stack", "ranks"]


def engine_times(summary: dict) -> dict:
    """{part: seconds, "total": seconds} of a profiled run: LIGGGHTS' own breakdown of its
    loop (code_timers_s), or the ENGINE TIMES line of YADE's (yade_scripts/timed.py)"""
    if summary.get("code") == "liggghts":
        t = dict(summary.get("code_timers_s") or {})
        if not t:
            raise ValueError("a profiled LIGGGHTS run without its timer breakdown")
        return {**t, "total": sum(t.values())}
    for line in reversed((summary.get("log_tail") or "").splitlines()):
        if line.startswith("ENGINE TIMES "):
            return json.loads(line[len("ENGINE TIMES "):])
    raise ValueError("a profiled run without its ENGINE TIMES line (yade_scripts/timed.py)")


def profile_table(df: pd.DataFrame) -> pd.DataFrame:
    """per profiled scene and engine (YADE) or timer (LIGGGHTS): seconds, their share of the
    run, and microseconds per step and grain (what grows faster than the grain count shows
    there); YADE's "scene Python" is the rest: the scene's own loop between steps and loading
    the packing. LIGGGHTS' shares are of its loop time (its timers add up to it)."""
    rows = []
    for r in df[df.tuning == "profile"].itertuples():
        t = dict(r.engine_times)
        total = t.pop("total")
        if r.code == "yade":
            t["scene Python"] = total - sum(t.values())
        for engine, sec in sorted(t.items(), key=lambda kv: -kv[1]):
            rows.append({"code": r.code, "grain": r.grain, "scale": r.scale,
                         "n_grains": r.n_grains, "steps": r.steps, "engine": engine,
                         "cpu_s": sec, "share": sec / total,
                         "us_per_step_grain": 1e6 * sec / (r.steps * r.n_grains)})
    return pd.DataFrame(rows)


SPREAD_SCENE = {"rod3": "inclined rods Phi = 3", "cube8": "inclined cubes",
                "sphere": "inclined spheres, mu_T = 0"}


def study_seed_spread() -> dict:
    """{(code, grain, scale): seed spread of I_T/I0} from results/error_vs_runtime"""
    path = os.path.join(RESULTS, "error_vs_runtime", "errors.csv")
    if not os.path.exists(path):
        return {}
    e = pd.read_csv(path)
    out = {}
    for grain, scene in SPREAD_SCENE.items():
        for code, d in e[(e.scale == "study") & (e.scene == scene)].groupby("code"):
            v = d.IT_over_I0_seed_spread.dropna()
            if len(v):
                out[(code, grain, "study")] = out[(code, grain, "paper")] = float(v.iloc[0])
    return out


def medians(df: pd.DataFrame, bonded=()) -> pd.DataFrame:
    """bonded: the grain labels whose other code is LAMMPS (LIGGGHTS for the rest)"""
    df = df[df.tuning == "default"] if "tuning" in df else df
    g = df.groupby(GROUP)
    med = g[["n_grains", "n_subparticles", "steps", "wall_s", "cpu_s", "solver_s", "harness_s",
             "max_rss_mb", "subparticle_steps_per_s", "outside_solver_share"]].median()
    med = med.join(g.size().rename("runs")).reset_index()
    med["core_minutes"] = med.cpu_s / 60
    # YADE against the other code (LIGGGHTS rigid, LAMMPS bonded) on the identical case
    idx = ["grain", "scale", "stack", "ranks"]
    bonded = med.grain.isin(tuple(bonded))
    y = med[med.code == "yade"].set_index(idx).cpu_s
    other = ((med.code == "lammps") & bonded) | ((med.code == "liggghts") & ~bonded)
    o = med[other].set_index(idx).cpu_s
    med["yade_over_other_cpu"] = [(y / o).get(tuple(getattr(r, c) for c in idx), np.nan)
                                  for r in med.itertuples()]
    # a second rank or thread: wall-time speed-up against one
    one = med[med.ranks == 1].set_index(["code", "grain", "scale", "stack"]).wall_s
    med["speedup_wall_vs_1"] = [one.get((r.code, r.grain, r.scale, r.stack), np.nan) / r.wall_s
                                for r in med.itertuples()]
    return med


def scaling(med: pd.DataFrame) -> pd.DataFrame:
    """log-log fits against the grain count N, one rank: CPU per step (the solver's per-step
    cost) and CPU per case (steps grow with the slug's length too)."""
    rows = []
    for (code, grain), d in med[med.ranks == 1].groupby(["code", "grain"]):
        if d.n_grains.nunique() < 2:
            continue
        x = np.log(d.n_grains.to_numpy(float))
        per_step = np.polyfit(x, np.log((d.cpu_s / d.steps).to_numpy(float)), 1)[0]
        per_case = np.polyfit(x, np.log(d.cpu_s.to_numpy(float)), 1)[0]
        rows.append({"code": code, "grain": grain, "points": len(d),
                     "n_min": int(d.n_grains.min()), "n_max": int(d.n_grains.max()),
                     "exponent_cpu_per_step": per_step, "exponent_cpu_per_case": per_case})
    return pd.DataFrame(rows)


def local_scaling(med: pd.DataFrame) -> pd.DataFrame:
    """the per-step exponent between neighbouring grain counts: a fit over all points is
    pulled down by the fixed cost per step of the small slugs, so the slope at the large end
    (the one that decides what a bigger slug costs) is told apart"""
    rows = []
    for (code, grain), d in med[med.ranks == 1].groupby(["code", "grain"]):
        d = d.sort_values("n_grains")
        n, c = d.n_grains.to_numpy(float), (d.cpu_s / d.steps).to_numpy(float)
        for k in range(len(d) - 1):
            rows.append({"code": code, "grain": grain, "n_from": int(n[k]),
                         "n_to": int(n[k + 1]),
                         "exponent_cpu_per_step": np.log(c[k + 1] / c[k])
                         / np.log(n[k + 1] / n[k])})
    return pd.DataFrame(rows)
