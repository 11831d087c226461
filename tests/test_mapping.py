"""Per-code values reproduce the model's contact values under each code's own rules."""
import math

import pytest

from harness import mapping
from harness.params import ParameterError, make_model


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
