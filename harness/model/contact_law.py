"""Closed-form and reference solutions of the paper's contact law, eqs. (2.1)-(2.4).

A binary collision with eq. (2.1) is a damped linear oscillator
    m_eff * d'' + c * d' + Kn * d = 0,    c = m_eff * gamma_n,
with damping ratio zeta = c / (2 sqrt(Kn m_eff)) and omega0 = sqrt(Kn / m_eff).

* unclipped (eq. 2.1 as written): the contact ends when the overlap returns to zero, after
  t = pi / omega_d, and e = exp(-zeta pi / sqrt(1 - zeta^2)) -- eqs. (2.3)/(2.4).
* clipped (no tension, F_n = max(0, ...)): the contact ends earlier, when Kn d + c d' = 0 while
  the spheres still overlap; the restitution is then larger than eq. (2.3) gives (Schwager &
  Poeschel 2007). Both have closed forms, below.

The tangential law, eq. (2.2) (linear spring Ks in series with a Coulomb slider), has no closed
form through stick-slip transitions; :func:`oblique_wall_impact` integrates it with the exact
normal force at 20000 and 40000 steps per contact and extrapolates (Richardson; the scheme is
first order): converged to better than 1e-5 (see tests).
"""
from __future__ import annotations

import functools
import math

import numpy as np


def zeta_from_e_unclipped(e: float) -> float:
    """damping ratio of eq. (2.3): zeta = -ln e / sqrt(pi^2 + ln^2 e)."""
    if e >= 1.0:
        return 0.0
    le = math.log(e)
    return -le / math.sqrt(math.pi**2 + le * le)


def gamma_from_zeta(zeta: float, Kn: float, m_eff: float) -> float:
    """gamma_n of eq. (2.1) [1/s]: the dashpot force is m_eff * gamma_n * d'."""
    return 2.0 * zeta * math.sqrt(Kn / m_eff)


def _theta_end_clipped(zeta: float) -> float:
    """phase omega_d * t at which Kn d + c d' = 0 (the clipped contact ends)."""
    s = math.sqrt(1.0 - zeta * zeta)
    return math.atan2(2.0 * zeta * s, 2.0 * zeta * zeta - 1.0)


def restitution(zeta: float, clipped: bool) -> float:
    """normal coefficient of restitution of the linear spring-dashpot, 0 <= zeta < 1."""
    if not 0.0 <= zeta < 1.0:
        raise ValueError(f"zeta = {zeta} outside [0, 1)")
    s = math.sqrt(1.0 - zeta * zeta)
    if not clipped:
        return math.exp(-zeta * math.pi / s)
    th = _theta_end_clipped(zeta)
    # d'(t)/v0 = exp(-zeta w0 t) [cos(wd t) - zeta/s sin(wd t)],  w0 t = th / s
    return -math.exp(-zeta * th / s) * (math.cos(th) - zeta / s * math.sin(th))


def contact_time(zeta: float, Kn: float, m_eff: float, clipped: bool) -> float:
    """duration of a binary collision [s]; unclipped this is eq. (2.4)."""
    wd = math.sqrt(Kn / m_eff) * math.sqrt(1.0 - zeta * zeta)
    return (_theta_end_clipped(zeta) if clipped else math.pi) / wd


def zeta_for_e(e: float, clipped: bool) -> float:
    """damping ratio that restitutes exactly e under the chosen normal-force law."""
    if not clipped:
        return zeta_from_e_unclipped(e)
    if e >= 1.0:
        return 0.0
    if e < E_MIN_CLIPPED:
        raise ValueError(f"e = {e} is below the smallest clipped restitution {E_MIN_CLIPPED:.4f}")
    lo, hi = 0.0, ZETA_MAX
    for _ in range(200):  # restitution is monotonic in zeta on [0, 1)
        mid = 0.5 * (lo + hi)
        if restitution(mid, True) > e:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


ZETA_MAX = 1.0 - 1e-9
E_MIN_CLIPPED = restitution(ZETA_MAX, True)


def dt_critical(k: float, m: float, zeta: float = 0.0) -> float:
    """stability limit of explicit central-difference (velocity-Verlet / leap-frog) integration
    of one damped linear oscillator: dt < (2/omega0) (sqrt(1 + zeta^2) - zeta)."""
    w0 = math.sqrt(k / m)
    return 2.0 / w0 * (math.sqrt(1.0 + zeta * zeta) - zeta)


@functools.lru_cache(maxsize=None)
def oblique_wall_impact(vn: float, vt: float, *, Kn: float, Ks: float, c: float, mu: float,
                        m: float, radius: float, inertia: float, clipped: bool,
                        lever_kappa: float = 0.0, steps: int = 20000) -> dict:
    """Reference solution of a sphere hitting a fixed plane at normal speed vn (> 0, towards
    the plane) and tangential speed vt, with no initial spin.

    Richardson extrapolation of two step counts (``steps`` and twice that). Returns the rebound
    normal and tangential velocities and the spin (as radius*omega, signed
    so that a rolling sphere moving at +vt has radius*omega = +vt) and the contact duration.
    The normal motion is integrated exactly (closed form); the tangential spring-slider of
    eq. (2.2) with the incremental update every code uses, at ``steps`` steps per contact.

    ``lever_kappa``: the contact point sits at radius - kappa * overlap from the centre, for the
    torque and for the slip velocity: 0 for the undeformed radius, 1/2 for the middle of the
    overlap, 1 for the plane itself. Codes differ here (see :data:`harness.studies.verification.LEVER`);
    at 100 m/s the overlap is a fifth of the radius against the target and the choice shows.
    """
    coarse = _oblique(vn, vt, Kn, Ks, c, mu, m, radius, inertia, clipped, lever_kappa, steps)
    fine = _oblique(vn, vt, Kn, Ks, c, mu, m, radius, inertia, clipped, lever_kappa, 2 * steps)
    out = dict(fine)
    for k in ("vt_out", "radius_omega"):
        out[k] = 2.0 * fine[k] - coarse[k]
    return out


def _oblique(vn, vt, Kn, Ks, c, mu, m, radius, inertia, clipped, lever_kappa, steps):
    w0 = math.sqrt(Kn / m)
    zeta = c / (2.0 * math.sqrt(Kn * m))
    s = math.sqrt(1.0 - zeta * zeta)
    wd = w0 * s
    t_c = contact_time(zeta, Kn, m, clipped)
    dt = t_c / steps
    t = (np.arange(steps) + 0.5) * dt  # midpoint force of each step
    decay = np.exp(-zeta * w0 * t)
    d = vn / wd * decay * np.sin(wd * t)                      # overlap
    dd = vn * decay * (np.cos(wd * t) - zeta / s * np.sin(wd * t))  # overlap rate
    fn = Kn * d + c * dd
    if clipped:
        fn = np.maximum(fn, 0.0)
    fmax = mu * np.abs(fn)
    arm = radius - lever_kappa * d
    v, w, xi = vt, 0.0, 0.0  # tangential velocity, spin, spring elongation
    for i in range(steps):
        u = v - arm[i] * w               # slip velocity of the contact point
        xi += u * dt
        ft = -Ks * xi
        if abs(ft) > fmax[i]:
            ft = math.copysign(fmax[i], ft)
            xi = -ft / Ks
        v += ft / m * dt
        w -= ft * arm[i] / inertia * dt  # friction at the contact point spins the sphere up
    vn_out = restitution(zeta, clipped) * vn
    return {"vn_out": vn_out, "vt_out": v, "radius_omega": radius * w, "contact_time": t_c,
            "max_overlap": float(d.max())}
