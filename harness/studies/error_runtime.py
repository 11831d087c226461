"""``make error-vs-runtime``: how accurate a number is for the time it costs ->
results/error_vs_runtime/.

    python -m harness error-vs-runtime [--scales smoke study] [--jobs N]

For a representative set of scenes, in YADE and LIGGGHTS, on one packing per scale: the time
step is swept (dt/t_e = 1/5 ... 1/80) and the error of I_T/I0 and (I_T^z - I_T^y)/I0 is taken
against the finest step of the same code and packing; the frictionless scene also has its
analytic answer (I_T^y / I_T^z = cot(alpha) exactly, eq. 3.4). The force-logging interval is
the other accuracy setting: every run logs the target force every step, and each summary says
what sampling it every k steps (held k dt) would have cost (logging.csv).
Each point carries the run's CPU time. The seed-to-seed spread of the same scene (packing seeds
1-3 at dt = t_e/10) is drawn as a band: below it, refinement buys nothing.

The bonded scene (Phi = 3 rods with brittle connectors at the paper's vbar0 = 0.226, the brittle
limit of Fig. 9) runs in YADE and LAMMPS, the two codes with breakable bonds, at the smoke scale
only (a bonded run costs 10-50x a rigid one) and at dt/t_e = 1/20 ... 1/160: the connectors set
the critical step (t_e/40 is the bonded grains' default), and psi, the fragmented fraction, is
a third quantity. A step at which a code's run is unstable is recorded as such (the plots name
it), never as an error.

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
from ..io import atomic_write, out_path, read_table, save_figure, write_table
from ..model.params import BONDED_DT_OVER_TE as BONDED_DT, PAPER_DT_OVER_TE
from ..slug.build import SCALE_NAMES
from ..io import RESULTS

OUT = os.path.join(RESULTS, "error_vs_runtime")
# (label, grain, alpha, mu_T): the representative set; the frictionless inclined
# spheres have an exact answer
SCENES = [("normal spheres", "sphere", 90.0, 1.0),
          ("inclined rods Phi = 3", "rod3", 45.0, 1.0),
          ("inclined cubes", "cube8", 45.0, 1.0),
          ("inclined spheres, mu_T = 0", "sphere", 45.0, 0.0)]
DT_OVER_TE = (1 / 5, 1 / 10, 1 / 20, 1 / 40, 1 / 80)
SEEDS = (1, 2, 3)
QUANTITIES = {"IT_over_I0": "I_T/I0", "IT_z_minus_y_over_I0": "(I_T^z - I_T^y)/I0"}
# the bonded scene: its own codes, steps (finest t_e/160), scale and seed-spread step
BONDED = ("inclined bonded rods Phi = 3, brittle", "rod3-bonded", 45.0, 1.0)
BONDED_CODES = ("yade", "lammps")
BONDED_DT_OVER_TE = (1 / 20, 1 / 40, 1 / 80, 1 / 160)
BONDED_VBAR0 = 0.226                      # the paper's velocity
BONDED_QUANTITIES = {**QUANTITIES, "psi": "psi"}


def _is_bonded(grain: str) -> bool:
    return grain.endswith("-bonded")


def _spread_dt(grain: str) -> float:
    """the step the seed spread is taken at: the figures' own (t_e/10 rigid, t_e/40 bonded)"""
    return BONDED_DT if _is_bonded(grain) else PAPER_DT_OVER_TE


def _case(code, grain, alpha, mu, scale, seed=1, dt_over_te=PAPER_DT_OVER_TE) -> sweep.Case:
    # the paper's step is the figures' own case (sweep.case, with its snapshots where the
    # figures take them): one run serves both, and the two never share a folder with
    # different keys
    if abs(dt_over_te - PAPER_DT_OVER_TE) < 1e-12:
        return sweep.case(code, grain, alpha, mu, scale, seed)
    ov = (("dt_over_te", float(f"{dt_over_te:.6g}")),)
    return sweep.Case(code, grain, float(alpha), float(mu), scale, int(seed), (), ov)


def bonded_case(code, scale, seed=1, dt_over_te=BONDED_DT) -> sweep.Case:
    # at the default step this is exactly Fig. 9's brittle-limit case (one run serves both)
    from .fracture import v0_of
    ov = {"v0": v0_of("rod3", BONDED_VBAR0)}
    if abs(dt_over_te - BONDED_DT) > 1e-12:
        ov["dt_over_te"] = float(f"{dt_over_te:.6g}")
    return sweep.Case(code, BONDED[1], BONDED[2], BONDED[3], scale, int(seed), (),
                      tuple(sorted(ov.items())), (("bond_failure", "brittle"),))


def cases(scales=("smoke", "study")) -> List[sweep.Case]:
    out = []
    for scale in scales:
        for _, g, a, mu in SCENES:
            for code in sweep.CODES:
                out += [_case(code, g, a, mu, scale, 1, f) for f in DT_OVER_TE]
                out += [_case(code, g, a, mu, scale, s) for s in SEEDS[1:]]
    if "smoke" in scales:
        for code in BONDED_CODES:
            out += [bonded_case(code, "smoke", 1, f) for f in BONDED_DT_OVER_TE]
            out += [bonded_case(code, "smoke", s) for s in SEEDS[1:]]
    return out


def _row(c: sweep.Case, s: dict) -> dict:
    return {"scale": c.scale, "code": c.code, "grain": c.grain, "alpha": c.alpha,
            "mu_T": c.mu_T, "seed": c.seed, "dt_over_te": c.model.dt_over_te,
            "status": s["status"], "IT_over_I0": s.get("IT_over_I0", np.nan),
            "IT_z_minus_y_over_I0": s.get("IT_z_over_I0", np.nan) - s.get("IT_y_over_I0", np.nan),
            "IT_y_over_z": s.get("IT_y_over_I0", np.nan) / s.get("IT_z_over_I0", np.nan),
            "psi": s.get("psi", np.nan), "reason": s.get("reason", "") if s["status"] != "ok"
            else "",
            "wall_s": s.get("wall_s", np.nan), "cpu_s": s.get("cpu_s", np.nan),
            "n_grains": s.get("n_grains"), "out_dir": os.path.relpath(c.out_dir, sweep.codes.REPO)}


def errors(runs: pd.DataFrame) -> pd.DataFrame:
    """per scene, code, scale and dt: |Q - Q(finest dt)| (seed 1), the seed spread (sample
    standard deviation of seeds 1-3 at t_e/10) and, for mu_T = 0, the analytic error. Both
    quantities are already fractions of I0, so errors are absolute, in I0: (I_T^z - I_T^y) is
    zero in the frictionless scene, where a relative error would mean nothing."""
    rows = []
    for label, g, a, mu in SCENES + [BONDED]:
        scene = runs[(runs.grain == g) & (runs.alpha == a) & (runs.mu_T == mu)]
        qs = BONDED_QUANTITIES if _is_bonded(g) else QUANTITIES
        for (scale, code), d_all in scene.groupby(["scale", "code"]):
            d = d_all[d_all.status == "ok"]
            s1 = d[d.seed == 1].sort_values("dt_over_te")
            if not len(s1):
                continue
            ref = s1.iloc[0]
            spread = d[np.isclose(d.dt_over_te, _spread_dt(g))]
            # a step whose run did not finish well: a row without an error, with its status
            for r in d_all[(d_all.seed == 1) & (d_all.status != "ok")].itertuples():
                rows.append({"scene": label, "scale": scale, "code": code,
                             "dt_over_te": r.dt_over_te, "status": r.status,
                             "reference_dt_over_te": ref.dt_over_te, "cpu_s": r.cpu_s,
                             "wall_s": r.wall_s, "time_s": np.nan})
            for r in s1.itertuples():
                # CPU seconds where the summary has them (older t_e/10 runs: wall seconds,
                # which on an idle core are within a few % of CPU)
                row = {"scene": label, "scale": scale, "code": code, "dt_over_te": r.dt_over_te,
                       "status": "ok", "reference_dt_over_te": ref.dt_over_te, "cpu_s": r.cpu_s,
                       "wall_s": r.wall_s,
                       "time_s": r.cpu_s if np.isfinite(r.cpu_s) else r.wall_s}
                for q in qs:
                    row[f"{q}_error"] = abs(getattr(r, q) - ref[q])
                    row[f"{q}_seed_spread"] = (spread[q].std(ddof=1)
                                               if len(spread) > 1 else np.nan)
                if mu == 0.0:
                    row["analytic_error"] = abs(r.IT_y_over_z - 1 / np.tan(np.radians(a)))
                rows.append(row)
    return pd.DataFrame(rows).sort_values(["scene", "scale", "code", "dt_over_te"],
                                          ignore_index=True)


def logging_errors(cs, res) -> pd.DataFrame:
    """what logging the force every k steps would cost (harness/run/impulse.sampling_errors: the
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
        qs = BONDED_QUANTITIES if scene == BONDED[0] else QUANTITIES
        for tol in (0.01, 0.02, 0.05):
            for q in qs:
                good = []
                for scale, e in d.groupby("scale"):
                    e = e.sort_values("dt_over_te")        # finest first
                    # an unstable step has no error: it and every coarser one fail
                    within = (e[f"{q}_error"] <= tol).to_numpy()
                    n = len(within) if within.all() else int(np.argmin(within))
                    if n:
                        good.append(e.iloc[n - 1])         # the coarsest of the good run
                best = min(good, key=lambda r: r.time_s) if good else None
                spread = d[f"{q}_seed_spread"].dropna()
                rows.append({"scene": scene, "code": code, "quantity": qs[q],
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
    has = err[f"{q}_error"].notna() if f"{q}_error" in err else err.scene.isna()
    scenes = [s for s, *_ in SCENES + [BONDED] if s in set(err.scene[has])]
    fig, axs = plt.subplots(1, len(scenes), figsize=(4.2 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axs[0], scenes):
        d = err[(err.scene == scene) & (err.dt_over_te > err.reference_dt_over_te)]
        bad = d[d.status != "ok"]
        d = d[d.status == "ok"]
        if len(bad):
            ax.text(0.02, 0.02, "not stable: " + ", ".join(
                f"{r.code} {r.scale} t_e/{1 / r.dt_over_te:.0f}" for r in bad.itertuples()),
                transform=ax.transAxes, fontsize=6.5, color="tab:red")
        for (scale, code), e in d.groupby(["scale", "code"]):
            e = e.sort_values("time_s")
            ln, = ax.loglog(e.time_s, e[f"{q}_error"].clip(lower=1e-6),
                            marker={"yade": "o", "liggghts": "s"}.get(code, "^"),
                            ls="-" if scale == "study" else "--", label=f"{code} {scale}")
            sp = e[f"{q}_seed_spread"].dropna()
            if len(sp):
                ax.axhspan(1e-6, sp.iloc[0], color=ln.get_color(), alpha=0.08)
            for r in e.itertuples():
                ax.annotate(f"1/{1 / r.dt_over_te:.0f}", (r.time_s, max(getattr(
                    r, f"{q}_error"), 1e-6)), fontsize=6)
        ax.set_title(scene, fontsize=9)
        ax.set_xlabel("CPU time per run (s)")
        ax.set_ylabel(f"|error| of {BONDED_QUANTITIES[q]} vs the finest dt"
                      + ("" if q == "psi" else " (in I0)"))
        ax.legend(fontsize=7)
    fig.suptitle("Work-precision: points are dt/t_e, shaded: seed-to-seed spread at the "
                 "figures' step (t_e/10 rigid, t_e/40 bonded; below it refinement buys nothing)",
                 fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="error against run time, both codes")
    ap.add_argument("--scales", nargs="+", default=["smoke", "study"],
                    choices=SCALE_NAMES)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--from-table", action="store_true", help="errors, cheapest steps and "
                    "plots from the committed runs.csv alone (logging.csv needs the summaries)")
    args = ap.parse_args(argv)
    out = out_path("error_vs_runtime")
    os.makedirs(out, exist_ok=True)
    if args.from_table:
        runs = read_table(os.path.join(OUT, "runs.csv"))
    else:
        cs = cases(tuple(args.scales))
        res = sweep.run(cs, jobs=args.jobs, progress=lambda s: print(s, flush=True))
        runs = write_table(os.path.join(out, "runs.csv"), pd.DataFrame(
            [_row(c, s) for c, s in zip(dict.fromkeys(cs), res)]), "%.6g")
        atomic_write(os.path.join(out, "logging.csv"),
                     logging_errors(list(dict.fromkeys(cs)), res).to_csv(index=False,
                                                                          float_format="%.4g"))
    err = errors(runs)
    atomic_write(os.path.join(out, "errors.csv"), err.to_csv(index=False, float_format="%.4g"))
    atomic_write(os.path.join(out, "cheapest.csv"),
                 cheapest(err).to_csv(index=False, float_format="%.4g"))
    for q in BONDED_QUANTITIES:
        plot(err, q, os.path.join(out, f"work_precision_{q}.png"))
    print(f"error-vs-runtime: {len(runs)} runs -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
