"""Grains that fracture (section 4 and the appendix): the cases of Figs. 9, 11, 12 and A1, their
tables and figures -> results/fig9, fig11, fig12, figA1.

    python -m harness fracture fig9 fig11 fig12 figA1 [--scale smoke|study|paper] [--jobs N]

Each figure's committed scale (results/<fig>/) is the default: the study slug for Figs. 9, 11,
12, the smoke slug for Fig. A1 (TABLE_SCALE, FIG_SCALE); another scale goes to
results/<fig>/<scale>/ (results/fig9/smoke/: the CI case).

Figs. 9 and 11 (rods Phi = 3, cubes n = 8; 45 deg target, mu_T = 1): I_T/I0 and psi against the
plastic failure strain eps_f, at three impact velocities vbar0 = v0 / sqrt(Y_b/rho_p). The paper
names only the highest, 0.226; the two lower ones are ours (VBAR0), chosen at 1/2 and 3/4 of it:
a run lasts about L/v0 of physical time, so lower ones cost proportionally more. YADE runs the
paper's elastic-perfectly plastic connector at every eps_f; both codes run its two limits, brittle
connectors at the yield levels (eps_f -> 0) and elastic ones that never fail (eps_f -> infinity),
and the rigid grain at the same v0 and step (YADE and LIGGGHTS) is marked.
Fig. 12: (I_T^z - I_T^y)/I0 of the same runs.
Fig. A1 (appendix): elastic connectors, rods, v0 / sqrt(K_n/(d_p rho_p)) = 0.13; (I_T^z - I_T^y)/I0
against d_p/d_b for three Kb_bar (the paper names only Kb_bar = 10: 1 and 100 are ours), in
LAMMPS (YADE's elastic connectors are unstable in a slug: only the paper's point is listed
there, as the record), with the rigid grain as the asymptote.
YADE's bonded slugs measured unstable (elastic connectors at any speed; plastic ones above vbar0 =
0.226: harness/model/params.measured_unstable) are refused before launch: their cases stay in the
tables with status "refused" and the reason (Figs. 9, 11, 12: YADE's elastic limit at the three
vbar0; Fig. A1: YADE's Kb_bar = 10 point), and nothing runs for them.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from typing import List

import numpy as np
import pandas as pd

from . import sweep
from ..io import RESULTS, atomic_write, out_path, read_table
from ..model.params import (BONDED_DT_OVER_TE, ParameterError, make_model,
                            measured_unstable)
from ..model.specs import READING_DEFAULTS, READING_NAMES  # noqa: F401 (the readings' names)
from ..slug.build import SCALE_NAMES
from ..run import energy

REPO = sweep.codes.REPO
VBAR0 = (0.113, 0.170, 0.226)              # 0.226: the paper; 0.113, 0.170: ours
EPS_F = (0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 2.0)   # 0.1% (yield strain) to 200%
ALPHA, MU_T = 45.0, 1.0
A1_V_OVER_KN = 0.13                       # v0 / sqrt(K_n / (d_p rho_p)), the appendix
A1_DP_OVER_DB = (1.0, 2.0, 4.0, 10.0)
A1_KB_BAR = (1.0, 10.0, 100.0)
FIG_GRAIN = {"fig9": "rod3", "fig11": "cube8"}


# the codes of the brittle and elastic limits, and of the paper's plastic connector (YADE's
# BondWatch, the LAMMPS beam/plastic plugin)
LIMIT_CODES = ("yade", "lammps", "liggghts")
PLASTIC_CODES = ("yade", "lammps")


def v0_of(grain: str, vbar0: float, options: dict | None = None) -> float:
    """v0 of vbar0 for a bonded grain (options: the vbar0_unit reading among them)"""
    return float(f"{make_model(grain=grain + '-bonded', vbar0=vbar0, options=options).v0:.6g}")


def bonded_case(code, shape, scale, v0, failure, lammps_bond=None, options=(), seed=1,
                **values) -> sweep.Case:
    """lammps_bond: the LAMMPS connector other than its default for the failure model (the
    plugin's elastic mode beside bpm/rotational); options: more readings, as (name, value)
    pairs after those (a default reading left out: the figures' own cases); seed: the
    packing"""
    ov = tuple(sorted({"v0": v0, **values}.items()))
    opts = (("bond_failure", failure),) + ((("lammps_bond", lammps_bond),) if lammps_bond else ())
    return sweep.Case(code, shape + "-bonded", ALPHA, MU_T, scale, seed, (), ov,
                      opts + tuple(options))


def connector(c: sweep.Case) -> str:
    """which implementation carries the connectors: yade (CohFrictPhys + BondWatch), bpm or
    plugin (LAMMPS), bond_gran (LIGGGHTS); '' for rigid grains"""
    m = c.model
    if not m.bonded:
        return ""
    return {"lammps": m.options.get("lammps_bond", ""), "liggghts": "bond_gran"}.get(c.code,
                                                                                   c.code)


# the paper's rigid reference in Fig. 9a: its rigid grains were run at 100 m/s (section 3; it
# treats them as independent of v0), ours at each vbar0's v0 as well
RIGID_REF_V0 = 100.0
# the scale of the committed Figs. 9, 11, 12 (results/<fig>/): the study slug (1,750 grains,
# packings 1-3 at three eps_f); others go to results/<fig>/<scale>/ (smoke: the CI case).
# Fig. A1 stays at the smoke scale (FIG_SCALE): its 24 LAMMPS points at 100 m/s-equivalent
TABLE_SCALE = "study"
FIG_SCALE = {"figA1": "smoke"}


def table_scale(fig: str) -> str:
    """the scale of a committed figure (results/<fig>/<fig>.csv)"""
    return FIG_SCALE.get(fig, TABLE_SCALE)
# above the smoke scale, the plastic rows at vbar0 = 0.226 on two more packings at three eps_f
# (the seed spread of the connectors' own results)
SPREAD_SEEDS = (2, 3)
SPREAD_EPS_F = (0.001, 0.01, 0.1)


# the readings of section 4 that a figure can be run under (issue 16; the readings study
# compares them at one vbar0): named options (specs.READING_NAMES), their defaults left out of
# the cases' options, so that the default reading's cases are the figures' own


def parse_reading(items) -> tuple:
    """"vbar0_unit=contact,bond_yield=fibre" (or its items) -> the reading as (name, value)
    pairs in READING_NAMES order, defaults left out; a clear error for an unknown name or value
    before anything runs"""
    from ..model.specs import BOND_OPTIONS
    if isinstance(items, str):
        items = [it for it in items.split(",") if it.strip()]
    out = {}
    for it in items or ():
        name, sep, value = it.partition("=")
        if not sep or name not in READING_NAMES:
            raise ParameterError(f"reading {it!r}: give NAME=VALUE with NAME one of "
                                 f"{', '.join(READING_NAMES)}")
        allowed = BOND_OPTIONS[name]
        if value not in allowed:
            raise ParameterError(f"reading {name} = {value!r} is unknown; allowed: "
                                 f"{', '.join(allowed)}")
        if value != next(iter(allowed)):
            out[name] = value
    # the combination, as the plugin's plastic connector would take it (bond_yield = fibre
    # needs bond_contact = sum: params._bond_options says why)
    make_model(grain="rod3-bonded", options={"bond_failure": "plastic", **out})
    # in READING_NAMES order, as the readings study's cases: the same case, the same key
    return tuple((n, out[n]) for n in READING_NAMES if n in out)


def reading_tag(reading: tuple) -> str:
    """the folder of a figure run under a reading: its non-default values, '' for the default"""
    rd = dict(reading)
    return "_".join(rd[n] for n in READING_NAMES if n in rd)


def reading_from_tag(tag: str) -> tuple:
    """reading_tag's inverse: the folder name back to the reading's (name, value) pairs"""
    from ..model.specs import BOND_OPTIONS
    return parse_reading([f"{n}={v}" for v in tag.split("_") for n in READING_NAMES
                          if v in BOND_OPTIONS[n]])


def _rigid(code, shape, scale, v0) -> sweep.Case:
    # at the bonded grains' step: at t_e/10 the rigid clumps' own step error (2-3%,
    # results/error_vs_runtime) would be mistaken for the connectors' effect
    return sweep.Case(code, shape, ALPHA, MU_T, scale, 1, (),
                      (("dt_over_te", BONDED_DT_OVER_TE), ("v0", v0)))


def eps_f_cases(shape: str, scale: str, reading: tuple = ()) -> List[sweep.Case]:
    """Figs. 9/11 (and 12): plastic per eps_f in YADE and LAMMPS; brittle and elastic in the
    three bonded codes; rigid in YADE and LIGGGHTS at each v0 and at the paper's 100 m/s.
    reading (parse_reading): vbar0_unit sets every v0; bond_yield = fibre is the plugin's
    plastic connector only (YADE's plastic rows are left out, the limits, which never yield,
    run without it); bond_contact = sum for every bonded case (YADE's are refused: refused)"""
    rd = dict(reading)
    unit = tuple((k, v) for k, v in reading if k != "bond_yield")   # the limits never yield
    plastic_codes = ("lammps",) if rd.get("bond_yield") == "fibre" else PLASTIC_CODES
    v0s = {vb: v0_of(shape, vb, {"bond_failure": "plastic", **rd}) for vb in VBAR0}

    def plastic(code, v0, e, seed=1):
        return bonded_case(code, shape, scale, v0, "plastic", eps_f=e, seed=seed,
                           options=reading)
    out = []
    for vb in sorted(VBAR0, reverse=True):   # the paper's velocity first, then the dearer ones
        v0 = v0s[vb]
        out += [plastic(c, v0, e) for c in plastic_codes for e in EPS_F]
        out += [bonded_case(c, shape, scale, v0, f, options=unit) for c in LIMIT_CODES
                for f in ("brittle", "elastic")]
        # the same springs in LAMMPS' second implementation (moments in total form, both)
        out.append(bonded_case("lammps", shape, scale, v0, "elastic", lammps_bond="plugin",
                               options=unit))
        out += [_rigid(c, shape, scale, v0) for c in ("yade", "liggghts")]
    if scale != "smoke":   # the seed spread of the plastic connectors at the paper's vbar0
        out += [plastic(c, v0s[VBAR0[-1]], e, seed=k)
                for k in SPREAD_SEEDS for c in plastic_codes for e in SPREAD_EPS_F]
    return out + [_rigid(c, shape, scale, RIGID_REF_V0) for c in ("yade", "liggghts")]


def a1_v0() -> float:
    m = make_model(grain="rod3-bonded")
    return float(f"{A1_V_OVER_KN * math.sqrt(m.Kn / (m.d_p * m.rho_p)):.6g}")


def a1_cases(scale: str) -> List[sweep.Case]:
    v0 = a1_v0()
    out = []
    for kb in A1_KB_BAR:
        # the step follows the stiffest connector (dt_crit ~ 1/sqrt(Kb_bar))
        dt = float(f"{BONDED_DT_OVER_TE * min(1.0, math.sqrt(10.0 / kb)):.6g}")
        for r in A1_DP_OVER_DB:   # a step override skips the refusal in sweep.Case: check here
            make_model(grain="rod3-bonded", Kb_bar=kb, dp_over_db=r, dt_over_te=dt)
        # LAMMPS at every point; YADE's elastic connectors gain energy in a slug at any step
        # (results/stability: unstable down to 0.25 dt_crit), so YADE lists only the paper's
        # point, as the record of it (refused before launch now: params.measured_unstable)
        out += [bonded_case("lammps", "rod3", scale, v0, "elastic", Kb_bar=kb, dp_over_db=r,
                        dt_over_te=dt) for r in A1_DP_OVER_DB]
        out += [bonded_case("lammps", "rod3", scale, v0, "elastic", lammps_bond="plugin",
                            Kb_bar=kb, dp_over_db=r, dt_over_te=dt) for r in A1_DP_OVER_DB]
        if kb == 10.0:
            out.append(bonded_case("yade", "rod3", scale, v0, "elastic", Kb_bar=kb,
                               dp_over_db=1.0, dt_over_te=dt))
    return out + [_rigid(c, "rod3", scale, v0) for c in ("yade", "liggghts")]


def _eps_f(c: sweep.Case) -> float:
    return dict(c.overrides)["eps_f"]


def _plastic_groups(cases):
    """plastic cases of one code that differ only in eps_f, each group in rising eps_f"""
    groups = {}
    for c in cases:
        if dict(c.options).get("bond_failure") == "plastic":
            rest = tuple(o for o in c.overrides if o[0] != "eps_f")
            groups.setdefault((c.code, c.grain, c.scale, c.seed, rest, c.options), []).append(c)
    return [sorted(g, key=_eps_f) for g in groups.values()]


def same_run(case: sweep.Case, source: sweep.Case, s: dict, out_dir=None, source_dir=None,
             **extra) -> dict:
    """the summary of ``case`` taken from ``source``'s run, in which no connector failed at a
    smaller eps_f: every connector's plastic strain only grows (yade_scripts/bonds.py: the
    plastic stretch, bending and twist accumulate), none reached source's eps_f, so none
    reaches a larger one and the two runs are the same step by step. Written to the case's
    own folder (out_dir, default the case's) under its own key, marked as taken, with no time
    of its own; extra: more fields (an experiment's key)."""
    from ..io import write_json
    out_dir = out_dir or case.out_dir
    if "energy_bound" in s:   # the bound is the case's own eps_f's, not the source's
        from ..model.bonds import energy_bound
        extra = {"energy_bound": energy_bound(case.model), **extra}
    out = dict(s, case_key=case.key(), parameters=case.model.record(case.code), wall_s=0.0,
               cpu_s=0.0,
               same_run_as=os.path.relpath(source_dir or source.out_dir, REPO), **extra,
               same_run_reason=f"no connector failed at eps_f = {_eps_f(source):g}: the run "
                               f"at eps_f = {_eps_f(case):g} is the same step by step")
    os.makedirs(out_dir, exist_ok=True)
    write_json(os.path.join(out_dir, "summary.json"), out)
    return out


def refused(case: sweep.Case) -> dict | None:
    """the summary of a case refused before launch (params.measured_unstable: a YADE slug
    measured unstable; or a reading YADE's scene cannot hold), or None when it runs"""
    why = measured_unstable(case.code, case.model)
    if why is None and case.code == "yade" and case.model.bonded:
        from ..model.mapping import yade_bond_values
        try:            # a reading YADE's scene cannot hold (bond_contact = sum)
            yade_bond_values(case.model)
        except ParameterError as exc:
            why = str(exc)
    return None if why is None else {"code": case.code, "grain": case.grain,
                                     "alpha_deg": case.alpha, "scale": case.scale,
                                     "case_key": case.key(), "status": "refused",
                                     "reason": why}


def run_cases(cases: List[sweep.Case], jobs: int, progress=print) -> List[dict]:
    """sweep.run, except that a plastic case whose group already has a run with no broken
    connector at a smaller eps_f is not run again (same_run). The plastic groups go in waves
    of their next two eps_f (two, so that two workers stay busy). A refused case (refused())
    is not run: its summary says why."""
    out = {c: refused(c) for c in cases}
    for c, s in out.items():
        if s is not None:
            progress(f"fracture: {c.name}: refused ({s['reason']})")
    runs = [c for c in cases if out[c] is None]
    res = dict(zip(runs, _run_cases(runs, jobs, progress))) if runs else {}
    return [out[c] or res[c] for c in cases]


def _run_cases(cases: List[sweep.Case], jobs: int, progress=print) -> List[dict]:
    groups = _plastic_groups(cases)
    in_groups = {c for g in groups for c in g}
    sweep.run([c for c in cases if c not in in_groups] + [g[0] for g in groups if g],
              jobs=jobs, progress=progress)
    pending = [list(g) for g in groups]
    last = None
    while any(pending):
        wave = []
        for g in pending:
            while g:
                head = sweep.cached(g[0], failed=True)
                if head is None:
                    break
                if head.get("status") == "ok" and head.get("n_bonds_broken") == 0:
                    for c in g[1:]:
                        if sweep.cached(c, failed=True) is None:
                            same_run(c, g[0], head)
                            progress(f"fracture: {c.name}: the same run as eps_f = "
                                     f"{_eps_f(g[0]):g} (no connector failed there)")
                    del g[:]
                else:
                    del g[0]
            wave += g[:2]
        if wave == last:   # ran, yet not cached (a scene file edited meanwhile): stop here
            break
        if wave:
            sweep.run(wave, jobs=jobs, progress=progress)
        last = wave
    return sweep.run(cases, jobs=jobs, progress=lambda s: None)


FIGURE_CASES = {"fig9": lambda sc, rd=(): eps_f_cases("rod3", sc, rd),
                "fig11": lambda sc, rd=(): eps_f_cases("cube8", sc, rd),
                "fig12": lambda sc, rd=(): eps_f_cases("rod3", sc, rd)
                + eps_f_cases("cube8", sc, rd),
                "figA1": lambda sc, rd=(): a1_cases(sc)}   # the Appendix: its own unit


# ------------------------------------------------------------------------------------------
def table(cases: List[sweep.Case], summaries: List[dict]) -> pd.DataFrame:
    rows = []
    for c, s in zip(cases, summaries):
        m = c.model
        ov = dict(c.overrides)
        bonded = m.bonded
        rows.append({
            "code": c.code, "connector": connector(c), "grain": c.grain, "scale": c.scale,
            "seed": c.seed, "failure": dict(c.options).get("bond_failure", "rigid"),
            "v0": m.v0, "vbar0": round(m.vbar0, 4) if bonded else np.nan,
            "eps_f": ov.get("eps_f", np.nan) if dict(c.options).get("bond_failure") == "plastic"
            else np.nan,
            "Kb_bar": m.Kb_bar if bonded else np.nan,
            "dp_over_db": m.dp_over_db if bonded else np.nan,
            "dt_over_te": m.dt_over_te,
            **{n: m.options.get(n, d) if bonded else "" for n, d in READING_DEFAULTS.items()},
            "status": s["status"],
            "IT_over_I0": s.get("IT_over_I0", np.nan),
            "IT_z_minus_y_over_I0": s.get("IT_z_over_I0", np.nan) - s.get("IT_y_over_I0", np.nan),
            "psi": s.get("psi", np.nan), "n_bonds_broken": s.get("n_bonds_broken", np.nan),
            "n_bonds_initial": s.get("n_bonds_initial", np.nan),
            "n_grains": s.get("n_grains"),
            # the deepest sub-particle overlap with the target: what an unstable run hit
            "max_target_overlap_over_dp": s.get("max_target_overlap_over_dp", np.nan),
            "wall_s": s.get("wall_s", np.nan),
            "cpu_s": s.get("cpu_s", np.nan), "code_version": s.get("code_version", ""),
            "same_run_as": os.path.basename(s.get("same_run_as", "")),
            **budget_columns(s.get("energy_budget")),
            "out_dir": os.path.relpath(c.out_dir, REPO)})
    return pd.DataFrame(rows)


def budget_columns(b: dict | None) -> dict:
    """the energy budget's main terms over the initial kinetic energy (run/energy.py; NaN where
    a code has none)"""
    terms = {"energy_residual": ("residual",), "plastic_work": ("plastic_work",),
             "friction": ("friction_grain_grain", "friction_grain_target"),
             "dashpots": ("dashpot_grain_grain", "dashpot_grain_target"),
             "kinetic_end": ("kinetic_end",), "released": ("released_by_broken",),
             "created": energy.CREATED}
    # a term none of whose parts the code measures is NaN, not 0 (LAMMPS creates nothing it
    # could report: "created" is LIGGGHTS' own measurement), and bpm/rotational's released
    # energy is not measured (its budget's released_measured)
    out = {f"{col}_over_ke0": sum(b.get(f"{k}_over_ke0", 0.0) for k in ks)
           if b and any(f"{k}_over_ke0" in b for k in ks) else np.nan
           for col, ks in terms.items()}
    if b and not b.get("released_measured", True):
        out["released_over_ke0"] = np.nan
    return out


def _cases_and_summaries(fig: str, a):
    cases = list(dict.fromkeys(FIGURE_CASES[fig](a.scale, a.reading)))
    for c in cases:       # every case validates before anything runs
        c.model, c.spec
    if a.rerun_codes:   # these codes' cases, all of them, to replace their committed rows
        cases = [c for c in cases if c.code in a.rerun_codes]
    elif a.codes:       # only these codes' cases not in the committed table yet (its rows stay)
        t = committed(fig, a.scale, a.reading)
        # results, not gaps (a refused row is asked again: a refusal lifted by a new measurement)
        kept = set(t[~t.status.isin(("not run", "failed", "refused"))].out_dir)
        cases = [c for c in cases if c.code in a.codes
                 and os.path.relpath(c.out_dir, REPO) not in kept]
    if a.cached_only:
        return cases, [refused(c) or sweep.cached(c, failed=True)
                       or {"status": "not run", "reason": ""} for c in cases]
    return cases, run_cases(cases, a.jobs, progress=lambda s: print(s, flush=True))


def table_path(fig: str, scale: str | None = None, out: bool = False,
               reading: tuple = ()) -> str:
    """a fracture figure's table: results/<fig>/<fig>.csv at the committed figures' scale and
    reading, results/<fig>/<scale>/<fig>.csv at another scale (a study-scale sweep in
    progress), results/<fig>/<scale>/<reading>/<fig>.csv under another reading; out: where a
    regenerated one is written (io.out_path); scale None: the committed figure's"""
    scale = scale or table_scale(fig)
    parts = (fig,) if scale == table_scale(fig) and not reading else (fig, scale)
    parts += (reading_tag(reading),) if reading else ()
    return os.path.join(out_path(*parts) if out else os.path.join(RESULTS, *parts), f"{fig}.csv")


def committed(fig: str, scale: str, reading: tuple = ()) -> pd.DataFrame:
    """the committed table of a figure at a scale and reading (none yet: empty)"""
    path = table_path(fig, scale, reading=reading)
    if not os.path.exists(path):
        return pd.DataFrame({"out_dir": [], "status": []})
    return read_table(path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("figures", nargs="+", choices=sorted(FIGURE_CASES))
    ap.add_argument("--scale", choices=SCALE_NAMES,
                    help="default: each figure's committed scale (table_scale: the study "
                         "scale, Fig. A1 smoke)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--cached-only", action="store_true",
                    help="tables and figures from the finished cases only (a sweep in progress)")
    ap.add_argument("--from-table", action="store_true", help="the figures from the committed "
                    "table (results/<fig>/<fig>.csv) alone: nothing run, no summary read")
    ap.add_argument("--codes", nargs="+", choices=("yade", "lammps", "liggghts"),
                    help="add these codes' cases that the committed table lacks or holds as "
                         "not run, failed or refused (its other rows stay as they are: a rerun "
                         "on another machine is another realisation)")
    ap.add_argument("--rerun-codes", nargs="+", choices=("yade", "lammps", "liggghts"),
                    help="run these codes' cases again (all of them: a scene file changed) and "
                         "replace their rows of the committed table; the other rows stay")
    ap.add_argument("--reading", default="", metavar="NAME=VALUE[,NAME=VALUE]",
                    help="run the figures under a reading of section 4 other than the default "
                         "(vbar0_unit=yield|contact, bond_yield=hinge|fibre, "
                         "bond_contact=replace|sum, comma-separated; fibre needs "
                         "bond_contact=sum; -> results/<fig>/<scale>/<reading>/); not Fig. A1, "
                         "which has its own unit")
    a = ap.parse_args(argv)
    try:
        a.reading = parse_reading(a.reading)
    except ParameterError as exc:
        ap.error(str(exc))
    if a.reading and "figA1" in a.figures:
        ap.error("--reading: Fig. A1 has its own velocity unit (v0/sqrt(Kn/(d_p rho_p)) = 0.13) "
                 "and elastic connectors only; run it without --reading")
    if (a.codes or a.rerun_codes) and a.from_table:
        ap.error("--codes and --rerun-codes add runs to the committed table; --from-table "
                 "runs nothing")
    if a.codes and a.rerun_codes:
        ap.error("--codes adds missing cases, --rerun-codes replaces rows: give one")
    from ..report.figures_fracture import plot_a1, plot_eps_f
    scale = a.scale
    for fig in a.figures:
        a.scale = scale or table_scale(fig)
        out = os.path.dirname(table_path(fig, a.scale, out=True, reading=a.reading))
        os.makedirs(out, exist_ok=True)
        if a.from_table:
            df = read_table(table_path(fig, a.scale, reading=a.reading))
        else:
            df = table(*_cases_and_summaries(fig, a))
            if a.codes or a.rerun_codes:   # the committed rows as they are, the new after them
                kept = committed(fig, a.scale, a.reading)
                df = pd.concat([kept[~kept.out_dir.isin(df.out_dir)], df], ignore_index=True)
            atomic_write(os.path.join(out, f"{fig}.csv"), df.to_csv(index=False))
        if fig == "figA1":
            plot_a1(df, os.path.join(out, f"{fig}.png"))
        elif fig == "fig12":
            for shape in ("rod3", "cube8"):
                plot_eps_f(df, shape, "IT_z_minus_y_over_I0",
                           os.path.join(out, f"fig12_{shape}.png"),
                           f"Fig. 12: {'rods Phi = 3' if shape == 'rod3' else 'cubes n = 8'}")
        else:
            shape = FIG_GRAIN[fig]
            plot_eps_f(df, shape, "IT_over_I0", os.path.join(out, f"{fig}.png"),
                       f"Fig. {fig[3:]}: {'rods Phi = 3' if shape == 'rod3' else 'cubes n = 8'}")
        bad = df[df.status != "ok"]
        print(f"{fig}: {len(df) - len(bad)}/{len(df)} ok ("
              + ", ".join(f"{k} {v}" for k, v in bad.status.value_counts().items())
              + f") -> {out}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
