"""The declared tolerances (harness/studies/tolerances.py; issue 17, item 5): every row has a value, a
quantity, a scale and a source that exists; the numbers agree with the committed files they
name; and each check fails when its quantity is moved by twice its measured spread (no code
runs here)."""
import json
import math
import os
import re

import pandas as pd
import pytest

from harness.studies import tolerances
from harness.run import watch
from harness.studies.tolerances import TABLE

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FILE = re.compile(r"\b((?:results|harness|tests|docs)/[\w./-]*\w\.(?:csv|json|py|md))")
SHIFTED = [n for n, t in TABLE.items() if t.spread is not None]


@pytest.mark.parametrize("name", list(TABLE))
def test_every_row_is_declared_with_its_source(name):
    t = TABLE[name]
    assert t.name == name and t.value > 0 and math.isfinite(t.value)
    assert t.quantity.strip() and t.scale.strip() and t.source.strip()
    named = FILE.findall(t.source + " " + t.ref_source)
    assert named, f"{name}: its source names no file"
    for f in named:
        assert os.path.exists(os.path.join(REPO, f)), f"{name}: {f} is not in the repository"


@pytest.mark.parametrize("name", SHIFTED)
def test_a_shift_of_twice_the_spread_fails(name):
    t = TABLE[name]
    assert t.spread > 0
    tolerances.check(name, t.measured)                 # the measured value passes
    moved = tolerances.shifted(name, 2.0)
    assert abs(moved - t.measured) == pytest.approx(2 * t.spread)
    assert not tolerances.within(name, moved)
    with pytest.raises(AssertionError, match=re.escape(name)):
        tolerances.check(name, moved)
    if t.measured == t.ref:                            # its own reference: either way fails
        assert not tolerances.within(name, t.measured - 2 * t.spread)


def test_check_names_the_tolerance_and_its_source():
    t = TABLE["impact.normal.yade"]
    with pytest.raises(AssertionError) as e:
        tolerances.check("impact.normal.yade", t.ref + 2 * t.spread)
    assert "impact.normal.yade" in str(e.value) and "MEASURED" in str(e.value)
    with pytest.raises(ValueError):                    # a bound, not a comparison
        tolerances.within("balance.watch", 0.0)


def test_measured_runs_are_the_committed_ones():
    """where results/error_vs_runtime holds the same smoke runs (t_e/10, packings 1-3), their
    momenta and seed spreads are those of MEASURED."""
    runs = pd.read_csv(os.path.join(REPO, tolerances.RUNS_CSV))
    runs = runs[(runs.scale == "smoke") & (runs.dt_over_te == 0.1)]
    seen = 0
    for r in runs.itertuples():
        key = f"{r.code} {r.grain} {r.alpha:g} {r.mu_T:g} {r.seed}"
        if key in tolerances.MEASURED:
            seen += 1
            args = (r.code, r.grain, r.alpha, r.mu_T, r.seed)
            assert tolerances.value_of(*args) == pytest.approx(r.IT_over_I0, rel=1e-5), key
            assert tolerances.value_of(*args, q="IT_z_minus_y_over_I0") == pytest.approx(
                r.IT_z_minus_y_over_I0, rel=1e-5, abs=1e-6), key
    assert seen == 24      # sphere 90/mu 1, sphere 45/mu 0, rod3 and cube8 45/mu 1, both codes
    err = pd.read_csv(os.path.join(REPO, tolerances.ERRORS_CSV))
    err = err[(err.scale == "smoke") & (err.dt_over_te == 0.1)]
    scenes = {"normal spheres": ("sphere", 90, 1), "inclined rods Phi = 3": ("rod3", 45, 1),
              "inclined cubes": ("cube8", 45, 1), "inclined spheres, mu_T = 0": ("sphere", 45, 0)}
    for r in err[err.scene.isin(scenes)].itertuples():
        g, a, mu = scenes[r.scene]
        assert tolerances.seed_spread(r.code, g, a, mu) == pytest.approx(
            r.IT_over_I0_seed_spread, rel=2e-3), r.scene
        assert tolerances.seed_spread(r.code, g, a, mu, "IT_z_minus_y_over_I0") == \
            pytest.approx(r.IT_z_minus_y_over_I0_seed_spread, rel=2e-3), r.scene


def test_packing_S_values_are_the_committed_ones():
    for path, S in tolerances.S_ROD3.items():
        assert json.load(open(os.path.join(REPO, path)))["order_parameter_S"] == S, path


def test_watch_rows_are_the_harness_constants():
    assert TABLE["balance.watch"].value == watch.BALANCE_TOL
    assert TABLE["watch.kinetic_energy"].value == watch.KE_TOL
