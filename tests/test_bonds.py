"""The connector model (harness/model/bonds.py, params bonded grains): beam stiffnesses against beam
theory, grain eigenmodes against closed forms, the cube's breakable edges and flakes."""
import math

import numpy as np
import pytest

from harness.model import bonds
from harness.model.grains import body_offsets
from harness.model.params import ParameterError, make_model


def _beam(shear="b31"):
    return bonds.Beam(L=1e-3, d=1e-3, E=20e9, nu=0.17, eps_y=1e-3, eps_f=0.1, shear=shear)


def test_eq_4_1_sets_the_axial_stiffness():
    # Kb_bar = E_b A_b / (d_p K_n): the axial spring is Kb_bar K_n whatever d_p/d_b
    for ratio in (1.0, 3.0, 10.0):
        m = make_model(grain="rod3-bonded", Kb_bar=7.0, dp_over_db=ratio)
        assert m.beam.k_axial == pytest.approx(7.0 * m.Kn, rel=1e-12)
        assert m.beam.d == pytest.approx(m.d_p / ratio)


def test_shear_theories_order():
    # Timoshenko and B31 soften the Euler-Bernoulli chord stiffness 12EI/L^3 of a stubby beam
    # (L = d): exact Timoshenko 1/(1 + 12EI/(kappa G A L^2)) of it
    eb, ti, b31 = (_beam(s).k_shear for s in ("euler_bernoulli", "timoshenko", "b31"))
    b = _beam()
    assert eb == pytest.approx(12 * b.E * b.I / b.L ** 3)
    assert eb / ti == pytest.approx(1 + 12 * b.E * b.I / (b.kappa * b.G * b.A * b.L ** 2))
    assert ti < b31 < eb


def test_pair_eigenmodes_are_the_springs():
    # two bonded spheres: axial omega^2 = 2 k_a/m, bending 2 k_b/I_p, twist 2 k_t/I_p, and six
    # rigid-body modes at zero
    b, m, d = _beam(), 1e-6, 1e-3
    off = np.array([[-d / 2, 0, 0], [d / 2, 0, 0]])
    K = bonds.stiffness_matrix(off, [(0, 1, 1)], b)
    Ip = m * d * d / 10
    minv = np.tile([1 / m] * 3 + [1 / Ip] * 3, 2)
    w2 = np.sort(np.linalg.eigvals(minv[:, None] * K).real)
    assert np.allclose(w2[:6], 0, atol=1e-9 * w2[-1])
    for expect in (2 * b.k_axial / m, 2 * b.k_bend / Ip, 2 * b.k_twist / Ip):
        assert np.min(np.abs(w2 - expect)) < 1e-9 * expect


@pytest.mark.parametrize("grain", ["rod3", "cube8"])
def test_grains_have_six_free_modes(grain):
    m = make_model(grain=grain + "-bonded")
    off = body_offsets(grain, m.d_p)
    K = bonds.stiffness_matrix(off, bonds.topology(grain), m.beam)
    w = np.linalg.eigvalsh(K)
    assert (np.abs(w) < 1e-9 * w.max()).sum() == 6


def test_rod_axial_chain_sets_the_step():
    # three masses on two springs: omega^2 = 3 k/m, sqrt(3/2) above the pair's; it is the
    # rod's highest mode with B31 shear, so it sets dt_critical = 2 / omega
    m = make_model(grain="rod3-bonded")
    assert m.bond_omega_max == pytest.approx(math.sqrt(3 * m.beam.k_axial / m.m_p), rel=1e-9)
    assert m.dt_critical == pytest.approx(2 / m.bond_omega_max, rel=1e-12)
    assert m.critical_mode.startswith("connectors")


def test_paper_step_refused_for_bonded_grains():
    with pytest.raises(ParameterError, match="connectors"):
        make_model(grain="rod3-bonded", dt_over_te=0.1)
    assert make_model(grain="rod3-bonded").dt_over_te == 0.025


def test_cube_breaks_into_two_flakes():
    top = bonds.topology("cube8")
    assert len(top) == 12 and sum(b for *_, b in top) == 4
    intact = [(i, j) for i, j, b in top if not b]
    flakes = bonds.fragments(8, intact)
    assert [len(f) for f in flakes] == [4, 4]
    # best-fit (equal second moment) ellipsoid of a 2x2 flake: sqrt(6) = 2.449; the paper 2.41
    off = body_offsets("cube8", 1.0)
    ar = bonds.ellipsoid_aspect_ratio(off[flakes[0]], 1.0)
    assert ar == pytest.approx(math.sqrt(6), rel=1e-12)
    assert ar == pytest.approx(2.41, rel=0.02)


def test_vbar0_gives_v0():
    m = make_model(grain="rod3-bonded", vbar0=0.226)
    assert m.v0 == pytest.approx(0.226 * math.sqrt(m.beam.Y / m.rho_p))
    with pytest.raises(ParameterError, match="vbar0"):
        make_model(grain="rod3", vbar0=0.1)


def test_bond_values_stay_out_of_rigid_models():
    # the rigid record (and every cached rigid run's key) does not see the connector
    assert "Kb_bar" not in make_model(grain="rod3").values
    with pytest.raises(ParameterError, match="connectors"):
        make_model(grain="rod3", eps_f=0.5)


def test_energy_bound_of_the_papers_rods():
    """section 4.1's numbers worked by hand (rod3, Kb_bar = 10, d_p/d_b = 1, Y_b/E_b = 0.1%):
    E_b = 4 K_n Kb_bar/(pi d_p) = 2.11e10 Pa, vbar0 = 0.226 is 20.0 m/s, a rod carries
    6.1e-5 J; a bending hinge M_p = Y_b d^3/6 through 2 eps_f L/d = 4 rad at eps_f = 200%
    takes 1.01e-3 J, the cheapest mode: psi cannot exceed 6.0%"""
    from harness.model.bonds import energy_bound
    m = make_model(grain="rod3-bonded", vbar0=0.226, eps_f=2.0)
    b = m.beam
    assert b.E == pytest.approx(4 * m.Kn * 10 / (math.pi * m.d_p), rel=1e-12)
    assert m.v0 == pytest.approx(0.226 * math.sqrt(1e-3 * b.E / m.rho_p), rel=1e-12)
    w = b.plastic_work_per_strain()
    assert min(w, key=w.get) == "bending"
    assert b.least_work_to_fail() == pytest.approx(2.0 * b.M_p * 2 * b.L / b.d, rel=1e-12)
    e = energy_bound(m)
    assert e["ke_grain_J"] == pytest.approx(0.5 * m.m_grain * m.v0 ** 2, rel=1e-12)
    assert e["psi_max"] == pytest.approx(e["ke_grain_J"] / b.least_work_to_fail(), rel=1e-12)
    assert 0.059 < e["psi_max"] < 0.061                # the paper has ~30% there
    cube = energy_bound(make_model(grain="cube8-bonded", vbar0=0.226, eps_f=2.0))
    assert cube["work_to_fragment_J"] == pytest.approx(
        4 * make_model(grain="cube8-bonded", eps_f=2.0).beam.least_work_to_fail(), rel=1e-12)


def test_vbar0_unit_reading():
    """the paper's two velocity units: section 4.1's sqrt(Y_b/rho_p) (the default: its keys and
    records as before the option) and the Appendix's sqrt(K_n/(d_p rho_p)), where 0.13 is the
    100 m/s of section 3 and vbar0 = 0.226 is 177 m/s for rods; YADE's plastic limit, measured
    in section 4.1's unit, still refuses the faster reading"""
    from harness.model.params import measured_unstable
    y = make_model(grain="rod3-bonded", vbar0=0.226)
    c = make_model(grain="rod3-bonded", vbar0=0.226, options={"vbar0_unit": "contact"})
    assert c.v0 == pytest.approx(0.226 * math.sqrt(c.Kn / (c.d_p * c.rho_p)), rel=1e-12)
    assert 177.0 < c.v0 < 177.3 and 19.9 < y.v0 < 20.1
    assert make_model(grain="rod3-bonded", vbar0=0.13, options={"vbar0_unit": "contact"}
                      ).v0 == pytest.approx(101.9, abs=0.1)
    assert "vbar0_unit" not in y.record()["options"]
    assert c.record()["options"]["vbar0_unit"] == "contact"
    assert measured_unstable("yade", y) is None and "refused" in measured_unstable("yade", c)
    with pytest.raises(ParameterError, match="vbar0_unit"):
        make_model(grain="rod3-bonded", options={"vbar0_unit": "sound"})


def test_intact_overlap_closed_form_and_the_watch_on_committed_runs():
    """bonds.intact_overlap is one grain's energy in one sub-particle's spring (undamped, no
    rotation): linear in v0, as sqrt(m_grain) / d_p. It is not a bound in a slug (the grains
    behind can push one deeper: a YADE plastic rod run at 15 m/s went 1.14 times as deep);
    what guards a run is the run watch: no committed run is 'ok' with an overlap past the
    tolerance its summary records"""
    import glob
    import json
    import os
    from conftest import REPO
    from harness.model.bonds import intact_overlap
    from harness.model.params import make_model
    checked = 0
    for f in glob.glob(os.path.join(REPO, "results", "runs", "*", "*", "summary.json")):
        s = json.load(open(f))
        x = s.get("max_target_overlap_over_dp")
        tol = (s.get("watch") or {}).get("overlap_tol_over_dp")
        if x is None or tol is None or not math.isfinite(x):
            continue
        assert x <= tol or s.get("status") != "ok", (f, x, tol)
        checked += 1
    assert checked >= 50
    a = make_model(grain="cube8-bonded", v0=100.0)
    assert intact_overlap(make_model(grain="cube8-bonded", v0=200.0)) == \
        pytest.approx(2 * intact_overlap(a), rel=1e-12)
    # a cube of 8 spheres of D/2 has the mass of one sphere of D: the same depth in metres,
    # twice as many of its own d_p
    assert intact_overlap(a) == pytest.approx(
        2 * intact_overlap(make_model(grain="sphere", v0=100.0)), rel=1e-12)
