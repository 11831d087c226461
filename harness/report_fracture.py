"""The fracture report: Figs. 9, 11, 12 and A1 in both codes, every cross-code difference with
its yardstick and cause, and each of the paper's statements of section 4.2 and the appendix
checked against our numbers -> results/fracture_report.md (and fracture_report.csv).

    python -m harness fracture-report          (make fracture-report; reads results/fig*/)

It runs nothing: the tables of `make fig9 fig11 figA1` are its input, so it can be regenerated
while a sweep is in progress (missing cases are listed as missing).
"""
from __future__ import annotations

import argparse
import datetime
import math
import os
import sys

import numpy as np
import pandas as pd

from . import paper
from .fracture import A1_V_OVER_KN, EPS_F, VBAR0, who
from .io import RESULTS, atomic_write, out_path
from .params import BONDED_DT_OVER_TE, make_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RES = RESULTS
TEMPLATES = os.path.join(REPO, "templates")
SHAPES = {"rod3": ("fig9", "rods Phi = 3"), "cube8": ("fig11", "cubes n = 8")}
Q = {"IT_over_I0": "I_T/I0", "IT_z_minus_y_over_I0": "(I_T^z - I_T^y)/I0", "psi": "psi"}
# the seed spread of the same scene (results/error_vs_runtime, smoke scale): the yardstick of
# a cross-code difference (two codes are two realisations of a chaotic impact)
EVR_SCENE = {"rod3": "inclined rods Phi = 3", "cube8": "inclined cubes",
             "bonded": "inclined bonded rods Phi = 3, brittle"}
NOISE_K = 2.0            # "within noise": |difference| <= 2 sqrt(s_a^2 + s_b^2)

WHY = {
    "brittle": "the same springs (measured to 1e-9 in both, make bond-checks) and the same "
               "linear-sum failure rule at the same yield levels; left: leap-frog (YADE) "
               "against velocity Verlet (LAMMPS), the plate as two facets against a block "
               "region, and the chaos of the slug. The bonded scene's seed spread was "
               "measured at vbar0 = 0.226, where psi is 99-100%: a fully broken slug scatters "
               "less than a partly broken one, so at the lower vbar0 it understates the noise, "
               "and YADE's own step error on that scene (0.002-0.006 I0 between t_e/20 and "
               "t_e/160, results/error_vs_runtime) is larger than it: the brittle differences "
               "flagged outside noise (0.002-0.004 I0 in I_T/I0, 1.1 points of psi at 0.170, "
               "0.012 in (I_T^z - I_T^y)/I0 at 0.113) are within that step error",
    "elastic": "YADE's CohFrictPhys moments gain energy at finite rotations "
               "(yade_scripts/bond_rod_vibration.py, tests/test_bonded.py): YADE's elastic "
               "runs that pass the watch still carry some of that drift; LAMMPS' is the "
               "elastic limit of the figures",
    "rigid": "YADE clumps against LIGGGHTS fix rigid on the same packing: the rigid-grain "
             "report (results/report.md) finds them within noise at the study scale; here a "
             "single smoke packing, so one realisation of the chaos each",
}


# where the two LAMMPS implementations of the elastic connector differ, and why (measured on
# the rows of two_lammps(); docs/bond-mapping.md)
WHY_TWO_LAMMPS = "(to be measured)"


def load(fig: str) -> pd.DataFrame:
    """a figure's table without the plugin's elastic rows (the code comparisons are of each
    code's default connector: bpm/rotational for LAMMPS' elastic limit); those: plugin_rows"""
    d = _read(fig)
    return d[who(d) != "lammps plugin"] if len(d) else d


def _read(fig: str) -> pd.DataFrame:
    path = os.path.join(RES, fig, f"{fig}.csv")
    return pd.read_csv(path) if os.path.exists(path) else pd.DataFrame()


def two_lammps(figs=("fig9", "fig11", "figA1")) -> pd.DataFrame:
    """the same elastic springs in LAMMPS' two implementations, case by case: bpm/rotational
    (moments from the orientations, bpm's own shear and damping-free bond) against the
    beam/plastic plugin in its elastic mode"""
    rows = []
    for fig in figs:
        d = _read(fig)
        if not len(d):
            continue
        d = d.assign(who=who(d))
        el = d[(d.failure == "elastic") & d.who.isin(("lammps", "lammps plugin"))]
        keys = ["grain", "vbar0", "Kb_bar", "dp_over_db"]
        for k, g in el.groupby(keys, dropna=False):
            a, b = g[g.who == "lammps"], g[g.who == "lammps plugin"]
            if not (len(a) and len(b)):
                continue
            a, b = a.iloc[0], b.iloc[0]
            row = {"figure": fig, **dict(zip(keys, k)), "bpm": a.status, "plugin": b.status}
            for q in ("IT_over_I0", "IT_z_minus_y_over_I0"):
                both = a.status == "ok" and b.status == "ok"
                row[f"{Q[q]} bpm"] = a[q] if a.status == "ok" else float("nan")
                row[f"{Q[q]} plugin"] = b[q] if b.status == "ok" else float("nan")
                row[f"{Q[q]} plugin - bpm"] = b[q] - a[q] if both else float("nan")
            rows.append(row)
    return pd.DataFrame(rows)


def seed_spread() -> dict:
    """(scene key, code, quantity) -> sample std over packing seeds 1-3, smoke scale"""
    path = os.path.join(RES, "error_vs_runtime", "errors.csv")
    out = {}
    if not os.path.exists(path):
        return out
    e = pd.read_csv(path)
    e = e[e.scale == "smoke"]
    for key, scene in EVR_SCENE.items():
        for code, d in e[e.scene == scene].groupby("code"):
            for q in Q:
                col = f"{q}_seed_spread"
                if col in d and d[col].notna().any():
                    out[(key, code, q)] = float(d[col].dropna().iloc[0])
    return out


def _md(df: pd.DataFrame) -> str:
    if not len(df):
        return "(none yet)"
    cols = list(df.columns)
    fmt = [[(f"{v:.4f}" if isinstance(v, float) and math.isfinite(v) else
             "-" if isinstance(v, float) else str(v)) for v in r] for r in df.itertuples(False)]
    return "\n".join(["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
                     + ["| " + " | ".join(r) + " |" for r in fmt])


def _at(df, vb, shape):
    from .fracture import v0_of
    return df[np.isclose(df.v0, v0_of(shape, vb))] if len(df) else df


def limits_table(df, shape) -> pd.DataFrame:
    rows = []
    for vb in VBAR0:
        at = _at(df, vb, shape)
        for failure, codes in (("rigid", ("yade", "liggghts")),
                               ("brittle", ("yade", "lammps", "liggghts")),
                               ("elastic", ("yade", "lammps", "liggghts"))):
            for code in codes:
                r = at[(at.failure == failure) & (at.code == code)]
                if not len(r):
                    rows.append({"vbar0": vb, "grains": failure, "code": code,
                                 "status": "missing"})
                    continue
                r = r.iloc[0]
                ok = r.status == "ok"
                rows.append({"vbar0": vb, "grains": failure, "code": code, "status": r.status,
                             **{Q[q]: (r[q] if ok else float("nan")) for q in Q}})
    return pd.DataFrame(rows)


def plastic_wide(df, shape, code="yade") -> pd.DataFrame:
    """eps_f x vbar0 -> I_T/I0, (I_T^z - I_T^y)/I0, psi of one code's plastic connectors"""
    pl = df[(df.failure == "plastic") & (df.code == code)] if len(df) else df
    rows = []
    for vb in VBAR0:
        at = _at(pl, vb, shape)
        for e in EPS_F:
            r = at[np.isclose(at.eps_f, e)]
            st = r.iloc[0].status if len(r) else "missing"
            rows.append({"vbar0": vb, "eps_f": f"{100 * e:g}%", "status": st,
                         **{Q[q]: (r.iloc[0][q] if st == "ok" else float("nan")) for q in Q}})
    return pd.DataFrame(rows)


def cross_code(df, shape, spread) -> pd.DataFrame:
    rows = []
    if not len(df):
        return pd.DataFrame()
    # LIGGGHTS' brittle rule is bond_gran's (first-fibre stresses), not the others' sum of
    # ratios, and its shear spring G A/L: its limits differ by the rule, not only by noise
    pairs = (("brittle", "yade", "lammps"), ("elastic", "yade", "lammps"),
             ("brittle", "lammps", "liggghts"), ("elastic", "lammps", "liggghts"),
             ("rigid", "yade", "liggghts"))
    # the plastic connector: YADE against the LAMMPS plugin at each eps_f
    pairs += tuple(("plastic", "yade", "lammps", e) for e in EPS_F)
    for vb in VBAR0:
        at = _at(df, vb, shape)
        for failure, a, b, *eps in pairs:
            sel = (at.failure == failure) & (at.status == "ok")
            if eps:
                sel &= np.isclose(at.eps_f, eps[0])
            ra, rb = at[sel & (at.code == a)], at[sel & (at.code == b)]
            if not (len(ra) and len(rb)):
                continue
            key = shape if failure == "rigid" else ("bonded" if shape == "rod3" else shape)
            for q in (Q if failure != "rigid" else list(Q)[:2]):
                va, vb_ = float(ra.iloc[0][q]), float(rb.iloc[0][q])
                # the rigid scenes ran in YADE and LIGGGHTS, the bonded one in YADE and LAMMPS;
                # cubes' connectors take the rigid cubes' spread as a proxy
                sa = spread.get((key, a, q))
                sb = spread.get((key, b if key == "bonded" or failure == "rigid" else
                                 "liggghts", q))
                if sb is None and key == "bonded" and b == "liggghts":
                    sb = spread.get((key, "lammps", q))   # LAMMPS' bonded spread as proxy
                noise = (NOISE_K * math.hypot(sa, sb) if sa is not None and sb is not None
                         else float("nan"))
                src = ("bonded rods, t_e/40" if key == "bonded" else
                       f"rigid {shape}, t_e/10" if key == shape and failure == "rigid" else
                       f"rigid {shape} (proxy), t_e/10")
                verdict = ("-" if not math.isfinite(noise) else
                           "within noise" if abs(vb_ - va) <= noise else "outside noise")
                rows.append({"vbar0": vb, "grains": failure + (f" {100 * eps[0]:g}%" if eps
                                                              else ""), "codes": f"{b} - {a}",
                             "quantity": Q[q], "first": va, "second": vb_,
                             "difference": vb_ - va, "noise": noise,
                             "noise from": src, "verdict": verdict})
    return pd.DataFrame(rows)


def _val(df, shape, vb, failure, code="yade", eps_f=None, q="IT_over_I0"):
    at = _at(df, vb, shape)
    if not len(at):
        return float("nan")
    r = at[(at.failure == failure) & (at.code == code) & (at.status == "ok")]
    if eps_f is not None:
        r = r[np.isclose(r.eps_f, eps_f)]
    return float(r.iloc[0][q]) if len(r) else float("nan")


def _rigid(df, shape, vb, q="IT_over_I0"):
    v = [_val(df, shape, vb, "rigid", c, q=q) for c in ("yade", "liggghts")]
    v = [x for x in v if math.isfinite(x)]
    return float(np.mean(v)) if v else float("nan")


def paper_checks(d9, d11, dA1, spread=None) -> pd.DataFrame:
    """each statement of section 4.2 / the appendix: ours, with the criterion of 'agrees';
    a trend smaller than the seed-spread noise everywhere gets no verdict"""
    spread = spread or {}
    rows = []

    def add(statement, ours, agrees, criterion):
        rows.append({"paper": statement, "here (smoke scale)": ours,
                     "criterion": criterion,
                     "verdict": "not resolved" if agrees is None else
                     ("agrees" if agrees else "differs")})

    lo, hi = min(EPS_F), max(EPS_F)
    # rods, I_T
    if len(d9):
        deficits = []
        for vb in VBAR0:
            low = [_val(d9, "rod3", vb, "plastic", eps_f=e) for e in EPS_F if e <= 0.1]
            low = np.nanmean(low) if np.isfinite(low).any() else float("nan")
            deficits.append(100 * (low / _rigid(d9, "rod3", vb) - 1))
        add("rods: I_T/I0 about 10% below the rigid value for eps_f < 10%",
            ", ".join(f"{d:+.1f}% at {vb}" for d, vb in zip(deficits, VBAR0)),
            bool(np.all([-15 <= d <= -5 for d in deficits])) if np.isfinite(deficits).all()
            else None, "-15% to -5% at every vbar0")
        brit = [100 * (_val(d9, "rod3", vb, "brittle", c) / _rigid(d9, "rod3", vb) - 1)
                for vb in VBAR0 for c in ("yade", "lammps")]
        add("(the same, at the brittle limit eps_f -> 0)",
            ", ".join(f"{d:+.1f}%" for d in brit) + " (YADE, LAMMPS per vbar0)",
            bool(np.all([-15 <= d <= -5 for d in brit])) if np.isfinite(brit).all() else None,
            "-15% to -5%")
        rise = [100 * (_val(d9, "rod3", vb, "plastic", eps_f=hi)
                       / _val(d9, "rod3", vb, "plastic", eps_f=lo) - 1) for vb in VBAR0]
        add("rods: I_T/I0 rises to the rigid value at large eps_f for the lower two vbar0, by "
            "only ~1.5% at 0.226",
            ", ".join(f"{d:+.1f}% at {vb}" for d, vb in zip(rise, VBAR0))
            + f" (eps_f {100 * lo:g}% -> {100 * hi:g}%)",
            bool(abs(rise[-1] - 1.5) <= 1.0) if np.isfinite(rise[-1]) else None,
            "the 0.226 rise within 1 point of 1.5%")
        p0 = [_val(d9, "rod3", vb, "plastic", eps_f=lo, q="psi") for vb in VBAR0]
        pb = [_val(d9, "rod3", vb, "brittle", c, q="psi") for vb in VBAR0
              for c in ("yade", "lammps")]
        add("rods: psi near 100% at low eps_f",
            ", ".join(f"{100 * p:.0f}% at {vb}" for p, vb in zip(p0, VBAR0))
            + f" (eps_f = {100 * lo:g}%); brittle limit "
            + ", ".join(f"{100 * p:.0f}%" for p in pb) + " (YADE, LAMMPS per vbar0)",
            bool(np.all(np.array(p0) >= 0.8)) if np.isfinite(p0).all() else None, ">= 80%")
        p1 = [_val(d9, "rod3", vb, "plastic", eps_f=1.0, q="psi") for vb in VBAR0[:2]]
        add("rods: psi near 0 above eps_f = 100% for the lower two vbar0",
            ", ".join(f"{100 * p:.1f}%" for p in p1),
            bool(np.all(np.array(p1) <= 0.05)) if np.isfinite(p1).all() else None, "<= 5%")
        p2 = _val(d9, "rod3", VBAR0[-1], "plastic", eps_f=2.0, q="psi")
        add("rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226",
            f"{100 * p2:.1f}%", bool(0.15 <= p2 <= 0.45) if math.isfinite(p2) else None,
            "15% to 45%")
    # the trends of fragmentation: its two ends in each code, the most fragmented (brittle
    # limit, eps_f -> 0) against the least (YADE plastic at the largest eps_f, LAMMPS elastic)
    def ends(d, shape, vb, code, q):
        least = (_val(d, shape, vb, "plastic", eps_f=hi, q=q) if code == "yade"
                 else _val(d, shape, vb, "elastic", "lammps", q=q))
        return _val(d, shape, vb, "brittle", code, q=q), least

    def noise(shape, q):
        sd = spread.get((shape, "yade", q))
        return NOISE_K * math.sqrt(2) * sd if sd else 0.0

    def trend(d, shape, q, sign, text, criterion_extra=""):
        """sign: +1 if q should rise as eps_f grows (less fragmentation), -1 if it falls"""
        deltas = [(vb, code, ends(d, shape, vb, code, q)) for vb in VBAR0
                  for code in ("yade", "lammps")]
        deltas = [(vb, c, lst - most) for vb, c, (most, lst) in deltas]
        nz = noise(shape, q)
        vals = np.array([x for *_, x in deltas])
        if not np.isfinite(vals).all():
            verdict = None
        else:
            resolved = np.abs(vals) > nz
            # a verdict needs at least half the pairs beyond the noise
            verdict = (bool(np.all(np.sign(vals[resolved]) == sign))
                       if resolved.sum() * 2 >= len(vals) else None)
        add(text, ", ".join(f"{x:+.4f} ({c} {vb})" for vb, c, x in deltas)
            + " I0, least minus most fragmented",
            verdict, f"the sign where beyond the noise {nz:.4f} I0, in at least half the "
                     f"pairs (else not resolved){criterion_extra}")

    if len(d11):
        trend(d11, "cube8", "IT_over_I0", -1, "cubes: I_T/I0 decreases slightly as eps_f grows")
        ps = [(code, *ends(d11, "cube8", VBAR0[-1], code, "psi")) for code in ("yade", "lammps")]
        add("cubes: psi decreases strongly as eps_f grows",
            ", ".join(f"{100 * a:.0f}% -> {100 * b:.0f}% ({c})" for c, a, b in ps)
            + f" at vbar0 = {VBAR0[-1]}, brittle limit -> largest eps_f",
            bool(all(a - b >= 0.3 for _, a, b in ps))
            if np.isfinite([x for _, *ab in ps for x in ab]).all() else None,
            "a fall of at least 30 points at the paper's vbar0")
    for shape, d in (("rod3", d9), ("cube8", d11)):
        if not len(d):
            continue
        ratios = []
        for vb in VBAR0:
            for code in ("yade", "lammps"):
                zy = ends(d, shape, vb, code, "IT_z_minus_y_over_I0")
                it = ends(d, shape, vb, code, "IT_over_I0")
                ratios.append(abs(zy[1] / zy[0] - 1) / max(abs(it[1] / it[0] - 1), 1e-12))
        add(f"{SHAPES[shape][1]}: (I_T^z - I_T^y)/I0 responds to fragmentation more strongly "
            "than I_T/I0 (Fig. 12)",
            "relative change from the most to the least fragmented, (I_T^z - I_T^y) over I_T: "
            + ", ".join(f"{r:.1f}x" for r in ratios) + " (YADE, LAMMPS per vbar0)",
            bool(np.all(np.array(ratios) > 1)) if np.isfinite(ratios).all() else None,
            "more than 1x in every pair")
        want = "falls" if shape == "rod3" else "rises"
        trend(d, shape, "IT_z_minus_y_over_I0", +1 if shape == "rod3" else -1,
              f"{SHAPES[shape][1]}: (I_T^z - I_T^y)/I0 {want} with fragmentation")
    if len(dA1):
        ok = dA1[dA1.status == "ok"]
        el = ok[(ok.failure == "elastic") & (ok.code == "lammps")]

        def a1(kb, r):
            x = el[np.isclose(el.Kb_bar, kb) & np.isclose(el.dp_over_db, r)]
            return float(x.IT_z_minus_y_over_I0.iloc[0]) if len(x) else float("nan")
        rig = ok[ok.failure == "rigid"].IT_z_minus_y_over_I0.mean()
        v = a1(10.0, 1.0)
        add(paper.RIGID_LIMIT_A1.split(";")[0],
            f"{v:.4f} against rigid {rig:.4f} ({100 * (v / rig - 1):+.1f}%)",
            bool(abs(v / rig - 1) <= 0.05) if math.isfinite(v) else None, "within 5%")
        add("appendix: (I_T^z - I_T^y)/I0 rises with Kb_bar",
            f"d_p/d_b = 1: Kb_bar 10 {a1(10, 1):.4f}, 100 {a1(100, 1):.4f} "
            "(Kb_bar = 1 unstable in LAMMPS)",
            bool(a1(100, 1) > a1(10, 1)) if math.isfinite(a1(100, 1) + a1(10, 1)) else None,
            "Kb_bar 100 above 10")
        add("appendix: (I_T^z - I_T^y)/I0 falls with d_p/d_b",
            "Kb_bar 10: " + ", ".join(f"{a1(10, r):.4f}" for r in (1, 2, 4))
            + " at d_p/d_b 1, 2, 4",
            bool(a1(10, 1) > a1(10, 2) > a1(10, 4))
            if math.isfinite(a1(10, 1) + a1(10, 2) + a1(10, 4)) else None, "monotonic")
    return pd.DataFrame(rows)


def write() -> str:
    import jinja2
    d9, d11, dA1 = load("fig9"), load("fig11"), load("figA1")
    spread = seed_spread()
    two = two_lammps()
    m = make_model(grain="rod3-bonded")
    checks = paper_checks(d9, d11, dA1, spread)
    xc = {s: cross_code(d, s, spread) for s, d in (("rod3", d9), ("cube8", d11))}
    allx = pd.concat([x.assign(shape=s) for s, x in xc.items() if len(x)], ignore_index=True) \
        if any(len(x) for x in xc.values()) else pd.DataFrame()
    atomic_write(out_path("fracture_report.csv"),
                 pd.concat([allx.assign(table="cross_code"),
                            checks.assign(table="paper"),
                            two.assign(table="two_lammps")], ignore_index=True)
                 .to_csv(index=False, float_format="%.6g"))
    counts = {}
    for s, d in (("rod3", d9), ("cube8", d11), ("A1", dA1)):
        counts[s] = (int((d.status == "ok").sum()), len(d)) if len(d) else (0, 0)
    versions = sorted({v for d in (d9, d11, dA1) if len(d) for v in d.code_version.dropna()})
    exp = os.path.join(RES, "experiments", "cumulative_axial", "cumulative_axial.csv")
    exp = pd.read_csv(exp) if os.path.exists(exp) else pd.DataFrame()
    if len(exp):
        exp = exp.assign(eps_f=[f"{100 * e:g}%" for e in exp.eps_f])[
            ["eps_f", "status", "psi_net_axial", "psi", "IT_over_I0_net_axial", "IT_over_I0"]]
        exp.columns = ["eps_f", "status", "psi (Fig. 9)", "psi (cumulative axial)",
                       "I_T/I0 (Fig. 9)", "I_T/I0 (cumulative axial)"]
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES))
    text = env.get_template("fracture_report.md.j2").render(
        date=datetime.date.today().isoformat(), versions=versions, counts=counts,
        n_grains=sorted({int(n) for d in (d9, d11) if len(d) for n in d.n_grains.dropna()}),
        dt=BONDED_DT_OVER_TE, vbar0=VBAR0, eps_f=[f"{100 * e:g}%" for e in EPS_F],
        v0={s: [make_model(grain=s + "-bonded", vbar0=vb).v0 for vb in VBAR0] for s in SHAPES},
        E_b={s: make_model(grain=s + "-bonded").beam.E for s in SHAPES},
        m=m, a1_v=A1_V_OVER_KN, noise_k=NOISE_K, why=WHY,
        limits={s: _md(limits_table(d, s)) if len(d) else "(not run)"
                for s, d in (("rod3", d9), ("cube8", d11))},
        plastic={s: _md(plastic_wide(d, s)) if len(d) else "(not run)"
                 for s, d in (("rod3", d9), ("cube8", d11))},
        plastic_lammps={s: _md(plastic_wide(d, s, "lammps"))
                        if len(d) and ((d.code == "lammps") & (d.failure == "plastic")).any()
                        else "(not run yet)" for s, d in (("rod3", d9), ("cube8", d11))},
        cross={s: _md(x) for s, x in xc.items()},
        a1=_md(dA1[["code", "Kb_bar", "dp_over_db", "status", "IT_over_I0",
                    "IT_z_minus_y_over_I0"]]) if len(dA1) else "(not run)",
        two_lammps=_md(two), two_lammps_why=WHY_TWO_LAMMPS,
        checks=_md(checks), cumulative=_md(exp) if len(exp) else "",
        max_dpsi=float((exp["psi (cumulative axial)"] - exp["psi (Fig. 9)"]).abs().max())
        if len(exp) else float("nan"),
        bounds=_md(energy_bounds()),
        n_agree=int((checks.verdict == "agrees").sum()) if len(checks) else 0,
        n_checks=int((checks.verdict != "not resolved").sum()) if len(checks) else 0)
    out = out_path("fracture_report.md")
    atomic_write(out, text)
    return out


def energy_bounds() -> pd.DataFrame:
    """the energy bound (bonds.energy_bound) of every shape, vbar0 and eps_f of the figures,
    under both readings of vbar0: section 4.1's v0 / sqrt(Y_b/rho_p) and the Appendix's
    v0 / sqrt(K_n/(d_p rho_p))"""
    from .bonds import energy_bound
    rows = []
    for shape in SHAPES:
        for vb in VBAR0:
            m0 = make_model(grain=shape + "-bonded", vbar0=vb)
            contact = vb * math.sqrt(m0.Kn / (m0.d_p * m0.rho_p))
            for reading, v0 in (("yield (section 4.1)", m0.v0), ("contact (Appendix)", contact)):
                row = {"grain": shape, "vbar0": vb, "reading": reading, "v0": v0}
                for e in EPS_F:
                    b = energy_bound(make_model(grain=shape + "-bonded", v0=v0, eps_f=e))
                    row[f"psi_max at {100 * e:g}%"] = 100 * b["psi_max"]
                row["KE per grain (J)"] = f"{b['ke_grain_J']:.2e}"
                row[f"work to fragment at {100 * EPS_F[-1]:g}% (J)"] = \
                    f"{b['work_to_fragment_J']:.2e}"
                rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    print(f"fracture report: {write()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
