"""Sweeps of slug impacts: every case is run once, cached by what determines it, several at a
time where cores allow; a killed sweep resumes where it stopped.

A case lives in results/runs/<scale>/<name>/ (summary.json, forces.csv, snap_*.csv). Its
summary carries ``case_key``, a hash of the code, the scene, the parameter model, the packing
and the scene's deck or script; a case whose summary has the same key is not run again (unless
it failed: a crash or an unfinished run is retried, it is not a result). The summary is
written last and atomically, so a killed case leaves nothing that looks finished.
"""
from __future__ import annotations

import glob
import hashlib
import json
import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from typing import Callable, Iterable, List, Optional, Tuple

from ..run import codes
from ..slug import build as slug
from ..run import impact
from ..io import csv_fault, keep_aside, read_json, write_json
from ..model.params import make_model
from ..slug.build import SCALE_NAMES
from ..io import RESULTS

RUNS = os.path.join(RESULTS, "runs")
SCENE_FILES = {"liggghts": [os.path.join(codes.LIGGGHTS_DECKS, f) for f in (
                   "in.slug_impact", "target_halves.in", "impact_run.in", "contact_law.in",
                   "integrate_sphere.in", "integrate_rigid.in")],
               "liggghts-ms": [os.path.join(codes.LIGGGHTS_DECKS, f) for f in (
                   "in.slug_impact_multisphere", "target_halves.in", "impact_run.in",
                   "contact_law.in")],
               "yade": [os.path.join(codes.YADE_SCRIPTS, f) for f in (
                   "slug_impact.py", "common.py")],
               # bonded grains (the fracture figures): their own scene in each code
               "yade-bonded": [os.path.join(codes.YADE_SCRIPTS, f) for f in (
                   "bonded_impact.py", "bonds.py", "common.py")],
               "lammps": [os.path.join(codes.LAMMPS_DECKS, f) for f in (
                   "in.bonded_impact", "target_plate.in", "impact_run.in", "contact_law.in")],
               # rigid grains in LAMMPS (issue 18): rigid/small bodies, the same plate and
               # end test, the plugin's fix contact/energy for the budget
               "lammps-rigid": [os.path.join(codes.LAMMPS_DECKS, f) for f in (
                   "in.slug_impact", "rigid/impact_run.in", "target_plate.in", "impact_run.in",
                   "contact_law.in", "integrate_sphere.in", "integrate_rigid.in")]
               + [os.path.join(codes.REPO, "lammps_plugin", f) for f in (
                   "fix_contact_energy.cpp", "fix_contact_energy.h")],
               # bonded grains in LIGGGHTS_Flexible_Fibers: its deck, and its build at the
               # pinned commit (liggghts_fork/build.sh)
               "liggghts-bonded": [os.path.join(codes.LIGGGHTS_DECKS, f) for f in (
                   "in.bonded_impact", "target_halves.in", "impact_run_bonded.in",
                   "contact_law.in", "integrate_sphere.in")]
               + [os.path.join(codes.REPO, "liggghts_fork", "build.sh")]
               + sorted(glob.glob(os.path.join(codes.REPO, "liggghts_fork", "*.patch"))),
               # the connectors through our beam/plastic plugin (option lammps_bond = plugin):
               # its own deck and the plugin's sources
               "lammps-plugin": [os.path.join(codes.LAMMPS_DECKS, f) for f in (
                   "in.bonded_impact_plugin", "target_plate.in", "impact_run.in",
                   "contact_law.in")]
               + sorted(glob.glob(os.path.join(codes.REPO, "lammps_plugin", "*.[ch]*")))}


@dataclass(frozen=True)
class Case:
    code: str
    grain: str
    alpha: float
    mu_T: float
    scale: str
    seed: int = 1
    snapshots: Tuple[float, ...] = field(default=())
    # other parameters of the model, as (name, value) pairs (the stability study, the
    # fracture figures); a time step given here above the safe bound is run on purpose (the
    # explicit override)
    overrides: Tuple[Tuple[str, float], ...] = field(default=())
    # interpretation options, as (name, value) pairs (the connectors' failure model ...)
    options: Tuple[Tuple[str, str], ...] = field(default=())

    @property
    def name(self) -> str:
        extra = "".join(f"_{k}{v:g}" for k, v in self.overrides)
        extra += "".join(f"_{v}" for _, v in self.options)
        return f"{self.code}_{self.grain}_a{self.alpha:g}_mu{self.mu_T:g}_seed{self.seed}{extra}"

    @property
    def model(self):
        ov = dict(self.overrides)
        return make_model(grain=self.grain, mu_T=self.mu_T, alpha=self.alpha, seed=self.seed,
                          options=dict(self.options), allow_unsafe_dt="dt_over_te" in ov, **ov)

    @property
    def spec(self):
        return slug.spec_for(self.model.shape, self.scale, self.seed)

    @property
    def scene_files(self):
        if self.code == "yade" and self.model.bonded:
            return SCENE_FILES["yade-bonded"]
        if self.code == "liggghts" and self.model.bonded:
            return SCENE_FILES["liggghts-bonded"]
        if self.code == "lammps" and self.model.options.get("lammps_bond") == "plugin":
            return SCENE_FILES["lammps-plugin"]
        if self.code == "lammps" and not self.model.bonded:
            return SCENE_FILES["lammps-rigid"]
        return SCENE_FILES[self.code]

    @property
    def out_dir(self) -> str:
        return os.path.join(RUNS, self.scale, self.name)

    def key(self) -> str:
        # the domain decomposition is how a run is executed, not what it computes (1 and 2
        # ranks agree within the chaos: tests/test_parallel.py): its lines are not hashed
        scene = "".join(codes.scene_text(f) for f in self.scene_files)
        case = [self.code, self.grain, self.alpha, self.scale, self.seed, list(self.snapshots)]
        if self.overrides:
            case.append([list(o) for o in self.overrides])
        if self.options:
            case.append([list(o) for o in self.options])
        chunk = impact.chunk_steps(self.model)
        if chunk != 500:   # the end-test chunk became a physical time (50 t_e); the runs at
            case.append(["end_test_chunk_steps", chunk])   # t_e/10 kept 500 steps and their keys
        blob = json.dumps({"case": case,
                           "model": self.model.record(), "packing": self.spec.key(),
                           "scene_version": impact.SCENE_VERSION}, sort_keys=True, default=str)
        return hashlib.sha1((blob + scene).encode()).hexdigest()[:16]


def cached(case: Case, out_dir: Optional[str] = None, failed: bool = False) -> Optional[dict]:
    """the case's summary in out_dir (default: its own) if it was run with the same key,
    else None; a failed run counts only with ``failed`` (the sweep runs it again)."""
    path = os.path.join(out_dir or case.out_dir, "summary.json")
    s = read_json(path)       # an unreadable one is named, kept aside and run again
    if s is None:
        return None
    if s.get("case_key") != case.key() or (s.get("status") == "failed" and not failed):
        return None
    return s if _files_whole(os.path.dirname(path), s) else None


def _files_whole(d: str, s: dict) -> bool:
    """the run's own files beside its summary (forces.csv, the snapshots it lists) are whole
    where they are present: a truncated one makes the run unreadable (its summary and the bad
    file are kept aside and the case runs again). forces.csv may be absent (not committed)."""
    names = ["forces.csv"] + [m["file"] for m in s.get("snapshots") or () if "file" in m]
    for name in names:
        f = os.path.join(d, name)
        why = _fault(f) if os.path.exists(f) else None
        if why:
            keep_aside(os.path.join(d, "summary.json"), f"its {name} is {why}",
                       also=[f])
            return False
    return True


_WHOLE = {}   # (path, size, mtime) of files found whole: a lookup reads each file once


def _fault(path: str):
    """csv_fault, read once per version of the file (the figures look a case up many times,
    and decompressing its snapshots each time dominated a regeneration)"""
    st = os.stat(path)
    sig = (path, st.st_size, st.st_mtime_ns)
    if sig in _WHOLE:
        return None
    why = csv_fault(path)
    if why is None:
        _WHOLE[sig] = True
    return why


def run_one(case: Case) -> dict:
    """run (not from the cache); a code that crashes gives a 'failed' summary with its log."""
    return impact.run_case(case.code, case.grain, case.alpha, case.scale, case.model,
                           case.out_dir, snap_tbar=case.snapshots,
                           extra={"case_key": case.key()})


def run(cases: Iterable[Case], jobs: int = 1, progress: Callable[[str], None] = print) -> List[dict]:
    """every case, from the cache where it can; returns the summaries in the order given."""
    cases = list(dict.fromkeys(cases))
    codes.ranks()             # NP refused before anything runs
    todo = [c for c in cases if cached(c) is None]
    progress(f"sweep: {len(cases)} cases, {len(cases) - len(todo)} cached, {len(todo)} to run "
             f"on {jobs} worker(s)")
    # packings first, each once (two workers must not build the same slug)
    specs = list(dict.fromkeys(c.spec for c in todo))
    missing = [s for s in specs if slug.find(s) is None]
    for i, spec in enumerate(missing):
        progress(f"sweep: packing {i + 1}/{len(missing)}: {spec.grain} seed {spec.seed} "
                 f"({1e3 * spec.slug_D:.2f} x {1e3 * spec.slug_L:.2f} mm)")
        slug.get(spec, progress=lambda s: progress("  " + s))
    lock = threading.Lock()
    done = [0]
    t_start = time.perf_counter()

    def one(case):
        s = run_one(case)
        with lock:
            done[0] += 1
            el = time.perf_counter() - t_start
            left = len(todo) - done[0]
            eta = el / done[0] * left
            mom = (f"I_T/I0 = {s['IT_over_I0']:.4f}, J_T^y/I0 = {s['JT_y_over_I0']:.4f}"
                   if "IT_over_I0" in s else s.get("reason", "")[:100])
            progress(f"sweep: [{done[0]}/{len(todo)}] {case.scale} {case.name}: {s['status']} "
                     f"{mom} ({s.get('wall_s', 0):.0f} s); {left} left, about "
                     f"{eta / 60:.0f} min")
        return s

    if todo:
        with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
            futures = [pool.submit(one, c) for c in todo]
            for f in as_completed(futures):
                f.result()
    # a summary whose key no longer matches (a scene file edited during the sweep) is still
    # this run's result
    return [cached(c, failed=True) or _read(c) for c in cases]


def _read(case: Case) -> dict:
    s = read_json(os.path.join(case.out_dir, "summary.json"))
    return s if s is not None else {"code": case.code, "grain": case.grain, "status": "failed",
                                    "reason": "no readable summary.json after its run"}


# ------------------------------------------------------------------------------------------
# the cases of each figure (one place; figures and the report read the same list)
# ------------------------------------------------------------------------------------------
CODES = ("yade", "liggghts")     # the two codes on the same packings
# LIGGGHTS' own rigid bodies (fix multisphere) from its own random insertion: a statistical
# check of the rigid-body treatment, on the seed-spread cases (mu_T = 1) of rods and cubes
MULTISPHERE = "liggghts-ms"
MS_GRAINS = ("rod2", "rod3", "rod4", "cube8")
DEFAULT_SCALE = "paper"           # the committed Figs. 5-8 and report.md (docs/rigid-impacts.md)
RIGID = ("sphere", "rod2", "rod3", "rod4", "cube8")
FIG6_MU = (0.0, 0.5, 1.0)         # "three selected values of mu_T" (not stated: ours)
FIG8_MU = (0.0, 0.5, 1.0, 2.0)    # "selected values of mu_T", within the 0-2
SNAP_TBAR = (0.2, 0.4, 0.8, 1.2)  # "four selected values" of t v0/L (not stated: ours)
SPREAD_SEEDS = (1, 2, 3)          # seed spread: these packings for the mu_T = 1 cases


# the flow pictures (Figs. 5, 7) come from these cases of Figs. 6 and 8 (seed 1), which then
# also write their snapshots: one run serves both figures
SNAPSHOT_SCENES = {("sphere", 90.0, 1.0), ("rod3", 90.0, 1.0), ("rod3", 90.0, 0.0),
                   ("sphere", 45.0, 1.0), ("rod3", 45.0, 1.0)}


def case(code: str, grain: str, alpha: float, mu_T: float, scale: str, seed: int = 1) -> Case:
    snaps = SNAP_TBAR if seed == 1 and (grain, alpha, mu_T) in SNAPSHOT_SCENES else ()
    return Case(code, grain, float(alpha), float(mu_T), scale, int(seed), snaps)


def multisphere_cases(alpha: float, scale: str, seeds=(1,)) -> List[Case]:
    return [case(MULTISPHERE, g, alpha, 1.0, scale, s) for g in MS_GRAINS for s in seeds]


# the paper scale's set (issue 18): YADE costs about four times LIGGGHTS' CPU there, so it runs
# the mu_T = 1 cases of packing 1 (both targets, every shape: the cross-code check), LIGGGHTS
# every case (packings 1-3 at mu_T = 1: the seed spread); LIGGGHTS' multisphere bodies (their own
# insertion, a statistical check) at the smaller scales only (report_study.md has them)
PAPER_SCALE_YADE = {"mu_T": (1.0,), "seeds": (1,)}


def _in_set(c: Case) -> bool:
    """whether a case belongs to its scale's set of Figs. 6 and 8"""
    if c.scale != "paper":
        return True
    if c.code == MULTISPHERE:
        return False
    return c.code != "yade" or (c.mu_T in PAPER_SCALE_YADE["mu_T"]
                                and c.seed in PAPER_SCALE_YADE["seeds"])


def _impact_cases(alpha: float, mus, scale: str, seeds) -> List[Case]:
    cs = [case(c, g, alpha, mu, scale, s) for c in CODES for g in RIGID for mu in mus
          for s in (seeds if mu == 1.0 else (1,))] + multisphere_cases(alpha, scale, seeds)
    return [c for c in cs if _in_set(c)]


def fig6_cases(scale: str, seeds=(1,)) -> List[Case]:
    return _impact_cases(90.0, FIG6_MU, scale, seeds)


def fig8_cases(scale: str, seeds=(1,)) -> List[Case]:
    return _impact_cases(45.0, FIG8_MU, scale, seeds)


def fig5_cases(scale: str, seeds=(1,)) -> List[Case]:
    """Fig. 5: normal target; (a) spheres mu_T = 1, (b) rods Phi = 3 mu_T = 1, (c) same, 0."""
    cs = [case(c, g, 90.0, mu, scale) for c in CODES
          for g, mu in (("sphere", 1.0), ("rod3", 1.0), ("rod3", 0.0))]
    return [c for c in cs if _in_set(c)]


def fig7_cases(scale: str, seeds=(1,)) -> List[Case]:
    """Fig. 7: 45 deg target, mu_T = 1; (a) spheres, (b) rods Phi = 3."""
    return [c for c in (case(c, g, 45.0, 1.0, scale) for c in CODES for g in ("sphere", "rod3"))
            if _in_set(c)]


def scale_cases(scales=SCALE_NAMES) -> List[Case]:
    """the scale check: spheres and Phi = 3 rods on the 45 deg target, mu_T = 1, seed 1, in
    both codes, at each scale (the study-scale ones are cases of Fig. 8)."""
    return [case(c, g, 45.0, 1.0, sc) for sc in scales for c in CODES for g in ("sphere", "rod3")]


FIGURE_CASES = {"fig5": fig5_cases, "fig6": fig6_cases, "fig7": fig7_cases, "fig8": fig8_cases,
                "scale": lambda scale, seeds=(1,): scale_cases()}
