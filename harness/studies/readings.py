"""The readings study (issue 16, item 3): Figs. 9 and 11's vbar0 = 0.226 curves (plastic
connectors, every eps_f of the figures) under each reading of the paper that it leaves open,
in the LAMMPS plugin -> results/readings/readings.csv, readings.png.

    python -m harness readings [--scale smoke] [--jobs N] [--cached-only]

Readings (named options, recorded in every summary):
    vbar0_unit = yield    v0 / sqrt(Y_b/rho_p) (section 4.1; the figures')
               | contact  v0 / sqrt(K_n/(d_p rho_p)) (the Appendix's unit: 177 m/s for rods)
    bond_yield = hinge    each mode yields as a whole at N_y, M_p, T_p (the figures')
               | fibre    the section's fibres yield: bending first at 0.59 M_p, and in
                          compression, so the contact acts beside the connector
                          (bond_contact = sum, the paper's section 2.1)
The hinge runs with the contact replaced (the figures'), and beside it (sum): in section 4.1's
unit the control that tells the contact's own effect from the yield's, at the Appendix's speeds
the only way its budget closes (connectors that survive large plastic deformations let the
spheres interpenetrate with the contact replaced). The runs are
the sweep's cases (cached under their keys, resumable); yield-hinge-replace is the figures'
own plugin rows."""
from __future__ import annotations

import argparse
import os
import sys
from typing import List

import numpy as np
import pandas as pd

from . import fracture, sweep
from ..model.specs import READING_DEFAULTS, with_reading_columns
from ..io import RESULTS, atomic_write, out_path, read_table, save_figure

TABLE = os.path.join(RESULTS, "readings", "readings.csv")   # what the report reads
# the figures' own (yield, hinge, replace) and its control with the contact beside the hinge;
# the contact beside the connector for fibres (compressive yield) and at the Appendix's speeds
# (connectors that survive large plastic deformations let the spheres interpenetrate with the
# contact replaced: measured_limits, refused there)
READINGS = (("yield", "hinge", "replace"), ("yield", "hinge", "sum"),
            ("yield", "fibre", "sum"), ("contact", "hinge", "sum"), ("contact", "fibre", "sum"))
SHAPES = ("rod3", "cube8")
VBAR0 = 0.226


def _case(shape, scale, unit, yield_, contact, eps_f) -> sweep.Case:
    """a figure's plastic case under one reading (the default readings left out of its options,
    so that yield-hinge-replace is the figure's own case)"""
    opts = fracture.parse_reading([f"vbar0_unit={unit}", f"bond_yield={yield_}",
                                   f"bond_contact={contact}"])
    v0 = fracture.v0_of(shape, VBAR0, {"bond_failure": "plastic", **dict(opts)})
    return fracture.bonded_case("lammps", shape, scale, v0, "plastic", options=opts,
                                eps_f=eps_f)


def cases(scale: str) -> List[sweep.Case]:
    return [_case(sh, scale, u, y, c, e) for sh in SHAPES for u, y, c in READINGS
            for e in fracture.EPS_F]


def table(cs, summaries) -> pd.DataFrame:
    rows = []
    for c, s in zip(cs, summaries):
        o = dict(c.options)
        b = s.get("energy_budget") or {}
        rows.append({"grain": c.grain, **{n: o.get(n, d) for n, d in READING_DEFAULTS.items()},
                     "v0": c.model.v0,
                     "eps_f": dict(c.overrides)["eps_f"], "status": s.get("status"),
                     "psi": s.get("psi", np.nan), "IT_over_I0": s.get("IT_over_I0", np.nan),
                     "plastic_work_over_ke0": b.get("plastic_work_over_ke0", np.nan),
                     "energy_residual_over_ke0": b.get("residual_over_ke0", np.nan),
                     "same_run_as": os.path.basename(s.get("same_run_as", "")),
                     "cpu_s": s.get("cpu_s", np.nan), "scale": c.scale})
    return pd.DataFrame(rows)


def plot(df: pd.DataFrame, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from ..model import paper
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    style = {("yield", "hinge", "replace"): ("o-", "tab:blue"),
             ("yield", "hinge", "sum"): ("o:", "tab:cyan"),
             ("yield", "fibre", "sum"): ("s--", "tab:blue"),
             ("contact", "hinge", "sum"): ("o-", "tab:red"),
             ("contact", "fibre", "sum"): ("s--", "tab:red")}
    df = with_reading_columns(df)
    for ax, shape in zip(axes, SHAPES):
        d = df[(df.grain == shape + "-bonded") & (df.status == "ok")]
        for (u, y, c), (mk, col) in style.items():
            r = d[(d.vbar0_unit == u) & (d.bond_yield == y) & (d.bond_contact == c)]
            r = r.sort_values("eps_f")
            if len(r):
                ax.plot(100 * r.eps_f, 100 * r.psi, mk, color=col,
                        label=f"vbar0 unit {u} ({r.v0.iloc[0]:.0f} m/s), yield {y}, "
                              f"contact {c}")
        for sh, q, vb, e, v, what in paper.FRACTURE_MARKS:
            if sh == shape and q == "psi" and vb in (None, VBAR0):
                ax.plot(100 * e, 100 * v, "*", color="k", ms=14, label=what)
        ax.set_xscale("log")
        ax.set_xlabel("eps_f (%)")
        ax.set_ylabel("psi (%)")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3, which="both")
        ax.set_title(f"{'rods Phi = 3' if shape == 'rod3' else 'cubes n = 8'}, vbar0 = {VBAR0}, "
                     f"{df.scale.iloc[0] if len(df) else ''} scale\nLAMMPS beam/plastic plugin, "
                     "45 deg, mu_T = 1", fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scale", default="smoke", choices=("smoke", "study", "paper"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--cached-only", action="store_true",
                    help="the table and figure from the finished cases only")
    ap.add_argument("--from-table", action="store_true",
                    help="the figure from the committed table alone: nothing run or read")
    a = ap.parse_args(argv)
    out = out_path("readings")
    if a.from_table:
        df = read_table(TABLE)
        os.makedirs(out, exist_ok=True)
        plot(df, os.path.join(out, "readings.png"))
        return 0
    cs = cases(a.scale)
    for c in cs:    # every case validates before anything runs
        c.model, c.spec
    if a.cached_only:
        ss = [sweep.cached(c, failed=True) or {"status": "not run"} for c in cs]
    else:
        ss = fracture.run_cases(cs, a.jobs, progress=lambda s: print(s, flush=True))
    df = table(cs, ss)
    os.makedirs(out, exist_ok=True)
    atomic_write(os.path.join(out, "readings.csv"), df.to_csv(index=False))
    plot(df, os.path.join(out, "readings.png"))
    print(f"readings: {int((df.status == 'ok').sum())}/{len(df)} ok -> {out}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
