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
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd

from ..run import codes
from . import fracture, sweep
from ..run import impact
from ..io import RESULTS, out_path, read_table, save_figure, write_table

OUT = os.path.join(RESULTS, "experiments")
WRAPPER = "cumulative_axial.py"
EPS_F = (0.001, 0.01, 0.1, 0.3, 1.0, 2.0)
VBAR0 = 0.226


def cases():
    v0 = fracture.v0_of("rod3", VBAR0)
    return [fracture.bonded_case("yade", "rod3", "smoke", v0, "plastic", eps_f=e) for e in EPS_F]


def _key(case) -> str:
    with open(os.path.join(codes.YADE_SCRIPTS, WRAPPER)) as f:
        text = f.read()
    return hashlib.sha1((case.key() + text).encode()).hexdigest()[:16]


def _out(case) -> str:
    return os.path.join(OUT, "cumulative_axial", case.name)


def _kept(case):
    path = os.path.join(_out(case), "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            s = json.load(f)
        if s.get("experiment_key") == _key(case):
            return s
    return None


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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiment", choices=("cumulative-axial",))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--from-table", action="store_true", help="the figure from the committed "
                    "table alone: nothing run, no summary read")
    a = ap.parse_args(argv)
    if a.from_table:
        df = read_table(os.path.join(OUT, "cumulative_axial", "cumulative_axial.csv"))
        os.makedirs(out_path("experiments", "cumulative_axial"), exist_ok=True)
        _plot(df, out_path("experiments", "cumulative_axial", "cumulative_axial.png"))
        return 0
    print(run(a.jobs, progress=lambda s: print(s, flush=True)).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
