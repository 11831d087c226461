"""``python -m harness cases STUDY``: the cases a study runs, from the tables its module
declares (sweep.FIGURE_CASES, fracture.FIGURE_CASES, readings.READINGS, stability.VARIANTS
and BONDED_VARIANTS, error_runtime.SCENES), and where each stands: cached (a summary with its
key), stale (a summary whose key no longer matches: it would run again) or not run, and what
the cases still to run would cost (estimate()).

    python -m harness cases fig9 [--scale smoke]       one line per case
    python -m harness cases fig6 --seeds 1 2 3 --summary
    python -m harness cases fig9 --reading vbar0_unit=contact

The default scale is the one the study's make target runs (default_scale): the paper's slug
for Figs. 5-8, each fracture figure's committed scale (study; Fig. A1 smoke), smoke otherwise.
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


def default_scale(study: str) -> str:
    """the scale `make <study>` runs: sweep.DEFAULT_SCALE for Figs. 5-8, the committed scale of
    a fracture figure (fracture.table_scale), smoke for the other studies"""
    from . import fracture, sweep
    if study in sweep.FIGURE_CASES:
        return sweep.DEFAULT_SCALE
    if study in fracture.FIGURE_CASES:
        return fracture.table_scale(study)
    return "smoke"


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


def _kind(code: str, grain: str, scale: str, options, v0: float, dt_over_te: float) -> tuple:
    """what sets a run's cost: code, grain, scale, connector, v0 (the run lasts until the slug
    has passed, with a tail) and the step"""
    return (code, grain, scale, dict(options).get("bond_failure", ""), round(v0, 2),
            round(dt_over_te, 6))


def cost_index(scale: str) -> Dict[tuple, List[float]]:
    """_kind -> cpu_s of every run made at scale; runs taken from another (fracture.same_run:
    cpu_s 0) and failed runs are left out"""
    from ..io import RESULTS, read_json
    out: Dict[tuple, List[float]] = {}
    root = os.path.join(RESULTS, "runs", scale)
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        s = read_json(os.path.join(root, name, "summary.json"))
        if not s or s.get("status") != "ok" or not s.get("cpu_s"):
            continue
        p = s.get("parameters", {})
        v = p.get("values", {})
        if v.get("v0") and v.get("dt_over_te"):
            k = _kind(s["code"], s["grain"], scale, p.get("options", {}), v["v0"],
                      v["dt_over_te"])
            out.setdefault(k, []).append(s["cpu_s"])
    return out


def estimate(case, index: Dict[tuple, List[float]]):
    """core-seconds the case would take here: the median of index's runs of its kind; None
    when none has been made (no scaling across v0 or the step: the run's tail and the
    connectors' failures make the cost no simple function of them)"""
    import statistics
    m = getattr(case, "model", None)
    if m is None:
        return None
    got = index.get(_kind(case.code, case.grain, case.scale, getattr(case, "options", ()),
                          m.v0, m.dt_over_te))
    return statistics.median(got) if got else None


def rows(study: str, scale: str, seeds=(1,), reading=()) -> List[dict]:
    cs = list(dict.fromkeys(studies(seeds, reading)[study](scale)))
    index: Dict[str, Dict[tuple, List[float]]] = {}   # scale -> cost_index(scale)
    out = []
    for c in cs:
        st = state(c)
        cost = None
        if st in ("not run", "stale"):
            if c.scale not in index:
                index[c.scale] = cost_index(c.scale)
            cost = estimate(c, index[c.scale])
        out.append({"case": c.name, "code": c.code, "scale": c.scale, "state": st,
                    "cpu_s": cost})
    return out


def cost_line(got: List[dict]) -> str:
    """the cost of what is still to run, '' when nothing is"""
    todo = [r for r in got if r["state"] in ("not run", "stale")]
    if not todo:
        return ""
    known = [r["cpu_s"] for r in todo if r["cpu_s"] is not None]
    line = (f"to run: about {sum(known) / 3600:.1f} core-hours for {len(known)} of the "
            f"{len(todo)} cases (medians of this machine's runs of the same code, grain, "
            "connector, scale, v0 and step; plastic cases past a curve's last broken "
            "connector are not run, so an upper bound; slug builds not counted)")
    if len(known) < len(todo):
        line += f"; {len(todo) - len(known)} with no run of their kind yet"
    return line


def main(argv=None) -> int:
    names = sorted(studies())
    ap = argparse.ArgumentParser(prog="python -m harness cases",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("study", choices=names)
    ap.add_argument("--scale", choices=SCALE_NAMES,
                    help="default: the scale the study's make target runs (default_scale)")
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
    a.scale = a.scale or default_scale(a.study)
    got = rows(a.study, a.scale, tuple(a.seeds), reading)
    if not a.summary:
        for r in got:
            cost = f"  ~{r['cpu_s'] / 60:.0f} core-min" if r["cpu_s"] is not None else ""
            print(f"{r['state']:8s} {r['scale']:6s} {r['case']}{cost}")
    n = Counter(r["state"] for r in got)
    print(f"{a.study} ({a.scale}): {len(got)} cases, " +
          ", ".join(f"{v} {k}" for k, v in sorted(n.items())))
    line = cost_line(got)
    if line:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
