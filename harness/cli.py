"""``python -m harness <command>``: the command line of the study.

Every command validates its whole input before any code runs; a refused input exits with
status 2 and writes nothing.
"""
from __future__ import annotations

import argparse
import os
import json
import sys

from .run import codes
from .studies import hand_runs, sweep
from .model import params
from .io import RESULTS, out_path
from .slug.build import SCALE_NAMES


def _model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a parameter of the model (" + ", ".join(params.SPECS) +
                   "; bonded grains also " + ", ".join(params.BOND_SPECS) + ", vbar0) or an "
                   "interpretation option (" + ", ".join(
                       f"{k}={'|'.join(v)}" for k, v in {**params.OPTIONS,
                                                         **params.BOND_OPTIONS}.items()) + ")")
    p.add_argument("--allow-unsafe-dt", action="store_true",
                   help=f"run a time step above {params.DT_SAFETY} x the critical step "
                   "(stability studies only)")
    p.add_argument("--allow-unstable", action="store_true",
                   help="run a bonded case measured unstable (YADE: elastic connectors, or "
                   "plastic ones above vbar0 = 0.226; harness/model/params.measured_unstable), which "
                   "is otherwise refused (stability studies only)")


def _model(args, grain="sphere") -> params.Model:
    values, options = params.parse_sets(args.set)
    return params.make_model(grain=grain, options=options,
                             allow_unsafe_dt=args.allow_unsafe_dt,
                             allow_unstable=args.allow_unstable, **values)


def _dt_ladder(args, verification) -> tuple:
    """--set dt_over_te=X runs at X only; --dt-inverse N.. at t_e/N; default: the ladder."""
    values, _ = params.parse_sets(args.set)
    if "dt_over_te" in values:
        return (float(values["dt_over_te"]),)
    if args.dt_inverse:
        try:
            inv = [float(x) for x in args.dt_inverse]
        except ValueError:
            raise params.ParameterError(f"--dt-inverse {args.dt_inverse}: expected numbers")
        if any(not x > 0 for x in inv):
            raise params.ParameterError("--dt-inverse: allowed range (0, inf)")
        return tuple(1.0 / x for x in inv)
    return verification.DT_VALUES


def cmd_verify(args) -> int:
    from .studies import verification
    model = _model(args)
    cases = verification.default_cases(_dt_ladder(args, verification))
    doc = verification.run_suite(args.code, model, cases,
                                 progress=(lambda s: print(s, file=sys.stderr))
                                 if args.progress else None)
    failed = [t for t in doc["tests"] if not t["passed"]]
    if args.json:
        json.dump(doc, sys.stdout, indent=1)
        print()
    else:
        print(f"{doc['code']} ({doc['code_version']}): {len(doc['tests'])} checks, "
              f"{len(failed)} outside tolerance")
        for t in failed:
            print(f"  FAIL {t['name']} {t['quantity']}: measured {t['measured']:.6g}, analytic "
                  f"{t['analytic']:.6g}, rel. error {t['rel_error']:.3g} > {t['tolerance']:.3g}")
    return 1 if failed else 0


def cmd_verify_report(args) -> int:
    from .report import verification as report_verification
    model = _model(args)
    if args.from_json:    # the committed documents: nothing run (make check-results)
        docs = [json.load(open(os.path.join(RESULTS, "verification", f"{c}.json")))
                for c in args.codes]
    else:
        docs = report_verification.run_all(args.codes, model,
                                           progress=lambda s: print(s, file=sys.stderr))
    args.out = args.out or out_path("verification")
    report_verification.write(docs, args.out, model)
    failed = sum(not t["passed"] for d in docs for t in d["tests"])
    print(f"wrote {args.out}/README.md: {sum(len(d['tests']) for d in docs)} checks in "
          f"{len(docs)} codes, {failed} outside tolerance")
    return 1 if failed else 0


def cmd_pack(args) -> int:
    from .slug import build as slug
    values, _ = params.parse_sets(args.set)
    unknown = set(values) - {"slug_D", "slug_L"}
    if unknown:
        raise params.ParameterError(f"pack: --set {', '.join(sorted(unknown))} does not shape "
                                    "a packing; allowed: slug_D, slug_L")
    spec = slug.spec_for(args.grain, args.scale, args.seed,
                         float(values["slug_D"]) if "slug_D" in values else None,
                         float(values["slug_L"]) if "slug_L" in values else None)
    src = slug.get(spec, progress=lambda s: print(s, file=sys.stderr))
    slug.export(src, args.out)
    side = json.load(open(args.out + ".json"))
    print(f"{args.out}: {side['n_grains']} grains, {side['n_subparticles']} sub-particles, "
          f"volume fraction {side['volume_fraction']:.4f}, {1e3 * side['slug_diameter']:.3f} x "
          f"{1e3 * side['slug_length']:.3f} mm (+ .json .grains.csv .liggghts.data "
          ".lammps.data .vtu)")
    return 0


def cmd_packings(args) -> int:
    """every shape at one scale, one after the other; finished ones come from the cache, so a
    killed run resumes where it stopped."""
    import os
    import time
    from .slug import build as slug
    from .slug.packing import Packing, stem
    specs = [slug.spec_for(g, args.scale, args.seed) for g in args.grains]
    for i, spec in enumerate(specs):
        cached = slug.find(spec) is not None
        left = ", ".join(s.grain for s in specs[i + 1:]) or "nothing"
        print(f"packings: {i + 1}/{len(specs)} {spec.grain} at {args.scale} scale "
              f"({'cached' if cached else 'building'}); left after it: {left}", flush=True)
        t0 = time.perf_counter()
        src = slug.get(spec, progress=lambda s: print("  " + s, flush=True))
        dst = slug.committed_path(spec, args.scale)
        if os.path.abspath(src) != os.path.abspath(dst):  # the copy that is committed
            Packing.read(src).store(stem(dst))
        print(f"packings: {spec.grain} done in {time.perf_counter() - t0:.0f} s -> {dst}",
              flush=True)
    return 0


def cmd_run(args) -> int:
    import os
    from .slug import build as slug
    from .run import impact
    if any(kv.split("=", 1)[0].strip() == "alpha" for kv in (args.set or [])):
        # --alpha sets the scene's target; a --set alpha would be overwritten by its default
        raise params.ParameterError("parameter alpha: give the target angle with --alpha "
                                    "(deg, 90 normal), not --set alpha=")
    model = _model(args, grain=args.grain).with_values(alpha=args.alpha)  # validates alpha too
    slug.spec_for(model.shape, args.scale, model.seed)      # validates before anything runs
    for tb in args.snapshots:
        if not 0.0 <= tb <= 4.0:
            raise params.ParameterError(f"parameter --snapshots: {tb} is outside the allowed "
                                        "range [0, 4] (normalised time t v0 / L)")
    # the case is validated (impact.validate_case) before anything is built or written
    s = impact.run_case(args.code, args.grain, args.alpha, args.scale, model, args.out,
                        snap_tbar=tuple(args.snapshots))
    where = os.path.join(args.out, "summary.json")
    if "IT_over_I0" not in s:   # the code crashed: the reason and its log's tail
        print(f"{where}: {s['status']} {s['reason']}\n{s.get('log_tail', '')}", file=sys.stderr)
        return 4
    frac = (f", psi = {s['psi']:.3f} ({s['n_bonds_broken']} of {s['n_bonds_initial']} "
            "connectors broken)") if "psi" in s else ""
    print(f"{where}: {s['status']} {s['reason']} "
          f"I_T/I0 = {s['IT_over_I0']:.4f} (z {s['IT_z_over_I0']:.4f}, y {s['IT_y_over_I0']:.4f}),"
          f" J_T^y/I0 = {s['JT_y_over_I0']:.4f}{frac}, {s['steps']} steps, {s['wall_s']:.1f} s")
    return 0 if s["status"] == "ok" else 4


def cmd_sweep(args) -> int:
    cases = []
    for fig in args.figures:
        cases += sweep.FIGURE_CASES[fig](args.scale, tuple(args.seeds))
    if args.codes:
        cases = [c for c in cases if c.code in args.codes]
    cases = list(dict.fromkeys(cases))
    for c in cases:   # every case validates before anything runs
        c.model, c.spec
    if args.shard:
        k, n = shard(args.shard)
        cases = cases[k::n]
        print(f"sweep: shard {k}/{n}: {len(cases)} cases", flush=True)
    jobs = args.jobs or max(1, (os.cpu_count() or 1) // codes.ranks())  # cores / ranks
    res = sweep.run(cases, jobs=jobs, progress=lambda s: print(s, flush=True))
    bad = [s for s in res if s["status"] != "ok"]
    for s in bad:
        print(f"sweep: not a result: {s['code']} {s['grain']} alpha {s['alpha_deg']:g}: "
              f"{s['status']} ({s['reason']})", flush=True)
    print(f"sweep: {len(res) - len(bad)}/{len(res)} cases ok", flush=True)
    return 0 if not bad or args.keep_going else 4


def shard(text: str):
    """'K/N' -> (K, N), 0 <= K < N: this job runs every N-th case from the K-th"""
    try:
        k, n = (int(x) for x in text.split("/"))
    except ValueError:
        k, n = -1, 0
    if not (n >= 1 and 0 <= k < n):
        raise params.ParameterError(f"--shard {text!r}: expected K/N with 0 <= K < N")
    return k, n


def _np_arg(p) -> None:
    p.add_argument("--np", default=None, metavar="N",
                   help=f"MPI ranks for LIGGGHTS and LAMMPS, threads for YADE (default: "
                        f"${codes.NP_ENV}, which `NP=N make ...` sets, else 1); not part of a "
                        "result's key: 1 and 2 ranks agree within the chaos")


def _check_results() -> int:
    from .report import check_results
    return check_results.main()


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m harness", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    v = sub.add_parser("verify", help="two-body verification suite in one code")
    v.add_argument("--code", required=True, choices=codes.CODES)
    v.add_argument("--json", action="store_true", help="print the JSON document")
    v.add_argument("--dt-inverse", nargs="+", metavar="N",
                   help="run at dt = t_e/N for each N (default: 10 50 200)")
    v.add_argument("--progress", action="store_true", help="progress on stderr")
    _model_args(v)
    v.set_defaults(func=cmd_verify)
    r = sub.add_parser("verify-report", help="verification suite in several codes, written to "
                       "results/verification/ (make verify)")
    r.add_argument("--codes", nargs="+", default=list(codes.CODES), choices=codes.CODES)
    r.add_argument("--out", default=None, help="default: results/verification")
    r.add_argument("--from-json", action="store_true", help="the report from the committed "
                   "results/verification/<code>.json documents: nothing run")
    _model_args(r)
    r.set_defaults(func=cmd_verify_report)
    pk = sub.add_parser("pack", help="build (or take from the cache) a slug packing")
    pk.add_argument("--grain", required=True, choices=params.GRAIN_SHAPES)
    pk.add_argument("--scale", default="smoke", choices=SCALE_NAMES)
    pk.add_argument("--seed", type=int, default=1)
    pk.add_argument("--out", required=True, help="packing CSV; sidecars beside it")
    pk.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="slug_D=... slug_L=... for any slug between the scales (D stays 600 um)")
    pk.set_defaults(func=cmd_pack)
    ps = sub.add_parser("packings", help="build every shape's packing at one scale (resumable)")
    ps.add_argument("--scale", default="paper", choices=SCALE_NAMES)
    ps.add_argument("--seed", type=int, default=1)
    ps.add_argument("--grains", nargs="+", default=list(params.GRAIN_SHAPES),
                    choices=params.GRAIN_SHAPES)
    ps.set_defaults(func=cmd_packings)
    sw = sub.add_parser("sweep", help="the impact cases of figures (cached, resumable)")
    sw.add_argument("figures", nargs="+", choices=("fig5", "fig6", "fig7", "fig8", "scale"),
                    help="scale: the scale check (the same cases at every scale; --scale unused)")
    sw.add_argument("--scale", default=sweep.DEFAULT_SCALE, choices=SCALE_NAMES)
    sw.add_argument("--keep-going", action="store_true",
                    help="exit 0 when some cases are not ok (they are listed, never used)")
    sw.add_argument("--seeds", type=int, nargs="+", default=[1],
                    help="packing seeds for the mu_T = 1 cases (the seed spread)")
    sw.add_argument("--codes", nargs="+", choices=("yade", "liggghts", "liggghts-ms"))
    sw.add_argument("--jobs", type=int, default=None,
                    help="cases run at once (default: the cores divided by --np)")
    _np_arg(sw)
    sw.add_argument("--shard", metavar="K/N",
                    help="run only every N-th case from the K-th (a cluster array job; the "
                         "cache in results/runs joins them; a last run without --shard "
                         "finds them all cached)")
    sw.set_defaults(func=cmd_sweep)
    rn = sub.add_parser("run", help="one slug impact (section 3 of the paper)")
    rn.add_argument("--code", required=True, choices=("yade", "liggghts", "liggghts-ms", "lammps"),
                    help="liggghts-ms: LIGGGHTS fix multisphere bodies from its own insertion "
                         "(rods and cubes), not the shared packing; lammps: rigid grains "
                         "(fix rigid/small, a cross-check: not in the figures' sweeps) or "
                         "bonded grains (bpm/rotational, or the beam/plastic plugin: option "
                         "lammps_bond, the default for bond_failure=plastic)")
    rn.add_argument("--grain", required=True, choices=params.ALL_GRAINS,
                    help="*-bonded: sub-particles joined by the paper's beam connectors "
                         "(section 4); their values and options (Kb_bar, eps_f, vbar0, "
                         "bond_failure ...) go through --set")
    rn.add_argument("--alpha", type=float, default=90.0, help="target angle, deg (90: normal)")
    rn.add_argument("--scale", default="smoke", choices=SCALE_NAMES)
    rn.add_argument("--out", required=True, help="folder for summary.json and forces.csv")
    rn.add_argument("--snapshots", type=float, nargs="*", default=[], metavar="TBAR",
                    help="also write the grains at these normalised times t v0/L (figs 5, 7)")
    _model_args(rn)
    _np_arg(rn)
    rn.set_defaults(func=cmd_run)
    hr = sub.add_parser("hand-runs", help="each deck's hand-run defaults (the harness' values "
                        "for one smoke case) and the reference of its hand run")
    hr.add_argument("decks", nargs="*", metavar="DECK",
                    help="these only (default: all): " + ", ".join(hand_runs.ALL))
    hr.set_defaults(func=lambda args: hand_runs.main(args.decks))
    cr = sub.add_parser("check-results", help="regenerate every committed figure, table and "
                        "report from committed data into a temporary folder and compare")
    cr.set_defaults(func=lambda args: _check_results())
    for name, (module, what) in STUDIES.items():   # their own options: python -m harness NAME -h
        sub.add_parser(name, help=f"{what} ({module}; its options: {name} -h)", add_help=False)
    return ap


# the studies, figures and reports: each module keeps its own command line, reached here as
# `python -m harness NAME ARGS...` (the Makefile's targets call these)
STUDIES = {
    "figures": ("harness.report.figures_impact", "Figs. 5-8 from the cached runs of a scale"),
    "report": ("harness.report.impact", "the cross-code report of Figs. 6 and 8"),
    "fracture": ("harness.studies.fracture", "Figs. 9, 11, 12, A1: the bonded cases and their figures"),
    "fracture-report": ("harness.report.fracture", "the fracture report"),
    "readings": ("harness.studies.readings", "Figs. 9, 11's vbar0 = 0.226 curves under each reading "
                 "(vbar0 unit, connector yield)"),
    "stability": ("harness.studies.stability", "the stability map of the codes"),
    "error-vs-runtime": ("harness.studies.error_runtime", "error against run time"),
    "bench": ("harness.studies.bench", "cost per case in each code"),
    "experiment": ("harness.studies.experiments", "experiments on a reading of the paper"),
    "bond-checks": ("harness.studies.bond_checks", "the connector's springs read back in each code"),
    "packing-figures": ("harness.report.figures_packing", "sections and orientations of the slugs"),
    "cases": ("harness.studies.catalogue", "the cases a study runs and which are cached"),
    "tolerances": ("harness.studies.tolerances", "the declared tolerances (--measure: measure again)"),
}


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in STUDIES:
        import importlib
        mod = importlib.import_module(STUDIES[argv[0]][0])
        if argv[0] == "packing-figures":      # main(scale)
            return mod.main(*argv[1:2])
        return mod.main(argv[1:])
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        if getattr(args, "np", None) is not None:
            os.environ[codes.NP_ENV] = str(codes.ranks(args.np))   # refused here if bad
        return args.func(args)
    except params.ParameterError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except codes.CodeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
    except RuntimeError as exc:  # slug.BuildError: the construction did not converge
        print(f"error: {exc}", file=sys.stderr)
        return 3
