"""Co-simulation master over fmpy's low-level FMI 2.0 API.

:class:`CoSimulation` loads an FMU once, sets parameters and start values by
name (an unknown name or a bad value is an error that says which), and steps
with ``t = t0 + k h``.  Two layers, as in FMPy: :meth:`CoSimulation._call`
mirrors the C API one to one (every FMI function of an instance goes through
it, and it is the one place that checks the returned status and raises
:class:`FMUError` with the FMU's own log line); the methods above it are the
Pythonic layer.  The C functions are fmpy's own (loaded and declared by
``fmpy.fmi2``); nothing here re-declares their types.

The hot loop goes through :class:`Port` objects: a port owns preallocated
value-reference and value arrays, so a step costs one ``fmi2SetReal``, one
``fmi2DoStep`` and one ``fmi2GetReal`` call and no allocation.  Every FMU log
message is kept (:attr:`CoSimulation.messages`, warnings also in
:attr:`CoSimulation.warnings`); the instance is always terminated and freed
(context manager), also on error or Ctrl-C.
"""
from __future__ import annotations

import ctypes
import math
import difflib
import shutil
import weakref
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2False, fmi2True)

_STATUS = ["ok", "warning", "discard", "error", "fatal", "pending"]
#: fmi2Status values: above WARNING a call failed
_WARNING = 1
#: the FMI 2.0 functions an instance calls (all of them through :meth:`CoSimulation._call`)
_FUNCTIONS = ("fmi2SetupExperiment", "fmi2EnterInitializationMode",
              "fmi2ExitInitializationMode", "fmi2SetReal", "fmi2GetReal", "fmi2SetInteger",
              "fmi2DoStep", "fmi2Terminate", "fmi2Reset")


class FMUError(RuntimeError):
    """An FMU call failed; the message carries the FMU's own log lines."""


class _Model:
    """Model description and extracted files of one FMU, loaded once."""

    _cache: dict[Path, "_Model"] = {}

    def __init__(self, path: Path) -> None:
        self.path = path
        self.md = read_model_description(str(path))
        self.unzipdir = extract(str(path))
        # the extracted copy is removed with this object (a rebuilt FMU replaces it
        # in the cache) or at interpreter exit
        weakref.finalize(self, shutil.rmtree, self.unzipdir, True)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.identifier = self.md.coSimulation.modelIdentifier

    @classmethod
    def load(cls, path: Path) -> "_Model":
        path = Path(path).resolve()
        key_mtime = path.stat().st_mtime
        m = cls._cache.get(path)
        if m is None or m._mtime != key_mtime:
            m = cls(path)
            m._mtime = key_mtime
            cls._cache[path] = m
        return m


class Port:
    """Preallocated exchange of a fixed list of Real variables."""

    def __init__(self, sim: "CoSimulation", names: Sequence[str]) -> None:
        self.names = list(names)
        vrs = [sim.real_vr(n) for n in self.names]
        self._n = len(vrs)
        self._vr = (ctypes.c_uint * max(self._n, 1))(*vrs)
        #: the values; write into it before :meth:`CoSimulation.set`, read after get
        self.values = np.zeros(self._n)
        self._ptr = self.values.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    def index(self, name: str) -> int:
        return self.names.index(name)


class CoSimulation:
    """One instance of a Co-Simulation FMU.

    >>> with CoSimulation("build/Quadrotor.fmu") as sim:
    ...     sim.initialize(params={"use_recovery": 0}, start={"p_z": 10.0})
    ...     out = sim.port(["p_z"])
    ...     sim.step(0.0, 1e-3); sim.get(out)
    """

    def __init__(self, fmu: str | Path, instance_name: str = "mrpquad",
                 logging_on: bool = False) -> None:
        self.model = _Model.load(Path(fmu))
        self.messages: list[tuple[str, str, str]] = []  # (status, category, text)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:  # fmpy's proxy formats the C variadic message for Python
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(ctypes.byref(self._callbacks))
        except Exception:  # pragma: no cover - depends on fmpy's build
            pass
        self._fmu = FMU2Slave(guid=self.model.md.guid, unzipDirectory=self.model.unzipdir,
                              modelIdentifier=self.model.identifier,
                              instanceName=instance_name)
        self._instantiated = False
        self._initialized = False
        try:
            self._fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        except Exception:
            self._fmu.freeLibrary()
            raise FMUError(f"fmi2Instantiate of {fmu} failed: {self._last_error()}") from None
        self._instantiated = True
        self._comp = self._fmu.component
        # fmpy's own ctypes functions, with the types fmpy declared for them
        self._fn = {}
        for name in _FUNCTIONS:
            f = getattr(self._fmu.dll, name)
            if f.argtypes is None:  # pragma: no cover - an fmpy that loads lazily
                raise FMUError(f"fmpy did not declare the types of {name}")
            self._fn[name] = f

    # ---- the C layer: one status check for every call -------------------
    def _call(self, fname: str, *args) -> int:
        """``fname(component, *args)``; a status above fmi2Warning raises
        :class:`FMUError` naming the call (and the time of a ``fmi2DoStep``) with
        the FMU's last error message."""
        status = self._fn[fname](self._comp, *args)
        if status > _WARNING:
            what = f"{fname} at t = {args[0]:.6g}" if fname == "fmi2DoStep" else fname
            raise self._fail(what, status)
        return status

    # ---- logging and errors ---------------------------------------------
    def _log(self, env, instance, status, category, message) -> None:
        self.messages.append((_STATUS[status] if 0 <= status < 6 else str(status),
                              (category or b"").decode(), (message or b"").decode()))

    def _last_error(self) -> str:
        errors = [m for s, _, m in self.messages if s in ("error", "fatal")]
        return errors[-1] if errors else "no message from the FMU"

    def _fail(self, what: str, status: int) -> FMUError:
        return FMUError(f"{what} failed ({_STATUS[status] if 0 <= status < 6 else status}): "
                        f"{self._last_error()}")

    @property
    def warnings(self) -> list[str]:
        """The FMU's warning messages so far, in order, each once."""
        return list(dict.fromkeys(m for s, _, m in self.messages if s == "warning"))

    # ---- names ----------------------------------------------------------
    def variable(self, name: str):
        try:
            return self.model.vars[name]
        except KeyError:
            close = difflib.get_close_matches(name, self.model.vars, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise KeyError(f"{self.model.identifier} has no variable {name!r}{hint}") from None

    def real_vr(self, name: str) -> int:
        v = self.variable(name)
        if v.type != "Real":
            raise TypeError(f"{name} is a {v.type}, not a Real")
        return v.valueReference

    @property
    def parameter_names(self) -> list[str]:
        return [v.name for v in self.model.md.modelVariables if v.causality == "parameter"]

    # ---- setup ----------------------------------------------------------
    def set_values(self, values: Mapping[str, float]) -> None:
        """Set variables by name (Reals and Integers), checked by the FMU; a
        refused value raises ``ValueError`` with the FMU's message."""
        for name, value in values.items():
            v = self.variable(name)
            vr = (ctypes.c_uint * 1)(v.valueReference)
            if v.type == "Integer":
                if not math.isfinite(float(value)) or float(value) != int(value):
                    raise ValueError(f"{name} must be an integer, got {value}")
                fname, buf = "fmi2SetInteger", (ctypes.c_int * 1)(int(value))
            elif v.type == "Real":
                fname, buf = "fmi2SetReal", (ctypes.c_double * 1)(float(value))
            else:
                raise TypeError(f"{name}: unsupported type {v.type}")
            try:
                self._call(fname, vr, 1, buf)
            except FMUError:
                errors = [m for s, _, m in self.messages if s in ("error", "fatal")]
                raise ValueError(errors[-1] if errors else f"{name} = {value} rejected") \
                    from None

    def initialize(self, params: Mapping[str, float] | None = None,
                   start: Mapping[str, float] | None = None, t0: float = 0.0) -> None:
        """Set parameters and start values, then initialise at ``t0``."""
        unknown = [n for n in (params or {}) if self.variable(n).causality != "parameter"]
        if unknown:
            raise KeyError(f"not parameters of {self.model.identifier}: {', '.join(unknown)}")
        self._call("fmi2SetupExperiment", fmi2False, 0.0, t0, fmi2False, 0.0)
        self._call("fmi2EnterInitializationMode")
        self.set_values(params or {})
        self.set_values(start or {})
        self._call("fmi2ExitInitializationMode")
        self._initialized = True
        self.t0 = t0

    def port(self, names: Iterable[str]) -> Port:
        return Port(self, list(names))

    # ---- hot loop -------------------------------------------------------
    def set(self, port: Port) -> None:
        self._call("fmi2SetReal", port._vr, port._n, port._ptr)

    def get(self, port: Port) -> np.ndarray:
        self._call("fmi2GetReal", port._vr, port._n, port._ptr)
        return port.values

    def step(self, t: float, h: float) -> None:
        self._call("fmi2DoStep", t, h, fmi2True)

    def reset(self) -> None:
        """``fmi2Reset``: back to the state right after instantiation (start
        values and parameters at their defaults), to fly again without a new
        instance; the messages of the earlier run are dropped."""
        self._call("fmi2Reset")
        self.messages.clear()
        self._initialized = False

    # ---- teardown -------------------------------------------------------
    def close(self) -> None:
        if self._instantiated:
            if self._initialized:
                try:
                    self._call("fmi2Terminate")
                except FMUError:
                    pass  # an instance in the error state cannot terminate
            self._fmu.freeInstance()
            self._instantiated = False

    def __enter__(self) -> "CoSimulation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
