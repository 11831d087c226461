"""Checks of the connector on its own, in each code: the stiffness of an intact connector read
back from the vibration of a free bonded pair (axial omega^2 = 2 k_a/m, bending 2 k_b/I_p,
twist 2 k_t/I_p, chord shear k_s (2/m + L^2/(2 I_p)), I_p = m d_p^2/10) against the beam
formulas of harness/model/bonds.py.

    python -m harness bond-checks [--grain rod3-bonded]
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
import tempfile

import numpy as np
import pandas as pd

from ..run import codes
from ..model import mapping
from ..model.params import make_model

MODES = ("axial", "bending", "twist", "shear")
STEPS_PER_PERIOD = 400
PERIODS = 4


def expected_omega(m, mode: str) -> float:
    """the beam's angular frequency of one mode of a free pair of sub-particles"""
    b = m.beam
    I_p = m.m_p * m.d_p ** 2 / 10.0
    if mode == "shear":
        return math.sqrt(b.k_shear * (2.0 / m.m_p + b.L ** 2 / (2.0 * I_p)))
    k, mass = {"axial": (b.k_axial, m.m_p), "bending": (b.k_bend, I_p),
               "twist": (b.k_twist, I_p)}[mode]
    return math.sqrt(2.0 * k / mass)


def _period(t: np.ndarray, y: np.ndarray) -> float:
    """mean period from the upward zero crossings of y - mean(y), linearly interpolated"""
    y = y - y.mean()
    k = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    tc = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
    if len(tc) < 2:
        raise RuntimeError("fewer than two periods in the record")
    return float((tc[-1] - tc[0]) / (len(tc) - 1))


def pair_timing(m, mode: str, steps_per_period: int = STEPS_PER_PERIOD,
                periods: int = PERIODS):
    """(omega of the beam's mode, a step resolving it, the steps of the record)"""
    w0 = expected_omega(m, mode)
    return w0, 2 * math.pi / w0 / steps_per_period, steps_per_period * periods + 10


def read_back(m, mode: str, path: str, dt: float, w0: float) -> dict:
    """the spring of one mode from a free pair's record (step, separation, spin_x, spin_y,
    vrel_y), the integrator's dispersion removed: central differences oscillate at W with
    sin(W dt/2) = w dt/2 (W above w by (w dt)^2/24)"""
    b = m.beam
    d = pd.read_csv(path, sep=r"[,\s]+", engine="python")
    y = {"axial": d.separation, "bending": d.spin_y, "twist": d.spin_x,
         "shear": d.vrel_y}[mode].to_numpy()
    w = 2 * math.pi / _period(d.step.to_numpy() * dt, y)
    w_exact = 2 / dt * math.sin(w * dt / 2)
    k_beam = {"axial": b.k_axial, "bending": b.k_bend, "twist": b.k_twist,
              "shear": b.k_shear}[mode]
    return {"mode": mode, "k_beam": k_beam, "k_measured": k_beam * (w_exact / w0) ** 2,
            "rel_error": (w_exact / w0) ** 2 - 1}


# the load at which each code's brittle connector fails in pure tension and pure bending:
# the axial force N_y in every code; the bending moment M_p in LAMMPS (bpm's rule, as YADE's),
# the first fibre's yield M_e = Y I/r = (3 pi/16) M_p in LIGGGHTS (bond_gran's normal stress)
def breaking_load(code: str, m, mode: str) -> float:
    b = m.beam
    if mode == "axial":
        return b.N_y
    if mode == "bending":
        return b.M_p * (3 * math.pi / 16 if code == "liggghts" else 1.0)
    raise ValueError(f"mode {mode!r}: the break checks are axial, bending")


def pair_breaks(code: str, m, mode: str, load_factor: float) -> bool:
    """a free pair started in one mode so that its first peak load (tension, bending moment)
    is load_factor times the code's breaking load: does the connector break?"""
    w0, dt, nsteps = pair_timing(m, mode)
    k = {"axial": m.beam.k_axial, "bending": m.beam.k_bend}[mode]
    # peak stretch (relative rotation) = relative velocity (spin) amplitude / omega; the decks
    # give a relative velocity amp (axial) and relative spin 2 amp (bending)
    amp = load_factor * breaking_load(code, m, mode) * w0 / k / (1 if mode == "axial" else 2)
    return pair_stiffness(code, m, mode, amp=amp, nsteps=nsteps // PERIODS)["bonds_left"] == 0


def pair_stiffness(code: str, m, mode: str, amp=None, nsteps=None) -> dict:
    """the spring of one mode measured in one code, and the beam formula's value (amp, nsteps:
    another start and length, for the break checks)"""
    w0, dt, n_default = pair_timing(m, mode)
    nsteps = nsteps or n_default
    b = m.beam
    # amplitudes 1e-4 L and 1e-3 rad: linear, and resolved by LAMMPS, whose bending and twist
    # angles come from acos of a quaternion product (below ~1e-7 rad they round to zero)
    if amp is None:
        amp = (1e-4 * m.d_p if mode in ("axial", "shear") else 1e-3) * w0
    with tempfile.TemporaryDirectory(prefix=f"bondpair-{code}-") as work:
        out = os.path.join(work, "pair.csv")
        if code == "yade":
            row = {"description": "pair", "outdir": work, "d_p": m.d_p, "density": m.rho_p,
                   "kaB": b.k_axial, "ksB": b.k_shear, "krB": b.k_bend, "ktB": b.k_twist,
                   "dt": dt, "nsteps": nsteps, "mode": mode, "amp": amp}
            table = os.path.join(work, "pair.table")
            with open(table, "w") as f:
                f.write(" ".join(row) + "\n" + " ".join(
                    x if isinstance(x, str) else repr(float(x)) for x in row.values()) + "\n")
            codes.run("yade", ["-n", "-x", os.path.join(codes.YADE_SCRIPTS, "bond_pair.py"),
                               table], cwd=work, log_path=os.path.join(work, "log"))
        elif code == "lammps":
            lv = mapping.lammps_bond_vars(m)
            log = codes.run("lammps", ["-in", os.path.join(codes.LAMMPS_DECKS, "in.bond_pair"),
                                       "-echo", "none", "-log", "none"] + codes.var_args({
                                           "deck_dir": codes.LAMMPS_DECKS, "d_p": m.d_p,
                                           "density": m.rho_p, "dt": dt,
                                           "nsteps": nsteps, "mode": mode, "amp": amp,
                                           "out": out, "break": lv["break"],
                                           **{k: v for k, v in lv.items()
                                              if k.startswith("b_") and k != "b_intact"}}),
                            cwd=work, log_path=os.path.join(work, "log")).log
        elif code == "liggghts":
            log = _liggghts_pair(m, mode, work, out, dt, nsteps, amp)
        else:
            raise ValueError(f"code {code!r}: allowed yade, lammps, liggghts")
        got = read_back(m, mode, out, dt, w0) if nsteps >= n_default else {"mode": mode}
        if code != "yade":   # the bonds left: the last thermo line (step bonds)
            got["bonds_left"] = int(re.findall(rf"^\s*{nsteps}\s+(\d+)\s*$", log, re.M)[-1])
        if code == "liggghts" and mode == "shear" and "k_measured" in got:
            # bond_gran's shear spring is G A/L (mapping.liggghts_bond_vars), not the B31 chord
            # spring: read back against its own value, the beam's kept beside it
            k_own = m.beam.G * m.beam.A / m.beam.L
            got.update(k_code=k_own, rel_error=got["k_measured"] / k_own - 1)
        return {"code": code, **got}


def _liggghts_pair(m, mode, work, out, dt, nsteps, amp) -> None:
    """the pair in LIGGGHTS_Flexible_Fibers (liggghts_decks/in.bond_pair), its bond read from a
    data file as the slugs' are"""
    from ..slug.packing import Packing
    p = Packing(grain=np.zeros(2, int), pos=np.array([[0.0, 0.0, 0.0], [m.d_p, 0.0, 0.0]]),
                radius=np.full(2, m.d_p / 2), vel=np.zeros((2, 3)), density=m.rho_p,
                shape="pair", meta={}, bonds=np.array([[0, 1, 1]]))
    return _liggghts_bond_deck(m, "in.bond_pair", work, p, "pair.data", dt=dt, nsteps=nsteps,
                               mode=mode, amp=amp, out=out).log


def _liggghts_bond_deck(m, deck: str, work: str, p, data_name: str, omega=None, **values):
    """one of the connector's LIGGGHTS decks (in.bond_pair, in.bond_spin) on the grain ``p``,
    written to a data file in ``work``, with the model's bond and contact values"""
    data = os.path.join(work, data_name)
    p.write_lammps_data(data, [(-0.01, 0.01)] * 3, style="hybrid granular bond/gran", ntypes=2,
                        omega=omega)
    lv = mapping.liggghts_bond_vars(m)
    return codes.run(codes.LIGGGHTS_FF, ["-in", os.path.join(codes.LIGGGHTS_DECKS, deck),
                                         "-echo", "none", "-log", "none"] + codes.var_args({
                                             "deck_dir": codes.LIGGGHTS_DECKS, "data": data,
                                             "ghost_cut": 3 * m.d_p, "d_p": m.d_p, **values,
                                             **{k: v for k, v in lv.items() if k.startswith("b_")},
                                             **mapping.liggghts_vars(m)}),
                     cwd=work, log_path=os.path.join(work, "log"))


# a rigid spin about a generic axis: components along and across every bond (defect 4 of
# docs/bond-mapping.md section 5 needs both), the grain's own orientation
SPIN_AXIS = (1.0, 2.0, 3.0)


def spinning_grain(m, spin: float, steps: int, work: str, every: int = 1000) -> dict:
    """LIGGGHTS' bond_gran on one free grain of the model's connectors (never breaking)
    spinning rigidly at ``spin`` rad/s about SPIN_AXIS (liggghts_decks/in.bond_spin): the
    energy it gains from nowhere over its kinetic energy, at the end and at most, and the
    largest elastic energy its bonds take up (a rigid spin loads them only centripetally)"""
    from ..model.bonds import topology
    from ..model.grains import body_offsets
    from ..model.vec import unit
    from ..slug.packing import Packing
    off = body_offsets(m.shape, m.d_p)
    w = spin * unit(np.array(SPIN_AXIS))
    n = len(off)
    p = Packing(grain=np.zeros(n, int), pos=off, radius=np.full(n, m.d_p / 2),
                vel=np.cross(w, off), density=m.rho_p, shape=m.shape, meta={},
                bonds=np.array([(i, j, 0) for i, j, _ in topology(m.shape)]))
    out = os.path.join(work, "spin.txt")
    _liggghts_bond_deck(m, "in.bond_spin", work, p, "grain.data", omega=np.tile(w, (n, 1)),
                        dt=m.dt, nsteps=steps, every=every, out=out)
    return read_spin(out)


def read_spin(path: str) -> dict:
    """in.bond_spin's output (its title line, then step, gain, bonds' energy every K steps)"""
    d = np.loadtxt(path, skiprows=1, ndmin=2)
    return {"gain_end_over_ke0": float(d[-1, 1]), "gain_max_over_ke0": float(abs(d[:, 1]).max()),
            "bonds_elastic_max_over_ke0": float(d[:, 2].max()), "steps": int(d[-1, 0])}


def rod_vibration(m, amp: float, steps: int, work: str) -> float:
    """YADE's energy check of its connector law (yade_scripts/bond_rod_vibration.py): a free
    rod of three spheres, the model's connectors, end spheres spun at amp times the bending
    frequency; the largest kinetic energy over the start's (nothing dissipates: at most 1)"""
    v = mapping.yade_bond_values(m)
    row = {"description": "rod", "outdir": work, "d_p": m.d_p, "density": m.rho_p, "dt": m.dt,
           "steps": steps, "amp": amp, **{k: v[k] for k in ("kaB", "ksB", "krB", "ktB")}}
    table = os.path.join(work, "rod.table")
    with open(table, "w") as f:
        f.write(" ".join(row) + "\n" + " ".join(
            x if isinstance(x, str) else repr(float(x)) for x in row.values()) + "\n")
    codes.run("yade", ["-n", "-x", os.path.join(codes.YADE_SCRIPTS, "bond_rod_vibration.py"),
                       table], cwd=work, log_path=os.path.join(work, "log"), timeout=600)
    return read_rod_vibration(os.path.join(work, "rod.txt"))


def read_rod_vibration(path: str) -> float:
    with open(path) as f:
        return float(f.read().split("KE_MAX_OVER_KE0")[-1].split()[0])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grain", default="rod3-bonded")
    a = ap.parse_args(argv)
    m = make_model(grain=a.grain, options={"bond_failure": "elastic"})
    rows = [pair_stiffness(c, m, mode) for c in ("yade", "lammps", "liggghts") for mode in MODES]
    print(pd.DataFrame(rows).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
