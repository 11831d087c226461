"""Decks run by hand (harness/studies/hand_runs.py): their defaults are the harness' own values for
their smoke case (a verification deck: one verification case), and the hand run reproduces its
committed reference and the harness' run."""
import os

import pytest

from harness.studies import hand_runs

pytestmark = pytest.mark.codes


@pytest.mark.parametrize("deck", hand_runs.ALL)
def test_defaults_are_the_harness_values(deck, tmp_path):
    """params is the one source of truth: a changed parameter model makes the committed
    defaults stale (rewrite them with `python -m harness hand-runs`)"""
    got = hand_runs.captured_args(deck, str(tmp_path))
    defaults = hand_runs.defaults(deck)
    assert set(defaults) == set(got) - {"deck_dir"}
    inputs = {k for k, v in got.items() if os.path.isabs(v)}   # files, outputs: localised
    for k, v in defaults.items():
        if k not in inputs | {"snap_every", "snap_dir", "snapSteps"}:
            assert v == got[k], k


@pytest.mark.parametrize("deck", hand_runs.ALL)
def test_hand_run_reproduces_its_reference(deck, tmp_path):
    """one rank on this binary is deterministic (measured: bit-identical momenta), so the hand
    run must give its reference and the harness' run of the same case to round-off (1e-12):
    the transmitted momenta of an impact deck, the measured restitution, contact time or
    rebound of a verification deck"""
    res = hand_runs.hand_run(deck, str(tmp_path))
    assert res.returncode == 0, res.stdout[-2000:]
    got = hand_runs.result(deck, str(tmp_path))
    ref = hand_runs.reference(deck)
    assert ref["harness"] and set(ref["harness"]) <= set(got)
    for q in ref["harness"]:
        assert got[q] == pytest.approx(ref["hand_run"][q], rel=1e-12, abs=1e-14), q
        assert got[q] == pytest.approx(ref["harness"][q], rel=1e-12, abs=1e-14), q


def test_every_deck_and_scene_has_a_hand_run():
    """every standalone input (an `in.*` deck, a YADE script that reads a parameter table) is
    in the registry; the wrappers (cumulative_axial, break_times, timed, tuned) run a scene given to them"""
    import glob
    from harness.run import codes
    decks = {os.path.relpath(p, codes.REPO) for d in (codes.LAMMPS_DECKS, codes.LIGGGHTS_DECKS)
             for p in glob.glob(os.path.join(d, "in.*"))}
    scenes = {os.path.relpath(p, codes.REPO) for p in glob.glob(
        os.path.join(codes.YADE_SCRIPTS, "*.py")) if "table_cases(" in open(p).read()
        and not p.endswith("common.py")}
    assert decks | scenes <= set(hand_runs.ALL), sorted((decks | scenes) - set(hand_runs.ALL))
