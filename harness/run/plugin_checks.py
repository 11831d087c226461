"""The plugin's check decks (lammps_decks/in.plugin_*) with the values the checks give them:
tests/test_plugin.py asserts on their outputs, harness/studies/hand_runs.py runs each by hand
with the same values. Each function runs its deck in ``work`` and returns the output's path."""
from __future__ import annotations

import math
import os

from . import codes
from .plugin import SPRINGS, bond_values, run_deck


def rod(m, amp: float, nsteps: int, work: str, every: int = 1) -> str:
    """in.plugin_rod: a free rod of three spheres, elastic connectors, vibrating in bending
    (end spheres spun at amp sqrt(2 k_b / I_p)): step, energies and rotations every step"""
    v = bond_values(m)
    out = os.path.join(work, "energy.txt")
    run_deck("in.plugin_rod", {"d_p": m.d_p, "density": m.rho_p, "dt": m.dt, "nsteps": nsteps,
                               "amp": amp, "every": every, "out": out,
                               **{k: v[k] for k in SPRINGS}}, work)
    return out


def cantilever(m, mode: str, amp: float, nload: int, path: str, work: str,
               yield_: str = "hinge", bond_model=None) -> str:
    """in.plugin_cantilever: one connector, sphere 1 held, sphere 2 moved along ``path`` (up,
    cycle) to amp in nload increments in one mode (pull, bend, twist); bond_model: the model
    whose connector it is (default m)"""
    out = os.path.join(work, f"{mode}_{path}.txt")
    run_deck("in.plugin_cantilever", {
        "d_p": m.d_p, "density": m.rho_p, "mode": mode, "amp": amp, "nload": nload,
        "path": path, "out": out, "yield": yield_, **bond_values(bond_model or m)}, work)
    return out


def restart(m, stage: str, work: str, nsteps: int = 3000):
    """in.plugin_restart, one stage (straight: 2 nsteps in one run; first: nsteps and the
    restart file; second: nsteps more from it): the final dump's path and the run"""
    final = os.path.join(work, f"{stage}.dump")
    res = run_deck("in.plugin_restart", {
        "d_p": m.d_p, "density": m.rho_p, "dt": m.dt, "nsteps": nsteps,
        "restart": os.path.join(work, "rod.restart"), "stage": stage, "final": final,
        **bond_values(m)}, work)
    return final, res


def contact(m, work: str, v: float = 1.0, spin: bool = True, yield_: str | None = None,
            lj12: float | None = None, n_contact_times: float = 3.0) -> str:
    """in.plugin_contact: two bonded spheres approaching at v each, sphere 2 spun at a
    quarter of the bending frequency (spin False: not spun, the pair crushed head-on), for
    three undamped contact times; yield_ and lj12 (the contact beside the connector: 1) the
    model's unless given (a combination the model refuses, to show why)"""
    I_p = m.m_p * m.d_p ** 2 / 10
    w_b = math.sqrt(2 * m.beam.k_bend / I_p)
    t_c = math.pi / math.sqrt(m.Kn / (m.m_p / 2))
    out = os.path.join(work, "contact.txt")
    run_deck("in.plugin_contact", {
        "d_p": m.d_p, "density": m.rho_p, "dt": m.dt,
        "nsteps": int(n_contact_times * t_c / m.dt), "v": v,
        "spin": 0.25 * w_b if spin else 0.0, "kn": m.Kn, "out": out,
        "yield": yield_ or m.options["bond_yield"],
        "lj12": (1.0 if m.options["bond_contact"] == "sum" else 0.0) if lj12 is None else lj12,
        **bond_values(m)}, work)
    return out


def energy(m, budget: int, work: str, ranks: int = 1) -> str:
    """in.plugin_energy: spinning spheres colliding and sliding on the plate, a connector that
    yields and breaks, with (budget 1) or without (0) fix contact/energy; ranks: MPI ranks"""
    from ..model import mapping
    out = os.path.join(work, f"energy{budget}.txt")
    run_deck("in.plugin_energy", {
        "deck_dir": codes.LAMMPS_DECKS, "d_p": m.d_p, "density": m.rho_p, "dt": m.dt,
        "nsteps": 3 * math.ceil(1.2e-3 / m.dt / 3), "budget": budget, "out": out,
        **bond_values(m), **mapping.lammps_vars(m)}, work, ranks=ranks)
    return out
