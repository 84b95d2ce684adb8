"""Record the ideal vehicle's trajectories as the FMUs of this checkout fly them.

The realistic vehicle (issue 11: motor lag, drag, model error) must leave the
ideal vehicle's results unchanged, bit for bit, at its default parameters.
"Unchanged" needs a record of what the FMUs did before the change: this script
flies a fixed set of runs and writes every plant state (``p, v, sigma, omega``)
at every communication point to ``tests/data/ideal_vehicle.npz``, together with
the commit and the platform it was produced on.  It was run on main *before* the
realistic vehicle entered the model: first on c192f0d, then on 5569409 (the new
FMI layer), which recorded the same trajectories bit for bit; the file holds the
second (``commit`` in the file).  ``tests/test_realistic.py`` flies the same runs
with the FMUs of the checkout and compares.

Usage (in a checkout whose FMUs are to be recorded)::

    python scripts/ideal_reference.py [--out tests/data/ideal_vehicle.npz]

The runs drive the FMUs through fmpy directly, so they depend on nothing but the
FMUs' variable names (the names contract of the README, "The FMUs"):

* ``plant_cs``: QuadrotorPlant, Co-Simulation, 2 s at 1 kHz (2 substeps) from
  the paper's start (inverted, 2 pi rad/s about y) with motor commands that cross
  both motor limits and a sinusoidal force and torque disturbance;
* ``plant_me``: QuadrotorPlant, Model Exchange, ``der(x)`` at 64 seeded random
  states and inputs;
* ``variant0``, ``variant1``: Quadrotor, the paper's flight (figure-8, the paper's
  wind) for 3 s at 1 kHz with the true attitude, motors limited, flown by the
  paper's law (``controller_variant = 0``) and by the limits-aware variant (1);
* ``ekf_flight``: the ``limited`` scenario for 3 s with the sensors and the MRP-EKF
  in the loop (``sim.flight.fly``, seed 0): the states and the estimate.
"""
from __future__ import annotations

import argparse
import ctypes
import math
import platform
import subprocess
from pathlib import Path

import numpy as np

STATE_NAMES = [f"p_{a}" for a in "xyz"] + [f"v_{a}" for a in "xyz"] \
    + [f"sigma_{i}" for i in "123"] + [f"omega_{i}" for i in "123"]
PAPER_START = {"p_x": 2.0, "p_y": 2.0, "p_z": 8.0, "sigma_1": 0.0, "sigma_2": 1.0,
               "sigma_3": 0.0, "omega_1": 0.0, "omega_2": 2 * math.pi, "omega_3": 0.0}
H = 1e-3
#: every SUBSAMPLE-th row of a trajectory is stored beside its hash
SUBSAMPLE = 50


def digest(a: np.ndarray) -> str:
    """SHA-256 of an array's float64 little-endian bytes, row-major."""
    import hashlib
    return hashlib.sha256(np.ascontiguousarray(a, dtype="<f8").tobytes()).hexdigest()


def plant_inputs(k: int) -> dict:
    """Motor commands (N) crossing both limits [0, 4.02] and a disturbance, at step k."""
    t = k * H
    F = {f"F_{i + 1}": 2.0 + 3.0 * math.sin(7.0 * t + i) for i in range(4)}
    d = {"d_x": 0.3 * math.sin(3 * t), "d_y": -0.2, "d_z": 0.1 * math.cos(5 * t),
         "tau_d_1": 0.01, "tau_d_2": -0.02 * math.sin(2 * t), "tau_d_3": 0.005}
    return {**F, **d}


def _open(path, kind, name, values):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model, FMU2Slave
    md = read_model_description(str(path))
    unzip = extract(str(path))
    cls = FMU2Slave if kind == "CS" else FMU2Model
    fmu = cls(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier
              if kind == "CS" else md.modelExchange.modelIdentifier, instanceName=name)
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}

    def set_values(vals):
        reals = [(vr[n], float(v)) for n, v in vals.items() if types[n] == "Real"]
        ints = [(vr[n], int(v)) for n, v in vals.items() if types[n] == "Integer"]
        if reals:
            fmu.setReal([a for a, _ in reals], [b for _, b in reals])
        if ints:
            fmu.setInteger([a for a, _ in ints], [b for _, b in ints])

    set_values(values)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr, set_values, md


def run_plant_cs(path) -> np.ndarray:
    fmu, vr, set_values, _ = _open(path, "CS", "ref_cs", {**PAPER_START, "n_substeps": 2,
                                                            "use_motor_limits": 1})
    states = [vr[n] for n in STATE_NAMES]
    rows = [fmu.getReal(states)]
    for k in range(2000):
        set_values(plant_inputs(k))
        fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        rows.append(fmu.getReal(states))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def run_plant_me(path) -> tuple[np.ndarray, np.ndarray]:
    fmu, vr, set_values, md = _open(path, "ME", "ref_me", {"use_motor_limits": 1})
    fmu.enterContinuousTimeMode()
    nx = len(md.derivatives)
    buf = (ctypes.c_double * nx)()
    fmu.getContinuousStates(buf, nx)
    start_x = list(buf)
    rng = np.random.default_rng(11)
    inputs = ["F_1", "F_2", "F_3", "F_4", "d_x", "d_y", "d_z", "tau_d_1", "tau_d_2", "tau_d_3"]
    ders = [vr[f"der({n})"] for n in STATE_NAMES]
    points, out = [], []
    for _ in range(64):
        x = rng.normal(size=12) * np.r_[5, 5, 5, 2, 2, 2, 0.5, 0.5, 0.5, 6, 6, 6]
        u = rng.normal(size=10) * np.r_[3, 3, 3, 3, 0.5, 0.5, 0.5, 0.02, 0.02, 0.02] \
            + np.r_[2, 2, 2, 2, 0, 0, 0, 0, 0, 0]
        # the first 12 continuous states are p, v, sigma, omega (any states after them,
        # e.g. the motor thrusts of the realistic vehicle, keep their start values)
        full = np.array(start_x, float)
        full[:12] = x
        fmu.setContinuousStates((ctypes.c_double * nx)(*full), nx)
        set_values(dict(zip(inputs, u)))
        points.append(np.r_[x, u])
        out.append(fmu.getReal(ders))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(points), np.array(out)


def run_quadrotor(path, variant: int) -> np.ndarray:
    from mrpquad.sim import disturbances, trajectories
    values = {**PAPER_START, "use_motor_limits": 1, "use_recovery": 1, "attitude_source": 0,
              "controller_variant": variant}
    fmu, vr, set_values, _ = _open(path, "CS", f"ref_v{variant}", values)
    n = 3000
    t = np.arange(n + 1) * H
    ref = trajectories.figure8(t)
    dist = disturbances.paper(t)
    ref_names = [f"{a}_{c}" for a in ("p_d", "v_d", "a_d") for c in "xyz"]
    dist_names = ["d_x", "d_y", "d_z", "tau_d_1", "tau_d_2", "tau_d_3"]
    states = [vr[nm] for nm in STATE_NAMES]
    est = [f"sigma_hat_{i}" for i in "123"] + [f"omega_hat_{i}" for i in "123"]
    rows = [fmu.getReal(states)]
    for k in range(n):
        x = rows[-1]
        set_values({**dict(zip(ref_names, ref[k])), **dict(zip(dist_names, dist[k])),
                    **dict(zip(est, x[6:12]))})
        fmu.doStep(currentCommunicationPoint=t[k], communicationStepSize=H)
        rows.append(fmu.getReal(states))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def run_ekf_flight() -> np.ndarray:
    """The ``limited`` scenario with the sensors and the MRP-EKF in the loop (seed 0),
    3 s: every plant state and the estimate inputs at every communication point."""
    from mrpquad.sim import flight, scenarios
    log = flight.fly(scenarios.get("limited"), duration=3.0, seed=0)
    names = STATE_NAMES + [f"sigma_hat_{i}" for i in "123"] + [f"omega_hat_{i}" for i in "123"]
    return np.column_stack([log.column(n) for n in names])


def main() -> None:
    from mrpquad import codegen
    from mrpquad.codegen import build
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=Path("tests/data/ideal_vehicle.npz"))
    a = ap.parse_args()
    codegen.ensure_built()
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                            cwd=codegen.PACKAGE_ROOT).stdout.strip()
    plant, quad = codegen.fmu_path("QuadrotorPlant"), codegen.fmu_path("Quadrotor")
    me_points, me_der = run_plant_me(plant)
    data = {"plant_cs": run_plant_cs(plant), "plant_me_points": me_points,
            "plant_me_der": me_der, "variant0": run_quadrotor(quad, 0),
            "variant1": run_quadrotor(quad, 1), "ekf_flight": run_ekf_flight()}
    meta = {"commit": commit, "platform": platform.platform(), "machine": platform.machine(),
            "compiler": repr(build.flags_fingerprint())}
    # the trajectories by their SHA-256 (bit for bit) and every SUBSAMPLE-th row (to say
    # where and by how much a changed one differs); the ME points and derivatives in full
    stored = {}
    for k, v in data.items():
        if k.startswith("plant_me"):
            stored[k] = v
        else:
            stored[f"{k}_sha256"] = np.array(digest(v))
            stored[f"{k}_rows"] = v[::SUBSAMPLE]
    a.out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(a.out, **stored, **{f"meta_{k}": np.array(v) for k, v in meta.items()})
    print(f"wrote {a.out} ({a.out.stat().st_size} bytes) from commit {commit}")
    for k, v in data.items():
        print(f"  {k}: {v.shape}")


if __name__ == "__main__":
    main()
