"""Refused input: a clear message naming the parameter and its range, a non-zero exit, no
output; a missing or crashing code: reported with its log, nothing recorded."""
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from harness.run import codes
from harness.studies import verification

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def harness(*args, env=None, cwd=None):
    return subprocess.run([sys.executable, "-m", "harness", *args], cwd=cwd or REPO,
                          capture_output=True, text=True, env=env)


@pytest.mark.parametrize("args,needle", [
    (["--set", "e=1.5"], "parameter e = 1.5 is outside its allowed range (0.0, 1.0]"),
    (["--set", "e=0"], "parameter e = 0.0 is outside"),
    (["--set", "Kn=-1"], "parameter Kn = -1.0 is outside its allowed range (0.0, inf)"),
    (["--set", "rho_p=0"], "parameter rho_p"),
    (["--set", "dt_over_te=0.5"], "parameter dt_over_te = 0.5"),
    (["--set", "grain=ellipsoid"], "unknown name"),
    (["--set", "normal_force=soft"], "option normal_force = 'soft' is not allowed"),
    (["--set", "normal_force=unclipped"], "cannot run in YADE"),
])
def test_refused_before_any_code_runs(tmp_path, args, needle):
    out = tmp_path / "out"
    r = harness("verify-report", "--codes", "yade", "--out", str(out), *args)
    assert r.returncode == 2, r.stderr
    assert needle in r.stderr
    assert not out.exists()          # nothing written
    assert "verify: running" not in r.stderr  # no code launched


def test_run_refuses_alpha_through_set(tmp_path):
    # --alpha sets the target; a --set alpha= was overwritten by --alpha's default (90 deg)
    out = tmp_path / "out"
    r = harness("run", "--code", "lammps", "--grain", "rod3-bonded", "--set", "alpha=45",
                "--out", str(out))
    assert r.returncode == 2 and "give the target angle with --alpha" in r.stderr
    assert not out.exists()


def test_unknown_code_refused():
    r = harness("verify", "--code", "abaqus")
    assert r.returncode == 2 and "invalid choice: 'abaqus'" in r.stderr


def test_missing_code_reported(tmp_path):
    env = dict(os.environ, PATH=str(tmp_path))  # no liggghts on this PATH
    r = harness("verify", "--code", "liggghts", env=env)
    assert r.returncode == 3 and "executable 'liggghts' not found" in r.stderr


@pytest.mark.codes
def test_crash_reported_with_log_tail(tmp_path):
    deck = tmp_path / "in.bad"
    deck.write_text("units si\nthis_is_not_a_command 1\n")
    with pytest.raises(codes.CodeError) as exc:
        codes.run("liggghts", ["-in", str(deck)], cwd=str(tmp_path),
                  log_path=str(tmp_path / "log"))
    assert "Unknown command" in str(exc.value) and "last lines of the liggghts log" in str(exc.value)


def test_nan_trajectory_is_not_a_result():
    c = verification.default_cases((0.01,))[0]
    t = pd.DataFrame({k: [0.0, 1.0, np.nan, 0.0] for k in
                      ("t", "fx", "fy", "fz", "vx0", "vz0", "vx1", "vz1")})
    with pytest.raises(codes.CodeError, match="NaN"):
        verification.measure(c, t, 1e-9)
    t = t.fillna(1.0)
    with pytest.raises(codes.CodeError, match="still in contact"):
        verification.measure(c, t.assign(fx=[0, 1.0, 1.0, 1.0]), 1e-9)


@pytest.mark.parametrize("args,needle", [
    (["run", "--code", "liggghts", "--grain", "sphere", "--np", "0"], "NP"),
    (["run", "--code", "liggghts", "--grain", "sphere", "--np", "9999"], "NP"),
    (["sweep", "fig6", "--scale", "smoke", "--shard", "3/3"], "--shard '3/3'"),
    (["sweep", "fig6", "--scale", "smoke", "--shard", "x"], "--shard 'x'"),
])
def test_parallel_options_refused_before_anything_runs(tmp_path, args, needle):
    out = tmp_path / "out"
    extra = ["--out", str(out)] if args[0] == "run" else []
    r = harness(*args, *extra)
    assert r.returncode == 2, r.stderr
    assert needle in r.stderr
    assert not out.exists()


def test_shards_partition_the_cases():
    from harness import cli
    from harness.studies import sweep
    cases = list(dict.fromkeys(sweep.fig8_cases("smoke", (1, 2, 3))))
    parts = [cases[k::3] for k in range(3)]
    assert cli.shard("1/3") == (1, 3)
    assert sorted(c.name for p in parts for c in p) == sorted(c.name for c in cases)
    assert not set(parts[0]) & set(parts[1])


@pytest.mark.parametrize("args,needles", [
    # the plain default bonded run (v0 = 100 m/s, plastic connectors): YADE was measured
    # unstable there (harness/model/params.measured_unstable); refused with the reason and the
    # alternative, nothing written, no code launched
    ([], ["measured stable up to vbar0 = 0.226", "unstable at 100 m/s", "--code lammps"]),
    (["--set", "vbar0=0.3"], ["vbar0 = 0.3", "--code lammps"]),
    (["--set", "vbar0=0.17", "--set", "dt_over_te=0.05"], ["t_e/40", "--code lammps"]),
    (["--set", "bond_failure=elastic", "--set", "v0=5"],
     ["elastic connectors were measured unstable", "--code lammps"]),
])
def test_yade_bonded_runs_measured_unstable_are_refused(tmp_path, args, needles):
    out = tmp_path / "out"
    r = harness("run", "--code", "yade", "--grain", "rod3-bonded", "--alpha", "45",
                "--out", str(out), *args)
    assert r.returncode == 2, r.stderr
    assert all(n in r.stderr for n in needles), r.stderr
    assert not out.exists()
