"""The work-precision bookkeeping of harness/studies/error_runtime.py on made-up runs whose errors are
known exactly: the reference is the finest step, an unstable step carries no error, and a coarse
step that lands near the reference by chance is not counted as accurate."""
import numpy as np
import pandas as pd

from harness.studies import error_runtime as er


def _runs(scene, code, values, statuses=None, spread=(0.0, 0.0)):
    label, grain, alpha, mu = scene
    rows = []
    for k, (dt, v) in enumerate(values.items()):
        rows.append({"scale": "smoke", "code": code, "grain": grain, "alpha": alpha, "mu_T": mu,
                     "seed": 1, "dt_over_te": dt,
                     "status": (statuses or {}).get(dt, "ok"), "IT_over_I0": v,
                     "IT_z_minus_y_over_I0": v / 2, "IT_y_over_z": 1.0, "psi": v / 4,
                     "wall_s": 100.0 / dt, "cpu_s": 100.0 / dt, "n_grains": 10, "out_dir": ""})
    fig_dt = er._spread_dt(grain)
    for seed, dv in zip((2, 3), spread):
        rows.append({**rows[0], "seed": seed, "dt_over_te": fig_dt,
                     "IT_over_I0": values[fig_dt] + dv, "status": "ok"})
    return pd.DataFrame(rows)


def test_bonded_scene_errors_unstable_step_and_cheapest():
    ref = 0.800
    runs = _runs(er.BONDED, "yade", {1 / 20: np.nan, 1 / 40: ref + 0.004, 1 / 80: ref - 0.015,
                                     1 / 160: ref},
                 statuses={1 / 20: "unstable"}, spread=(0.003, -0.003))
    err = er.errors(runs)
    assert set(err.scene) == {er.BONDED[0]}
    bad = err[err.status != "ok"]
    assert list(bad.dt_over_te) == [1 / 20] and bad.time_s.isna().all()
    ok = err[err.status == "ok"].set_index("dt_over_te")
    assert abs(ok.loc[1 / 40, "IT_over_I0_error"] - 0.004) < 1e-12
    assert abs(ok.loc[1 / 80, "psi_error"] - 0.015 / 4) < 1e-12
    # seed spread at the bonded grains' own step (t_e/40): std of ref+0.004 +- 0.003
    assert abs(ok.loc[1 / 40, "IT_over_I0_seed_spread"] - 0.003) < 1e-12
    ch = er.cheapest(err).set_index(["quantity", "tolerance_I0"])
    # 1%: t_e/80 misses it (0.015), so t_e/40 (0.004) does not count either
    assert ch.loc[("I_T/I0", 0.01), "cheapest"] == "-"
    assert ch.loc[("I_T/I0", 0.02), "cheapest"] == "smoke, dt = t_e/40"
    # psi errors are a quarter of these: 1% is reached at t_e/40
    assert ch.loc[("psi", 0.01), "cheapest"] == "smoke, dt = t_e/40"


def test_rigid_scene_reference_and_analytic_error():
    scene = er.SCENES[3]           # frictionless inclined spheres: I_T^y/I_T^z = cot 45 = 1
    runs = _runs(scene, "liggghts", {1 / 5: 0.9, 1 / 10: 0.809, 1 / 20: 0.8, 1 / 40: 0.8,
                                     1 / 80: 0.8})
    err = er.errors(runs)
    assert (err.reference_dt_over_te == 1 / 80).all()
    assert np.allclose(err.analytic_error, 0.0)
    assert "psi_error" not in err or err.psi_error.isna().all()
    ch = er.cheapest(err).set_index(["quantity", "tolerance_I0"])
    assert ch.loc[("I_T/I0", 0.01), "cheapest"] == "smoke, dt = t_e/10"
    assert ch.loc[("I_T/I0", 0.05), "cheapest"] == "smoke, dt = t_e/10"   # 1/5 is 0.1 off
