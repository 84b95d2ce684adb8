"""The FMI 3.0 FMUs (build/fmi3/): the standard's headers, what fmpy's validator
says, the archive and its modelDescription.xml against the FMI 2.0 FMU's (same
names, units, bounds, start values), the same flights as the FMI 2.0 FMUs (the
closed loop from the paper's start bit for bit, the plant in Co-Simulation and
in Model Exchange under fmpy's solver), exact directional and adjoint
derivatives against CasADi, the same bad-input behaviour (the bounds: see
test_parameter_table.py; the call sequences: test_fmi3_fuzz.py), the sources
rebuilt by fmpy, and both FMI versions of both FMUs linked into one binary.
"""
from __future__ import annotations

import ctypes
import math
import re
import shutil
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import fmu3_harness
import fmu_harness
from fmu3_harness import FMI3_ERROR, FMI3_OK
from mrpquad import codegen
from mrpquad.codegen import build, generate
from mrpquad.model import params, plant, registry

STATES = [s.name for s in plant.STATES]
INPUTS = [s.name for s in plant.INPUTS]
MOTORS = [s.name for s in plant.MOTORS]
RIGID_BODY = [s.name for s in plant.RIGID_BODY]
#: the paper's start, motors idle (F_act = 0)
PAPER_X0 = dict(zip(STATES, [2, 2, 8, 0, 0, 0, 0, 1, 0, 0, 2 * math.pi, 0, 0, 0, 0, 0]))
FMI3_FUNCTIONS = 75  # the FMI3_Export declarations of fmi3Functions.h


# ============================================================ the standard's headers
def _declarations(text: str) -> tuple[set, set]:
    """(typedefs, FMI3_Export declarations) of a header, comments and whitespace
    removed, an empty parameter list written (void)."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"\s+", " ", text).replace("( )", "()").replace("()", "(void)")
    typedefs = set(re.findall(r"typedef [^;]+;", text))
    exports = set(re.findall(r"FMI3_Export (\w+TYPE\s+\w+);", text))
    return typedefs, exports


def test_vendored_fmi3_headers_declare_what_fmpy_ships(tmp_path):
    """codegen/c/fmi3/ holds the FMI 3.0.2 headers; they declare the same types and
    the 75 functions of fmpy's copies (3.0.1; 3.0.2 only writes the two empty
    parameter lists as (void)), and honour FMI3_FUNCTION_PREFIX."""
    import fmpy
    ours_dir = codegen.C_DIR / "fmi3"
    theirs_dir = Path(fmpy.__file__).parent / "c-code"
    for name in ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"):
        ours, theirs = (ours_dir / name).read_text(), (theirs_dir / name).read_text()
        assert _declarations(ours) == _declarations(theirs), name
        assert "2-Clause BSD" in ours and "Modelica Association" in ours
    assert len(_declarations((ours_dir / "fmi3Functions.h").read_text())[1]) == FMI3_FUNCTIONS
    assert "Modelica Association" in (ours_dir / "LICENSE.txt").read_text()
    # the prefix: compile a call of fmi3GetVersion and look at the symbol it needs
    src = tmp_path / "use.c"
    src.write_text('#include "fmi3Functions.h"\nconst char *v(void) { return fmi3GetVersion(); }\n')
    obj = tmp_path / "use.o"
    subprocess.run([build.compiler(), *build.STRICT, "-DFMI3_FUNCTION_PREFIX=Some_Model_",
                    f"-I{ours_dir}", "-c", str(src), "-o", str(obj)], check=True)
    undefined = subprocess.run(["nm", "-u", str(obj)], capture_output=True, text=True,
                               check=True).stdout.split()
    assert "Some_Model_fmi3GetVersion" in undefined


# ============================================================ validation, archive
@pytest.mark.parametrize("which", ["plant", "quadrotor"])
def test_validate_fmu_reports_no_problem(which, plant_fmu3, quadrotor_fmu3):
    from fmpy.validation import validate_fmu
    f = plant_fmu3 if which == "plant" else quadrotor_fmu3
    problems = validate_fmu(str(f.path))
    print(f"\nfmpy.validation.validate_fmu('{f.path.relative_to(codegen.build_dir().parent)}')"
          f" -> {problems!r}")
    assert problems == []
    assert f.md.fmiVersion == "3.0"


def _members(path: Path) -> list[str]:
    import zipfile
    with zipfile.ZipFile(path) as zf:
        return zf.namelist()


@pytest.mark.parametrize("which", ["plant", "quadrotor"])
def test_archive_layout(which, plant_fmu3, quadrotor_fmu3):
    """build/fmi3/<FMU>.fmu: binaries/x86_64-linux/ (the platform tuple), sources/
    with buildDescription.xml naming the compiled files, no FMI 3.0 header (the
    importer supplies them), and the instantiation token of config.h."""
    from fmpy import platform_tuple, sharedLibraryExtension
    f = plant_fmu3 if which == "plant" else quadrotor_fmu3
    assert f.path == codegen.build_dir() / "fmi3" / f"{f.identifier}.fmu"
    assert f.path == codegen.fmu_path(f.identifier, fmi_version=3)
    names = _members(f.path)
    assert f"binaries/{platform_tuple}/{f.identifier}{sharedLibraryExtension}" in names
    assert platform_tuple == "x86_64-linux" or not platform_tuple.endswith("linux")
    assert "sources/buildDescription.xml" in names
    assert not [n for n in names if Path(n).name.startswith("fmi3") and n.endswith(".h")]
    spec = {s.identifier: s for s in codegen.fmus.all_fmus()}[f.identifier]
    assert f.source_files == generate.compiled_sources(spec, 3)
    assert all(f"sources/{n}" in names for n in f.source_files)
    config = (f.unzipdir / "sources" / "config.h").read_text()
    token = re.search(r'#define MODEL_INSTANTIATION_TOKEN "([^"]+)"', config).group(1)
    assert token == f.md.guid and re.fullmatch(r"\{[0-9a-f-]{36}\}", token)
    assert (f.unzipdir / "modelDescription.xml").read_text() == (
        codegen.GENERATED / "fmi3" / f.identifier / "modelDescription.xml").read_text()


@pytest.mark.parametrize("which", ["plant", "quadrotor"])
def test_same_variables_as_the_fmi2_fmu(which, plant_fmu, quadrotor_fmu, plant_fmu3,
                                        quadrotor_fmu3):
    """Every variable of the FMI 2.0 FMU, by the same name, causality, variability,
    initial, unit, description, start and bounds; Reals as Float64, the
    Integer parameters as Int32; FMI 3.0 adds only the independent variable
    ``time`` (value reference 0) and one value-reference space."""
    f2, f3 = (plant_fmu, plant_fmu3) if which == "plant" else (quadrotor_fmu, quadrotor_fmu3)
    v2 = f2.md.modelVariables
    v3 = f3.md.modelVariables
    assert [v.name for v in v3] == ["time"] + [v.name for v in v2]
    assert (v3[0].valueReference, v3[0].causality, v3[0].type) == (0, "independent", "Float64")
    assert sorted(v.valueReference for v in v3) == list(range(len(v3)))
    for a, b in zip(v2, v3[1:]):
        assert b.type == {"Real": "Float64", "Integer": "Int32"}[a.type], a.name
        for attr in ("causality", "variability", "initial", "description", "min", "max",
                     "start"):
            x, y = getattr(a, attr), getattr(b, attr)
            if attr in ("min", "max", "start") and x is not None:
                x, y = float(x), float(y)
            assert x == y, (a.name, attr, x, y)
        if a.type == "Real":
            assert a.unit == b.unit, a.name
        if a.derivative is not None:
            assert b.derivative.name == a.derivative.name
    # reinit only where the FMU reinitialises: the plant's MRP (shadow switch)
    reinit = {e.get("name") for e in _xml(f3).find("ModelVariables")
              if e.get("reinit") == "true"}
    assert reinit == ({"sigma_1", "sigma_2", "sigma_3"} if which == "plant" else set())
    units2 = {u.name for u in f2.md.unitDefinitions}
    units3 = {u.name for u in f3.md.unitDefinitions}
    assert units3 == units2 | {"s"}  # the unit of time
    # the same structure: outputs, derivatives and their dependencies, by name
    def deps(unknowns):
        return [(u.variable.name, sorted(d.name for d in u.dependencies or [])) for u in unknowns]
    assert deps(f3.md.outputs) == deps(f2.md.outputs)
    assert deps(f3.md.derivatives) == deps(f2.md.derivatives)
    assert [u.variable.name for u in f3.md.initialUnknowns] == \
        [u.variable.name for u in f2.md.initialUnknowns]


def _xml(f):
    """The FMU's modelDescription.xml, read as written (not through fmpy)."""
    import xml.etree.ElementTree as ET
    return ET.parse(f.unzipdir / "modelDescription.xml").getroot()


def test_capabilities(plant_fmu3, quadrotor_fmu3):
    def flags(f, element):
        e = _xml(f).find(element)
        return None if e is None else {k: v for k, v in e.attrib.items()
                                       if k != "modelIdentifier"}
    no_state = {"canGetAndSetFMUState": "false", "canSerializeFMUState": "false"}
    assert flags(plant_fmu3, "ModelExchange") == {
        **no_state, "needsCompletedIntegratorStep": "true",
        "providesDirectionalDerivatives": "true", "providesAdjointDerivatives": "true"}
    cs = {**no_state, "canHandleVariableCommunicationStepSize": "true", "hasEventMode": "false",
          "providesDirectionalDerivatives": "false", "providesAdjointDerivatives": "false"}
    assert flags(plant_fmu3, "CoSimulation") == cs == flags(quadrotor_fmu3, "CoSimulation")
    assert flags(quadrotor_fmu3, "ModelExchange") is None
    # the initial unknowns of the plant list the parameters (knowns in
    # Initialization Mode), from CasADi's sparsity; the state derivatives do not
    init = {u.variable.name: {d.name for d in u.dependencies}
            for u in plant_fmu3.md.initialUnknowns}
    der = {u.variable.name: {d.name for d in u.dependencies} for u in plant_fmu3.md.derivatives}
    exposed = set(plant_fmu3.parameters)
    # the realistic vehicle's terms: the thrust from F_act or the command (tau_motor
    # chooses), the true mass m (1 + mass_error), the drag on the velocity; the true
    # inertia J_i (1 + inertia_error) in the rotation
    lag = {"tau_motor"}
    assert init["der(v_z)"] - der["der(v_z)"] == {"m", "r", "g", "use_motor_limits",
                                                  "mass_error", "drag_xy", "drag_z"} | lag
    assert init["der(omega_1)"] - der["der(omega_1)"] == {"m", "d", "r", "g", "J_1", "J_2",
                                                          "J_3", "use_motor_limits",
                                                          "inertia_error"} | lag
    assert all(not (d & exposed) for d in der.values())


def test_binaries_export_only_the_fmi3_functions(plant_fmu3, quadrotor_fmu3):
    if shutil.which("nm") is None:
        pytest.fail("nm (binutils) is needed to list a binary's symbols")
    for f in (plant_fmu3, quadrotor_fmu3):
        names = set(_nm_defined(fmu3_harness.binary(f)))
        assert len(names) == FMI3_FUNCTIONS and all(n.startswith("fmi3") for n in names), \
            sorted(names)[:10]


def _nm_defined(lib: Path) -> list[str]:
    r = subprocess.run(["nm", "-g", "--defined-only", str(lib)], capture_output=True,
                       text=True, check=True)
    return [line.split()[-1] for line in r.stdout.splitlines() if line.strip()]


# ============================================================ the same flights
@pytest.fixture(scope="module")
def paper_flights(quadrotor_fmu, quadrotor_fmu3):
    """The paper's 40 s closed loop (figure-8, the paper's disturbances, recovery
    on, motors unlimited, the estimate inputs the true state) through each FMI
    version, in spawned processes."""
    jobs = [(str(f.path), str(f.unzipdir), v, 40.0)
            for f, v in ((quadrotor_fmu, 2), (quadrotor_fmu3, 3))]
    return fmu_harness.in_subprocesses(fmu3_harness.paper_loop, jobs)


def test_closed_loop_from_the_papers_start_is_the_fmi2_one(paper_flights, record_property):
    """Same C, same fixed-step solver, same inputs: every output of the FMI 3.0
    Quadrotor at every t_k equals the FMI 2.0 one (the brief asks 1e-9; they are
    bit for bit), through the recovery, the hand-over and 40 s of tracking."""
    two, three = paper_flights
    assert two["names"] == three["names"]
    a, b = np.array(two["rows"]), np.array(three["rows"])
    diff = float(np.abs(a - b).max())
    print(f"\nthe paper's flight, 40 s at 1 kHz, {a.shape[1]} outputs: FMI 3.0 - FMI 2.0 "
          f"max |difference| = {diff:.1e} ({'bit for bit' if np.array_equal(a, b) else 'not'})")
    record_property("paper_flight_fmi3_vs_fmi2", diff)
    assert a.shape == (40001, len(two["names"]))
    assert np.array_equal(a, b)
    assert not two["errors"] and not three["errors"]
    z = a[:, two["names"].index("p_z")]
    rec = a[:, two["names"].index("recovery")]
    assert rec[0] == 1.0 and rec[-1] == 0.0  # the recovery ran and handed over
    assert 7.0 < z.min() < 8.0 and abs(z[-1] - 10.0) < 0.1


def _plant_start():
    return dict(p_z=10.0, sigma_2=0.9, omega_2=2 * math.pi, omega_1=0.3,
                **dict(zip(MOTORS, [1.0, 1.3, 0.9, 1.2])), d_x=0.2, tau_d_2=0.01)


def _simulate(path, kind, **kw):
    from fmpy import simulate_fmu
    return simulate_fmu(str(path), fmi_type=kind, stop_time=2.0, output_interval=1e-3,
                        start_values=_plant_start(), **kw)


def test_plant_simulates_as_the_fmi2_plant(plant_fmu, plant_fmu3, record_property):
    """fmpy.simulate_fmu on the plant in both interfaces: Co-Simulation (the
    FMU's RK4) and Model Exchange (fmpy's CVode, with the step events of the
    shadow switch) give the FMI 2.0 plant's trajectories bit for bit; the two
    interfaces agree to the RK4 error."""
    out = {}
    for kind in ("CoSimulation", "ModelExchange"):
        r2 = _simulate(plant_fmu.path, kind, relative_tolerance=1e-10)
        r3 = _simulate(plant_fmu3.path, kind, relative_tolerance=1e-10)
        assert r2.dtype.names == r3.dtype.names and len(r2) == len(r3)
        for n in ["time"] + STATES:
            assert np.array_equal(r2[n], r3[n]), (kind, n)
        out[kind] = r3
    cs, me = out["CoSimulation"], out["ModelExchange"]
    t_cs, t_me = cs["time"], me["time"]
    # the ME result has extra rows at the events: compare on the output grid; the rigid
    # body only: without motor lag CS sets F_act to the command held, ME keeps its start
    diff = max(float(np.abs(np.interp(t_cs, t_me, me[n]) - cs[n]).max()) for n in RIGID_BODY)
    sigma = np.array([cs[f"sigma_{i}"] for i in "123"])
    flips = int(np.sum(np.einsum("ij,ij->j", sigma[:, 1:], sigma[:, :-1]) < 0))
    print(f"\nplant, 2 s: FMI 3.0 = FMI 2.0 bit for bit in CS and ME; ME (CVode, rtol "
          f"1e-10) vs CS (RK4, 1 ms): max |difference| {diff:.1e}")
    record_property("plant_me_vs_cs", diff)
    # the shadow switch kept |sigma| <= 1, and it did switch
    assert np.linalg.norm(sigma, axis=0).max() <= 1.0 + 1e-12 and flips >= 1
    assert diff < 1e-6


# ============================================================ exact derivatives
def _random_point(rng):
    x = np.concatenate([rng.normal(size=6), rng.uniform(-0.9, 0.9, 3), rng.normal(size=3) * 3,
                        rng.uniform(0.0, 3.0, 4)])   # ..., F_act
    u = np.concatenate([rng.uniform(0.2, 3.0, 4), rng.normal(size=6) * 0.2])
    return x, u


def _jacobians(x, u, pv):
    f = registry.get("plant_ode")
    X, U, P = ca.SX.sym("x", plant.NX), ca.SX.sym("u", plant.NU), ca.SX.sym("p", params.NP)
    J = ca.Function("J", [X, U, P], [ca.jacobian(f(X, U, P), ca.vertcat(X, U, P))])
    return np.asarray(J(x, u, pv))


def _at_point(run, f, x, u):
    run.set(**dict(zip(STATES, x)), **dict(zip(INPUTS, u)))


def test_directional_and_adjoint_derivatives_are_casadis_jacobian(plant_fmu3, record_property):
    """fmi3GetDirectionalDerivative (J seed) and fmi3GetAdjointDerivative (J' seed)
    of the plant in Continuous-Time Mode at random points, against CasADi's
    Jacobian of plant_ode evaluated here: column by column (unit seeds), row by
    row, and with random seeds over all knowns at once; the state outputs'
    rows are the identity; the two functions are each other's transpose."""
    f = plant_fmu3
    ders, knowns = f.derivatives, STATES + INPUTS
    vr_d, vr_k, vr_s = ([f.vr[n] for n in names] for names in (ders, knowns, STATES))
    rng = np.random.default_rng(11)
    worst_fwd = worst_adj = 0.0
    for trial in range(8):
        lim = int(rng.integers(0, 2))
        run = f.open("ME", use_motor_limits=lim)
        try:
            x, u = _random_point(rng)
            _at_point(run, f, x, u)
            J = _jacobians(x, u, params.vector({"use_motor_limits": lim}))[:, :plant.NX + plant.NU]
            scale = max(1.0, np.abs(J).max())
            fwd = np.column_stack([run.fmu.getDirectionalDerivative(vr_d, [k], [1.0])
                                   for k in vr_k])
            adj = np.vstack([run.fmu.getAdjointDerivative([d], vr_k, [1.0], len(vr_k))
                             for d in vr_d])
            worst_fwd = max(worst_fwd, float(np.abs(fwd - J).max()) / scale)
            worst_adj = max(worst_adj, float(np.abs(adj - J).max()) / scale)
            v, w = rng.normal(size=len(vr_k)), rng.normal(size=len(vr_d))
            Jv = np.array(run.fmu.getDirectionalDerivative(vr_d, vr_k, v))
            wJ = np.array(run.fmu.getAdjointDerivative(vr_d, vr_k, w, len(vr_k)))
            np.testing.assert_allclose(Jv, J @ v, rtol=0, atol=1e-12 * scale * np.abs(v).sum())
            np.testing.assert_allclose(wJ, w @ J, rtol=0, atol=1e-12 * scale * np.abs(w).sum())
            assert abs(w @ Jv - wJ @ v) <= 1e-11 * scale * np.abs(w).sum() * np.abs(v).sum()
            # the state outputs: d x / d x = I, d x / d u = 0 (both modes)
            eye = np.column_stack([run.fmu.getDirectionalDerivative(vr_s, [k], [1.0])
                                   for k in vr_k])
            assert np.array_equal(eye, np.eye(plant.NX, len(vr_k)))
            assert np.array_equal(np.array(run.fmu.getAdjointDerivative(vr_s, vr_k, w[:plant.NX],
                                                                        len(vr_k))),
                                  np.concatenate([w[:plant.NX], np.zeros(plant.NU)]))
            assert not run.errors()
        finally:
            run.close()
    print(f"\nplant, 8 random points: |J_FMU - J_CasADi| / max(1, |J|) <= {worst_fwd:.1e} "
          f"(fmi3GetDirectionalDerivative), {worst_adj:.1e} (fmi3GetAdjointDerivative)")
    record_property("fmi3_jvp_error", worst_fwd)
    record_property("fmi3_vjp_error", worst_adj)
    assert worst_fwd < 1e-13 and worst_adj < 1e-13


def test_derivatives_with_respect_to_parameters_in_initialization_mode(plant_fmu3):
    """In Initialization Mode the Float64 parameters are knowns (FMI 3.0): d der/d p
    forward and adjoint against CasADi's Jacobian; an Int32 parameter is not a
    Float64 known; after initialisation a parameter is no known at all."""
    f = plant_fmu3
    floats = [n for n in f.parameters if f.types[n] == "Float64"]
    ders = f.derivatives
    rng = np.random.default_rng(5)
    run = f.open("ME", initialize=False)
    try:
        x, u = _random_point(rng)
        values = {"m": 0.5, "J_2": 6e-3, "d": 0.2}
        run.set(**values, **dict(zip(STATES, x)), **dict(zip(INPUTS, u)))
        run.fmu.enterInitializationMode(startTime=0.0)
        J = _jacobians(x, u, params.vector(values))
        cols = [plant.NX + plant.NU + params.INDEX[n] for n in floats]
        want = J[:, cols]
        vr_d, vr_p = [f.vr[n] for n in ders], [f.vr[n] for n in floats]
        fwd = np.column_stack([run.fmu.getDirectionalDerivative(vr_d, [p], [1.0]) for p in vr_p])
        adj = np.vstack([run.fmu.getAdjointDerivative([d], vr_p, [1.0], len(vr_p))
                         for d in vr_d])
        scale = np.abs(want).max()
        assert scale > 1.0  # d der(omega)/d J is large: the test sees the parameters
        np.testing.assert_allclose(fwd, want, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(adj, want, rtol=0, atol=1e-12 * scale)
        # and the states as knowns, in the same mode
        fx = np.column_stack([run.fmu.getDirectionalDerivative(vr_d, [f.vr[s]], [1.0])
                              for s in STATES])
        np.testing.assert_allclose(fx, J[:, :plant.NX], rtol=0, atol=1e-12 * np.abs(J).max())
        status = fmu3_harness.call_status(run.fmu.getDirectionalDerivative, vr_d[:1],
                                          [f.vr["use_motor_limits"]], [1.0])
        assert status == FMI3_ERROR
        assert any("use_motor_limits" in m and "Int32" in m for m in run.errors())
    finally:
        run.close()
    run = f.open("ME")
    try:
        status = fmu3_harness.call_status(run.fmu.getDirectionalDerivative,
                                          [f.vr["der(v_z)"]], [f.vr["m"]], [1.0])
        assert status == FMI3_ERROR and any("m (vr" in e for e in run.errors())
    finally:
        run.close()


def test_fmi3_directional_derivatives_are_the_fmi2_ones(plant_fmu, plant_fmu3):
    """The same generated function behind both versions: bit for bit."""
    rng = np.random.default_rng(2)
    x, u = _random_point(rng)
    r2, r3 = plant_fmu.open("ME"), plant_fmu3.open("ME")
    try:
        for r, f in ((r2, plant_fmu), (r3, plant_fmu3)):
            _at_point(r, f, x, u)
        seed = rng.normal(size=plant.NX + plant.NU)
        k2 = [plant_fmu.vr[n] for n in STATES + INPUTS]
        k3 = [plant_fmu3.vr[n] for n in STATES + INPUTS]
        a = r2.fmu.getDirectionalDerivative([plant_fmu.vr[d] for d in plant_fmu.derivatives],
                                            k2, list(seed))
        b = r3.fmu.getDirectionalDerivative([plant_fmu3.vr[d] for d in plant_fmu3.derivatives],
                                            k3, list(seed))
        assert a == b
    finally:
        r2.close()
        r3.close()


def test_co_simulation_provides_no_derivatives(plant_fmu3):
    run = plant_fmu3.open("CS")
    try:
        vr = [plant_fmu3.vr["der(v_z)"]]
        for call in (run.fmu.getDirectionalDerivative, run.fmu.getAdjointDerivative):
            assert fmu3_harness.call_status(call, vr, [plant_fmu3.vr["F_1"]], [1.0]) \
                == FMI3_ERROR
        assert any("providesDirectionalDerivatives = false for Co-Simulation" in m
                   for m in run.errors())
    finally:
        run.fmu.freeInstance()


# ============================================================ bad input
@pytest.fixture(scope="module")
def bad_input(plant_fmu3, quadrotor_fmu3):
    jobs = [(str(plant_fmu3.path), str(plant_fmu3.unzipdir), "plant"),
            (str(quadrotor_fmu3.path), str(quadrotor_fmu3.unzipdir), "quadrotor")]
    plant_out, quad_out = fmu_harness.in_subprocesses(fmu3_harness.run_cases, jobs)
    return {"plant": plant_out, "quadrotor": quad_out}


CASE_IDS = ([("plant", n) for n in fmu3_harness.plant_cases()]
            + [("quadrotor", n) for n in fmu3_harness.quadrotor_cases()])


@pytest.mark.parametrize("which, case", CASE_IDS, ids=[f"{w}: {c}" for w, c in CASE_IDS])
def test_bad_input_is_refused_with_a_message(bad_input, which, case):
    """Each case: fmi3Error, a message naming what was wrong; a refused value is
    not stored; a failed step keeps the last finite state and the instance is in
    Terminated (a second step is refused)."""
    out = bad_input[which][case]
    assert out["status"] == FMI3_ERROR, out
    if out["names"] == "<state>":
        assert any(re.search(r"\b(p|v|sigma|omega)_\w+ = ", m) for m in out["errors"]), out
    else:
        assert any(out["names"] in m for m in out["errors"]), out["errors"]
    if "want" in out and out["want"] is not None:
        assert out["kept"] == out["want"]
    if "after" in out:
        assert out["after"] == out["last"] and all(map(math.isfinite, out["after"]))
        assert out["again"] == FMI3_ERROR  # Terminated: no more steps
    if case in ("reinit state in Event Mode", "setTime before the last event"):
        assert out["again"] == FMI3_OK  # the legal neighbour of the refused call


@pytest.fixture(scope="module")
def null_results(plant_fmu3, quadrotor_fmu3):
    jobs = [(str(plant_fmu3.path), str(plant_fmu3.unzipdir), "ME"),
            (str(plant_fmu3.path), str(plant_fmu3.unzipdir), "CS"),
            (str(quadrotor_fmu3.path), str(quadrotor_fmu3.unzipdir), "CS")]
    res = fmu_harness.in_subprocesses(fmu3_harness.run_null_cases, jobs)
    return {(Path(j[0]).stem, j[2]): r for j, r in zip(jobs, res)}


NULL_IDS = ([("QuadrotorPlant", "ME", n) for n in fmu3_harness.null_cases("ME")]
            + [("QuadrotorPlant", "CS", n) for n in fmu3_harness.null_cases("CS")]
            + [("Quadrotor", "CS", n) for n in fmu3_harness.null_cases("CS")])


@pytest.mark.parametrize("identifier, kind, case", NULL_IDS,
                         ids=[f"{i} {k}: {c}" for i, k, c in NULL_IDS])
def test_null_pointer_is_refused_with_a_message(null_results, identifier, kind, case):
    status, errors = null_results[identifier, kind][case]
    assert status == FMI3_ERROR
    arg = case.split(": ")[1].split()[0]
    assert any(arg in m and "NULL" in m for m in errors), errors


ME_ONLY = {"fmi3GetContinuousStates": ("buf", plant.NX), "fmi3GetNominalsOfContinuousStates": ("buf", plant.NX),
           "fmi3GetEventIndicators": ("buf", 0), "fmi3GetContinuousStateDerivatives": ("buf", plant.NX),
           "fmi3EnterContinuousTimeMode": (), "fmi3SetTime": (0.0,),
           "fmi3SetContinuousStates": ("buf", plant.NX),
           "fmi3CompletedIntegratorStep": (True, "bool", "bool"),
           "fmi3GetNumberOfContinuousStates": ("size",),
           "fmi3GetNumberOfEventIndicators": ("size",)}


@pytest.mark.parametrize("stage", ["instantiated", "init", "ready"])
@pytest.mark.parametrize("which", ["plant", "quadrotor"])
def test_model_exchange_functions_are_refused_on_cosimulation_instances(
        plant_fmu3, quadrotor_fmu3, which, stage):
    f = plant_fmu3 if which == "plant" else quadrotor_fmu3
    api = fmu3_harness.Fmi3Api(fmu3_harness.binary(f))
    for fn, args in ME_ONLY.items():
        c, messages, cb = fmu3_harness.raw_instance(api, f, "CS", stage)
        call = [(ctypes.c_double * plant.NX)() if a == "buf" else
                ctypes.byref(ctypes.c_bool()) if a == "bool" else
                ctypes.byref(ctypes.c_size_t()) if a == "size" else a for a in args]
        status = getattr(api, fn)(c, *call)
        errors = [m for s, _, m in messages if s >= FMI3_ERROR]
        assert status == FMI3_ERROR, (fn, stage)
        assert any(fn in m and "Model Exchange function" in m for m in errors), (fn, errors)
        api.fmi3FreeInstance(c)


def test_an_error_leaves_the_instance_terminated(quadrotor_fmu3):
    """FMI 3.0: a function of FMU State Settable that returns fmi3Error leaves the
    instance in Terminated: values still readable (for debugging), no step, no
    fmi3Terminate; fmi3Reset brings it back to Instantiated and the start values."""
    run = quadrotor_fmu3.open(**PAPER_X0)
    run.step(1e-3)
    assert fmu3_harness.call_status(run.set, p_d_x=math.nan) == FMI3_ERROR
    for call in (lambda: run.step(1e-3), lambda: run.set(p_d_x=1.0), run.fmu.terminate):
        assert fmu3_harness.call_status(call) == FMI3_ERROR
        assert "illegal call sequence in state Terminated" in run.errors()[-1]
    assert run.get(["p_z"])[0] > 7.9            # values for debugging
    run.fmu.setDebugLogging(True, [])
    run.fmu.reset()
    run.fmu.enterInitializationMode(startTime=0.0)
    run.fmu.exitInitializationMode()
    assert run.get(["p_z", "time"]) == [0.0, 0.0]  # the start values again
    run.fmu.freeInstance()


def test_messages_escape_the_hash_and_instantiation_is_checked(quadrotor_fmu3):
    """FMI 3.0: '#' in a message is doubled (#<vr># would name a variable); a wrong
    instantiation token, an empty instance name and Scheduled Execution give no
    instance and a message."""
    run = quadrotor_fmu3.open(initialize=False)
    assert fmu3_harness.call_status(run.fmu.setDebugLogging, True, ["log#1"]) == FMI3_ERROR
    assert any('"log##1"' in m for m in run.errors()), run.errors()
    run.fmu.freeInstance()
    api = fmu3_harness.Fmi3Api(fmu3_harness.binary(quadrotor_fmu3))
    callback, messages = fmu3_harness.make_logger()
    cb = ctypes.cast(callback, ctypes.c_void_p)
    token = quadrotor_fmu3.md.guid.encode()
    assert not api.fmi3InstantiateCoSimulation(b"q", b"{nope}", None, False, False, False,
                                               False, None, 0, None, cb, None)
    assert not api.fmi3InstantiateCoSimulation(b"  ", token, None, False, False, False, False,
                                               None, 0, None, cb, None)
    assert not api.fmi3InstantiateModelExchange(b"q", token, None, False, False, None, cb)
    assert not api.fmi3InstantiateScheduledExecution(b"q", token, None, False, False, None, cb,
                                                     None, None, None)
    texts = [m for _, _, m in messages]
    assert len(texts) == 4 and "instantiationToken {nope}" in texts[0]
    assert "instanceName" in texts[1] and "Co-Simulation only" in texts[2]
    assert "Scheduled Execution" in texts[3]


# ============================================================ sources and linking
def test_rebuilt_from_sources_simulates_identically(plant_fmu3, tmp_path):
    """The source FMU as FMI 3.0 means it: fmpy builds sources/ from
    buildDescription.xml with its own FMI 3.0 headers (the FMU carries none); the
    rebuilt binary steps bit for bit like the shipped one."""
    from fmpy import extract
    from fmpy.build import build_platform_binary
    if shutil.which("cmake") is None:
        pytest.fail("cmake is not installed (needed by fmpy.build.build_platform_binary): "
                    "`pip install cmake` or `apt-get install cmake`")
    unzipdir = tmp_path / "rebuilt"
    extract(str(plant_fmu3.path), str(unzipdir))
    shutil.rmtree(unzipdir / "binaries")
    build_platform_binary(str(unzipdir))
    rebuilt = fmu3_harness.load(plant_fmu3.path, unzipdir)
    results = []
    for f in (plant_fmu3, rebuilt):
        run = f.open("CS", **PAPER_X0, **dict(zip(MOTORS, [1.0, 1.3, 0.9, 1.2])))
        try:
            for _ in range(500):
                run.step(1e-3)
            results.append(run.states())
        finally:
            run.close()
    assert results[0] == results[1]
    assert abs(results[0][2] - 8.0) > 0.01


def _link_all(fmus, out: Path) -> Path:
    """Compile the sources/ of every FMU (FMI 2.0 with FMI2_FUNCTION_PREFIX, FMI
    3.0 with FMI3_FUNCTION_PREFIX and the standard's headers, as an importer
    supplies them) and link all objects into one shared library."""
    cc = build.compiler()
    objs = []
    for f, version in fmus:
        src = f.unzipdir / "sources"
        extra = [f"-DFMI{version}_FUNCTION_PREFIX={f.identifier}_"]
        if version == 3:
            extra.append(f"-I{codegen.C_DIR / 'fmi3'}")
        for name in f.source_files:
            obj = out / f"{f.identifier}_{version}_{Path(name).stem}.o"
            subprocess.run([cc, *build.STRICT, *extra, f"-I{src}", "-c", str(src / name),
                            "-o", str(obj)], check=True, capture_output=True, text=True)
            objs.append(str(obj))
    lib = out / "all.so"
    r = subprocess.run([cc, "-shared", "-o", str(lib), *objs, "-lm"], capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr  # a duplicate symbol fails here
    return lib


THRUSTS = (1.0, 1.3, 0.9, 1.2)


def _steps(api, f, c, n: int, version: int) -> list[float]:
    """Through the raw API of either version: the paper's start (and fixed thrusts
    for the plant), n steps of 1 ms, the states after."""
    vr = (ctypes.c_uint * len(STATES))(*[f.vr[s] for s in STATES])
    x0 = (ctypes.c_double * len(STATES))(*PAPER_X0.values())
    vf = (ctypes.c_uint * 4)(*[f.vr[m] for m in MOTORS])
    F = (ctypes.c_double * 4)(*THRUSTS)
    plant_fmu = f.identifier == fmu3_harness.PLANT_ID
    out = (ctypes.c_double * len(STATES))()
    if version == 2:
        assert api.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == FMI3_OK
        assert api.fmi2EnterInitializationMode(c) == FMI3_OK
        assert api.fmi2SetReal(c, vr, len(STATES), x0) == FMI3_OK
        assert not plant_fmu or api.fmi2SetReal(c, vf, 4, F) == FMI3_OK
        assert api.fmi2ExitInitializationMode(c) == FMI3_OK
        for k in range(n):
            assert api.fmi2DoStep(c, k * 1e-3, 1e-3, 1) == FMI3_OK
        assert api.fmi2GetReal(c, vr, len(STATES), out) == FMI3_OK
        return list(out)
    assert api.fmi3SetFloat64(c, vr, len(STATES), x0, len(STATES)) == FMI3_OK
    assert not plant_fmu or api.fmi3SetFloat64(c, vf, 4, F, 4) == FMI3_OK
    assert api.enter_initialization(c) == FMI3_OK
    assert api.fmi3ExitInitializationMode(c) == FMI3_OK
    for k in range(n):
        assert api.do_step(c, k * 1e-3, 1e-3) == FMI3_OK
    assert api.fmi3GetFloat64(c, vr, len(STATES), out, len(STATES)) == FMI3_OK
    return list(out)


def test_both_fmi_versions_of_both_fmus_link_into_one_binary(
        plant_fmu, quadrotor_fmu, plant_fmu3, quadrotor_fmu3, tmp_path):
    """The sources of the four FMUs (two models, two FMI versions) in one library:
    no symbol clashes (the FMI 3.0 core carries <modelIdentifier>_fmi3_), and
    each FMI 3.0 FMU, called by its prefixed names, steps exactly as its own
    binary and as the FMI 2.0 build of the same model in the same library."""
    lib = _link_all([(plant_fmu, 2), (quadrotor_fmu, 2), (plant_fmu3, 3), (quadrotor_fmu3, 3)],
                    tmp_path)
    names = _nm_defined(lib)
    assert all(n.startswith(("QuadrotorPlant_", "Quadrotor_")) for n in names)
    assert {"QuadrotorPlant_fmi2DoStep", "QuadrotorPlant_fmi3DoStep", "Quadrotor_fmi2DoStep",
            "Quadrotor_fmi3DoStep"} <= set(names)
    both = ctypes.CDLL(str(lib))
    for f2, f3 in ((plant_fmu, plant_fmu3), (quadrotor_fmu, quadrotor_fmu3)):
        api3 = fmu3_harness.Fmi3Api(both, f"{f3.identifier}_")
        c, messages, cb = api3.instantiate(f3)
        linked3 = _steps(api3, f3, c, 200, 3)
        api3.fmi3FreeInstance(c)
        own = fmu3_harness.Fmi3Api(fmu3_harness.binary(f3))
        c, messages, cb = own.instantiate(f3)
        shipped3 = _steps(own, f3, c, 200, 3)
        own.fmi3FreeInstance(c)
        api2 = fmu_harness.Fmi2Api(both, f"{f2.identifier}_")
        c, messages, cb = api2.instantiate(f2)
        linked2 = _steps(api2, f2, c, 200, 2)
        api2.fmi2FreeInstance(c)
        assert linked3 == shipped3 == linked2, f3.identifier  # bit for bit
    print(f"\none library, {len(names)} global symbols: both FMI versions of both FMUs, "
          "200 steps each bit for bit equal to their own binaries and to each other")


# ============================================================ the generated derivatives
def test_reverse_mode_and_parameter_direction_against_finite_differences():
    """The registry's plant_ode_vjp (x_bar, u_bar, p_bar = xdot_bar' J) and
    plant_ode_jvp_p (J_p dp) against central finite differences of plant_ode:
    an independent reference for what the FMI 3.0 FMU's adjoint and
    parameter derivatives compute."""
    ode, vjp, jvp_p = (registry.get(n) for n in ("plant_ode", "plant_ode_vjp",
                                                 "plant_ode_jvp_p"))
    rng = np.random.default_rng(17)
    realistic = {"tau_motor": 0.04, "drag_xy": 0.1, "drag_z": 0.05, "mass_error": 0.1,
                 "inertia_error": -0.1}
    for trial in range(10):
        x, u = _random_point(rng)
        # every other point on the realistic vehicle (motor lag, drag, model error)
        p = np.asarray(params.vector({"use_motor_limits": 0, **(realistic if trial % 2
                                                                 else {})}), float)
        z = np.concatenate([x, u, p])
        n = (plant.NX, plant.NU)

        def f(zz):
            return np.asarray(ode(zz[:n[0]], zz[n[0]:n[0] + n[1]], zz[n[0] + n[1]:])).ravel()
        # a relative step per entry: the parameters span 1e-3 .. 1e4
        steps = 1e-6 * np.maximum(1.0, np.abs(z))
        J = np.column_stack([(f(z + e) - f(z - e)) / (2 * s)
                             for e, s in ((np.eye(z.size)[j] * steps[j], steps[j])
                                          for j in range(z.size))])
        lag = n[0] + n[1] + params.INDEX["tau_motor"]
        if z[lag] == 0.0:
            # tau_motor = 0 is the switch of the lag (thrust = command, below it the same
            # branch; above it the thrust is F_act): the exact derivative is the branch's
            # own, the backward difference
            e = np.eye(z.size)[lag] * steps[lag]
            J[:, lag] = (f(z) - f(z - e)) / steps[lag]
        w, dp = rng.normal(size=plant.NX), rng.normal(size=params.NP) * np.abs(p)
        bars = np.concatenate([np.asarray(b).ravel() for b in vjp(x, u, p, w)])
        tol = 1e-6 * (1 + np.abs(J).max())
        np.testing.assert_allclose(bars, w @ J, rtol=0, atol=tol * np.abs(w).sum())
        np.testing.assert_allclose(np.asarray(jvp_p(x, u, p, dp)).ravel(),
                                   J[:, plant.NX + plant.NU:] @ dp, rtol=0,
                                   atol=tol * np.abs(dp).sum())


# ============================================================ CasADi's importer
def test_casadis_importer_reads_the_fmi3_plant(plant_fmu3, plant_fmu, record_property):
    """casadi.DaeBuilder imports the FMI 3.0 plant (its states, inputs and the
    right-hand side through fmi3 calls, the Jacobian through
    fmi3GetDirectionalDerivative): equal to the symbolic model's and to the
    import of the FMI 2.0 plant."""
    values = {"m": 0.7, "J_1": 6e-3, "use_motor_limits": 0}
    out = {}
    for f in (plant_fmu, plant_fmu3):
        dae = ca.DaeBuilder("plant", str(f.unzipdir))
        for k, v in values.items():
            dae.set(k, v)
        assert dae.x() == STATES and dae.u() == INPUTS
        ode = dae.create("f", ["x", "u"], ["ode"])
        out[f.md.fmiVersion] = (ode, ode.factory("J", ["x", "u"], ["jac:ode:x", "jac:ode:u"]))
    p = params.vector(values)
    rng = np.random.default_rng(9)
    err_f = err_j = 0.0
    for _ in range(10):
        x, u = _random_point(rng)
        want = np.asarray(registry.get("plant_ode")(x, u, p), float).ravel()
        exact = _jacobians(x, u, p)[:, :plant.NX + plant.NU]
        (f2, J2), (f3, J3) = out["2.0"], out["3.0"]
        got = np.asarray(f3(x, u), float).ravel()
        jac = np.hstack([np.asarray(a, float) for a in J3(x, u)])
        err_f = max(err_f, float(np.abs(got - want).max() / (1 + np.abs(want).max())))
        err_j = max(err_j, float(np.abs(jac - exact).max() / (1 + np.abs(exact).max())))
        assert np.array_equal(got, np.asarray(f2(x, u), float).ravel())
        assert np.array_equal(jac, np.hstack([np.asarray(a, float) for a in J2(x, u)]))
    print(f"\nCasADi import of the FMI 3.0 plant, 10 random points: right-hand side vs the "
          f"model {err_f:.1e}, Jacobian vs CasADi's exact {err_j:.1e}; equal to the FMI 2.0 "
          "import bit for bit")
    record_property("fmi3 casadi import rhs", err_f)
    record_property("fmi3 casadi import jacobian", err_j)
    assert err_f <= 1e-15 and err_j <= 1e-14


# ============================================================ the build
def test_both_versions_are_built_and_checked(tmp_path):
    """ensure_built / is_built need the FMI 3.0 FMUs too (a missing one means a
    rebuild), ``--check`` covers generated/fmi3/, and fmu_path refuses a version
    or an FMU that does not exist."""
    out = tmp_path / "build"
    shutil.copytree(codegen.ensure_built(), out)
    assert codegen.is_built(out)
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*.fmu")) == [
        "Quadrotor.fmu", "QuadrotorPlant.fmu", "fmi3/Quadrotor.fmu", "fmi3/QuadrotorPlant.fmu"]
    (out / "fmi3" / "Quadrotor.fmu").unlink()
    assert not codegen.is_built(out)
    gen = tmp_path / "generated"
    shutil.copytree(codegen.GENERATED, gen, ignore=shutil.ignore_patterns("__pycache__"))
    target = gen / "fmi3" / "QuadrotorPlant" / "buildDescription.xml"
    target.write_text(target.read_text().replace("C99", "C11"))
    assert codegen.stale_files(gen) == ["fmi3/QuadrotorPlant/buildDescription.xml"]
    with pytest.raises(ValueError, match="fmi_version must be one of"):
        codegen.fmu_path("Quadrotor", fmi_version=1)
    with pytest.raises(ValueError, match="no FMU named 'Quadcopter'"):
        codegen.fmu_path("Quadcopter", fmi_version=3)
