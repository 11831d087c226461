"""Decks and scripts that run by hand: a deck's `index` defaults (a YADE script's default
parameter table) are the values the harness passes for one smoke case, in
<decks>/defaults/<deck>.in (yade_scripts/defaults/<script>.table) with the case's input files
beside them, and a reference made by the hand run itself (LAMMPS' examples/ convention: input
+ log.*.ref).

    python -m harness hand-runs [DECK ...]   write the defaults and references (of every deck)
    liggghts -in liggghts_decks/in.slug_impact       (from the repository root) hand runs
    yade -n -x yade_scripts/bonded_impact.py
    .venv/bin/lmp -in lammps_decks/in.bonded_impact_plugin   (our plugin, built by install.sh)
    .venv/liggghts_ff/lmp_auto -in liggghts_decks/in.bonded_impact   (LIGGGHTS' bond package)

DECKS are the impacts (their momenta are compared), hand_run_checks.CHECKS the other decks (the
slug's build, the verification's, the connectors' and the plugin's checks: their numbers).
The harness passes every variable a default exists for (codes.check_deck_defaults; a YADE
table has every column), and the defaults are not part of a result's key (codes.scene_text)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile

import pandas as pd

from ..io import write_json
from ..run import codes, impact, impulse
from . import sweep
from .hand_run_checks import CHECKS, stem as _stem


def _bonded_case(code: str, failure: str):
    from .fracture import bonded_case, v0_of
    return bonded_case(code, "rod3", "smoke", v0_of("rod3", 0.226), failure)


# deck (its path in the repository) -> (code, the case it runs by hand, the outputs it writes
# into the working folder)
DECKS = {
    "liggghts_decks/in.slug_impact": ("liggghts", sweep.Case("liggghts", "sphere", 45.0, 1.0,
                                                             "smoke"), ("forces", "watch", "final")),
    "liggghts_decks/in.slug_impact_multisphere": (
        "liggghts", sweep.Case("liggghts-ms", "rod3", 45.0, 1.0, "smoke"),
        ("forces", "watch", "final")),
    "yade_scripts/slug_impact.py": ("yade", sweep.Case("yade", "sphere", 45.0, 1.0, "smoke"),
                                    ("outdir",)),
    # bonded rods, brittle connectors, vbar0 = 0.226 (Fig. 9's point), in each code: YADE,
    # LAMMPS bpm/rotational, LIGGGHTS' bond package
    "yade_scripts/bonded_impact.py": ("yade", _bonded_case("yade", "brittle"), ("outdir",)),
    "lammps_decks/in.bonded_impact": ("lammps", _bonded_case("lammps", "brittle"),
                                      ("forces", "watch", "final", "bonds_out")),
    "liggghts_decks/in.bonded_impact": ("liggghts-ff", _bonded_case("liggghts", "brittle"),
                                        ("forces", "watch", "final", "bonds_out", "escaped")),
    # the same rods with the paper's plastic connector (eps_f = 10%): the LAMMPS plugin
    "lammps_decks/in.bonded_impact_plugin": ("lammps", _bonded_case("lammps", "plastic"),
                                             ("forces", "watch", "final", "bonds_out")),
    # rigid rods in LAMMPS (fix rigid/small), the third rigid-grain code
    "lammps_decks/in.slug_impact": ("lammps", sweep.Case("lammps", "rod3", 45.0, 1.0, "smoke"),
                                    ("forces", "watch", "final")),
}

ALL = sorted(DECKS) + sorted(CHECKS)


def _dirs(deck: str):
    """(code, the deck's folder, its defaults folder)"""
    decks = os.path.join(codes.REPO, os.path.dirname(deck))
    code = CHECKS[deck].code if deck in CHECKS else DECKS[deck][0]
    return code, decks, os.path.join(decks, "defaults")


def captured_args(deck: str, work: str) -> dict:
    """the -var values the harness passes for the deck's case (its files copied to work)"""
    try:
        with codes.capture(work):
            if deck in CHECKS:
                CHECKS[deck].run()
            else:
                case = DECKS[deck][1]
                impact.run_case(case.code, case.grain, case.alpha, case.scale, case.model,
                                os.path.join(work, "out"), snap_tbar=case.snapshots)
    except codes.Captured as got:
        a = got.args
        if got.code == "yade":          # the table: a header line and one line of values
            names, values = (line.split() for line in open(
                os.path.join(work, os.path.basename(a[-1]))).read().splitlines()[:2])
            return dict(zip(names, values))
        return {a[i + 1]: a[i + 2] for i in range(len(a) - 2) if a[i] == "-var"}
    raise RuntimeError(f"{deck}: the harness launched no code")


def _localised(deck: str, values: dict, work: str, out: str) -> dict:
    """the harness' values for a hand run: outputs in the working folder, no snapshots, the
    input files the harness wrote copied beside the defaults"""
    code, _, _ = _dirs(deck)
    outputs = CHECKS[deck].outputs if deck in CHECKS else DECKS[deck][2]
    stem, got = _stem(deck), {}
    for k, v in values.items():
        if k == "deck_dir":
            continue
        if k in outputs:    # YADE: its output folder is the working one, a file keeps its name
            v = ("." if k == "outdir" else os.path.basename(v)) if code == "yade" else \
                f"{stem}.{os.path.basename(v)}"
        elif k in ("snap_every", "snapSteps"):
            v = "0" if code != "yade" else "none"       # no snapshots by hand
        elif k == "snap_dir":
            v = "."
        elif k == "plugin":       # the built plugin, where install.sh puts it
            v = "${deck_dir}/../" + os.path.relpath(v, codes.REPO)
        elif os.path.isabs(v) and os.path.isfile(os.path.join(work, os.path.basename(v))):
            name = _input_copy(os.path.join(work, os.path.basename(v)), out,
                               f"{stem}.{os.path.basename(v)}")   # an input the harness wrote
            v = name if code == "yade" else "${deck_dir}/defaults/" + name
        got[k] = v
    return got


def _input_copy(src: str, out: str, name: str) -> str:
    """the name of src's copy in the defaults folder: its own (name), or another deck's input
    with the same bytes (two decks of one case read one file), else src copied as name"""
    import filecmp
    for other in [name] + sorted(os.listdir(out)):
        if os.path.isfile(os.path.join(out, other)) and filecmp.cmp(
                src, os.path.join(out, other), shallow=False):
            return other
    shutil.copy(src, os.path.join(out, name))
    return name


def write_defaults(deck: str) -> str:
    """defaults/<deck>.in (a YADE script's defaults/<script>.table) and its input files, from
    the harness' own values for the deck's case"""
    code, _, out = _dirs(deck)
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        values = _localised(deck, captured_args(deck, work), work, out)
    case = CHECKS[deck].case if deck in CHECKS else "{0.scale} {0.name}".format(DECKS[deck][1])
    what = f"the harness' values for {case} (python -m harness hand-runs)"
    if code == "yade":   # YADE's parameter table: no comment lines, the header first
        path = os.path.join(out, f"{_stem(deck)}.table")
        text = " ".join(values) + "\n" + " ".join(values.values()) + "\n"
    else:
        path = os.path.join(out, f"{_stem(deck)}.in")
        text = (f"# Hand-run defaults of {deck}: {what};\n# the harness passes each of them "
                f"with -var\n" + "".join(f"variable {k:<12} index {v}\n"
                                           for k, v in values.items()))
    with open(path, "w") as f:
        f.write(text)
    return path


def defaults(deck: str) -> dict:
    """the committed hand-run defaults of a deck (or YADE script), by name"""
    import re
    code, _, out = _dirs(deck)
    if code == "yade":
        names, values = (line.split() for line in open(
            os.path.join(out, f"{_stem(deck)}.table")).read().splitlines()[:2])
        return dict(zip(names, values))
    text = open(os.path.join(out, f"{_stem(deck)}.in")).read()
    return dict(re.findall(r"^variable (\w+)\s+index (\S+)", text, re.M))


def hand_run(deck: str, cwd: str, log: str = "none", extra: dict | None = None
             ) -> subprocess.CompletedProcess:
    """the deck as a user runs it, with only its folder given (cwd: where its outputs go);
    extra: -var values over its defaults (a deck's switch, e.g. budget 0)"""
    code, decks, _ = _dirs(deck)
    if code == "yade":
        res = subprocess.run([codes.executable(code), "-n", "-x",
                              os.path.join(decks, os.path.basename(deck))],
                             cwd=cwd, capture_output=True, text=True, env=codes.env_for(code))
        if log != "none":
            with open(log, "w") as f:
                f.write(res.stdout)
        return res
    cmd = [codes.executable(code), "-in", os.path.join(decks, os.path.basename(deck)),
           "-var", "deck_dir", decks,
           "-log", log] + codes.var_args(extra or {})
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=codes.env_for(code))


def _forces(deck: str, cwd: str) -> pd.DataFrame:
    code, case, _ = DECKS[deck]
    if code == "yade":
        return pd.read_csv(os.path.join(cwd, "case.forces.csv"))
    path = os.path.join(cwd, f"{_stem(deck)}.forces.txt")
    if code == "lammps":   # LAMMPS runs in the target's frame: back to the lab's
        from ..run.runners import lammps_forces
        from ..run.scene import target_rows
        return lammps_forces(path, target_rows(case.alpha))
    return pd.read_csv(path, sep=r"\s+", engine="c")


def momenta(deck: str, cwd: str) -> dict:
    """the transmitted momenta of a hand run, from its force log (the reference's I0)"""
    ref = reference(deck)
    return impulse.momenta(_forces(deck, cwd), ref["dt"], ref["I0"])


def result(deck: str, cwd: str) -> dict:
    """what a hand run gives: the transmitted momenta (impact decks) or its check's numbers
    (restitution, contact time, rebound; a connector's spring) from its output"""
    if deck not in CHECKS:
        return momenta(deck, cwd)
    return CHECKS[deck].read(os.path.join(cwd, CHECKS[deck].out))


def ref_path(deck: str) -> str:
    return os.path.join(_dirs(deck)[2], f"{_stem(deck)}.ref.json")


def reference(deck: str) -> dict:
    with open(ref_path(deck)) as f:
        return json.load(f)


def write_reference(deck: str) -> dict:
    """run the deck by hand; keep its log (log.<deck>.ref) and its momenta (a verification
    deck: its measured quantities), with the harness' own run of the same case beside them"""
    code, _, out = _dirs(deck)
    with tempfile.TemporaryDirectory() as work:
        res = hand_run(deck, work, log=os.path.join(out, f"log.{_stem(deck)}.ref"))
        if res.returncode != 0:
            raise codes.CodeError(code, f"hand run of {deck} failed", res.stdout)
        if deck in CHECKS:
            ref = {"deck": deck, "case": CHECKS[deck].case, "hand_run": result(deck, work),
                   "harness": CHECKS[deck].run()}
            write_json(ref_path(deck), ref)
            return ref
        case = DECKS[deck][1]
        harness = impact.run_case(case.code, case.grain, case.alpha, case.scale, case.model,
                                  os.path.join(work, "harness"))
        ref = {"deck": deck, "case": f"{case.scale}/{case.name}", "I0": harness["I0"],
               "dt": case.model.dt, "code_version": harness["code_version"],
               "hand_run": impulse.momenta(_forces(deck, work), case.model.dt, harness["I0"]),
               "harness": {k: harness[k] for k in ("IT_over_I0", "IT_z_over_I0",
                                                    "IT_y_over_I0", "JT_y_over_I0")}}
    write_json(ref_path(deck), ref)
    return ref


def main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(description="the hand-run defaults and references of the decks")
    ap.add_argument("decks", nargs="*", metavar="DECK",
                    help="these only (default: all): " + ", ".join(ALL))
    decks = ap.parse_args(argv or []).decks
    unknown = [d for d in decks if d not in ALL]
    if unknown:
        ap.error(f"no hand run for {', '.join(unknown)}; allowed: {', '.join(ALL)}")
    for deck in decks or ALL:
        print(f"hand-runs: {write_defaults(deck)}")
        ref = write_reference(deck)
        if deck in DECKS:
            print(f"hand-runs: {deck}: I_T/I0 {ref['hand_run']['IT_over_I0']:.6f} by hand, "
                  f"{ref['harness']['IT_over_I0']:.6f} by the harness -> {ref_path(deck)}")
            continue
        diff = max(abs(ref["hand_run"][q] - v) / max(abs(v), 1e-300)
                   for q, v in ref["harness"].items())
        print(f"hand-runs: {deck}: {len(ref['harness'])} numbers, largest relative difference "
              f"by hand against the harness {diff:.1e} -> {ref_path(deck)}")
    return 0
