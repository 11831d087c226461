"""The beam/plastic LAMMPS plugin (lammps_plugin/, docs/bond-mapping.md section 8): where it is
built, the line that loads it, its bond_coeff values from the parameter model, and the checks
that read its springs back (tests/test_plugin.py).

    python -m harness.run.plugin build      (what install.sh does: only when the sources changed)
    python -m harness.run.plugin springs    (the four springs of a vibrating pair)
"""
from __future__ import annotations

import glob
import hashlib
import math
import os
import subprocess
import sys
import tempfile

from . import codes
from ..model.params import ParameterError

SRC = os.path.join(codes.REPO, "lammps_plugin")
BUILD_DIR = os.path.join(codes.REPO, ".venv", "lammps_plugin")
SO = os.path.join(BUILD_DIR, "beam_plastic.so")
INF = "inf"   # the plugin's bond_coeff word for "this mode never yields / never fails"


def source_hash() -> str:
    """sha1 (12 hex) of the plugin's sources in name order: the stamp install.sh writes"""
    files = sorted(f for f in glob.glob(os.path.join(SRC, "*"))
                   if f.endswith((".h", ".cpp", ".sh")))
    h = hashlib.sha1()
    for f in files:
        with open(f, "rb") as fh:
            h.update(fh.read())
    return h.hexdigest()[:12]


def stamp() -> str:
    return os.path.join(BUILD_DIR, f".built-{source_hash()}")


def ensure_built() -> str:
    """the plugin's .so, built first if missing or older than its sources"""
    if not (os.path.exists(SO) and os.path.exists(stamp())):
        subprocess.run(["bash", os.path.join(SRC, "build.sh"), BUILD_DIR], check=True,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        for old in glob.glob(os.path.join(BUILD_DIR, ".built-*")):
            os.remove(old)
        open(stamp(), "w").close()
    return SO


def load_line() -> str:
    return f"plugin load {ensure_built()}"


# the four springs of a `bond_coeff` line (bond_values), what the vibrating checks need
SPRINGS = ("b_ka", "b_ks", "b_kb", "b_kt")


def bond_values(m, breakable: bool = True) -> dict:
    """-var values of a deck's `bond_coeff T ${b_ka} ${b_ks} ${b_kb} ${b_kt} ${b_ny} ${b_mp}
    ${b_tp} ${b_epsf} ${b_L} ${b_d}` for one connector type of the model: plastic (yield at
    N_y, M_p, T_p, failure at eps_f) for breakable connectors under bond_failure = plastic;
    elastic and unbreakable ("inf") for the cube's intact edges and bond_failure = elastic,
    as YADE's BondWatch treats them"""
    fail = m.options["bond_failure"]
    if fail == "brittle":
        raise ParameterError("option bond_failure = brittle is not the beam/plastic plugin's: "
                             "it is bpm/rotational's linear rule; allowed for the plugin: "
                             "plastic, elastic")
    b = m.beam
    plastic = fail == "plastic" and breakable
    out = {"b_ka": b.k_axial, "b_ks": b.k_shear, "b_kb": b.k_bend, "b_kt": b.k_twist,
           "b_L": b.L, "b_d": b.d}
    out.update({"b_ny": b.N_y, "b_mp": b.M_p, "b_tp": b.T_p, "b_epsf": b.eps_f} if plastic
               else {"b_ny": INF, "b_mp": INF, "b_tp": INF, "b_epsf": INF})
    return out


def run_deck(deck: str, values: dict, work: str, timeout: float = 600, ranks: int = 1):
    """run one of lammps_decks/ with the plugin; returns codes.RunResult"""
    args = ["-in", os.path.join(codes.LAMMPS_DECKS, deck), "-echo", "none", "-log", "none"]
    values = {"plugin": ensure_built(), "deck_dir": codes.LAMMPS_DECKS, **values}
    return codes.run("lammps", args + codes.var_args(values),
                     cwd=work, log_path=os.path.join(work, "log"), timeout=timeout, np=ranks)


# ------------------------------------------------------------------------------------------
# the vibrating pair (harness/studies/bond_checks.py's read-back, run on the plugin)
# ------------------------------------------------------------------------------------------
# amplitudes: the plugin's rotations come from the quaternion's logarithm (no acos: exact to
# round-off at any angle), so the pair can vibrate small enough that the connector's own
# geometric nonlinearity (about (A L^2/I) theta^2 = 16 theta^2) is far below 1e-9
PAIR_AMPLITUDE = {"axial": 1e-6, "shear": 1e-6, "bending": 1e-6, "twist": 1e-6}


def pair_stiffness(m, mode: str, steps_per_period: int = 400, periods: int = 4) -> dict:
    """the spring of one mode read back from a free pair (harness/studies/bond_checks.read_back)"""
    from ..studies.bond_checks import pair_timing, read_back
    w0, dt, nsteps = pair_timing(m, mode, steps_per_period, periods)
    amp = PAIR_AMPLITUDE[mode] * (m.d_p if mode in ("axial", "shear") else 1.0) * w0
    with tempfile.TemporaryDirectory(prefix="plugin-pair-") as work:
        out = os.path.join(work, "pair.csv")
        v = bond_values(m)
        run_deck("in.plugin_pair", {"d_p": m.d_p, "density": m.rho_p, "dt": dt,
                                    "nsteps": nsteps, "mode": mode, "amp": amp, "out": out,
                                    **{k: v[k] for k in SPRINGS}}, work)
        return read_back(m, mode, out, dt, w0)


# ------------------------------------------------------------------------------------------
# one bonded grain on the target (lammps_decks/in.plugin_grain)
# ------------------------------------------------------------------------------------------
def single_grain_impact(m, quat, work: str, gap_over_dp: float = 0.1,
                        time_over_contact: float = 3.0, ranks: int = 1) -> dict:
    """one grain of the model (bonded shape, m.v0, m.alpha) at orientation quat (lab frame),
    its lowest sphere gap_over_dp d_p above the plate, falling along -z (lab) onto the target
    inclined at alpha, run for time_over_contact times the time to cross the grain's size at
    the normal speed, plus 40 t_e. Returns the broken connectors and the grain's pieces:
    n_bonds_initial, n_bonds_breakable, n_bonds_broken, psi, fragments_per_grain, broken
    (the log rows), max_eps_live, final (id, velocity of every sphere). ranks: MPI ranks"""
    import numpy as np
    from dataclasses import replace
    from ..model import bonds, mapping
    from .scene import frame, target_size
    from ..slug.packing import single_grain
    p = bonds.connect(single_grain(m.shape, m.d_p, m.rho_p, [0, 0, 0], quat, [0, 0, -m.v0]))
    n, t = frame(m.alpha)
    R = np.vstack([[1.0, 0.0, 0.0], t, n])
    r = m.d_p / 2.0
    pos = p.pos @ R.T
    pos[:, 2] += gap_over_dp * m.d_p + r - pos[:, 2].min()
    pos[:, :2] -= pos[:, :2].mean(axis=0)
    q = replace(p, pos=pos, vel=p.vel @ R.T)
    v_n = -float(q.vel[0, 2])
    size = float(np.ptp(pos, axis=0).max()) + m.d_p
    t_end = (gap_over_dp * m.d_p + time_over_contact * size) / v_n + 40 * m.t_e
    nsteps = int(math.ceil(t_end / m.dt))
    reach = m.v0 * t_end + 4 * size
    box = [(-reach, reach), (-reach, reach), (-2 * m.d_p, reach)]
    data = os.path.join(work, "grain.data")
    q.write_lammps_data(data, box, style="bpm/sphere")
    W, Lt = target_size(m.alpha)
    out = {k: os.path.join(work, k) for k in ("bonds.dump", "final.dump")}
    res = run_deck("in.plugin_grain", {
        "deck_dir": codes.LAMMPS_DECKS, "data": data, "dt": m.dt, "nsteps": nsteps,
        "skin": 0.3 * m.d_p, "ghost_cut": 4 * r, "hw": W / 2, "hl": Lt / 2,
        "lj12": 1.0 if m.options["bond_contact"] == "sum" else 0.0,
        "bonds_out": out["bonds.dump"], "final": out["final.dump"],
        **bond_values(m), **mapping.lammps_vars(m)}, work, ranks=ranks)
    rows = codes.dump_local_rows(out["bonds.dump"])
    with open(out["final.dump"]) as f:
        final = np.array([[float(x) for x in line.split()] for line in f.read().splitlines()[9:]
                          if line.strip()])
    broken = {(min(int(a), int(b)) - 1, max(int(a), int(b)) - 1) for a, b, *_ in rows}
    intact = [(min(i, j), max(i, j)) not in broken for i, j, _ in p.bonds]
    pieces = bonds.fragment_counts(p, intact)
    import re
    got = re.search(r"BROKEN (\S+) MAX_EPS_LIVE (\S+)", res.log)
    return {"n_bonds_initial": int(len(p.bonds)), "n_bonds_breakable": int(p.bonds[:, 2].sum()),
            "n_bonds_broken": int(len(broken)), "n_broken_counted": int(float(got.group(1))),
            "psi": float((pieces > 1).mean()),
            "fragments_per_grain": {str(k): int(v) for k, v in
                                    zip(*np.unique(pieces, return_counts=True))},
            "broken_breakable": all(p.bonds[k, 2] == 1 for k in range(len(p.bonds))
                                    if not intact[k]),
            "broken": rows, "max_eps_live": float(got.group(2)), "nsteps": nsteps,
            "cpu_s": res.cpu_s, "final": final, "log": res.log}


def main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=("build", "springs"))
    ap.add_argument("--grain", default="rod3-bonded")
    a = ap.parse_args(argv)
    if a.what == "build":
        print(ensure_built())
        return 0
    from ..model.params import make_model
    m = make_model(grain=a.grain, options={"bond_failure": "elastic"})
    for mode in ("axial", "bending", "twist", "shear"):
        r = pair_stiffness(m, mode)
        print(f"{mode:8s} k_beam {r['k_beam']:.6e} measured {r['k_measured']:.6e} "
              f"rel {r['rel_error']:+.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
