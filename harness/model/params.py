"""The parameter model: the paper's table as the single source of truth.

Everything a deck or script needs is computed here from the handful of numbers in Goel,
Wadley & Deshpande, section 2.4 (2.1-2.3: geometry, slug); nothing derived is typed elsewhere.

Where the paper is ambiguous, the reading is a named *option* (see ``OPTIONS``);
every output records the options that produced it. The table itself (defaults, units, ranges,
sources, options) is harness/model/specs.py; the bonded slugs refused as measured unstable,
harness/model/measured_limits.py; both are re-exported here, the one import for the rest.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Mapping

from . import contact_law as cl
from .measured_limits import (ALTERNATIVE, YADE_PLASTIC_DT_OVER_TE_STABLE,  # noqa: F401
                              YADE_PLASTIC_VBAR0_STABLE, measured_unstable)
from .specs import (ALL_GRAINS, BOND_OPTIONS, BOND_SPECS, BONDED_DT_OVER_TE,  # noqa: F401
                    BONDED_GRAINS, DT_SAFETY, GRAIN_SHAPES, LAMMPS_BOND_ALLOWED,
                    LAMMPS_BOND_DEFAULT, OPTIONS, PAPER_DT_OVER_TE, READING_DEFAULTS, SPECS,
                    WHY_NOT_LAMMPS_BOND,
                    ParameterError, Spec)


def base_shape(grain: str) -> str:
    """the sub-particle layout of a grain: a bonded grain has its rigid twin's"""
    return grain[:-len("-bonded")] if grain in BONDED_GRAINS else grain


def _grain_n(shape: str) -> int:
    if shape in BONDED_GRAINS:
        return _grain_n(base_shape(shape))
    if shape == "sphere":
        return 1
    if shape.startswith("rod") and shape[3:].isdigit():
        return int(shape[3:])
    if shape == "cube8":
        return 8
    raise ParameterError(f"grain shape {shape!r} is unknown; allowed: {', '.join(ALL_GRAINS)}")


@dataclass(frozen=True)
class Model:
    """The paper's parameters, a grain shape and the interpretation options.

    Build with :func:`make_model`, which validates. All derived quantities are properties.
    """

    values: Mapping[str, Any]
    options: Mapping[str, str]
    grain: str = "sphere"
    allow_unsafe_dt: bool = False
    # run a case measured unstable (measured_unstable) on purpose: the stability study only
    allow_unstable: bool = False

    def __getattr__(self, name: str) -> Any:  # values as attributes: m.Kn, m.e ...
        values = object.__getattribute__(self, "values")
        if name in values:
            return values[name]
        raise AttributeError(name)

    # ---------------- geometry ---------------------------------------------------------
    @property
    def n_sub(self) -> int:
        """sub-particles per grain (Phi = n for rods, n = 8 for cubes)."""
        return _grain_n(self.grain)

    @property
    def d_p(self) -> float:
        """sub-particle diameter: equal grain volume, d_p = D / n^(1/3) (section 2.1)."""
        return self.D / self.n_sub ** (1.0 / 3.0)

    @property
    def shape(self) -> str:
        """sub-particle layout (and packing) of the grain: rod3-bonded -> rod3"""
        return base_shape(self.grain)

    @property
    def bonded(self) -> bool:
        return self.grain in BONDED_GRAINS

    @property
    def m_p(self) -> float:
        return math.pi / 6.0 * self.d_p**3 * self.rho_p

    @property
    def m_grain(self) -> float:
        return self.n_sub * self.m_p

    @property
    def grain_volume(self) -> float:
        """every grain has the volume of the reference sphere of diameter D (section 2.1)."""
        return math.pi / 6.0 * self.D**3

    # ---------------- contact law ------------------------------------------------------
    @property
    def Ks(self) -> float:
        return self.Ks_over_Kn * self.Kn

    def m_eff(self, kind: str) -> float:
        """reduced mass of eq. (2.1): m_p/2 between sub-particles, m_p against the target."""
        return {"grain": self.m_p / 2.0, "target": self.m_p}[kind]

    @property
    def clipped(self) -> bool:
        return self.options["normal_force"] == "clipped"

    @property
    def gamma_n_paper(self) -> float:
        """gamma_n of eq. (2.3) for the grain-grain contact (m_eff = m_p/2)."""
        return cl.gamma_from_zeta(cl.zeta_from_e_unclipped(self.e), self.Kn, self.m_eff("grain"))

    @property
    def t_e(self) -> float:
        """collision time of eq. (2.4), -2 ln(e)/gamma_n with the paper's gamma_n: the time unit
        of every time step in this repository, independent of the interpretation options."""
        return -2.0 * math.log(self.e) / self.gamma_n_paper if self.e < 1 else math.pi / math.sqrt(
            self.Kn / self.m_eff("grain"))

    def zeta(self, kind: str) -> float:
        """damping ratio c / (2 sqrt(Kn m_eff)) of the contact kind, options applied."""
        z_grain = (cl.zeta_for_e(self.e, self.clipped) if self.options["damping"] == "match_e"
                   else cl.zeta_from_e_unclipped(self.e))
        if kind == "grain":
            return z_grain
        if self.options["target_damping"] == "same_e":
            return z_grain
        # same gamma_n, twice the reduced mass: c doubles, sqrt(Kn m_eff) grows by sqrt(2)
        return z_grain * math.sqrt(2.0)

    def gamma_n(self, kind: str) -> float:
        """gamma_n of eq. (2.1) for this contact kind [1/s]."""
        return cl.gamma_from_zeta(self.zeta(kind), self.Kn, self.m_eff(kind))

    def damping_coefficient(self, kind: str) -> float:
        """absolute dashpot coefficient c = m_eff * gamma_n [N s/m]."""
        return self.m_eff(kind) * self.gamma_n(kind)

    def restitution(self, kind: str) -> float:
        """e of a binary (sub-particle/sub-particle or sub-particle/target) collision."""
        return cl.restitution(self.zeta(kind), self.clipped)

    def contact_time(self, kind: str) -> float:
        return cl.contact_time(self.zeta(kind), self.Kn, self.m_eff(kind), self.clipped)

    def mu(self, kind: str) -> float:
        return {"grain": self.mu_p, "target": self.mu_T}[kind]

    # ---------------- connectors (bonded grains) ----------------------------------------
    @property
    def beam(self):
        """the connector of eq. (4.1): E_b from Kb_bar = E_b A_b / (d_p K_n), L = d_p"""
        from .bonds import Beam
        if not self.bonded:
            raise AttributeError(f"grain {self.grain} has no connectors")
        d_b = self.d_p / self.dp_over_db
        E = self.Kb_bar * self.Kn * self.d_p / (math.pi * d_b ** 2 / 4.0)
        return Beam(L=self.d_p, d=d_b, E=E, nu=self.nu_b, eps_y=self.eps_y, eps_f=self.eps_f,
                    shear=self.options["bond_shear"])

    @property
    def v_yield(self) -> float:
        """sqrt(Y_b / rho_p), the velocity unit of section 4 (vbar0 = v0 / v_yield)"""
        return math.sqrt(self.beam.Y / self.rho_p)

    @property
    def v_unit(self) -> float:
        """the velocity unit of vbar0 under the option vbar0_unit: v_yield (section 4.1) or
        sqrt(K_n / (d_p rho_p)) (the Appendix)"""
        if self.options.get("vbar0_unit", READING_DEFAULTS["vbar0_unit"]) == "contact":
            return math.sqrt(self.Kn / (self.d_p * self.rho_p))
        return self.v_yield

    @property
    def vbar0(self) -> float:
        """v0 in the unit of the option vbar0_unit"""
        return self.v0 / self.v_unit

    @property
    def bond_omega_max(self) -> float:
        """highest natural frequency of a free bonded grain (all its connectors)"""
        from . import bonds, grains
        off = grains.body_offsets(self.shape, self.d_p)
        k_c = self.Kn if self.options["bond_contact"] == "sum" else 0.0
        return bonds.omega_max(off, bonds.topology(self.shape), self.beam, self.m_p, self.d_p,
                               k_compression=k_c)

    # ---------------- time step ---------------------------------------------------------
    @property
    def dt(self) -> float:
        return self.dt_over_te * self.t_e

    def stability_modes(self):
        """(name, stiffness, mass, zeta) of every oscillator the step must resolve.

        Contacts of the lightest body (a sub-particle) are the stiffest modes of rigid-grain
        scenes; the tangential modes use the sphere's reduced tangential mass (2/7 for a solid
        sphere). Bonded grains add their bond modes here.
        """
        modes = []
        for kind in ("grain", "target"):
            m = self.m_eff(kind)
            modes.append((f"normal {kind}", self.Kn, m, self.zeta(kind)))
            modes.append((f"tangential {kind}", self.Ks, m * 2.0 / 7.0, 0.0))
        if self.bonded:  # the stiffest eigenmode of a free bonded grain, undamped
            modes.append(("connectors (grain eigenmode)", self.bond_omega_max ** 2 * self.m_p,
                          self.m_p, 0.0))
        return modes

    @property
    def critical_mode(self) -> str:
        """the mode that sets dt_critical"""
        return min(self.stability_modes(), key=lambda x: cl.dt_critical(x[1], x[2], x[3]))[0]

    @property
    def dt_critical(self) -> float:
        """the largest stable explicit step over all modes (central difference with dashpot)."""
        return min(cl.dt_critical(k, m, z) for _, k, m, z in self.stability_modes())

    # ---------------- slug --------------------------------------------------------------
    @property
    def slug_volume(self) -> float:
        return math.pi / 4.0 * self.slug_D**2 * self.slug_L

    @property
    def n_grains(self) -> int:
        """grain count of the slug from its volume fraction (14,000 at the paper's values)."""
        return int(round(self.volume_fraction * self.slug_volume / self.grain_volume))

    @property
    def m_slug(self) -> float:
        return self.n_grains * self.m_grain

    @property
    def I0(self) -> float:
        return self.m_slug * self.v0

    # ---------------- record -------------------------------------------------------------
    def derived(self) -> Dict[str, float]:
        """every derived number, for outputs and reports."""
        out = {
            "grain": self.grain, "n_sub": self.n_sub, "d_p": self.d_p, "m_p": self.m_p,
            "m_grain": self.m_grain, "Ks": self.Ks, "gamma_n_paper": self.gamma_n_paper,
            "t_e": self.t_e, "dt": self.dt, "dt_critical": self.dt_critical,
            "n_grains": self.n_grains, "m_slug": self.m_slug, "I0": self.I0,
        }
        for kind in ("grain", "target"):
            out[f"m_eff_{kind}"] = self.m_eff(kind)
            out[f"zeta_{kind}"] = self.zeta(kind)
            out[f"gamma_n_{kind}"] = self.gamma_n(kind)
            out[f"c_n_{kind}"] = self.damping_coefficient(kind)
            out[f"restitution_{kind}"] = self.restitution(kind)
            out[f"contact_time_{kind}"] = self.contact_time(kind)
        if self.bonded:
            out["critical_mode"] = self.critical_mode
            out.update({f"bond_{k}": v for k, v in self.beam.record().items()})
            out["v_yield"], out["vbar0"] = self.v_yield, self.vbar0
        return out

    def record(self, code: str | None = None) -> Dict[str, Any]:
        """values, options and derived numbers; lammps_bond only where it says something: for
        code lammps, or where it is not the default of the failure model (LAMMPS_BOND_DEFAULT)"""
        opts = dict(self.options)
        for k in ("vbar0_unit", "bond_yield"):   # bond_contact came first: always recorded
            if opts.get(k) == READING_DEFAULTS[k]:   # the default: keys as before the option
                del opts[k]
        if (code != "lammps" and "lammps_bond" in opts
                and opts["lammps_bond"] == LAMMPS_BOND_DEFAULT[opts["bond_failure"]]):
            del opts["lammps_bond"]
        return {"values": dict(self.values), "options": opts, "derived": self.derived()}

    def with_values(self, **kw) -> "Model":
        return make_model(grain=self.grain, options=dict(self.options),
                          allow_unsafe_dt=self.allow_unsafe_dt, allow_unstable=self.allow_unstable,
                          **{**self.values, **kw})


def _coerce(name: str, raw: Any) -> Any:
    spec = {**SPECS, **BOND_SPECS}[name]
    try:
        if spec.kind is int:
            f = float(raw)
            if f != int(f):
                raise ValueError
            return int(f)
        return float(raw)
    except (TypeError, ValueError):
        raise ParameterError(f"parameter {name} = {raw!r} is not a number; allowed range "
                             f"{spec.range_text()} {spec.unit}") from None


def _bond_options(opts: dict, lammps_bond_given: bool) -> None:
    """the connectors' options that depend on each other: lammps_bond's default and allowed
    values follow bond_failure; bond_yield = fibre is the plugin's plastic connector only"""
    fail = opts["bond_failure"]
    if not lammps_bond_given:
        opts["lammps_bond"] = LAMMPS_BOND_DEFAULT[fail]
    elif opts["lammps_bond"] not in LAMMPS_BOND_ALLOWED[fail]:
        raise ParameterError(
            f"option lammps_bond = {opts['lammps_bond']!r} cannot run bond_failure = {fail}"
            f" ({WHY_NOT_LAMMPS_BOND[fail]}); allowed with bond_failure = {fail}: "
            f"{', '.join(LAMMPS_BOND_ALLOWED[fail])}")
    if opts["bond_yield"] == "fibre" and (fail != "plastic" or opts["lammps_bond"] != "plugin"):
        raise ParameterError(
            f"option bond_yield = fibre needs bond_failure = plastic in the LAMMPS plugin "
            f"(lammps_bond = plugin): it is a yield reading; here bond_failure = {fail}, "
            f"lammps_bond = {opts['lammps_bond']}")
    if opts["bond_yield"] == "fibre" and opts["bond_contact"] != "sum":
        # its fibres yield in compression too: with the contact replaced the spheres close in
        # with no contact force, and when the connector fails the contact comes back at that
        # overlap with energy the grains never had (docs/bond-mapping.md section 11)
        raise ParameterError(
            "option bond_yield = fibre needs bond_contact = sum: the fibres yield in compression, "
            "and with the contact replaced the spheres interpenetrate unopposed; when the "
            "connector fails the contact returns at that overlap (a pair at 40 m/s, eps_f = "
            "10%: kinetic energy x4.1 after the failure; with the contact beside it, 0.26)")


def make_model(grain: str = "sphere", options: Mapping[str, str] | None = None,
               allow_unsafe_dt: bool = False, allow_unstable: bool = False,
               **values: Any) -> Model:
    """Validated model. Unknown names, out-of-range values, unknown options and a time step
    above ``DT_SAFETY`` times the critical step raise :class:`ParameterError`.

    Bonded grains also take the connector's values and options (BOND_SPECS, BOND_OPTIONS)
    and ``vbar0`` (section 4's v0 / sqrt(Y_b / rho_p)) in place of ``v0``; their default step
    is BONDED_DT_OVER_TE."""
    _grain_n(grain)
    bonded = grain in BONDED_GRAINS
    specs = {**SPECS, **BOND_SPECS} if bonded else SPECS
    options_known = {**OPTIONS, **BOND_OPTIONS} if bonded else OPTIONS
    values = dict(values)
    vbar0 = values.pop("vbar0", None)
    vals = {k: s.default for k, s in specs.items()}
    if bonded:
        vals["dt_over_te"] = BONDED_DT_OVER_TE
    for k, v in values.items():
        if k not in specs:
            if k in BOND_SPECS:
                raise ParameterError(f"parameter {k} belongs to the connectors of bonded grains "
                                     f"({', '.join(BONDED_GRAINS)}); grain {grain} has none")
            raise ParameterError(f"unknown parameter {k!r}; known: {', '.join(specs)}")
        vals[k] = _coerce(k, v)
    for k, v in vals.items():
        if not specs[k].admits(v):
            s = specs[k]
            raise ParameterError(f"parameter {k} = {v!r} is outside its allowed range "
                                 f"{s.range_text()} {s.unit} ({s.source})")
    opts = {k: next(iter(v)) for k, v in options_known.items()}
    for k, v in (options or {}).items():
        if k not in options_known:
            if k in BOND_OPTIONS:
                raise ParameterError(f"option {k} belongs to the connectors of bonded grains "
                                     f"({', '.join(BONDED_GRAINS)}); grain {grain} has none")
            raise ParameterError(f"unknown option {k!r}; known: {', '.join(options_known)}")
        if v not in options_known[k]:
            raise ParameterError(f"option {k} = {v!r} is not allowed; allowed: "
                                 f"{', '.join(options_known[k])}")
        opts[k] = v
    if bonded:
        _bond_options(opts, "lammps_bond" in (options or {}))
    m = Model(values=vals, options=opts, grain=grain, allow_unsafe_dt=allow_unsafe_dt,
              allow_unstable=allow_unstable)
    if vbar0 is not None:
        if not bonded:
            raise ParameterError(f"parameter vbar0 (v0 / sqrt(Y_b / rho_p)) needs connectors; "
                                 f"grain {grain} has none: give v0")
        if "v0" in values:
            raise ParameterError("parameters v0 and vbar0 both given: give one")
        vb = _coerce("v0", vbar0)
        if not vb > 0:
            raise ParameterError(f"parameter vbar0 = {vb!r} is outside its allowed range (0, inf)")
        return make_model(grain, opts, allow_unsafe_dt, allow_unstable,
                          **{**vals, "v0": vb * m.v_unit})
    if opts["damping"] == "match_e" and m.clipped and vals["e"] < cl.E_MIN_CLIPPED:
        raise ParameterError(f"parameter e = {vals['e']} cannot be reached by a clipped linear "
                             f"dashpot; allowed range with normal_force=clipped and damping=match_e:"
                             f" [{cl.E_MIN_CLIPPED:.4f}, 1]")
    if m.zeta("target") >= cl.ZETA_MAX:
        raise ParameterError(f"parameter e = {vals['e']} with target_damping = same_gamma makes the "
                             "grain-target contact overdamped (zeta >= 1); allowed: a larger e, "
                             "or target_damping = same_e")
    if not allow_unsafe_dt and m.dt > DT_SAFETY * m.dt_critical:
        lim = DT_SAFETY * m.dt_critical / m.t_e
        raise ParameterError(
            f"parameter dt_over_te = {vals['dt_over_te']} gives dt = {m.dt:.4g} s, above "
            f"{DT_SAFETY} x the critical step {m.dt_critical:.4g} s (set by the "
            f"{m.critical_mode} mode); allowed range (0, {lim:.4g}]"
            " (pass the explicit unsafe-step override to run it anyway)")
    return m


def parse_sets(items) -> tuple[Dict[str, str], Dict[str, str]]:
    """``--set name=value`` items -> (values, options). Options use the same syntax."""
    values, options = {}, {}
    for item in items or ():
        if "=" not in item:
            raise ParameterError(f"--set {item!r}: expected name=value")
        k, v = (s.strip() for s in item.split("=", 1))
        if k in OPTIONS or k in BOND_OPTIONS:
            options[k] = v
        elif k in SPECS or k in BOND_SPECS or k == "vbar0":
            values[k] = v
        else:
            raise ParameterError(f"--set {k}: unknown name; parameters: {', '.join(SPECS)}; "
                                 f"bonded grains also: {', '.join(BOND_SPECS)}, vbar0; "
                                 f"options: {', '.join(OPTIONS)}, {', '.join(BOND_OPTIONS)}")
    return values, options
