"""``make verify``: run the suite in every code and write results/verification/.

Outputs (all written only after every code has run, each file atomically):
  CODE.json        the ``harness verify --json`` document of each code
  tests.csv        every check of every code (pandas-readable)
  cross_code.csv   every pairwise comparison
  convergence.png  relative error against dt/t_e, per family and code
  README.md        the report (templates/verification_report.md.j2)
"""
from __future__ import annotations

import datetime
import os

import jinja2
import numpy as np
import pandas as pd

from ..model import contact_law as cl, mapping, params
from ..studies import verification
from ..io import REPO, atomic_write, save_figure, write_json

TEMPLATES = os.path.join(REPO, "templates")


def _fmt(v) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, (int, np.integer)):
        return str(v)
    return f"{v:.6g}"


def markdown_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(_fmt(r[c]) for c in cols) + " |")
    return "\n".join(lines)


def run_all(code_list, base: params.Model, progress=print):
    for code in code_list:  # refuse before anything runs
        verification.prepare(code, base)
    docs = []
    for code in code_list:
        progress(f"verify: running {code} ...")
        docs.append(verification.run_suite(code, base, progress=None))
        d = docs[-1]
        progress(f"verify: {code} done in {d['wall_s']:.1f} s, "
                 f"{sum(not t['passed'] for t in d['tests'])} of {len(d['tests'])} outside tolerance")
    return docs


def write(docs, outdir: str, base: params.Model) -> str:
    rows = [{"code": d["code"], "code_version": d["code_version"], **t} for d in docs
            for t in d["tests"]]
    tests = pd.DataFrame(rows)
    xc = pd.DataFrame(verification.cross_code(docs))
    codes_ = [d["code"] for d in docs]

    # time-step error table
    g = tests.groupby(["family", "quantity", "dt_over_te", "code"]).rel_error.max().unstack("code")
    g = g[codes_].reset_index()
    g["dt_over_te"] = g["dt_over_te"].map(lambda x: f"1/{round(1 / x)}")
    dt_table = markdown_table(g)

    ph = tests[(tests.family == "phase") & (tests.quantity == "restitution")]
    ph_first = ph[ph.code == codes_[0]].copy()
    ph_first["onset_phase"] = ph_first["name"].str.extract(r"_p([0-9.]+)_")[0].astype(float)
    phase_table = markdown_table(ph_first[["onset_phase", "measured", "analytic", "rel_error"]].rename(
        columns={"measured": f"e ({codes_[0]}; all codes identical)"}))

    v0 = tests[(tests.family == "oblique_v0") & (tests.dt_over_te == tests.dt_over_te.min())]
    lever = v0.pivot_table(index=["name", "quantity"], columns="code", values="measured")
    lever_ana = v0.pivot_table(index=["name", "quantity"], columns="code", values="analytic")
    lever = lever[codes_].join(lever_ana[codes_], rsuffix=" (analytic, own lever arm)")
    lever = lever.reset_index()
    lever["spread"] = (lever[codes_].max(axis=1) - lever[codes_].min(axis=1)) / \
        lever[codes_].abs().mean(axis=1)
    lever_table = markdown_table(lever)

    fam_tables = {}
    for fam, sub in tests.groupby("family", sort=False):
        wide = sub.pivot_table(index=["name", "quantity", "dt_over_te"], columns="code",
                               values="measured", sort=False)
        meta = sub.groupby(["name", "quantity", "dt_over_te"], sort=False).agg(
            analytic=("analytic", "first"), rel_error=("rel_error", "max"),
            tol=("tolerance", "first"), passed=("passed", "all"))
        t = meta.join(wide).reset_index()
        t["dt_over_te"] = t["dt_over_te"].map(lambda x: f"1/{round(1 / x)}")
        t = t[["name", "quantity", "dt_over_te", "analytic", *codes_, "rel_error", "tol",
               "passed"]].rename(columns={"rel_error": "rel. error", "tol": "tol."})
        t["passed"] = t["passed"].map({True: "yes", False: "**NO**"})
        fam_tables[fam] = markdown_table(t)

    m = base
    z23 = cl.zeta_from_e_unclipped(m.e)
    dt10 = tests[tests.dt_over_te == max(tests.dt_over_te)]
    ident = xc[xc.family.isin(["normal", "grain", "phase"])] if len(xc) else xc
    obl = xc[xc.family == "oblique"] if len(xc) else xc
    ctx = {
        "codes": codes_, "date": datetime.date.today().isoformat(),
        "docs": [{**d, "n_failed": sum(not t["passed"] for t in d["tests"])} for d in docs],
        "xc": xc.to_dict("records") if len(xc) else [],
        "xc_failed": int((~xc.passed).sum()) if len(xc) else 0,
        "options": dict(m.options), "option_text": params.OPTIONS,
        "derived": m.derived(), "fmt": _fmt, "e": m.e,
        "e_clipped_eq23": cl.restitution(z23, True),
        "mapped": {c: mapping.for_code(c, m) for c in codes_},
        "dt_table": dt_table,
        "worst_dt10_e": dt10[dt10.quantity == "restitution"].rel_error.max(),
        "worst_dt10_tc": dt10[dt10.quantity == "contact_time"].rel_error.max(),
        "phase_table": phase_table, "phase_min": ph_first.measured.min(),
        "phase_max": ph_first.measured.max(), "phase_mean": ph_first.measured.mean(),
        "xc_identical_max": float(ident.rel_error.max()) if len(ident) else 0.0,
        "xc_oblique_max": float(obl.rel_error.max()) if len(obl) else 0.0,
        "v0_overlap": float(v0["max_overlap_over_radius"].max()),
        "lever_table": lever_table, "family_tables": fam_tables,
    }
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), trim_blocks=False,
                             undefined=jinja2.StrictUndefined)
    text = env.get_template("verification_report.md.j2").render(**ctx)

    os.makedirs(outdir, exist_ok=True)
    for d in docs:
        write_json(os.path.join(outdir, f"{d['code']}.json"), d)
    atomic_write(os.path.join(outdir, "tests.csv"), tests.to_csv(index=False))
    atomic_write(os.path.join(outdir, "cross_code.csv"), xc.to_csv(index=False))
    _plot(tests, os.path.join(outdir, "convergence.png"))
    atomic_write(os.path.join(outdir, "README.md"), text)
    return text


def _plot(tests: pd.DataFrame, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fams = [f for f in ("normal", "grain", "oblique", "oblique_v0") if f in set(tests.family)]
    fig, axes = plt.subplots(1, len(fams), figsize=(4 * len(fams), 3.6), sharey=True)
    axes = np.atleast_1d(axes)
    marks = {"yade": "o", "liggghts": "s", "lammps": "^"}
    for ax, fam in zip(axes, fams):
        sub = tests[tests.family == fam]
        for (code, q), s in sub.groupby(["code", "quantity"]):
            worst = s.groupby("dt_over_te").rel_error.max()
            ax.loglog(worst.index, worst.values, marker=marks.get(code, "x"), lw=1,
                      label=f"{code}: {q}", alpha=0.8)
        dts = np.array(sorted(set(sub.dt_over_te)))
        ax.loglog(dts, dts, "k--", lw=0.8, label="dt/t_e (first order)")
        ax.axvline(0.1, color="grey", lw=0.6)
        ax.text(0.1, ax.get_ylim()[0] * 1.5, " paper: t_e/10", fontsize=7, color="grey")
        ax.set_title(fam)
        ax.set_xlabel("dt / t_e")
        ax.legend(fontsize=5.5)
    axes[0].set_ylabel("largest relative error vs analytic")
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)
