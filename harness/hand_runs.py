"""Decks that run by hand: each deck's `index` defaults are the values the harness passes for
one smoke case, in <decks>/defaults/<deck>.in with the case's input files beside them, and a
reference made by the hand run itself (LAMMPS' examples/ convention: input + log.*.ref).

    python -m harness hand-runs            write the defaults and references of every deck
    liggghts -in liggghts_decks/in.slug_impact       (from the repository root) the hand run

The harness passes every variable a default exists for (codes.check_deck_defaults), and the
defaults are not part of a result's key (sweep.scene_text)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile

import pandas as pd

from . import codes, impact, sweep
from .io import write_json

# deck -> (code, the case it runs by hand, the outputs it writes into the working folder)
DECKS = {
    "in.slug_impact": ("liggghts", sweep.Case("liggghts", "sphere", 45.0, 1.0, "smoke"),
                       ("forces", "watch", "final")),
}


def _dirs(deck: str):
    code = DECKS[deck][0]
    decks = codes.LAMMPS_DECKS if code == "lammps" else codes.LIGGGHTS_DECKS
    return code, decks, os.path.join(decks, "defaults")


def captured_args(deck: str, work: str) -> dict:
    """the -var values the harness passes for the deck's case (its files copied to work)"""
    code, case, _ = DECKS[deck]
    try:
        with codes.capture(work):
            impact.run_case(case.code, case.grain, case.alpha, case.scale, case.model,
                            os.path.join(work, "out"), snap_tbar=case.snapshots)
    except codes.Captured as got:
        a = got.args
        return {a[i + 1]: a[i + 2] for i in range(len(a) - 2) if a[i] == "-var"}
    raise RuntimeError(f"{deck}: the harness launched no code")


def write_defaults(deck: str) -> str:
    """defaults/<deck>.in and its input files, from the harness' own values for the case"""
    code, decks, out = _dirs(deck)
    _, case, outputs = DECKS[deck]
    os.makedirs(out, exist_ok=True)
    stem = deck.replace("in.", "", 1)
    with tempfile.TemporaryDirectory() as work:
        values = captured_args(deck, work)
        lines = []
        for k, v in values.items():
            if k == "deck_dir":
                continue
            if k in outputs:
                v = f"{stem}.{os.path.basename(v)}"     # the hand run's outputs: its folder
            elif k == "snap_every":
                v = "0"                                  # no snapshots by hand
            elif k == "snap_dir":
                v = "."
            elif os.path.isabs(v) and os.path.isfile(os.path.join(work, os.path.basename(v))):
                name = f"{stem}.{os.path.basename(v)}"    # an input the harness wrote
                shutil.copy(os.path.join(work, os.path.basename(v)), os.path.join(out, name))
                v = "${deck_dir}/defaults/" + name
            lines.append(f"variable {k:<12} index {v}")
    path = os.path.join(out, f"{stem}.in")
    with open(path, "w") as f:
        f.write(f"# Hand-run defaults of {deck}: the harness' values for {case.scale} "
                f"{case.name}\n# (written by `python -m harness hand-runs`; the harness "
                f"passes each of them with -var)\n" + "\n".join(lines) + "\n")
    return path


def hand_run(deck: str, cwd: str, log: str = "none") -> subprocess.CompletedProcess:
    """the deck as a user runs it, with only its folder given (cwd: where its outputs go)"""
    code, decks, _ = _dirs(deck)
    cmd = [codes.executable(code), "-in", os.path.join(decks, deck), "-var", "deck_dir", decks,
           "-log", log]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=codes.env_for(code))


def momenta(deck: str, cwd: str) -> dict:
    """the transmitted momenta of a hand run, from its force log (the reference's I0)"""
    stem = deck.replace("in.", "", 1)
    forces = pd.read_csv(os.path.join(cwd, f"{stem}.forces.txt"), sep=" ", engine="c")
    ref = reference(deck)
    return impact.momenta(forces, ref["dt"], ref["I0"])


def ref_path(deck: str) -> str:
    return os.path.join(_dirs(deck)[2], f"{deck.replace('in.', '', 1)}.ref.json")


def reference(deck: str) -> dict:
    with open(ref_path(deck)) as f:
        return json.load(f)


def write_reference(deck: str) -> dict:
    """run the deck by hand; keep its log (log.<deck>.ref) and its momenta, with the harness'
    own run of the same case beside them"""
    _, decks, out = _dirs(deck)
    _, case, _ = DECKS[deck]
    stem = deck.replace("in.", "", 1)
    with tempfile.TemporaryDirectory() as work:
        res = hand_run(deck, work, log=os.path.join(out, f"log.{stem}.ref"))
        if res.returncode != 0:
            raise codes.CodeError(DECKS[deck][0], f"hand run of {deck} failed", res.stdout)
        harness = impact.run_case(case.code, case.grain, case.alpha, case.scale, case.model,
                                  os.path.join(work, "harness"))
        forces = pd.read_csv(os.path.join(work, f"{stem}.forces.txt"), sep=" ", engine="c")
        ref = {"deck": deck, "case": f"{case.scale}/{case.name}", "I0": harness["I0"],
               "dt": case.model.dt, "code_version": harness["code_version"],
               "hand_run": impact.momenta(forces, case.model.dt, harness["I0"]),
               "harness": {k: harness[k] for k in ("IT_over_I0", "IT_z_over_I0",
                                                    "IT_y_over_I0", "JT_y_over_I0")}}
    write_json(ref_path(deck), ref)
    return ref


def main(argv=None) -> int:
    for deck in DECKS:
        print(f"hand-runs: {write_defaults(deck)}")
        ref = write_reference(deck)
        print(f"hand-runs: {deck}: I_T/I0 {ref['hand_run']['IT_over_I0']:.6f} by hand, "
              f"{ref['harness']['IT_over_I0']:.6f} by the harness -> {ref_path(deck)}")
    return 0
