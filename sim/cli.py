"""``mrpquad``: the project's command line.

Exit codes: 0 success, 1 a build or run failed, 2 bad usage or bad input.
"""
from __future__ import annotations

import argparse
import sys


def _cmd_build(args: argparse.Namespace) -> int:
    from codegen import cli as codegen_cli
    return codegen_cli.run(args)


def _cmd_params(args: argparse.Namespace) -> int:
    from model import params
    rows = [p for p in params.PARAMS if args.fmu is None or args.fmu in p.fmus]
    w = max(len(p.name) for p in rows)
    for p in rows:
        default = f"{p.default:g}"
        print(f"{p.name:<{w}}  {default:>10} {p.unit:<6} {p.bounds_text:<28} {p.description}")
    return 0


def parser() -> argparse.ArgumentParser:
    from codegen import cli as codegen_cli
    ap = argparse.ArgumentParser(
        prog="mrpquad",
        description="MRP-based quadrotor control: symbolic model, generated C, FMI 2.0 FMUs.")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)
    b = sub.add_parser("build", help="regenerate generated/ and build the FMUs into build/",
                       description="Regenerate generated/ from model/ and build "
                                   "build/*.fmu and build/libmrpquad.so.")
    codegen_cli.add_arguments(b)
    b.set_defaults(func=_cmd_build)
    p = sub.add_parser("params", help="list the parameters with defaults, units and bounds")
    p.add_argument("--fmu", choices=["QuadrotorPlant", "Quadrotor"],
                   help="only the parameters this FMU exposes")
    p.set_defaults(func=_cmd_params)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("mrpquad: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
