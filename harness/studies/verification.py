"""The two-body verification suite (in the spirit of Chung & Ooi 2011), for every code.

Each case is data (:class:`Case`); each code gets the same packing file and the values of
:mod:`harness.model.mapping`; one analysis turns every code's trajectory into the measured quantities,
and :mod:`harness.model.contact_law` gives the analytic ones.

Cases
  normal      sphere-sphere and sphere-target head-on, e in E_VALUES: restitution, contact time
  oblique     sphere-target at incidence angles ANGLES (from the target normal), mu_T in
              MU_VALUES, at 1% of v0: rebound tangential velocity and spin
  oblique_v0  two of those at the full v0, where each code's lever arm shows (LEVER)
  grain       rigid rod (n = 3) end-on and flat, rigid cube (n = 8) face-first and
              corner-first: restitution with the sub-particle m_eff of eq. (2.1)
  phase       sphere-sphere at dt = t_e/10 with the first contact at different fractions of a
              step: how much of the coarse-step error is the (random, in a slug) onset phase
each at every dt/t_e of DT_VALUES (the paper's t_e/10 and finer).
"""
from __future__ import annotations

import math
import os
import tempfile
import time
from dataclasses import dataclass
from typing import Dict, List, Optional

import numpy as np
import pandas as pd

from ..run import codes
from ..model import contact_law as cl, mapping, vec
from ..model.grains import body_offsets, quat_between, quat_to_matrix
from ..slug.packing import Packing, concat, single_grain
from ..model.params import PAPER_DT_OVER_TE, Model, make_model
from . import verification_checks as _checks
from .verification_checks import (CROSS_CODE_IDENTICAL, TOLERANCES,  # noqa: F401
                                  UNCLIPPED_FACTOR, check, tolerance)

E_VALUES = (0.3, 0.5, 0.7, 0.9)
MU_VALUES = (0.0, 0.5, 1.0, 2.0)
ANGLES = (10.0, 30.0, 50.0, 70.0)
DT_VALUES = (1 / 10, 1 / 50, 1 / 200, 1 / 1000)
# oblique cases run at this fraction of v0: the overlap stays below 0.3% of the radius, so the
# codes' lever-arm conventions (radius vs radius minus half the overlap) cannot show; at v0 the
# overlap reaches 20% of the radius against the target
OBLIQUE_SPEED_FRACTION = 0.01
# first contact LEAD_STEPS steps after the start, plus ONSET_PHASE of a step: a contact that
# begins exactly on a step boundary starts one step early or late depending on the last bit of
# the initial gap, and at dt = t_e/10 that alone changes e by several percent
LEAD_STEPS = 3
ONSET_PHASE = 0.5
PHASES = (0.05, 0.25, 0.5, 0.75, 0.95)
# where each code puts the sphere-target contact point, as radius - kappa * overlap, for the
# torque and the slip velocity (sources: YADE Ig2_Facet_Sphere_ScGeom and LIGGGHTS
# tangential_model_history use the middle of the overlap -- a YADE utils.wall would put it on
# the plane, kappa = 1 --; LAMMPS fix wall/gran the undeformed radius; confirmed by the
# oblique_v0 cases)
LEVER = {"yade": 0.5, "liggghts": 0.5, "lammps": 0.0}


@dataclass(frozen=True)
class Case:
    name: str
    family: str                 # normal | oblique | grain
    scene: str                  # pair | wall
    grain: str = "sphere"
    pose: str = "none"          # grain orientation: end, flat, face, corner
    e: Optional[float] = None   # override of the model's e
    mu_T: Optional[float] = None
    angle: float = 0.0          # incidence angle from the target normal [deg]
    speed_fraction: float = 1.0  # impact speed / v0
    dt_over_te: float = PAPER_DT_OVER_TE
    onset_phase: float = ONSET_PHASE

    def model(self, base: Model) -> Model:
        kw = {"dt_over_te": self.dt_over_te}
        if self.e is not None:
            kw["e"] = self.e
        if self.mu_T is not None:
            kw["mu_T"] = self.mu_T
        return make_model(grain=self.grain, options=dict(base.options),
                          allow_unsafe_dt=base.allow_unsafe_dt, **{**base.values, **kw})


def default_cases(dt_values=DT_VALUES) -> List[Case]:
    out = []
    for dt in dt_values:
        tag = f"dt{round(1 / dt)}"
        for e in E_VALUES:
            for scene in ("pair", "wall"):
                out.append(Case(f"normal_{scene}_e{e:g}_{tag}", "normal", scene, e=e,
                                dt_over_te=dt))
        for mu in MU_VALUES:
            for a in ANGLES:
                out.append(Case(f"oblique_mu{mu:g}_a{a:g}_{tag}", "oblique", "wall", mu_T=mu,
                                angle=a, speed_fraction=OBLIQUE_SPEED_FRACTION, dt_over_te=dt))
        for mu, a in ((0.5, 30.0), (1.0, 50.0)):
            out.append(Case(f"oblique_v0_mu{mu:g}_a{a:g}_{tag}", "oblique_v0", "wall", mu_T=mu,
                            angle=a, dt_over_te=dt))
        for grain, pose in (("rod3", "end"), ("rod3", "flat"), ("cube8", "face"),
                            ("cube8", "corner")):
            out.append(Case(f"grain_{grain}_{pose}_{tag}", "grain", "wall", grain=grain,
                            pose=pose, dt_over_te=dt))
    if PAPER_DT_OVER_TE in dt_values:
        for ph in PHASES:
            out.append(Case(f"phase_pair_e0.7_p{ph:g}_dt10", "phase", "pair", e=0.7,
                            dt_over_te=PAPER_DT_OVER_TE, onset_phase=ph))
    return out


# ------------------------------------------------------------------------------------------
# geometry of each case
# ------------------------------------------------------------------------------------------
POSE_AXIS = {  # body direction that points at the target (-z)
    "none": (0.0, 0.0, -1.0), "face": (0.0, 0.0, -1.0),
    "end": (1.0, 0.0, 0.0),          # rod axis (body x) normal to the target
    "flat": (0.0, 0.0, -1.0),        # rod axis parallel to the target
    "corner": (1.0, 1.0, 1.0),       # cube body diagonal normal to the target
}


def n_contacts(grain: str, pose: str) -> int:
    """sub-particles touching the target at once in a pose."""
    return {("rod3", "flat"): 3, ("cube8", "face"): 4}.get((grain, pose), 1)


def build_packing(case: Case, m: Model) -> Packing:
    v = m.v0 * case.speed_fraction
    gap = (LEAD_STEPS + case.onset_phase) * v * m.dt
    r = m.d_p / 2.0
    if case.scene == "pair":
        a = single_grain("sphere", m.d_p, m.rho_p, (-(r + gap / 2), 0, 0), (1, 0, 0, 0),
                         (v / 2, 0, 0))
        b = single_grain("sphere", m.d_p, m.rho_p, (r + gap / 2, 0, 0), (1, 0, 0, 0),
                         (-v / 2, 0, 0))
        return concat([a, b])
    q = quat_between(POSE_AXIS[case.pose], (0, 0, -1))
    lowest = -vec.rotate(body_offsets(case.grain, m.d_p), quat_to_matrix(q))[:, 2].min()
    th = math.radians(case.angle)
    vel = (v * math.sin(th), 0.0, -v * math.cos(th))
    return single_grain(case.grain, m.d_p, m.rho_p, (0, 0, lowest + r + gap * math.cos(th)), q,
                        vel)


def n_steps(case: Case, m: Model) -> int:
    kind = "grain" if case.scene == "pair" else "target"
    # a grain's contact lasts longer than a sub-particle's (larger mass on the same spring)
    mass = m.n_sub * m.m_p / n_contacts(case.grain, case.pose) if case.family == "grain" else \
        m.m_eff(kind)
    t_c = cl.contact_time(0.0, m.Kn, mass, False)
    return int(LEAD_STEPS + math.ceil(1.6 * t_c / m.dt)) + 5


# ------------------------------------------------------------------------------------------
# analytic values
# ------------------------------------------------------------------------------------------
def analytic(case: Case, m: Model, code: str) -> Dict[str, float]:
    if case.family in ("normal", "phase"):
        kind = "grain" if case.scene == "pair" else "target"
        return {"restitution": m.restitution(kind), "contact_time": m.contact_time(kind)}
    if case.family == "grain":
        # k sub-particles on the target move as one body of mass n m_p on k springs Kn and k
        # dashpots of the sub-particle coefficient: zeta = k c / (2 sqrt(k Kn n m_p))
        k, M = n_contacts(case.grain, case.pose), m.n_sub * m.m_p
        zeta = k * m.damping_coefficient("target") / (2.0 * math.sqrt(k * m.Kn * M))
        return {"restitution": cl.restitution(zeta, m.clipped),
                "contact_time": cl.contact_time(zeta, k * m.Kn, M, m.clipped)}
    v = m.v0 * case.speed_fraction
    th = math.radians(case.angle)
    r = m.d_p / 2.0
    ref = cl.oblique_wall_impact(v * math.cos(th), v * math.sin(th), Kn=m.Kn, Ks=m.Ks,
                                 c=m.damping_coefficient("target"), mu=m.mu_T, m=m.m_p,
                                 radius=r, inertia=0.4 * m.m_p * r * r, clipped=m.clipped,
                                 lever_kappa=LEVER[code])
    return {"rebound_tangential_velocity": ref["vt_out"],
            "rebound_spin": ref["radius_omega"] / r,
            "_max_overlap_over_radius": ref["max_overlap"] / r}


# ------------------------------------------------------------------------------------------
# analysis of a trajectory (the same for every code)
# ------------------------------------------------------------------------------------------
def measure(case: Case, traj: pd.DataFrame, dt: float) -> Dict[str, float]:
    f = np.sqrt(traj.fx**2 + traj.fy**2 + traj.fz**2).to_numpy()
    if not np.all(np.isfinite(traj.to_numpy())):
        raise codes.CodeError("analysis", f"{case.name}: NaN or infinite values in the trajectory")
    on = np.nonzero(f > 0)[0]
    if len(on) == 0:
        raise codes.CodeError("analysis", f"{case.name}: the bodies never touched")
    if on[-1] == len(f) - 1:
        raise codes.CodeError("analysis", f"{case.name}: still in contact at the end of the run")
    first, last = traj.iloc[0], traj.iloc[-1]
    out = {"contact_time": len(on) * dt}
    if case.scene == "pair":
        out["restitution"] = -(last.vx1 - last.vx0) / (first.vx1 - first.vx0)
    else:
        out["restitution"] = -last.vz0 / first.vz0
    if case.family.startswith("oblique"):
        out["rebound_tangential_velocity"] = float(last.vx0)
        out["rebound_spin"] = float(last.wy0)
    return out


# ------------------------------------------------------------------------------------------
# running the codes
# ------------------------------------------------------------------------------------------
def _case_box(p: Packing):
    """around the bodies, reaching below the target plane z = 0."""
    box = p.box(margin=4 * p.radius.max())
    box[2] = (min(box[2][0], -4 * p.radius.max()), box[2][1])
    return box


def _run_yade(cases, models, work) -> Dict[str, pd.DataFrame]:
    cols = ["description", "packing", "wall", "kn", "ks", "cn", "knW", "ksW", "cnW", "muP",
            "muT", "density", "dt", "nSteps", "outdir"]
    lines = [" ".join(cols)]
    for c in cases:
        m = models[c.name]
        pk = os.path.join(work, c.name + ".packing.csv")
        build_packing(c, m).write(pk)
        v = mapping.yade_values(m)
        row = {"description": c.name, "packing": pk, "wall": int(c.scene == "wall"),
               "dt": repr(m.dt), "nSteps": n_steps(c, m), "outdir": work,
               **{k: repr(v[k]) for k in v}}
        lines.append(" ".join(str(row[k]) for k in cols))
    table = os.path.join(work, "cases.table")
    with open(table, "w") as f:
        f.write("\n".join(lines) + "\n")
    codes.run("yade", ["-n", "-x", os.path.join(codes.YADE_SCRIPTS, "contact_cases.py"), table],
              cwd=work, log_path=os.path.join(work, "yade.log"))
    return {c.name: pd.read_csv(os.path.join(work, c.name + ".traj")) for c in cases}


def _deck_run(code, deck, c, m, work, style, var_map):
    p = build_packing(c, m)
    data = os.path.join(work, c.name + ".data")
    # LIGGGHTS' primitive wall is atom type 2; LAMMPS' wall is a fix and needs no type
    p.write_lammps_data(data, _case_box(p), style=style, ntypes=2 if code == "liggghts" else 1)
    traj = os.path.join(work, c.name + ".traj")
    deck_dir = codes.LIGGGHTS_DECKS if code == "liggghts" else codes.LAMMPS_DECKS
    args = ["-in", os.path.join(deck_dir, deck), "-echo", "none", "-log", "none"]
    extra = {"ghost_cut": repr(float(np.ptp(p.pos, axis=0).max() + 4 * m.d_p))} \
        if code == "lammps" and c.family == "grain" else {}
    args += codes.var_args({"deck_dir": deck_dir, "data": data, "dt": m.dt,
                            "nsteps": n_steps(c, m), "traj": traj, **var_map, **extra})
    codes.run(code, args, cwd=work, log_path=os.path.join(work, c.name + ".log"))
    return pd.read_csv(traj, sep=r"\s+")


def _deck_for(c: Case, code: str):
    if c.scene == "pair":
        return "in.sphere_pair", ("granular" if code == "liggghts" else "sphere")
    if c.family == "grain":
        return "in.grain_wall", ("hybrid granular molecular" if code == "liggghts"
                                 else "hybrid sphere molecular")
    return "in.sphere_wall", ("granular" if code == "liggghts" else "sphere")


def prepare(code: str, base: Model, cases: Optional[List[Case]] = None):
    """validate every case for ``code`` (parameters, step bound, the code's own limits) and
    find the code; raises before anything runs."""
    cases = cases if cases is not None else default_cases()
    models = {c.name: c.model(base) for c in cases}
    for mdl in models.values():
        mapping.for_code(code, mdl)
    codes.executable(code)
    return cases, models


def run_suite(code: str, base: Model, cases: Optional[List[Case]] = None,
              workdir: Optional[str] = None, progress=None) -> dict:
    """run every case in ``code``; the JSON document of ``harness verify``."""
    cases, models = prepare(code, base, cases)
    version = codes.version(code)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix=f"verify-{code}-", dir=workdir) as work:
        if code == "yade":
            trajs = _run_yade(cases, models, work)
        else:
            trajs = {}
            for i, c in enumerate(cases):
                deck, style = _deck_for(c, code)
                var_map = mapping.for_code(code, models[c.name])
                trajs[c.name] = _deck_run(code, deck, c, models[c.name], work, style, var_map)
                if progress:
                    progress(f"{code}: {i + 1}/{len(cases)} {c.name}")
        tests = []
        for c in cases:
            m = models[c.name]
            try:
                meas = measure(c, trajs[c.name], m.dt)
            except codes.CodeError as exc:  # a NaN or a lost contact: show the code's log
                log = os.path.join(work, "yade.log" if code == "yade" else c.name + ".log")
                raise codes.CodeError(code, exc.what, open(log).read()) from None
            ana = analytic(c, m, code)
            extra = {k[1:]: ana.pop(k) for k in list(ana) if k.startswith("_")}
            for q, a in ana.items():
                tests.append({**_record(c, m, q, meas[q], a), **extra})
    return check({"code": code, "code_version": version, "parameters": base.record(),
                  "lever_kappa": LEVER[code], "wall_s": time.perf_counter() - t0,
                  "tests": tests})


# scale of each quantity, for relative errors of quantities whose analytic value is zero
def _scale(case: Case, m: Model, q: str) -> float:
    v = m.v0 * case.speed_fraction
    return {"rebound_tangential_velocity": v, "rebound_spin": v / (m.d_p / 2.0)}.get(q, 0.0)


def _record(c: Case, m: Model, q: str, meas: float, ana: float) -> dict:
    err = abs(meas - ana)
    scale = _scale(c, m, q)
    if abs(ana) > 1e-6 * scale and ana != 0.0:
        rel, basis = err / abs(ana), "analytic"
    else:
        rel, basis = err / scale, "scale"
    return {"name": c.name, "family": c.family, "scene": c.scene, "grain": c.grain,
            "pose": c.pose, "e": m.e, "mu_T": m.mu_T, "angle_deg": c.angle,
            "impact_speed": m.v0 * c.speed_fraction, "normal_force": m.options["normal_force"],
            "quantity": q, "measured": float(meas),
            "analytic": float(ana), "rel_error": float(rel), "error_basis": basis,
            "dt_over_te": m.dt_over_te, "dt": m.dt}


CODES_ORDER = ("yade", "liggghts", "lammps")


def cross_code(docs: List[dict]) -> List[dict]:
    """the codes' records against each other (verification_checks.cross_code)"""
    return _checks.cross_code(docs, LEVER, CODES_ORDER)
