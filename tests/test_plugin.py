"""The beam/plastic LAMMPS plugin (lammps_plugin/, docs/bond-mapping.md section 8): each check
a number against a closed form. The springs of a vibrating pair; energy of a free rod vibrating
in bending at finite rotation; a cantilevered connector past yield in each mode (the reaction
is the yield level, the plastic part grows as the elastic-perfectly plastic closed form, and a
cycle accumulates it as YADE's BondWatch does); failure at eps_f; single grains on the target."""
import math
import os

import numpy as np
import pandas as pd
import pytest

from harness.run import plugin, plugin_checks
from harness.model.grains import quat_between
from harness.model.params import make_model

pytestmark = pytest.mark.codes


@pytest.fixture(scope="module", autouse=True)
def built():
    return plugin.ensure_built()


def _model(failure="plastic", **values):
    return make_model(grain="rod3-bonded", options={"bond_failure": failure}, **values)


# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("mode", ["axial", "bending", "twist", "shear"])
def test_plugin_springs_are_the_beams(mode):
    # a free pair vibrating in one mode at 1e-6 (L or rad): the spring read back from the
    # frequency, central-difference dispersion removed, is the beam's. Measured 2e-10 - 8e-10
    # (the rotations come from the quaternion's logarithm: no acos floor, so the amplitude can
    # be small enough that the connector's own nonlinearity, ~16 theta^2, is below 1e-11)
    r = plugin.pair_stiffness(_model("elastic"), mode)
    assert abs(r["rel_error"]) < 1e-9, r


# ------------------------------------------------------------------------------------------
def _rod(amp, steps, tmp_path):
    m = _model("elastic")
    out = plugin_checks.rod(m, amp, steps, str(tmp_path))
    return m, pd.read_csv(out, sep=r"\s+", comment="#")


def test_plugin_rod_conserves_energy_at_finite_rotation(tmp_path):
    # the rod of yade_scripts/bond_rod_vibration.py (same start: end spheres spinning at
    # +-0.05 sqrt(2 k_b/I_p), the middle one at half that about the axis), elastic connectors,
    # 40,000 steps at t_e/40, where YADE's connector law gains x60. Total energy (translation,
    # rotation, elastic) read every step: its mean over each 2000 steps stays within 1e-4 of
    # the first window's (measured 7e-6: no drift); each step's value within velocity
    # Verlet's own bound (omega_max dt)^2/4 of the start (the integrator's phase error of the
    # stiffest mode: measured 1.0e-2 against 2.3e-2, the same at 2e-3 rad, so not the
    # connector's); the bending rotation reaches 0.05 rad or more (measured 0.064)
    m, d = _rod(0.05, 40000, tmp_path)
    e = d.e_total.to_numpy()
    e0 = e[0]
    assert len(e) == 40001 and np.isfinite(e).all()
    w = 2000
    means = e[: len(e) // w * w].reshape(-1, w).mean(axis=1)
    assert np.abs(means - means[0]).max() < 1e-4 * e0
    assert np.abs(e - e0).max() < (m.bond_omega_max * m.dt) ** 2 / 4 * e0
    assert d.bend.max() >= 0.05
    # nothing is gained: the kinetic energy never exceeds the total (YADE: x60 its start)
    assert (d.ke_trans + d.ke_rot).max() <= e.max()


# ------------------------------------------------------------------------------------------
# the cantilever: sphere 1 held, sphere 2 moved along a prescribed path in one mode
# ------------------------------------------------------------------------------------------
MODES = {  # mode: (spring, yield level, yields in compression too, plastic column, weight in eps_p)
    "pull": ("k_axial", "N_y", False, "u_p", lambda b: 1.0 / b.L),
    "bend": ("k_bend", "M_p", True, "theta_p", lambda b: b.d / (2 * b.L)),
    "twist": ("k_twist", "T_p", True, "phi_p", lambda b: b.d / (2 * math.sqrt(3) * b.L)),
}
REACTION = {"pull": "fx1", "bend": "tz1", "twist": "tx1"}


def _cantilever(m, mode, amp, nload, path, tmp_path):
    out = plugin_checks.cantilever(m, mode, amp, nload, path, str(tmp_path))
    return pd.read_csv(out, sep=r"\s+", comment="#")


def elastic_perfectly_plastic(s, k, Y, both_sides):
    """force and accumulated plastic magnitude along the path s of a 1D elastic-perfectly
    plastic spring (yield Y; tension only unless both_sides), with YADE's accumulation: every
    plastic increment's magnitude adds"""
    p, acc, F, A = 0.0, 0.0, [], []
    for x in s:
        trial = k * (x - p)
        if trial > Y:
            acc += (x - Y / k) - p
            p = x - Y / k
        elif both_sides and trial < -Y:
            acc += p - (x + Y / k)
            p = x + Y / k
        F.append(k * (x - p))
        A.append(acc)
    return np.array(F), np.array(A)


@pytest.mark.parametrize("mode", ["pull", "bend", "twist"])
def test_plugin_cantilever_carries_the_yield_level(mode, tmp_path):
    # path 0 -> A -> -A -> 0 with A three times the yield displacement/rotation. The reaction
    # on the held sphere is min(k s_e, yield level) all along: exactly N_y, M_p, T_p while
    # yielding (tension only for the axial mode: compression stays elastic), and the plastic
    # part accumulates as the closed form (YADE's rule: the magnitude of every plastic
    # increment adds; the axial one is the net tensile stretch). Measured: reaction to 7e-14
    # of the yield level (pull; bend, twist 3e-15), plastic parts to 2e-14 of A; the other
    # components of the reaction 0.
    m = _model()
    b = m.beam
    spring, level, both, col, weight = MODES[mode]
    k, Y = getattr(b, spring), getattr(b, level)
    amp = 3 * Y / k
    d = _cantilever(m, mode, amp, 120, "cycle", tmp_path)
    F, A = elastic_perfectly_plastic(d.s.to_numpy(), k, Y, both)
    react = d[REACTION[mode]].to_numpy()
    assert np.abs(react - F).max() < 1e-9 * Y
    assert np.abs(A - d[col]).max() < 1e-9 * amp
    yielding = (np.abs(F) if both else F) >= Y * (1 - 1e-12)
    assert yielding.sum() >= 20 and np.abs(np.abs(react[yielding]) / Y - 1).max() < 1e-9
    # the other two plastic parts stay zero, and eps_p is this one's share
    others = [c for c in ("u_p", "theta_p", "phi_p") if c != col]
    assert (d[others].abs().to_numpy() < 1e-12 * amp).all()
    assert np.abs(d.eps_p - d[col] * weight(b)).max() < 1e-12
    # the other reaction components vanish (pure modes: bending about the bond's midpoint
    # leaves no chord shear)
    rest = [c for c in ("fx1", "fy1", "fz1", "tx1", "ty1", "tz1") if c != REACTION[mode]]
    scale = {"fx1": Y / k * b.k_axial, "tx1": b.T_p, "ty1": b.M_p, "tz1": b.M_p}
    for c in rest:
        assert np.abs(d[c]).max() < 1e-9 * scale.get(c, b.N_y), c
    if mode == "pull":   # compression never yields
        assert d.fx1.min() == pytest.approx(F.min(), rel=1e-12) and F.min() < -Y


@pytest.mark.parametrize("mode", ["pull", "bend", "twist"])
def test_plugin_fails_at_eps_f(mode, tmp_path):
    # monotone quasi-static pull, bend and twist to 1.2 times the closed-form failure value
    # s_f = eps_f / weight + yield displacement (pull: eps_f L + N_y/k_a; bend:
    # 2 eps_f L/d + M_p/k_b; twist: 2 sqrt3 eps_f L/d + T_p/k_t), 400 increments: the connector breaks at the first increment past
    # s_f, with eps_p within one increment (0.3%) above eps_f, and carries nothing afterwards.
    # Measured: eps_p at failure 1.0020 eps_f in each mode
    m = _model()
    b = m.beam
    spring, level, both, col, weight = MODES[mode]
    s_f = b.eps_f / weight(b) + getattr(b, level) / getattr(b, spring)
    n = 400
    d = _cantilever(m, mode, 1.2 * s_f, n, "up", tmp_path)
    k = int(np.argmax(d.broken.to_numpy() > 0))
    assert d.broken.iloc[k] == 1 and d.broken.iloc[-1] == 1
    assert d.s.iloc[k - 1] < s_f <= d.s.iloc[k]
    eps_at = d.eps_at_break.iloc[k]
    assert b.eps_f <= eps_at < 1.01 * b.eps_f
    assert eps_at == pytest.approx(b.eps_f + weight(b) * (d.s.iloc[k] - s_f), rel=1e-9)
    after = d.iloc[k + 1:]
    assert (after[["fx1", "fy1", "fz1", "tx1", "ty1", "tz1"]].abs().to_numpy() == 0).all()


# ------------------------------------------------------------------------------------------
_AX = np.array([1.0, 1.0, 0.3]) / np.linalg.norm([1.0, 1.0, 0.3])
ORIENT = {"rod3": quat_between([1, 0, 0], [0, 1, 1]),      # as tests/test_bonded.py
          "cube8": np.r_[math.cos(math.radians(17.5)), math.sin(math.radians(17.5)) * _AX]}


@pytest.mark.parametrize("grain", ["rod3", "cube8"])
def test_plugin_grain_intact_slow_broken_fast(grain, tmp_path):
    # plastic connectors with eps_f = eps_y (0.1%, the most fragile of the paper's range) on
    # the 45 deg target: at 5 m/s the grain stays whole and elastic (no plastic strain at
    # all); at 100 m/s a rod loses both connectors, a cube exactly its four beams (the
    # breakable edges along its body x; the 8 others are elastic and unbreakable): two flakes
    slow = plugin.single_grain_impact(
        make_model(grain=grain + "-bonded", v0=5.0, alpha=45.0, eps_f=1e-3,
                   options={"bond_failure": "plastic"}), ORIENT[grain], str(tmp_path))
    assert slow["n_bonds_broken"] == 0 and slow["psi"] == 0.0 and slow["max_eps_live"] == 0.0
    fast = plugin.single_grain_impact(
        make_model(grain=grain + "-bonded", v0=100.0, alpha=45.0, eps_f=1e-3,
                   options={"bond_failure": "plastic"}), ORIENT[grain], str(tmp_path))
    assert fast["psi"] == 1.0 and fast["n_broken_counted"] == fast["n_bonds_broken"]
    assert fast["broken_breakable"]
    if grain == "rod3":
        assert (fast["n_bonds_initial"], fast["n_bonds_broken"]) == (2, 2)
        assert fast["fragments_per_grain"] == {"3": 1}
    else:
        assert (fast["n_bonds_initial"], fast["n_bonds_breakable"]) == (12, 4)
        assert fast["n_bonds_broken"] == 4 and fast["fragments_per_grain"] == {"2": 1}
    # every connector failed on reaching eps_f (one step of a 100 m/s impact overshoots:
    # measured up to 1.29 eps_f)
    eps = np.array([r[6] for r in fast["broken"]])
    assert ((eps >= 1e-3) & (eps < 2e-3)).all()


def test_plugin_refuses_what_it_cannot_run(tmp_path):
    # brittle is bpm/rotational's rule, not this connector's
    from harness.model.params import ParameterError
    with pytest.raises(ParameterError, match="brittle"):
        plugin.bond_values(_model("brittle"))


def test_plugin_state_survives_a_restart(tmp_path):
    # a yielding free rod: 2 x 3000 steps in one run, against 3000, write_restart, and 3000
    # more from the restart file in another process (the connectors' reference frames and
    # plastic parts travel in the restart file): the same final state, bit for bit
    m = _model(eps_f=1.0)
    out = {}
    for stage in ("straight", "first", "second"):
        final, res = plugin_checks.restart(m, stage, str(tmp_path))
        if stage != "first":
            with open(final) as f:
                out[stage] = (f.read().splitlines()[9:], res.log.split("STATE")[-1].split())
    assert out["straight"] == out["second"]
    n_broken, eps_max, u_p, theta_p, phi_p = map(float, out["second"][1][:5])
    assert n_broken == 0 and theta_p > 1e-2 and phi_p > 1e-3   # it did yield


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_plugin_two_ranks_break_the_same_connectors(tmp_path):
    # the cube at 100 m/s with eps_f = 1%, split over two MPI ranks (connectors straddle them;
    # the spheres migrate as the grain moves): the same connector breaks at the same step with
    # the same plastic strain (to 1e-9: the ranks add forces in another order), and the
    # spheres end with the same velocities (measured: 2e-10 m/s of 100, eps_p to 3e-15)
    m = make_model(grain="cube8-bonded", v0=100.0, alpha=45.0, eps_f=1e-2,
                   options={"bond_failure": "plastic"})
    os.makedirs(tmp_path / "np1")
    os.makedirs(tmp_path / "np2")
    one = plugin.single_grain_impact(m, ORIENT["cube8"], str(tmp_path / "np1"))
    two = plugin.single_grain_impact(m, ORIENT["cube8"], str(tmp_path / "np2"), ranks=2)
    key = sorted(((int(r[0]), int(r[1]), int(r[2])), r[3:]) for r in one["broken"])
    key2 = sorted(((int(r[0]), int(r[1]), int(r[2])), r[3:]) for r in two["broken"])
    assert len(key) >= 1 and [k for k, _ in key] == [k for k, _ in key2]
    for (_, a), (_, b) in zip(key, key2):
        assert np.allclose(a, b, rtol=1e-9, atol=1e-15)
    assert np.abs(one["final"][:, 1:] - two["final"][:, 1:]).max() < 1e-9 * m.v0
    assert "1 by 2 by 1 MPI processor grid" in two["log"] or "2 by 1 by 1" in two["log"]


def test_plugin_broken_connector_gives_the_contact_back(tmp_path):
    # two bonded spheres approaching at 1 m/s each, sphere 2 spun at 0.25 of the bending
    # frequency (about 0.25 rad: far past M_p/k_b) with eps_f = 1e-3: the connector breaks in
    # bending within the first steps; the contact law, off for the bonded pair (special lj 0),
    # acts from the next step: the undamped, frictionless contact sends sphere 1 back at
    # about its speed (measured -0.980 m/s: the connector acted for the steps before it
    # broke), and the spheres end apart (measured 1.008 d_p)
    m = _model(eps_f=1e-3)
    out = plugin_checks.contact(m, str(tmp_path))
    n_broken, v1, sep, _ = map(float, open(out).read().split())
    assert n_broken == 1 and v1 < -0.95 and sep > m.d_p * 0.99


def test_fibre_reading_needs_the_contact_beside_it(tmp_path):
    # why bond_yield = fibre needs bond_contact = sum: a bonded pair crushed head-on at 40 m/s
    # each (eps_f = 10%, no spin, six undamped contact times). The fibres yield in compression,
    # and with the contact replaced nothing resists the overlap: the connector fails deep in
    # it and the contact returns there with energy the pair never had (measured kinetic
    # energy x4.1 at the end). With the contact beside the connector (the paper's sum) the
    # pair ends with less than it had (measured 0.26): energy is not created
    m = make_model(grain="rod3-bonded", eps_f=0.1, options={
        "bond_failure": "plastic", "bond_yield": "fibre", "bond_contact": "sum"})
    ke0 = m.m_p * 40.0 ** 2
    got = {}
    for lj12 in (0.0, 1.0):
        out = plugin_checks.contact(m, str(tmp_path), v=40.0, spin=False, lj12=lj12,
                                    n_contact_times=6)
        n_broken, _, _, ke = map(float, open(out).read().split())
        assert n_broken == 1
        got[lj12] = ke / ke0
    assert got[0.0] > 2.0 and got[1.0] < 1.0
    from harness.model.params import ParameterError
    with pytest.raises(ParameterError, match="bond_yield = fibre needs bond_contact = sum"):
        make_model(grain="rod3-bonded", options={"bond_failure": "plastic",
                                                 "bond_yield": "fibre"})


# ------------------------------------------------------------------------------------------
def _energy_scene(tmp_path, budget: int, ranks: int = 1):
    # the smoke rods' contact law and connector, eps_f = eps_y (it breaks), 1.2 ms in 3 runs
    m = make_model(grain="rod3-bonded", eps_f=1e-3, options={"bond_failure": "plastic"})
    return plugin_checks.energy(m, budget, str(tmp_path), ranks=ranks)


def _budget(out):
    from harness.run import energy
    rows = open(out).read().splitlines()
    return energy.from_log("ENERGY " + rows[0] + "\nPLUGIN WORK " + " ".join(rows[1].split()[1:8]))


def test_plugin_energy_budget_closes_and_changes_nothing(tmp_path):
    # lammps_decks/in.plugin_energy: spinning spheres colliding and sliding on the plate, a
    # plastic connector that yields and breaks. Every sink measured on its own (dashpot,
    # friction, plastic work, the broken connector's energy): the start's energy is found to
    # 2e-3 of it, velocity Verlet's energy error at t_e/40 (measured 8.5e-4; 1e-4
    # with no dashpot), each sink at least 1% (so none can hide the residual); the fix only reads:
    # the same scene without it ends bit for bit in the same state
    out = _energy_scene(tmp_path, 1)
    rows = open(out).read().splitlines()
    b = _budget(out)
    assert abs(b["residual_over_ke0"]) < 2e-3, b
    assert int(float(rows[1].split()[-1])) == 1          # the connector broke
    for k in ("dashpot_grain_grain", "dashpot_grain_target", "friction_grain_grain",
              "friction_grain_target", "released_by_broken"):
        assert b[f"{k}_over_ke0"] > 0.01, k
    assert b["plastic_work_over_ke0"] > 0.01
    plain = _energy_scene(tmp_path, 0)
    assert open(out + ".final").read() == open(plain + ".final").read()


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_plugin_energy_budget_on_two_ranks(tmp_path):
    # the same scene split over two MPI ranks: spheres 1 and 2 collide across the ranks'
    # boundary (x = 0 and y = 0 both part them), so the fix reads a ghost's velocity and force
    # (forwarded from its owner). Every term as on one rank, to 1e-9 of the start's energy
    # (the ranks add forces in another order: measured 4e-16; before the ghosts were
    # forwarded the dashpot term was 3.8e-4 off), and the budget closes
    os.makedirs(tmp_path / "np1")
    os.makedirs(tmp_path / "np2")
    one = _budget(_energy_scene(tmp_path / "np1", 1))
    two = _budget(_energy_scene(tmp_path / "np2", 1, ranks=2))
    terms = [k for k in one if k.endswith("_over_ke0")]
    assert len(terms) >= 10
    for k in terms:
        assert two[k] == pytest.approx(one[k], abs=1e-9), k
    assert abs(two["residual_over_ke0"]) < 2e-3


# ------------------------------------------------------------------------------------------
def test_plugin_fibre_reading_yields_at_the_elastic_moment(tmp_path):
    # bond_style ... yield fibre (option bond_yield = fibre): quasi-static bending to 40 times
    # the hinge's yield rotation. Elastic with k_b (the fibres' second moment is exact) until
    # the outermost fibre yields, at the circle's elastic moment Y I/(d/2) = (3 pi/16) M_p =
    # 0.589 M_p, late by at most 1/cos(pi/16) - 1 = 2% (16 fibres a ring; measured 0.600);
    # then the moment tends to M_p (measured 0.9995 at 40x, within the layout's 2%). A pull
    # yields every fibre at once: N_y exactly, as the hinge reading
    m = _model()
    b = m.beam
    M_e = 3 * math.pi / 16 * b.M_p
    unbroken = make_model(grain="rod3-bonded", eps_f=10.0)
    out = plugin_checks.cantilever(m, "bend", 40 * b.M_p / b.k_bend, 400, "up", str(tmp_path),
                                   yield_="fibre", bond_model=unbroken)
    d = pd.read_csv(out, sep=r"\s+", comment="#")
    lin = (np.abs(d.Mb - b.k_bend * d.s) > 1e-9 * b.M_p).to_numpy()
    k = int(np.argmax(lin))
    assert M_e * (1 - 0.0025) <= d.Mb.iloc[k] and d.Mb.iloc[k - 1] <= M_e / math.cos(math.pi / 16)
    assert abs(d.Mb.iloc[-1] / b.M_p - 1) < 0.02
    out = plugin_checks.cantilever(m, "pull", 5 * b.N_y / b.k_axial, 100, "up", str(tmp_path),
                                   yield_="fibre", bond_model=unbroken)
    d = pd.read_csv(out, sep=r"\s+", comment="#")
    assert d.N.iloc[-1] == pytest.approx(b.N_y, rel=1e-12)


def test_fibre_reading_is_the_plugins_only():
    from harness.model.params import ParameterError
    with pytest.raises(ParameterError, match="bond_yield = fibre needs bond_failure = plastic"):
        make_model(grain="rod3-bonded", options={"bond_yield": "fibre", "bond_failure": "brittle"})
    from harness.run import impact
    m = make_model(grain="rod3-bonded", options={"bond_yield": "fibre", "bond_contact": "sum"})
    with pytest.raises(ParameterError, match="runs in code lammps"):
        impact.validate_case("yade", "rod3-bonded", m.alpha, m)
