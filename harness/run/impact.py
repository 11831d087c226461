"""One slug impact in one code (the paper's section 3): the case is validated, its scene prepared
once (run/scene.py), handed to the code's runner (run/runners.py: the same record from every
code), and judged by the shared momentum balance and run watch (run/watch.py); the summary
carries the momenta (run/impulse.py) and the run's provenance."""
from __future__ import annotations

import math
import os
import re
import shutil
import tempfile
import time

import numpy as np
import pandas as pd

from . import codes
from ..io import atomic_write, write_gz, write_json
from ..model import vec
from ..model.measured_limits import psi_biased
from . import energy, impulse
from .runners import IMP_TOL, RUNNERS, TUNING, V_TOL, Run, Setup, tuning_values
from .scene import SNAP_DTBAR, contact_time, frame, prepare, read_snapshots, target_size
from .watch import tail_of, verdict, watch_run

# bump when the scenes (this module's physics, not its output format) change: cached runs in
# results/runs are then run again (harness/studies/sweep.py)
SCENE_VERSION = 2   # 2: the end test is an impulse threshold, not an exactly unloaded target
CHUNK_TE = 50.0         # the end test (runners.V_TOL, IMP_TOL) over chunks of CHUNK_TE contact times (500 steps at the paper's t_e/10): a
                        # physical time, so that the end test, and the tail window below, are
                        # the same at every time step (a fixed step count made them 16x longer
                        # at t_e/5 than at t_e/80)


def chunk_steps(m) -> int:
    """steps per end-test chunk for the model's time step (CHUNK_TE contact times)"""
    return max(1, int(round(CHUNK_TE / m.dt_over_te)))


def validate_case(code: str, grain: str, alpha: float, m, slug: bool = True) -> dict:
    """every check a case passes before any code runs (ParameterError names what is wrong);
    slug: the case runs a slug (False: one given grain), for the cases measured unstable in
    slugs (params.measured_unstable). Returns the model in the code's terms, computed once:
    {"contact": the contact law's values, "bond": the connectors' (bonded grains)}"""
    from ..model import mapping
    from ..model.params import LAMMPS_BOND_DEFAULT, ParameterError, measured_unstable
    if m.grain != grain:
        # the model's sub-particle size, mass and time step are the grain's (section 2.1)
        raise ParameterError(f"parameter grain: the model is for {m.grain!r}, the case for "
                             f"{grain!r} (make_model(grain=...))")
    if code == "liggghts-ms" and grain == "sphere":
        raise ParameterError("parameter grain: sphere is not allowed with code liggghts-ms "
                             "(multisphere bodies are for rods and cubes; allowed: rod2, rod3, "
                             "rod4, cube8)")
    if m.bonded and code not in ("yade", "lammps", "liggghts"):
        raise ParameterError(f"parameter grain: {grain} (connectors) runs with code yade, "
                             f"lammps or liggghts (its bond package), not {code}")
    if m.bonded and m.options.get("bond_yield") == "fibre" and code != "lammps":
        raise ParameterError(f"option bond_yield = fibre runs in code lammps (the beam/plastic "
                             f"plugin), not {code}: YADE's and LIGGGHTS' connectors yield per "
                             f"mode (bond_yield = hinge)")
    if abs(m.alpha - alpha) > 1e-12:   # the summary's parameters must describe the scene
        raise ParameterError(f"parameter alpha: the model has {m.alpha:g} deg, the case "
                             f"{alpha:g} deg (make_model(alpha=...))")
    mapped = {"contact": {}, "bond": {}}
    if code == "yade":
        mapped["contact"] = mapping.yade_values(m)
        if m.bonded:
            mapped["bond"] = mapping.yade_bond_values(m)
            if m.options["lammps_bond"] != LAMMPS_BOND_DEFAULT[m.options["bond_failure"]]:
                raise ParameterError(f"option lammps_bond = {m.options['lammps_bond']} chooses "
                                     "LAMMPS' bond style; code yade has one connector law "
                                     "(allowed for yade: leave lammps_bond out)")
    elif code == "lammps":
        mapped = {"contact": mapping.lammps_vars(m),
                  "bond": mapping.lammps_bond_vars(m) if m.bonded else {}}
    elif code == "liggghts" and m.bonded:
        mapped = {"contact": mapping.liggghts_vars(m), "bond": mapping.liggghts_bond_vars(m)}
        if m.options["lammps_bond"] != LAMMPS_BOND_DEFAULT[m.options["bond_failure"]]:
            raise ParameterError(f"option lammps_bond = {m.options['lammps_bond']} chooses "
                                 "LAMMPS' bond style; code liggghts has one connector law "
                                 "(allowed for liggghts: leave lammps_bond out)")
    else:
        mapped["contact"] = mapping.liggghts_vars(m)
    why = measured_unstable(code, m, slug)
    if why:
        raise ParameterError(why)
    return mapped


def fracture_summary(p, bond_state: pd.DataFrame) -> dict:
    """psi, the fraction of fragmented grains (section 4.2: a rod with at least one connector
    failed, a cube with all four beams failed; both are 'the grain is in more than one piece'),
    from the connectors' state at the end of the run (rows in packing.bonds order)."""
    from ..model import bonds
    if len(bond_state) != len(p.bonds) or not (
            (bond_state[["i", "j"]].to_numpy() == p.bonds[:, :2]).all()):
        raise ValueError("the code's bond state does not list the packing's connectors in order")
    intact = bond_state.intact.to_numpy().astype(bool)
    pieces = bonds.fragment_counts(p, intact)
    out = {"n_bonds_initial": int(len(p.bonds)),
           "n_bonds_breakable": int(p.bonds[:, 2].sum()),
           "n_bonds_broken": int((~intact).sum()),
           "psi": float((pieces > 1).mean()),
           "fragments_per_grain": {str(k): int(v) for k, v in
                                   zip(*np.unique(pieces, return_counts=True))}}
    if "u_p_over_L" in bond_state:
        live = bond_state[intact & (bond_state.breakable == 1)]
        out["max_plastic_rotation"] = float(live.theta_p.max()) if len(live) else 0.0
    return out


def run_case(code: str, grain: str, alpha: float, scale: str, model, out_dir: str,
             max_time_over_L: float = 4.0, snap_tbar=(), extra=None, packing=None,
             np=None, tuning=None, yade_wrapper=None, keep=()) -> dict:
    """run one impact; write out_dir/summary.json and out_dir/forces.csv (and, for each
    normalised time in snap_tbar, out_dir/snap_<tbar>.csv); return the summary. A code that
    crashes gives a summary with status 'failed', the reason and the tail of its log.
    np: MPI ranks (LIGGGHTS, LAMMPS) or threads (YADE); default $DEM_NP or 1.
    yade_wrapper: experiments only (harness/studies/experiments.py): a script in yade_scripts/ that
    changes the scene for this run and then runs it (recorded in the summary).
    keep: experiments only: names of the code's own files in its work folder (a YADE case's
    case.bonds.csv, a LAMMPS deck's bonds.dump) copied into out_dir."""
    np_ = codes.ranks(np)     # refused before anything runs
    tune = tuning_values(tuning, code, grain)
    extra = {**(extra or {}), "tuning": tune}     # provenance: how contacts were found
    if yade_wrapper:
        if code != "yade" or tune["verlet_dist"] != TUNING["verlet_dist"][0]:
            raise ValueError("yade_wrapper: YADE runs only, without tuning")
        extra = {**(extra or {}), "yade_wrapper": yade_wrapper}
    try:
        return _run_case(code, grain, alpha, scale, model, out_dir, max_time_over_L,
                         snap_tbar, extra, packing, np_, tune, yade_wrapper, keep)
    except codes.CodeError as exc:
        status, reason = "failed", str(exc).splitlines()[0]
        if code in ("lammps", "liggghts") and re.search(r"Bond atoms \d+ \d+ missing",
                                                        exc.log_tail or ""):
            # the box leaves a sphere a chunk's flight at 2 v0: one that outran it gained
            # energy, and LAMMPS aborts on a live bond whose sphere is gone
            status, reason = "unstable", ("a bonded sphere left the box within one chunk, "
                                          f"faster than 2 v0 ({code} aborted: bond atoms "
                                          "missing): the run blew up")
        s = {"code": code, "grain": grain, "alpha_deg": alpha, "scale": scale,
             "seed": model.seed, "parameters": model.record(code), "status": status,
             "reason": reason, "log_tail": exc.log_tail, **(extra or {})}
        os.makedirs(out_dir, exist_ok=True)
        write_json(os.path.join(out_dir, "summary.json"), s)
        return s



def setup(code, grain, alpha, scale, m, work, packing, max_time_over_L, snap_tbar, np_, tune,
          yade_wrapper, mapped):
    """(the case's scene, once, for whichever code runs it; the packing's source path)"""
    spec, src, p, stl, box = prepare(grain, alpha, scale, m, work, packing)
    n, _ = frame(alpha)
    _, Lt = target_size(alpha)
    # a bound, not the end (the codes end the run when nothing approaches the target)
    t_max = max_time_over_L * (spec.slug_L + Lt / 2) / m.v0
    chunk = chunk_steps(m)
    t_c = contact_time(alpha, m.v0, 2 * p.radius[0])
    snap_every = int(round(SNAP_DTBAR * spec.slug_L / m.v0 / m.dt)) if snap_tbar else 0
    # YADE writes only the steps of LIGGGHTS' dumps nearest the times asked for
    snap_steps = sorted({snap_every * int(round((t_c + tb * spec.slug_L / m.v0) / m.dt
                                                / snap_every)) for tb in snap_tbar})
    s = Setup(code=code, grain=grain, alpha=alpha, m=m, spec=spec, p=p, stl=stl, box=box,
              work=work, I0=float(p.masses.sum()) * m.v0, chunk=chunk,
              max_chunks=int(math.ceil(t_max / (m.dt * chunk))),
              # the slug's tail reaches the target plane by then (its far end, at v0)
              t_tail=float((p.pos @ n).max() / n[2] / m.v0 + 2 * spec.slug_D / m.v0),
              snap_every=snap_every, snap_steps=snap_steps, np_=np_, tune=tune,
              yade_wrapper=yade_wrapper, mapped=mapped)
    return s, src


def balance_error(code: str, r: Run, dt: float) -> float:
    """|target impulse up to step_b + the slug's momentum change| / I0 (step_b: the end, or
    the last check with every grain in the box)"""
    if r.p_final is None:
        return float("nan")
    F = impulse.target_force(r.forces)[r.forces.step.to_numpy() <= r.step_b]
    imp = F.sum(axis=0) * dt
    if code != "yade" and len(F):
        # velocity Verlet: full-step velocities carry only half of the last step's force
        # (YADE's leap-frog velocities are half-step ones and carry all of it)
        imp -= 0.5 * F[-1] * dt
    return float(np.linalg.norm(imp + (r.p_final - np.array([0.0, 0.0, -r.I0])))) / r.I0


def _run_case(code, grain, alpha, scale, model, out_dir, max_time_over_L, snap_tbar, extra,
              packing=None, np_=1, tune=None, yade_wrapper=None, keep=()):
    tune = tune or tuning_values()
    t_case = time.perf_counter()
    m = model
    mapped = validate_case(code, grain, alpha, m, slug=packing is None or packing.n_grains > 1)
    with tempfile.TemporaryDirectory(prefix=f"impact-{code}-") as work:
        s, src = setup(code, grain, alpha, scale, m, work, packing, max_time_over_L,
                       snap_tbar, np_, tune, yade_wrapper, mapped)
        t0 = time.perf_counter()
        r = RUNNERS[code](s)
        wall = time.perf_counter() - t0
        snaps = read_snapshots(code, work) if s.snap_every else {}
        log_tail = "\n".join(r.res.log.strip().splitlines()[-15:])
        if keep:
            os.makedirs(out_dir, exist_ok=True)
            for name in keep:
                shutil.copyfile(os.path.join(work, name), os.path.join(out_dir, name))
    dt, f = m.dt, r.forces
    balance = balance_error(code, r, dt)
    watch = watch_run(code, f, m.d_p, r.watch)
    tail = tail_of(r, s.chunk, dt)
    status, reason, tol_overlap = verdict(m, r, watch, tail, balance)
    summary = {
        "code": code, "code_version": r.version, "binary": r.res.binary,
        "machine": codes.machine(), "derivation": vec.DERIVATION, "grain": grain, "alpha_deg": alpha,
        "scale": scale, "parameters": m.record(code), "seed": s.spec.seed, "packing": src,
        "packing_key": s.spec.key(), "dt": dt, "dt_over_te": m.dt_over_te,
        "steps": int(f.step.max()), "n_grains": r.n_atoms // (s.p.n_sub // s.p.n_grains),
        "n_subparticles": r.n_atoms,
        "I0": r.I0, "t_contact": contact_time(alpha, m.v0, 2 * s.p.radius[0]), "wall_s": wall,
        "cpu_s": r.res.cpu_s, **({"code_timers_s": r.timers} if r.timers else {}),
        "ranks": 1 if code == "liggghts-ms" else np_,
        "max_rss_mb": r.res.max_rss_mb, "scene_version": SCENE_VERSION,
        "end_test": {"v_tol_over_v0": V_TOL, "impulse_tol_over_I0": IMP_TOL,
                     "chunk_steps": s.chunk, "t_tail": r.t_tail,
                     "ended_by": "the end test" if r.finished else
                     "the time bound, momentum converged" if tail["converged"] else
                     "the time bound", "last_chunks_impulse_over_I0": tail["impulse_over_I0"]},
        "status": status, "reason": reason,
        "momentum_balance_error": balance, "momentum_balance_step": r.step_b, **watch,
        "watch": {"every_steps": r.watch_every, "overlap_tol_over_dp": tol_overlap},
        "IT_error_if_logged_every_k_steps": impulse.sampling_errors(f, dt),
        "subparticles_left_box": r.n_atoms - r.n_final,
        **impulse.momenta(f, dt, r.I0), **(extra or {}),
    }
    if m.bonded:
        summary.update(fracture_summary(s.p, r.bond_state))
        bias = psi_biased(code, m, slug=s.p.n_grains > 1)
        if bias:
            summary["psi_biased"] = bias
        if m.options["bond_failure"] == "plastic":
            # the largest psi the slug's kinetic energy can pay for (bonds.energy_bound): a
            # run above it made energy, and is no result
            from ..model.bonds import energy_bound
            summary["energy_bound"] = energy_bound(m)
            if summary["psi"] > summary["energy_bound"]["psi_max"] * (1 + 1e-9) \
                    and summary["status"] == "ok":
                summary["status"] = "unstable"
                summary["reason"] = (f"psi = {summary['psi']:.4g} exceeds the "
                                     f"{summary['energy_bound']['psi_max']:.4g} the slug's "
                                     "kinetic energy can pay for (bonds.energy_bound)")
    summary.update(r.summary)
    if m.bonded and summary.get("energy_budget") is None and code in energy.NOT_MEASURED:
        summary["energy_budget_not_measured"] = energy.NOT_MEASURED[code]
    if m.bonded and summary["status"] == "ok":   # an energy budget that stays open (run/energy.py)
        status, why = energy.verdict(summary.get("energy_budget"))
        if status:
            summary["status"], summary["reason"] = status, why
    if summary["status"] != "ok" or yade_wrapper:   # a wrapper reports at its log's end
        summary["log_tail"] = log_tail
    os.makedirs(out_dir, exist_ok=True)
    if snaps:
        summary["snapshots"] = write_snapshots(out_dir, snaps, snap_tbar, s, m)
    atomic_write(os.path.join(out_dir, "forces.csv"),
                 impulse.time_series(f, dt, r.I0).to_csv(index=False))
    # the cost outside the solver: packing I/O, templating, parsing, writing (benchmarks)
    summary["solver_s"] = r.res.wall_s
    summary["harness_s"] = time.perf_counter() - t_case - r.res.wall_s
    write_json(os.path.join(out_dir, "summary.json"), summary)
    return summary


def write_snapshots(out_dir, snaps, snap_tbar, s: Setup, m) -> list:
    """out_dir/snap_<tbar>.csv.gz: the dumped step nearest each normalised time asked for"""
    t_ref = s.spec.slug_L / m.v0
    t_c = contact_time(s.alpha, m.v0, 2 * s.p.radius[0])
    steps = np.array(sorted(snaps))
    tbars = (steps * m.dt - t_c) / t_ref
    out = []
    for want in snap_tbar:
        k = int(np.argmin(np.abs(tbars - want)))
        name = f"snap_{want:.2f}.csv.gz"
        df = snaps[steps[k]]
        df.insert(0, "tbar", tbars[k])
        write_gz(os.path.join(out_dir, name), df.to_csv(index=False, float_format="%.6g"))
        out.append({"tbar_asked": want, "tbar": float(tbars[k]), "step": int(steps[k]),
                    "file": name})
    return out
