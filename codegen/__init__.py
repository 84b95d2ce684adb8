"""model -> C -> FMU.

``python -m mrpquad.codegen`` (or ``mrpquad build``) regenerates ``generated/``
and builds the FMUs, in both FMI versions: ``build/<FMU>.fmu`` (FMI 2.0) and
``build/fmi3/<FMU>.fmu`` (FMI 3.0, :func:`fmu_path` with ``fmi_version=3``);
``python -m mrpquad.codegen --check`` fails when ``generated/`` is stale.

Where things are (:func:`build_dir`):

* ``generated/`` (the committed C and the rendered FMU files) sits beside this
  package: the repository's top-level folder in a checkout, the package data
  ``mrpquad/generated`` in an installed copy;
* the compiled FMUs and ``libmrpquad`` go to ``build/`` of the checkout, or,
  in an installed copy, to a per-user cache folder named after the content hash
  of everything the build reads (``$XDG_CACHE_HOME/mrpquad/<version>-<hash>/``,
  by default ``~/.cache/mrpquad/...``), never into site-packages;
  ``MRPQUAD_BUILD_DIR`` overrides both.

Rebuild decisions are made by that content hash (:func:`source_hash`), not by
file times: a build folder holds a stamp with the hash it was built from.
"""
from __future__ import annotations

import contextlib
import filecmp
import hashlib
import os
import sys
import tempfile
from pathlib import Path

#: the folder that holds model/, codegen/, sim/ and generated/: the repository
#: root in a checkout, site-packages/mrpquad in an installed copy
PACKAGE_ROOT = Path(__file__).resolve().parent.parent
GENERATED = PACKAGE_ROOT / "generated"
#: the hand-written C of the FMUs (the FMI layer and the model hooks)
C_DIR = Path(__file__).resolve().parent / "c"
#: the templates of the rendered FMU files (modelDescription.xml, config.h, tables.h)
TEMPLATES = Path(__file__).resolve().parent / "templates"
#: name of the stamp file in a build folder (the content hash it was built from)
STAMP = ".mrpquad-build"
#: files of this package that decide how the build is done (hashed with the C)
_BUILD_LOGIC = ("build.py", "fmus.py", "generate.py")


def is_checkout() -> bool:
    """True when running from a source checkout (``pyproject.toml`` beside ``model/``)."""
    return (PACKAGE_ROOT / "pyproject.toml").is_file() and (PACKAGE_ROOT / "model").is_dir()


#: the repository root of a checkout (None in an installed copy)
REPO = PACKAGE_ROOT if is_checkout() else None


def _generated_files(gen: Path) -> list[Path]:
    """The files of a folder, recursively (not Python caches)."""
    return sorted(p for p in gen.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts)


def source_hash(gen: Path = GENERATED) -> str:
    """SHA-256 of everything a build reads: the generated C and FMU files, the
    hand-written C and the standard's headers (codegen/c/), the templates the
    FMU files are rendered from (codegen/templates/), the build logic and flags,
    the compiler and the platform."""
    from . import build
    h = hashlib.sha256()
    for base, files in ((gen, _generated_files(gen)),
                        (C_DIR, _generated_files(C_DIR)),
                        (TEMPLATES, _generated_files(TEMPLATES)),
                        (Path(__file__).parent,
                         [Path(__file__).parent / n for n in _BUILD_LOGIC])):
        for p in files:
            h.update(p.relative_to(base).as_posix().encode() + b"\0")
            h.update(p.read_bytes() + b"\0")
    h.update(repr(build.flags_fingerprint()).encode())
    return h.hexdigest()


def _cache_home() -> Path:
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg:
        return Path(xdg)
    if sys.platform == "win32":
        return Path(os.environ.get("LOCALAPPDATA", Path.home() / "AppData" / "Local"))
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches"
    return Path.home() / ".cache"


def build_dir() -> Path:
    """Where the FMUs and the library are built (see the module docstring)."""
    env = os.environ.get("MRPQUAD_BUILD_DIR")
    if env:
        return Path(env).expanduser().resolve()
    if REPO is not None:
        return REPO / "build"
    from mrpquad._version import __version__
    return _cache_home() / "mrpquad" / f"{__version__}-{source_hash()[:16]}"


def fmu_path(identifier: str, build: Path | None = None, fmi_version: int = 2) -> Path:
    """The built FMU ``identifier`` (e.g. ``"Quadrotor"``), built if needed:
    FMI 2.0 (``build/Quadrotor.fmu``) or, with ``fmi_version=3``, FMI 3.0
    (``build/fmi3/Quadrotor.fmu``)."""
    from . import fmus
    from .build import fmu_file
    from .generate import FMI_VERSIONS
    if fmi_version not in FMI_VERSIONS:
        raise ValueError(f"fmi_version must be one of {sorted(FMI_VERSIONS)}, "
                         f"got {fmi_version!r}")
    known = [s.identifier for s in fmus.all_fmus()]
    if identifier not in known:
        raise ValueError(f"no FMU named {identifier!r}; known: {', '.join(known)}")
    build = ensure_built(build)
    return fmu_file(identifier, build, fmi_version)


def stale_files(gen: Path = GENERATED) -> list[str]:
    """Files of ``gen`` that differ from a fresh generation (empty: up to date)."""
    from .generate import generate
    with tempfile.TemporaryDirectory() as tmp:
        fresh = Path(tmp) / "generated"
        generate(fresh)
        want = {p.relative_to(fresh).as_posix() for p in _generated_files(fresh)}
        have = ({p.relative_to(gen).as_posix() for p in _generated_files(gen)}
                if gen.is_dir() else set())
        diff = sorted(want ^ have)
        diff += sorted(n for n in want & have
                       if not filecmp.cmp(fresh / n, gen / n, shallow=False))
        return diff


def build_all(gen: Path = GENERATED, build: Path | None = None,
              regenerate: bool = True) -> list[Path]:
    """Regenerate (optionally) and build the library and every FMU; return the paths."""
    from . import fmus
    from .build import build_fmu, build_library
    from .generate import FMI_VERSIONS, generate
    build = build_dir() if build is None else Path(build)
    if regenerate:
        generate(gen)
    out = [build_library(gen, build)]
    out += [build_fmu(spec, gen, build, v) for v in FMI_VERSIONS for spec in fmus.all_fmus()]
    (build / STAMP).write_text(source_hash(gen) + "\n")
    return out


@contextlib.contextmanager
def _lock(folder: Path):
    """An exclusive lock on ``folder`` between processes (POSIX; elsewhere none)."""
    folder.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - Windows
        yield
        return
    with open(folder / ".lock", "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def is_built(build: Path | None = None) -> bool:
    """True when ``build`` holds every artifact, built from the current sources."""
    from . import fmus
    from .build import fmu_file, library_path
    from .generate import FMI_VERSIONS
    build = build_dir() if build is None else Path(build)
    targets = [fmu_file(s.identifier, build, v) for v in FMI_VERSIONS for s in fmus.all_fmus()]
    targets.append(library_path(build))
    stamp = build / STAMP
    return (all(t.exists() for t in targets) and stamp.is_file()
            and stamp.read_text().strip() == source_hash())


def ensure_built(build: Path | None = None, announce: bool = True) -> Path:
    """Build from the committed ``generated/`` when an artifact is missing or was
    built from other sources (no regeneration: that is ``python -m
    mrpquad.codegen``).  Safe when several processes call it at once.  Returns
    the build folder."""
    build = build_dir() if build is None else Path(build)
    if is_built(build):
        return build
    with _lock(build):
        if not is_built(build):  # another process may have built it meanwhile
            if announce:
                print(f"mrpquad: building the FMUs into {build} (10-30 s, once)",
                      file=sys.stderr)
            build_all(build=build, regenerate=False)
    return build
