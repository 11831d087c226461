"""``make stability``: where the codes stop being trustworthy -> results/stability/.

    python -m harness stability [--jobs N] [--grains sphere rod3] [--variants LABEL ...]

Stiff and extreme variants of the paper's scene (45 deg target, mu_T = 1, smoke-scale slug)
run in YADE and LIGGGHTS; bonded rods with stiff elastic connectors (Kb_bar 10 to 1000) in
YADE, LAMMPS bpm/rotational, LIGGGHTS bond_gran and the LAMMPS beam/plastic plugin, and
with Fig. 9's plastic connectors in YADE and the plugin; at time steps from a tenth of the
critical step to twice it, the step set on purpose above the harness' safe bound (the
explicit override). Each run ends ok,
unstable (the run watch of harness/run/watch.py: NaN, kinetic energy gain, overlap above
0.4 d_p, momentum balance) or failed (a crash); a variant the model refuses before any code
runs is listed as refused. Writes

    runs.csv          every run: variant, code, dt / dt_crit, status, reason, momenta, watch
    largest_stable.csv  per code and variant, the largest dt / dt_crit that ran ok, and the
                      smallest that did not
    drift.csv         I_T/I0 and (I_T^z - I_T^y)/I0 against the variant's finest ok run
    stability.png     the map (status against dt / dt_crit, one column per code) and the drift

Runs are cached in results/runs/smoke/ like every sweep (a killed study resumes);
``--variants`` runs only the named variants and keeps the committed table's other rows
(``--codes``: only these codes' runs of them).
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Dict, List, Tuple

import numpy as np
import pandas as pd

from . import sweep
from ..io import RESULTS, atomic_write, out_path, read_table, save_figure, write_table
from ..model.params import ParameterError, make_model
from ..run.codes import CODES as ALL_CODES   # every code (sweep.CODES: the two rigid-grain ones)


SCALE = "smoke"
ALPHA = 45.0
# the variants: (label, mu_T, model overrides); Kn x 1000 is the stiffness of a much harder
# grain, v0 = 1000 m/s is past where a linear law can describe the contact (overlap ~ d_p)
VARIANTS: List[Tuple[str, float, Dict[str, float]]] = [
    ("paper", 1.0, {}),
    ("Kn x10", 1.0, {"Kn": 6.9e6}),
    ("Kn x100", 1.0, {"Kn": 6.9e7}),
    ("Kn x1000", 1.0, {"Kn": 6.9e8}),
    ("v0 300", 1.0, {"v0": 300.0}),
    ("v0 1000", 1.0, {"v0": 1000.0}),
    ("e 0.99", 1.0, {"e": 0.99}),
    # e = 0.01 is refused: a clipped linear dashpot cannot restitute below e = 0.135, and with
    # the target's same gamma_n the grain-target contact is overdamped below e ~ 0.25; e = 0.3
    # is the most damped case the default readings allow
    ("e 0.3", 1.0, {"e": 0.3}),
    ("e 0.01", 1.0, {"e": 0.01}),
    ("mu_T 2", 2.0, {}),
]
# dt / dt_crit (dt_crit: harness/model/params.py, the stiffest mode of the variant); the paper's
# t_e/10 is 0.18 of it for rods, 0.14 for spheres; the harness refuses above 0.5 unless told
DT_FACTORS = (0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0)
STIFF_FACTORS = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0)   # Kn x 1000: 0.1 costs 300k steps
# bonded rods Phi = 3 (dt_crit is then the grain's stiffest connector mode, harness/model/bonds.py):
# elastic connectors at v0 = 100 m/s, Kb_bar 10 to 1000, in YADE, LAMMPS bpm/rotational and
# LIGGGHTS bond_gran, and again through the beam/plastic plugin (the same springs, moments in
# total form); plastic connectors at Fig. 9's case (vbar0 = 0.226, eps_f = 10%) in the two
# codes that have them
BONDED_GRAIN = "rod3-bonded"
ELASTIC = (("bond_failure", "elastic"),)
PLUGIN_ELASTIC = (("bond_failure", "elastic"), ("lammps_bond", "plugin"))
PLASTIC = (("bond_failure", "plastic"),)
PLASTIC_VBAR0, PLASTIC_EPS_F = 0.226, 0.1


def _plastic_overrides() -> Dict[str, float]:
    from .fracture import v0_of
    return {"v0": v0_of("rod3", PLASTIC_VBAR0), "eps_f": PLASTIC_EPS_F}


# (label, mu_T, model overrides, options, codes)
BONDED_VARIANTS: List[Tuple[str, float, Dict[str, float], tuple, tuple]] = [
    *[(f"connectors Kb_bar {kb:g}", 1.0, {"Kb_bar": kb}, ELASTIC,
       ("yade", "lammps", "liggghts"))
      for kb in (10.0, 100.0, 1000.0)],
    *[(f"plugin elastic Kb_bar {kb:g}", 1.0, {"Kb_bar": kb}, PLUGIN_ELASTIC, ("lammps",))
      for kb in (10.0, 100.0, 1000.0)],
    ("plastic eps_f 10%, vbar0 0.226", 1.0, _plastic_overrides(), PLASTIC, ("yade", "lammps")),
]
LABELS = [v[0] for v in VARIANTS] + [v[0] for v in BONDED_VARIANTS]


class MeasuredCase(sweep.Case):
    """a case run to measure its stability: YADE's elastic connectors are refused in slugs
    elsewhere (params.measured_unstable, whose source this study is); here they run on
    purpose (allow_unstable). Same name, folder and key as the plain case."""

    @property
    def model(self):
        from dataclasses import replace
        return replace(super().model, allow_unstable=True)


def bonded_cases(labels=None) -> List[sweep.Case]:
    out = []
    for label, mu, ov, opts, codes in BONDED_VARIANTS:
        if labels and label not in labels:
            continue
        m = make_model(grain=BONDED_GRAIN, mu_T=mu, alpha=ALPHA, allow_unsafe_dt=True,
                       options=dict(opts), **ov)
        ratio = m.dt_critical / m.t_e
        # the plastic scene runs at 0.15 dt_crit in Figs. 9-12 (t_e/40): its map starts below
        for f in (DT_FACTORS if opts == PLASTIC else STIFF_FACTORS):
            o = tuple(sorted({**ov, "dt_over_te": float(f"{f * ratio:.6g}")}.items()))
            out += [MeasuredCase(code, BONDED_GRAIN, ALPHA, mu, SCALE, 1, (), o, opts)
                    for code in codes]
    return out


def cases(grains=("sphere",), bonded=True, labels=None) -> Tuple[List[sweep.Case], List[dict]]:
    """the runs, and the variants the model refuses (with the reason); labels: only these
    variants"""
    out, refused = [], []
    for grain in grains:
        for label, mu, ov in VARIANTS:
            if labels and label not in labels:
                continue
            try:
                m = make_model(grain=grain, mu_T=mu, alpha=ALPHA, allow_unsafe_dt=True, **ov)
            except ParameterError as exc:
                refused.append({"grain": grain, "variant": label, "reason": str(exc)})
                continue
            ratio = m.dt_critical / m.t_e
            for f in (STIFF_FACTORS if ov.get("Kn", 0) >= 6.9e8 else DT_FACTORS):
                o = tuple(sorted({**ov, "dt_over_te": float(f"{f * ratio:.6g}")}.items()))
                out += [sweep.Case(code, grain, ALPHA, mu, SCALE, 1, (), o)
                        for code in sweep.CODES]
    return out + (bonded_cases(labels) if bonded else []), refused


def _label(case: sweep.Case) -> str:
    ov = {k: v for k, v in case.overrides if k != "dt_over_te"}
    if case.model.bonded:
        return next((label for label, mu, o, opts, _ in BONDED_VARIANTS
                     if o == ov and mu == case.mu_T and tuple(opts) == tuple(case.options)), "?")
    for label, mu, o in VARIANTS:
        if o == ov and mu == case.mu_T:
            return label
    return "?"


def table(cs: List[sweep.Case], summaries: List[dict]) -> pd.DataFrame:
    """one row per run: the cases and their summaries (sweep.run's, in the same order)."""
    rows = []
    for c, s in zip(cs, summaries):
        m = c.model
        rows.append({"grain": c.grain, "variant": _label(c), "code": c.code,
                     "dt_over_dtcrit": m.dt / m.dt_critical, "dt": m.dt, "status": s["status"],
                     "reason": s.get("reason", ""), "IT_over_I0": s.get("IT_over_I0", np.nan),
                     "IT_z_minus_y_over_I0": s.get("IT_z_over_I0", np.nan)
                     - s.get("IT_y_over_I0", np.nan),
                     "ke_max_over_ke0": s.get("ke_max_over_ke0", np.nan),
                     "max_target_overlap_over_dp": s.get("max_target_overlap_over_dp", np.nan),
                     "momentum_balance_error": s.get("momentum_balance_error", np.nan),
                     "steps": s.get("steps", np.nan), "wall_s": s.get("wall_s", np.nan)})
    return pd.DataFrame(rows)


def summarise(df: pd.DataFrame):
    """largest stable step per code and variant; momentum drift against the finest ok run."""
    lim, drift = [], []
    for (g, v, code), d in df.groupby(["grain", "variant", "code"]):
        d = d.sort_values("dt_over_dtcrit")
        ok = d[d.status == "ok"]
        bad = d[d.status != "ok"]
        lim.append({"grain": g, "variant": v, "code": code,
                    "largest_ok_dt_over_dtcrit": ok.dt_over_dtcrit.max() if len(ok) else np.nan,
                    "smallest_not_ok_dt_over_dtcrit": bad.dt_over_dtcrit.min() if len(bad)
                    else np.nan,
                    "first_failure": bad.iloc[0].reason if len(bad) else ""})
        if len(ok):
            ref = ok.iloc[0]
            for r in ok.itertuples():
                drift.append({"grain": g, "variant": v, "code": code,
                              "dt_over_dtcrit": r.dt_over_dtcrit,
                              "reference_dt_over_dtcrit": ref.dt_over_dtcrit,
                              "IT_rel_change": r.IT_over_I0 / ref.IT_over_I0 - 1,
                              "IT_z_minus_y_change": r.IT_z_minus_y_over_I0
                              - ref.IT_z_minus_y_over_I0})
    return pd.DataFrame(lim), pd.DataFrame(drift)


def plot(df: pd.DataFrame, drift: pd.DataFrame, refused: List[dict], path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colors = {"ok": "tab:green", "unstable": "tab:red", "failed": "black"}
    labels = LABELS
    codes = [c for c in ALL_CODES if c in set(df.code)]
    fig, axs = plt.subplots(1, len(codes) + 1, figsize=(5 * len(codes) + 6, 4.8),
                            gridspec_kw={"width_ratios": [1] * len(codes) + [1.2]})
    for ax, code in zip(axs[:-1], codes):
        d = df[df.code == code]
        for r in d.itertuples():
            y = labels.index(r.variant)
            ax.scatter(r.dt_over_dtcrit, y, s=90, color=colors.get(r.status, "grey"),
                       marker="s" if r.status == "ok" else "x" if r.status == "unstable" else "o")
        for x in refused if code in sweep.CODES else ():
            ax.text(0.1, labels.index(x["variant"]), "refused by the model", fontsize=7,
                    va="center")
        ax.axvline(1.0, color="k", lw=0.8, ls=":")
        ax.axvline(0.5, color="grey", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_yticks(range(len(labels)))
        ax.set_yticklabels(labels, fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel("dt / dt_crit  (dashed: the harness' bound; dotted: dt_crit)")
        ax.set_title(f"{code}: green ok, red x unstable, black failed", fontsize=9)
    ax = axs[-1]
    for (v, code), d in drift.groupby(["variant", "code"]):
        ax.plot(d.dt_over_dtcrit, 100 * d.IT_rel_change, marker="o" if code == "yade" else "s",
                ls="-" if code == "yade" else "--", label=f"{code} {v}", ms=4)
    ax.set_xscale("log")
    ax.set_xlabel("dt / dt_crit")
    ax.set_ylabel("I_T/I0 change from the finest ok step (%)")
    ax.legend(fontsize=5.5, ncol=2)
    fig.suptitle("Stability: 45 deg target, mu_T = 1 (mu_T = 2 where marked), smoke-scale "
                 "slug of spheres (connectors: Phi = 3 rods; LAMMPS rows bpm/rotational unless "
                 "'plugin'; plastic at vbar0 = 0.226); "
                 "status by the run watch of harness/run/watch.py", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="stability map of both codes")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--grains", nargs="+", default=["sphere"])
    ap.add_argument("--no-bonded", action="store_true", help="leave out the connector variants")
    ap.add_argument("--from-table", action="store_true", help="the map from the committed "
                    "runs.csv and refused.csv alone: nothing run, no summary read")
    ap.add_argument("--variants", nargs="+", choices=LABELS, metavar="LABEL",
                    help="run only these variants; the committed table's other rows stay")
    ap.add_argument("--codes", nargs="+", choices=ALL_CODES,
                    help="with --variants: run only these codes' cases of them; the committed "
                    "rows of the other codes stay")
    args = ap.parse_args(argv)
    out = out_path("stability")
    os.makedirs(out, exist_ok=True)
    if args.from_table:
        df = read_table(os.path.join(RESULTS, "stability", "runs.csv"))
        refused = pd.read_csv(os.path.join(RESULTS, "stability", "refused.csv")).to_dict("records")
    else:
        if args.codes and not args.variants:
            ap.error("--codes needs --variants (the committed rows it keeps are per variant)")
        cs, refused = cases(tuple(args.grains), bonded=not args.no_bonded, labels=args.variants)
        cs = [c for c in cs if not args.codes or c.code in args.codes]
        for r in refused:
            print(f"stability: {r['grain']} {r['variant']}: refused by the model: {r['reason']}")
        res = sweep.run(cs, jobs=args.jobs, progress=lambda s: print(s, flush=True))
        df = table(cs, res)
        if args.variants:      # beside the committed rows of the other variants
            kept = read_table(os.path.join(RESULTS, "stability", "runs.csv"))
            kept = kept[~(kept.variant.isin(args.variants)
                          & kept.code.isin(args.codes or ALL_CODES))]
            df = pd.concat([kept, df], ignore_index=True)
            order = {v: i for i, v in enumerate(LABELS)}
            df = df.sort_values(["grain", "variant", "code", "dt_over_dtcrit"],
                                key=lambda c: c.map(order) if c.name == "variant" else c,
                                kind="stable", ignore_index=True)
            old = pd.read_csv(os.path.join(RESULTS, "stability", "refused.csv"))
            refused = old.to_dict("records")
        df = write_table(os.path.join(out, "runs.csv"), df, "%.6g")
        atomic_write(os.path.join(out, "refused.csv"), pd.DataFrame(refused).to_csv(index=False))
    lim, drift = summarise(df)
    atomic_write(os.path.join(out, "largest_stable.csv"), lim.to_csv(index=False,
                                                                     float_format="%.4g"))
    atomic_write(os.path.join(out, "drift.csv"), drift.to_csv(index=False, float_format="%.6g"))
    plot(df, drift, refused, os.path.join(out, "stability.png"))
    print(f"stability: {len(df)} runs -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
