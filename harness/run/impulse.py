"""The transmitted momenta of a run, from the per-step forces of the two target halves.

Normalised by I0 = m_slug v0 and signed as in the paper (I_T^z > 0 along the slug's travel,
I_T^y > 0 in the frictionless inclined case of eq. 3.4):
    I_T^z = -int F_z dt,  I_T^y = -int F_y dt  (F: force of the grains on the target),
    I_T = sqrt(I_T^z^2 + I_T^y^2),  J_T^y = int |F_y^b| + |F_y^u| dt.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd


def target_force(forces: pd.DataFrame) -> np.ndarray:
    """(steps, 3): the force of the grains on the whole target (both halves), per step."""
    return np.column_stack([forces.fbx + forces.fux, forces.fby + forces.fuy,
                            forces.fbz + forces.fuz])


def momenta(forces: pd.DataFrame, dt: float, I0: float) -> dict:
    """transmitted momenta from the per-step forces on the two halves."""
    Ix, Iy, Iz = -target_force(forces).sum(axis=0) * dt
    J = (forces.fby.abs() + forces.fuy.abs()).sum() * dt
    return {"IT_z_over_I0": Iz / I0, "IT_y_over_I0": Iy / I0,
            "IT_over_I0": math.hypot(Iz, Iy) / I0, "JT_y_over_I0": J / I0,
            "IT_x_over_I0": Ix / I0}


LOG_EVERY = (2, 5, 10, 50, 100)


def sampling_errors(forces: pd.DataFrame, dt: float) -> dict:
    """what a coarser force log would have cost: I_T from the instantaneous force sampled every
    k steps (held for k dt), relative to the every-step sum, for each k of LOG_EVERY."""
    _, fy, fz = target_force(forces).T
    exact = math.hypot(fz.sum(), fy.sum()) * dt
    out = {}
    for k in LOG_EVERY:
        I = math.hypot(fz[k - 1::k].sum(), fy[k - 1::k].sum()) * k * dt
        out[str(k)] = abs(I / exact - 1) if exact else float("nan")
    return out


def time_series(forces: pd.DataFrame, dt: float, I0: float, max_rows: int = 1000) -> pd.DataFrame:
    """i_T^z(t), i_T^y(t) normalised, and the forces on the target (the grains' on it, N),
    at most max_rows rows: the momenta are exact at each row, the forces are means over the
    steps since the previous row (the momenta themselves integrate every step)."""
    stride = max(1, int(math.ceil(len(forces) / max_rows)))
    _, fy, fz = target_force(forces).T
    iz, iy = -np.cumsum(fz) * dt / I0, -np.cumsum(fy) * dt / I0
    keep = np.arange(stride - 1, len(forces), stride)
    if len(forces) and keep[-1] != len(forces) - 1:
        keep = np.append(keep, len(forces) - 1)
    edges = np.concatenate([[0], keep + 1])
    mean = lambda a: np.add.reduceat(a, edges[:-1]) / np.diff(edges)  # noqa: E731
    return pd.DataFrame({"t": forces.step.to_numpy()[keep] * dt, "iTz_over_I0": iz[keep],
                         "iTy_over_I0": iy[keep], "Fz": mean(fz), "Fy": mean(fy)})
