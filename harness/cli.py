"""``python -m harness <command>``: the command line of the study.

Every command validates its whole input before any code runs; a refused input exits with
status 2 and writes nothing.
"""
from __future__ import annotations

import argparse
import json
import sys

from . import codes, params


def _model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a parameter of the model (" + ", ".join(params.SPECS) +
                   ") or an interpretation option (" + ", ".join(
                       f"{k}={'|'.join(v)}" for k, v in params.OPTIONS.items()) + ")")
    p.add_argument("--allow-unsafe-dt", action="store_true",
                   help=f"run a time step above {params.DT_SAFETY} x the critical step "
                   "(stability studies only)")


def _model(args, grain="sphere") -> params.Model:
    values, options = params.parse_sets(args.set)
    return params.make_model(grain=grain, options=options,
                             allow_unsafe_dt=args.allow_unsafe_dt, **values)


def cmd_verify(args) -> int:
    from . import verification
    model = _model(args)
    cases = verification.default_cases(
        tuple(1.0 / float(x) for x in args.dt_inverse) if args.dt_inverse else
        verification.DT_VALUES)
    doc = verification.run_suite(args.code, model, cases,
                                 progress=(lambda s: print(s, file=sys.stderr))
                                 if args.progress else None)
    if args.json:
        json.dump(doc, sys.stdout, indent=1)
        print()
    else:
        worst = max(doc["tests"], key=lambda t: t["rel_error"])
        print(f"{doc['code']} ({doc['code_version']}): {len(doc['tests'])} checks, "
              f"largest relative error {worst['rel_error']:.3g} in {worst['name']} "
              f"{worst['quantity']}")
    return 0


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
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        return args.func(args)
    except params.ParameterError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except codes.CodeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
