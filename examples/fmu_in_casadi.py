"""The QuadrotorPlant FMU inside a CasADi optimal-control problem.

CasADi imports an FMU (``casadi.DaeBuilder(name, unzipped_folder)``), and
``dae.create`` turns it into a ``casadi.Function`` that calls the FMU's C code
(Model Exchange: ``fmi2SetReal`` on the states and inputs, ``fmi2GetReal`` on
the derivatives) and takes its derivatives from the FMU's own exact
``fmi2GetDirectionalDerivative``.  This script poses one small problem twice,
on the imported FMU and on the symbolic model (``model/plant.py`` through the
registry), and compares the answers.

The problem: a recovery in the pitch plane from a 100 deg tilt at rest to
upright and at rest after T = 1 s, with the least control effort (the vehicle of ``sim/bound.py``'s pitch-plane problem, posed as a
smooth problem with one optimum)::

    minimise   sum_k |F_k - F_hover|^2 T/N
    subject to x_{k+1} = RK4(x_k, F_k, T/N)   (all states, Eq 7-9; without motor
                                               lag the motors' F_act stay at rest)
               F_k = [u_+, u_-, u_-, u_+],  0 <= u_+, u_- <= F_max = r m g / 4
               x(0) = tilted by 100 deg about body y, at rest at the origin,
               x(T) = upright and at rest (sigma, omega, v zero; p free)

(the rear motors 1 and 4 pitch the body up about y, the front 2 and 3 down; the
start stays inside the unit ball of the MRP, so no shadow switch occurs).

Run it: ``python examples/fmu_in_casadi.py`` (it builds the FMU if needed and
prints both answers); ``tests/test_casadi_import.py`` runs it too.
"""
from __future__ import annotations

import math
import tempfile
import time
import zipfile
from types import SimpleNamespace

import casadi as ca
import numpy as np

from mrpquad.model import params, plant, registry

THETA0 = math.radians(100.0)  # start tilt about body y, rad


# ---------------------------------------------------------------- the two models
def imported_ode(fmu_path, unzipdir, values: dict) -> ca.Function:
    """``x_dot = f(x, u)`` of the FMU, imported by CasADi (parameters ``values``)."""
    with zipfile.ZipFile(fmu_path) as zf:
        zf.extractall(unzipdir)
    dae = ca.DaeBuilder("plant", str(unzipdir))
    for name, value in values.items():
        dae.set(name, value)
    return dae.create("f", ["x", "u"], ["ode"])


def symbolic_ode(values: dict) -> ca.Function:
    """The same right-hand side from the symbolic model (model.plant.ode)."""
    x, u = ca.MX.sym("x", plant.NX), ca.MX.sym("u", plant.NU)
    return ca.Function("f", [x, u], [registry.get("plant_ode")(x, u, params.vector(values))],
                       ["x", "u"], ["ode"])


# ---------------------------------------------------------------- the problem
def least_effort_recovery(ode: ca.Function, values: dict, N: int = 30,
                          T: float = 1.0) -> dict:
    """The recovery problem of the module docstring on ``ode``; returns the
    optimum (the effort, N^2 s), the trajectory, the least height on the way (m)
    and IPOPT's figures."""
    v = {**params.defaults(), **values}
    F_max = plant.max_motor_thrust(SimpleNamespace(**v))
    F_hover = v["m"] * v["g"] / 4
    opti = ca.Opti()
    X = opti.variable(plant.NX, N + 1)
    U = opti.variable(2, N)            # u_+ (motors 1, 4) and u_- (motors 2, 3)
    h = T / N
    zero_d = ca.DM.zeros(len(plant.DISTURBANCES))
    effort = 0
    for k in range(N):
        F = ca.vertcat(U[0, k], U[1, k], U[1, k], U[0, k])
        effort += h * ca.sumsqr(F - F_hover)
        u = ca.vertcat(F, zero_d)
        opti.subject_to(X[:, k + 1] == plant.rk4(lambda x: ode(x, u), X[:, k], h))
    x0 = np.zeros(plant.NX)
    x0[7] = math.tan(THETA0 / 4)       # sigma_2 of a rotation about y
    opti.subject_to(X[:, 0] == x0)
    opti.subject_to(X[3:12, N] == 0)   # upright and at rest (where it is)
    opti.subject_to(opti.bounded(0, ca.vec(U), F_max))
    opti.minimize(effort)
    # start: the attitude turned back linearly, the motors at hover
    guess = np.zeros((plant.NX, N + 1))
    guess[7] = np.linspace(x0[7], 0.0, N + 1)
    opti.set_initial(X, guess)
    opti.set_initial(U, np.full((2, N), F_hover))
    opti.solver("ipopt", {"print_time": False},
                {"print_level": 0, "sb": "yes", "tol": 1e-12, "max_iter": 500})
    t0 = time.perf_counter()
    sol = opti.solve()
    X_opt = np.asarray(sol.value(X))
    return {"effort": float(sol.value(effort)), "X": X_opt, "U": np.asarray(sol.value(U)),
            "height_lost": -float(X_opt[2].min()),
            "iterations": int(sol.stats()["iter_count"]),
            "status": sol.stats()["return_status"], "wall_s": time.perf_counter() - t0}


def main() -> None:
    from mrpquad.codegen import fmu_path
    values = {}                       # the parameter table's defaults
    with tempfile.TemporaryDirectory() as tmp:
        fmu = imported_ode(fmu_path("QuadrotorPlant"), tmp, values)
        a = least_effort_recovery(fmu, values)
    b = least_effort_recovery(symbolic_ode(values), values)
    for name, r in (("imported FMU", a), ("symbolic model", b)):
        print(f"{name:15s}: effort {r['effort']:.12f} N^2 s, height lost on the way "
              f"{r['height_lost']:.6f} m ({r['iterations']} IPOPT iterations, "
              f"{r['wall_s']:.2f} s, {r['status']})")
    print(f"difference: effort {abs(a['effort'] - b['effort']):.1e} N^2 s, trajectory "
          f"{np.abs(a['X'] - b['X']).max():.1e}, thrusts {np.abs(a['U'] - b['U']).max():.1e} N")


if __name__ == "__main__":
    main()
