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
