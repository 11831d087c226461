"""The code-neutral packing: geometry, inertia, round trip, read_data files."""
import math

import numpy as np
import pytest

from harness.model.grains import body_offsets, inertia_tensor, quat_between, quat_to_matrix
from harness.slug.packing import Packing, concat, single_grain


def test_rod_and_cube_inertia_by_hand():
    d, rho = 416e-6, 2700.0
    m = math.pi / 6 * d**3 * rho
    J = inertia_tensor(body_offsets("rod3", d), d, rho)
    own = 0.4 * m * (d / 2) ** 2
    assert J[0, 0] == pytest.approx(3 * own)                 # about the rod axis
    assert J[1, 1] == pytest.approx(3 * own + 2 * m * d * d)  # two spheres at +-d
    c = 300e-6
    mc = math.pi / 6 * c**3 * rho
    Jc = inertia_tensor(body_offsets("cube8", c), c, rho)
    # each sphere at (+-c/2)^3: r^2 - r_x^2 = c^2/2
    assert np.allclose(Jc, np.eye(3) * 8 * (0.4 * mc * (c / 2) ** 2 + mc * c * c / 2))


def test_quaternions():
    q = quat_between((1, 1, 1), (0, 0, -1))
    R = quat_to_matrix(q)
    assert np.allclose(R @ (np.ones(3) / math.sqrt(3)), (0, 0, -1))
    assert np.allclose(R @ R.T, np.eye(3))
    assert np.allclose(quat_to_matrix(quat_between((1, 0, 0), (-1, 0, 0))) @ (1, 0, 0),
                       (-1, 0, 0))


def test_round_trip_and_data_file(tmp_path):
    a = single_grain("rod3", 416e-6, 2700.0, (0, 0, 1e-3), quat_between((1, 0, 0), (0, 0, 1)),
                     (0, 0, -100.0), meta={"seed": 7})
    b = single_grain("rod3", 416e-6, 2700.0, (2e-3, 0, 1e-3), (1, 0, 0, 0), (0, 0, -100.0))
    p = concat([a, b])
    path = str(tmp_path / "p.csv")
    p.write(path)
    q = Packing.read(path)
    assert np.array_equal(q.pos, p.pos) and np.array_equal(q.grain, [0, 0, 0, 1, 1, 1])
    assert q.sidecar()["n_grains"] == 2 and q.meta["seed"] == 7
    assert q.masses.sum() == pytest.approx(6 * math.pi / 6 * 416e-6**3 * 2700)
    # rod axis along z for the first grain
    assert np.allclose(np.ptp(q.pos[:3], axis=0), (0, 0, 2 * 416e-6))
    data = str(tmp_path / "p.data")
    p.write_lammps_data(data, [(-1e-2, 1e-2)] * 3, style="hybrid granular molecular")
    lines = open(data).read().split("Atoms")[1].split("Velocities")[0].split("\n")
    rows = [r.split() for r in lines if r.strip()]
    assert len(rows) == 6 and [r[-1] for r in rows] == ["1", "1", "1", "2", "2", "2"]
    assert float(rows[0][5]) == pytest.approx(416e-6)  # id type x y z diameter density mol
