# -*- coding: utf-8 -*-
"""Benchmark only (make bench, its "tune" part): run a scene script with the collider's Verlet
distance changed, leaving the scene file (and so every result's key) as it is.

    yade -n -x yade_scripts/tuned.py verletDist=-0.3 yade_scripts/slug_impact.py case.table

verletDist as InsertionSortCollider takes it: negative = that fraction of the smallest
radius (YADE's default is -0.5), positive = a length. The setting changes when the collider
re-sorts, not what the contact law computes: the benchmark measures the speed it buys and
checks that the momenta stay within the seed spread.
"""
import os
import sys

from yade.wrapper import O, InsertionSortCollider

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from wrapping import after_contact_law, run_scene  # noqa: E402

key, _, value = sys.argv[1].partition("=")
if key != "verletDist":
    raise SystemExit(f"tuned.py: expected verletDist=VALUE, got {sys.argv[1]!r}")
VERLET = float(value)


def set_verlet(p):
    for e in O.engines:
        if isinstance(e, InsertionSortCollider):
            e.verletDist = VERLET


after_contact_law(set_verlet)
run_scene(sys.argv[2:], globals())
