"""The sweep machinery (no code is run: impact.run_case is replaced): cases are cached by key,
failed ones are retried, a killed case leaves nothing; the figures' aggregation and the
report's verdicts on synthetic summaries."""
import json
import math
import os

import numpy as np
import pandas as pd
import pytest

from harness.run import codes
from harness.report import impact as report_impact
from harness.studies import sweep
from harness.run import impact, impulse, watch
from harness.report.figures_impact import aggregate


@pytest.fixture
def runs(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "RUNS", str(tmp_path))
    calls = []

    def fake_run_case(code, grain, alpha, scale, model, out_dir, snap_tbar=(), extra=None):
        calls.append((code, grain, alpha, model.mu_T))
        s = {"code": code, "grain": grain, "alpha_deg": alpha, "status": "ok", "reason": "",
             "IT_over_I0": 1.0, "JT_y_over_I0": 0.0, "wall_s": 0.0, **(extra or {})}
        os.makedirs(out_dir, exist_ok=True)
        with open(os.path.join(out_dir, "summary.json"), "w") as f:
            json.dump(s, f)
        return s
    monkeypatch.setattr(impact, "run_case", fake_run_case)
    return calls


def test_cases_run_once_and_resume(runs):
    cases = [sweep.case("yade", "sphere", 90, mu, "smoke") for mu in (0.0, 1.0)]
    sweep.run(cases, progress=lambda s: None)
    assert len(runs) == 2
    sweep.run(cases + [sweep.case("liggghts", "sphere", 90, 1.0, "smoke")],
              progress=lambda s: None)
    assert len(runs) == 3 and runs[-1][0] == "liggghts"   # only the new case ran


def test_failed_case_is_retried_and_changed_case_rerun(runs):
    c = sweep.case("yade", "sphere", 45, 1.0, "smoke")
    sweep.run([c], progress=lambda s: None)
    path = os.path.join(c.out_dir, "summary.json")
    s = json.load(open(path))
    s["status"] = "failed"
    json.dump(s, open(path, "w"))
    sweep.run([c], progress=lambda s: None)
    assert len(runs) == 2                          # a failure is not a result: run again
    s = json.load(open(path))
    s["case_key"] = "stale"
    json.dump(s, open(path, "w"))
    sweep.run([c], progress=lambda s: None)
    assert len(runs) == 3                          # made differently: run again


def test_key_tracks_what_determines_a_case():
    a = sweep.case("yade", "rod3", 45, 1.0, "smoke")
    assert a.key() == sweep.case("yade", "rod3", 45, 1.0, "smoke").key()
    for b in (sweep.case("yade", "rod3", 45, 0.5, "smoke"), sweep.case("liggghts", "rod3", 45,
              1.0, "smoke"), sweep.case("yade", "rod3", 45, 1.0, "smoke", seed=2),
              sweep.case("yade", "rod3", 30, 1.0, "smoke")):
        assert b.key() != a.key()


def test_figure_cases_share_the_snapshot_runs():
    # Figs. 5 and 7 are drawn from runs of Figs. 6 and 8: no case is run twice
    f5 = set(sweep.fig5_cases("smoke"))
    f7 = set(sweep.fig7_cases("smoke"))
    assert f5 <= set(sweep.fig6_cases("smoke")) and f7 <= set(sweep.fig8_cases("smoke"))
    assert all(c.snapshots == sweep.SNAP_TBAR for c in f5 | f7)


def test_paper_scale_set_is_liggghts_everything_and_yade_at_mu_1():
    # issue 18's set: the study scale's cases, less YADE away from mu_T = 1 / packing 1 and
    # the multisphere check; Figs. 5 and 7 still draw from runs of Figs. 6 and 8
    seeds = sweep.SPREAD_SEEDS
    for fig in ("fig6", "fig8"):
        study = sweep.FIGURE_CASES[fig]("study", seeds)
        paper = sweep.FIGURE_CASES[fig]("paper", seeds)
        strip = {(c.code, c.grain, c.alpha, c.mu_T, c.seed) for c in paper}
        want = {(c.code, c.grain, c.alpha, c.mu_T, c.seed) for c in study
                if c.code == "liggghts" or (c.code == "yade" and c.mu_T == 1.0 and c.seed == 1)}
        assert strip == want
        assert {c.code for c in paper} == {"yade", "liggghts"}
    for f5, f in (("fig5", "fig6"), ("fig7", "fig8")):
        assert set(sweep.FIGURE_CASES[f5]("paper")) <= set(sweep.FIGURE_CASES[f]("paper", seeds))


def test_time_series_is_exact_where_it_is_sampled():
    rng = np.random.default_rng(3)
    n = 2503
    f = pd.DataFrame({"step": np.arange(1, n + 1), **{k: rng.normal(size=n) for k in (
        "fbx", "fby", "fbz", "fux", "fuy", "fuz")}})
    ts = impulse.time_series(f, 1e-7, 2.0, max_rows=100)
    m = impulse.momenta(f, 1e-7, 2.0)
    assert len(ts) <= 101
    assert ts.iTz_over_I0.iloc[-1] == pytest.approx(m["IT_z_over_I0"], rel=1e-12)
    assert ts.iTy_over_I0.iloc[-1] == pytest.approx(m["IT_y_over_I0"], rel=1e-12)
    # the sampled mean forces integrate to the same impulse
    widths = np.diff(np.concatenate([[0], ts.t.to_numpy() / 1e-7]))
    assert -(ts.Fz * widths).sum() * 1e-7 / 2.0 == pytest.approx(m["IT_z_over_I0"], rel=1e-9)


def _agg(values):
    rows = []
    for code, grain, mu, seed, v in values:
        rows.append({"code": code, "grain": grain, "Phi": 1, "alpha": 90.0, "mu_T": mu,
                     "seed": seed, "status": "ok", "wall_s": 1.0, "IT_over_I0": v,
                     "IT_z_over_I0": v, "IT_y_over_I0": 0.0, "JT_y_over_I0": v / 10,
                     "IT_z_minus_y_over_I0": v})
    return aggregate(pd.DataFrame(rows))


def test_report_judges_differences_against_the_seed_spread():
    base = [("yade", "sphere", 1.0, s, 1.00 + 0.01 * s) for s in (1, 2, 3)]
    same = _agg(base + [("liggghts", "sphere", 1.0, s, 1.005 + 0.01 * s) for s in (1, 2, 3)])
    far = _agg(base + [("liggghts", "sphere", 1.0, s, 1.10 + 0.01 * s) for s in (1, 2, 3)])
    r1 = report_impact.compare(same)
    r2 = report_impact.compare(far)
    row = lambda r: r[r.quantity == "I_T/I0"].iloc[0]  # noqa: E731
    assert row(r1).verdict == "agree within noise"
    assert row(r2).verdict.startswith("differ")
    # noise of the difference of two 3-seed means with sample std 0.01 each
    assert row(r1).noise == pytest.approx(math.sqrt(2 * 0.01**2 / 3), rel=1e-9)
    assert row(r1).paper == 1.0


def test_one_seed_case_borrows_the_mu1_spread():
    vals = [("yade", "sphere", 1.0, s, 1.0 + 0.01 * s) for s in (1, 2, 3)]
    vals += [("liggghts", "sphere", 1.0, s, 1.0 + 0.01 * s) for s in (1, 2, 3)]
    vals += [("yade", "sphere", 0.0, 1, 1.0), ("liggghts", "sphere", 0.0, 1, 1.001)]
    r = report_impact.compare(_agg(vals))
    row = r[(r.mu_T == 0.0) & (r.quantity == "I_T/I0")].iloc[0]
    assert row.noise_from == "spread at mu_T = 1"
    assert row.noise == pytest.approx(math.sqrt(2) * 0.01, rel=1e-9)


def test_two_seeds_are_no_spread_to_judge_by():
    """two packings that happen to agree (sd 0.0001) would make a 0.005 difference '50 noise';
    with two seeds the verdict waits for the third"""
    vals = [("yade", "sphere", 1.0, 1, 1.0)]
    vals += [("liggghts", "sphere", 1.0, s, 1.005 + 0.0001 * s) for s in (1, 2)]
    row = lambda r: r[r.quantity == "I_T/I0"].iloc[0]  # noqa: E731
    assert row(report_impact.compare(_agg(vals))).verdict == "no spread measured"
    vals += [("liggghts", "sphere", 1.0, 3, 1.02)]
    r = row(report_impact.compare(_agg(vals)))
    assert r.noise_from == "liggghts spread for both" and r.verdict == "agree within noise"


def test_key_reads_commands_not_comments_or_hand_run_defaults(tmp_path, monkeypatch):
    deck = tmp_path / "in.x"
    base = "variable deck_dir index d\ninclude ${deck_dir}/defaults/x.in\nfix a all nve  # why\n"
    deck.write_text(base)
    c = sweep.case("liggghts", "sphere", 45, 1.0, "smoke")
    monkeypatch.setattr(sweep, "SCENE_FILES", {"liggghts": [str(deck)]})
    k0 = c.key()
    deck.write_text("# a new comment\n\n" + base.replace("# why", "# because") +
                    "variable procs_x index *\nprocessors ${procs_x} * 1\nvariable v index 3\n")
    assert c.key() == k0                       # comments, defaults, decomposition
    deck.write_text(base + 'print "a # inside quotes is text"\n')
    assert c.key() != k0                       # a command
    deck.write_text(base.replace("nve", "nve/sphere"))
    assert c.key() != k0


def test_a_deck_default_the_harness_does_not_pass_is_refused(tmp_path):
    (tmp_path / "defaults").mkdir()
    (tmp_path / "defaults" / "x.in").write_text("variable dt index 1e-7\nvariable kn index 1\n")
    (tmp_path / "in.x").write_text("variable deck_dir index .\n"
                                   "include ${deck_dir}/defaults/x.in\nvariable procs_x index *\n")
    args = ["-in", str(tmp_path / "in.x"), "-var", "deck_dir", str(tmp_path), "-var", "dt", "1"]
    assert codes.deck_defaults(str(tmp_path / "in.x"), str(tmp_path)) == {"deck_dir", "dt", "kn"}
    with pytest.raises(ValueError, match="does not pass kn"):
        codes.check_deck_defaults(args)
    codes.check_deck_defaults(args + ["-var", "kn", "2"])


def test_liggghts_watch_sampling_keeps_the_overlap_bound():
    m = sweep.case("liggghts", "sphere", 45, 1.0, "smoke").model
    every = watch.watch_steps(m)
    assert every == round(watch.WATCH_TE / m.dt_over_te) == 5
    # a half-sine overlap of the target contact's duration, sampled at the worst phase (the
    # peak midway between two readings), is seen at exactly the tightened bound's fraction
    T, dt = m.contact_time("target"), m.dt
    t = np.arange(0.0, T, every * dt) + (T / 2 - every * dt / 2) % (every * dt)
    seen = np.sin(np.pi * t / T).max()
    assert seen == pytest.approx(watch.overlap_tol(m, every) / watch.OVERLAP_TOL, rel=1e-9)
    assert watch.overlap_tol(m, 1) < watch.OVERLAP_TOL      # every step: nearly the bound
    assert watch.overlap_tol(m, 1) > 0.99 * watch.OVERLAP_TOL
