"""Bonded grains in both codes (the fracture issue): the connector's springs against the beam,
single grains against the target (intact slow, broken fast, the two codes agreeing, stiff
connectors giving the rigid clump), refusals before any code runs."""
import math

import numpy as np
import pytest

from harness.studies import bond_checks
from harness.run import energy, impact
from harness.model.grains import quat_between
from harness.slug.packing import single_grain
from harness.model.params import ParameterError, make_model

pytestmark = pytest.mark.codes

# orientations that load the connectors in bending and tension: the rod's axis in the target's
# slope plane at 45 deg, the cube turned 35 deg about (1, 1, 0.3)
_AX = np.array([1.0, 1.0, 0.3]) / np.linalg.norm([1.0, 1.0, 0.3])
ORIENT = {"rod3": quat_between([1, 0, 0], [0, 1, 1]),
          "cube8": np.r_[math.cos(math.radians(17.5)), math.sin(math.radians(17.5)) * _AX]}


def one_grain(code, grain, tmp_path, v0, failure="brittle", lammps_bond=None,
              options_extra=None, **values):
    opts = {"bond_failure": failure, **(options_extra or {})} if grain.endswith("bonded") else {}
    if lammps_bond:
        opts["lammps_bond"] = lammps_bond
    m = make_model(grain=grain, v0=v0, alpha=45.0, options=opts, **values)
    p = single_grain(m.shape, m.d_p, m.rho_p, [0, 0, 0], ORIENT[m.shape], [0, 0, -v0])
    s = impact.run_case(code, grain, 45.0, "single", m, str(tmp_path / f"{code}_{grain}"),
                        packing=p, max_time_over_L=40)
    assert s["status"] == "ok", s.get("reason")
    return s


@pytest.mark.parametrize("code", ["yade", "lammps", "liggghts"])
@pytest.mark.parametrize("mode", bond_checks.MODES)
def test_connector_springs_are_the_beams(code, mode):
    # a free bonded pair vibrating in one mode: the spring read back from its frequency
    # (integrator dispersion removed) is the beam's (LIGGGHTS' shear: its own G A/L); the
    # measurement is exact to ~1e-9, the 1e-5 allows for the amplitude's nonlinearity (1e-4 L,
    # 1e-3 rad)
    m = make_model(grain="rod3-bonded", options={"bond_failure": "elastic"})
    r = bond_checks.pair_stiffness(code, m, mode)
    assert abs(r["rel_error"]) < 1e-5, r


@pytest.mark.parametrize("code", ["lammps", "liggghts"])
@pytest.mark.parametrize("mode", ["axial", "bending"])
def test_brittle_connector_breaks_at_its_rules_load(code, mode):
    # a free pair whose first peak load is 0.3% below / above the code's breaking load: in
    # pure tension every code's rule is N_y; in pure bending M_p (bpm's sum, as YADE's) or the
    # first fibre's M_e = 0.59 M_p (bond_gran). 0.3%: the peak is resolved by 400 steps a
    # period, the integrator's error on it (w dt)^2 ~ 2.5e-4. YADE's brittle rule is its
    # BondWatch in the slug scene (not in its pair script): checked through the single grains
    m = make_model(grain="rod3-bonded", options={"bond_failure": "brittle"})
    assert not bond_checks.pair_breaks(code, m, mode, 0.997)
    assert bond_checks.pair_breaks(code, m, mode, 1.003)


@pytest.mark.parametrize("code", ["yade", "lammps", "liggghts"])
@pytest.mark.parametrize("grain", ["rod3", "cube8"])
def test_intact_slow_broken_fast(code, grain, tmp_path):
    # brittle connectors at the yield levels: 5 m/s leaves the grain whole; at 100 m/s a rod
    # loses both connectors and a cube exactly its four beams (two flakes; the 8 others stay).
    # LIGGGHTS' rule breaks at the first fibre's yield, compression counting: its rod loses a
    # connector at 5 m/s (measured; whole at 2, 3 and 4 m/s), so its slow run is at 4 m/s
    v_slow = 4.0 if (code, grain) == ("liggghts", "rod3") else 5.0
    slow = one_grain(code, grain + "-bonded", tmp_path / "slow", v_slow)
    assert slow["n_bonds_broken"] == 0 and slow["psi"] == 0.0
    fast = one_grain(code, grain + "-bonded", tmp_path / "fast", 100.0)
    assert fast["psi"] == 1.0
    # a budget where the code has one, else the summary says why not (run/energy.py); the
    # LIGGGHTS one is measured term by term (fix energy/budget), so it closes to the 1%
    for s in (slow, fast):
        assert (s.get("energy_budget") is None) == (code == "yade")
        assert ("energy_budget_not_measured" in s) == (code == "yade")
        if code == "liggghts":
            assert abs(s["energy_budget"]["residual_over_ke0"]) <= energy.ENERGY_TOL
    if grain == "rod3":
        assert fast["n_bonds_initial"] == 2 and fast["n_bonds_broken"] == 2
    else:
        assert (fast["n_bonds_initial"], fast["n_bonds_breakable"]) == (12, 4)
        assert fast["n_bonds_broken"] == 4 and fast["fragments_per_grain"] == {"2": 1}


@pytest.mark.parametrize("grain, failure, v0, tol", [
    # elastic connectors: the same linear model in both; measured 1.4e-4 (rod), 7e-4 (cube):
    # leap-frog against velocity Verlet and facets against a block region
    ("rod3", "elastic", 5.0, 2e-3), ("cube8", "elastic", 5.0, 2e-3),
    # brittle, well above the breaking speed: measured 4e-4 (rod), 2.3e-3 (cube); near the
    # breaking speed (50 m/s rods) the moment of failure decides and the codes differ by 1%
    ("rod3", "brittle", 100.0, 5e-3), ("cube8", "brittle", 100.0, 1e-2)])
def test_codes_agree_on_one_bonded_grain(grain, failure, v0, tol, tmp_path):
    y = one_grain("yade", grain + "-bonded", tmp_path, v0, failure)
    lm = one_grain("lammps", grain + "-bonded", tmp_path, v0, failure)
    assert y["n_bonds_broken"] == lm["n_bonds_broken"]
    assert lm["IT_over_I0"] == pytest.approx(y["IT_over_I0"], rel=tol)


@pytest.mark.parametrize("grain, failure, v0, tol", [
    # LIGGGHTS (bond_gran) against YADE and LAMMPS with the same four springs: bond_gran has
    # one shear spring, G A/L (bond_shear = parallel_bond), and breaks at the first fibre's
    # yield; elastic connectors, the two-code check's tolerance above (2e-3). Measured against
    # YADE 2.2e-6 (rod), 2.6e-5 (cube); against LAMMPS 1.4e-4, 7.9e-4 (LAMMPS' block region
    # against the facets, as above). With the default B31 shear spring in YADE and LAMMPS the
    # cube differs by 4.4e-3 (the rod by 7e-5): the shear spring's share
    ("rod3", "elastic", 5.0, 2e-3), ("cube8", "elastic", 5.0, 2e-3)])
def test_liggghts_agrees_with_both_codes_on_one_bonded_grain(grain, failure, v0, tol,
                                                              tmp_path):
    runs = {c: one_grain(c, grain + "-bonded", tmp_path, v0, failure,
                         options_extra={"bond_shear": "parallel_bond"})
            for c in ("yade", "lammps", "liggghts")}
    assert runs["liggghts"]["binary"].endswith("lmp_auto")
    assert runs["liggghts"]["code_version"].startswith("LIGGGHTS-PUBLIC-FIBERS")
    for c in ("yade", "lammps"):
        assert runs["liggghts"]["n_bonds_broken"] == runs[c]["n_bonds_broken"] == 0
        assert runs["liggghts"]["IT_over_I0"] == pytest.approx(runs[c]["IT_over_I0"], rel=tol)


@pytest.mark.parametrize("grain, v0, eps_f, broken, tol", [
    # plastic connectors, YADE (CohFrictPhys + BondWatch) against the beam/plastic plugin
    # through in.bonded_impact, at eps_f where connectors break and where none does; the
    # tolerances are the brittle check's above (rod 5e-3, cube 1e-2). Measured |dI_T|/I_T:
    # rod 20 m/s (vbar0 0.226): 2.1e-3, 1.7e-3, 1.7e-3; rod 100 m/s: 2.3e-3, 3.1e-3;
    # cube 50 m/s: 3.3e-3, 7.3e-3; cube 100 m/s: 5e-6, 6.5e-3, 6.5e-3. Not asserted, measured
    # (docs/bond-mapping.md section 9): they differ by 2-7% where a connector bends plastically
    # through 0.17-0.66 rad without failing (rod at 50 and 100 m/s, eps_f >= 0.1: the two
    # laws' rotation measures differ at second order) and for the cube at 100 m/s, eps_f = 1e-3
    # (5.7%: the same 4 beams fail, YADE's flakes stay on the plate 0.3 us longer)
    ("rod3", 20.0, 1e-3, 1, 5e-3), ("rod3", 20.0, 1e-2, 0, 5e-3), ("rod3", 20.0, 1.0, 0, 5e-3),
    ("rod3", 100.0, 1e-3, 2, 5e-3), ("rod3", 100.0, 1e-2, 1, 5e-3),
    ("cube8", 50.0, 1e-3, 4, 1e-2), ("cube8", 50.0, 1e-2, 0, 1e-2),
    ("cube8", 100.0, 1e-4, 4, 1e-2), ("cube8", 100.0, 1e-2, 1, 1e-2),
    ("cube8", 100.0, 0.1, 0, 1e-2)])
def test_yade_and_the_plugin_agree_on_one_plastic_grain(grain, v0, eps_f, broken, tol, tmp_path):
    y = one_grain("yade", grain + "-bonded", tmp_path, v0, "plastic", eps_f=eps_f)
    lm = one_grain("lammps", grain + "-bonded", tmp_path, v0, "plastic", eps_f=eps_f)
    assert lm["parameters"]["options"]["lammps_bond"] == "plugin"   # the default for plastic
    assert y["n_bonds_broken"] == lm["n_bonds_broken"] == lm["plugin_broken_count"] == broken
    assert y["psi"] == lm["psi"]
    assert lm["IT_over_I0"] == pytest.approx(y["IT_over_I0"], rel=tol)


@pytest.mark.parametrize("grain, v0, tol", [
    # two LAMMPS implementations of the same springs: the plugin's elastic mode (lammps_bond =
    # plugin) against bpm/rotational. Measured 1e-6 and 8e-6 at 5 m/s, 4e-5 and 1.7e-4 at 100
    # m/s (rod, cube): round-off and the two rotation measures at second order
    ("rod3", 5.0, 1e-4), ("cube8", 5.0, 1e-4), ("rod3", 100.0, 1e-3), ("cube8", 100.0, 1e-3)])
def test_plugin_elastic_mode_agrees_with_bpm(grain, v0, tol, tmp_path):
    bpm = one_grain("lammps", grain + "-bonded", tmp_path / "bpm", v0, "elastic")
    plg = one_grain("lammps", grain + "-bonded", tmp_path / "plugin", v0, "elastic", "plugin")
    assert bpm["parameters"]["options"]["lammps_bond"] == "bpm"     # the default for elastic
    assert plg["parameters"]["options"]["lammps_bond"] == "plugin"
    assert bpm["n_bonds_broken"] == plg["n_bonds_broken"] == 0
    assert plg["IT_over_I0"] == pytest.approx(bpm["IT_over_I0"], rel=tol)


@pytest.mark.parametrize("grain", ["rod3", "cube8"])
def test_stiff_connectors_give_the_rigid_grain(grain, tmp_path):
    # Kb_bar = 1000 at the step it needs (t_e/200) against the rigid clump at the same step:
    # measured 1e-4; the paper's Kb_bar = 10 is 0.8% (rod) and 1.2% (cube) softer than rigid
    dt = 0.05 * math.sqrt(10 / 1000)
    rigid = one_grain("yade", grain, tmp_path / "rigid", 5.0, dt_over_te=dt)
    stiff = one_grain("yade", grain + "-bonded", tmp_path / "stiff", 5.0, "elastic",
                      Kb_bar=1000.0, dt_over_te=dt)
    assert stiff["IT_over_I0"] == pytest.approx(rigid["IT_over_I0"], rel=1e-3)


def test_plastic_connectors_yield_then_fail(tmp_path):
    # YADE's elastic-perfectly plastic connector: at 50 m/s a rod's connectors yield in
    # bending; a ductile one (eps_f = 100%) survives with plastic rotation, a nearly brittle
    # one (eps_f = 0.1%) fails
    ductile = one_grain("yade", "rod3-bonded", tmp_path / "d", 50.0, "plastic", eps_f=1.0)
    assert ductile["n_bonds_broken"] == 0 and ductile["max_plastic_rotation"] > 1e-3
    brittle = one_grain("yade", "rod3-bonded", tmp_path / "b", 50.0, "plastic", eps_f=1e-3)
    assert brittle["n_bonds_broken"] >= 1


@pytest.mark.parametrize("code, grain, opts, match", [
    ("liggghts", "rod3-bonded", {}, "plastic cannot run in LIGGGHTS"),
    ("liggghts", "rod3-bonded", {"bond_failure": "elastic", "lammps_bond": "plugin"},
     "code liggghts has one connector law"),
    ("lammps", "rod3-bonded", {"bond_failure": "plastic", "lammps_bond": "bpm"},
     r"bpm/rotational has no plastic strain\); allowed with bond_failure = plastic: plugin"),
    ("lammps", "rod3-bonded", {"bond_failure": "brittle", "lammps_bond": "plugin"},
     "allowed with bond_failure = brittle: bpm"),
    ("lammps", "rod3-bonded", {"lammps_bond": "abaqus"}, "allowed: plugin, bpm"),
    ("yade", "rod3-bonded", {"bond_contact": "sum"}, "one interaction per pair"),
    ("yade", "rod3-bonded", {"bond_failure": "elastic", "lammps_bond": "plugin"},
     "chooses LAMMPS' bond style"),
    # measured unstable in a slug (params.measured_unstable): the default 100 m/s plastic run,
    # elastic connectors at any speed
    ("yade", "rod3-bonded", {}, "measured stable up to vbar0 = 0.226.*--code lammps"),
    ("yade", "cube8-bonded", {"bond_failure": "elastic"}, "elastic.*--code lammps"),
    # fibres yield in compression: without the contact beside them energy is created
    ("lammps", "rod3-bonded", {"bond_failure": "plastic", "bond_yield": "fibre"},
     "bond_yield = fibre needs bond_contact = sum")])
def test_refused_before_any_code_runs(code, grain, opts, match):
    with pytest.raises(ParameterError, match=match):
        impact.validate_case(code, grain, 45.0, make_model(grain=grain, alpha=45.0, options=opts))


def test_lammps_runs_the_plastic_connectors_with_the_plugin():
    # plastic: the plugin (bpm/rotational has no plasticity); brittle, elastic: bpm unless
    # chosen; the choice is in the LAMMPS summary's options, and out of the key's record
    # where it is the default (YADE's and the committed cases' keys unchanged)
    from harness.model import mapping
    m = make_model(grain="rod3-bonded", alpha=45.0)
    impact.validate_case("lammps", "rod3-bonded", 45.0, m)
    v = mapping.lammps_bond_vars(m)
    assert m.options["lammps_bond"] == "plugin"
    assert v["b_epsf"] == m.eps_f and v["b_ny"] == m.beam.N_y and v["b_ka"] == m.beam.k_axial
    assert "lammps_bond" not in m.record()["options"]
    assert m.record("lammps")["options"]["lammps_bond"] == "plugin"
    for fail in ("brittle", "elastic"):
        mb = make_model(grain="rod3-bonded", options={"bond_failure": fail})
        assert mb.options["lammps_bond"] == "bpm" and "b_kr" in mapping.lammps_bond_vars(mb)
    me = make_model(grain="rod3-bonded", options={"bond_failure": "elastic",
                                                  "lammps_bond": "plugin"})
    v = mapping.lammps_bond_vars(me)
    assert v["b_epsf"] == v["b_ny"] == "inf"
    assert me.record()["options"]["lammps_bond"] == "plugin"   # chosen: in the key
    assert mapping.LAMMPS_BOND_DECK == {"bpm": "in.bonded_impact",
                                        "plugin": "in.bonded_impact_plugin"}


def test_yade_refusal_is_for_slugs_and_the_measured_range():
    # one grain was measured stable (the tests above); plastic slugs at vbar0 <= 0.226 and
    # t_e/40 (every plastic case of Figs. 9, 11), brittle slugs at any speed, are run
    from harness.model.params import measured_unstable
    fast = make_model(grain="rod3-bonded", alpha=45.0)
    assert measured_unstable("yade", fast) and not measured_unstable("yade", fast, slug=False)
    assert not measured_unstable("lammps", fast)
    for g in ("rod3-bonded", "cube8-bonded"):
        assert not measured_unstable("yade", make_model(grain=g, vbar0=0.226))
        assert measured_unstable("yade", make_model(grain=g, vbar0=0.25))
    assert "t_e/40" in measured_unstable("yade", make_model(grain="rod3-bonded", vbar0=0.17,
                                                            dt_over_te=0.05))
    assert not measured_unstable("yade", make_model(grain="rod3-bonded",
                                                    options={"bond_failure": "brittle"}))
    assert not measured_unstable("yade", make_model(
        grain="rod3-bonded", options={"bond_failure": "elastic"}, allow_unstable=True))


def test_liggghts_elastic_refusal_is_the_measured_range():
    # with liggghts_fork/setup_bond_history.patch and slip_midpoint.patch the elastic cells of
    # Figs. 9 and 11 (rods, cubes, vbar0 0.113-0.226) and the stability map's rods at 100 m/s ran
    # ok with their budgets closed: those run, faster is refused before launch
    from harness.model.params import measured_unstable
    el = {"bond_failure": "elastic"}
    for g in ("rod3-bonded", "cube8-bonded"):
        for vb in (0.113, 0.17, 0.226):
            assert not measured_unstable("liggghts", make_model(grain=g, vbar0=vb, options=el))
        assert not measured_unstable("liggghts", make_model(grain=g, v0=100.0, options=el))
        why = measured_unstable("liggghts", make_model(grain=g, v0=150.0, options=el))
        assert "v0 = 150 m/s is refused for code liggghts" in why and "--code lammps" in why
    with pytest.raises(ParameterError, match="allowed for liggghts: brittle, v0 <= 100 m/s"):
        impact.validate_case("liggghts", "rod3-bonded", 45.0,
                             make_model(grain="rod3-bonded", v0=150.0, alpha=45.0, options=el))
    assert not measured_unstable("liggghts", make_model(grain="rod3-bonded", v0=150.0,
                                                        options=el), slug=False)


@pytest.mark.parametrize("code", ["yade", "lammps"])
def test_too_large_step_for_the_connectors_is_caught(code, tmp_path):
    # 1.5 x the grain's connector-mode critical step (the explicit override): the run watch
    # reports it unstable (kinetic energy gain), never a result
    ref = make_model(grain="rod3-bonded", options={"bond_failure": "elastic"})
    m = make_model(grain="rod3-bonded", v0=5.0, alpha=45.0, options={"bond_failure": "elastic"},
                   dt_over_te=1.5 * ref.dt_critical / ref.t_e, allow_unsafe_dt=True)
    p = single_grain(m.shape, m.d_p, m.rho_p, [0, 0, 0], ORIENT["rod3"], [0, 0, -5.0])
    s = impact.run_case(code, "rod3-bonded", 45.0, "single", m, str(tmp_path / code),
                        packing=p, max_time_over_L=40)
    assert s["status"] == "unstable", (s["status"], s.get("reason"))


@pytest.mark.parametrize("fig", ["fig9", "fig11", "figA1"])
def test_fracture_cases_validate_and_have_their_own_folders(fig):
    from harness.studies import fracture
    cases = fracture.FIGURE_CASES[fig]("smoke")
    refused = [c for c in cases if fracture.refused(c)]
    for c in cases:   # nothing else is refused later
        if c not in refused:
            impact.validate_case(c.code, c.grain, c.alpha, c.model)
    # the refused ones: YADE's elastic connectors (measured unstable in slugs), one per vbar0,
    # each listed with its reason, the same the run would give; LIGGGHTS' run (measured range)
    assert refused and all(c.code == "yade"
                           and dict(c.options)["bond_failure"] == "elastic" for c in refused)
    assert len(refused) == (1 if fig == "figA1" else 3)
    for c in refused:
        with pytest.raises(ParameterError, match="--code lammps"):
            impact.validate_case(c.code, c.grain, c.alpha, c.model)
    assert len({c.out_dir for c in cases}) == len(cases)
    # the stated velocities: vbar0 = v0 / sqrt(Y_b / rho_p), the paper's 0.226 among them
    if fig != "figA1":
        vb = sorted({round(c.model.vbar0, 3) for c in cases if c.model.bonded})
        assert vb == sorted(fracture.VBAR0) and 0.226 in vb


@pytest.mark.parametrize("argv, match", [
    (["--code", "liggghts", "--grain", "rod3-bonded"], "plastic cannot run in LIGGGHTS"),
    (["--code", "lammps", "--grain", "cube8-bonded", "--set", "lammps_bond=bpm"],
     "bpm/rotational has no plastic strain"),
    (["--code", "lammps", "--grain", "cube8-bonded", "--set", "lammps_bond=x"],
     "allowed: plugin, bpm"),
    (["--code", "yade", "--grain", "rod3", "--set", "eps_f=0.5"], "connectors"),
    (["--code", "yade", "--grain", "rod3-bonded", "--set", "vbar0=0.2", "--set", "v0=20"],
     "both given")])
def test_cli_refuses_bad_bonded_runs_before_anything_runs(argv, match, tmp_path, capsys):
    from harness import cli
    out = tmp_path / "run"
    assert cli.main(["run", "--alpha", "45", "--out", str(out)] + argv) == 2
    assert match in capsys.readouterr().err and not out.exists()


def _rod_vibration(amp, dt_over_te, tmp_path, steps=40000):
    """the free rod3-bonded rod of yade_scripts/bond_rod_vibration.py, its values from the
    parameter model (elastic connectors)"""
    from harness.studies.bond_checks import rod_vibration
    from harness.model.params import make_model
    m = make_model(grain="rod3-bonded", options={"bond_failure": "elastic"},
                   dt_over_te=dt_over_te)
    return rod_vibration(m, amp, steps, str(tmp_path))


def test_yade_connectors_conserve_energy_at_small_rotations(tmp_path):
    # a free bonded rod vibrating in bending at 2e-3 rad (the plastic connector's largest elastic
    # rotation: M_p / k_b) never regains more than its initial energy at t_e/80 (80,000 steps,
    # the same time as 40,000 at t_e/40)
    assert _rod_vibration(0.002, 0.0125, tmp_path, steps=80000) <= 1.0 + 1e-6


def test_yade_connectors_gain_energy_at_the_bonded_step_known_limitation(tmp_path):
    # at the bonded runs' t_e/40 the same rod gains energy even at 2e-3 rad with the model's
    # own springs (measured 2026-12-15: x1.030 over 40,000 steps, x1.008 at 5e-4 rad; with a
    # shear spring retyped as 0.2805 k_a instead of the model's 0.280549 k_a the gain vanished,
    # which is how an earlier version of this test passed): a step effect of YADE's incremental
    # law (none at t_e/80). If this fails, YADE's connectors may conserve energy: revisit.
    assert 1.01 < _rod_vibration(0.002, 0.025, tmp_path) < 1.1


def test_yade_connectors_gain_energy_at_large_rotations_known_limitation(tmp_path):
    # the measured limit of YADE 2023.02a's connector law (docs/bond-mapping.md): at 0.05 rad
    # the same rod gains energy at t_e/40 (why YADE's elastic connectors are unstable in slugs);
    # if this ever fails, YADE's elastic connectors may be usable: revisit the mapping
    ke = _rod_vibration(0.05, 0.025, tmp_path)
    assert not ke <= 1.5


def test_psi_above_the_energy_bound_is_flagged(tmp_path, monkeypatch):
    # eps_f = 200% at vbar0 = 0.226: a rod's kinetic energy pays for 6% of the plastic work
    # that fails one connector (bonds.energy_bound); a run reporting every grain broken made
    # energy and must not be a result (the code's bond state replaced by an all-broken one)
    real = impact.fracture_summary

    def all_broken(p, state):
        return real(p, state.assign(intact=0))
    monkeypatch.setattr(impact, "fracture_summary", all_broken)
    s = impact.run_case("lammps", "rod3-bonded", 45.0, "single",
                        make_model(grain="rod3-bonded", vbar0=0.226, alpha=45.0, eps_f=2.0,
                                   options={"bond_failure": "plastic"}),
                        str(tmp_path / "r"), packing=single_grain(
                            "rod3", make_model(grain="rod3").d_p, 2700.0, [0, 0, 0],
                            ORIENT["rod3"], [0, 0, -20.0]), max_time_over_L=40)
    assert s["energy_bound"]["psi_max"] == pytest.approx(0.0605, abs=5e-4)
    assert s["status"] == "unstable" and "exceeds" in s["reason"]


def test_plugin_with_the_contact_replaced_is_refused_where_it_created_energy():
    # smoke rods at the Appendix's 177 m/s: the budget opened by -10% (eps_f = 1) and -27%
    # (eps_f = 2) with the contact replaced, and closed to 3e-4 with it beside the connector
    # (measured_limits._plugin_replace); at section 4.1's speeds every eps_f closes
    def model(v0, eps_f, contact):
        return make_model(grain="rod3-bonded", alpha=45.0, v0=v0, eps_f=eps_f,
                          options={"bond_failure": "plastic", "bond_contact": contact})
    with pytest.raises(ParameterError, match="allowed: bond_contact = sum"):
        impact.validate_case("lammps", "rod3-bonded", 45.0, model(177.131, 1.0, "replace"))
    for ok in (model(177.131, 1.0, "sum"), model(177.131, 0.3, "replace"),
               model(19.9871, 2.0, "replace")):
        impact.validate_case("lammps", "rod3-bonded", 45.0, ok)


def test_liggghts_spinning_cube_creates_no_energy(tmp_path):
    # a rigid spin deforms no connector: bond_gran's springs may take no energy from nowhere.
    # One free cube at v0/d_p of the fastest impact (7.8e4 rad/s) about (1, 2, 3), 20,000 steps
    # at t_e/40: measured 2.2e-7 with liggghts_fork/slip_midpoint.patch (the bonds' centripetal
    # vibration, 6e-5 of the energy, integrated), 4.5e-3 without it (the end-of-step slip;
    # 2.4e-2 by 100,000 steps, then runaway: docs/bond-mapping.md section 5, defect 4)
    from harness.studies.bond_checks import spinning_grain
    from harness.studies.hand_run_checks import SPIN_STEPS, spin_case
    m, spin = spin_case()
    got = spinning_grain(m, spin, SPIN_STEPS, str(tmp_path))
    assert got["steps"] == SPIN_STEPS and got["bonds_elastic_max_over_ke0"] < 1e-3
    assert got["gain_max_over_ke0"] < 1e-5
