"""Stage 3 of code generation: compile the C and pack the FMUs.

* ``build/libmrpquad.so``: every generated function, default visibility, for
  direct calls from Python (:mod:`codegen.clib`) or linking into other code;
* ``build/<FMU>.fmu``: the FMI 2.0 FMU, ``modelDescription.xml``,
  ``binaries/<platform>/`` (``linux64``) and ``sources/`` (so any FMI tool can
  rebuild the binary on another platform);
* ``build/fmi3/<FMU>.fmu``: the FMI 3.0 FMU of the same model,
  ``modelDescription.xml``, ``binaries/<platform tuple>/`` (``x86_64-linux``) and
  ``sources/`` with its ``buildDescription.xml`` (the FMI 3.0 headers are not
  shipped: the importer supplies them, FMI 3.0 section 2.5).

The hand-written FMU layer is compiled with ``-Wall -Wextra -Wpedantic
-Werror``; the CasADi-generated files with the same flags plus
``-Wno-unused-parameter`` (CasADi's calling convention passes ``iw``, ``w``
and ``mem`` to every function, used or not).  FMU binaries are built with
``-fvisibility=hidden`` so that only the ``fmi2*`` (``fmi3*``) functions are
exported.
``MRPQUAD_CFLAGS`` adds flags to every compile and link (e.g. the sanitizers
of the CI, tests/run_sanitized.py); they are part of the content hash, so such
a build never passes for a plain one.
"""
from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

import fmpy

from . import C_DIR
from . import fmus as fmu_specs
from .generate import (FMI_VERSIONS, STANDARD_HEADERS, compiled_sources, fmu_folder,
                       fmu_source_paths)

STRICT = ["-std=c99", "-O2", "-fPIC", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]
CASADI = STRICT + ["-Wno-unused-parameter"]
ZIP_DATE = (1980, 1, 1, 0, 0, 0)  # fixed: the archive does not change from run to run


class BuildError(RuntimeError):
    """The C compiler is missing or failed; the message says which and why."""


def extra_flags() -> list[str]:
    """``MRPQUAD_CFLAGS``, split as a shell would."""
    return shlex.split(os.environ.get("MRPQUAD_CFLAGS", ""))


def flags_fingerprint() -> tuple:
    """What, beside the sources, decides the binaries: compiler, flags, platform."""
    return (os.environ.get("CC", "cc"), tuple(STRICT), tuple(CASADI), tuple(extra_flags()),
            fmpy.platform, fmpy.sharedLibraryExtension)


def compiler() -> str:
    cc = os.environ.get("CC", "cc")
    path = shutil.which(cc)
    if path is None:
        raise BuildError(f"C compiler {cc!r} not found: install gcc (or clang) or set CC")
    return path


def _run(cmd: list[str]) -> None:
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as exc:
        raise BuildError(f"cannot run {cmd[0]}: {exc}") from None
    if r.returncode != 0:
        first = (r.stderr.strip() or r.stdout.strip()).splitlines()
        detail = "\n".join(first[:20])
        what = (f"{Path(cmd[0]).name} failed (exit {r.returncode}) on "
                f"{cmd[-1] if cmd[-1].endswith('.c') else 'link'}")
        # a compiler that fails silently still gives one complete line
        raise BuildError(f"{what}:\n{detail}" if detail else f"{what} (no output)")


def _compile(sources: list[Path], include: list[Path], out: Path, hidden: bool) -> None:
    cc = compiler()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        objs = []
        for src in sources:
            # the CasADi files on their own (libmrpquad); the FMUs' translation
            # units include theirs with the warnings CasADi's calling convention
            # causes switched off locally (codegen/c/casadi_begin.h)
            flags = CASADI if src.name.startswith("mrpquad_") else STRICT
            if hidden:
                flags = flags + ["-fvisibility=hidden"]
            flags = flags + extra_flags()
            obj = Path(tmp) / (src.stem + ".o")
            _run([cc, *flags, *[f"-I{d}" for d in include], "-c", "-o", str(obj), str(src)])
            objs.append(str(obj))
        _run([cc, "-shared", *extra_flags(), "-o", str(out), *objs, "-lm"])


def library_path(build: Path) -> Path:
    """Where :func:`build_library` puts the library: ``build/libmrpquad.so`` (the
    platform's shared-library extension)."""
    return build / ("libmrpquad" + fmpy.sharedLibraryExtension)


#: hand-written C of libmrpquad beside the generated functions: the master loop
#: of sim/fastloop.py (it drives an FMU through the standard's function types,
#: codegen/c/fmi2/fmi2FunctionTypes.h)
LIBRARY_C = ("flight_loop.c",)


def build_library(gen: Path, build: Path) -> Path:
    """Compile every generated function and :data:`LIBRARY_C` into
    ``build/libmrpquad.so``."""
    from . import C_DIR
    out = library_path(build)
    sources = sorted((gen / "c").glob("mrpquad_*.c")) + [C_DIR / n for n in LIBRARY_C]
    _compile(sources, [gen / "c", C_DIR / "fmi2"], out, hidden=False)
    return out


#: the binaries/ folder of each FMI version: FMI 2.0's platform name
#: (``linux64``), FMI 3.0's platform tuple (``x86_64-linux``)
PLATFORM_FOLDERS = {2: fmpy.platform, 3: fmpy.platform_tuple}


def fmu_file(identifier: str, build: Path, fmi_version: int = 2) -> Path:
    """Where :func:`build_fmu` puts an FMU: ``build/<identifier>.fmu`` (FMI 2.0),
    ``build/fmi3/<identifier>.fmu`` (FMI 3.0)."""
    sub = FMI_VERSIONS[fmi_version]
    return (build / sub if sub else build) / f"{identifier}.fmu"


def build_fmu(spec: fmu_specs.FmuSpec, gen: Path, build: Path, fmi_version: int = 2) -> Path:
    """Compile and pack one FMU into :func:`fmu_file`."""
    files = fmu_source_paths(spec, gen, fmi_version)
    platform = PLATFORM_FOLDERS[fmi_version]
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "sources"
        src.mkdir()
        for name, path in files.items():
            shutil.copyfile(path, src / name)
        binary = Path(tmp) / "binaries" / platform / (spec.identifier
                                                      + fmpy.sharedLibraryExtension)
        # FMI 2.0's sources/ are self-contained; FMI 3.0's leave the standard's
        # headers to the importer: here codegen/c/fmi3/
        include = [src] + ([C_DIR / STANDARD_HEADERS[3]] if fmi_version == 3 else [])
        _compile([src / n for n in compiled_sources(spec, fmi_version)], include, binary,
                 hidden=True)
        out = fmu_file(spec.identifier, build, fmi_version)
        out.parent.mkdir(parents=True, exist_ok=True)
        entries = [("modelDescription.xml",
                    gen / fmu_folder(spec, fmi_version) / "modelDescription.xml"),
                   (f"binaries/{platform}/{binary.name}", binary)]
        entries += [(f"sources/{n}", src / n) for n in sorted(files)]
        partial = out.with_suffix(".fmu.part")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
            for arcname, path in entries:
                info = zipfile.ZipInfo(arcname, ZIP_DATE)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                zf.writestr(info, path.read_bytes())
        partial.replace(out)  # never leave a half-written FMU behind
    return out
