"""The FMI layer: the standard's headers, the prefixed link of both source FMUs,
log categories, the state machine's rules that the fuzzer (test_fmi_fuzz.py)
cannot see by status alone, outputs at a communication point, the step-size
bound of the sampled controller, and rebuilds by content hash.
"""
from __future__ import annotations

import ctypes
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fmu_harness
from fmu_harness import FMI2_ERROR, FMI2_OK, FMI2_WARNING
from mrpquad import codegen
from mrpquad.codegen import build, generate
from mrpquad.model import closed_loop, controller, params, plant, registry

STATES = [s.name for s in plant.STATES]
MOTORS = [s.name for s in plant.MOTORS]
DISTURBANCES = [s.name for s in plant.DISTURBANCES]
CONTROL_OUT = [s.name for s in closed_loop.OUTPUTS]
INPUTS = [s.name for s in closed_loop.INPUTS]
PAPER_X0 = dict(zip(STATES, [2, 2, 8, 0, 0, 0, 0, 1, 0, 0, 2 * math.pi, 0, 0, 0, 0, 0]))
DEFAULTS = params.defaults()


# ============================================================ the standard's headers
def _declarations(text: str) -> tuple[set, set]:
    """(typedef lines, FMI2_Export declarations) of a header, comments and
    whitespace removed."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"\s+", " ", text)
    typedefs = set(re.findall(r"typedef [^;]+;", text))
    exports = set(re.findall(r"FMI2_Export (\w+TYPE \w+);", text))
    return typedefs, exports


def test_vendored_headers_declare_what_fmpy_ships():
    """codegen/c/fmi2/ holds the FMI 2.0.5 headers; they declare the same types and
    functions as the copies in fmpy's c-code/ (whose fmi2Functions.h fmpy edited to
    ignore FMI2_FUNCTION_PREFIX, hence the copy), and they honour the prefix."""
    import fmpy
    ours_dir = codegen.C_DIR / "fmi2"
    theirs_dir = Path(fmpy.__file__).parent / "c-code"
    for name in ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"):
        ours = (ours_dir / name).read_text()
        theirs = (theirs_dir / name).read_text()
        t_ours, e_ours = _declarations(ours)
        t_theirs, e_theirs = _declarations(theirs)
        # the 2.0.1 and 2.0.5 headers name the byte-array arguments differently

        def norm(typedefs):
            return {re.sub(r"fmi2Byte \w+\[\]", "fmi2Byte[]", t) for t in typedefs}
        assert norm(t_ours) == norm(t_theirs), name
        assert e_ours == e_theirs, name
        assert "2-Clause BSD" in ours and "Modelica Association" in ours
    assert len(_declarations((ours_dir / "fmi2Functions.h").read_text())[1]) == 44
    text = (ours_dir / "fmi2Functions.h").read_text()
    assert "FMI2_FUNCTION_PREFIX" in text and "fmi2PasteB(FMI2_ACTUAL_FUNCTION_PREFIX" in text
    assert not (codegen.C_DIR / "fmi2.h").exists()  # no hand-typed header


# ============================================================ prefixed link
def _nm_defined(lib: Path) -> list[str]:
    r = subprocess.run(["nm", "-g", "--defined-only", str(lib)], capture_output=True,
                       text=True, check=True)
    return [line.split()[-1] for line in r.stdout.splitlines() if line.strip()]


def test_binaries_export_only_the_fmi2_functions(plant_fmu, quadrotor_fmu):
    if shutil.which("nm") is None:
        pytest.fail("nm (binutils) is needed to list a binary's symbols")
    for f in (plant_fmu, quadrotor_fmu):
        names = set(_nm_defined(fmu_harness.binary(f)))
        assert len(names) == 44 and all(n.startswith("fmi2") for n in names), \
            sorted(names)[:10]


def _link_both(fmus, out: Path, extra_flags=()) -> Path:
    """Compile the sources/ of every FMU with FMI2_FUNCTION_PREFIX=<id>_ and link
    all objects into one shared library, as a tool that embeds source FMUs does."""
    cc = build.compiler()
    objs = []
    for f in fmus:
        src = f.unzipdir / "sources"
        for name in f.source_files:
            obj = out / f"{f.identifier}__{Path(name).stem}.o"
            subprocess.run([cc, *build.STRICT, *extra_flags,
                            f"-DFMI2_FUNCTION_PREFIX={f.identifier}_", f"-I{src}", "-c",
                            str(src / name), "-o", str(obj)], check=True,
                           capture_output=True, text=True)
            objs.append(str(obj))
    lib = out / ("both" + __import__("fmpy").sharedLibraryExtension)
    r = subprocess.run([cc, "-shared", *extra_flags, "-o", str(lib), *objs, "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr  # a duplicate symbol fails here
    return lib


def _paper_steps(api, f, c, n_steps: int, plant: bool):
    """Initialise at the paper's start and take n_steps of 1 ms; the states after."""
    vr = (ctypes.c_uint * len(STATES))(*[f.vr[n] for n in STATES])
    x0 = (ctypes.c_double * len(STATES))(*PAPER_X0.values())
    assert api.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == FMI2_OK
    assert api.fmi2EnterInitializationMode(c) == FMI2_OK
    assert api.fmi2SetReal(c, vr, len(STATES), x0) == FMI2_OK
    if plant:
        F = (ctypes.c_double * 4)(1.0, 1.3, 0.9, 1.2)
        vrF = (ctypes.c_uint * 4)(*[f.vr[n] for n in MOTORS])
        assert api.fmi2SetReal(c, vrF, 4, F) == FMI2_OK
    assert api.fmi2ExitInitializationMode(c) == FMI2_OK
    for k in range(n_steps):
        assert api.fmi2DoStep(c, k * 1e-3, 1e-3, 1) == FMI2_OK
    out = (ctypes.c_double * len(STATES))()
    assert api.fmi2GetReal(c, vr, len(STATES), out) == FMI2_OK
    return list(out)


def test_both_source_fmus_compile_with_the_prefix_and_link_into_one_library(
        plant_fmu, quadrotor_fmu, tmp_path, record_property):
    """The sources/ of both FMUs, compiled with -DFMI2_FUNCTION_PREFIX=<modelIdentifier>_
    and linked into one shared library: no symbol clashes (every global symbol
    carries a model identifier), and through ctypes each FMU, called by its
    prefixed names, steps exactly as its own binary does."""
    lib = _link_both([plant_fmu, quadrotor_fmu], tmp_path)
    names = _nm_defined(lib) if shutil.which("nm") else []
    assert all(n.startswith(("QuadrotorPlant_", "Quadrotor_")) for n in names), \
        [n for n in names if not n.startswith(("QuadrotorPlant_", "Quadrotor_"))][:10]
    both = ctypes.CDLL(str(lib))
    results = {}
    for f, prefix, is_plant in ((plant_fmu, "QuadrotorPlant_", True),
                                (quadrotor_fmu, "Quadrotor_", False)):
        api = fmu_harness.Fmi2Api(both, prefix)
        c, messages, cb = api.instantiate(f)
        assert c, messages
        linked = _paper_steps(api, f, c, 200, is_plant)
        api.fmi2FreeInstance(c)
        own = fmu_harness.Fmi2Api(fmu_harness.binary(f))
        c, messages, cb = own.instantiate(f)
        shipped = _paper_steps(own, f, c, 200, is_plant)
        own.fmi2FreeInstance(c)
        results[f.identifier] = (linked, shipped)
        assert np.all(np.isfinite(linked)) and np.abs(np.subtract(linked, list(PAPER_X0.values()))
                                                      ).max() > 0.1
        assert linked == shipped, f.identifier  # bit for bit
    print(f"\nprefixed link: one library, {len(names)} global symbols "
          f"(QuadrotorPlant_fmi2Instantiate and Quadrotor_fmi2Instantiate among them); "
          "200 steps of each FMU bit for bit equal to its own binary")
    assert {"QuadrotorPlant_fmi2Instantiate", "Quadrotor_fmi2Instantiate"} <= set(names) \
        or not names


# ============================================================ log categories
LOG_CALL = re.compile(r"fmu_log\(\s*[^,]+,\s*(LOG_[A-Z_]+)")


@pytest.mark.parametrize("identifier", ["QuadrotorPlant", "Quadrotor"])
def test_every_category_the_code_logs_under_is_declared(identifier, plant_fmu, quadrotor_fmu):
    f = plant_fmu if identifier == "QuadrotorPlant" else quadrotor_fmu
    src = f.unzipdir / "sources"
    used = set()
    for name in f.source_files:
        used |= set(LOG_CALL.findall((src / name).read_text()))
    declared = {generate._c_enum(c.name): c.name for c in f.md.logCategories}
    assert used and used <= set(declared), used - set(declared)
    # and config.h's enum is that list
    config = (src / "config.h").read_text()
    assert re.findall(r"^\s+(LOG_[A-Z_]+), /\*", config, re.M) == list(declared)
    assert "logStatusWarning" in declared.values()  # the Eq 50 and step-bound warnings


def test_set_debug_logging_honours_categories(plant_fmu):
    """loggingOn at instantiation switches the debug categories (logEvents); the
    status categories are on; fmi2SetDebugLogging switches the categories named,
    or all with nCategories = 0; an unknown name is an error naming it."""
    from fmpy.fmi1 import FMICallException

    def shadow_switch(run):  # a step event: |sigma| > 1 after a state update
        run.set(sigma_2=1.2)
        run.fmu.enterEventMode()
        run.fmu.newDiscreteStates()
        run.fmu.enterContinuousTimeMode()

    def events(run):
        return [m for s, c, m in run.messages if c == "logEvents"]

    run = plant_fmu.open("ME", logging_on=False)
    shadow_switch(run)
    assert events(run) == []
    run.fmu.setDebugLogging(True, ["logEvents"])
    shadow_switch(run)
    assert len(events(run)) == 1 and "shadow" in events(run)[0]
    run.fmu.setDebugLogging(False, ["logStatusError"])
    with pytest.raises(FMICallException):
        run.fmu.setTime(math.nan)  # refused, but silently: logStatusError is off
    assert run.errors() == []
    run.close()

    run = plant_fmu.open("ME", logging_on=True)
    shadow_switch(run)
    assert len(events(run)) == 1
    run.fmu.setDebugLogging(False, [])  # nCategories = 0: every category
    shadow_switch(run)
    with pytest.raises(FMICallException):
        run.fmu.setTime(math.inf)
    assert len(events(run)) == 1 and run.errors() == []
    run.close()

    run = plant_fmu.open("CS")
    with pytest.raises(FMICallException):
        run.fmu.setDebugLogging(True, ["logEvents", "logEverything"])
    assert any('"logEverything"' in m and "LogCategories" in m for m in run.errors())
    run.close()


# ============================================================ NULL pointers
@pytest.fixture(scope="module")
def null_results(plant_fmu, quadrotor_fmu):
    """Every NULL case of fmu_harness.null_cases in spawned processes (on main's
    FMUs several of them crashed)."""
    jobs = [(str(plant_fmu.path), str(plant_fmu.unzipdir), "ME"),
            (str(plant_fmu.path), str(plant_fmu.unzipdir), "CS"),
            (str(quadrotor_fmu.path), str(quadrotor_fmu.unzipdir), "CS")]
    res = fmu_harness.in_subprocesses(fmu_harness.run_null_cases, jobs)
    return {(Path(j[0]).stem, j[2]): r for j, r in zip(jobs, res)}


NULL_IDS = ([("QuadrotorPlant", "ME", n) for n in fmu_harness.null_cases("ME")]
            + [("QuadrotorPlant", "CS", n) for n in fmu_harness.null_cases("CS")]
            + [("Quadrotor", "CS", n) for n in fmu_harness.null_cases("CS")])


@pytest.mark.parametrize("identifier, kind, case", NULL_IDS,
                         ids=[f"{i} {k}: {c}" for i, k, c in NULL_IDS])
def test_null_pointer_is_refused_with_a_message(null_results, identifier, kind, case):
    status, errors = null_results[identifier, kind][case]
    assert status == FMI2_ERROR
    arg = case.split(": ")[1].split()[0]
    assert any(arg in m and "NULL" in m for m in errors), errors


# ============================================================ interfaces and states
ME_ONLY = ["fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates",
           "fmi2GetEventIndicators", "fmi2GetDerivatives", "fmi2EnterEventMode",
           "fmi2EnterContinuousTimeMode", "fmi2SetTime", "fmi2SetContinuousStates",
           "fmi2CompletedIntegratorStep", "fmi2NewDiscreteStates"]


@pytest.mark.parametrize("stage", ["instantiated", "init", "ready"])
@pytest.mark.parametrize("which", ["plant", "quadrotor"])
def test_model_exchange_functions_are_refused_on_cosimulation_instances(
        plant_fmu, quadrotor_fmu, which, stage):
    f = plant_fmu if which == "plant" else quadrotor_fmu
    api = fmu_harness.Fmi2Api(fmu_harness.binary(f))
    buf = (ctypes.c_double * 12)()
    flag = ctypes.c_int()
    args = {"fmi2GetContinuousStates": (buf, 12), "fmi2GetNominalsOfContinuousStates": (buf, 12),
            "fmi2GetEventIndicators": (buf, 0), "fmi2GetDerivatives": (buf, 12),
            "fmi2EnterEventMode": (), "fmi2EnterContinuousTimeMode": (), "fmi2SetTime": (0.0,),
            "fmi2SetContinuousStates": (buf, 12),
            "fmi2CompletedIntegratorStep": (1, ctypes.byref(flag), ctypes.byref(flag)),
            "fmi2NewDiscreteStates": (ctypes.byref(__import__("fmpy").fmi2.fmi2EventInfo()),)}
    for fn in ME_ONLY + ["fmi2GetDirectionalDerivative"]:
        c, messages, cb = fmu_harness._raw_instance(api, f, "CS", stage)
        if fn == "fmi2GetDirectionalDerivative":
            vr = (ctypes.c_uint * 1)(0)
            status = api.fmi2GetDirectionalDerivative(c, vr, 1, vr, 1, buf, buf)
            # the state machine refuses it before initialisation, the capability after
            want = ("illegal call sequence" if stage == "instantiated"
                    else "providesDirectionalDerivative = false")
        else:
            status = getattr(api, fn)(c, *args[fn])
            want = "Model Exchange function"
        errors = [m for s, _, m in messages if s >= FMI2_ERROR]
        assert status == FMI2_ERROR, (fn, stage)
        assert any(fn in m and want in m for m in errors), (fn, errors)
        api.fmi2FreeInstance(c)


def test_states_can_be_set_in_event_and_continuous_time_mode(plant_fmu):
    """As CasADi's importer needs (issue 10, 1): fmi2SetReal on the continuous
    states of a Model Exchange instance in Event and Continuous-Time Mode, with the
    same finiteness check; refused on a Co-Simulation instance after initialisation."""
    from fmpy.fmi1 import FMICallException
    run = plant_fmu.open("ME", initialize=False)
    run.fmu.setupExperiment(startTime=0.0)
    run.fmu.enterInitializationMode()
    run.fmu.exitInitializationMode()            # Event Mode
    run.set(p_z=3.0, sigma_2=0.4)
    assert run.get(["p_z"]) == [3.0]
    run.fmu.enterContinuousTimeMode()
    run.set(omega_3=-2.0, F_1=1.5)
    assert run.get(["omega_3", "sigma_2"]) == [-2.0, 0.4]
    # the derivatives follow the states set
    assert run.get(["der(sigma_1)"])[0] != 0.0  # sigma x omega (Eq 7)
    with pytest.raises(FMICallException):
        run.set(sigma_1=math.nan)
    assert any("sigma_1" in m and "not finite" in m for m in run.errors())
    run.close()
    run = plant_fmu.open("CS")
    with pytest.raises(FMICallException):
        run.set(p_z=3.0)
    assert any("p_z" in m and "StepComplete" in m for m in run.errors())
    run.close()


def test_an_error_leaves_the_error_state(quadrotor_fmu):
    """After fmi2Error only the error state's functions remain (fmi2GetXXX for
    debugging, fmi2SetDebugLogging, fmi2Reset, fmi2FreeInstance); fmi2Reset
    brings the instance back to the start."""
    from fmpy.fmi1 import FMICallException
    run = quadrotor_fmu.open(**PAPER_X0)
    run.step(1e-3)
    with pytest.raises(FMICallException):
        run.set(p_d_x=math.nan)
    for call in (lambda: run.step(1e-3), lambda: run.set(p_d_x=1.0), run.fmu.terminate):
        with pytest.raises(FMICallException):
            call()
        assert "illegal call sequence in state Error" in run.errors()[-1]
    assert run.get(["p_z"])[0] > 7.9            # values for debugging
    run.fmu.setDebugLogging(True, [])
    run.fmu.reset()
    run.fmu.setupExperiment(startTime=0.0)
    run.fmu.enterInitializationMode()
    run.fmu.exitInitializationMode()
    assert run.get(["p_z", "phi"]) == [0.0, 0.0]  # the start values again
    run.fmu.freeInstance()


# ============================================================ time
def test_do_step_refuses_non_finite_and_unresolvable_times(plant_fmu):
    for t, h, what in ((0.0, 1e300 * 1e300, "communicationStepSize"),
                       (0.0, -1e-3, "communicationStepSize"),
                       (math.nan, 1e-3, "currentCommunicationPoint")):
        run = plant_fmu.open("CS")
        assert fmu_harness.call_status(run.fmu.doStep, t, h) == FMI2_ERROR
        assert any(what in m for m in run.errors()), run.errors()
        run.close()
    # fmi2DoStep(DBL_MAX, 1e300): the end time is not finite (today's FMU went to inf)
    big = np.finfo(float).max
    run = plant_fmu.open("CS", start_time=big)
    assert fmu_harness.call_status(run.fmu.doStep, big, 1e300) == FMI2_ERROR
    assert any("ends at inf" in m for m in run.errors()), run.errors()
    run.close()
    # a step below the resolution of t is refused instead of not moving the clock
    run = plant_fmu.open("CS", start_time=1e12)
    assert fmu_harness.call_status(run.fmu.doStep, 1e12, 1e-6) == FMI2_ERROR
    assert any("resolves the step" in m for m in run.errors()), run.errors()
    run.close()


@pytest.mark.parametrize("t0", [0.0, 1e6, 3.7e8])
def test_communication_point_is_checked_against_t0_plus_k_h(plant_fmu, t0):
    """The tolerance stays a fraction of h at any t: from t = 1e6 s on a repeated
    or skipped point passed the old 1e-9 (1 + |t|) check."""
    h = 1e-3
    for offset in (0.0, -h, h, 0.5 * h, 0.01 * h):
        run = plant_fmu.open("CS", start_time=t0)
        for _ in range(5):
            run.step(h)  # t = t0 + k h, as the FMU keeps it
        status = fmu_harness.call_status(run.fmu.doStep, run.time + offset, h)
        assert status == (FMI2_OK if offset == 0.0 else FMI2_ERROR), offset
        if offset:
            assert any("currentCommunicationPoint" in m and "t0 + k h" in m
                       for m in run.errors())
        run.close()


def test_no_step_ends_after_the_stop_time(plant_fmu):
    run = plant_fmu.open("CS", initialize=False)
    run.fmu.setupExperiment(startTime=0.0, stopTime=0.0105)
    run.fmu.enterInitializationMode()
    run.fmu.exitInitializationMode()
    for _ in range(10):
        run.step(1e-3)
    assert fmu_harness.call_status(run.fmu.doStep, run.time, 1e-3) == FMI2_ERROR
    assert any("stopTime" in m for m in run.errors())
    run.close()
    run = plant_fmu.open("CS", initialize=False)
    assert fmu_harness.call_status(run.fmu.setupExperiment, startTime=1.0,
                                   stopTime=0.5) == FMI2_ERROR
    run.close()


# ============================================================ initialisation warnings
def test_exit_initialization_returns_warning_after_the_eq50_warning(quadrotor_fmu):
    api = fmu_harness.Fmi2Api(fmu_harness.binary(quadrotor_fmu))
    for lam, want in ((6.0, FMI2_WARNING), (2.5, FMI2_OK)):
        c, messages, cb = fmu_harness._raw_instance(api, quadrotor_fmu, "CS", "init")
        vr = (ctypes.c_uint * 2)(quadrotor_fmu.vr["lambda_1"], quadrotor_fmu.vr["lambda_2"])
        assert api.fmi2SetReal(c, vr, 2, (ctypes.c_double * 2)(lam, lam)) == FMI2_OK
        assert api.fmi2ExitInitializationMode(c) == want
        eq50 = [m for s, cat, m in messages if "Eq 50" in m]
        assert (len(eq50) == 1 and messages[0][:2] == (FMI2_WARNING, "logStatusWarning")) \
            if want else not eq50
        api.fmi2FreeInstance(c)


# ============================================================ outputs at t_k
def test_outputs_describe_the_communication_point(quadrotor_fmu, plant_fmu):
    """Right after initialisation the outputs are the controller's sample at t0
    (the paper's start: phi = 180 deg, recovery = 1); fmi2DoStep holds exactly the
    sample read at t_k with the inputs of t_k: its thrusts applied to the plant FMU
    over one step from the same state land, bit for bit, where the closed-loop FMU
    lands (through the recovery, the hand-over and tracking, inputs changing every
    step)."""
    for n_sub in (1, 3):
        q = quadrotor_fmu.open(use_motor_limits=1, attitude_source=0, n_substeps=n_sub,
                               **PAPER_X0)
        p = plant_fmu.open("CS", n_substeps=n_sub)
        try:
            phi, rec = q.get(["phi", "recovery"])
            assert rec == 1.0 and phi == pytest.approx(180.0, abs=1e-9)
            rng = np.random.default_rng(n_sub)
            recovered = False
            for k in range(300):
                u = dict(zip(INPUTS, np.concatenate([[2, 2, 8] + rng.normal(size=12).tolist(),
                                                     np.zeros(6), rng.normal(size=6) * 0.05])))
                assert len(u) == len(INPUTS)
                q.set(**u)
                F = q.get(MOTORS)          # the sample at t_k with the inputs of t_k
                recovered |= q.get(["recovery"])[0] == 0.0
                x = q.get(STATES)
                q.step(1e-3)
                # the plant FMU from the same state with the thrusts read
                p.fmu.reset()
                p.k, p.t0 = 0, 0.0
                p.set(n_substeps=n_sub, **dict(zip(STATES, x)), **dict(zip(MOTORS, F)),
                      **{d: u[d] for d in DISTURBANCES})
                p.fmu.setupExperiment(startTime=0.0)
                p.fmu.enterInitializationMode()
                p.fmu.exitInitializationMode()
                p.step(1e-3)
                assert p.get(STATES) == q.get(STATES), k  # bit for bit
            assert recovered and not q.errors() and not p.errors()
        finally:
            q.close()
            p.close()


def test_outputs_follow_the_inputs_set_since_the_last_read(quadrotor_fmu):
    """Outputs are evaluated lazily: read, change an input, read again: the second
    read is the sample with the new input, and fmi2DoStep holds that one."""
    hover = dict(p_z=5.0, attitude_source=0)
    a = quadrotor_fmu.open(**hover)
    b = quadrotor_fmu.open(**hover)
    try:
        for run in (a, b):
            run.set(p_d_z=5.0)
        low = a.get(MOTORS + ["f_B"])
        a.set(p_d_z=6.0)                 # a reference 1 m higher: more thrust
        high = a.get(MOTORS + ["f_B"])
        b.set(p_d_z=6.0)                 # the same inputs, never read before
        assert high[4] > low[4] and high == b.get(MOTORS + ["f_B"])
        a.step(1e-3)
        b.step(1e-3)
        assert a.get(STATES) == b.get(STATES)
    finally:
        a.close()
        b.close()


def test_outputs_do_not_depend_on_the_step_size():
    """The FMU evaluates the outputs before it knows the next step size (lazily, at
    fmi2GetReal): control_sample's F and y do not depend on h, structurally
    (CasADi) and numerically (compiled C)."""
    from mrpquad.codegen.clib import CLibrary
    f = registry.get("control_sample")
    assert not any(f.which_depends("h", ["F", "y"], 1, True))
    assert any(f.which_depends("h", ["xc_next"], 1, True))
    c = CLibrary().function("control_sample")
    rng = np.random.default_rng(5)
    for _ in range(20):
        xc = np.asarray(controller.start(), float)
        x, u = rng.normal(size=len(plant.RIGID_BODY)), rng.normal(size=closed_loop.NU)
        # the variant with motor lag too: its lag compensation does not use h either
        pv = params.vector({"controller_variant": 1, "tau_motor": 0.04} if _ % 2 else {})
        xc = controller.STATES.replace(xc, F_hat=rng.uniform(0, 3, 4))
        a = c(xc, x, u, pv, 1e-3)
        b = c(xc, x, u, pv, 7.3e-3)
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[2], b[2])


# ============================================================ the step-size bound
def test_step_bound_for_the_papers_gains_is_the_rate_loops():
    """With the paper's gains the fastest mode of the sampled loop is the rate loop,
    a = Q_r/J_1 + Q_r K_I + L_r (torque law, PID integral, torque observer
    feedthrough; Eq 32, 57, 63), so h_max = 2/a; other gains, the other variant."""
    bound = registry.get("control_step_bound")
    for over in ({}, {"Q_r": 3.0, "J_1": 6e-3, "L_r": 20.0, "K_I": 0.01}):
        v = {**DEFAULTS, **over}
        a = [v["Q_r"] / v[f"J_{i}"] + v["Q_r"] * v["K_I"] + v["L_r"] for i in "123"]
        h_max, rates = (np.asarray(o, float).ravel() for o in bound(params.vector(over)))
        assert h_max[0] == pytest.approx(2 / max(a), rel=1e-12)
        np.testing.assert_allclose(rates, a, rtol=1e-12)
    h0 = float(bound(params.vector())[0])
    h1 = float(bound(params.vector({"controller_variant": 1}))[0])
    assert 4.1e-3 < h0 < 4.2e-3  # the README's 2 J_1/Q_r = 4.24 ms, less the feedthroughs
    assert h1 > 5 * h0            # the variant's retuned, slower attitude loop


def _hover_rate_growth(quadrotor_fmu, h: float, **values) -> float:
    """Hover at the reference with a rate disturbance: (|omega| after 0.3 s over
    |omega| at the start, the warnings); closed loop, true attitude, recovery off."""
    run = quadrotor_fmu.open(attitude_source=0, use_recovery=0, p_z=5.0, omega_1=0.5,
                             **values)
    try:
        run.set(p_d_z=5.0)
        w0 = np.linalg.norm(run.get(["omega_1", "omega_2", "omega_3"]))
        for _ in range(int(round(0.3 / h))):
            run.step(h)
        return float(np.linalg.norm(run.get(["omega_1", "omega_2", "omega_3"])) / w0), \
            run.warnings()
    finally:
        run.close()


def test_step_bound_is_the_stability_limit_and_warns_once(quadrotor_fmu, record_property):
    """Below the bound a rate disturbance decays; above it the loop is unstable:
    without motor limits the rate grows exponentially, with them it ends in a
    limit cycle of the saturated motors instead of decaying.  The warning comes
    once, at the first step, only above the bound."""
    h_max = float(registry.get("control_step_bound")(params.vector())[0])
    below, w_below = _hover_rate_growth(quadrotor_fmu, 0.9 * h_max, use_motor_limits=0)
    above, w_above = _hover_rate_growth(quadrotor_fmu, 1.1 * h_max, use_motor_limits=0)
    cycle, _ = _hover_rate_growth(quadrotor_fmu, 1.1 * h_max, use_motor_limits=1)
    print(f"\nstep bound {1e3 * h_max:.3f} ms: |omega| after 0.3 s x{below:.1e} at "
          f"0.9 h_max, x{above:.1e} at 1.1 h_max (x{cycle:.2f} with the motor limits)")
    record_property("step_bound_ms", 1e3 * h_max)
    assert below < 0.01 and above > 100 and cycle > 0.5
    assert w_below == []
    assert len(w_above) == 1 and "stability bound" in w_above[0]  # once, at the first step
    assert f"{h_max:g}" in w_above[0]
    # the variant's bound for its gains: the same step is fine there
    fine, w = _hover_rate_growth(quadrotor_fmu, 1.1 * h_max, controller_variant=1)
    assert fine < 0.5 and w == []


def test_the_fmus_warnings_reach_the_command_line(tmp_path, capsys):
    """``mrpquad fly`` passes the FMU's warnings on: Eq 50 as one line; a rate
    beyond the step bound is refused by the CLI from the same bound (exit 2) or,
    with --allow-unstable-rate, said once by the CLI, and the FMU's own step
    warning is kept in summary.json."""
    import json
    from mrpquad.sim import cli
    args = ["fly", "--scenario", "hover-upside-down", "--duration", "0.05", "--rate", "200",
            "--set", "lambda_1=6", "--set", "lambda_2=6", "--no-plots", "--no-compare",
            "--out", str(tmp_path / "run")]
    assert cli.main(args) == 2
    assert "the stability bound of the sampled controller" in capsys.readouterr().err
    code = cli.main(args + ["--allow-unstable-rate"])
    err = capsys.readouterr().err
    assert code == cli.EXIT_GOAL_MISSED, err   # 0.05 s: still inverted
    fmu = [line for line in err.splitlines() if "FMU warning" in line]
    rate = [line for line in err.splitlines() if line.startswith("mrpquad fly: warning: rate")]
    assert len(fmu) == 1 and "Eq 50" in fmu[0], err
    assert len(rate) == 1 and "stability bound" in rate[0], err
    saved = json.loads((tmp_path / "run" / "summary.json").read_text())["fmu_warnings"]
    assert len(saved) == 2 and "Eq 50" in saved[0] and "stability bound" in saved[1]


# ============================================================ rebuilds by content hash
def test_a_change_of_a_template_or_of_the_flags_triggers_a_rebuild(tmp_path, monkeypatch):
    out = tmp_path / "build"
    shutil.copytree(codegen.ensure_built(), out)
    assert codegen.is_built(out)
    # a template (an input of the rendered files) changes
    tpl = tmp_path / "templates"
    shutil.copytree(codegen.TEMPLATES, tpl)
    (tpl / "config.in.h").write_text((tpl / "config.in.h").read_text() + "\n")
    with monkeypatch.context() as m:
        m.setattr(codegen, "TEMPLATES", tpl)
        assert not codegen.is_built(out)
    # a standard header (an input of the sources) changes
    cdir = tmp_path / "c"
    shutil.copytree(codegen.C_DIR, cdir)
    (cdir / "fmi2" / "fmi2TypesPlatform.h").write_text(
        (cdir / "fmi2" / "fmi2TypesPlatform.h").read_text() + "\n")
    with monkeypatch.context() as m:
        m.setattr(codegen, "C_DIR", cdir)
        assert not codegen.is_built(out)
    assert codegen.is_built(out)
    # the flags change: the FMUs are rebuilt, and the stamp says so
    stamp = (out / codegen.STAMP).read_text()
    monkeypatch.setattr(build, "STRICT", build.STRICT + ["-DMRPQUAD_FLAG_TEST=1"])
    assert not codegen.is_built(out)
    codegen.ensure_built(out, announce=False)
    assert codegen.is_built(out) and (out / codegen.STAMP).read_text() != stamp
