"""Lee, Leok and McClamroch (CDC 2010), Section V: the quadrotor that starts
nearly upside down, flown by ``controller_variant = 2`` through Quadrotor.fmu.

Their vehicle and gains (m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377) kg m2,
rotors at d = 0.315 m from the centre, c_tau_f = 8.004e-4 m, k_x = 16 m,
k_v = 5.6 m, k_R = 8.81, k_Omega = 2.54), a hover at the origin with b1d = e1,
the start at rest at the origin with R(0) = [[1, 0, 0], [0, -0.9995, -0.0314],
[0, 0.0314, -0.9995]] (a turn of 178.2 deg about e1; the printed matrix is
orthogonal to 1.4e-5 and is taken as that turn).  Their motors are unlimited
(a negative thrust is allowed), so are these (``use_motor_limits = 0``).

In this project's frames (model/baseline_lee.py): their inertial and body
components are F = diag(1, -1, -1) times this project's, so the start is
C(0) = F R(0) F, which for a turn about e1 is R(0) itself; the rotors sit at
(+-d, +-d)/sqrt 2 here (the arm length is theirs; with unlimited motors the
mixer does not change the flight).

Run ``python examples/lee_flip.py [OUT_DIR]``: it flies 10 s at 1 kHz, draws
their figure's panels (the attitude error function Psi, the position error, the
angular velocity with the desired one, the thrust of each rotor by their
mixer) into ``OUT_DIR/lee_flip.png`` and prints how Psi and the position error
converge.
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

M_LEE = 4.34
#: their vehicle; the project's d is the offset (+-d, +-d) of a rotor, theirs the arm
VEHICLE = {"m": M_LEE, "J_1": 0.0820, "J_2": 0.0845, "J_3": 0.1377,
           "d": 0.315 / math.sqrt(2), "c": 8.004e-4}
GAINS = {"lee_k_x": 16 * M_LEE, "lee_k_v": 5.6 * M_LEE, "lee_k_R": 8.81, "lee_k_Omega": 2.54}
SWITCHES = {"controller_variant": 2, "use_motor_limits": 0, "attitude_source": 0,
            "baseline_heading": 0.0, "baseline_ndo": 0}
#: R(0) as printed (their frames)
R0_PRINTED = np.array([[1, 0, 0], [0, -0.9995, -0.0314], [0, 0.0314, -0.9995]])
F = np.diag([1.0, -1.0, -1.0])


def start_rotation() -> np.ndarray:
    """Their R(0) as the rotation it rounds: the turn about e1 by atan2(0.0314, -0.9995)."""
    angle = math.atan2(R0_PRINTED[2, 1], R0_PRINTED[1, 1])
    return Rotation.from_rotvec([angle, 0.0, 0.0]).as_matrix()


def scenario(duration: float = 10.0):
    from mrpquad.sim import scenarios
    C0 = F @ start_rotation() @ F                  # this project's body-to-inertial matrix
    sigma0 = Rotation.from_matrix(C0).as_mrp()    # R(sigma) = C^T
    start = {"p_x": 0.0, "p_y": 0.0, "p_z": 0.0, **{f"sigma_{i + 1}": float(sigma0[i])
                                                     for i in range(3)}}
    return scenarios.Scenario(
        name="lee-flip", description="Lee et al. 2010, Section V: the flip from nearly "
        "upside down, their vehicle and gains", params={**VEHICLE, **GAINS, **SWITCHES},
        start=start, reference="hover", reference_args={"x": 0.0, "y": 0.0, "z": 0.0},
        disturbance="none", duration=duration, transient=duration)


@dataclass
class Flip:
    """The flight and what their figure shows, per logged row."""

    t: np.ndarray
    psi: np.ndarray          #: attitude error function
    e_x: np.ndarray          #: position error, their frame (rows, 3), m
    omega: np.ndarray        #: angular velocity, their body frame, rad/s
    rotor: np.ndarray        #: thrust of each rotor by their mixer, N
    log: object


def lee_mixer() -> np.ndarray:
    """Their [f, M] = A [f_1..f_4] (rotors on the body axes, b3 down)."""
    d, c = 0.315, VEHICLE["c"]
    return np.array([[1, 1, 1, 1], [0, -d, 0, d], [d, 0, -d, 0], [-c, c, -c, c]], float)


def fly(duration: float = 10.0, rate: float = 1000.0) -> Flip:
    from mrpquad.sim import flight
    log = flight.fly(scenario(duration), rate=rate, estimator="none")
    t = log.column("t")
    sig = log.columns(["sigma_1", "sigma_2", "sigma_3"])
    sig_d = log.columns(["sigma_c_1", "sigma_c_2", "sigma_c_3"])   # the law's R_d
    ang = (Rotation.from_mrp(sig_d).inv() * Rotation.from_mrp(sig)).magnitude()
    e_x = (log.columns(["p_x", "p_y", "p_z"]) - log.columns(["p_d_x", "p_d_y", "p_d_z"])) @ F
    omega = log.columns(["omega_1", "omega_2", "omega_3"]) @ F
    f = log.column("f_B")
    tau = log.columns(["tau_1", "tau_2", "tau_3"]) @ F                # their M
    rotor = np.linalg.solve(lee_mixer(), np.column_stack([f, tau]).T).T
    return Flip(t, 1 - np.cos(ang), e_x, omega, rotor, log)


def figure(flip: Flip, path) -> None:
    """Their figure's four panels."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(2, 2, figsize=(11, 7.5))
    axs[0, 0].semilogy(flip.t, np.maximum(flip.psi, 1e-16))
    axs[0, 0].set_ylabel("attitude error function $\\Psi$")
    for i, lab in enumerate("xyz"):
        axs[0, 1].plot(flip.t, flip.e_x[:, i], label=f"$e_{{x,{lab}}}$ (their frame)")
        axs[1, 0].plot(flip.t, flip.omega[:, i], label=f"$\\Omega_{i + 1}$")
    for i in range(4):
        axs[1, 1].plot(flip.t, flip.rotor[:, i], label=f"$f_{i + 1}$")
    axs[0, 1].set_ylabel("position error [m]")
    axs[1, 0].set_ylabel("angular velocity [rad/s]")
    axs[1, 1].set_ylabel("rotor thrust [N] (their mixer)")
    for ax in axs.ravel():
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
    for ax in (axs[0, 1], axs[1, 0], axs[1, 1]):
        ax.legend(fontsize=8)
    fig.suptitle("Lee, Leok, McClamroch (CDC 2010), Section V: recovery from nearly upside "
                 "down (controller_variant = 2 through Quadrotor.fmu)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary(flip: Flip) -> dict:
    t = flip.t
    err = np.linalg.norm(flip.e_x, axis=1)
    below = np.flatnonzero(flip.psi > 1e-2)
    return {"psi_0": float(flip.psi[0]), "psi_end": float(flip.psi[-1]),
            "psi_below_0.01_from": float(t[below[-1] + 1]) if below.size else 0.0,
            "max_position_error": float(err.max()), "position_error_end": float(err[-1]),
            "rotor_thrust_range": (float(flip.rotor.min()), float(flip.rotor.max()))}


def main(out_dir=".") -> dict:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    flip = fly()
    figure(flip, out / "lee_flip.png")
    s = summary(flip)
    print(f"Psi {s['psi_0']:.4f} at t = 0, below 0.01 from t = {s['psi_below_0.01_from']:.2f} s, "
          f"{s['psi_end']:.1e} at 10 s; position error at most {s['max_position_error']:.3f} m, "
          f"{s['position_error_end']:.1e} m at 10 s; rotor thrusts "
          f"{s['rotor_thrust_range'][0]:.1f}..{s['rotor_thrust_range'][1]:.1f} N; "
          f"wrote {out / 'lee_flip.png'}")
    return s


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
