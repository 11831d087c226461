"""Per-code values reproduce the model's contact values under each code's own rules."""
import math

import pytest

from harness.model import mapping
from harness.model.params import ParameterError, make_model


def yade_combine(a, b):
    """YADE ViscElMat combination of two materials (measured, see test_verification)."""
    return a * b / (a + b)


@pytest.mark.parametrize("target", ["same_gamma", "same_e"])
def test_yade_materials_combine_to_the_paper_values(target):
    m = make_model(options={"target_damping": target})
    v = mapping.yade_values(m)
    assert yade_combine(v["kn"], v["kn"]) == pytest.approx(m.Kn, rel=1e-12)
    assert yade_combine(v["kn"], v["knW"]) == pytest.approx(m.Kn, rel=1e-12)
    assert yade_combine(v["ks"], v["ksW"]) == pytest.approx(m.Ks, rel=1e-12)
    assert yade_combine(v["cn"], v["cn"]) == pytest.approx(m.damping_coefficient("grain"),
                                                           rel=1e-12)
    assert yade_combine(v["cn"], v["cnW"]) == pytest.approx(m.damping_coefficient("target"),
                                                            rel=1e-12)
    assert (v["muP"], v["muT"]) == (m.mu_p, m.mu_T)


def test_yade_cannot_run_unclipped():
    with pytest.raises(ParameterError, match="unclipped.*yade"):
        mapping.yade_values(make_model(options={"normal_force": "unclipped"}))


def test_liggghts_absolute_damping_values():
    m = make_model()
    v = mapping.liggghts_vars(m)
    assert v["cn_gg"] == pytest.approx(m.m_p / 2 * m.gamma_n("grain"))
    assert v["cn_gt"] == pytest.approx(m.m_p * m.gamma_n("grain"))  # same gamma, m_eff = m_p
    assert v["kn_gg"] == v["kn_gt"] == m.Kn and v["kt_gt"] == pytest.approx(m.Kn * 2 / 7)
    assert v["clip"] == "on"
    assert mapping.liggghts_vars(make_model(options={"normal_force": "unclipped"}))["clip"] == "off"


def test_lammps_values():
    m = make_model(options={"target_damping": "same_e"})
    v = mapping.lammps_vars(m)
    assert v["cn_gt"] == pytest.approx(math.sqrt(2) * v["cn_gg"])
    assert v["clip"] == "limit_damping"
    assert mapping.lammps_vars(make_model(options={"normal_force": "unclipped"}))["clip"] == ""


@pytest.mark.parametrize("grain", ["rod3-bonded", "cube8-bonded"])
def test_liggghts_bond_gran_values_give_the_beams_springs(grain):
    # bond_gran: R = ro min(r1, r2), A = pi R^2, I = pi R^4/4, J = 2 I (bond_gran.cpp), axial
    # Sn A/L, bending Sn I/L, twist St J/L, shear St A/L: the beam's three springs exactly,
    # its own shear spring G A/L (bond_shear = parallel_bond), first-fibre yield stresses
    m = make_model(grain=grain, options={"bond_failure": "brittle"})
    v, b = mapping.liggghts_bond_vars(m), m.beam
    R = v["b_ro"] * m.d_p / 2
    A, I = math.pi * R ** 2, math.pi * R ** 4 / 4
    assert v["b_E"] * A / b.L == pytest.approx(b.k_axial, rel=1e-12)
    assert v["b_E"] * I / b.L == pytest.approx(b.k_bend, rel=1e-12)
    assert v["b_G"] * 2 * I / b.L == pytest.approx(b.k_twist, rel=1e-12)
    ms = make_model(grain=grain, options={"bond_shear": "parallel_bond"})
    assert v["b_G"] * A / b.L == pytest.approx(ms.beam.k_shear, rel=1e-12)
    assert v["b_sigma"] * A == pytest.approx(b.N_y, rel=1e-12)          # tension at N_y
    assert v["b_sigma"] * I / R == pytest.approx(b.M_p * 3 * math.pi / 16, rel=1e-12)
    assert v["contact"] == 1                                            # replace
    el = mapping.liggghts_bond_vars(make_model(grain=grain, options={"bond_failure": "elastic"}))
    assert el["b_sigma"] == el["b_tau"] == mapping.LIGGGHTS_NEVER_PA


def test_liggghts_refuses_plastic_connectors():
    with pytest.raises(ParameterError, match="plastic cannot run in LIGGGHTS.*brittle, elastic"):
        mapping.liggghts_bond_vars(make_model(grain="rod3-bonded"))


def test_liggghts_bond_state_follows_each_grain_to_its_deletion(tmp_path):
    # two rods (atoms 1-3, 4-6); rod 1 leaves after chunk 1 with bond 1-2 already broken and
    # flagged, rod 2 stays: bond 4-5 breaks in chunk 2 and leaves the list, 5-6 lives
    import numpy as np
    from harness.slug.packing import Packing
    from harness.run.runners import liggghts_bond_state
    p = Packing(grain=np.repeat([0, 1], 3), pos=np.zeros((6, 3)), radius=np.ones(6),
                vel=np.zeros((6, 3)), density=1.0, shape="rod3",
                bonds=np.array([[0, 1, 1], [1, 2, 1], [3, 4, 1], [4, 5, 1]]))

    def dump(path, blocks, what):
        with open(path, "w") as f:
            for step, rows in blocks:
                f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF {what}\n{len(rows)}\n"
                        "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                        f"ITEM: {'ENTRIES' if what == 'ENTRIES' else 'ATOMS'} c\n")
                f.writelines(" ".join(map(str, r)) + "\n" for r in rows)
    dump(tmp_path / "b", [(0, [(1, 2, 0), (2, 3, 0), (4, 5, 0), (5, 6, 0)]),
                          (100, [(1, 2, 1), (2, 3, 0), (4, 5, 0), (5, 6, 0)]),
                          (200, [(5, 6, 0)])], "ENTRIES")
    dump(tmp_path / "e", [(0, []), (100, [(3,)]), (200, [])], "ATOMS")
    st = liggghts_bond_state(p, str(tmp_path / "b"), str(tmp_path / "e"))
    assert st.intact.tolist() == [0, 1, 0, 1]
