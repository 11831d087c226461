"""``make bench``: what a case costs in each code -> results/bench/.

    python -m harness bench [--parts cost ranks tune grains profile watch]
                            [--scales smoke study paper]
                            [--grains sphere rod3 cube8 rod3-bonded rod3-bonded-plastic]
                            [--repeats 3]
                            [--paper-repeats 1] [--max-case-s S]

The same scene per code, grain and scale: the 45 deg target, mu_T = 1, packing seed 1, dt =
t_e/10 (rigid grains, YADE and LIGGGHTS) or the bonded rods of Fig. 9 at vbar0 = 0.226 and
t_e/40: its brittle limit (YADE, LAMMPS bpm/rotational, LIGGGHTS bond_gran) and its plastic
connectors at eps_f = 10% (rod3-bonded-plastic: YADE, the LAMMPS plugin). Six parts, run in
this order:

- cost: every code x grain x scale, ``repeats`` times (medians quoted; paper scale
  ``paper-repeats`` times);
- ranks: the study-scale spheres and rods again with 2 MPI ranks (LIGGGHTS, LAMMPS) or 2
  threads (YADE): the speed-up of a second core;
- tune: the study-scale rods with other neighbour settings (LIGGGHTS skin and bin size) and
  collider settings (YADE verletDist, through yade_scripts/tuned.py): the speed-up each buys
  and how far it moves I_T/I0 (tuning.csv; the scene's defaults are changed only by hand);
  the setting that paid, checked on study cubes and paper spheres (TUNE_CHECK);
- grains: cost against grain count beyond the paper's slug: the paper's sphere slug stacked
  2 and 4 times along its axis (the same grains, shifted by L + d_p; the run lasts that much
  longer too, so the per-step cost is the one that measures the solver's scaling).
- profile: spheres (study, paper), rods and cubes (study) once more in each code with its
  timers: YADE's engine timers (yade_scripts/timed.py), LIGGGHTS' own breakdown (every
  LIGGGHTS summary has it, code_timers_s): where the time goes, per part and per step and
  grain (profile.csv).
- watch: the paper-scale LIGGGHTS cases with the run watch sampled (the decks) and reduced
  every step (as before issue 18's cut), back to back on the machine of the day
  (watch_cut_paper.csv: the cut's speed-up, momenta compared).

Per run: wall and CPU seconds of the code's process (all ranks), its peak memory, the steps and
sub-particles (hence sub-particle-steps per second), and the harness' own time outside the
solver (packing I/O, templating, parsing). Writes runs.csv, medians.csv (with the YADE / other
code CPU ratio on the identical case), tuning.csv, scaling.csv (fitted exponents of the cost per step and
per case against the grain count), scaling_local.csv (the per-step exponent between
neighbouring grain counts), machine.txt and cost.png. Each finished run is kept
(results/bench/runs/<case>_<scale>_np<N>_r<k>/) and never rerun, so a killed benchmark resumes;
``--max-case-s`` skips (and lists) cases whose predicted cost exceeds it, for a short session;
``--kept-only`` writes the tables from the runs kept so far.
Run it on an otherwise idle machine: the numbers are timings.
"""
from __future__ import annotations

import argparse
import contextlib
import os
import sys
import time

import numpy as np
import pandas as pd

from . import sweep
from ..run import codes, runners
from ..report.bench_tables import (GROUP, engine_times, local_scaling,  # noqa: F401
                           profile_table, scaling, study_seed_spread)
from ..report.bench_tables import medians as _medians
from ..run import impact
from ..io import RESULTS, atomic_write, out_path, save_figure
from ..slug.build import SCALE_NAMES

OUT = os.path.join(RESULTS, "bench")
ALPHA, MU = 45.0, 1.0
BONDED = "rod3-bonded"
# the same rods with Fig. 9's plastic connectors (vbar0 = 0.226, eps_f = 10%: none fails, every
# connector is watched the whole run), in the two codes that have them: YADE and the plugin
BONDED_PLASTIC = "rod3-bonded-plastic"
PLASTIC_EPS_F = 0.1
RANKS_SCALE, RANKS_GRAINS = "study", ("sphere", "rod3")
STACKS = (2, 4)                  # the paper's sphere slug, 2 and 4 times as long
# the "tune" part: study-scale rods, each setting against the default (run/runners.TUNING)
TUNE_SCALE, TUNE_GRAIN = "study", "rod3"
TUNE = {"liggghts": [{"skin_over_dp": 0.1}, {"skin_over_dp": 0.2}, {"skin_over_dp": 0.5},
                     {"binsize_over_dp": 1.3}, {"binsize_over_dp": 4.0},
                     # the two that paid, together: the one candidate for adoption
                     {"skin_over_dp": 0.5, "binsize_over_dp": 1.3}],
        "yade": [{"verlet_dist": -0.1}, {"verlet_dist": -0.25}, {"verlet_dist": -1.0}]}
# the setting that paid on the rods, checked on the other shapes before anyone adopts it:
# (code, setting, [(grain, scale), ...]); the default runs of these scenes are the cost part's
TUNE_CHECK = [("liggghts", {"binsize_over_dp": 1.3}, [("cube8", "study"), ("sphere", "paper")])]
# the "profile" part: where each code's time goes, once per scene: YADE with its engine timers
# on (yade_scripts/timed.py), LIGGGHTS from the breakdown it prints after each run command;
# the spheres at study and paper scale tell what grows faster than the grain count
PROFILE_SCENES = [("sphere", "study"), ("sphere", "paper"), ("rod3", "study"),
                  ("cube8", "study")]
PROFILE = (("profile", 1),)     # the tuning slot of a profiled run (no setting is changed)
# the "watch" part (issue 18): the paper-scale cases on the machine of the day, with the run
# watch sampled (the decks now) and reduced every step (as before the cut), back to back
# (and, where a grain has adopted settings, the sampled watch with them: watch_variants)
SAMPLED, EVERY_STEP = (("sampled", 1),), (("watch_every", 1),)
WATCH_SCENES = [("liggghts", "sphere", "paper"), ("liggghts", "rod3", "paper"),
                ("liggghts", "cube8", "paper")]


def watch_variants(code: str, grain: str) -> tuple:
    """a watch scene's runs: sampled and every step under the global settings, then sampled
    with the grain's adopted ones (runners.SHAPE_TUNING), if it has any"""
    adopted = tuple(sorted(runners.SHAPE_TUNING.get((code, grain), {}).items()))
    return (SAMPLED, EVERY_STEP) + ((SAMPLED + adopted,) if adopted else ())


def _codes(grain: str):
    return {BONDED: ("yade", "lammps", "liggghts"),
            BONDED_PLASTIC: ("yade", "lammps")}.get(grain, sweep.CODES)


def _case(code: str, grain: str, scale: str) -> sweep.Case:
    if grain == BONDED:
        from .error_runtime import bonded_case
        return bonded_case(code, scale)
    if grain == BONDED_PLASTIC:    # at smoke scale exactly Fig. 9's case
        from .error_runtime import BONDED_VBAR0
        from .fracture import bonded_case, v0_of
        return bonded_case(code, "rod3", scale, v0_of("rod3", BONDED_VBAR0), "plastic",
                           eps_f=PLASTIC_EPS_F)
    return sweep.case(code, grain, ALPHA, MU, scale)


def plan(parts, scales, grains, repeats, paper_repeats):
    """(code, grain, scale, ranks, stack, repeat, tuning) of every run, in the order they
    run (cheap and most telling first, so a short session still gets them; the benchmark
    resumes where it stopped): rigid grains below paper scale, 2 ranks, tuning, rigid grains
    at paper scale, the grain-count series, bonded rods (study scale once: ~20 min a run in
    YADE). tuning is () for the defaults, else a tuple of (name, value)."""
    rigid = [g for g in grains if g not in (BONDED, BONDED_PLASTIC)]
    small = [sc for sc in scales if sc != "paper"]
    todo = []

    def cost(gs, scs, reps):
        return [(c, g, sc, 1, 1, k, ()) for sc in scs for g in gs for c in _codes(g)
                for k in range(reps(sc))]
    if "cost" in parts:
        todo += cost(rigid, small, lambda sc: repeats)
    if "ranks" in parts:
        todo += [(c, g, RANKS_SCALE, 2, 1, k, ()) for g in RANKS_GRAINS for c in _codes(g)
                 for k in range(repeats)]
    if "tune" in parts:
        base = [(c, TUNE_GRAIN, TUNE_SCALE, 1, 1, k, ()) for c in TUNE for k in range(repeats)]
        todo += [t for t in base if t not in todo]     # the defaults, if not yet
        todo += [(c, TUNE_GRAIN, TUNE_SCALE, 1, 1, k, tuple(sorted(t.items())))
                 for c, ts in TUNE.items() for t in ts for k in range(repeats)]
    if "cost" in parts and "paper" in scales:
        todo += cost(rigid, ["paper"], lambda sc: paper_repeats)
    if "tune" in parts:
        todo += [(c, g, sc, 1, 1, k, tuple(sorted(t.items()))) for c, t, scenes in TUNE_CHECK
                 for g, sc in scenes if g in grains and sc in scales
                 for k in range(paper_repeats if sc == "paper" else repeats)]
    if "grains" in parts:
        todo += [(c, "sphere", "paper", 1, n, 0, ()) for n in STACKS for c in sweep.CODES]
    if "profile" in parts:
        todo += [(c, g, sc, 1, 1, 0, PROFILE) for g, sc in PROFILE_SCENES
                 if g in grains and sc in scales for c in sweep.CODES]
    if "watch" in parts:
        todo += [(c, g, sc, 1, 1, 0, v) for c, g, sc in WATCH_SCENES
                 if g in grains and sc in scales
                 for v in watch_variants(c, g)]
    bonded = [g for g in (BONDED, BONDED_PLASTIC) if g in grains]
    if "cost" in parts and bonded:
        # never at paper scale (hours per case here); study scale once
        todo += cost(bonded, small, lambda sc: repeats if sc == "smoke" else 1)
    return todo


WATCH_SLOTS = ("sampled", "watch_every")   # the watch part's labels, not tuning settings


@contextlib.contextmanager
def _watch_every(every):
    """the runners' run watch every ``every`` steps (None: as the decks have it)"""
    from ..run import runners
    keep = runners.watch_steps
    if every:
        runners.watch_steps = lambda m: int(every)
    try:
        yield
    finally:
        runners.watch_steps = keep


def _stacked(case: sweep.Case, n: int):
    """the case's packing n times along the slug axis (z), each copy L + d_p further up"""
    from ..slug import build as slug
    from ..slug.packing import Packing, concat
    p = Packing.read(slug.get(case.spec, progress=lambda s: None))
    shift = case.spec.slug_L + 2 * float(p.radius.max())
    parts = []
    for k in range(n):
        q = Packing(grain=p.grain.copy(), pos=p.pos + [0.0, 0.0, k * shift],
                    radius=p.radius.copy(), vel=p.vel.copy(), density=p.density,
                    shape=p.shape, meta=dict(p.meta))
        parts.append(q)
    return concat(parts)


def _machines(kept_only: bool) -> list:
    """the machines the kept runs were timed on (results/bench/machine.txt), and this one
    when it times runs: a regeneration names the machines of record, not the one it runs on;
    runs timed on another machine than the kept ones are named, since medians then mix them"""
    path = os.path.join(OUT, "machine.txt")
    recorded = open(path).read().split("\n") if os.path.exists(path) else []
    recorded = [m for m in recorded if m.strip()]
    here = codes.machine()
    if kept_only or here in recorded:
        return recorded or [here]
    if recorded:
        print(f"bench: the kept runs were timed on {'; '.join(recorded)}, this one is {here}: "
              "the medians mix machines (move results/bench/runs aside to time every run here)",
              file=sys.stderr)
    return recorded + [here]


def _predicted_s(done: pd.DataFrame, code, grain, n_grains, slug_L) -> float:
    """a rough CPU cost of a run not yet made, from the kept ones of the same code and grain:
    grains x steps, and the steps follow the slug's length"""
    if not len(done):
        return 0.0
    d = done[(done.code == code) & (done.grain == grain)]
    if not len(d):
        return 0.0
    return float((d.cpu_s / (d.n_grains * d.slug_L)).median() * n_grains * slug_L)


def run(parts, scales, grains, repeats: int, paper_repeats: int, max_case_s=None,
        progress=print, kept_only=False, codes=None) -> pd.DataFrame:
    rows, skipped = [], []
    todo = [t for t in plan(parts, scales, grains, repeats, paper_repeats)
            if not codes or t[0] in codes]
    t0 = time.perf_counter()
    ran = 0
    for i, (code, grain, scale, ranks, stack, k, tune) in enumerate(todo):
        case = _case(code, grain, scale)
        tag = (f"{scale}" + (f"_x{stack}" if stack > 1 else "") + f"_np{ranks}"
               + "".join(f"_{n}{v:g}" for n, v in tune))
        out = os.path.join(OUT, "runs", f"{case.name}_{tag}_r{k + 1}")
        s = sweep.cached(case, out, failed=True)   # a kept run is never run again
        slug_L = case.spec.slug_L * stack
        if s is None and kept_only:
            skipped.append(f"{case.name} {tag} (not run yet)")
            continue
        if s is None:
            pred = _predicted_s(pd.DataFrame(rows), code, grain,
                                case.spec.model.n_grains * stack, slug_L)
            if max_case_s and pred > max_case_s:
                skipped.append(f"{case.name} {tag} (predicted {pred:.0f} s)")
                continue
            el = time.perf_counter() - t0
            progress(f"bench: [{i + 1}/{len(todo)}] {tag} {case.name} repeat {k + 1}"
                     + (f" (about {pred:.0f} s)" if pred else "")
                     + (f"; {el / 60:.0f} min so far" if ran else ""))
            extra = {"case_key": case.key(), "bench": {"stack": stack, "ranks": ranks}}
            kw = {"np": ranks}
            if tune != PROFILE:
                # against the global settings, not a grain's adopted ones (SHAPE_TUNING):
                # "default" keeps one meaning for the kept runs and the new
                kw["tuning"] = {**runners.global_tuning(),
                                **{n: v for n, v in tune if n not in WATCH_SLOTS}}
            elif code == "yade":      # LIGGGHTS' summaries carry its timers anyway
                kw["yade_wrapper"] = "timed.py"
            if stack > 1:   # (the run's time bound follows the given packing's length)
                kw["packing"] = _stacked(case, stack)
            with _watch_every(dict(tune).get("watch_every")):
                s = impact.run_case(code, case.grain, ALPHA, scale, case.model, out,
                                    extra=extra, **kw)
            ran += 1
        if s.get("status") != "ok":
            progress(f"bench: {case.name} {tag}: {s.get('status')} ({s.get('reason')})")
            continue
        rows.append({"code": code, "grain": grain, "scale": scale, "stack": stack,
                     "tuning": "profile" if tune == PROFILE else
                     ", ".join(f"{n} = {v:g}" for n, v in tune) or "default",
                     "ranks": s.get("ranks", ranks), "repeat": k + 1, "slug_L": slug_L,
                     "n_grains": s["n_grains"], "n_subparticles": s["n_subparticles"],
                     "steps": s["steps"], "dt_over_te": s["dt_over_te"], "wall_s": s["wall_s"],
                     "cpu_s": s.get("cpu_s"), "solver_s": s.get("solver_s"),
                     "harness_s": s.get("harness_s"), "max_rss_mb": s.get("max_rss_mb"),
                     "IT_over_I0": s.get("IT_over_I0"), "code_version": s["code_version"],
                     "engine_times": engine_times(s) if tune == PROFILE else None})
    for line in skipped:
        progress(f"bench: skipped: {line}")
    df = pd.DataFrame(rows)
    if len(df):
        df["subparticle_steps_per_s"] = df.n_subparticles * df.steps / df.solver_s
        df["outside_solver_share"] = df.harness_s / df.solver_s
    return df


def tuning_table(df: pd.DataFrame, spread: dict) -> pd.DataFrame:
    """per code and setting: median CPU against the default's, and I_T/I0 against the
    default's; a setting is worth keeping when it is faster by more than the repeats' own
    scatter and moves I_T/I0 by less than the seed spread of the scene"""
    scenes = {(TUNE_GRAIN, TUNE_SCALE)} | {gs for _, _, sc in TUNE_CHECK for gs in sc}
    in_scene = np.array([(g, sc) in scenes for g, sc in zip(df.grain, df.scale)], bool)
    d = df[in_scene & (df["stack"] == 1).to_numpy() & (df.ranks == 1).to_numpy()
           & (df.tuning != "profile").to_numpy()
           & ~df.tuning.str.contains("|".join(WATCH_SLOTS)).to_numpy()]   # (watch_table's)
    rows = []
    for (code, grain, scale), dc in d.groupby(["code", "grain", "scale"]):
        base = dc[dc.tuning == "default"]
        if not len(base) or len(dc.tuning.unique()) < 2:
            continue
        t0, q0 = base.cpu_s.median(), base.IT_over_I0.median()
        # one run per setting at paper scale: the scatter of the study repeats stands in
        scatter = float((base.cpu_s.max() - base.cpu_s.min()) / t0) if len(base) > 1 else 0.0
        sp = spread.get((code, grain, scale), np.nan)
        for setting, ds in dc.groupby("tuning"):
            speedup = t0 / ds.cpu_s.median()
            dq = float(ds.IT_over_I0.median() - q0)
            keep = ("default" if setting == "default" else
                    "keep" if speedup - 1 > max(scatter, 0.03) and abs(dq) <= sp else
                    "no gain" if speedup - 1 <= max(scatter, 0.03) else "changes I_T")
            rows.append({"code": code, "grain": grain, "scale": scale, "setting": setting,
                         "runs": len(ds),
                         "cpu_s": ds.cpu_s.median(), "speedup": speedup,
                         "IT_over_I0": ds.IT_over_I0.median(), "IT_minus_default": dq,
                         "seed_spread": sp, "timing_scatter": scatter, "verdict": keep})
    return pd.DataFrame(rows)


def watch_table(df: pd.DataFrame) -> pd.DataFrame:
    """the watch part, per scene: CPU and I_T/I0 of each variant against the sampled decks'
    (the same machine, back to back): the cut's speed-up, and any other setting's on top"""
    rows = []
    for code, grain, scale in WATCH_SCENES:
        d = df[(df.code == code) & (df.grain == grain) & (df.scale == scale)
               & df.tuning.str.contains("|".join(WATCH_SLOTS), regex=True)]
        base = d[d.tuning == "sampled = 1"]
        if not len(base):
            continue
        t0, q0 = float(base.cpu_s.iloc[0]), float(base.IT_over_I0.iloc[0])
        adopted = runners.SHAPE_TUNING.get((code, grain), {})
        mine = ", ".join(f"{n} = {v:g}" for n, v in sorted(adopted.items()))
        for r in d.itertuples():
            rows.append({"code": code, "grain": grain, "scale": scale,
                         "variant": {"sampled = 1": "watch sampled (the decks" + (
                                         ", global settings)" if adopted else ")"),
                                     "watch_every = 1": "watch every step (before the cut)"}.get(
                                         r.tuning, r.tuning.replace("sampled = 1, ",
                                                                    "watch sampled, ")
                                         + (" (adopted: runners.SHAPE_TUNING)"
                                            if mine and r.tuning.endswith(mine) else "")),
                         "cpu_s": r.cpu_s, "core_minutes": r.cpu_s / 60,
                         "cpu_over_sampled": r.cpu_s / t0, "IT_over_I0": r.IT_over_I0,
                         "IT_minus_sampled": r.IT_over_I0 - q0})
    return pd.DataFrame(rows)


# the error-against-run-time scene whose seed spread (seeds 1-3) judges a setting on a grain;
# the spheres' scene is frictionless (the tightest spread measured), and a paper-scale check
# is judged by the study-scale spread (no paper-scale seeds are run)
def plot(med: pd.DataFrame, path: str, machine: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    one = med[med.ranks == 1]
    for (code, grain), d in one.groupby(["code", "grain"]):
        d = d.sort_values("n_grains")
        kw = dict(marker={"yade": "o", "liggghts": "s"}.get(code, "^"),
                  ls="-" if code == "yade" else "--", label=f"{code} {grain}")
        axs[0].loglog(d.n_grains, d.cpu_s, **kw)
        axs[1].loglog(d.n_grains, d.cpu_s / d.steps, **kw)
    # the paper's cost of a rigid-grain case (section 2.4: 1-10 core-hours, Abaqus) and the
    # issue's targets for the faster code (1 core-minute spheres, 10 cubes), at its grain count
    n_paper = float(sweep.case("liggghts", "sphere", ALPHA, MU, "paper").spec.model.n_grains)
    marks = [axs[0].vlines(n_paper, 3600, 36000, color="k", lw=4, alpha=0.35,
                           label="the paper: 1-10 core-h (Abaqus)"),
             axs[0].plot([n_paper] * 2, [60, 600], "k_", ms=14, mew=2,
                         label="targets: 1 (spheres), 10 (cubes) core-min")[0]]
    if len(one):
        n = np.array([one.n_grains.min(), one.n_grains.max()], float)
        ref = one[one.n_grains == one.n_grains.min()]
        c0 = float((ref.cpu_s / ref.steps).median())
        axs[1].loglog(n, c0 * n / n[0], "k:", lw=0.8, label="~ N")
        axs[1].loglog(n, c0 * (n / n[0]) ** 1.1, "k-.", lw=0.8, label="~ N^1.1 (target)")
    for ax, ylab in zip(axs, ("CPU s per case", "CPU s per step")):
        ax.set_xlabel("grains in the slug (smoke, study, paper, paper x2, x4)")
        ax.set_ylabel(ylab)
        ax.grid(alpha=0.3, which="both")
    axs[0].legend(handles=marks, fontsize=7, loc="upper left")   # the codes: right panel
    axs[1].legend(fontsize=7)
    fig.suptitle(f"Cost of one case, one core, medians (machine: {machine})", fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def medians(df: pd.DataFrame) -> pd.DataFrame:
    """bench_tables.medians with the bonded grains of this benchmark"""
    return _medians(df, bonded=(BONDED, BONDED_PLASTIC))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="benchmark of each code on the identical case")
    ap.add_argument("--parts", nargs="+",
                    default=["cost", "ranks", "tune", "grains", "profile", "watch"],
                    choices=("cost", "ranks", "tune", "grains", "profile", "watch"))
    ap.add_argument("--scales", nargs="+", default=list(SCALE_NAMES),
                    choices=SCALE_NAMES)
    ap.add_argument("--grains", nargs="+",
                    default=["sphere", "rod3", "cube8", BONDED, BONDED_PLASTIC],
                    choices=("sphere", "rod3", "cube8", BONDED, BONDED_PLASTIC))
    ap.add_argument("--codes", nargs="+", choices=("yade", "liggghts", "lammps"),
                    help="only these codes' runs (default: all)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--paper-repeats", type=int, default=1)
    ap.add_argument("--max-case-s", type=float, default=None,
                    help="skip runs predicted to cost more CPU seconds than this")
    ap.add_argument("--kept-only", action="store_true",
                    help="the tables from the runs kept so far; run nothing")
    args = ap.parse_args(argv)
    if args.repeats < 1 or args.paper_repeats < 1:
        ap.error("--repeats and --paper-repeats must be at least 1")
    df = run(args.parts, args.scales, args.grains, args.repeats, args.paper_repeats,
             args.max_case_s, progress=lambda s: print(s, flush=True),
             kept_only=args.kept_only, codes=args.codes)
    if not len(df):
        print("bench: no successful runs", file=sys.stderr)
        return 4
    med = medians(df)
    out = out_path("bench")
    os.makedirs(out, exist_ok=True)
    atomic_write(os.path.join(out, "runs.csv"), df.drop(columns=["engine_times"]).to_csv(
        index=False, float_format="%.6g"))
    atomic_write(os.path.join(out, "medians.csv"), med.to_csv(index=False, float_format="%.5g"))
    atomic_write(os.path.join(out, "scaling.csv"), scaling(med).to_csv(index=False,
                                                                       float_format="%.3f"))
    atomic_write(os.path.join(out, "scaling_local.csv"),
                 local_scaling(med).to_csv(index=False, float_format="%.3f"))
    pt = profile_table(df)
    if len(pt):
        atomic_write(os.path.join(out, "profile.csv"), pt.to_csv(index=False,
                                                                 float_format="%.4g"))
    tt = tuning_table(df, study_seed_spread())
    if len(tt):
        atomic_write(os.path.join(out, "tuning.csv"), tt.to_csv(index=False,
                                                                float_format="%.5g"))
    wt = watch_table(df)
    if len(wt):
        atomic_write(os.path.join(out, "watch_cut_paper.csv"),
                     wt.to_csv(index=False, float_format="%.6g"))
    machines = _machines(args.kept_only)
    atomic_write(os.path.join(out, "machine.txt"), "\n".join(machines) + "\n")
    plot(med, os.path.join(out, "cost.png"), "; ".join(machines))
    print(f"bench: {len(df)} runs -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
