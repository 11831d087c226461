"""The fracture report's conclusion: every paper statement of section 4 and the Appendix, the
verdict of the figures (section 4.1's reading, both plastic codes), the readings that
reproduce it (the readings study, LAMMPS plugin), the energy bound, and what follows."""
from __future__ import annotations

import math

import pandas as pd

from ..studies.readings import READINGS
from ..run.codes import CONNECTOR_NAMES
from .fracture_checks import PSI_200_COL
from .tables import md as _md

# the figures' psi statements and the readings study's name for each
PSI_STATEMENTS = {"rods: psi near 100% at low eps_f": ("rod3", "psi near 100% at low eps_f"),
                  "rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226":
                  ("rod3", "psi ~30% at eps_f = 200%"),
                  "cubes: psi decreases strongly as eps_f grows":
                  ("cube8", "psi decreases strongly as eps_f grows")}
UNIT = {"yield": "4.1's unit", "contact": "Appendix unit"}
FIGURES = "figures (4.1's unit, hinge, replace)"    # the column of the figures' verdict


def _label(unit, yield_, contact) -> str:
    return f"{UNIT.get(unit, unit)}, {yield_}, {contact}"


def _reading(r) -> str:
    """the label of a row of fracture_checks.readings_checks"""
    return _label(r["vbar0 unit"], r["yield"], r["contact"])


def _verdicts(rt: pd.DataFrame, key) -> tuple:
    """(agree, differ, not run yet): the readings' labels for one psi statement, every reading
    of the study in one of them"""
    d = rt[(rt.grain == key[0]) & (rt.statement == key[1])]
    yes = [_reading(r) for _, r in d.iterrows() if r.verdict == "agrees"]
    no = [_reading(r) for _, r in d.iterrows() if r.verdict == "differs"]
    seen = {_reading(r) for _, r in d.iterrows()}
    open_ = [_reading(r) for _, r in d.iterrows() if r.verdict not in ("agrees", "differs")]
    open_ += [k for k in (_label(*rd) for rd in READINGS) if k not in seen]
    return yes, no, open_


def _codes(statement: str) -> str:
    if "[lammps plugin]" in statement:
        return CONNECTOR_NAMES["plugin"]
    if statement.startswith("appendix"):
        return CONNECTOR_NAMES["bpm"]
    return "YADE, LAMMPS (plugin; bpm for the brittle limit)"


def table(checks: pd.DataFrame, rt) -> pd.DataFrame:
    """one row per statement: the figures' verdict, the readings that reproduce it and
    those that do not (finished cases only) or have not run, the bound at 200% per unit"""
    rows = []
    for c in checks.itertuples():
        # a statement that names its codes (fracture_checks.Checks.add) keeps them
        row = {"paper": c.paper, FIGURES: c.verdict,
               "codes": getattr(c, "codes_used", "") or _codes(c.paper)}
        key = PSI_STATEMENTS.get(c.paper)
        if key is None or rt is None or not len(rt):
            row.update({"readings that reproduce it (LAMMPS plugin)": "-",
                        "readings that do not": "-", "bound at 200% (%)": "-"})
        else:
            yes, no, open_ = _verdicts(rt, key)
            d = rt[(rt.grain == key[0]) & (rt.statement == key[1])]
            row["readings that reproduce it (LAMMPS plugin)"] = "; ".join(yes) or "none"
            row["readings that do not"] = ("; ".join(no) or "none") + (
                f" (not run yet: {'; '.join(open_)})" if open_ else "")
            b = {UNIT[u]: v for u, v in zip(d["vbar0 unit"], d["bound at 200% (%)"])}
            row["bound at 200% (%)"] = ", ".join(f"{k} {v:.0f}" for k, v in b.items()) or "-"
        rows.append(row)
    return pd.DataFrame(rows)


def _low_eps_it(r: pd.DataFrame, reading: str, shape: str = "rod3") -> float:
    """I_T/I0 of a reading's finished cases below eps_f = 10% (the paper's 'eps_f < 10%')"""
    d = r[(r.grain == shape + "-bonded") & (r.status == "ok") & (r.eps_f < 0.1)]
    d = d[[_label(u, y, c) == reading
           for u, y, c in zip(d.vbar0_unit, d.bond_yield, d.bond_contact)]]
    return float(d.IT_over_I0.mean()) if len(d) else float("nan")


def _at_study(study: pd.DataFrame | None, readings: list, smoke: dict | None = None) -> str:
    """what the study slug (1,750 grains) gives at eps_f = 200% under these readings;
    smoke: {reading: the smoke slug's row of that statement (fracture_checks.readings_checks)}"""
    d = pd.DataFrame() if study is None or not len(study) else study[
        (study.grain == "rod3") & (study.statement == "psi ~30% at eps_f = 200%")]
    got = {_reading(q): q for _, q in d.iterrows()
           if _reading(q) in readings and q.verdict != "not run yet"}
    if not got:
        return ": the study scale (1,750 grains) tells whether that gap is the smoke slug's"
    text = "; at the study scale (1,750 grains) " + " and ".join(
        f"{q.here} under {k} ({'within' if q.verdict == 'agrees' else 'outside'} the "
        f"criterion)" for k, q in got.items())
    if smoke and all(k in smoke and q[PSI_200_COL] <= smoke[k][PSI_200_COL]
                     for k, q in got.items()):
        text += (": the larger slug fragments no more, so the gap to ~30% is not the smoke "
                 "slug's size")
    return text


def summary(t: pd.DataFrame, r, rt, rigid_100, study: pd.DataFrame | None = None,
            scale: str = "study", plastic: str = "the LAMMPS plugin") -> list:
    """the conclusion's sentences, from the verdicts; r: the readings study's cases, rt: its
    statements judged, rigid_100: the rigid rods' I_T/I0 at 100 m/s (Fig. 9's reference);
    study: the same statements judged on the study slug (fracture_scale.checks); scale,
    plastic: the figures' scale and the plastic connector their verdicts read"""
    fig = t[FIGURES]
    out = [f"The figures (section 4.1's velocity unit, a plastic hinge per mode, the contact "
           f"replaced by the connector; {plastic}) reproduce "
           f"{int((fig == 'agrees').sum())} of the {int((fig != 'not resolved').sum())} "
           f"statements resolved at the {scale} scale ({int((fig == 'not resolved').sum())} "
           f"more are within its noise or lack runs)."]
    if rt is None or not len(rt):
        return out + ["The readings study has not run (`make readings`)."]
    b41 = rt[(rt["vbar0 unit"] == "yield") & (rt.statement == "psi ~30% at eps_f = 200%")]
    if len(b41):
        out.append(f"Under section 4.1's unit no energy-conserving model can reach the rods' "
                   f"~30% at eps_f = 200%: the slug's kinetic energy pays for at most "
                   f"{b41['bound at 200% (%)'].iloc[0]:.0f}% (the energy bound), and every "
                   f"reading in that unit gives 0 from eps_f = 10% on.")
    rods = rt[rt.grain == "rod3"]
    verdicts = {}
    for _, q in rods.iterrows():
        verdicts.setdefault(_reading(q), []).append(q.verdict)
    full = [k for k, v in verdicts.items() if all(x == "agrees" for x in v)]
    if full:
        at200 = rods[rods.statement == "psi ~30% at eps_f = 200%"]
        at200 = {_reading(q): q for _, q in at200.iterrows() if _reading(q) in full}
        out.append("Every rod psi statement is reproduced under " + " and under ".join(full)
                   + " (smoke scale, LAMMPS plugin, budgets closed): the paper's rod curve "
                   "is what the Appendix's velocity unit gives, with the contact beside the "
                   "connector. At eps_f = 200% they leave "
                   + " and ".join(q.here for q in at200.values())
                   + " against the paper's ~30%" + _at_study(study, full, at200) + ".")
    for _, c in t[t.paper.str.startswith("cubes: psi")].iterrows():
        pending = "; ".join(_verdicts(rt, PSI_STATEMENTS[c.paper])[2])
        out.append(f"Cubes, '{c.paper.split(': ', 1)[1]}': the figures "
                   f"{'agree' if c[FIGURES] == 'agrees' else 'differ'} only by counting the "
                   f"brittle limit as its low end (the brittle connector is not the "
                   f"eps_f -> 0 limit of the plastic one); the plastic connector alone "
                   f"reproduces it under: {c['readings that reproduce it (LAMMPS plugin)']}"
                   + (f" (not yet decided: {pending})" if pending else "") + ".")
    out += _cube_momenta(t)
    never = t[(fig == "differs") & ~t.paper.isin(PSI_STATEMENTS)]
    if len(never):
        it = {k: _low_eps_it(r, k) for k in verdicts if k.startswith(UNIT["contact"])}
        it = {k: v for k, v in it.items() if not math.isnan(v)}
        line = ("Not reproduced by the figures, and not a question of psi: "
                + "; ".join(f"'{p}'" for p in never.paper) + ".")
        if it and not math.isnan(rigid_100):
            line += (" Under the Appendix's unit, where the rods fragment almost fully below "
                     "eps_f = 10%, their I_T/I0 is " + ", ".join(
                         f"{v:.3f} ({k.split(', ', 1)[1]})" for k, v in it.items())
                     + f" against {rigid_100:.3f} for rigid rods at 100 m/s ("
                     + ", ".join(f"{100 * (v / rigid_100 - 1):+.1f}%" for v in it.values())
                     + "; the paper about -10%): no reading tried moves I_T as much as the "
                     "paper has it.")
        out.append(line)
    return out


def _cube_momenta(t: pd.DataFrame) -> list:
    """what the cubes' I_T statements are judged on: the trends (fracture_checks.Checks.trend)
    pair each code's brittle limit with its elastic one, and under 4.1's unit those are the
    only fragmented cubes (the plastic ones hardly fragment: the cubes' psi statement)"""
    c = t[t.paper.str.startswith("cubes") & ~t.paper.isin(PSI_STATEMENTS)]
    res = c[c[FIGURES] != "not resolved"]
    if not len(res):
        return []
    return [f"Cubes' momenta: {int((res[FIGURES] == 'agrees').sum())} of the {len(res)} "
            f"statements resolved agree ("
            + "; ".join(f"'{p.split(': ', 1)[1]}' {v}" for p, v in zip(res.paper, res[FIGURES]))
            + "), each judged as a trend from a code's brittle limit to its elastic one: "
            "under section 4.1's unit these are the only fragmented cubes (the plastic ones "
            "hardly fragment, the cubes' psi statement), so the verdicts say what "
            "fragmentation does to the cubes' momenta, not what eps_f does along the plastic "
            "curve."]


def markdown(checks: pd.DataFrame, r, rt, rigid_100: float,
             study: pd.DataFrame | None = None, more: list = (), **words) -> str:
    """more: sentences added at the end (the study scale's: fracture_scale.verdict_line);
    words: summary's scale and plastic"""
    t = table(checks, rt)
    return _md(t) + "\n\n" + "\n".join(f"- {s}" for s in summary(t, r, rt, rigid_100, study,
                                                                  **words) + list(more))
