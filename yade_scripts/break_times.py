# -*- coding: utf-8 -*-
"""Experiment (make exp-step-gap), not the figures' connector: the scene unchanged, each
connector's failure step recorded, to see when YADE's connectors break against the plugin's.

    yade -n -x yade_scripts/break_times.py yade_scripts/bonded_impact.py case.table

BondWatch.breaks also notes O.iter; BondWatch.write adds a column break_step to the final
bond state (-1: never broke). Nothing else changes: a run through it is the scene's own run,
step for step (checked by the experiment against the cached figure run).
"""
import csv
import os
import sys

from yade.wrapper import O

HERE = os.path.dirname(os.path.abspath(sys.argv[0]))
sys.path.insert(0, HERE)
import bonds  # noqa: E402
import wrapping  # noqa: E402

STEP_OF = {}    # (packing i, packing j) -> the step it broke at
_breaks, _write = bonds.BondWatch.breaks, bonds.BondWatch.write


def breaks(self, bd):
    STEP_OF[(bd[2], bd[3])] = O.iter
    _breaks(self, bd)


def write(self, path):
    _write(self, path)
    with open(path) as f:
        rows = list(csv.reader(f))
    rows[0].append("break_step")
    for r in rows[1:]:
        r.append(STEP_OF.get((int(r[0]), int(r[1])), -1))
    with open(path, "w") as f:
        csv.writer(f).writerows(rows)


if True:   # (yade -x runs this file as __main__)
    bonds.BondWatch.breaks = breaks
    bonds.BondWatch.write = write
    wrapping.run_scene(sys.argv[1:], globals())
