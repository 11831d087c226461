"""harness/run/energy.py: the budget's arithmetic on a made-up log (every term found, the
residual the start less their sum, the verdict at ENERGY_TOL)."""
import pytest

from harness.run import energy

# KE trans, rot, bonds; E_n, E_t pairs, plate; dashpot, friction pairs, plate; mech0, ke0;
# out mech, out plastic
_E = [0.10, 0.02, 0.01, 0.0, 0.001, 0.0, 0.0, 0.30, 0.25, 0.05, 0.04, 1.0, 0.98, 0.08, 0.01]
_W = [0.02, 0.01, 0.05, 0.002, 0.03, 0.02, 0.003]   # released; live, broken per mode


def _log(e, w=None):
    s = "ENERGY " + " ".join(map(str, e)) + "\n"
    return s + ("PLUGIN WORK " + " ".join(map(str, w)) + "\n" if w else "")


def test_budget_sums_every_term():
    b = energy.from_log(_log(_E, _W))
    # kinetic, bonds, contacts, dashpots, friction, plastic (live + broken), released, out
    found = 0.12 + 0.01 + 0.001 + 0.35 + 0.29 + (0.04 + 0.07 + 0.005) + 0.02 + 0.09
    assert b["residual_over_ke0"] == pytest.approx((1.0 - found) / 0.98, abs=1e-12)
    assert b["plastic_bending_over_ke0"] == pytest.approx((0.05 + 0.02) / 0.98)
    assert b["closes"] and energy.verdict(b) == ("", "")


def test_open_budget_is_flagged_and_bpm_is_not_judged():
    e = list(_E)
    e[7] += 0.02                      # a dashpot term 2% too large: residual -2% of ke0
    b = energy.from_log(_log(e, _W))
    assert not b["closes"] and energy.verdict(b)[0] == "unstable"
    bpm = energy.from_log(_log(e))    # no PLUGIN WORK line: connectors' energy unknown
    assert bpm["closes"] is None and energy.verdict(bpm) == ("", "")
    assert energy.from_log("no budget here") is None
