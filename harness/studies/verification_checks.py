"""The contact-law verification's pass/fail: the tolerance of each family and quantity, with
its reason, each code's records against the closed forms, and the codes against each other
(harness/studies/verification.py runs the cases and makes the records)."""
from __future__ import annotations

from typing import List


# ------------------------------------------------------------------------------------------
# tolerances: declared per family and quantity, each with its reason
# ------------------------------------------------------------------------------------------
# Every code integrates with the same leap-frog/velocity-Verlet step; the dashpot force jumps
# from 0 to c*v at the first contact, so the error is first order in dt (measured: it falls
# 5x for each 5x smaller step). The bounds are C * dt/t_e with C from that measurement, plus
# the 1% on e at dt <= t_e/50 for e >= 0.5.
TOLERANCES = {
    # (family, quantity): (C, reason)
    ("normal", "restitution"): (1.0, "first order in dt; measured C = 0.95 for e = 0.3..0.9"),
    ("normal", "contact_time"): (2.0, "counted in whole steps (+-1 step) plus first-order "
                                      "error; measured C = 1.7"),
    ("phase", "restitution"): (1.0, "as normal; the onset phase moves e by up to 0.4 dt/t_e"),
    ("phase", "contact_time"): (2.0, "as normal"),
    ("grain", "restitution"): (1.0, "as normal (a heavier body: smaller error, measured 0.11)"),
    ("grain", "contact_time"): (2.0, "as normal"),
    ("oblique", "rebound_tangential_velocity"): (0.5, "first order; measured C = 0.39"),
    ("oblique", "rebound_spin"): (0.5, "first order; measured C = 0.45"),
    ("oblique_v0", "rebound_tangential_velocity"): (0.5, "against the code's own lever arm; "
                                                         "measured C = 0.33"),
    ("oblique_v0", "rebound_spin"): (0.5, "against the code's own lever arm; measured C = 0.28"),
}
# unclipped, the contact also *ends* on a force jump (the tensile dashpot force -c v drops to
# zero when the overlap does): a second first-order term; measured C = 2.7 at e = 0.3
UNCLIPPED_FACTOR = 3.0
# same step, same force: two codes can differ only by rounding, unless the physics differs
# (body-mass damping in a rod, say, moves e by 3%)
CROSS_CODE_IDENTICAL = 1e-6


def tolerance(t: dict) -> float:
    C, _ = TOLERANCES[(t["family"], t["quantity"])]
    if t["normal_force"] == "unclipped":
        C *= UNCLIPPED_FACTOR
    tol = C * t["dt_over_te"]
    if t["quantity"] == "restitution" and t["e"] >= 0.5 and t["dt_over_te"] <= 1 / 50 + 1e-12:
        tol = min(tol, 0.01)
    return tol


def check(doc: dict) -> dict:
    """add ``tolerance`` and ``passed`` to every test of a ``run_suite`` document."""
    for t in doc["tests"]:
        t["tolerance"] = tolerance(t)
        t["passed"] = bool(t["rel_error"] <= t["tolerance"])
    return doc


def cross_code(docs: List[dict], lever: dict, order) -> List[dict]:
    """pairwise comparison of the same test in different codes (in ``order``).

    Codes with the same lever arm (``lever``: verification.LEVER) run the same step with the same forces: the same
    numbers to rounding (CROSS_CODE_IDENTICAL) in every case. Codes with different lever arms
    agree to rounding on the head-on cases; on the oblique cases at 1% of v0 to the largest
    overlap over the radius (plus both step errors); on oblique_v0 their difference must be the
    difference of their analytic values, to the sum of their step errors.
    """
    by = {d["code"]: {(t["name"], t["quantity"]): t for t in d["tests"]} for d in docs}
    out = []
    names = [c for c in order if c in by]
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            same_arm = lever[a] == lever[b]
            for key, ta in by[a].items():
                tb = by[b].get(key)
                if tb is None:
                    continue
                diff = ta["measured"] - tb["measured"]
                expected = 0.0
                scale = abs(ta["analytic"]) or 1.0
                fam = ta["family"]
                if same_arm or fam in ("normal", "grain", "phase"):
                    tol = CROSS_CODE_IDENTICAL
                elif fam == "oblique":
                    tol = ta["max_overlap_over_radius"] + tolerance(ta) + tolerance(tb)
                else:  # oblique_v0
                    expected = ta["analytic"] - tb["analytic"]
                    tol = tolerance(ta) + tolerance(tb)
                rel = abs(diff - expected) / scale
                out.append({"name": key[0], "quantity": key[1], "family": fam,
                            "dt_over_te": ta["dt_over_te"], "code_a": a, "code_b": b,
                            "measured_a": ta["measured"], "measured_b": tb["measured"],
                            "difference_over_value": diff / scale,
                            "expected_difference_over_value": expected / scale,
                            "rel_error": rel, "tolerance": tol, "passed": bool(rel <= tol)})
    return out
