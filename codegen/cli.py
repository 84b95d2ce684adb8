"""Command line of the code generator (also ``mrpquad build``)."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import BUILD, GENERATED, build_all, stale_files


def add_arguments(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a temporary folder and exit 1 if generated/ differs")
    ap.add_argument("--out", type=Path, default=BUILD, metavar="DIR",
                    help=f"where the FMUs and libmrpquad go (default: {BUILD})")
    ap.add_argument("--no-build", action="store_true",
                    help="only regenerate generated/, do not compile")


def run(args: argparse.Namespace) -> int:
    from .build import BuildError
    t0 = time.perf_counter()
    if args.check:
        diff = stale_files(GENERATED)
        if diff:
            print(f"codegen: generated/ is stale ({len(diff)} files differ: "
                  f"{', '.join(diff[:5])}); run `python -m codegen`", file=sys.stderr)
            return 1
        print(f"codegen: generated/ is up to date ({time.perf_counter() - t0:.1f} s)")
        return 0
    try:
        if args.no_build:
            from .generate import generate
            generate(GENERATED)
            paths = [GENERATED]
        else:
            paths = build_all(GENERATED, args.out)
    except BuildError as exc:
        print(f"codegen: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"codegen: cannot write output: {exc}", file=sys.stderr)
        return 1
    for p in paths:
        print(f"codegen: wrote {p}")
    print(f"codegen: done in {time.perf_counter() - t0:.1f} s")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen", description=__doc__)
    add_arguments(ap)
    return run(ap.parse_args(argv))
