"""Experiments that test a reading of the paper without changing the figures' scenes ->
results/experiments/<name>/.

    python -m harness experiment cumulative-axial [--jobs N]

cumulative-axial: why does our psi fall two orders of magnitude faster with eps_f than the
paper's? Hypothesis (results/fracture_report.md, reason 1): our connector's axial plastic strain
is the net tensile set, with no compressive yield, while Abaqus' equivalent plastic strain
accumulates every excursion in both directions. The same YADE cases as Fig. 9's plastic ones
(rods Phi = 3, vbar0 = 0.226, 45 deg, mu_T = 1, smoke scale) run with
yade_scripts/cumulative_axial.py: compressive yield at N_y, the contact alongside the
connector (the paper's sum), and the axial plastic strain summed over every step. Each run is
kept under its case key and the wrapper's text, and never rerun.

    python -m harness experiment step-gap

step-gap: why does YADE break more connectors than the LAMMPS plugin on the same slug (study
rods, vbar0 = 0.226, eps_f = 3%: 106 against 18), when a single grain breaks the same ones in
both? Hypothesis: YADE's moment law gains energy at small rotations at the bonded step t_e/40
(docs/bond-mapping.md section 3: a free rod bent 2e-3 rad gains 3% over 40,000 steps there,
nothing at t_e/80), and a connector carries no damping, so YADE's grains keep straining their
connectors after the impact. Test: the same case at t_e/40 and t_e/80 in both codes and at
t_e/160 in YADE, each connector's failure step recorded (yade_scripts/break_times.py; the plugin's own log). The t_e/40
runs are the figures' runs again (checked: the same I_T/I0 and broken count as the cached run).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd

from ..run import codes
from . import fracture, sweep
from ..run import impact
from ..io import RESULTS, out_path, read_table, save_figure, write_gz, write_table
from ..model.specs import BONDED_DT_OVER_TE
from ..slug.build import SCALES

OUT = os.path.join(RESULTS, "experiments")
WRAPPER = "cumulative_axial.py"
EPS_F = (0.001, 0.01, 0.1, 0.3, 1.0, 2.0)
VBAR0 = 0.226


def cases():
    v0 = fracture.v0_of("rod3", VBAR0)
    return [fracture.bonded_case("yade", "rod3", "smoke", v0, "plastic", eps_f=e) for e in EPS_F]


def _experiment_key(case, wrapper=None) -> str:
    """an experiment run's key: its case's and the YADE wrapper's text (none: the case's own
    scene)"""
    text = ""
    if wrapper:
        with open(os.path.join(codes.YADE_SCRIPTS, wrapper)) as f:
            text = f.read()
    return hashlib.sha1((case.key() + text).encode()).hexdigest()[:16]


def _kept_at(out: str, key: str):
    """the summary kept in out under key, or None"""
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            s = json.load(f)
        if s.get("experiment_key") == key:
            return s
    return None


def _key(case) -> str:
    return _experiment_key(case, WRAPPER)


def _out(case) -> str:
    return os.path.join(OUT, "cumulative_axial", case.name)


def _kept(case):
    return _kept_at(_out(case), _key(case))


def run(jobs: int = 1, progress=print):
    cs = cases()
    todo = [c for c in cs if _kept(c) is None]
    progress(f"cumulative-axial: {len(cs)} cases, {len(cs) - len(todo)} kept, {len(todo)} to run")

    def one(c):
        s = impact.run_case("yade", c.grain, c.alpha, c.scale, c.model, _out(c),
                            extra={"experiment_key": _key(c), "case_key": c.key()},
                            yade_wrapper=WRAPPER)
        progress(f"cumulative-axial: eps_f = {dict(c.overrides)['eps_f']:g}: {s['status']} "
                 f"psi = {s.get('psi', float('nan')):.3f}, I_T/I0 = "
                 f"{s.get('IT_over_I0', float('nan')):.4f}")
        return s
    # in rising eps_f, jobs at a time; once a run breaks no connector, every larger eps_f is
    # the same run (plastic strains only grow: fracture.same_run)
    todo.sort(key=lambda c: dict(c.overrides)["eps_f"])
    while todo:
        done_clean = [c for c in cs if (_kept(c) or {}).get("n_bonds_broken") == 0]
        if done_clean:
            src = min(done_clean, key=lambda c: dict(c.overrides)["eps_f"])
            e0 = dict(src.overrides)["eps_f"]
            for c in [c for c in todo if dict(c.overrides)["eps_f"] > e0]:
                fracture.same_run(c, src, _kept(src), out_dir=_out(c), source_dir=_out(src),
                                  experiment_key=_key(c))
                progress(f"cumulative-axial: eps_f = {dict(c.overrides)['eps_f']:g}: the same "
                         f"run as eps_f = {e0:g} (no connector failed there)")
            todo = [c for c in todo if _kept(c) is None]
            if not todo:
                break
        wave, todo = todo[:max(1, jobs)], todo[max(1, jobs):]
        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            list(pool.map(one, wave))
    rows = []
    for c in cs:
        s = _kept(c) or {}
        base = sweep.cached(c) or {}
        rows.append({"eps_f": dict(c.overrides)["eps_f"], "status": s.get("status", "missing"),
                     "psi": s.get("psi", np.nan), "IT_over_I0": s.get("IT_over_I0", np.nan),
                     "IT_z_minus_y_over_I0": s.get("IT_z_over_I0", np.nan)
                     - s.get("IT_y_over_I0", np.nan),
                     "psi_net_axial": base.get("psi", np.nan),
                     "IT_over_I0_net_axial": base.get("IT_over_I0", np.nan),
                     "wall_s": s.get("wall_s", np.nan)})
    df = pd.DataFrame(rows)
    out = os.path.join(OUT, "cumulative_axial")
    os.makedirs(out, exist_ok=True)
    df = write_table(os.path.join(out, "cumulative_axial.csv"), df, "%.6g")
    _plot(df, os.path.join(out, "cumulative_axial.png"))
    return df


def _plot(df, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = df[df.status == "ok"]
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    axs[0].plot(df.eps_f, df.psi_net_axial, "o-", label="net tensile axial set (Fig. 9)")
    axs[0].plot(ok.eps_f, ok.psi, "s--", label="cumulative axial, compressive yield, contact")
    axs[0].plot([2.0], [0.30], "k*", ms=12, label="paper: ~30% at 200%")
    axs[1].plot(df.eps_f, df.IT_over_I0_net_axial, "o-", label="net tensile axial set")
    axs[1].plot(ok.eps_f, ok.IT_over_I0, "s--", label="cumulative axial")
    for ax, lab in zip(axs, ("psi", "I_T / I_0")):
        ax.set_xscale("log")
        ax.set_xlabel("eps_f")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("YADE, rods Phi = 3, vbar0 = 0.226, smoke scale: two readings of the "
                 "connector's axial plasticity", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


# step-gap ---------------------------------------------------------------------------------
STEP_GAP = "step_gap"
STEP_WRAPPER = "break_times.py"
STEP_EPS_F = 0.03
# the bonded default t_e/40, and half of it; YADE a quarter too (its gain falls with the step)
STEP_DT = {"yade": (0.025, 0.0125, 0.00625), "lammps": (0.025, 0.0125)}
BREAK_FILE = {"yade": "case.bonds.csv", "lammps": "bonds.dump"}
LINE_OF_STEP = {40: "-", 80: "--", 160: ":"}


def step_cases():
    v0 = fracture.v0_of("rod3", VBAR0)
    return [fracture.bonded_case(code, "rod3", "study", v0, "plastic", eps_f=STEP_EPS_F,
                                 **({} if dt == BONDED_DT_OVER_TE else {"dt_over_te": dt}))
            for code in ("yade", "lammps") for dt in STEP_DT[code]]


def _step_key(case) -> str:
    return _experiment_key(case, STEP_WRAPPER if case.code == "yade" else None)


def _step_out(case) -> str:
    return os.path.join(OUT, STEP_GAP, case.name)


def _step_kept(case):
    return _kept_at(_step_out(case), _step_key(case))


def slug_length(case) -> float:
    return SCALES[case.scale][1]


def failure_times(case):
    """a kept step-gap run's failure times, sorted, and its end, as t v0 / L from its start"""
    m = case.model
    per_step = m.dt * m.v0 / slug_length(case)
    steps = read_table(os.path.join(_step_out(case), "breaks.csv.gz")).step.to_numpy()
    return np.sort(steps * per_step), _step_kept(case)["steps"] * per_step


def break_steps(code: str, path: str) -> pd.DataFrame:
    """the broken connectors of a run and the step each broke at: YADE's final bond state
    with break_times.py's column, or the plugin's log (id1 id2 step ...; atom ids from 1)"""
    if code == "yade":
        b = pd.read_csv(path)
        b = b[b.break_step >= 0]
        return pd.DataFrame({"i": b.i, "j": b.j, "step": b.break_step}).reset_index(drop=True)
    rows = [(int(r[0]) - 1, int(r[1]) - 1, int(float(r[2]))) for r in codes.dump_local_rows(path)]
    return pd.DataFrame(rows, columns=["i", "j", "step"])


def run_step_gap(progress=print) -> pd.DataFrame:
    cs = step_cases()
    todo = [c for c in cs if _step_kept(c) is None]
    progress(f"step-gap: {len(cs)} cases, {len(cs) - len(todo)} kept, {len(todo)} to run")
    for k, c in enumerate(todo):
        out = _step_out(c)
        t0 = time.time()
        progress(f"step-gap: {k + 1}/{len(todo)} {c.name} ...")
        s = impact.run_case(c.code, c.grain, c.alpha, c.scale, c.model, out,
                            extra={"experiment_key": _step_key(c), "case_key": c.key()},
                            yade_wrapper=STEP_WRAPPER if c.code == "yade" else None,
                            keep=(BREAK_FILE[c.code],))
        raw = os.path.join(out, BREAK_FILE[c.code])
        b = break_steps(c.code, raw)
        write_gz(os.path.join(out, "breaks.csv.gz"), b.to_csv(index=False))
        os.remove(raw)
        os.remove(os.path.join(out, "forces.csv"))   # the table needs the summary only
        progress(f"step-gap: {c.name}: {s['status']}, {s.get('n_bonds_broken')} broken, "
                 f"I_T/I0 {s.get('IT_over_I0', float('nan')):.4f} ({time.time() - t0:.0f} s)")
    return step_gap_table(cs)


def step_gap_table(cs=None) -> pd.DataFrame:
    """per run: broken connectors, psi, I_T/I0, when the connectors broke (t v0 / L from the
    run's start: quartiles and the share after t v0/L = 1, when the slug's tail has arrived),
    and for the t_e/40 runs whether they are the figures' run again"""
    rows = []
    for c in cs or step_cases():
        s = _step_kept(c)
        if s is None:
            continue
        m = c.model
        tbar, end = failure_times(c)
        fig = sweep.cached(c) if m.dt_over_te == BONDED_DT_OVER_TE else None
        q = (np.quantile(tbar, (0.25, 0.5, 0.75, 1.0)) if len(tbar) else [np.nan] * 4)
        rows.append({
            "code": c.code, "connector": fracture.connector(c), "dt_over_te": m.dt_over_te,
            "eps_f": dict(c.overrides)["eps_f"], "v0": m.v0, "status": s["status"],
            "n_bonds_broken": s["n_bonds_broken"], "psi": s["psi"],
            "IT_over_I0": s["IT_over_I0"], "tbar_end": end,
            "tbar_break_q25": q[0], "tbar_break_q50": q[1], "tbar_break_q75": q[2],
            "tbar_break_last": q[3],
            "broken_after_tbar1": int((tbar > 1.0).sum()),
            "same_as_figure_run": (np.nan if fig is None else
                                   bool(fig["IT_over_I0"] == s["IT_over_I0"]
                                        and fig["n_bonds_broken"] == s["n_bonds_broken"])),
            "cpu_s": s["cpu_s"]})
    df = pd.DataFrame(rows)
    out = os.path.join(OUT, STEP_GAP)
    os.makedirs(out, exist_ok=True)
    df = write_table(os.path.join(out, "step_gap.csv"), df, "%.6g")
    _plot_step_gap(cs or step_cases(), os.path.join(out, "step_gap.png"))
    return df


def _plot_step_gap(cs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4))
    colour = {"yade": "tab:blue", "lammps": "tab:orange"}
    name = {"yade": "YADE", "lammps": "LAMMPS plugin"}
    for c in cs:
        if not os.path.exists(os.path.join(_step_out(c), "breaks.csv.gz")):
            continue
        tb, end = failure_times(c)                  # the line runs on to the run's end
        den = round(1 / c.model.dt_over_te)
        ax.step(np.r_[0.0, tb, end], np.r_[np.arange(len(tb) + 1), len(tb)], where="post",
                color=colour[c.code], ls=LINE_OF_STEP.get(den, "-"),
                label=f"{name[c.code]}, t_e/{den}: {len(tb)}")
    ax.set_xlabel("t v0 / L (from the run's start)")
    ax.set_ylabel("connectors broken")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(f"rods Phi = 3, study scale (1,750 grains), vbar0 = {VBAR0}, eps_f = "
                 f"{100 * STEP_EPS_F:g}%", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiment", choices=("cumulative-axial", "step-gap"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--from-table", action="store_true", help="the figure from the committed "
                    "table alone: nothing run, no summary read")
    a = ap.parse_args(argv)
    if a.experiment == "step-gap":
        if a.from_table:
            os.makedirs(out_path("experiments", STEP_GAP), exist_ok=True)
            _plot_step_gap(step_cases(), out_path("experiments", STEP_GAP, "step_gap.png"))
            return 0
        print(run_step_gap(progress=lambda s: print(s, flush=True)).to_string(index=False))
        return 0
    if a.from_table:
        df = read_table(os.path.join(OUT, "cumulative_axial", "cumulative_axial.csv"))
        os.makedirs(out_path("experiments", "cumulative_axial"), exist_ok=True)
        _plot(df, out_path("experiments", "cumulative_axial", "cumulative_axial.png"))
        return 0
    print(run(a.jobs, progress=lambda s: print(s, flush=True)).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
