"""Closed forms of harness.model.contact_law against independent numerical integration and limits."""
import math

import numpy as np
import pytest

from harness.model import contact_law as cl


def _integrate(zeta, clipped, n=200000):
    """RK4 of x'' = -x - 2 zeta x' (omega0 = 1) from x = 0, x' = 1 until the contact ends."""
    def acc(x, v):
        f = x + 2 * zeta * v            # Kn d + c d' (per unit mass), d = x
        if clipped:
            f = max(f, 0.0)
        return -f
    dt = 2 * math.pi / n
    x, v, t = 0.0, 1.0, 0.0
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + dt / 2 * k1v, acc(x + dt / 2 * k1x, v + dt / 2 * k1v)
        k3x, k3v = v + dt / 2 * k2v, acc(x + dt / 2 * k2x, v + dt / 2 * k2v)
        k4x, k4v = v + dt * k3v, acc(x + dt * k3x, v + dt * k3v)
        xn = x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        t += dt
        if xn <= 0 or (clipped and xn + 2 * zeta * vn <= 0 and vn < 0):
            return -vn, t
        x, v = xn, vn


@pytest.mark.parametrize("zeta", [0.05, 0.12, 0.3, 0.6])
@pytest.mark.parametrize("clipped", [False, True])
def test_restitution_and_contact_time_vs_rk4(zeta, clipped):
    e_num, t_num = _integrate(zeta, clipped)
    assert cl.restitution(zeta, clipped) == pytest.approx(e_num, rel=1e-4)
    assert cl.contact_time(zeta, 1.0, 1.0, clipped) == pytest.approx(t_num, rel=1e-4)


def test_clipped_restitutes_more_and_inverse():
    for e in (0.3, 0.5, 0.7, 0.9):
        z = cl.zeta_from_e_unclipped(e)
        assert cl.restitution(z, False) == pytest.approx(e, rel=1e-13)
        assert cl.restitution(z, True) > e
        assert cl.restitution(cl.zeta_for_e(e, True), True) == pytest.approx(e, rel=1e-10)
    zs = np.linspace(0, cl.ZETA_MAX, 200)
    es = [cl.restitution(z, True) for z in zs]
    assert np.all(np.diff(es) < 0)  # monotonic: the bisection in zeta_for_e is valid
    assert cl.E_MIN_CLIPPED == pytest.approx(min(es), abs=1e-6)


def test_critical_step_of_leapfrog():
    """amplitude stays bounded just below the bound and grows just above it."""
    for zeta in (0.0, 0.2):
        dtc = cl.dt_critical(1.0, 1.0, zeta)
        for f, bounded in ((0.99, True), (1.01, False)):
            x, v, dt = 1.0, 0.0, f * dtc
            for _ in range(20000):  # leap-frog with the dashpot on the half-step velocity
                v += dt * (-x - 2 * zeta * v)
                x += dt * v
            assert (abs(x) < 10) == bounded


REF = dict(Kn=6.9e5, Ks=6.9e5 * 2 / 7, m=3.0536e-7, radius=3e-4,
           inertia=0.4 * 3.0536e-7 * 9e-8)


def test_frictionless_keeps_tangential_velocity():
    r = cl.oblique_wall_impact(1.0, 0.7, c=0.1, mu=0.0, clipped=True, **REF)
    assert r["vt_out"] == 0.7 and r["radius_omega"] == 0.0


def test_gross_sliding_limit():
    """a stiff tangential spring and low friction: sliding throughout, so
    dv_t = -mu (1+e) v_n and radius*omega = 5/2 mu (1+e) v_n."""
    kw = dict(REF, Ks=REF["Kn"] * 1000)
    vn, vt, mu = 0.34, 0.94, 0.2
    r = cl.oblique_wall_impact(vn, vt, c=0.1, mu=mu, clipped=True, steps=200000, **kw)
    e = r["vn_out"] / vn
    assert r["vt_out"] == pytest.approx(vt - mu * (1 + e) * vn, rel=1e-3)
    assert r["radius_omega"] == pytest.approx(2.5 * mu * (1 + e) * vn, rel=1e-3)


def test_sticking_limit():
    """no damping, no sliding, Ks = 2/7 Kn: the tangential oscillation has the normal period,
    the contact point reverses its slip and v_t' = 3/7 v_t, radius*omega = 10/7 v_t."""
    r = cl.oblique_wall_impact(1.0, 0.1, c=0.0, mu=1e6, clipped=False, steps=100000, **REF)
    assert r["vt_out"] == pytest.approx(3 / 7 * 0.1, rel=1e-4)
    assert r["radius_omega"] == pytest.approx(10 / 7 * 0.1, rel=1e-4)


def test_reference_converged():
    kw = dict(c=0.16, mu=0.5, clipped=True, **REF)
    a = cl.oblique_wall_impact(0.64, 0.77, **kw)             # the default, 20000 + 40000 steps
    b = cl.oblique_wall_impact(0.64, 0.77, steps=160000, **kw)
    assert a["vt_out"] == pytest.approx(b["vt_out"], rel=1e-5)
    assert a["radius_omega"] == pytest.approx(b["radius_omega"], rel=1e-5)
