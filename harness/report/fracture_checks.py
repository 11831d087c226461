"""The paper's statements of section 4.2 and the appendix, each checked against our fracture
tables with a criterion that can fail (the "Against the paper" table of
results/fracture_report.md)."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..model import paper
from ..model.specs import with_reading_columns
from ..run.codes import CONNECTOR_NAMES, NAMES
from .figures_fracture import who
from ..studies.fracture import EPS_F, VBAR0

SHAPES = {"rod3": ("fig9", "rods Phi = 3"), "cube8": ("fig11", "cubes n = 8")}
NOISE_K = 2.0            # "within noise": |difference| <= 2 sqrt(s_a^2 + s_b^2)
LO, HI = min(EPS_F), max(EPS_F)
# the criteria of the psi statements (also the readings': readings_checks)
PSI_LOW_MIN = 0.8                 # "psi near 100% at low eps_f"
PSI_200 = (0.15, 0.45)            # "psi still ~30% at eps_f = 200%"
CUBE_FALL_MIN = 0.3               # "psi decreases strongly": points from low to high eps_f
# the codes whose two ends (most and least fragmented) the trend statements compare: YADE and
# LAMMPS always (a verdict needs both), LIGGGHTS' limits beside them where they ran
END_CODES = ("yade", "lammps")
END_CODES_WHERE_RUN = ("liggghts",)


def at_vbar0(df, vb, shape):
    from ..studies.fracture import v0_of
    return df[np.isclose(df.v0, v0_of(shape, vb))] if len(df) else df


def value(df, shape, vb, failure, code="yade", eps_f=None, q="IT_over_I0"):
    at = at_vbar0(df, vb, shape)
    if not len(at):
        return float("nan")
    r = at[(at.failure == failure) & (at.code == code) & (at.status == "ok")]
    if eps_f is not None:
        r = r[np.isclose(r.eps_f, eps_f)]
    return float(r.iloc[0][q]) if len(r) else float("nan")


def rigid(df, shape, vb, q="IT_over_I0"):
    v = [value(df, shape, vb, "rigid", c, q=q) for c in ("yade", "liggghts")]
    v = [x for x in v if math.isfinite(x)]
    return float(np.mean(v)) if v else float("nan")


# the connectors each code's ends of a trend are made of
_END_NAMES = {"yade": NAMES["yade"], "lammps": "LAMMPS (plugin; bpm for the brittle limit)",
              "liggghts": "LIGGGHTS bond_gran (its limits)"}


NO_RESULT = "no result"


def _f(x: float, spec: str, unit: str = "", missing: str = NO_RESULT) -> str:
    """x formatted, or ``missing`` where a case has no ok run (nan): never 'nan' in a report"""
    return f"{x:{spec}}{unit}" if math.isfinite(x) else missing


def _names(codes, lammps_limit="") -> str:
    return ", ".join(NAMES.get(c, c) + (lammps_limit if c == "lammps" else "") for c in codes)


def codes_used(pairs) -> str:
    return ", ".join(_END_NAMES[c] for c in dict.fromkeys(c for _, c in pairs))


class Checks:
    """the rows of the table, and the fragmentation trend between a scene's two ends;
    plastic: the code whose plastic connectors the verdicts read (the report's PLASTIC),
    end_codes: the codes a verdict needs, where_run: those beside them where both ends ran"""

    def __init__(self, spread, plastic="yade", end_codes=END_CODES,
                 where_run=END_CODES_WHERE_RUN):
        self.spread, self.rows = spread or {}, []
        self.plastic, self.end_codes = plastic, tuple(end_codes)
        self.where_run = tuple(c for c in where_run if c not in self.end_codes)
        self.default_codes = ", ".join(_END_NAMES[c] for c in
                                       dict.fromkeys((plastic,) + self.end_codes))

    def add(self, statement, ours, agrees, criterion, pairs=None, codes=""):
        """the codes the conclusion names for the statement: those of ``pairs``, the (vbar0,
        code) pairs of a trend between the limits (end_pairs), or ``codes`` ('' for its
        default, fracture_conclusion._codes)"""
        self.rows.append({"paper": statement, "here": ours,
                          "criterion": criterion,
                          "verdict": "not resolved" if agrees is None else
                          ("agrees" if agrees else "differs"),
                          "codes_used": codes_used(pairs) if pairs else
                          codes or self.default_codes})

    @staticmethod
    def ends(d, shape, vb, code, q):
        """the most fragmented (brittle limit, eps_f -> 0) and the least (YADE plastic at the
        largest eps_f, LAMMPS' and LIGGGHTS' elastic connectors) of one code"""
        least = (value(d, shape, vb, "plastic", eps_f=HI, q=q) if code == "yade"
                 else value(d, shape, vb, "elastic", code, q=q))
        return value(d, shape, vb, "brittle", code, q=q), least

    def end_pairs(self, d, shape, vbs, qs):
        """(vbar0, code) of the pairs a trend compares: end_codes at every vbar0, and
        where_run where both ends of every quantity qs ran"""
        out = [(vb, c) for vb in vbs for c in self.end_codes]
        out += [(vb, c) for vb in vbs for c in self.where_run
                if np.isfinite([Checks.ends(d, shape, vb, c, q) for q in qs]).all()]
        return out

    def noise(self, shape, q):
        sd = self.spread.get((shape, "yade", q))
        return NOISE_K * math.sqrt(2) * sd if sd else 0.0

    def trend(self, d, shape, q, sign, text, criterion_extra=""):
        """sign: +1 if q should rise as eps_f grows (less fragmentation), -1 if it falls"""
        deltas = [(vb, code, self.ends(d, shape, vb, code, q))
                  for vb, code in self.end_pairs(d, shape, VBAR0, (q,))]
        deltas = [(vb, c, lst - most) for vb, c, (most, lst) in deltas]
        nz = self.noise(shape, q)
        vals = np.array([x for *_, x in deltas])
        if not np.isfinite(vals).all():
            verdict = None
        else:
            resolved = np.abs(vals) > nz
            # a verdict needs at least half the pairs beyond the noise
            verdict = (bool(np.all(np.sign(vals[resolved]) == sign))
                       if resolved.sum() * 2 >= len(vals) else None)
        self.add(text, ", ".join(f"{_f(x, '+.4f')} ({c} {vb})" for vb, c, x in deltas)
                 + " I0, least minus most fragmented",
                 verdict, f"the sign where beyond the noise {nz:.4f} I0, in at least half the "
                          f"pairs (else not resolved){criterion_extra}",
                 pairs=[(vb, c) for vb, c, _ in deltas])


def rod_checks(c: Checks, d9) -> None:
    """Fig. 9: I_T/I0 and psi of the rods against eps_f"""
    deficits = []
    for vb in VBAR0:
        low = [value(d9, "rod3", vb, "plastic", c.plastic, eps_f=e) for e in EPS_F if e < 0.1]
        low = np.nanmean(low) if np.isfinite(low).any() else float("nan")
        deficits.append(100 * (low / rigid(d9, "rod3", vb) - 1))
    c.add("rods: I_T/I0 about 10% below the rigid value for eps_f < 10%",
          ", ".join(f"{_f(d, '+.1f', '%')} at {vb}" for d, vb in zip(deficits, VBAR0)),
          bool(np.all([-15 <= d <= -5 for d in deficits])) if np.isfinite(deficits).all()
          else None, "-15% to -5% at every vbar0")
    brit = [100 * (value(d9, "rod3", vb, "brittle", code) / rigid(d9, "rod3", vb) - 1)
            for vb in VBAR0 for code in c.end_codes]
    # LIGGGHTS' bond package has the brittle limit too (its own failure rule): beside them
    # where it ran, not required for the verdict
    lig = [100 * (value(d9, "rod3", vb, "brittle", "liggghts") / rigid(d9, "rod3", vb) - 1)
           for vb in VBAR0]
    lig = lig if np.isfinite(lig).all() else []
    c.add("(the same, at the brittle limit eps_f -> 0)",
          ", ".join(_f(d, "+.1f", "%") for d in brit) + f" ({_names(c.end_codes)} per vbar0)"
          + ("; LIGGGHTS " + ", ".join(f"{d:+.1f}%" for d in lig) if lig else ""),
          bool(np.all([-15 <= d <= -5 for d in brit + lig])) if np.isfinite(brit).all()
          else None, "-15% to -5%",
          codes=_names(c.end_codes, " bpm") + ", LIGGGHTS bond_gran (where it ran)")
    rise = [100 * (value(d9, "rod3", vb, "plastic", c.plastic, eps_f=HI)
                   / value(d9, "rod3", vb, "plastic", c.plastic, eps_f=LO) - 1) for vb in VBAR0]
    c.add("rods: I_T/I0 rises to the rigid value at large eps_f for the lower two vbar0, by "
          "only ~1.5% at 0.226",
          ", ".join(f"{_f(d, '+.1f', '%')} at {vb}" for d, vb in zip(rise, VBAR0))
          + f" (eps_f {100 * LO:g}% -> {100 * HI:g}%)",
          bool(abs(rise[-1] - 1.5) <= 1.0) if np.isfinite(rise[-1]) else None,
          "the 0.226 rise within 1 point of 1.5%")
    p0 = [value(d9, "rod3", vb, "plastic", c.plastic, eps_f=LO, q="psi") for vb in VBAR0]
    pb = [value(d9, "rod3", vb, "brittle", code, q="psi") for vb in VBAR0
          for code in c.end_codes]
    pl = [value(d9, "rod3", vb, "brittle", "liggghts", q="psi") for vb in VBAR0]
    pl = pl if np.isfinite(pl).all() else []
    c.add("rods: psi near 100% at low eps_f",
          ", ".join(f"{_f(100 * p, '.0f', '%')} at {vb}" for p, vb in zip(p0, VBAR0))
          + f" (eps_f = {100 * LO:g}%); brittle limit "
          + ", ".join(_f(100 * p, ".0f", "%") for p in pb) + f" ({_names(c.end_codes)} per vbar0)"
          + ("; LIGGGHTS " + ", ".join(f"{100 * p:.0f}%" for p in pl) if pl else ""),
          bool(np.all(np.array(p0) >= PSI_LOW_MIN)) if np.isfinite(p0).all() else None,
          f">= {100 * PSI_LOW_MIN:.0f}%")
    p1 = [value(d9, "rod3", vb, "plastic", c.plastic, eps_f=1.0, q="psi") for vb in VBAR0[:2]]
    c.add("rods: psi near 0 above eps_f = 100% for the lower two vbar0",
          ", ".join(_f(100 * p, ".1f", "%") for p in p1),
          bool(np.all(np.array(p1) <= 0.05)) if np.isfinite(p1).all() else None, "<= 5%")
    p2 = value(d9, "rod3", VBAR0[-1], "plastic", c.plastic, eps_f=2.0, q="psi")
    c.add("rods: psi still ~30% at eps_f = 200% for vbar0 = 0.226",
          _f(100 * p2, ".1f", "%"), bool(PSI_200[0] <= p2 <= PSI_200[1]) if math.isfinite(p2)
          else None, f"{100 * PSI_200[0]:.0f}% to {100 * PSI_200[1]:.0f}%")


def cube_checks(c: Checks, d11) -> None:
    """Fig. 11: the cubes' I_T/I0 and psi against eps_f"""
    c.trend(d11, "cube8", "IT_over_I0", -1, "cubes: I_T/I0 decreases slightly as eps_f grows")
    ps = [(code, *c.ends(d11, "cube8", vb, code, "psi"))
          for vb, code in c.end_pairs(d11, "cube8", VBAR0[-1:], ("psi",))]
    c.add("cubes: psi decreases strongly as eps_f grows",
          ", ".join(f"{_f(100 * a, '.0f', '%')} -> {_f(100 * b, '.0f', '%')} ({code})"
                    for code, a, b in ps)
          + f" at vbar0 = {VBAR0[-1]}, brittle limit -> largest eps_f",
          bool(all(a - b >= CUBE_FALL_MIN for _, a, b in ps))
          if np.isfinite([x for _, *ab in ps for x in ab]).all() else None,
          "a fall of at least 30 points at the paper's vbar0",
          pairs=[(VBAR0[-1], code) for code, *_ in ps])


def zy_checks(c: Checks, shape, d) -> None:
    """Fig. 12: (I_T^z - I_T^y)/I0 against fragmentation, rods or cubes"""
    ratios, qs = [], ("IT_z_minus_y_over_I0", "IT_over_I0")
    pairs = c.end_pairs(d, shape, VBAR0, qs)
    for vb, code in pairs:
        zy, it = (c.ends(d, shape, vb, code, q) for q in qs)
        ratios.append(abs(zy[1] / zy[0] - 1) / max(abs(it[1] / it[0] - 1), 1e-12))
    c.add(f"{SHAPES[shape][1]}: (I_T^z - I_T^y)/I0 responds to fragmentation more strongly "
          "than I_T/I0 (Fig. 12)",
          "relative change from the most to the least fragmented, (I_T^z - I_T^y) over I_T: "
          + ", ".join(f"{_f(r, '.1f', 'x')} ({code} {vb})" for r, (vb, code) in zip(ratios, pairs)),
          bool(np.all(np.array(ratios) > 1)) if np.isfinite(ratios).all() else None,
          "more than 1x in every pair", pairs=pairs)
    want = "falls" if shape == "rod3" else "rises"
    c.trend(d, shape, "IT_z_minus_y_over_I0", +1 if shape == "rod3" else -1,
            f"{SHAPES[shape][1]}: (I_T^z - I_T^y)/I0 {want} with fragmentation")


def a1_checks(c: Checks, dA1, series="lammps") -> None:
    """the appendix (Fig. A1): elastic connectors against the rigid grains, in one series of
    the table (figures_fracture.who: "lammps" is bpm/rotational, "lammps plugin" ours)"""
    ok = dA1[dA1.status == "ok"]
    el = ok[(ok.failure == "elastic") & (who(ok) == series)]
    tag = "" if series == "lammps" else f" [{series}]"
    codes = CONNECTOR_NAMES["bpm" if series == "lammps" else "plugin"]

    def a1(kb, r):
        x = el[np.isclose(el.Kb_bar, kb) & np.isclose(el.dp_over_db, r)]
        return float(x.IT_z_minus_y_over_I0.iloc[0]) if len(x) else float("nan")
    rig = ok[ok.failure == "rigid"].IT_z_minus_y_over_I0.mean()
    v = a1(10.0, 1.0)
    c.add(paper.RIGID_LIMIT_A1.split(";")[0] + tag,
          f"{v:.4f} against rigid {rig:.4f} ({100 * (v / rig - 1):+.1f}%)",
          bool(abs(v / rig - 1) <= 0.05) if math.isfinite(v) else None, "within 5%",
          codes=codes)
    # one realisation each: a difference within the rods' seed-spread noise gets no verdict
    nz = c.noise("rod3", "IT_z_minus_y_over_I0")

    def beyond(x):
        return None if not math.isfinite(x) or abs(x) <= nz else bool(x > 0)
    rise = a1(100, 1) - a1(10, 1)
    c.add("appendix: (I_T^z - I_T^y)/I0 rises with Kb_bar" + tag,
          f"d_p/d_b = 1: Kb_bar 1 {a1(1, 1):.4f}, 10 {a1(10, 1):.4f}, 100 {a1(100, 1):.4f} "
          "(nan: that run was unstable)", beyond(rise),
          f"Kb_bar 100 above 10 by more than the noise {nz:.4f} I0 (within it: not resolved)",
          codes=codes)
    fall = [a1(10, r) for r in (1, 2, 4)]
    steps = [beyond(b - a) for a, b in zip(fall, fall[1:])]
    overall = beyond(fall[0] - fall[-1])
    c.add("appendix: (I_T^z - I_T^y)/I0 falls with d_p/d_b" + tag,
          "Kb_bar 10: " + ", ".join(f"{x:.4f}" for x in fall) + " at d_p/d_b 1, 2, 4",
          None if overall is None else bool(overall and True not in steps),
          f"from d_p/d_b 1 to 4 by more than the noise {nz:.4f} I0, no step rising by more "
          "(within it: not resolved)", codes=codes)


def paper_checks(d9, d11, dA1, spread=None, dA1_plugin=None, plastic="yade",
                 end_codes=END_CODES, where_run=END_CODES_WHERE_RUN,
                 a1_spread=None) -> pd.DataFrame:
    """each statement of section 4.2 / the appendix: ours, with the criterion of 'agrees';
    a trend smaller than the seed-spread noise everywhere gets no verdict; dA1_plugin: Fig.
    A1 with the plugin's rows, checked again in that series; plastic, end_codes, where_run:
    Checks'; a1_spread: the seed spread at Fig. A1's own scale (default: spread)"""
    c = Checks(spread, plastic, end_codes, where_run)
    a1 = Checks(spread if a1_spread is None else a1_spread, plastic, end_codes, where_run)
    a1.rows = c.rows      # one table, Fig. A1 judged against its own slug's noise
    if len(d9):
        rod_checks(c, d9)
    if len(d11):
        cube_checks(c, d11)
    for shape, d in (("rod3", d9), ("cube8", d11)):
        if len(d):
            zy_checks(c, shape, d)
    if len(dA1):
        a1_checks(a1, dA1)
    if dA1_plugin is not None and len(dA1_plugin):
        a1_checks(a1, dA1_plugin, "lammps plugin")
    return pd.DataFrame(c.rows)


def _pct(x: float) -> str:
    return _f(100 * x, ".1f", "%", missing="not run yet")


PSI_200_COL = "psi at 200% (%)"   # the number behind 'here', for comparisons


def readings_checks(r: pd.DataFrame, bound) -> pd.DataFrame:
    """the psi statements at vbar0 = 0.226 under each reading of the readings study
    (results/readings/readings.csv: LAMMPS plugin), with the energy bound of the reading's
    v0 beside them; bound(shape, v0, eps_f) -> psi_max"""
    rows = []
    r = with_reading_columns(r)
    for (grain, unit, yld, cont), d in r.groupby(["grain", "vbar0_unit", "bond_yield",
                                                  "bond_contact"], sort=False):
        shape = grain.replace("-bonded", "")
        unstable = {float(e) for e, st in zip(d.eps_f, d.status) if st == "unstable"}
        d = d[d.status == "ok"]
        if not len(d):
            continue
        psi = {float(e): float(p) for e, p in zip(d.eps_f, d.psi)}
        lo, hi = psi.get(LO, float("nan")), psi.get(HI, float("nan"))

        def pct(x, e, unstable=unstable):   # a flagged run is no result, not a gap
            return ("unstable (flagged: its summary says why)"
                    if not math.isfinite(x) and e in unstable
                    else _pct(x))
        v0 = float(d.v0.iloc[0])
        if shape == "rod3":   # (statement, agrees, the values it needs, ours)
            stated = [("psi near 100% at low eps_f", lo >= PSI_LOW_MIN, (lo,),
                       f"{pct(lo, LO)} at {100 * LO:g}%"),
                      ("psi ~30% at eps_f = 200%", PSI_200[0] <= hi <= PSI_200[1], (hi,),
                       pct(hi, HI))]
        else:
            stated = [("psi decreases strongly as eps_f grows", lo - hi >= CUBE_FALL_MIN,
                       (lo, hi), f"{pct(lo, LO)} -> {pct(hi, HI)}")]
        at_hi = d[np.isclose(d.eps_f, HI)]
        for what, agrees, needs, ours in stated:
            rows.append({"grain": shape, "vbar0 unit": unit, "yield": yld, "contact": cont,
                         "v0 (m/s)": v0,
                         "statement": what, "here": ours, PSI_200_COL: 100 * hi,
                         "bound at 200% (%)": 100 * bound(shape, v0, HI),
                         "plastic work at 200% (%)":
                         100 * float(at_hi.plastic_work_over_ke0.iloc[0]) if len(at_hi)
                         else float("nan"),
                         "verdict": "agrees" if agrees else (
                             "differs" if np.isfinite(needs).all() else
                             "no result (unstable)" if "unstable" in ours else "not run yet")})
    return pd.DataFrame(rows)
