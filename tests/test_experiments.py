"""The experiments' own instruments (harness/studies/experiments.py): a wrapper that records
must leave the run as it is, and the failure steps read from each code mean the same thing."""
import os

import numpy as np
import pytest

from harness.model.params import make_model
from harness.run import impact
from harness.slug.packing import single_grain
from harness.studies.experiments import BREAK_FILE, STEP_WRAPPER, break_steps
from test_bonded import ORIENT


def _rod(code, out, **kw):
    m = make_model(grain="rod3-bonded", v0=100.0, alpha=45.0,
                   options={"bond_failure": "plastic"}, eps_f=1e-3)
    p = single_grain(m.shape, m.d_p, m.rho_p, [0, 0, 0], ORIENT[m.shape], [0, 0, -100.0])
    s = impact.run_case(code, "rod3-bonded", 45.0, "single", m, str(out), packing=p,
                        max_time_over_L=40, **kw)
    assert s["status"] == "ok", s.get("reason")
    return s


def test_break_times_wrapper_records_without_changing_the_run(tmp_path):
    # yade_scripts/break_times.py only notes O.iter when a connector breaks: the run must be
    # the scene's own, bit for bit (a single thread is deterministic)
    plain = _rod("yade", tmp_path / "plain")
    wrapped = _rod("yade", tmp_path / "wrapped", yade_wrapper=STEP_WRAPPER,
                   keep=(BREAK_FILE["yade"],))
    assert wrapped["IT_over_I0"] == plain["IT_over_I0"]
    assert wrapped["n_bonds_broken"] == plain["n_bonds_broken"] == 2
    b = break_steps("yade", os.path.join(tmp_path / "wrapped", BREAK_FILE["yade"]))
    assert len(b) == 2 and (b.step > 0).all() and (b.step < wrapped["steps"]).all()


def test_both_codes_break_the_same_connectors_at_the_same_step(tmp_path):
    # a lone rod at 100 m/s, eps_f = 0.1%: both connectors fail during the impact; measured
    # steps 152 / 226 (YADE) and 152 / 223 (the plugin): the failure instant differs by the
    # two moment laws' second-order rotation terms (docs/bond-mapping.md section 8), 1.3%
    # here; 3% allows for that, while a misread column (time for step, ids off by one) fails
    runs = {}
    for code in ("yade", "lammps"):
        _rod(code, tmp_path / code, yade_wrapper=STEP_WRAPPER if code == "yade" else None,
             keep=(BREAK_FILE[code],))
        runs[code] = break_steps(code, os.path.join(tmp_path / code, BREAK_FILE[code])) \
            .sort_values(["i", "j"]).reset_index(drop=True)
    y, lm = runs["yade"], runs["lammps"]
    assert list(zip(y.i, y.j)) == list(zip(lm.i, lm.j)) == [(0, 1), (1, 2)]
    for a, b in zip(y.step, lm.step):
        assert b == pytest.approx(a, rel=0.03)


def test_committed_step_gap_says_what_the_report_says():
    # results/experiments/step_gap (make exp-step-gap), the report's explanation of YADE's
    # extra failures: the plugin breaks nothing after the impact (t v0/L > 1) at either step;
    # YADE's failures after it fall with every halving of the step (its moment law's energy
    # gain), to none at t_e/160; during the impact the two break about as many: a count N of
    # rare failures differs by about sqrt(N) between realisations (the plugin's two steps:
    # 18, 20), so YADE's within 2 sqrt(N) of the plugin's mean; the t_e/40 runs are the
    # figures' own, bit for bit
    from harness.io import read_table
    from harness.studies.experiments import OUT, STEP_GAP
    g = read_table(os.path.join(OUT, STEP_GAP, "step_gap.csv"))
    assert (g.status == "ok").all()
    lm = g[g.code == "lammps"]
    y = g[g.code == "yade"].sort_values("dt_over_te", ascending=False)
    assert len(lm) >= 2 and len(y) >= 2
    assert (lm.broken_after_tbar1 == 0).all()
    late = y.broken_after_tbar1.to_numpy()
    assert (late[1:] < late[:-1]).all() and late[-1] == 0, late
    during = (g.n_bonds_broken - g.broken_after_tbar1)
    ref = during[g.code == "lammps"].mean()
    assert (abs(during[g.code == "yade"] - ref) <= 2 * np.sqrt(ref)).all()
    assert g[g.dt_over_te == 0.025].same_as_figure_run.astype(bool).all()


def test_yade_plastic_slugs_above_te160_say_their_psi_is_biased():
    # the step-gap measurement as a rule: YADE plastic slugs above t_e/160 carry psi_biased,
    # not a refusal (I_T/I0 is a result); at t_e/160, in the plugin, or for one grain: nothing
    from harness.model.measured_limits import psi_biased
    m = make_model(grain="rod3-bonded", vbar0=0.226, options={"bond_failure": "plastic"})
    assert "t_e/160" in psi_biased("yade", m) and "--code lammps" in psi_biased("yade", m)
    assert psi_biased("yade", m, slug=False) is None
    assert psi_biased("lammps", m) is None
    fine = make_model(grain="rod3-bonded", vbar0=0.226, options={"bond_failure": "plastic"},
                      dt_over_te=0.00625)
    assert psi_biased("yade", fine) is None
    brittle = make_model(grain="rod3-bonded", vbar0=0.226, options={"bond_failure": "brittle"})
    assert psi_biased("yade", brittle) is None
