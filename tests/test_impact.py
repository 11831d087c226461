"""Slug impacts at smoke scale in YADE and LIGGGHTS (the rigid-grain issue, first part): the
frictionless momentum split of eq. (3.4), the normal-impact momentum, the momentum balance, and
the two codes on the same packing."""
import json
import math
import os
import subprocess
import sys

import pytest

from harness.studies import tolerances
from harness.run import impact, watch
from harness.model.params import make_model

pytestmark = pytest.mark.codes
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_runs = {}


def run(code, grain, alpha, mu_T, tmp_path_factory):
    key = (code, grain, alpha, mu_T)
    if key not in _runs:
        out = tmp_path_factory.mktemp("impact")
        m = make_model(grain=grain, mu_T=mu_T, alpha=alpha)
        _runs[key] = impact.run_case(code, grain, alpha, "smoke", m, str(out))
    return _runs[key]


@pytest.mark.parametrize("code", ["yade", "liggghts"])
@pytest.mark.parametrize("alpha", [45.0, 30.0])
def test_frictionless_split(code, alpha, tmp_path_factory):
    """mu_T = 0: the target force is along its normal, so I_T^z / I_T^y = tan(alpha) exactly
    (eq. 3.4); grains touching the target's edges are the only exception (tolerance 1%). The
    magnitude is I0 sin(alpha) with no rebound, and more with some: at least that, at most
    (1 + e_target) I0 sin(alpha). Within those bounds: the code's own measured value for this
    packing, to its seed spread (harness/studies/tolerances.py, impact.split<alpha>.<code>)."""
    s = run(code, "sphere", alpha, 0.0, tmp_path_factory)
    assert s["status"] == "ok", s
    a = math.radians(alpha)
    assert s["IT_z_over_I0"] / s["IT_y_over_I0"] == pytest.approx(math.tan(a), rel=0.01)
    e_t = make_model().restitution("target")
    assert math.sin(a) <= s["IT_over_I0"] <= (1 + e_t) * math.sin(a)
    tolerances.check(f"impact.split{alpha:g}.{code}", s["IT_over_I0"])


@pytest.mark.parametrize("code", ["yade", "liggghts"])
def test_normal_impact(code, tmp_path_factory):
    """alpha = 90: I_T/I0 between 1 (no rebound) and 1 + e_target; with mu_T = 0 no momentum
    goes along the target (J_T^y/I0 below 1%, edge contacts only) and I_T^y ~ 0. Within the
    bounds: the code's own measured value for this packing, to its seed spread
    (harness/studies/tolerances.py, impact.normal.<code>)."""
    s = run(code, "sphere", 90.0, 0.0, tmp_path_factory)
    assert s["status"] == "ok", s
    assert 1.0 <= s["IT_over_I0"] <= 1 + make_model().restitution("target")
    tolerances.check(f"impact.normal.{code}", s["IT_over_I0"])
    assert s["JT_y_over_I0"] < 0.01 and abs(s["IT_y_over_I0"]) < 0.01
    assert s["momentum_balance_error"] < tolerances.TABLE["balance.watch"].value


@pytest.mark.parametrize("grain", ["sphere", "rod3", "cube8"])
def test_codes_agree_on_the_same_packing(grain, tmp_path_factory):
    """45 deg, mu_T = 1, the same smoke packing: YADE and LIGGGHTS integrate the same law
    (tests/test_verification.py), so their momenta differ by chaos: two realisations, each
    with its seed spread. Measured on 437 grains, packings 1-3: L - Y within 0.001-0.013 I0 for
    I_T (cubes: LIGGGHTS above YADE on all three), 0.018 I0 for a component; declared
    tolerance 2 sigma_d (0.014 I0 for I_T, 0.020 and 0.024 for I_T^z and I_T^y:
    harness/studies/tolerances.py, cross_code.*)."""
    y = run("yade", grain, 45.0, 1.0, tmp_path_factory)
    g = run("liggghts", grain, 45.0, 1.0, tmp_path_factory)
    assert y["status"] == g["status"] == "ok"
    assert y["packing_key"] == g["packing_key"] and y["n_subparticles"] == g["n_subparticles"]
    # the target's impulse is minus the slug's momentum change: exactly in YADE (1e-15), and in
    # LIGGGHTS up to the velocity-dependent force recomputed at the start of each chunk (1e-5;
    # it was 6e-4 to 1e-3 for rigid grains while fix rigid stood before the wall in the deck)
    assert y["momentum_balance_error"] < tolerances.TABLE["balance.yade"].value
    assert g["momentum_balance_error"] < tolerances.TABLE["balance.liggghts"].value
    for q in ("IT_over_I0", "IT_z_over_I0", "IT_y_over_I0"):
        tolerances.check(f"cross_code.{q}", g[q] - y[q])


@pytest.mark.parametrize("grain", ["sphere", "rod3"])
def test_lammps_rigid_grains_on_the_same_packing(grain, tmp_path_factory):
    """LAMMPS (fix rigid/small; spheres fix nve/sphere), the third rigid-grain code, on the same
    smoke packing as YADE at 45 deg, mu_T = 1: the target's impulse is minus the slug's
    momentum change to round-off (harness/studies/tolerances.py, balance.lammps), and the
    momenta differ from YADE's by chaos, within the declared cross-code tolerance (cross_code.*,
    measured between YADE and LIGGGHTS; LAMMPS minus YADE measured +0.0007 I0 spheres,
    -0.0038 rods). Cubes take two minutes here and are left to the sweeps."""
    y = run("yade", grain, 45.0, 1.0, tmp_path_factory)
    lm = run("lammps", grain, 45.0, 1.0, tmp_path_factory)
    assert y["status"] == lm["status"] == "ok"
    assert lm["packing_key"] == y["packing_key"]
    # round-off where the balance is taken after the impact; before it (grains that left the
    # box early), the chunk boundary's averaged force row leaves a quarter step of the setup's
    # recomputed dashpot force in it (which of the two depends on the realisation)
    after = lm["momentum_balance_step"] == lm["steps"]
    bal = "balance.lammps" if after else "balance.lammps_mid_impact"
    assert lm["momentum_balance_error"] < tolerances.TABLE[bal].value
    assert abs(lm["energy_budget"]["residual_over_ke0"]) < lm["energy_budget"]["tolerance"]
    for q in ("IT_over_I0", "IT_z_over_I0", "IT_y_over_I0"):
        tolerances.check(f"cross_code.{q}", lm[q] - y[q])


def test_lammps_force_log_one_row_per_step():
    """LAMMPS' fix print prints a chunk's first step twice (at the step, and at the next run's
    setup): one row per step remains, their mean"""
    import pandas as pd
    from harness.run.runners import one_row_per_step
    f = pd.DataFrame({"step": [1, 2, 2, 3], "fbz": [1.0, 2.0, 4.0, 5.0]})
    g = one_row_per_step(f)
    assert g.step.tolist() == [1, 2, 3] and g.fbz.tolist() == [1.0, 3.0, 5.0]
    assert one_row_per_step(g) is g


def test_summary_has_provenance(tmp_path):
    out = tmp_path / "case"
    r = subprocess.run([sys.executable, "-m", "harness", "run", "--code", "liggghts", "--grain",
                        "sphere", "--alpha", "45", "--set", "mu_T=0.5", "--out", str(out)],
                       cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    s = json.load(open(out / "summary.json"))
    for k in ("code", "code_version", "parameters", "seed", "dt", "steps", "n_grains",
              "n_subparticles", "wall_s", "status", "IT_z_over_I0", "IT_y_over_I0",
              "IT_over_I0", "JT_y_over_I0"):
        assert k in s
    assert s["parameters"]["values"]["mu_T"] == 0.5 and s["parameters"]["values"]["alpha"] == 45
    assert os.path.exists(out / "forces.csv")


def test_multisphere_bodies(tmp_path_factory):
    """LIGGGHTS fix multisphere bodies from LIGGGHTS' own insertion (the statistical check of
    the rigid-body treatment): every grain asked for is inserted, the frictionless split holds
    for them as for the packing's bodies (I_T^z / I_T^y = tan 45 deg within 1%, edge contacts
    only), and the target impulse balances the bodies' momentum change (1e-4 I0, as fix rigid)."""
    s = run("liggghts-ms", "rod3", 45.0, 0.0, tmp_path_factory)
    assert s["status"] == "ok", s
    assert s["multisphere"]["grains_inserted"] == s["multisphere"]["grains_wanted"]
    assert s["IT_z_over_I0"] / s["IT_y_over_I0"] == pytest.approx(1.0, rel=0.01)
    assert s["momentum_balance_error"] < 1e-4


@pytest.mark.parametrize("args", [["--alpha", "120"], ["--set", "Kn=-1"],
                                  ["--set", "normal_force=unclipped", "--code", "yade"],
                                  ["--code", "liggghts-ms"]])
def test_refused_run_writes_no_summary(tmp_path, args):
    out = tmp_path / "case"
    base = ["--code", "liggghts"] if "--code" not in args else []
    r = subprocess.run([sys.executable, "-m", "harness", "run", *base, "--grain", "sphere",
                        *args, "--out", str(out)], cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert not out.exists()


@pytest.mark.parametrize("code", ["yade", "liggghts"])
def test_too_large_step_is_caught(code, tmp_path):
    """a step of 1.5 x the critical one (asked for with the explicit override): the contact
    springs blow up, the kinetic energy grows (51x and 87x measured) and the run is reported
    unstable with the reason, never as a result."""
    m0 = make_model()
    m = make_model(alpha=90.0, mu_T=0.0, dt_over_te=1.5 * m0.dt_critical / m0.t_e,
                   allow_unsafe_dt=True)
    s = impact.run_case(code, "sphere", 90.0, "smoke", m, str(tmp_path))
    assert s["status"] == "unstable" and "kinetic energy" in s["reason"], s["reason"]
    assert s["ke_max_over_ke0"] > 1 + watch.KE_TOL and "log_tail" in s


@pytest.mark.parametrize("code", ["yade", "liggghts"])
def test_deep_overlap_is_caught(code, tmp_path):
    """a spring 100x softer (stable, but at 100 m/s the grains sink through the target:
    overlaps of 10x the 11% of d_p of the paper's spring): reported unstable by the overlap
    watch (YADE's facet contact ends at the radius, 0.5 d_p; the bound is 0.4 d_p)."""
    m = make_model(alpha=90.0, Kn=make_model().Kn / 100)
    s = impact.run_case(code, "sphere", 90.0, "smoke", m, str(tmp_path))
    assert s["status"] == "unstable" and "overlapped the target" in s["reason"], s["reason"]
    assert s["max_target_overlap_over_dp"] > watch.OVERLAP_TOL


def test_paper_spring_stays_within_the_watch(tmp_path_factory):
    """the paper's spring at 100 m/s: target overlaps of about 11% of d_p (v0 sqrt(m_p/Kn)
    for a lone sphere is 0.11 d_p) and no kinetic-energy gain, in both codes."""
    for code in ("yade", "liggghts"):
        s = run(code, "sphere", 90.0, 0.0, tmp_path_factory)
        m = make_model()
        lone = m.v0 * (m.m_p / m.Kn) ** 0.5 / m.d_p
        assert s["max_target_overlap_over_dp"] == pytest.approx(lone, rel=0.25), code
        assert s["ke_max_over_ke0"] <= 1.0 + 1e-9, code


@pytest.mark.parametrize("dt_over_te", [0.2, 0.05, 0.0125])
def test_end_test_chunk_is_a_physical_time(dt_over_te):
    # the end test and the tail window are judged over the same physical time at every step:
    # 500 steps at the paper's t_e/10
    ref = make_model(grain="sphere")
    m = make_model(grain="sphere", dt_over_te=dt_over_te, allow_unsafe_dt=True)
    assert impact.chunk_steps(ref) == 500
    assert impact.chunk_steps(m) * m.dt == pytest.approx(500 * ref.dt, rel=1e-9)
