"""`python -m harness cases`: every study's cases from its declared tables, and each case's
state read from its summary's key."""
import json
import os

from harness.studies import catalogue, fracture, sweep


def test_every_study_lists_its_cases():
    for study in catalogue.studies():
        got = catalogue.rows(study, "smoke")
        assert got and {r["state"] for r in got} <= {"cached", "stale", "not run", "refused",
                                                     "failed"}, study
    # Fig. 9: three vbar0 x eight eps_f in two plastic codes, and the limits and references
    assert len(catalogue.rows("fig9", "smoke")) == len(
        set(fracture.FIGURE_CASES["fig9"]("smoke")))


def test_a_summary_with_another_key_is_stale(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "RUNS", str(tmp_path))
    case = sweep.FIGURE_CASES["fig6"]("smoke")[0]
    assert catalogue.state(case) == "not run"
    os.makedirs(case.out_dir)
    path = os.path.join(case.out_dir, "summary.json")
    for key, want in ((case.key(), "cached"), ("0" * 16, "stale")):
        with open(path, "w") as f:
            json.dump({"case_key": key, "status": "ok"}, f)
        assert catalogue.state(case) == want


def test_the_cost_of_a_case_is_the_median_of_its_kind(tmp_path, monkeypatch):
    """runs of the same code, grain, connector, scale, v0 and step: their median; another
    v0 is another kind; a run taken from another (cpu_s 0) and a failed run do not count"""
    import harness.io
    monkeypatch.setattr(harness.io, "RESULTS", str(tmp_path))
    cases = [c for c in fracture.FIGURE_CASES["fig9"]("study") if c.code == "yade"
             and dict(c.options).get("bond_failure") == "plastic" and c.seed == 1]
    fast, slow = (next(c for c in cases if abs(c.model.v0 - v) < 0.01) for v in (19.99, 15.03))
    low = next(c for c in cases if abs(c.model.v0 - 9.99) < 0.01)

    def run(name, case, cpu_s, status="ok"):
        d = tmp_path / "runs" / "study" / name
        d.mkdir(parents=True)
        m = case.model
        (d / "summary.json").write_text(json.dumps({
            "code": case.code, "grain": case.grain, "status": status, "cpu_s": cpu_s,
            "parameters": {"values": {"v0": m.v0, "dt_over_te": m.dt_over_te},
                           "options": dict(case.options)}}))

    run("a", fast, 100.0)
    run("b", fast, 300.0)
    run("c", fast, 0.0)                 # the same run as another eps_f
    run("d", fast, 5000.0, "failed")
    run("e", slow, 900.0)
    index = catalogue.cost_index("study")
    assert catalogue.estimate(fast, index) == 200.0
    assert catalogue.estimate(slow, index) == 900.0
    assert catalogue.estimate(low, index) is None


def test_the_default_scale_is_the_make_targets():
    """`python -m harness cases STUDY` lists what `make STUDY` would run: the paper's slug for
    Figs. 5-8, the fracture figures' committed scale, smoke for the other studies"""
    from harness.studies import sweep
    assert catalogue.default_scale("fig6") == sweep.DEFAULT_SCALE == "paper"
    assert catalogue.default_scale("fig9") == catalogue.default_scale("fig12") == "study"
    assert catalogue.default_scale("figA1") == "smoke"
    assert catalogue.default_scale("readings") == "smoke"
