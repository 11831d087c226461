"""The repository stays light: what a figure needs is committed, compactly (issue: results/
under 40 MB with the paper-scale runs; no single file over 5 MB)."""
import os
import subprocess

from conftest import REPO

MAX_FILE = 5 * 2**20
MAX_TOTAL = 40 * 2**20


def _tracked():
    out = subprocess.run(["git", "ls-files", "-z", "results"], cwd=REPO, capture_output=True,
                         text=True, check=True).stdout
    return [f for f in out.split("\0") if f and os.path.exists(os.path.join(REPO, f))]


def test_no_committed_result_over_5_mb():
    big = [(f, os.path.getsize(os.path.join(REPO, f))) for f in _tracked()
           if os.path.getsize(os.path.join(REPO, f)) > MAX_FILE]
    assert not big, big


def test_results_under_40_mb():
    total = sum(os.path.getsize(os.path.join(REPO, f)) for f in _tracked())
    assert total <= MAX_TOTAL, f"{total / 2**20:.1f} MiB"
