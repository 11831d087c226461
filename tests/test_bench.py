"""The benchmark's bookkeeping (harness/studies/bench.py), without timing anything: what it plans to
run, the stacked slug of the grain-count series, and the medians/ratios/fits on made-up runs
whose answers are known exactly."""
import json

import numpy as np
import pandas as pd
import pytest

from harness.studies import bench


def test_plan_covers_codes_grains_scales_ranks_and_stacks():
    todo = bench.plan(["cost", "ranks", "grains"], ["smoke", "paper"],
                      ["sphere", bench.BONDED], repeats=3, paper_repeats=1)
    cost = [t for t in todo if t[3] == 1 and t[4] == 1]
    # bonded rods: YADE, LAMMPS and LIGGGHTS' bond package, never at paper scale; rigid: YADE
    # and LIGGGHTS
    assert {t[0] for t in cost if t[1] == bench.BONDED} == {"yade", "lammps", "liggghts"}
    assert not [t for t in cost if t[1] == bench.BONDED and t[2] == "paper"]
    assert len([t for t in cost if t[1] == "sphere" and t[2] == "smoke"]) == 6   # 2 codes x 3
    assert len([t for t in cost if t[1] == "sphere" and t[2] == "paper"]) == 2   # 1 repeat
    assert todo[-1][1] == bench.BONDED          # the dearest last
    assert {t[3] for t in todo} == {1, 2} and {t[4] for t in todo} == {1, *bench.STACKS}


def test_plan_tune_check_and_profile_follow_the_scenes_asked_for():
    """the tuning check and the profile run once per code and scene, only for the grains and
    scales asked for; a profiled run changes no setting"""
    todo = bench.plan(["tune", "profile"], ["study", "paper"], ["sphere", "rod3", "cube8"],
                      repeats=3, paper_repeats=1)
    prof = [t for t in todo if t[6] == bench.PROFILE]
    assert len(prof) == 2 * len(bench.PROFILE_SCENES) and {t[5] for t in prof} == {0}
    check = [t for t in todo if t[6] == (("binsize_over_dp", 1.3),) and t[1] != bench.TUNE_GRAIN]
    assert sorted({(t[1], t[2]) for t in check}) == [("cube8", "study"), ("sphere", "paper")]
    assert len([t for t in check if t[2] == "paper"]) == 1       # paper_repeats
    small = bench.plan(["tune", "profile"], ["study"], ["rod3"], repeats=3, paper_repeats=1)
    assert not [t for t in small if t[1] != "rod3" or t[2] != "study"]


def test_stacked_slug_is_the_same_grains_further_up():
    case = bench._case("liggghts", "sphere", "smoke")
    p = bench._stacked(case, 3)
    from harness.slug import build as slug
    from harness.slug.packing import Packing
    one = Packing.read(slug.get(case.spec, progress=lambda s: None))
    assert p.n_grains == 3 * one.n_grains and p.n_sub == 3 * one.n_sub
    shift = case.spec.slug_L + 2 * one.radius.max()
    assert np.allclose(p.pos[2 * one.n_sub:], one.pos + [0, 0, 2 * shift])
    # no two copies overlap: the lowest sphere of a copy is above the highest of the one below
    lo = p.pos[one.n_sub:2 * one.n_sub, 2].min() - one.radius.max()
    hi = p.pos[:one.n_sub, 2].max() + one.radius.max()
    assert lo > hi


def test_medians_ratios_speedup_and_exponent():
    rows = []
    for code, f in (("yade", 3.0), ("liggghts", 1.0)):
        for n, steps in ((100, 1000), (1000, 2000), (10000, 4000)):
            for rep, jitter in enumerate((0.9, 1.0, 1.3)):   # the median is the middle one
                cpu = f * 1e-6 * n ** 1.05 * steps * jitter
                rows.append({"code": code, "grain": "sphere", "scale": str(n), "stack": 1,
                             "ranks": 1, "repeat": rep, "n_grains": n, "n_subparticles": n,
                             "steps": steps, "wall_s": cpu, "cpu_s": cpu, "solver_s": cpu,
                             "harness_s": 0.01 * cpu, "max_rss_mb": 100.0,
                             "subparticle_steps_per_s": n * steps / cpu,
                             "outside_solver_share": 0.01})
        rows.append({**rows[-2], "ranks": 2, "wall_s": rows[-2]["wall_s"] / 1.6})
    med = bench.medians(pd.DataFrame(rows))
    one = med[med.ranks == 1]
    assert np.allclose(one[one.code == "yade"].yade_over_other_cpu, 3.0)
    two = med[med.ranks == 2]
    assert np.allclose(two.speedup_wall_vs_1, 1.6)
    fit = bench.scaling(med).set_index("code")
    assert fit.loc["yade", "exponent_cpu_per_step"] == pytest.approx(1.05, abs=1e-9)
    # per case: N^1.05 x steps, steps ~ N^0.301 here
    assert fit.loc["liggghts", "exponent_cpu_per_case"] > 1.3
    loc = bench.local_scaling(med)
    y = loc[loc.code == "yade"]
    assert len(y) == med[(med.code == "yade") & (med.ranks == 1)].n_grains.nunique() - 1
    assert np.allclose(y.exponent_cpu_per_step, 1.05)


def test_tuning_verdicts():
    """faster beyond the repeats' scatter and within the seed spread: keep; otherwise not"""
    rows = []
    for setting, cpu, it in (("default", [10.0, 10.2, 9.9], 0.800),
                             ("skin_over_dp = 0.2", [8.0, 8.1, 7.9], 0.802),
                             ("skin_over_dp = 0.5", [9.95, 10.0, 10.1], 0.801),
                             ("binsize_over_dp = 4", [7.0, 7.0, 7.0], 0.830)):
        for c in cpu:
            rows.append({"code": "liggghts", "grain": bench.TUNE_GRAIN,
                         "scale": bench.TUNE_SCALE, "stack": 1, "ranks": 1, "tuning": setting,
                         "cpu_s": c, "IT_over_I0": it})
    # a check scene (paper-scale spheres, one run each) judged by its own spread; a scene
    # with default runs only gives no rows
    for setting, it in (("default", 0.700), ("binsize_over_dp = 1.3", 0.7004)):
        rows.append({"code": "liggghts", "grain": "sphere", "scale": "paper", "stack": 1,
                     "ranks": 1, "tuning": setting, "cpu_s": 20.0 if setting == "default"
                     else 16.0, "IT_over_I0": it})
    rows.append({"code": "yade", "grain": "cube8", "scale": "study", "stack": 1, "ranks": 1,
                 "tuning": "default", "cpu_s": 1.0, "IT_over_I0": 0.7})
    spread = {("liggghts", bench.TUNE_GRAIN, bench.TUNE_SCALE): 0.005,
              ("liggghts", "sphere", "paper"): 0.0003}
    tt = bench.tuning_table(pd.DataFrame(rows), spread)
    assert set(tt.grain) == {bench.TUNE_GRAIN, "sphere"}
    sph = tt[tt.grain == "sphere"].set_index("setting")
    assert sph.loc["binsize_over_dp = 1.3", "verdict"] == "changes I_T"   # 0.0004 > 0.0003
    t = tt[tt.grain == bench.TUNE_GRAIN].set_index("setting")
    assert t.loc["skin_over_dp = 0.2", "verdict"] == "keep"
    assert t.loc["skin_over_dp = 0.5", "verdict"] == "no gain"
    assert t.loc["binsize_over_dp = 4", "verdict"] == "changes I_T"
    assert t.loc["skin_over_dp = 0.2", "speedup"] == pytest.approx(10.0 / 8.0)


def test_bad_tuning_refused():
    from harness.run import runners as impact
    from harness.model.params import ParameterError
    with pytest.raises(ParameterError, match="skin_over_dp"):
        impact.tuning_values({"skin_over_dp": 5.0})
    with pytest.raises(ParameterError, match="allowed"):
        impact.tuning_values({"collider": 1})


def test_adopted_setting_is_per_code_and_grain_and_given_ones_win():
    # the cubes' skin (SHAPE_TUNING) applies to LIGGGHTS' rigid cubes only; the bench passes
    # the global settings explicitly, so its "default" is the same setting for every run
    from harness.run import runners
    glob = runners.global_tuning()
    cube = runners.tuning_values(None, "liggghts", "cube8")
    assert cube == {**glob, **runners.SHAPE_TUNING[("liggghts", "cube8")]} != glob
    for code, grain in (("yade", "cube8"), ("liggghts", "rod3"), ("liggghts", "cube8-bonded"),
                        ("liggghts-ms", "cube8")):
        assert runners.tuning_values(None, code, grain) == glob
    assert runners.tuning_values(glob, "liggghts", "cube8") == glob


def test_profile_table_reads_engine_times():
    """the timed wrapper's line is parsed; the engines' rest is the scene's Python"""
    log = "IMPACT OVER case\nENGINE TIMES " + json.dumps(
        {"ForceResetter": 1.0, "InsertionSortCollider": 3.0, "InteractionLoop": 4.0,
         "NewtonIntegrator": 1.0, "total": 10.0})
    t = bench.engine_times({"log_tail": log})
    df = pd.DataFrame([{"code": "yade", "grain": "sphere", "scale": "paper",
                        "tuning": "profile", "n_grains": 100, "steps": 1000,
                        "engine_times": t},
                       {"code": "yade", "grain": "sphere", "scale": "paper",
                        "tuning": "default", "n_grains": 100, "steps": 1000,
                        "engine_times": None}])
    p = bench.profile_table(df).set_index("engine")
    assert p.share.sum() == pytest.approx(1.0)
    assert p.loc["scene Python", "cpu_s"] == pytest.approx(1.0)
    assert p.loc["InteractionLoop", "us_per_step_grain"] == pytest.approx(4e6 / 1e5)
    lig = bench.engine_times({"code": "liggghts", "code_timers_s": {"Pair": 1.0, "Other": 3.0}})
    assert lig == {"Pair": 1.0, "Other": 3.0, "total": 4.0}
    with pytest.raises(ValueError, match="ENGINE TIMES"):
        bench.engine_times({"log_tail": "IMPACT OVER case"})


def test_liggghts_timers_summed_over_chunks():
    """the breakdown LIGGGHTS prints after each run command, summed over the chunks"""
    from harness.run import runners as impact
    one = ("Loop time of 0.5 on 1 procs for 100 steps with 437 atoms\n\n"
           "Pair  time (%) = 0.1 (20)\nNeigh time (%) = 0.05 (10)\n"
           "Comm  time (%) = 0.01 (2)\nOutpt time (%) = 0.001 (0.2)\n"
           "Other time (%) = 0.339 (67.8)\n")
    t = impact.liggghts_timers("step ...\n" + one + "thermo\n" + one)
    assert t == pytest.approx({"Pair": 0.2, "Neigh": 0.1, "Comm": 0.02, "Outpt": 0.002,
                               "Other": 0.678})
    assert impact.liggghts_timers("no table") == {}


def test_watch_part_pairs_each_paper_case_and_its_table_compares_them():
    """the watch part runs each paper-scale LIGGGHTS case twice (watch sampled, every step),
    and its table gives the every-step run's cost against the sampled one's"""
    import pandas as pd
    from harness.studies import bench
    todo = bench.plan(["watch"], ["paper"], ["sphere", "rod3", "cube8"], 3, 1)
    assert [(t[1], t[6]) for t in todo] == [
        (g, v) for g in ("sphere", "rod3", "cube8")
        for v in bench.watch_variants("liggghts", g)]
    assert {t[6][:1] for t in todo if t[1] == "cube8"} == {bench.SAMPLED, bench.EVERY_STEP}
    assert bench.plan(["watch"], ["study"], ["cube8"], 3, 1) == []
    df = pd.DataFrame({"code": "liggghts", "grain": "cube8", "scale": "paper",
                       "tuning": ["sampled = 1", "watch_every = 1", "default"],
                       "cpu_s": [100.0, 125.0, 90.0], "IT_over_I0": [0.79, 0.79, 0.78]})
    t = bench.watch_table(df)
    assert list(t.cpu_over_sampled) == [1.0, 1.25] and list(t.IT_minus_sampled) == [0.0, 0.0]
