"""Launching the codes (harness/run/codes.py): each run's own CPU time and peak memory come from
os.wait4, and a run past its time limit is killed and reported."""
import subprocess
import sys

import pytest

from harness.run import codes


def test_child_usage_is_its_own():
    """a child that holds 200 MiB and spins for 0.3 s CPU: its peak memory and CPU time."""
    prog = ("import time; a = bytearray(200 * 2**20); t = time.process_time()\n"
            "while time.process_time() - t < 0.3: pass")
    rc, out, ru = codes._run_measured([sys.executable, "-c", prog], cwd=".", env=None,
                                      timeout=30)
    assert rc == 0, out
    assert 200 <= ru.ru_maxrss / 1024 < 400
    assert 0.3 <= ru.ru_utime + ru.ru_stime < 5


def test_timeout_kills_the_child():
    with pytest.raises(subprocess.TimeoutExpired):
        codes._run_measured(["sleep", "30"], cwd=".", env=None, timeout=0.5)
