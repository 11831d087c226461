"""harness/run/energy.py: the budget's arithmetic on made-up logs (every term found, the
residual the start less their sum, the verdict at ENERGY_TOL); LIGGGHTS' budget on its hand run."""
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


# fix energy/budget's 24 elements (liggghts_fork/energy_budget.patch) and e_out: KE t, r;
# bonds axial, shear, bending, twist; E_n, E_t pairs, plate; dashpot n, t, friction pairs,
# plate; bond dashpots; released (stress, box face); created by setups; mech0, ke0, mech now;
# created by reopened contacts; e_out
_L = [0.10, 0.02, 0.004, 0.003, 0.002, 0.001, 0.001, 0.0, 0.002, 0.0, 0.20, 0.01, 0.25,
      0.05, 0.0, 0.10, 0.0, 0.04, 0.01, 0.003, 1.0, 0.98, 0.135, 0.002, 0.209]


def test_liggghts_budget_sums_every_term_and_the_codes_own_sources():
    b = energy.from_liggghts_log("BUDGET " + " ".join(map(str, _L)) + "\n")
    found = 0.12 + 0.01 + 0.003 + 0.21 + 0.25 + 0.05 + 0.10 + 0.05 + 0.209
    assert b["residual_over_ke0"] == pytest.approx((1.0 + 0.005 - found) / 0.98, abs=1e-12)
    assert b["created_by_setups_over_ke0"] == pytest.approx(0.003 / 0.98)
    assert b["closes"] and energy.verdict(b) == ("", "")
    made = list(_L)
    made[23] += 0.02                  # 2% created by the code: flagged even though it closes
    made[24] += 0.02                  # ... and found (here: carried out)
    b = energy.from_liggghts_log("BUDGET " + " ".join(map(str, made)) + "\n")
    assert b["closes"] and energy.verdict(b)[0] == "unstable"


def test_table_columns_are_nan_where_a_code_measures_nothing():
    # a figure table's budget columns (studies/fracture.budget_columns): what a code does not
    # measure is NaN, not 0 (LAMMPS creates nothing it reports, bpm's released energy is unknown)
    import math
    from harness.studies.fracture import budget_columns
    plugin = budget_columns(energy.from_log(_log(_E, _W)))
    bpm = budget_columns(energy.from_log(_log(_E)))
    lig = budget_columns(energy.from_liggghts_log("BUDGET " + " ".join(map(str, _L)) + "\n"))
    assert math.isnan(plugin["created_over_ke0"]) and math.isnan(bpm["created_over_ke0"])
    assert plugin["released_over_ke0"] == pytest.approx(0.02 / 0.98)
    assert math.isnan(bpm["released_over_ke0"])
    assert lig["created_over_ke0"] == pytest.approx(0.005 / 0.98)
    assert all(math.isnan(v) for v in budget_columns(None).values())


@pytest.mark.codes
def test_liggghts_budget_closes_and_changes_nothing(tmp_path):
    # the hand run's reference (smoke rods, brittle, vbar0 = 0.226) was made with the budget:
    # its log's budget closes to the 1%, and the same deck without the fix gives its
    # momenta bit for bit (the fix only reads: liggghts_fork/energy_budget.patch)
    import os
    from harness.studies import hand_runs
    deck = "liggghts_decks/in.bonded_impact"
    log = os.path.join(os.path.dirname(hand_runs.ref_path(deck)), "log.bonded_impact.ref")
    b = energy.from_liggghts_log(open(log).read())
    assert abs(b["residual_over_ke0"]) <= energy.ENERGY_TOL and energy.verdict(b) == ("", "")
    res = hand_runs.hand_run(deck, str(tmp_path), extra={"budget": 0})
    assert res.returncode == 0, res.stdout[-2000:]
    assert "BUDGET" not in res.stdout
    assert hand_runs.result(deck, str(tmp_path)) == hand_runs.reference(deck)["hand_run"]
