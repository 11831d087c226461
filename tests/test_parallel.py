"""More than one core (the throughput issue): LIGGGHTS and LAMMPS under mpirun, YADE with
threads, give the momenta of one rank; NP is refused before anything runs when it is not a
number of cores this machine has.

Tolerances: a slug is chaotic, so 2 ranks (another summation order, round-off) give another
realisation of the same impact, not the same numbers; their difference is held to sqrt(2)
times the smoke scale's seed-to-seed spread of that code and scene (sample std over packings
1-3 at t_e/10: harness/studies/tolerances.py, ranks.*; the spreads are in results/error_vs_runtime),
0.0036-0.0077 I0 for I_T/I0, 0.0042-0.030 I0 for (I_T^z - I_T^y)/I0. A single bonded grain
is not chaotic: 1 and 2 ranks agree to round-off (1e-6 I0 allowed)."""
import os

import numpy as np
import pytest

from harness.run import codes
from harness.studies import sweep, tolerances
from harness.run import impact, watch
from harness.model.params import ParameterError

from test_bonded import one_grain

pytestmark = pytest.mark.codes
TWO_CORES = pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores")


def _slug(code, grain, alpha, np_, tmp_path):
    c = sweep.case(code if code != "yade" else "yade", grain, alpha, 1.0, "smoke")
    s = impact.run_case(code, grain, alpha, "smoke", c.model, str(tmp_path / f"{code}_{np_}"),
                        np=np_)
    assert s["status"] == "ok", s.get("reason")
    assert s["ranks"] == np_
    return s


@TWO_CORES
@pytest.mark.parametrize("code, grain, alpha", [("liggghts", "rod3", 45.0),
                                                ("yade", "sphere", 90.0)])
def test_two_ranks_give_the_momenta_of_one(code, grain, alpha, tmp_path):
    one, two = (_slug(code, grain, alpha, n, tmp_path) for n in (1, 2))
    tolerances.check(f"ranks.{code}.{grain}.IT_over_I0", two["IT_over_I0"] - one["IT_over_I0"])
    zy = [s["IT_z_over_I0"] - s["IT_y_over_I0"] for s in (one, two)]
    tolerances.check(f"ranks.{code}.{grain}.IT_z_minus_y_over_I0", zy[1] - zy[0])
    # the balance closes in each (watch.BALANCE_TOL), whatever the ranks
    assert two["momentum_balance_error"] <= watch.BALANCE_TOL


@TWO_CORES
def test_lammps_two_ranks_on_one_bonded_grain(tmp_path, monkeypatch):
    one = one_grain("lammps", "rod3-bonded", tmp_path / "np1", 100.0)
    monkeypatch.setenv(codes.NP_ENV, "2")       # how `NP=2 make ...` reaches the harness
    two = one_grain("lammps", "rod3-bonded", tmp_path / "np2", 100.0)
    assert two["ranks"] == 2
    assert two["n_bonds_broken"] == one["n_bonds_broken"] > 0
    assert two["IT_over_I0"] == pytest.approx(one["IT_over_I0"], abs=1e-6)


@pytest.mark.parametrize("bad", ["0", "-1", "two", "4096"])
def test_bad_np_is_refused_before_anything_runs(bad, tmp_path, monkeypatch):
    monkeypatch.setenv(codes.NP_ENV, bad)
    c = sweep.case("liggghts", "sphere", 90.0, 1.0, "smoke")
    with pytest.raises(ParameterError, match="NP"):
        impact.run_case("liggghts", "sphere", 90.0, "smoke", c.model, str(tmp_path / "x"))
    assert not os.path.exists(tmp_path / "x")
    with pytest.raises(ParameterError, match="NP"):
        sweep.run([c])
