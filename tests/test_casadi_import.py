"""CasADi's own FMU importer on the plant FMU (issue 10, section 1).

``casadi.DaeBuilder(name, unzipped_folder)`` reads modelDescription.xml and
``dae.create`` calls the FMU's C through Model Exchange (states and inputs by
fmi2SetReal in Continuous-Time Mode, derivatives by fmi2GetReal, Jacobians by
fmi2GetDirectionalDerivative).  Three references: the symbolic model (the
registry's plant_ode and CasADi's exact Jacobian of it), and the FMU's own
directional derivatives through fmpy.
"""
from __future__ import annotations

import importlib.util
import zipfile

import casadi as ca
import numpy as np
import pytest

from mrpquad.codegen import PACKAGE_ROOT
from mrpquad.model import params, plant, registry


def _load_example():
    spec = importlib.util.spec_from_file_location(
        "fmu_in_casadi", PACKAGE_ROOT / "examples" / "fmu_in_casadi.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def unzipped(plant_fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("casadi_import")
    with zipfile.ZipFile(plant_fmu.path) as zf:
        zf.extractall(d)
    return d


def _imported(unzipped, values):
    dae = ca.DaeBuilder("plant", str(unzipped))
    for k, v in values.items():
        dae.set(k, v)
    assert dae.x() == [s.name for s in plant.STATES]
    assert dae.u() == [s.name for s in plant.INPUTS]
    f = dae.create("f", ["x", "u"], ["ode"])
    return f, f.factory("J", ["x", "u"], ["jac:ode:x", "jac:ode:u"])


def _fmu_jacobian(plant_fmu, values, x, u) -> np.ndarray:
    """d x_dot / d (x, u) from the FMU's fmi2GetDirectionalDerivative, by unit seeds."""
    run = plant_fmu.open("ME", **values)
    try:
        knowns = plant_fmu.states + plant_fmu.inputs
        run.set(**dict(zip(knowns, np.concatenate([x, u]))))
        vr_d = [plant_fmu.vr[n] for n in plant_fmu.derivatives]
        vr_k = [plant_fmu.vr[n] for n in knowns]
        cols = [run.fmu.getDirectionalDerivative(vr_d, vr_k, list(np.eye(len(knowns))[j]))
                for j in range(len(knowns))]
        assert not run.errors()
        return np.array(cols).T
    finally:
        run.close()


PARAMETER_SETS = {"defaults": {},
                  "other vehicle": {"m": 0.7, "J_1": 6e-3, "J_3": 1.1e-2, "c": 0.05,
                                    "use_motor_limits": 0},
                  # issue 11: motor lag, drag, model error
                  "realistic vehicle": {"tau_motor": 0.04, "drag_xy": 0.1, "drag_z": 0.05,
                                        "mass_error": 0.1, "inertia_error": -0.1}}


@pytest.mark.parametrize("case", list(PARAMETER_SETS))
def test_imported_plant_equals_the_model_and_its_derivatives(plant_fmu, unzipped, case,
                                                             record_property):
    values = PARAMETER_SETS[case]
    f, J = _imported(unzipped, values)
    p = params.vector(values)
    ode = registry.get("plant_ode")
    X, U = ca.SX.sym("x", plant.NX), ca.SX.sym("u", plant.NU)
    exact = ca.Function("exact", [X, U], [ca.jacobian(ode(X, U, p), ca.vertcat(X, U))])
    rng = np.random.default_rng(7)
    err_f = err_j = err_fmu = 0.0
    n = 20
    for i in range(n):
        x = np.concatenate([rng.uniform(-5, 5, 6), rng.normal(size=3) * rng.uniform(0.1, 1.5),
                            rng.uniform(-10, 10, 3), rng.uniform(0, 4, 4)])  # ..., F_act
        u = np.concatenate([rng.uniform(0, 5, 4), rng.uniform(-1, 1, 3),
                            rng.uniform(-0.05, 0.05, 3)])
        want = np.asarray(ode(x, u, p), float).ravel()
        got = np.asarray(f(x, u), float).ravel()
        err_f = max(err_f, float(np.abs(got - want).max() / (1 + np.abs(want).max())))
        Jx, Ju = (np.asarray(a, float) for a in J(x, u))
        J_ca = np.hstack([Jx, Ju])
        J_ex = np.asarray(exact(x, u), float)
        scale = 1 + np.abs(J_ex).max()
        err_j = max(err_j, float(np.abs(J_ca - J_ex).max() / scale))
        if i < 5:  # the FMU's own directional derivatives (a fresh instance each)
            err_fmu = max(err_fmu, float(np.abs(J_ca - _fmu_jacobian(plant_fmu, values, x, u))
                                          .max() / scale))
    print(f"\nCasADi import ({case}), {n} random points: right-hand side vs model "
          f"{err_f:.1e}, Jacobian vs CasADi's exact {err_j:.1e}, vs the FMU's "
          f"fmi2GetDirectionalDerivative {err_fmu:.1e} (scaled by 1 + max)")
    record_property(f"{case}: rhs", err_f)
    record_property(f"{case}: jacobian", err_j)
    record_property(f"{case}: vs fmu dd", err_fmu)
    assert err_f <= 1e-15
    assert err_j <= 1e-14
    assert err_fmu == 0.0  # the same C, called the same way


def test_optimal_control_on_the_imported_fmu_gives_the_symbolic_answer(plant_fmu, unzipped,
                                                                       record_property):
    """examples/fmu_in_casadi.py: the same recovery problem on the imported FMU and
    on the symbolic model, the same optimum."""
    ex = _load_example()
    values = {"J_2": 5.5e-3}
    a = ex.least_effort_recovery(ex.imported_ode(plant_fmu.path, unzipped, values), values)
    b = ex.least_effort_recovery(ex.symbolic_ode(values), values)
    assert a["status"] == b["status"] == "Solve_Succeeded"
    d_effort = abs(a["effort"] - b["effort"]) / b["effort"]
    d_x = float(np.abs(a["X"] - b["X"]).max())
    d_u = float(np.abs(a["U"] - b["U"]).max())
    print(f"\nrecovery OCP: effort {b['effort']:.9f} N^2 s ({b['iterations']} iterations); "
          f"imported FMU vs symbolic: effort {d_effort:.1e} (relative), trajectory {d_x:.1e}, "
          f"thrusts {d_u:.1e} N; FMU {a['wall_s']:.2f} s, symbolic {b['wall_s']:.2f} s")
    record_property("ocp effort relative difference", d_effort)
    record_property("ocp trajectory difference", d_x)
    assert d_effort < 1e-10 and d_x < 1e-8 and d_u < 1e-8
    # the problem is not trivial: the vehicle turns through 100 deg and loses height
    assert b["X"][7, 0] > 0.4 and b["height_lost"] > 0.1
    F_max = params.defaults()["r"] * params.defaults()["m"] * params.defaults()["g"] / 4
    assert b["U"].min() >= -1e-9 and b["U"].max() <= F_max + 1e-9
