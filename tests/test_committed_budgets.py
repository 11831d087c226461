"""The issue's rule on committed data: every bonded run that a fracture figure or the readings
study shows as ok has its energy budget closed to energy.ENERGY_TOL (1% of the initial kinetic
energy) where its code judges one, and the code created no more than that by itself; a run
whose budget opened must be flagged (status unstable), never drawn as a result."""
import glob
import os

import pandas as pd
import pytest

from harness.io import RESULTS
from harness.run.energy import ENERGY_TOL

# every scale's and reading's table of the fracture figures (results/fig9/fig9.csv, the
# committed scale; fig9/smoke/, fig9/study/contact_sum/, ...) and the readings study
TABLES = sorted(os.path.relpath(p, RESULTS) for fig in ("fig9", "fig11", "fig12", "figA1")
                for p in glob.glob(os.path.join(RESULTS, fig, "**", fig + ".csv"),
                                   recursive=True)) + ["readings/readings.csv"]


def _judged(d: pd.DataFrame) -> pd.DataFrame:
    """ok rows whose budget is judged: LAMMPS' bpm/rotational reports no connector energy (its
    residual is their sum, recorded, not judged: run/energy.budget); YADE has none
    (energy.NOT_MEASURED); the readings study is the plugin's alone"""
    ok = d[d.status == "ok"]
    if "connector" in ok:
        ok = ok[ok.connector.isin(("plugin", "bond_gran"))]
    return ok


@pytest.mark.parametrize("table", TABLES)
def test_ok_runs_have_closed_budgets(table):
    ok = _judged(pd.read_csv(os.path.join(RESULTS, table)))
    assert len(ok) and ok.energy_residual_over_ke0.notna().all(), "a judged run without budget"
    assert (ok.energy_residual_over_ke0.abs() <= ENERGY_TOL).all(), \
        ok.loc[ok.energy_residual_over_ke0.abs() > ENERGY_TOL].iloc[:, :8]
    if "created_over_ke0" in ok:
        assert (ok.created_over_ke0.fillna(0.0) <= ENERGY_TOL).all()
