"""Declared tolerances (issue 17, item 5): one table of the bounds the tests hold measured
quantities to, per quantity and scale, each with where it was measured.

Every check is ``|got - ref| <= value`` (:func:`within`, :func:`check`). The rules:

* a run compared with its own measured value (the same case, packing and time step run again:
  bit-identical on one core) is held to ``sigma``, the sample standard deviation of that
  quantity over packings (seeds) 1-3 at that scale: a law that moves the result by twice the
  seed spread fails, another realisation of the chaos passes about two times in three;
* two realisations compared with each other (1 and 2 ranks: another summation order) differ
  by chaos with ``sigma_d = sqrt(2) sigma``: they are held to ``sigma_d``;
* YADE against LIGGGHTS on the same packing: measured differences at smoke scale exceed one
  ``sigma_d`` (cubes: LIGGGHTS above YADE by +0.004 to +0.013 I0 on all three packings), so the
  band is ``2 sigma_d`` with ``sigma_d`` pooled over spheres, Phi = 3 rods and cubes.

Smoke-scale seed spreads that results/ does not hold are in MEASURED below: I_T/I0, I_T^z/I0,
I_T^y/I0 of impact.run_case at smoke scale, t_e/10, one core, packings 1-3, measured on
2026-12-15 (``python -m harness tolerances --measure`` runs them again and prints the same
numbers); where results/error_vs_runtime/runs.csv has the same runs its numbers are these
(tests/test_tolerances.py checks it).
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

from ..run import watch

MEASURED_ON = "2026-12-15"
# "<code> <grain> <alpha> <mu_T> <seed>": (I_T/I0, I_T^z/I0, I_T^y/I0, momentum balance error)
MEASURED: Dict[str, Tuple[float, float, float, float]] = {
    "yade sphere 90 0 1": (1.0548813057911888, 1.0548809940828128, -0.000810944252067509, 1.17e-15),
    "liggghts sphere 90 0 1": (1.061163368560989, 1.0611633364178188, -0.00026118634734229593, 3.55e-05),
    "yade sphere 90 0 2": (1.0660714864460041, 1.0660711049267693, -0.000901916520556855, 9.72e-18),
    "liggghts sphere 90 0 2": (1.064376878090389, 1.0643768614026594, 0.00018847829280503316, 1.23e-05),
    "yade sphere 90 0 3": (1.06267343505399, 1.0626721848065175, -0.001630094472542013, 1.95e-15),
    "liggghts sphere 90 0 3": (1.0670472502425874, 1.0670472027399485, -0.00031839459496713817, 6.79e-06),
    "yade sphere 45 0 1": (0.7519496253592012, 0.5324171809340636, 0.5309992321313349, 9.77e-16),
    "liggghts sphere 45 0 1": (0.7520742631187052, 0.5323719557219425, 0.5312210443933273, 1.47e-05),
    "yade sphere 45 0 2": (0.7523112397985822, 0.5322117039876095, 0.5317169394197301, 8.27e-16),
    "liggghts sphere 45 0 2": (0.7519340541976806, 0.5319871121853541, 0.5314080676192712, 2.22e-05),
    "yade sphere 45 0 3": (0.7499858744412141, 0.5305212767060984, 0.5301188421698327, 2.67e-15),
    "liggghts sphere 45 0 3": (0.7504263410799115, 0.5311274598964846, 0.5301351853352991, 2.04e-05),
    "yade sphere 30 0 1": (0.5350883026141537, 0.26765917645223736, 0.46333363449614384, 1.71e-15),
    "liggghts sphere 30 0 1": (0.5319015352595443, 0.2660359726284442, 0.46059103820970937, 1.53e-05),
    "yade sphere 30 0 2": (0.5342586789126105, 0.26731095078168965, 0.46257668724832735, 1.47e-15),
    "liggghts sphere 30 0 2": (0.5300215896978752, 0.2653235377094438, 0.45883145694602073, 5.45e-06),
    "yade sphere 30 0 3": (0.5314053384914831, 0.2658089132465217, 0.46014916648403353, 1.88e-15),
    "liggghts sphere 30 0 3": (0.5325750977633557, 0.2663503380519831, 0.46118730704263977, 1.19e-05),
    "yade sphere 90 1 1": (1.058571471062661, 1.0585666912368663, -0.003181124266509041, 3.77e-15),
    "liggghts sphere 90 1 1": (1.0546433494612861, 1.0546392743732491, -0.0029318104282673777, 1.75e-05),
    "yade sphere 90 1 2": (1.0630172843808652, 1.0630137970662892, 0.0027228916944245255, 7.8e-16),
    "liggghts sphere 90 1 2": (1.0608208058202133, 1.060784958407024, -0.00872089894766159, 1.63e-05),
    "yade sphere 90 1 3": (1.0586379851780576, 1.0586348778672925, 0.0025649609666121014, 1.17e-15),
    "liggghts sphere 90 1 3": (1.0607608097953307, 1.0607584482404506, -0.002238321727783786, 2.08e-05),
    "yade sphere 45 1 1": (0.8088325461192072, 0.700679713195173, 0.4040520104867808, 1.62e-15),
    "liggghts sphere 45 1 1": (0.8003604568211533, 0.689975599691653, 0.4055989801184282, 9.21e-06),
    "yade sphere 45 1 2": (0.8176230041834996, 0.6997909929774707, 0.4228474229762511, 6.79e-16),
    "liggghts sphere 45 1 2": (0.8101097288885571, 0.698817304594021, 0.40979525087516433, 1.78e-05),
    "yade sphere 45 1 3": (0.8088887962614225, 0.7014461383094877, 0.4028329675783254, 1.75e-15),
    "liggghts sphere 45 1 3": (0.807870795630669, 0.6995253867993779, 0.4041280188951404, 1.69e-05),
    "yade rod3 45 1 1": (0.8289455602822411, 0.768938060289849, 0.3096530338125611, 1.06e-15),
    "liggghts rod3 45 1 1": (0.8307837456941882, 0.7709012478425713, 0.30969807584877257, 1.07e-05),
    "yade rod3 45 1 2": (0.8264875181445607, 0.7623127858157509, 0.31931306617579003, 1.64e-15),
    "liggghts rod3 45 1 2": (0.8245730016041111, 0.7539456512231594, 0.3338960766108215, 6.27e-06),
    "yade rod3 45 1 3": (0.8167234686721504, 0.7464352886516056, 0.33146882830134017, 1.69e-15),
    "liggghts rod3 45 1 3": (0.8199212729917238, 0.7541891444542189, 0.3216669524396035, 9.01e-06),
    "yade cube8 45 1 1": (0.835460618670369, 0.7493065532755252, 0.3695052564814584, 4.28e-16),
    "liggghts cube8 45 1 1": (0.8485255467936866, 0.7672632017700097, 0.36235725847726324, 1.7e-06),
    "yade cube8 45 1 2": (0.8405426313081914, 0.7563039846500993, 0.36676449916653675, 2.04e-15),
    "liggghts cube8 45 1 2": (0.8448455302247775, 0.7607400462298743, 0.3674759203035675, 1.49e-06),
    "yade cube8 45 1 3": (0.8341957280458165, 0.7457500419584459, 0.37381731849777405, 3.89e-15),
    "liggghts cube8 45 1 3": (0.844008180348576, 0.7585965660818786, 0.3699744023903495, 2.41e-06),
}
MEASURED_SCENES = (("sphere", 90, 0), ("sphere", 45, 0), ("sphere", 30, 0), ("sphere", 90, 1),
                   ("sphere", 45, 1), ("rod3", 45, 1), ("cube8", 45, 1))
SEEDS = (1, 2, 3)
QUANTITIES = {"IT_over_I0": 0, "IT_z_over_I0": 1, "IT_y_over_I0": 2}
TABLE_SRC = f"harness/studies/tolerances.py: MEASURED (impact.run_case, smoke, t_e/10, 1 core, " \
            f"seeds 1-3, {MEASURED_ON})"
RUNS_CSV = "results/error_vs_runtime/runs.csv"
ERRORS_CSV = "results/error_vs_runtime/errors.csv"

# order parameter S of the random-start Phi = 3 rod packings: the committed sidecars
S_ROD3 = {"results/packings/smoke/rod3_seed1.json": -0.19798783460788255,
          "results/packings/study/rod3_seed1.json": -0.19494734570011257,
          "results/packings/study/rod3_seed2.json": -0.1977817642885711,
          "results/packings/study/rod3_seed3.json": -0.21384149640857153,
          "results/packings/paper/rod3_seed1.json": -0.22003174054450986}


def _std(v) -> float:
    m = sum(v) / len(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def value_of(code: str, grain: str, alpha, mu_T, seed: int, q: str = "IT_over_I0") -> float:
    """a measured number: q in QUANTITIES, or 'IT_z_minus_y_over_I0'."""
    r = MEASURED[f"{code} {grain} {alpha:g} {mu_T:g} {seed}"]
    if q == "IT_z_minus_y_over_I0":
        return r[1] - r[2]
    return r[QUANTITIES[q]]


def seed_spread(code: str, grain: str, alpha, mu_T, q: str = "IT_over_I0") -> float:
    return _std([value_of(code, grain, alpha, mu_T, s, q) for s in SEEDS])


@dataclass(frozen=True)
class Tolerance:
    name: str
    value: float                      # |got - ref| <= value passes
    quantity: str
    scale: str
    source: str                       # the file (and column) it was measured from, and how
    ref: Optional[float] = None       # the reference; None: the test gives it (0 for a
    ref_source: str = ""              # difference)
    measured: Optional[float] = None  # the checked quantity as measured (what a shift moves)
    spread: Optional[float] = None    # its measured spread


TABLE: Dict[str, Tolerance] = {}


def _add(t: Tolerance) -> None:
    assert t.name not in TABLE, t.name
    TABLE[t.name] = t


Q_TEXT = {"IT_over_I0": "I_T/I0", "IT_z_over_I0": "I_T^z/I0", "IT_y_over_I0": "I_T^y/I0",
          "IT_z_minus_y_over_I0": "(I_T^z - I_T^y)/I0"}

# --- a run against its own measured value: tol = seed spread (tests/test_impact.py) ---------
for _label, (_g, _a, _mu) in (("normal", ("sphere", 90, 0)), ("split45", ("sphere", 45, 0)),
                              ("split30", ("sphere", 30, 0))):
    for _code in ("yade", "liggghts"):
        _sd = seed_spread(_code, _g, _a, _mu)
        _ref = value_of(_code, _g, _a, _mu, 1)
        _extra = (f"; the same spread is in {ERRORS_CSV}: IT_over_I0_seed_spread, "
                  f"'inclined spheres, mu_T = 0', smoke, {_code}, 0.1"
                  if (_a, _mu) == (45, 0) else "")
        _add(Tolerance(
            f"impact.{_label}.{_code}", _sd,
            f"I_T/I0, {_code}, spheres, alpha = {_a} deg, mu_T = {_mu}", "smoke",
            f"seed spread: sample std of I_T/I0 over packings 1-3 in {TABLE_SRC}{_extra}",
            ref=_ref, ref_source=f"seed 1 in {TABLE_SRC}", measured=_ref, spread=_sd))

# --- 1 rank against 2 (tests/test_parallel.py): tol = sqrt(2) x seed spread -----------------
# measured 2026-12-15 (1 rank, 2 ranks): LIGGGHTS rods 0.830784 / 0.832287 (I_T/I0),
# 0.461203 / 0.460764 ((I_T^z - I_T^y)/I0); YADE spheres 1.058571 / 1.058455, 1.061748 /
# 1.061590
RANKS_MEASURED = {("liggghts", "rod3", 45, "IT_over_I0"): 0.8322867665593532 - 0.8307837456941882,
                  ("liggghts", "rod3", 45, "IT_z_minus_y_over_I0"):
                      (0.7719304543197422 - 0.31116657192497327) -
                      (0.7709012478425713 - 0.30969807584877257),
                  ("yade", "sphere", 90, "IT_over_I0"): 1.0584552335961304 - 1.058571471062661,
                  ("yade", "sphere", 90, "IT_z_minus_y_over_I0"):
                      (1.0584505771384776 + 0.003139630911825128) -
                      (1.0585666912368663 + 0.003181124266509041)}
for (_code, _g, _a, _q), _d in RANKS_MEASURED.items():
    _sd = seed_spread(_code, _g, _a, 1, _q)
    _add(Tolerance(
        f"ranks.{_code}.{_g}.{_q}", math.sqrt(2) * _sd,
        f"{Q_TEXT[_q]} of 2 ranks minus 1 rank, {_code}, {_g}, alpha = {_a} deg, mu_T = 1",
        "smoke",
        f"sqrt(2) x the seed spread (sample std over packings 1-3: {_sd:.4g} I0) of "
        f"{TABLE_SRC}; the spread of I_T/I0 and (I_T^z - I_T^y)/I0 is in {ERRORS_CSV}: "
        f"*_seed_spread, smoke, {_code}, 0.1; 2 ranks are another realisation of the chaos "
        f"(measured difference {_d:+.2g} I0, {MEASURED_ON})",
        ref=0.0, measured=_d, spread=_sd))

# --- YADE against LIGGGHTS on one packing (tests/test_impact.py): tol = 2 sigma_d pooled ----
CROSS_GRAINS = ("sphere", "rod3", "cube8")
for _q in QUANTITIES:
    _var = [seed_spread("yade", g, 45, 1, _q) ** 2 + seed_spread("liggghts", g, 45, 1, _q) ** 2
            for g in CROSS_GRAINS]
    _sd = math.sqrt(sum(_var) / len(_var))
    _diffs = [value_of("liggghts", g, 45, 1, s, _q) - value_of("yade", g, 45, 1, s, _q)
              for g in CROSS_GRAINS for s in SEEDS]
    _rms = math.sqrt(sum(d * d for d in _diffs) / len(_diffs))
    _worst = max(CROSS_GRAINS, key=lambda g: abs(value_of("liggghts", g, 45, 1, 1, _q)
                                                 - value_of("yade", g, 45, 1, 1, _q)))
    _d1 = value_of("liggghts", _worst, 45, 1, 1, _q) - value_of("yade", _worst, 45, 1, 1, _q)
    _add(Tolerance(
        f"cross_code.{_q}", 2 * _sd,
        f"{Q_TEXT[_q]} of LIGGGHTS minus YADE on the same packing, alpha = 45 deg, mu_T = 1 "
        "(spheres, Phi = 3 rods, cubes)", "smoke",
        f"2 sigma_d, sigma_d = sqrt(sigma_Y^2 + sigma_L^2) = {_sd:.4g} I0 pooled over the three "
        f"grains, sigma = seed spread over packings 1-3 in {TABLE_SRC} (rods, cubes: also "
        f"{RUNS_CSV}); measured L - Y on packings 1-3: rms {_rms:.4g} I0, largest on seed 1 "
        f"{_d1:+.4g} I0 ({_worst})",
        ref=0.0, measured=_d1, spread=_sd))

# --- the rods' orientation after the four steps (tests/test_slug.py) ------------------------
_sd = _std(list(S_ROD3.values()))
_add(Tolerance(
    "packing.S.rod3", _sd, "order parameter S of the Phi = 3 rods (random start, four steps)",
    "smoke",
    "sample std of order_parameter_S over the committed rod3 packings (smoke seed 1, study "
    "seeds 1-3, paper seed 1): " + ", ".join(f"{k}: {v:.4f}" for k, v in S_ROD3.items()),
    ref=S_ROD3["results/packings/smoke/rod3_seed1.json"],
    ref_source="results/packings/smoke/rod3_seed1.json: order_parameter_S",
    measured=S_ROD3["results/packings/smoke/rod3_seed1.json"], spread=_sd))

# --- the momentum balance and the run watch -------------------------------------------------
_bal = {c: max(v[3] for k, v in MEASURED.items() if k.startswith(c + " "))
        for c in ("yade", "liggghts")}
_add(Tolerance("balance.yade", 1e-12, "momentum balance error / I0, YADE", "smoke",
               f"floor: round-off (largest of the 21 YADE runs in {TABLE_SRC}: "
               f"{_bal['yade']:.2g})"))
_add(Tolerance("balance.liggghts", 1e-4, "momentum balance error / I0, LIGGGHTS", "smoke",
               f"floor: the velocity-dependent force recomputed at each chunk's start (largest "
               f"of the 21 LIGGGHTS runs in {TABLE_SRC}: {_bal['liggghts']:.2g})"))
_add(Tolerance("balance.lammps", 1e-12, "momentum balance error / I0, LAMMPS rigid grains",
               "smoke", "floor: round-off (fix rigid/small after the wall, one force row per "
               "step: 1.5e-15 spheres, 1.2e-15 rods measured by tests/test_impact.py; the two "
               "rows of a chunk's first step are averaged, docs/code-facts.md)"))
_add(Tolerance("balance.lammps_mid_impact", 1e-6, "momentum balance error / I0, LAMMPS rigid "
               "grains, taken before the impact ended", "smoke",
               "floor: when grains leave the box mid-impact the balance is taken at the last "
               "chunk boundary with every grain in the box, whose force row is the mean of the "
               "step's force and its recomputation at the next run's setup: a quarter step of "
               "their difference stays in it (1.2e-8 measured by tests/test_impact.py, smoke "
               "rods, 2026-12-17; harness/run/runners.py one_row_per_step; 0 once the target "
               "is unloaded)"))
_add(Tolerance("balance.watch", watch.BALANCE_TOL, "momentum balance error / I0, any code",
               "all", "harness/run/watch.py: BALANCE_TOL (a run beyond it is not a result)"))
_add(Tolerance("watch.kinetic_energy", watch.KE_TOL, "kinetic energy gain / initial", "all",
               "harness/run/watch.py: KE_TOL (a run that gains more is reported unstable)"))


# ------------------------------------------------------------------------------------------
def within(name: str, got: float, ref: Optional[float] = None) -> bool:
    """|got - ref| <= the declared tolerance; ref defaults to the row's own (0 for a
    difference)."""
    t = TABLE[name]
    r = t.ref if ref is None else ref
    if r is None:
        raise ValueError(f"tolerance {name}: no reference declared, give one")
    return abs(float(got) - r) <= t.value


def check(name: str, got: float, ref: Optional[float] = None) -> None:
    """raise AssertionError naming the tolerance and its source when got is outside it."""
    if not within(name, got, ref):
        t = TABLE[name]
        r = t.ref if ref is None else ref
        raise AssertionError(
            f"{t.quantity} ({t.scale} scale) = {got:.6g}: |{got:.6g} - {r:.6g}| = "
            f"{abs(got - r):.3g} exceeds the declared tolerance {name} = {t.value:.3g} "
            f"(source: {t.source}" + (f"; reference: {t.ref_source}" if ref is None and
                                      t.ref_source else "") + ")")


def shifted(name: str, k: float = 2.0) -> float:
    """the row's measured value moved by k measured spreads away from its reference (the
    demonstration that a shift of twice the spread fails)."""
    t = TABLE[name]
    sign = 1.0 if t.measured >= (t.ref or 0.0) else -1.0
    return t.measured + sign * k * t.spread


def measure() -> None:
    """run the MEASURED cases again (smoke scale, about 5 minutes on one core) and print them"""
    import tempfile
    from ..model.params import make_model
    from ..run import impact
    with tempfile.TemporaryDirectory() as tmp:
        for g, a, mu in MEASURED_SCENES:
            for seed in SEEDS:
                for code in ("yade", "liggghts"):
                    m = make_model(grain=g, mu_T=mu, alpha=a, seed=seed)
                    s = impact.run_case(code, g, float(a), "smoke", m,
                                        f"{tmp}/{code}_{g}_{a}_{mu}_{seed}")
                    print(f'    "{code} {g} {a:g} {mu:g} {seed}": ({s["IT_over_I0"]!r}, '
                          f'{float(s["IT_z_over_I0"])!r}, {float(s["IT_y_over_I0"])!r}, '
                          f'{s["momentum_balance_error"]:.3g}),', flush=True)


def table_text() -> str:
    return "\n".join(f"{t.name:32s} {t.value:10.4g}  {t.scale:5s}  {t.quantity}\n"
                     f"{'':32s} source: {t.source}" +
                     (f"\n{'':32s} ref {t.ref:.6g}: {t.ref_source}" if t.ref_source else "")
                     for t in TABLE.values())


def main(argv=None) -> int:
    """the table; with --measure, the smoke runs behind MEASURED again"""
    if "--measure" in (sys.argv[1:] if argv is None else argv):
        measure()
    else:
        print(table_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
