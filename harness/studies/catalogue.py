"""``python -m harness cases STUDY``: the cases a study runs, from the tables its module
declares (sweep.FIGURE_CASES, fracture.FIGURE_CASES, readings.READINGS, stability.VARIANTS
and BONDED_VARIANTS, error_runtime.SCENES), and where each stands: cached (a summary with its
key), stale (a summary whose key no longer matches: it would run again) or not run.

    python -m harness cases fig9 [--scale study]       one line per case
    python -m harness cases fig6 --scale paper --seeds 1 2 3 --summary
    python -m harness cases fig9 --scale study --reading vbar0_unit=contact
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter
from typing import Callable, Dict, List

from ..slug.build import SCALE_NAMES


def _figures(seeds, reading=()) -> Dict[str, Callable]:
    from . import fracture, sweep
    out = {f: (lambda sc, f=f: sweep.FIGURE_CASES[f](sc, seeds=seeds))
           for f in sweep.FIGURE_CASES}
    out.update({f: (lambda sc, f=f: fracture.FIGURE_CASES[f](sc, reading))
                for f in fracture.FIGURE_CASES})
    return out


def studies(seeds=(1,), reading=()) -> Dict[str, Callable]:
    """study name -> cases(scale); reading: the fracture figures' (fracture.parse_reading)"""
    from . import error_runtime, readings, stability, sweep
    return {**_figures(seeds, reading),
            "readings": readings.cases,
            "stability": lambda sc: stability.cases(grains=sweep.RIGID)[0],   # its own scale
            "error-vs-runtime": lambda sc: error_runtime.cases((sc,))}


def state(case) -> str:
    """cached, stale, refused (measured unstable: never run) or not run (a plastic case past
    its curve's last broken connector is taken from that run, not run: fracture.run_cases)"""
    from .fracture import refused
    path = os.path.join(case.out_dir, "summary.json")
    if not os.path.exists(path):
        return "refused" if refused(case) else "not run"
    with open(path) as f:
        s = json.load(f)
    if s.get("case_key") != case.key():
        return "stale"
    return "cached" if s.get("status") != "failed" else "failed"


def rows(study: str, scale: str, seeds=(1,), reading=()) -> List[dict]:
    cs = list(dict.fromkeys(studies(seeds, reading)[study](scale)))
    return [{"case": c.name, "code": c.code, "scale": c.scale, "state": state(c)} for c in cs]


def main(argv=None) -> int:
    names = sorted(studies())
    ap = argparse.ArgumentParser(prog="python -m harness cases",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("study", choices=names)
    ap.add_argument("--scale", default="smoke", choices=SCALE_NAMES)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1],
                    help="packings of Figs. 5-8's mu_T = 1 cases (default: 1)")
    ap.add_argument("--reading", default="", metavar="NAME=VALUE[,NAME=VALUE]",
                    help="the fracture figures under another reading (as `harness fracture`)")
    ap.add_argument("--summary", action="store_true", help="the counts only")
    a = ap.parse_args(argv)
    from .fracture import ParameterError, parse_reading
    try:
        reading = parse_reading(a.reading)
    except ParameterError as exc:
        ap.error(str(exc))
    got = rows(a.study, a.scale, tuple(a.seeds), reading)
    if not a.summary:
        for r in got:
            print(f"{r['state']:8s} {r['scale']:6s} {r['case']}")
    n = Counter(r["state"] for r in got)
    print(f"{a.study} ({a.scale}): {len(got)} cases, " +
          ", ".join(f"{v} {k}" for k, v in sorted(n.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
