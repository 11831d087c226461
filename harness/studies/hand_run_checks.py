"""The hand runs of the decks that are not impacts: each runs one of the harness' own checks
by hand (harness/studies/hand_runs.py writes its defaults and reference). run() is the
harness' call (under codes.capture it gives the deck's values), read(path) the numbers from
the output a hand run leaves in its folder."""
from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from typing import Callable

import numpy as np
import pandas as pd

DUMP_ATOMS = 20   # a dump of more atoms is read as its columns' statistics


def _rods(failure="plastic", **values):
    """the smoke rods' connector model (bond_failure = failure) of the connector checks"""
    from ..model.params import make_model
    return make_model(grain="rod3-bonded", options={"bond_failure": failure}, **values)


def stem(deck: str) -> str:
    name = os.path.basename(deck)
    return name.replace("in.", "", 1) if name.startswith("in.") else name[:-len(".py")]


@dataclass(frozen=True)
class Check:
    code: str
    case: str                       # what it runs (the defaults' header)
    run: Callable[[], dict]         # the harness' run: its numbers
    outputs: tuple                  # -var names (YADE: table columns) of its outputs
    out: str                        # the file a hand run writes (in its working folder)
    read: Callable[[str], dict]     # the numbers, from that file


def _verify(code: str, deck: str, name: str) -> Check:
    """a contact-law verification deck (harness/studies/verification.py) on one of its cases"""
    def case():
        from .verification import default_cases
        return next(c for c in default_cases() if c.name == name)

    def run():
        from ..model.params import make_model
        from .verification import run_suite
        return {t["quantity"]: t["measured"]
                for t in run_suite(code, make_model(), [case()])["tests"]}

    def read(path):
        from ..model.params import make_model
        from .verification import measure
        c = case()
        return measure(c, pd.read_csv(path, sep=None if code == "yade" else r"\s+",
                                      engine="python"), c.model(make_model()).dt)
    name_stem = stem(deck)
    return Check(code, f"verification case {name}", run,
                 ("outdir",) if code == "yade" else ("traj",),
                 f"{name}.traj" if code == "yade" else f"{name_stem}.{name}.traj", read)


def _pair(code: str, deck: str, plugin: bool = False, mode: str = "bending") -> Check:
    """a free connector pair vibrating in one mode, the smoke rods' connector: a bond style's
    (harness/studies/bond_checks.py; code liggghts-ff: LIGGGHTS' bond package) or the beam/plastic
    plugin's (harness/run/plugin.py)"""
    def model():
        return _rods("elastic")

    def spring(got):
        return {k: got[k] for k in ("k_measured", "rel_error")}

    def run():
        if plugin:
            from ..run.plugin import pair_stiffness
            return spring(pair_stiffness(model(), mode))
        from .bond_checks import pair_stiffness
        return spring(pair_stiffness(code.replace("-ff", ""), model(), mode))

    def read(path):
        from .bond_checks import pair_timing, read_back
        w0, dt, _ = pair_timing(model(), mode, *((400, 4) if plugin else ()))
        return spring(read_back(model(), mode, path, dt, w0))
    what = "the plugin's connector" if plugin else "the rods' connector"
    return Check(code, f"{what} vibrating in {mode}", run,
                 ("outdir",) if code == "yade" else ("out",),
                 "pair.csv" if code == "yade" else f"{stem(deck)}.pair.csv", read)


def _packing_check(code: str, deck: str) -> Check:
    """what a code sees of the smoke rods' packing (harness/slug/readers.py): mass, momentum,
    centroid and inertia of the slug"""
    def path():
        from ..slug import build as slug
        return slug.get(slug.spec_for("rod3", "smoke", 1), progress=lambda s: None)

    def flat(d):
        return {"mass": d["mass"], **{f"momentum_{a}": v for a, v in zip("xyz", d["momentum"])},
                **{f"centroid_{a}": v for a, v in zip("xyz", d["centroid"])},
                **{f"inertia_{a}{b}": d["inertia"][i][j] for i, a in enumerate("xyz")
                   for j, b in enumerate("xyz") if j >= i}}

    def run():
        from ..slug.readers import seen_by
        return flat(seen_by(code, path(), 100.0))

    def read(out):
        if code == "yade":
            return flat(json.load(open(out)))
        from ..slug.packing import Packing
        from ..slug.readers import from_checks
        return flat(from_checks(code, open(out).read(), Packing.read(path())))
    return Check(code, "the smoke rods' packing (seed 1) read in", run,
                 ("out",), "seen.json" if code == "yade" else f"{stem(deck)}.seen.txt", read)


def numbers(path: str) -> dict:
    """the numbers of a check deck's output: a dump's atoms (column_id; more than
    DUMP_ATOMS atoms: each column's mean, rms, min and max), a table's last row (by its
    header), else every number of the file in order (n0, n1, ...)"""
    lines = [ln for ln in open(path).read().splitlines() if ln.strip()]
    atoms = [k for k, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS")]
    if atoms:
        cols = lines[atoms[-1]].split()[2:]
        rows = sorted([float(x) for x in row.split()] for row in lines[atoms[-1] + 1:])
        if len(rows) <= DUMP_ATOMS:
            return {f"{c}_{int(r[0])}": x for r in rows for c, x in zip(cols[1:], r[1:])}
        a = np.array(rows)[:, 1:]
        return {f"{c}_{f}": float(g(a[:, k])) for k, c in enumerate(cols[1:])
                for f, g in (("mean", np.mean), ("rms", lambda v: np.sqrt(np.mean(v * v))),
                             ("min", np.min), ("max", np.max))}
    body = [ln for ln in lines if not ln.startswith("#")]
    head = body[0].split()
    if not all(_is_number(x) for x in head):
        return {c: float(x) for c, x in zip(head, body[-1].split())}
    return {f"n{k}": float(x) for k, x in enumerate(
        x for ln in body for x in ln.split() if _is_number(x))}


def _is_number(x: str) -> bool:
    try:
        float(x)
        return True
    except ValueError:
        return False


def _rod_vibration() -> Check:
    """a free rod of the smoke rods' elastic connectors at 0.05 rad, 2000 steps at the bonded
    step (harness/studies/bond_checks.rod_vibration)"""
    def run():
        from .bond_checks import rod_vibration
        m = _rods("elastic")
        with tempfile.TemporaryDirectory(prefix="rod-vibration-") as work:
            return {"ke_max_over_ke0": rod_vibration(m, 0.05, 2000, work)}

    def read(path):
        from .bond_checks import read_rod_vibration
        return {"ke_max_over_ke0": read_rod_vibration(path)}
    return Check("yade", "a free rod of elastic connectors at 0.05 rad", run, ("outdir",),
                 "rod.txt", read)


SPIN_STEPS = 20000   # 0.26 ms at the cubes' bonded step: the false slip's gain is 5e-3 by then


def spin_case():
    """the cubes' elastic connectors, and the spin of a grain at the paper's fastest impact
    (v0/d_p at vbar0 = 0.226: 7.8e4 rad/s)"""
    from ..model.params import make_model
    m = make_model(grain="cube8-bonded", vbar0=0.226, options={"bond_failure": "elastic"})
    return m, m.v0 / m.d_p


def _bond_spin() -> Check:
    """a free cube of elastic connectors spinning rigidly (harness/studies/bond_checks.
    spinning_grain): the energy LIGGGHTS' bond_gran gains from nowhere"""
    def run():
        from .bond_checks import spinning_grain
        m, spin = spin_case()
        with tempfile.TemporaryDirectory(prefix="bond-spin-") as work:
            return spinning_grain(m, spin, SPIN_STEPS, work)

    def read(path):
        from .bond_checks import read_spin
        return read_spin(path)
    return Check("liggghts-ff", "a free cube of elastic connectors spinning at v0/d_p", run,
                 ("out",), "bond_spin.spin.txt", read)


def _slug_build() -> Check:
    """steps (ii) and (iii) of the smoke spheres' slug (seed 1), its first try: the harness'
    own run of liggghts_decks/in.slug_build (harness/slug/build.py)"""
    def run():
        from ..slug import build as slug
        spec = slug.spec_for("sphere", "smoke", 1)
        R_c, L_c, subs0 = slug.try_inputs(spec, slug.VF_COMPACT["sphere"])
        with tempfile.TemporaryDirectory(prefix="slug-build-") as work:
            slug.run_build(spec.model, subs0, R_c, L_c, work)
            return numbers(os.path.join(work, "built.dump"))
    return Check("liggghts", "the smoke spheres' compaction (seed 1, first try)", run,
                 ("out",), "slug_build.built.dump", numbers)


def _plugin(deck: str, case: str, call: Callable, outputs: tuple, out: str) -> Check:
    """one of the plugin's check decks (harness/run/plugin_checks.py): call(work) runs it
    with the checks' values and returns the output to read"""
    def run():
        with tempfile.TemporaryDirectory(prefix="plugin-check-") as work:
            return numbers(call(work))
    return Check("lammps", case, run, outputs, f"{stem(deck)}.{out}", numbers)


def _plugin_checks() -> dict:
    from ..run import plugin, plugin_checks as pc
    from ..model.grains import quat_between

    def grain(work):
        m = _rods(eps_f=1e-3, v0=100.0, alpha=45.0)
        plugin.single_grain_impact(m, quat_between([1, 0, 0], [1, 0, 1]), work)
        return os.path.join(work, "final.dump")

    def bend(work):
        m = _rods()
        return pc.cantilever(m, "bend", 3 * m.beam.M_p / m.beam.k_bend, 24, "cycle", work)
    checks = [  # (deck, what it runs, the harness' run, its output -var names, its output)
        ("in.plugin_rod", "a free rod of elastic connectors vibrating in bending",
         lambda w: pc.rod(_rods("elastic"), 0.05, 2000, w, every=100), ("out",), "energy.txt"),
        ("in.plugin_cantilever", "a connector bent through a cycle to 3 M_p/k_b", bend,
         ("out",), "bend_cycle.txt"),
        ("in.plugin_restart", "a yielding free rod, stage straight",
         lambda w: pc.restart(_rods(eps_f=1.0), "straight", w)[0], ("final", "restart"),
         "straight.dump"),
        ("in.plugin_contact", "a connector broken in bending gives the contact back",
         lambda w: pc.contact(_rods(eps_f=1e-3), w), ("out",), "contact.txt"),
        ("in.plugin_energy", "the energy budget's scene",
         lambda w: pc.energy(_rods(eps_f=1e-3), 1, w), ("out",), "energy1.txt"),
        ("in.plugin_grain", "a plastic rod at 100 m/s on the 45 deg target", grain,
         ("bonds_out", "final"), "final.dump")]
    return {f"lammps_decks/{d}": _plugin(f"lammps_decks/{d}", *rest) for d, *rest in checks}


_V = {"in.sphere_pair": "normal_pair_e0.7_dt10", "in.sphere_wall": "oblique_mu0.5_a30_dt10",
      "in.grain_wall": "grain_rod3_flat_dt10"}
CHECKS = {
    # the contact law's verification: a damped head-on pair, an oblique frictional impact on
    # the plane, a rod landing flat, at the paper's t_e/10
    **{f"{d}/{k}": _verify(c, f"{d}/{k}", v) for d, c in (("lammps_decks", "lammps"),
                                                          ("liggghts_decks", "liggghts"))
       for k, v in _V.items()},
    "yade_scripts/contact_cases.py": _verify("yade", "yade_scripts/contact_cases.py",
                                             "oblique_mu0.5_a30_dt10"),
    # the connector's springs: a free pair in bending in each code
    "lammps_decks/in.bond_pair": _pair("lammps", "lammps_decks/in.bond_pair"),
    "liggghts_decks/in.bond_pair": _pair("liggghts-ff", "liggghts_decks/in.bond_pair"),
    "yade_scripts/bond_pair.py": _pair("yade", "yade_scripts/bond_pair.py"),
    "lammps_decks/in.plugin_pair": _pair("lammps", "lammps_decks/in.plugin_pair", plugin=True),
    # bond_gran's incremental springs under a rigid spin (liggghts_fork/slip_midpoint.patch)
    "liggghts_decks/in.bond_spin": _bond_spin(),
    # what each code sees of a slug: the smoke rods' packing
    **{f"{d}/in.packing_check": _packing_check(c, f"{d}/in.packing_check")
       for d, c in (("lammps_decks", "lammps"), ("liggghts_decks", "liggghts"))},
    "yade_scripts/packing_check.py": _packing_check("yade", "yade_scripts/packing_check.py"),
    # the slug's construction, steps (ii) and (iii)
    "liggghts_decks/in.slug_build": _slug_build(),
    # YADE's connector law on its own: the energy of a free rod (tests/test_bonded.py)
    "yade_scripts/bond_rod_vibration.py": _rod_vibration(),
    # the plugin's own checks (tests/test_plugin.py)
    **_plugin_checks(),
}
