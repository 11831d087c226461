"""A fresh clone regenerates every committed figure, table and report from committed data.

    python -m harness check-results      (make check-results; CI runs it)

Every generator runs in its mode that launches no code (figures and reports from the committed
run summaries, tables from the committed run tables) into a temporary folder; each file it
writes must equal the committed one, but for the line that says when it was made. Committed
files under results/ that are neither regenerated here nor declared as data (INPUTS) fail too.
"""
from __future__ import annotations

import glob
import os
import re
import sys
import tempfile
import time
from typing import Callable, List, Tuple

from ..io import OUT_ENV, RESULTS

# (what, how it is made without running a code)
TARGETS: List[Tuple[str, Callable[[], object]]] = []


def _target(what: str):
    def add(fn):
        TARGETS.append((what, fn))
        return fn
    return add


def _impact_at(scale: str):
    from . import figures_impact, impact as report_impact
    from ..studies import sweep
    seeds = list(map(str, sweep.SPREAD_SEEDS))
    figures_impact.main(["fig5", "fig6", "fig7", "fig8", "--scale", scale, "--seeds", *seeds])
    report_impact.main(["--scale", scale, "--seeds", *seeds])


@_target("Figs. 5-8 and report.md (the default scale, sweep.DEFAULT_SCALE: the paper's slug, "
         "from results/runs/paper)")
def _impact():
    from ..studies import sweep
    _impact_at(sweep.DEFAULT_SCALE)


@_target("Figs. 5-8 and report_study.md at the study scale (results/figN/study/, from "
         "results/runs/study)")
def _impact_study():
    _impact_at("study")


@_target("Figs. 9, 11, 12, A1 (from their committed tables) and fracture_report.md")
def _fracture():
    from ..studies import fracture
    from . import fracture as report_fracture
    every = ("fig9", "fig11", "fig12", "figA1")
    fracture.main(list(every) + ["--from-table"])       # each at its committed scale
    for scale in ("smoke", "study", "paper"):   # the other scales' tables (smoke: the CI case)
        figs = [f for f in every if scale != fracture.table_scale(f)
                and os.path.exists(fracture.table_path(f, scale))]
        if figs:
            fracture.main(figs + ["--scale", scale, "--from-table"])
    for fig in ("fig9", "fig11", "fig12"):   # the figures under another reading
        for path in sorted(glob.glob(os.path.join(fracture.RESULTS, fig, "*", "*", fig + ".csv"))):
            scale, tag = path.split(os.sep)[-3:-1]
            fracture.main([fig, "--scale", scale, "--from-table", "--reading", ",".join(
                f"{k}={v}" for k, v in fracture.reading_from_tag(tag))])
    report_fracture.main([])


@_target("readings study figure (from results/readings/readings.csv)")
def _readings():
    from ..studies import readings
    readings.main(["--from-table"])


@_target("packing sections, orientations and README (from results/packings)")
def _packings():
    from . import figures_packing
    for scale in ("paper", "smoke"):
        figures_packing.main(scale)


@_target("verification report (from results/verification/<code>.json)")
def _verification():
    from ..cli import main
    main(["verify-report", "--from-json"])


@_target("stability map (from results/stability/runs.csv)")
def _stability():
    from ..studies import stability
    stability.main(["--from-table"])


@_target("error against run time (from results/error_vs_runtime/runs.csv)")
def _error_runtime():
    from ..studies import error_runtime
    error_runtime.main(["--from-table"])


@_target("cumulative-axial experiment figure (from its table)")
def _experiment():
    from ..studies import experiments
    experiments.main(["cumulative-axial", "--from-table"])


@_target("step-gap experiment figure (from its runs' failure steps)")
def _experiment_step_gap():
    from ..studies import experiments
    experiments.main(["step-gap", "--from-table"])


@_target("bench tables and cost figure (from results/bench/runs)")
def _bench():
    from ..studies import bench
    bench.main(["--kept-only"])


# committed files that are data, not made by a target above (runs, packings, the tables the
# studies write from their runs, under any reading too, the machine the bench was timed on)
INPUTS = re.compile(r"^(runs/|packings/(smoke|study|paper)/|bench/runs/|bench/machine\.txt$|"
                    r"bench/watch_cut.*\.csv$|experiments/\w+/[^/]+/|experiments/vbar0_contact/README\.md$|"
                    r"experiments/cumulative_axial/cumulative_axial\.csv$|experiments/step_gap/step_gap\.csv$|"
                    r"fig(9|11|12|A1)/((smoke|study|paper)/)?(\w+/)?fig\w+\.csv$|readings/readings\.csv$|"
                    r"stability/(runs|refused)\.csv$|"
                    r"error_vs_runtime/(runs|logging)\.csv$|verification/\w+\.json$)")
# the line that says when a report was made
WHEN = re.compile(r"\bon \d{4}-\d{2}-\d{2}\b")
TEXT = (".md", ".csv", ".json", ".txt")


def differs(made: str, committed: str) -> str:
    """'' when equal (text: but for the date of making), else why"""
    if not os.path.exists(committed):
        return "not committed"
    if made.endswith(TEXT):
        a, b = (open(p).read().splitlines() for p in (made, committed))
        if len(a) != len(b):
            return f"{len(a)} lines against {len(b)} committed"
        for i, (x, y) in enumerate(zip(a, b)):
            if x != y and not (WHEN.search(x) and WHEN.sub("", x) == WHEN.sub("", y)):
                return f"line {i + 1}: {x[:80]!r} against {y[:80]!r}"
        return ""
    with open(made, "rb") as f, open(committed, "rb") as g:
        return "" if f.read() == g.read() else "bytes differ"


def _git(*args, stdin=""):
    import subprocess
    return subprocess.run(["git", *args], cwd=os.path.dirname(RESULTS), input=stdin,
                          capture_output=True, text=True).stdout.split()


def committed_outputs() -> List[str]:
    """every committed file under results/ that is not data"""
    rel = [os.path.relpath(f, "results") for f in _git("ls-files", "results")]
    return [f for f in rel if not INPUTS.match(f)]


def ignored(rel: List[str]) -> set:
    """the outputs .gitignore keeps out of the repository (made again by their targets)"""
    got = _git("check-ignore", "--stdin", stdin="\n".join("results/" + f for f in rel))
    return {os.path.relpath(f, "results") for f in got}


def main(argv=None) -> int:
    bad = []
    with tempfile.TemporaryDirectory(prefix="check-results-") as tmp:
        os.environ[OUT_ENV] = tmp
        try:
            for what, fn in TARGETS:
                t0 = time.perf_counter()
                fn()
                print(f"check-results: {what}: {time.perf_counter() - t0:.1f} s", flush=True)
        finally:
            del os.environ[OUT_ENV]
        made = {os.path.relpath(os.path.join(d, f), tmp) for d, _, fs in os.walk(tmp)
                for f in fs}
        for rel in sorted(made - ignored(sorted(made))):
            why = differs(os.path.join(tmp, rel), os.path.join(RESULTS, rel))
            if why:
                bad.append(f"results/{rel}: {why}")
    bad += [f"results/{f}: committed, but no target regenerates it"
            for f in committed_outputs() if f not in made]
    for b in bad:
        print(f"check-results: FAIL {b}")
    print(f"check-results: {len(made)} files regenerated, {len(bad)} differ or are missing")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
