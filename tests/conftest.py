import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPO)


def pytest_configure(config):
    config.addinivalue_line("markers", "codes: runs YADE, LIGGGHTS or LAMMPS")
    config.addinivalue_line("markers", "slow: longer than CI allows; run by make targets")
