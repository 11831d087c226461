"""The run watch: a run is a result only when it stayed stable (no energy gain, no deep target
overlap, a closed momentum balance); the indicators of one run from its logs."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .impulse import target_force

TAIL_CHUNKS = 10        # cut by the time bound: still a result if the last TAIL_CHUNKS chunks
TAIL_TOL = 1e-3         # took below TAIL_TOL I0 together

# the run watch: a stable run of this dissipative scene never gains kinetic energy; overlaps
# are 10-15% of d_p at 100 m/s, and near the radius the linear law is meaningless; the momentum
# balance closes to 1e-5 I0 (LIGGGHTS) and 1e-15 (YADE) when stable
KE_TOL = 0.01
OVERLAP_TOL = 0.4       # of d_p: 80% of the radius (YADE's facet contact ends at the radius)
BALANCE_TOL = 1e-3
# LIGGGHTS and YADE read their watch every WATCH_TE contact times, not every step (LIGGGHTS'
# reductions over all atoms cost 24-29% of a run, YADE's Python a share of its 13-16%). An energy gain only grows, so a sample sees it; an overlap
# peaks once per contact, so the sample nearest the peak of a contact lasting T sees at least
# cos(pi dt_w / 2T) of it (a half sine): the overlap bound is tightened by that factor, and a
# run that overlapped the target by more than OVERLAP_TOL d_p at any step is still flagged.
WATCH_TE = 0.5


def watch_steps(m) -> int:
    """steps between two readings of the run watch at the model's time step"""
    return max(1, int(round(WATCH_TE / m.dt_over_te)))


def overlap_tol(m, every: int) -> float:
    """the bound on the sampled overlap (in d_p) that keeps OVERLAP_TOL on the true one"""
    T = m.contact_time("target")
    return OVERLAP_TOL * math.cos(min(math.pi / 2, math.pi * every * m.dt / (2 * T)))


def watch_run(code: str, forces: pd.DataFrame, d_p: float, watch: pd.DataFrame = None) -> dict:
    """the instability indicators of one run from its log (``watch``: the sampled watch of
    LIGGGHTS and YADE, else LAMMPS' per-step force log): the largest kinetic energy over the first reading's
    (the atoms' for LIGGGHTS: the same ratio for rigid bodies), and the deepest sub-particle
    overlap with the target over d_p."""
    w = forces if watch is None else watch
    ke = w.ke.to_numpy()
    if code != "yade":
        overlap = max(0.0, -float(w.gapmin.min()))
    else:
        overlap = float(w.overlap.max())
    ke0 = ke[0] if len(ke) and ke[0] > 0 else float("nan")
    return {"ke_max_over_ke0": float(np.max(ke) / ke0) if len(ke) else float("nan"),
            "max_target_overlap_over_dp": overlap / d_p}


def verdict(m, r, watch: dict, tail: dict, balance: float):
    """(status, reason, the overlap bound used) of a run: a NaN, an energy gain, a deep target
    overlap or an open momentum balance make it unstable; an impact that did not end and whose
    momentum had not stopped changing makes it failed"""
    tol_overlap = OVERLAP_TOL if r.watch is None else overlap_tol(m, r.watch_every)
    finite = np.all(np.isfinite(r.forces.to_numpy())) and (
        r.watch is None or np.all(np.isfinite(r.watch.to_numpy())))
    if not finite:
        return "unstable", "NaN in the target force or the kinetic energy", tol_overlap
    if watch["ke_max_over_ke0"] > 1 + KE_TOL:
        return "unstable", (f"kinetic energy rose to {watch['ke_max_over_ke0']:.4f} of its "
                            f"initial value (allowed 1 + {KE_TOL:g})"), tol_overlap
    if watch["max_target_overlap_over_dp"] > tol_overlap:
        return "unstable", (f"a sub-particle overlapped the target by "
                            f"{watch['max_target_overlap_over_dp']:.2f} d_p (allowed "
                            f"{tol_overlap:.3g} d_p: the linear law means nothing beyond "
                            f"{OVERLAP_TOL:g} d_p)"), tol_overlap
    if not r.finished and not tail["converged"]:
        return "failed", (f"the impact did not end within the time bound and the target took "
                          f"{tail['impulse_over_I0']:.1e} I0 over its last {TAIL_CHUNKS} chunks "
                          f"(a result needs below {TAIL_TOL:g})"), tol_overlap
    if not balance <= BALANCE_TOL:
        return "unstable", (f"target impulse and slug momentum change differ by "
                            f"{balance:.2e} I0 (allowed {BALANCE_TOL:g})"), tol_overlap
    return "ok", "", tol_overlap


def tail_of(r, chunk: int, dt: float) -> dict:
    """a run cut by the time bound still counts when the transmitted momentum has stopped
    changing: grains rebounding into the incoming slug keep touching the target with small
    impulses for a long time at study scale and beyond (measured: 0.3% of I0 over 1.2 ms)"""
    f = r.forces
    last = f.step.to_numpy() > f.step.max() - TAIL_CHUNKS * chunk
    tail_I = float(np.linalg.norm(target_force(f)[last].sum(axis=0))) * dt / r.I0
    return {"converged": bool(tail_I <= TAIL_TOL), "impulse_over_I0": tail_I}
