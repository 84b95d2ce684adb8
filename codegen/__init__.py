"""model -> C -> FMU.  ``python -m codegen`` (or ``mrpquad build``) regenerates
``generated/`` and builds ``build/``; ``python -m codegen --check`` fails when
``generated/`` is stale."""
from __future__ import annotations

import filecmp
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
GENERATED = REPO / "generated"
BUILD = REPO / "build"


def stale_files(gen: Path = GENERATED) -> list[str]:
    """Files of ``gen`` that differ from a fresh generation (empty: up to date)."""
    from .generate import generate
    with tempfile.TemporaryDirectory() as tmp:
        fresh = Path(tmp) / "generated"
        generate(fresh)
        want = {p.relative_to(fresh).as_posix() for p in fresh.rglob("*") if p.is_file()}
        have = ({p.relative_to(gen).as_posix() for p in gen.rglob("*") if p.is_file()}
                if gen.is_dir() else set())
        diff = sorted(want ^ have)
        diff += sorted(n for n in want & have
                       if not filecmp.cmp(fresh / n, gen / n, shallow=False))
        return diff


def build_all(gen: Path = GENERATED, build: Path = BUILD, regenerate: bool = True) -> list[Path]:
    """Regenerate (optionally) and build the library and every FMU; return the paths."""
    from . import fmus
    from .build import build_fmu, build_library
    from .generate import generate
    if regenerate:
        generate(gen)
    out = [build_library(gen, build)]
    out += [build_fmu(spec, gen, build) for spec in fmus.all_fmus()]
    return out


def ensure_built(build: Path = BUILD) -> None:
    """Build from the committed ``generated/`` when an artifact is missing or
    older than its sources (no regeneration: that is ``python -m codegen``)."""
    from . import fmus
    from .build import library_path
    from .generate import C_DIR
    targets = [build / f"{s.identifier}.fmu" for s in fmus.all_fmus()]
    targets.append(library_path(build))
    sources = [p for p in list(GENERATED.rglob("*")) + list(C_DIR.iterdir()) if p.is_file()]
    newest = max(p.stat().st_mtime for p in sources)
    if all(t.exists() and t.stat().st_mtime >= newest for t in targets):
        return
    build_all(build=build, regenerate=False)
