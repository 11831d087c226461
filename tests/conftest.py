import os
import shutil
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPO)


def pytest_configure(config):
    config.addinivalue_line("markers", "codes: runs YADE, LIGGGHTS or LAMMPS")
    config.addinivalue_line("markers", "slow: longer than CI allows; run by make targets")


@pytest.fixture
def model():
    from harness.params import make_model
    return make_model()


def have(code):
    from harness import codes
    try:
        codes.executable(code)
        return True
    except codes.CodeError:
        return False
