"""Drive the project's FMUs through fmpy's low-level API, here or in a spawned process.

* :class:`FmuFile` (an FMU extracted once, its variables by name) opens
  :class:`FmuRun` instances (set and get by name, the fixed-step clock
  ``t = t0 + k h``, the instance's log messages).
* Named case functions with picklable arguments and plain results
  (:func:`run_cases`, :func:`refuse_parameter_values`, ...) that
  :func:`in_subprocess` runs in a spawned Python process: a crash of the FMU
  (a segmentation fault) then fails the calling test with a message instead of
  killing pytest.  The fixtures that build and extract the FMUs are in
  ``conftest.py``; this module imports only fmpy and numpy, so a child process
  starts fast.

No test code lives in strings: every case is a function here, by name.
"""
from __future__ import annotations

import ctypes
import math
import multiprocessing
import re
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path

PLANT_ID = "QuadrotorPlant"
QUADROTOR_ID = "Quadrotor"
#: fmi2Status codes
FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR = 0, 1, 2, 3


# ---------------------------------------------------------------- instances
def make_logger():
    """``(callbacks, messages)``: fmi2CallbackFunctions whose logger appends
    ``(status, category, message)`` to ``messages``.

    The FMU's logger is variadic, which ctypes cannot receive; fmpy's native
    ``addLoggerProxy`` formats the message first (as fmpy.simulate_fmu does).
    """
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    messages: list[tuple[int, str, str]] = []

    def log(env, instance_name, status, category, message):
        messages.append((int(status), (category or b"").decode(), (message or b"").decode()))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(cb))
    return cb, messages


def call_status(fn, *args, **kw) -> int:
    """The fmi2Status of an fmpy call (fmpy raises above fmi2Warning)."""
    from fmpy.fmi1 import FMICallException
    try:
        fn(*args, **kw)
        return FMI2_OK
    except FMICallException as exc:
        return exc.status


@dataclass
class FmuRun:
    """One instantiated FMU: the fmpy object, its log and its clock.

    ``step(h)`` calls ``doStep(t, h)`` with ``t = t0 + k h`` computed here, the
    same fixed-step clock the FMU keeps.
    """

    fmu: object
    file: "FmuFile"
    messages: list
    callbacks: object
    t0: float = 0.0
    k: int = 0
    h: float = 0.0
    _buf: dict = field(default_factory=dict)

    @property
    def time(self) -> float:
        return self.t0 + self.k * self.h if self.k else self.t0

    def set(self, **values) -> None:
        """Set variables by name (Integer parameters with setInteger)."""
        reals = {n: v for n, v in values.items() if self.file.types[n] != "Integer"}
        ints = {n: v for n, v in values.items() if self.file.types[n] == "Integer"}
        if reals:
            self.fmu.setReal([self.file.vr[n] for n in reals], [float(v) for v in reals.values()])
        if ints:
            self.fmu.setInteger([self.file.vr[n] for n in ints], [int(v) for v in ints.values()])

    def get(self, names) -> list[float]:
        """Values of Real variables by name (fast path: preallocated buffers)."""
        key = tuple(names)
        if key not in self._buf:
            vrs = (ctypes.c_uint * len(key))(*[self.file.vr[n] for n in key])
            self._buf[key] = (vrs, (ctypes.c_double * len(key))())
        vrs, out = self._buf[key]
        self.fmu.fmi2GetReal(self.fmu.component, vrs, len(key), out)
        return list(out)

    def value(self, name: str) -> float:
        """One variable by name, Real or Integer."""
        if self.file.types[name] == "Integer":
            return float(self.fmu.getInteger([self.file.vr[name]])[0])
        return self.get([name])[0]

    def states(self) -> list[float]:
        return self.get(self.file.states)

    def step(self, h: float) -> None:
        if self.k and h != self.h:  # a new run of equal steps starts here
            self.t0, self.k = self.time, 0
        t = self.time
        self.h = h
        self.fmu.fmi2DoStep(self.fmu.component, t, h, 1)
        self.k += 1

    def errors(self) -> list[str]:
        return [m for s, _, m in self.messages if s >= FMI2_ERROR]

    def warnings(self) -> list[str]:
        return [m for s, _, m in self.messages if s == FMI2_WARNING]

    def close(self) -> None:
        """Terminate (when allowed) and free the instance."""
        from fmpy.fmi1 import FMICallException
        try:
            self.fmu.terminate()
        except FMICallException:  # e.g. in the Error state terminate is illegal
            pass
        self.fmu.freeInstance()


@dataclass
class FmuFile:
    """A built FMU, extracted once, with name lookups.

    ``states`` are the continuous states (the ModelStructure's derivatives for
    the plant; the outputs with ``initial="exact"`` of the Co-Simulation-only
    Quadrotor), ``outputs`` every output and ``parameters`` every parameter,
    in model order."""

    path: Path
    md: object
    unzipdir: Path

    @property
    def identifier(self) -> str:
        return self.md.coSimulation.modelIdentifier

    @property
    def source_files(self) -> list[str]:
        """The C files of sources/ that a tool compiles (SourceFiles)."""
        return [f for b in self.md.buildConfigurations for s in b.sourceFileSets
                for f in s.sourceFiles]

    def __post_init__(self) -> None:
        mv = self.md.modelVariables
        self.vr = {v.name: v.valueReference for v in mv}
        self.types = {v.name: v.type for v in mv}
        self.variables = {v.name: v for v in mv}
        if self.md.derivatives:
            self.states = [d.variable.derivative.name for d in self.md.derivatives]
            self.derivatives = [d.variable.name for d in self.md.derivatives]
        else:
            self.states = [v.name for v in mv if v.causality == "output" and v.initial == "exact"]
            self.derivatives = []
        self.inputs = [v.name for v in mv if v.causality == "input"]
        self.outputs = [v.name for v in mv if v.causality == "output"]
        self.parameters = [v.name for v in mv if v.causality == "parameter"]

    def open(self, kind: str = "CS", name: str = "inst", *, start_time: float = 0.0,
             initialize: bool = True, logging_on: bool = False, unzipdir=None,
             **values) -> FmuRun:
        """Instantiate (``kind`` "CS" or "ME"), set ``values`` by name, set up the
        experiment at ``start_time`` and (with ``initialize``) initialise; a
        Model Exchange instance then enters Continuous-Time Mode."""
        from fmpy.fmi2 import FMU2Model, FMU2Slave
        if kind == "ME" and self.md.modelExchange is None:
            raise ValueError(f"{self.identifier} is Co-Simulation only, not {kind!r}")
        cls = FMU2Slave if kind == "CS" else FMU2Model
        fmu = cls(guid=self.md.guid, unzipDirectory=str(unzipdir or self.unzipdir),
                  modelIdentifier=self.identifier, instanceName=name)
        cb, messages = make_logger()
        fmu.instantiate(callbacks=cb, loggingOn=logging_on)
        run = FmuRun(fmu, self, messages, cb, t0=start_time)
        run.set(**values)
        if initialize:
            fmu.setupExperiment(startTime=start_time)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            if kind == "ME":
                fmu.newDiscreteStates()
                fmu.enterContinuousTimeMode()
        return run


def load(path, unzipdir) -> FmuFile:
    """:class:`FmuFile` for an FMU already extracted to ``unzipdir``."""
    from fmpy import read_model_description
    return FmuFile(Path(path), read_model_description(str(path)), Path(unzipdir))


# ---------------------------------------------------------------- subprocesses
def in_subprocess(fn, *args, timeout: float = 600.0):
    """``fn(*args)`` in a spawned Python process; a crash of that process raises
    ``RuntimeError`` (the calling test fails) instead of taking pytest down."""
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        try:
            return pool.submit(fn, *args).result(timeout=timeout)
        except BrokenProcessPool:
            raise RuntimeError(f"the process running {fn.__name__} died (the FMU crashed)") \
                from None


def in_subprocesses(fn, arg_lists, timeout: float = 900.0) -> list:
    """``[fn(*args) for args in arg_lists]``, each in a spawned process, two at a
    time; a crash raises ``RuntimeError`` naming the batch."""
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        futures = [pool.submit(fn, *args) for args in arg_lists]
        out = []
        for i, f in enumerate(futures):
            try:
                out.append(f.result(timeout=timeout))
            except BrokenProcessPool:
                raise RuntimeError(f"the process running {fn.__name__} (batch {i}) died "
                                   "(the FMU crashed)") from None
        return out


def names_variable(messages: list[str], name: str) -> bool:
    """True when one of ``messages`` names ``name`` as a whole word."""
    return any(re.search(rf"(?<![\w.]){re.escape(name)}(?![\w])", m) for m in messages)


# ---------------------------------------------------------------- bad input
# Each case takes the FmuFile and fills a dict: "status" (of the refused
# call), "errors" (the instance's logged errors), "names" (what a message must
# name: a variable, or "<state>" for any state) and optionally "kept"/"want"
# (a value that must not have changed) or "again" (a later call's status).
def _refused_value(f: FmuFile, name: str, value, stage: str) -> dict:
    """Set ``name`` to ``value`` in ``stage`` ("instantiated", "initialised")."""
    integer = f.types[name] == "Integer"
    run = f.open(initialize=stage != "instantiated")
    try:
        before = run.value(name) if stage != "instantiated" else None
        if integer:
            status = call_status(run.fmu.setInteger, [f.vr[name]], [int(value)])
        else:
            status = call_status(run.fmu.setReal, [f.vr[name]], [float(value)])
        # the refusal leaves the instance in its error state, where values can
        # still be read (FMI 2.0: for debugging); the refused value was not stored
        kept = run.value(name)
        return {"status": status, "errors": run.errors(), "names": name, "kept": kept,
                "want": before}
    finally:
        run.close()


def case_unknown_value_reference(f: FmuFile) -> dict:
    run = f.open("CS", initialize=False)
    out = {"status": call_status(run.fmu.setReal, [9999], [1.0]), "names": "9999"}
    out["errors"] = run.errors()
    run.close()
    return out


def case_input_not_finite(f: FmuFile, name: str, value: float) -> dict:
    run = f.open("CS")
    run.set(**{name: 0.25})
    out = {"status": call_status(run.set, **{name: value}), "names": name,
           "kept": run.get([name])[0], "want": 0.25, "errors": run.errors()}
    run.close()
    return out


def case_parameter_after_initialisation(f: FmuFile, name: str, value) -> dict:
    return _refused_value(f, name, value, "initialised")


def case_step_to_nonfinite(f: FmuFile) -> dict:
    """A finite, accepted input whose torque makes the state overflow."""
    run = f.open("CS", use_motor_limits=0, omega_2=1.0)
    for _ in range(10):
        run.step(1e-3)
    last = run.states()
    run.set(F_1=1e300)
    out = {"status": call_status(run.step, 1e-3), "again": call_status(run.step, 1e-3),
           "after": run.states(), "last": last, "names": "<state>"}
    out["errors"] = run.errors()
    run.close()
    return out


def case_step_from_huge_rate(f: FmuFile) -> dict:
    run = f.open("CS", omega_1=1e200)
    last = run.states()
    out = {"status": call_status(run.step, 1e-3), "again": call_status(run.step, 1e-3),
           "after": run.states(), "last": last, "names": "<state>"}
    out["errors"] = run.errors()
    run.close()
    return out


def case_step_at_wrong_time(f: FmuFile, t: float = 0.5) -> dict:
    run = f.open("CS")
    run.step(1e-3)
    out = {"status": call_status(run.fmu.doStep, t, 1e-3),
           "names": "currentCommunicationPoint", "errors": run.errors()}
    run.close()
    return out


def case_derivative_wrt_parameter(f: FmuFile) -> dict:
    run = f.open("ME")
    out = {"status": call_status(run.fmu.getDirectionalDerivative, [f.vr["der(v_z)"]],
                                 [f.vr["m"]], [1.0]), "names": "m", "errors": run.errors()}
    run.close()
    return out


#: case name -> (function, extra arguments); the bad input of both FMUs, one list
def plant_cases() -> dict:
    return {
        "unknown value reference": (case_unknown_value_reference, ()),
        "F_1 = nan": (case_input_not_finite, ("F_1", math.nan)),
        "F_1 = inf": (case_input_not_finite, ("F_1", math.inf)),
        "m after initialisation": (case_parameter_after_initialisation, ("m", 1.0)),
        "n_substeps after initialisation": (case_parameter_after_initialisation,
                                            ("n_substeps", 2)),
        "doStep to a non-finite state": (case_step_to_nonfinite, ()),
        "doStep from omega = 1e200": (case_step_from_huge_rate, ()),
        "doStep at the wrong time": (case_step_at_wrong_time, ()),
        "directional derivative w.r.t. a parameter": (case_derivative_wrt_parameter, ()),
    }


def quadrotor_cases() -> dict:
    return {
        "unknown value reference": (case_unknown_value_reference, ()),
        "sigma_hat_1 = nan": (case_input_not_finite, ("sigma_hat_1", math.nan)),
        "p_d_z = inf": (case_input_not_finite, ("p_d_z", math.inf)),
        "K_r after initialisation": (case_parameter_after_initialisation, ("K_r", 4.0)),
        "doStep at the wrong time": (case_step_at_wrong_time, ()),
    }


_CASE_LISTS = {"plant": plant_cases, "quadrotor": quadrotor_cases}


def run_cases(path: str, unzipdir: str, which: str) -> dict:
    """Every case of ``which`` ("plant", "quadrotor") on one extracted FMU, in
    this process (call it through :func:`in_subprocess`)."""
    f = load(path, unzipdir)
    return {name: fn(f, *args) for name, (fn, args) in _CASE_LISTS[which]().items()}


def refuse_parameter_values(path: str, unzipdir: str, cases: list) -> list[dict]:
    """``cases``: ``(name, value)`` pairs; each set on a fresh instance before
    initialisation.  Returns the status, the logged errors and the value read
    back (which must be the default: nothing refused is stored)."""
    f = load(path, unzipdir)
    return [_refused_value(f, name, value, "instantiated") for name, value in cases]


# ---------------------------------------------------------------- raw C API
def _signatures() -> dict:
    """name -> (restype, argtypes) of every FMI 2.0 function (fmi2FunctionTypes.h)."""
    from ctypes import (POINTER, c_char, c_char_p, c_double, c_int, c_size_t, c_uint,
                        c_void_p)
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2EventInfo
    C, VR, D, I, S = c_void_p, POINTER(c_uint), POINTER(c_double), POINTER(c_int), c_size_t
    st = c_int
    get_set = {f"fmi2{op}{t}": (st, [C, VR, S, arr]) for op in ("Get", "Set")
               for t, arr in (("Real", D), ("Integer", I), ("Boolean", I),
                              ("String", POINTER(c_char_p)))}
    return {
        "fmi2GetTypesPlatform": (c_char_p, []), "fmi2GetVersion": (c_char_p, []),
        "fmi2SetDebugLogging": (st, [C, c_int, S, POINTER(c_char_p)]),
        "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p,
                                       POINTER(fmi2CallbackFunctions), c_int, c_int]),
        "fmi2FreeInstance": (None, [C]),
        "fmi2SetupExperiment": (st, [C, c_int, c_double, c_double, c_int, c_double]),
        "fmi2EnterInitializationMode": (st, [C]), "fmi2ExitInitializationMode": (st, [C]),
        "fmi2Terminate": (st, [C]), "fmi2Reset": (st, [C]),
        **get_set,
        "fmi2GetFMUstate": (st, [C, POINTER(c_void_p)]), "fmi2SetFMUstate": (st, [C, c_void_p]),
        "fmi2FreeFMUstate": (st, [C, POINTER(c_void_p)]),
        "fmi2SerializedFMUstateSize": (st, [C, c_void_p, POINTER(c_size_t)]),
        "fmi2SerializeFMUstate": (st, [C, c_void_p, POINTER(c_char), S]),
        "fmi2DeSerializeFMUstate": (st, [C, POINTER(c_char), S, POINTER(c_void_p)]),
        "fmi2GetDirectionalDerivative": (st, [C, VR, S, VR, S, D, D]),
        "fmi2EnterEventMode": (st, [C]),
        "fmi2NewDiscreteStates": (st, [C, POINTER(fmi2EventInfo)]),
        "fmi2EnterContinuousTimeMode": (st, [C]),
        "fmi2CompletedIntegratorStep": (st, [C, c_int, I, I]),
        "fmi2SetTime": (st, [C, c_double]),
        "fmi2SetContinuousStates": (st, [C, D, S]),
        "fmi2GetDerivatives": (st, [C, D, S]), "fmi2GetEventIndicators": (st, [C, D, S]),
        "fmi2GetContinuousStates": (st, [C, D, S]),
        "fmi2GetNominalsOfContinuousStates": (st, [C, D, S]),
        "fmi2SetRealInputDerivatives": (st, [C, VR, S, I, D]),
        "fmi2GetRealOutputDerivatives": (st, [C, VR, S, I, D]),
        "fmi2DoStep": (st, [C, c_double, c_double, c_int]), "fmi2CancelStep": (st, [C]),
        "fmi2GetStatus": (st, [C, c_int, I]), "fmi2GetRealStatus": (st, [C, c_int, D]),
        "fmi2GetIntegerStatus": (st, [C, c_int, I]),
        "fmi2GetBooleanStatus": (st, [C, c_int, I]),
        "fmi2GetStringStatus": (st, [C, c_int, POINTER(c_char_p)]),
    }


class Fmi2Api:
    """Every fmi2 function of a shared library through ctypes, unchecked: a call
    returns the raw status (or pointer).  ``prefix`` is FMI2_FUNCTION_PREFIX of
    a library built from sources with it."""

    def __init__(self, library, prefix: str = "") -> None:
        self.lib = library if isinstance(library, ctypes.CDLL) else ctypes.CDLL(str(library))
        for name, (restype, argtypes) in _signatures().items():
            fn = getattr(self.lib, prefix + name)
            fn.restype = restype
            fn.argtypes = argtypes
            setattr(self, name, fn)

    def instantiate(self, f: FmuFile, kind: str = "CS", name: str = "raw",
                    logging_on: bool = False):
        """``(component, messages, callbacks)``; keep the callbacks alive."""
        cb, messages = make_logger()
        c = self.fmi2Instantiate(name.encode(), 0 if kind == "ME" else 1, f.md.guid.encode(),
                                 b"", ctypes.byref(cb), 0, int(logging_on))
        return c, messages, cb


def binary(f: FmuFile) -> Path:
    """The extracted FMU's shared library for this platform."""
    from fmpy import platform, sharedLibraryExtension
    return f.unzipdir / "binaries" / platform / (f.identifier + sharedLibraryExtension)


# ---------------------------------------------------------------- NULL arguments
def _raw_instance(api: Fmi2Api, f: FmuFile, kind: str, stage: str):
    """A raw instance in ``stage``: "instantiated", "init" (Initialization Mode),
    "ready" (Event Mode for ME, StepComplete for CS) or "ct" (ME Continuous-Time)."""
    c, messages, cb = api.instantiate(f, kind)
    if stage == "instantiated":
        return c, messages, cb
    assert api.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == FMI2_OK
    assert api.fmi2EnterInitializationMode(c) == FMI2_OK
    if stage == "init":
        return c, messages, cb
    assert api.fmi2ExitInitializationMode(c) <= FMI2_WARNING
    if stage == "ct":
        assert api.fmi2EnterContinuousTimeMode(c) == FMI2_OK
    return c, messages, cb


def null_cases(kind: str) -> dict:
    """name -> (stage, function name, arguments after the component); ``None``
    marks the NULL pointer, "buf" a valid buffer, "vr0" a valid reference."""
    nx = "NX"
    cases = {}
    for t in ("Real", "Integer", "Boolean", "String"):
        stage = "ready" if t in ("Real", "Integer") else "init"
        cases[f"fmi2Get{t}: vr NULL"] = (stage, f"fmi2Get{t}", (None, 1, "buf"))
        cases[f"fmi2Get{t}: value NULL"] = (stage, f"fmi2Get{t}", ("vr0", 1, None))
        cases[f"fmi2Set{t}: vr NULL"] = ("init", f"fmi2Set{t}", (None, 1, "buf"))
        cases[f"fmi2Set{t}: value NULL"] = ("init", f"fmi2Set{t}", ("vr0", 1, None))
    cases["fmi2SetDebugLogging: categories NULL"] = ("ready", "fmi2SetDebugLogging",
                                                     (1, 2, None))
    if kind == "ME":
        cases.update({
            "fmi2NewDiscreteStates: eventInfo NULL": ("ready", "fmi2NewDiscreteStates", (None,)),
            "fmi2CompletedIntegratorStep: enterEventMode NULL": (
                "ct", "fmi2CompletedIntegratorStep", (1, None, "int")),
            "fmi2CompletedIntegratorStep: terminateSimulation NULL": (
                "ct", "fmi2CompletedIntegratorStep", (1, "int", None)),
            "fmi2SetContinuousStates: x NULL": ("ct", "fmi2SetContinuousStates", (None, nx)),
            "fmi2GetContinuousStates: x NULL": ("ct", "fmi2GetContinuousStates", (None, nx)),
            "fmi2GetDerivatives: derivatives NULL": ("ct", "fmi2GetDerivatives", (None, nx)),
            "fmi2GetNominalsOfContinuousStates: x_nominal NULL": (
                "instantiated", "fmi2GetNominalsOfContinuousStates", (None, nx)),
            "fmi2GetEventIndicators: eventIndicators NULL": (
                "ct", "fmi2GetEventIndicators", (None, 1)),
            "fmi2GetDirectionalDerivative: dvUnknown NULL": (
                "ct", "fmi2GetDirectionalDerivative", ("der0", 1, "vr0", 1, "buf", None)),
            "fmi2GetDirectionalDerivative: vKnown_ref NULL": (
                "ct", "fmi2GetDirectionalDerivative", ("der0", 1, None, 1, "buf", "buf")),
        })
    else:
        cases.update({
            f"fmi2Get{t}Status: value NULL": ("ready", f"fmi2Get{t}Status", (k, None))
            for t, k in (("", 0), ("Real", 2), ("Integer", 2), ("Boolean", 3), ("String", 1))})
    return cases


def run_null_cases(path: str, unzipdir: str, kind: str) -> dict:
    """Each case of :func:`null_cases` on a fresh raw instance: (status, errors)."""
    f = load(path, unzipdir)
    api = Fmi2Api(binary(f))
    out = {}
    nx = len(f.states)
    der0 = f.vr[f.derivatives[0]] if f.derivatives else 0
    for name, (stage, fn, args) in null_cases(kind).items():
        c, messages, cb = _raw_instance(api, f, kind, stage)
        buffers = {"buf": (ctypes.c_double * 16)(), "int": ctypes.c_int(),
                   "vr0": (ctypes.c_uint * 1)(0), "der0": (ctypes.c_uint * 1)(der0)}
        call = []
        for a in args:
            if a == "NX":
                call.append(nx)
            elif isinstance(a, str):
                b = buffers[a]
                if fn.startswith(("fmi2GetInteger", "fmi2SetInteger", "fmi2GetBoolean",
                                  "fmi2SetBoolean")) and a == "buf":
                    b = (ctypes.c_int * 16)()
                elif fn.endswith("String") and a == "buf":
                    b = (ctypes.c_char_p * 16)()
                call.append(ctypes.byref(b) if a == "int" else b)
            else:
                call.append(a)
        status = getattr(api, fn)(c, *call)
        out[name] = (status, [m for s, _, m in messages if s >= FMI2_ERROR])
        api.fmi2FreeInstance(c)
        del cb
    return out


def sample_outputs(path: str, unzipdir: str, jobs: list) -> list[dict]:
    """For each ``(params, start, inputs)`` of ``jobs``: a fresh Co-Simulation
    instance with those parameters and start values, initialised, the inputs set,
    and every Real output read (the controller's sample at t = 0), by name."""
    f = load(path, unzipdir)
    out = []
    for params, start, inputs in jobs:
        run = f.open(**params, **start)
        run.set(**inputs)
        reals = [n for n in f.outputs if f.types[n] == "Real"]
        out.append(dict(zip(reals, run.get(reals))))
        run.close()
    return out
