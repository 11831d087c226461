"""Bonded slugs measured unstable in a code: refused before launch with the reason and what
runs instead (params.make_model's callers: run.impact.validate_case, the CLI, the fracture
sweep), unless run on purpose (allow_unstable: the stability study)."""
from __future__ import annotations

from .specs import BONDED_DT_OVER_TE

# Bonded slugs YADE was measured unstable on (the run watch: kinetic energy above its start, or
# NaN), refused before launch (measured_unstable; run.impact.validate_case, the CLI, the
# fracture sweep) unless run on purpose (allow_unstable: the stability study). Measured:
# * elastic connectors: unstable at every step tried, 0.25-2 dt_crit, Kb_bar 10-1000, v0 = 100
#   m/s (results/stability/runs.csv), at t_e/40 at vbar0 = 0.226 (results/fig9/smoke/fig9.csv) and
#   v0 = 101.89 m/s (results/figA1/figA1.csv): CohFrictPhys' moments gain energy at finite
#   rotations (docs/bond-mapping.md section 3; tests/test_bonded.py, the free rod). Cases that
#   ended ok (smoke fig9 rods at vbar0 0.113, 0.170; fig11 cubes) did not reach those rotations.
# * plastic connectors: stable at t_e/40 up to vbar0 = 0.226 (every plastic case of
#   results/fig9, fig11: rods 20.0 m/s, cubes 23.5 m/s); unstable at t_e/20 at vbar0 = 0.17
#   (docs/bond-mapping.md section 6), and at t_e/40 at v0 = 100 m/s (issue 14: the plain
#   default run, 583 of 874 connectors broken, kinetic energy above its start; 177 m/s was
#   reported unstable too, not in results/).
# One grain on its own was measured stable in every mode (tests/test_bonded.py, 5-100 m/s), so
# the rule is for slugs. Brittle connectors: stable (fig9, results/error_vs_runtime to t_e/20).
YADE_PLASTIC_VBAR0_STABLE = 0.226
YADE_PLASTIC_DT_OVER_TE_STABLE = BONDED_DT_OVER_TE
# Stable by the run watch is not unbiased: in a slug YADE's plastic connectors keep failing
# after the impact, while the grains fly off, from the moment law's gain at small rotations
# (study rods at vbar0 = 0.226, eps_f = 3%: 91 of 106 failures after t v0/L = 1 at t_e/40, 9 of
# 24 at t_e/80, none of 12 at t_e/160; the plugin none at t_e/40 and t_e/80;
# results/experiments/step_gap). Not refused (its I_T/I0 is a result: the impulse is delivered
# before), but every such run says its psi is biased up (psi_biased).
YADE_PLASTIC_DT_OVER_TE_UNBIASED = 0.00625
# LIGGGHTS' bond_gran with elastic connectors in a slug: before liggghts_fork/
# setup_bond_history.patch, smoke rods at t_e/40 gained kinetic energy (x5.6 at vbar0 = 0.113; a
# sphere outran the box at 0.17), traced by the energy budget to the run setups re-advancing
# bond_gran's springs; spinning cubes gained energy until slip_midpoint.patch (docs/bond-mapping.md
# section 5). With both, every elastic cell of Figs. 9 and 11 (smoke rods and cubes, vbar0 =
# 0.113-0.226, t_e/40) ends ok with its budget closed to 2e-4, and the stability map's rods at
# v0 = 100 m/s (Kb_bar 10-1000) are ok up to 0.75 dt_crit, budgets closed to 4e-3 (results/
# stability), unstable from dt_crit on as in LAMMPS (the harness' bound, 0.5 dt_crit, refuses
# those). Refused only above the fastest impact measured. Brittle connectors: stable
LIGGGHTS_ELASTIC_V0_STABLE = 100.0
# The LAMMPS plugin's plastic connectors with the contact replaced (bond_contact = replace): a
# connector that survives a large plastic deformation no longer holds its spheres apart, they
# interpenetrate unopposed, and when it fails the contact returns at that overlap with energy
# the grains never had. Smoke rods at the Appendix's 177 m/s (results/readings): the budget
# closes at eps_f <= 30% (3e-4, -4.5e-3), opens at 100% and 200% (-10%, -27%; -9.75% at t_e/80:
# not the step); the same case with the contact beside the connector closes to 3.2e-4. At
# section 4.1's speeds (to 23.5 m/s) every eps_f closes (results/fig9, fig11, readings).
PLUGIN_REPLACE_VBAR0_STABLE = 0.226
PLUGIN_REPLACE_EPS_F_STABLE = 0.3
ALTERNATIVE = ("run it with --code lammps (LAMMPS conserves the connectors' energy: "
                "bpm/rotational, or the beam/plastic plugin, lammps_bond=plugin)")


def measured_unstable(code: str, m: "Model", slug: bool = True) -> str | None:
    """why this case was measured unstable and is refused (None: it is not): YADE's bonded
    slugs with elastic connectors, or plastic ones above vbar0 = YADE_PLASTIC_VBAR0_STABLE or
    above dt = t_e/40 (see above); a model made with allow_unstable is never refused"""
    if code not in ("yade", "liggghts", "lammps") or not m.bonded or not slug \
            or m.allow_unstable:
        return None
    fail = m.options["bond_failure"]
    if code == "lammps":
        return _plugin_replace(m) if fail == "plastic" else None
    if code == "liggghts":
        return _liggghts_elastic(m) if fail == "elastic" else None
    if fail == "elastic":
        return ("bond_failure = elastic is refused for code yade in a slug: YADE's elastic "
                "connectors were measured unstable at every step (moments gaining energy at "
                "finite rotations; results/stability, docs/bond-mapping.md sections 3, 9); "
                + ALTERNATIVE)
    if fail == "plastic":
        vb = m.v0 / m.v_yield        # the limit was measured in section 4.1's unit
        if vb > YADE_PLASTIC_VBAR0_STABLE * (1 + 1e-4):
            return (f"bond_failure = plastic at vbar0 = {vb:.4g} in section 4.1's unit (v0 = "
                    f"{m.v0:g} m/s) is refused "
                    f"for code yade in a slug: YADE's plastic connectors were measured stable "
                    f"up to vbar0 = {YADE_PLASTIC_VBAR0_STABLE} (v0 = "
                    f"{YADE_PLASTIC_VBAR0_STABLE * m.v_yield:.3g} m/s for {m.grain}) and "
                    f"unstable at 100 m/s (results/fig9, fig11; docs/bond-mapping.md section "
                    f"9); allowed for "
                    f"yade: vbar0 <= {YADE_PLASTIC_VBAR0_STABLE}, or " + ALTERNATIVE)
        if m.dt_over_te > YADE_PLASTIC_DT_OVER_TE_STABLE * (1 + 1e-9):
            return (f"bond_failure = plastic at dt_over_te = {m.dt_over_te:g} is refused for "
                    f"code yade in a slug: YADE's plastic connectors were measured unstable at "
                    f"t_e/20 and stable at t_e/40 (docs/bond-mapping.md section 6); allowed for "
                    f"yade: dt_over_te <= {YADE_PLASTIC_DT_OVER_TE_STABLE}, or " + ALTERNATIVE)
    return None


def plastic_psi_biased_at(code: str, dt_over_te: float) -> bool:
    """a plastic slug of this code at this step has its psi biased (see above): YADE above
    t_e/160"""
    return code == "yade" and dt_over_te > YADE_PLASTIC_DT_OVER_TE_UNBIASED * (1 + 1e-9)


def psi_biased(code: str, m: "Model", slug: bool = True) -> str | None:
    """why this run's psi is biased (None: it is not known to be): YADE's plastic connectors in
    a slug above dt = t_e/160 (see above)"""
    if not m.bonded or not slug or m.options["bond_failure"] != "plastic" \
            or not plastic_psi_biased_at(code, m.dt_over_te):
        return None
    return (f"psi biased up: at dt_over_te = {m.dt_over_te:g} YADE's moment law gains energy at "
            f"small rotations and its connectors keep failing after the impact (study rods: 91 "
            f"of 106 failures at t_e/40, 9 of 24 at t_e/80, none at t_e/160; "
            f"results/experiments/step_gap); I_T/I0 is not affected; an unbiased psi: "
            f"dt_over_te <= {YADE_PLASTIC_DT_OVER_TE_UNBIASED:g}, or " + ALTERNATIVE)


def _plugin_replace(m: "Model") -> str | None:
    """the plugin's plastic connectors with the contact replaced, fast and lasting (above)"""
    vb = m.v0 / m.v_yield
    if (m.options["bond_contact"] != "replace" or vb <= PLUGIN_REPLACE_VBAR0_STABLE * (1 + 1e-4)
            or m.eps_f <= PLUGIN_REPLACE_EPS_F_STABLE * (1 + 1e-9)):
        return None
    return (f"bond_failure = plastic with bond_contact = replace at vbar0 = {vb:.4g} in section "
            f"4.1's unit (v0 = {m.v0:g} m/s) and eps_f = {m.eps_f:g} is refused for code lammps "
            f"in a slug: connectors that survive large plastic deformations let their spheres "
            f"interpenetrate with the contact replaced, and the returning contact creates energy "
            f"(smoke rods at 177 m/s: the budget -10% at eps_f = 1, -27% at 2; "
            f"docs/bond-mapping.md section 11); allowed: bond_contact = sum (the same case closes "
            f"to 3e-4), or eps_f <= {PLUGIN_REPLACE_EPS_F_STABLE:g}, or vbar0 <= "
            f"{PLUGIN_REPLACE_VBAR0_STABLE}")


def _liggghts_elastic(m: "Model") -> str | None:
    """bond_gran's elastic connectors faster than measured stable (above)"""
    if m.v0 <= LIGGGHTS_ELASTIC_V0_STABLE * (1 + 1e-9):
        return None
    return (f"bond_failure = elastic at v0 = {m.v0:g} m/s is refused for code liggghts in a "
            f"slug: bond_gran's elastic connectors were measured stable (energy budget closed) "
            f"up to v0 = {LIGGGHTS_ELASTIC_V0_STABLE:g} m/s only (results/stability, fig9, "
            f"fig11; docs/bond-mapping.md section 5); allowed for liggghts: brittle, v0 <= "
            f"{LIGGGHTS_ELASTIC_V0_STABLE:g} m/s, or " + ALTERNATIVE)
