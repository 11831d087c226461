# -*- coding: utf-8 -*-
"""Benchmark only (make bench, its "profile" part): run a scene script with YADE's engine
timers on, leaving the scene file (and so every result's key) as it is.

    yade -n -x yade_scripts/timed.py yade_scripts/slug_impact.py case.table

At the end one line goes to the log:

    ENGINE TIMES {"ForceResetter": s, ..., "total": s}

seconds in each engine (O.engines, their execTime: wall time, one thread here), and "total"
the process' CPU seconds from the case's set-up (its contact law) to the end: what the
engines do not account for is loading the packing and the scene's own Python between steps
(force sums, the overlap and energy watch, the end test). The
timers cost a little themselves, so a timed run is not one of the benchmark's cost runs.
"""
import json
import os
import sys
import time

from yade.wrapper import O

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
from wrapping import after_contact_law, run_scene  # noqa: E402

_T0 = []


def start_timers(p):
    O.timingEnabled = True
    _T0.append(time.process_time())


after_contact_law(start_timers)
run_scene(sys.argv[1:], globals())
times = {}
for e in O.engines:      # those of the last case in the table
    name = e.label or type(e).__name__
    times[name] = times.get(name, 0.0) + e.execTime * 1e-9   # ns
times["total"] = time.process_time() - _T0[-1]
print("ENGINE TIMES " + json.dumps(times), flush=True)
