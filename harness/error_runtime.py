"""``make error-vs-runtime``: how accurate a number is for the time it costs ->
results/error_vs_runtime/.

    python -m harness.error_runtime [--scales smoke study] [--jobs N]

For a representative set of scenes, in YADE and LIGGGHTS, on one packing per scale: the time
step is swept (dt/t_e = 1/5 ... 1/80) and the error of I_T/I0 and (I_T^z - I_T^y)/I0 is taken
against the finest step of the same code and packing; the frictionless scene also has its
analytic answer (I_T^y / I_T^z = cot(alpha) exactly, eq. 3.4). The force-logging interval is
the other accuracy setting: every run logs the target force every step, and each summary says
what sampling it every k steps (held k dt) would have cost (logging.csv).
Each point carries the run's CPU time. The seed-to-seed spread of the same scene (packing seeds
1-3 at dt = t_e/10) is drawn as a band: below it, refinement buys nothing.

Writes runs.csv, errors.csv, logging.csv, cheapest.csv (the cheapest setting reaching 1%, 2%
and 5% error per code and scene) and one work-precision PNG per quantity.
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import List

import numpy as np
import pandas as pd

from . import sweep
from .io import atomic_write

OUT = os.path.join(sweep.codes.REPO, "results", "error_vs_runtime")
# (label, grain, alpha, mu_T): the representative set; the frictionless inclined
# spheres have an exact answer
SCENES = [("normal spheres", "sphere", 90.0, 1.0),
          ("inclined rods Phi = 3", "rod3", 45.0, 1.0),
          ("inclined cubes", "cube8", 45.0, 1.0),
          ("inclined spheres, mu_T = 0", "sphere", 45.0, 0.0)]
DT_OVER_TE = (1 / 5, 1 / 10, 1 / 20, 1 / 40, 1 / 80)
SEEDS = (1, 2, 3)
QUANTITIES = {"IT_over_I0": "I_T/I0", "IT_z_minus_y_over_I0": "(I_T^z - I_T^y)/I0"}


def _case(code, grain, alpha, mu, scale, seed=1, dt_over_te=0.1) -> sweep.Case:
    # the paper's step is the figures' own case (sweep.case, with its snapshots where the
    # figures take them): one run serves both, and the two never share a folder with
    # different keys
    if abs(dt_over_te - 0.1) < 1e-12:
        return sweep.case(code, grain, alpha, mu, scale, seed)
    ov = (("dt_over_te", float(f"{dt_over_te:.6g}")),)
    return sweep.Case(code, grain, float(alpha), float(mu), scale, int(seed), (), ov)


def cases(scales=("smoke", "study")) -> List[sweep.Case]:
    out = []
    for scale in scales:
        for _, g, a, mu in SCENES:
            for code in sweep.CODES:
                out += [_case(code, g, a, mu, scale, 1, f) for f in DT_OVER_TE]
                out += [_case(code, g, a, mu, scale, s) for s in SEEDS[1:]]
    return out


def _row(c: sweep.Case, s: dict) -> dict:
    return {"scale": c.scale, "code": c.code, "grain": c.grain, "alpha": c.alpha,
            "mu_T": c.mu_T, "seed": c.seed, "dt_over_te": c.model.dt_over_te,
            "status": s["status"], "IT_over_I0": s.get("IT_over_I0", np.nan),
            "IT_z_minus_y_over_I0": s.get("IT_z_over_I0", np.nan) - s.get("IT_y_over_I0", np.nan),
            "IT_y_over_z": s.get("IT_y_over_I0", np.nan) / s.get("IT_z_over_I0", np.nan),
            "wall_s": s.get("wall_s", np.nan), "cpu_s": s.get("cpu_s", np.nan),
            "n_grains": s.get("n_grains"), "out_dir": os.path.relpath(c.out_dir, sweep.codes.REPO)}


def errors(runs: pd.DataFrame) -> pd.DataFrame:
    """per scene, code, scale and dt: |Q - Q(finest dt)| (seed 1), the seed spread (sample
    standard deviation of seeds 1-3 at t_e/10) and, for mu_T = 0, the analytic error. Both
    quantities are already fractions of I0, so errors are absolute, in I0: (I_T^z - I_T^y) is
    zero in the frictionless scene, where a relative error would mean nothing."""
    rows = []
    ok = runs[runs.status == "ok"]
    for label, g, a, mu in SCENES:
        for (scale, code), d in ok[(ok.grain == g) & (ok.alpha == a) & (ok.mu_T == mu)].groupby(
                ["scale", "code"]):
            s1 = d[d.seed == 1].sort_values("dt_over_te")
            if not len(s1):
                continue
            ref = s1.iloc[0]
            spread = d[np.isclose(d.dt_over_te, 0.1)]
            for r in s1.itertuples():
                # CPU seconds where the summary has them (older t_e/10 runs: wall seconds,
                # which on an idle core are within a few % of CPU)
                row = {"scene": label, "scale": scale, "code": code, "dt_over_te": r.dt_over_te,
                       "reference_dt_over_te": ref.dt_over_te, "cpu_s": r.cpu_s,
                       "wall_s": r.wall_s,
                       "time_s": r.cpu_s if np.isfinite(r.cpu_s) else r.wall_s}
                for q in QUANTITIES:
                    row[f"{q}_error"] = abs(getattr(r, q) - ref[q])
                    row[f"{q}_seed_spread"] = (spread[q].std(ddof=1)
                                               if len(spread) > 1 else np.nan)
                if mu == 0.0:
                    row["analytic_error"] = abs(r.IT_y_over_z - 1 / np.tan(np.radians(a)))
                rows.append(row)
    return pd.DataFrame(rows)


def logging_errors(cs, res) -> pd.DataFrame:
    """what logging the force every k steps would cost (harness/impact.sampling_errors: the
    instantaneous force every k steps, held k dt, against the every-step sum)."""
    rows = []
    for c, s in zip(cs, res):
        for k, e in (s.get("IT_error_if_logged_every_k_steps") or {}).items():
            rows.append({"scale": c.scale, "code": c.code, "grain": c.grain, "alpha": c.alpha,
                         "mu_T": c.mu_T, "seed": c.seed, "dt_over_te": c.model.dt_over_te,
                         "log_every_steps": int(k), "IT_rel_error": e})
    return pd.DataFrame(rows)


def cheapest(err: pd.DataFrame) -> pd.DataFrame:
    """per scene, code, quantity and tolerance (in I0), the cheapest setting whose error and
    that of every finer step of the same scale are within it (a coarse step that lands close
    by chance does not count: the trajectories are chaotic), and the seed spread beside it"""
    rows = []
    for (scene, code), d in err[err.dt_over_te > err.reference_dt_over_te].groupby(
            ["scene", "code"]):
        for tol in (0.01, 0.02, 0.05):
            for q in QUANTITIES:
                good = []
                for scale, e in d.groupby("scale"):
                    e = e.sort_values("dt_over_te")        # finest first
                    within = (e[f"{q}_error"] <= tol).to_numpy()
                    n = len(within) if within.all() else int(np.argmin(within))
                    if n:
                        good.append(e.iloc[n - 1])         # the coarsest of the good run
                best = min(good, key=lambda r: r.time_s) if good else None
                spread = d[f"{q}_seed_spread"].dropna()
                rows.append({"scene": scene, "code": code, "quantity": QUANTITIES[q],
                             "tolerance_I0": tol,
                             "cheapest": "-" if best is None else
                             f"{best.scale}, dt = t_e/{1 / best.dt_over_te:.0f}",
                             "time_s": np.nan if best is None else best.time_s,
                             "seed_spread_I0": ", ".join(
                                 f"{sc} {v:.4f}" for sc, v in
                                 d.dropna(subset=[f"{q}_seed_spread"]).groupby("scale")[
                                     f"{q}_seed_spread"].first().items()) if len(spread) else ""})
    return pd.DataFrame(rows)


def plot(err: pd.DataFrame, q: str, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenes = [s for s, *_ in SCENES if s in set(err.scene)]
    fig, axs = plt.subplots(1, len(scenes), figsize=(4.2 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axs[0], scenes):
        d = err[(err.scene == scene) & (err.dt_over_te > err.reference_dt_over_te)]
        for (scale, code), e in d.groupby(["scale", "code"]):
            e = e.sort_values("time_s")
            ln, = ax.loglog(e.time_s, e[f"{q}_error"].clip(lower=1e-6),
                            marker="o" if code == "yade" else "s",
                            ls="-" if scale == "study" else "--", label=f"{code} {scale}")
            sp = e[f"{q}_seed_spread"].dropna()
            if len(sp):
                ax.axhspan(1e-6, sp.iloc[0], color=ln.get_color(), alpha=0.08)
            for r in e.itertuples():
                ax.annotate(f"1/{1 / r.dt_over_te:.0f}", (r.time_s, max(getattr(
                    r, f"{q}_error"), 1e-6)), fontsize=6)
        ax.set_title(scene, fontsize=9)
        ax.set_xlabel("CPU time per run (s)")
        ax.set_ylabel(f"|error| of {QUANTITIES[q]} vs the finest dt (in I0)")
        ax.legend(fontsize=7)
    fig.suptitle("Work-precision: points are dt/t_e, shaded: seed-to-seed spread at t_e/10 "
                 "(below it refinement buys nothing)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="error against run time, both codes")
    ap.add_argument("--scales", nargs="+", default=["smoke", "study"],
                    choices=("smoke", "study", "paper"))
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args(argv)
    cs = cases(tuple(args.scales))
    res = sweep.run(cs, jobs=args.jobs, progress=lambda s: print(s, flush=True))
    runs = pd.DataFrame([_row(c, s) for c, s in zip(dict.fromkeys(cs), res)])
    err = errors(runs)
    os.makedirs(OUT, exist_ok=True)
    atomic_write(os.path.join(OUT, "runs.csv"), runs.to_csv(index=False, float_format="%.6g"))
    atomic_write(os.path.join(OUT, "errors.csv"), err.to_csv(index=False, float_format="%.4g"))
    atomic_write(os.path.join(OUT, "logging.csv"),
                 logging_errors(list(dict.fromkeys(cs)), res).to_csv(index=False,
                                                                      float_format="%.4g"))
    atomic_write(os.path.join(OUT, "cheapest.csv"),
                 cheapest(err).to_csv(index=False, float_format="%.4g"))
    for q in QUANTITIES:
        plot(err, q, os.path.join(OUT, f"work_precision_{q}.png"))
    print(f"error-vs-runtime: {len(runs)} runs -> {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
