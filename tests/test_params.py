"""The parameter model against hand calculations (values worked out on paper, from the
paper's section 2.4: D = 600 um, rho = 2700, Kn = 0.69 MN/m, Ks/Kn = 2/7, e = 0.7)."""
import math

import pytest

from harness.model import contact_law as cl
from harness.model.params import DT_SAFETY, ParameterError, make_model, parse_sets

# hand calculations
M_P = math.pi / 6 * 600e-6**3 * 2700          # 3.0536e-7 kg
LN_E = math.log(0.7)
ZETA = -LN_E / math.sqrt(math.pi**2 + LN_E**2)  # 0.112808
GAMMA = 2 * ZETA * math.sqrt(0.69e6 / (M_P / 2))  # 4.7963e5 1/s
T_E = -2 * LN_E / GAMMA                        # 1.4873 us


def test_sub_particle_mass_and_paper_damping():
    m = make_model(options={"damping": "eq2.3"})
    assert m.m_p == pytest.approx(3.0536e-7, rel=1e-4)
    assert m.gamma_n_paper == pytest.approx(4.7963e5, rel=1e-4)
    assert m.gamma_n("grain") == pytest.approx(GAMMA, rel=1e-12)
    assert m.t_e == pytest.approx(1.4873e-6, rel=1e-4)
    assert m.t_e == pytest.approx(T_E, rel=1e-12)


def test_eq_2_3_as_printed_returns_e():
    """eq. (2.3): e = exp(-pi (8 Kn / (gamma^2 m_p) - 1)^(-1/2)) with the model's gamma."""
    m = make_model()
    g = m.gamma_n_paper
    e = math.exp(-math.pi * (8 * m.Kn / (g * g * m.m_p) - 1) ** -0.5)
    assert e == pytest.approx(0.7, rel=1e-12)
    # eq. (2.4)
    assert m.t_e == pytest.approx(-2 * math.log(e) / g, rel=1e-12)


@pytest.mark.parametrize("grain,n,d_p", [("sphere", 1, 600e-6), ("rod2", 2, 476.22e-6),
                                         ("rod3", 3, 416.017e-6), ("rod4", 4, 377.976e-6),
                                         ("cube8", 8, 300e-6)])
def test_equal_volume_sub_particles(grain, n, d_p):
    m = make_model(grain=grain)
    assert m.n_sub == n
    assert m.d_p == pytest.approx(d_p, rel=1e-5)
    assert m.m_grain == pytest.approx(M_P, rel=1e-12)  # every grain has the sphere's volume
    assert m.m_eff("grain") == pytest.approx(m.m_p / 2)
    assert m.m_eff("target") == pytest.approx(m.m_p)


def test_slug_grain_count_and_mass():
    m = make_model()
    v_slug = math.pi / 4 * 12.7e-3**2 * 50e-3
    assert m.n_grains == round(0.25 * v_slug / (math.pi / 6 * 600e-6**3)) == 14001
    assert m.m_slug == pytest.approx(4.2e-3, rel=0.02)  # paper: m_slug = 4.2 g
    assert m.I0 == pytest.approx(m.m_slug * 100.0)


def test_target_damping_readings():
    lit = make_model(options={"normal_force": "unclipped", "target_damping": "same_gamma"})
    # same gamma_n, m_eff = m_p: zeta grows by sqrt(2)
    zt = ZETA * math.sqrt(2)
    assert lit.restitution("target") == pytest.approx(
        math.exp(-math.pi * zt / math.sqrt(1 - zt * zt)), rel=1e-12)
    assert lit.restitution("target") == pytest.approx(0.602, abs=1e-3)  # docs/code-facts.md: 0.602
    w0 = math.sqrt(0.69e6 / M_P)
    assert lit.contact_time("target") == pytest.approx(math.pi / (w0 * math.sqrt(1 - zt * zt)),
                                                       rel=1e-12)  # 2.117 us
    assert lit.damping_coefficient("target") == pytest.approx(
        2 * lit.damping_coefficient("grain"), rel=1e-12)
    same = make_model(options={"normal_force": "unclipped", "target_damping": "same_e"})
    assert same.restitution("target") == pytest.approx(0.7, rel=1e-12)
    assert same.damping_coefficient("target") == pytest.approx(
        math.sqrt(2) * same.damping_coefficient("grain"), rel=1e-12)


def test_clipped_law_options():
    eq23 = make_model(options={"normal_force": "clipped", "damping": "eq2.3"})
    # the paper's gamma under the clip restitutes more (docs/code-facts.md: YADE measured 0.7186 at
    # t_e/400; the step error there is +0.0004)
    assert eq23.restitution("grain") == pytest.approx(0.7182, abs=2e-4)
    match = make_model(options={"normal_force": "clipped", "damping": "match_e"})
    assert match.restitution("grain") == pytest.approx(0.7, rel=1e-10)
    assert match.gamma_n("grain") > eq23.gamma_n("grain")


def test_critical_step():
    m = make_model()
    w0 = math.sqrt(m.Kn / (m.m_p / 2))
    z = m.zeta("grain")
    assert m.dt_critical == pytest.approx(2 / w0 * (math.sqrt(1 + z * z) - z), rel=1e-12)
    assert m.dt == pytest.approx(0.1 * m.t_e)


def test_record_holds_options_and_values():
    rec = make_model().record()
    assert rec["options"] == {"normal_force": "clipped", "damping": "match_e",
                              "target_damping": "same_gamma"}
    assert rec["values"]["Kn"] == 0.69e6
    assert rec["derived"]["n_grains"] == 14001


@pytest.mark.parametrize("kw,name", [
    ({"e": 0.0}, "e"), ({"e": 1.5}, "e"), ({"e": -0.1}, "e"), ({"Kn": 0}, "Kn"),
    ({"Kn": -5}, "Kn"), ({"rho_p": 0}, "rho_p"), ({"D": -1e-3}, "D"),
    ({"mu_T": -1}, "mu_T"), ({"v0": 0}, "v0"), ({"Ks_over_Kn": 0}, "Ks_over_Kn"),
    ({"volume_fraction": 0.9}, "volume_fraction"), ({"e": "abc"}, "e"),
    ({"e": float("nan")}, "e"), ({"seed": 1.5}, "seed")])
def test_out_of_range_refused_with_name_and_range(kw, name):
    with pytest.raises(ParameterError) as exc:
        make_model(**kw)
    msg = str(exc.value)
    assert name in msg and ("range" in msg)


def test_unknown_names_refused():
    with pytest.raises(ParameterError, match="grain shape 'ellipsoid'"):
        make_model(grain="ellipsoid")
    with pytest.raises(ParameterError, match="unknown parameter 'Kt'"):
        make_model(Kt=1.0)
    with pytest.raises(ParameterError, match="normal_force"):
        make_model(options={"normal_force": "soft"})


def test_time_step_above_bound_refused():
    m = make_model()
    limit = DT_SAFETY * m.dt_critical / m.t_e
    make_model(dt_over_te=0.99 * limit)
    with pytest.raises(ParameterError, match=r"dt_over_te.*allowed range \(0, "):
        make_model(dt_over_te=1.01 * limit)
    make_model(dt_over_te=1.01 * limit, allow_unsafe_dt=True)


def test_clipped_restitution_floor():
    with pytest.raises(ParameterError, match="clipped"):
        make_model(e=cl.E_MIN_CLIPPED / 2)
    make_model(e=cl.E_MIN_CLIPPED / 2, options={"normal_force": "unclipped"})


def test_overdamped_target_refused():
    with pytest.raises(ParameterError, match="overdamped"):
        make_model(e=0.2)
    make_model(e=0.2, options={"target_damping": "same_e"})


def test_parse_sets():
    vals, opts = parse_sets(["e=0.5", "mu_T = 2", "normal_force=unclipped"])
    assert vals == {"e": "0.5", "mu_T": "2"} and opts == {"normal_force": "unclipped"}
    with pytest.raises(ParameterError, match="name=value"):
        parse_sets(["e0.5"])
    with pytest.raises(ParameterError, match="unknown name"):
        parse_sets(["colour=red"])
