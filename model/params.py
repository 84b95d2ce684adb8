"""The one parameter table of mrpquad.

Every number that a user may change is written here once, with its unit, its
bounds and where it comes from.  Everything else is derived from this table:
the CasADi functions read their parameters by name (:func:`model.symbols.symbols`), codegen
renders ``modelDescription.xml`` and the C start values from it, and the Python
side takes its defaults and the CLI its help text from it.

The parameter vector ``p`` that every generated function takes is this table
in order (:data:`NAMES`), integer parameters included as doubles.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping


#: What each group of parameters is for -> the FMUs that expose its parameters.
#: The vehicle and the solver are in both FMUs, the controller (and its
#: observers) only in the closed-loop one, the sensors and the EKF (Python side) in none.
GROUP_FMUS: Mapping[str, tuple[str, ...]] = {
    "plant": ("QuadrotorPlant", "Quadrotor"),
    "solver": ("QuadrotorPlant", "Quadrotor"),
    "observer": ("Quadrotor",),
    "controller": ("Quadrotor",),
    "estimator": (),
}


@dataclass(frozen=True)
class Param:
    """One row of the parameter table.

    ``lower``/``upper`` are the admissible range; ``lower_open``/``upper_open``
    make that end exclusive (``m > 0`` rather than ``m >= 0``).  ``group`` says
    what the parameter is for (a key of :data:`GROUP_FMUS`); :attr:`fmus`, the
    FMUs that expose it, follows from it.
    """

    name: str
    default: float
    unit: str
    description: str
    group: str
    source: str
    type: str = "Real"  # "Real" or "Integer" in the FMU
    lower: float | None = None
    upper: float | None = None
    lower_open: bool = False
    upper_open: bool = False

    def __post_init__(self) -> None:
        if self.group not in GROUP_FMUS:
            raise ValueError(f"parameter {self.name}: unknown group {self.group!r} "
                             f"(known: {', '.join(GROUP_FMUS)})")

    @property
    def fmus(self) -> tuple[str, ...]:
        """The FMUs that expose this parameter (from its group)."""
        return GROUP_FMUS[self.group]

    def check(self, value: float) -> None:
        """Raise ``ValueError`` naming the parameter and the bound it breaks."""
        if not math.isfinite(value):
            raise ValueError(f"{self.name} = {value} is not finite")
        if self.type == "Integer" and value != int(value):
            raise ValueError(f"{self.name} = {value} must be an integer")
        if self.lower is not None:
            if self.lower_open and not value > self.lower:
                raise ValueError(f"{self.name} = {value} violates {self.name} > {self.lower:g}")
            if not self.lower_open and not value >= self.lower:
                raise ValueError(f"{self.name} = {value} violates {self.name} >= {self.lower:g}")
        if self.upper is not None:
            if self.upper_open and not value < self.upper:
                raise ValueError(f"{self.name} = {value} violates {self.name} < {self.upper:g}")
            if not self.upper_open and not value <= self.upper:
                raise ValueError(f"{self.name} = {value} violates {self.name} <= {self.upper:g}")

    @property
    def bounds_text(self) -> str:
        """The admissible range as a readable inequality, e.g. ``0 < m``."""
        parts = []
        if self.lower is not None:
            parts.append(f"{self.lower:g} {'<' if self.lower_open else '<='} ")
        parts.append(self.name)
        if self.upper is not None:
            parts.append(f" {'<' if self.upper_open else '<='} {self.upper:g}")
        return "".join(parts)


_POS = dict(lower=0.0, lower_open=True)
_SWITCH = dict(type="Integer", lower=0, upper=1)

#: The table.  Order defines the layout of the parameter vector ``p``.
PARAMS: tuple[Param, ...] = (
    # --- vehicle (Fig 4 of the paper) -------------------------------------
    Param("m", 0.429, "kg", "vehicle mass", "plant", "Fig 4", **_POS),
    Param("d", 0.1785, "m",
          "arm offset: motor i sits at (+-d, +-d, 0) in the body frame (Eq 10, Eq 66)",
          "plant", "Fig 4", **_POS),
    Param("c", 0.03, "m", "yaw moment per unit thrust (moment-force coefficient, Eq 10)",
          "plant", "Fig 4", lower=0.0),
    Param("r", 3.82, "1", "thrust-to-weight ratio; each motor gives at most r m g / 4",
          "plant", "Fig 4", **_POS),
    Param("J_1", 4.238e-3, "kg.m2", "principal moment of inertia about body x", "plant",
          "Fig 4", **_POS),
    Param("J_2", 4.986e-3, "kg.m2", "principal moment of inertia about body y", "plant",
          "Fig 4", **_POS),
    Param("J_3", 8.804e-3, "kg.m2", "principal moment of inertia about body z", "plant",
          "Fig 4", **_POS),
    Param("g", 9.81, "m/s2", "gravitational acceleration along -z of the inertial frame",
          "plant", "not given in the paper; standard value", lower=0.0),
    Param("use_motor_limits", 1, "1",
          "1: each motor thrust F_i is held in [0, r m g / 4]; 0: thrusts are unlimited",
          "plant", "motor bound from r of Fig 4", **_SWITCH),
    # --- the realistic vehicle (issue 11, model/plant.py); each default is the ideal
    # vehicle of the paper, so that the defaults reproduce its results bit for bit ---
    # Motor lag: a propeller's thrust follows its command as a first-order lag; for a
    # vehicle of this size (0.43 kg, ~8-10 inch propellers) the time constant from a
    # thrust-stand step is 20-60 ms (RotorPy's Hummingbird: 50 ms; PX4's SITL iris:
    # ~37 ms).  0 means no lag: the thrust is the limited command, exactly.
    Param("tau_motor", 0.0, "s",
          "time constant of the first-order motor lag dF_act/dt = (F_i - F_act_i)/tau_motor "
          "(F_i after the limits); 0: no lag, the thrust is the command",
          "plant", "project choice (issue 11): 0 = the paper's ideal motors",
          lower=0.0, upper=1.0),
    # Linear drag in body axes, -R^T diag(drag_xy, drag_xy, drag_z) R v: to first order
    # the lumped rotor drag of RotorPy (induced drag and blade flapping, proportional to
    # the speed through the rotor plane).  0.1 N s/m in the plane is 0.23 (m/s2)/(m/s)
    # for 0.43 kg: a 1 m/s flight loses about 0.1 N, a quarter of a motor's hover thrust.
    Param("drag_xy", 0.0, "N.s/m",
          "linear drag coefficient in the body x-y plane (the rotor plane)",
          "plant", "project choice (issue 11): 0 = the paper's drag-free vehicle",
          lower=0.0),
    Param("drag_z", 0.0, "N.s/m",
          "linear drag coefficient along the body z axis (the thrust axis)",
          "plant", "project choice (issue 11): 0 = the paper's drag-free vehicle",
          lower=0.0),
    # Model error: m and J_i are what the controller and the EKF believe; the simulated
    # vehicle's mass is m (1 + mass_error), its inertia J_i (1 + inertia_error).
    Param("mass_error", 0.0, "1",
          "relative error of the believed mass: the true mass is m (1 + mass_error)",
          "plant", "project choice (issue 11): 0 = the model is exact",
          lower=-1.0, upper=1.0, lower_open=True),
    Param("inertia_error", 0.0, "1",
          "relative error of the believed inertia: the true inertia is J_i (1 + "
          "inertia_error), i = 1, 2, 3",
          "plant", "project choice (issue 11): 0 = the model is exact",
          lower=-1.0, upper=1.0, lower_open=True),
    # --- fixed-step solver of the FMUs -----------------------------------
    Param("n_substeps", 1, "1",
          "RK4 substeps per communication step of the co-simulation solver",
          "solver", "project choice", type="Integer", lower=1, upper=10000),
    # --- disturbance observers (Section IV), Quadrotor FMU only ---------------
    # The paper gives no observer gains.  Both are 10 1/s: the estimation error
    # decays as exp(-10 t) (Eq 31), i.e. 100 times faster than the disturbances
    # of Section VII (0.1 rad/s, tracked with ~1 % amplitude error), faster than
    # the outer loop (its linearised poles are -1.8 and -5.7 rad/s with the paper's
    # gains), and slow enough that L h << 2.78 (RK4 stability of the controller
    # states) for any communication step up to 0.1 s and that measurement noise is
    # amplified only by m L (N per m/s) and L_r J (N m per rad/s).
    Param("L", 10.0, "1/s",
          "force disturbance observer gain; the estimate d_hat converges as exp(-L t) "
          "(Eq 24-28)",
          "observer", "not given in the paper; project choice (model/params.py)",
          **_POS),
    Param("L_r", 10.0, "1/s",
          "torque disturbance observer gain; tau_d_hat converges as exp(-L_r t) (Eq 32)",
          "observer", "not given in the paper; project choice (model/params.py)",
          **_POS),
    # --- outer loop (Eq 38), gains of Section VII ------------------------------
    Param("K_p", 4.0, "1/m", "outer-loop position gain inside tanh (Eq 38)",
          "controller", "Section VII", **_POS),
    Param("K_d", 3.0, "s/m", "outer-loop velocity gain inside tanh (Eq 38)",
          "controller", "Section VII", **_POS),
    Param("lambda_1", 2.5, "m/s2",
          "bound of the position term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 < g",
          "controller", "Section VII", **_POS),
    Param("lambda_2", 2.5, "m/s2",
          "bound of the velocity term of U_t (Eq 38); Eq 50 needs lambda_1 + lambda_2 < g",
          "controller", "Section VII", **_POS),
    # --- command filter (Eq 51) --------------------------------------------------
    # Not given in the paper.  zeta = 1 (critically damped): the step response of
    # sigma_c never overshoots, so sigma_c stays on the segment between its start
    # and sigma_d (inside the unit ball, no shadow switch of sigma_c in normal
    # flight).  omega_n = 10 rad/s: above the outer loop's poles (1.8, 5.7 rad/s) so
    # sigma_c lags sigma_d little (tau = 2 zeta / omega_n = 0.2 s), while the
    # feed-forward J omega_c_dot of a 0.4 MRP step (~ 4 omega_n^2 0.4 J = 0.8 N m)
    # stays below the torque the motors can give (2 d r m g / 4 = 1.4 N m).
    Param("zeta", 1.0, "1", "damping ratio of the command filter (Eq 51)",
          "controller", "not given in the paper; project choice (model/params.py)",
          **_POS),
    Param("omega_n", 10.0, "rad/s", "natural frequency of the command filter (Eq 51)",
          "controller", "not given in the paper; project choice (model/params.py)",
          **_POS),
    # --- inner loop (Eq 53-63), gains of Section VII -----------------------------
    Param("K_r", 5.0, "N.m", "attitude gain K_r (times identity) of the inner loop (Eq 56, 63)",
          "controller", "Section VII", **_POS),
    Param("Q_r", 2.0, "N.m.s",
          "rate gain, the paper's Q-acute (times identity) of the inner loop (Eq 61, 63)",
          "controller", "Section VII", **_POS),
    Param("K_I", 0.003, "1/(kg.m2)",
          "integral gain K_I (times identity) of the inner loop (Eq 56-63)",
          "controller", "Section VII", **_POS),
    Param("use_exact_feedforward", 1, "1",
          "1: feed-forward J (R_e omega_c_dot - S(omega) R_e omega_c) (exact, docs/errata.md); "
          "0: the paper's printed J (omega_c_dot - S(omega) omega_c) (Eq 63)",
          "controller", "docs/errata.md erratum of Eq 62/63", **_SWITCH),
    # --- up-down recovery (Section VI, Eq 65-67) ----------------------------------
    # alpha is not given in the paper.  The recovery ends at the cone still turning
    # fast (~30 rad/s from an inverted start) and the nominal law then has to brake,
    # overshooting towards 90 deg; a low floor alpha reduces the push late in the turn
    # and with it the overshoot and the height lost.  Closed loop with the paper's
    # gains, h = 1 ms, from rest at 45/90/135/179 deg tilt, height lost for alpha =
    # 0.05: 0.07/0.13/0.39/1.75 m, 0.1: 0.05/0.12/0.40/1.88 m, 0.2: 0.03/0.09/0.41/2.4 m,
    # 0.5: 0.00/0.05/0.58/4.7 m; the Section VII start loses 1.8 m with 0.1 and 6.4 m
    # with 0.5.  Below 0.1 the gain at large tilts is marginal while mid tilts (where
    # the thrust near the cone must carry the weight) start to lose more: 0.1.  (With
    # use_motor_limits = 0 alpha hardly matters: 0.76 m lost with 0.1, 0.71 m with 0.5.)
    Param("alpha", 0.1, "1",
          "recovery thrust fraction: F_i = alpha T_m/4 + (1 - alpha) T_m/4 phi/180 (Eq 67)",
          "controller", "not given in the paper; project choice (model/params.py)",
          lower=0.0, upper=1.0, lower_open=True, upper_open=True),
    Param("cone_angle", 30.0, "deg",
          "tilt below which the recovery of Section VI ends for good (Eq 65-67)",
          "controller", "Section VI", lower=0.0, upper=180.0, lower_open=True, upper_open=True),
    Param("use_recovery", 1, "1",
          "1: Section VI's up-down recovery from the start of the flight until the tilt "
          "first drops to cone_angle; 0: off",
          "controller", "Section VI", **_SWITCH),
    Param("attitude_source", 0, "1",
          "0: the controller uses the true attitude and rate; 1: the estimate inputs "
          "sigma_hat, omega_hat (position and velocity are always the true ones)",
          "controller", "project choice", **_SWITCH),
    # --- sensors and MRP-EKF (Section III), Python side only -------------------------
    # The paper gives no noise levels, rates, P0 or Q.  A small quadrotor's attitude
    # solution from accelerometer + magnetometer: tilt from a vibration-filtered
    # accelerometer ~0.5-1 deg, heading from a magnetometer 1-2 deg; 1 deg per axis
    # (isotropic, body axes) as the representative figure, at 100 Hz (the usual output
    # rate of small-UAV magnetometers, 75-155 Hz).  MEMS gyros (MPU-6000, ICM-20602
    # class) have 0.004-0.01 deg/s/sqrt(Hz), 0.1-0.2 deg/s over a 500 Hz band; motor
    # vibration on a small frame raises that several times: 0.01 rad/s (0.57 deg/s),
    # sampled every communication step (1 kHz with h = 1 ms).  Process noise: the
    # angular acceleration the model misses (thrust errors of ~5 % of hover thrust on
    # two motors give 0.05 * 1.05 N * 2 * 0.1785 m / J_1 = 4.4 rad/s2, plus the error
    # of the torque-disturbance estimate), 5 rad/s2 white over each sample.  P0: the
    # flight starts the filter from the first measurement, whose MRP error is
    # (1 + |sigma|^2)/4 * 1 deg <= 0.0087 (attitude) and 0.01 rad/s (rate): 0.01 and
    # 0.02 rad/s cover it at any attitude.
    Param("sensor_attitude_std", math.radians(1.0), "rad",
          "standard deviation of each body-axis component of the rotation-vector error "
          "of the attitude solution (accelerometer + magnetometer)",
          "estimator", "project choice (model/params.py): small-UAV accel + mag solution",
          **_POS),
    Param("sensor_attitude_rate", 100.0, "1/s",
          "rate of the attitude solution, Hz; it arrives every "
          "round(communication rate / sensor_attitude_rate) steps (at least every step)",
          "estimator", "project choice (model/params.py): typical magnetometer rate",
          **_POS),
    Param("sensor_gyro_std", 0.01, "rad/s",
          "standard deviation of the gyro noise per axis; the gyro is sampled every "
          "communication step",
          "estimator", "project choice (model/params.py): MEMS gyro with vibration",
          **_POS),
    Param("sensor_shadow_threshold", 0.9, "1",
          "an attitude solution with |sigma| above this (rotation > 4 atan(0.9) = 167 deg) "
          "is reported in the shadow set with probability sensor_shadow_probability",
          "estimator", "project choice (model/params.py): exercises the residual rule "
          "of Section III near 180 deg", lower=0.0, upper=1.0),
    Param("sensor_shadow_probability", 0.5, "1",
          "probability, per attitude sample with |sigma| above sensor_shadow_threshold, "
          "that the solver reports it in the shadow set",
          "estimator", "project choice (model/params.py): either set equally likely",
          lower=0.0, upper=1.0),
    Param("ekf_omega_dot_std", 5.0, "rad/s2",
          "process noise of the rate equation: standard deviation of the unmodelled "
          "angular acceleration, white over each sample (Q = std^2 Ts I, Eq 12, 17)",
          "estimator", "project choice (model/params.py): ~5 % thrust error",
          **_POS),
    Param("ekf_P0_sigma_std", 0.01, "1",
          "initial standard deviation of each MRP component of the estimate (P0)",
          "estimator", "project choice (model/params.py): error of the first attitude "
          "solution", **_POS),
    Param("ekf_P0_omega_std", 0.02, "rad/s",
          "initial standard deviation of each body-rate component of the estimate (P0)",
          "estimator", "project choice (model/params.py): twice the gyro noise",
          **_POS),
    # --- imperfect sensors of the realistic vehicle (issue 11, sim/sensors.py) ---------
    # A MEMS gyro's bias after start-up calibration: ICM-20602 class +-1 deg/s zero-rate
    # offset, drifting with temperature; 0.02 rad/s (1.1 deg/s) as the standard
    # deviation of the constant bias drawn for each flight.  The attitude solution of a
    # small autopilot arrives a few ms to tens of ms late (filtering of the accelerometer,
    # the magnetometer's conversion, the solver): the solution of time t - latency
    # arrives at t, rounded to the communication step.
    Param("gyro_bias", 0.0, "rad/s",
          "standard deviation of the gyro bias, a constant per flight and axis drawn from "
          "the seed; 0: no bias",
          "estimator", "project choice (issue 11): 0 = the paper's unbiased gyro",
          lower=0.0),
    Param("attitude_latency", 0.0, "s",
          "latency of the attitude solution: the solution of time t - attitude_latency "
          "arrives at t (rounded to the communication step); 0: none",
          "estimator", "project choice (issue 11): 0 = the paper's instant solution",
          lower=0.0, upper=1.0),
    Param("ekf_gyro_bias", 0, "1",
          "1: the MRP-EKF estimates the gyro bias (state [sigma, omega, b]); 0: it does not "
          "(state [sigma, omega])",
          "estimator", "project choice (issue 11)", **_SWITCH),
    Param("ekf_latency_compensation", 1, "1",
          "1: the MRP-EKF fuses a late attitude solution at its own time and propagates "
          "the estimate forward again (sim/latency.py); 0: as if it were current (naive)",
          "estimator", "project choice (issue 11)", **_SWITCH),
    # The filter's prior on the bias: the gyro's specified bias, the same 0.02 rad/s as the
    # realistic scenario's gyro_bias (the designer takes it from the data sheet).
    Param("ekf_P0_bias_std", 0.02, "rad/s",
          "initial standard deviation of each gyro-bias component of the estimate (P0, "
          "with ekf_gyro_bias = 1)",
          "estimator", "project choice (issue 11): the gyro's specified bias", **_POS),
    # --- the limits-aware variant (issue 5, model/variant.py), Quadrotor FMU only ----
    Param("controller_variant", 0, "1",
          "0: the paper's laws as printed; 1: the limits-aware variant (priority "
          "allocation, flip-and-brake recovery, retuned attitude gains; model/variant.py); "
          "2: the geometric tracking controller on SE(3) of Lee, Leok and McClamroch "
          "(CDC 2010; model/baseline_lee.py); 3: a PX4-style cascade (model/baseline_px4.py)",
          "controller", "project choice (issues 5 and 13)", type="Integer", lower=0,
          upper=3),
    # Retuned attitude loop.  Linearised about sigma_e = 0 (sigma_e ~ angle/4,
    # sigma_e_dot = delta_omega/4) Eq 63 gives per body axis i
    # J_i angle'' + Q_i angle' + K_r/4 angle = 0: natural frequency sqrt(K_r/(4 J_i)),
    # damping Q_i / (2 sqrt(K_r J_i / 4)).  The paper's K_r = 5, Q = 2 give 12-17 rad/s
    # with damping 9.5-14, i.e. a slow pole at ~K_r / (4 Q) = 0.63 1/s on every axis
    # (a 1.6 s time constant of the attitude error).  The variant takes
    # K_r = 4 att_bandwidth^2 max(J_1, J_2) (the slower tilt axis gets exactly the
    # bandwidth, roll 1.08 times it, yaw 0.75 times it) and Q_i = att_damping
    # sqrt(K_r J_i) (every axis exactly att_damping).  20 rad/s: twice the command
    # filter (omega_n = 10 rad/s) and 3.5 times the outer loop's fast pole (5.7 rad/s),
    # 50 samples per period at 1 kHz; a 0.1 rad error then asks 4 J w^2 0.1/4 ~ 0.2 N m,
    # a seventh of the 1.4 N m the motors give, so the loop is linear in normal flight.
    Param("att_bandwidth", 20.0, "rad/s",
          "variant: natural frequency of the linearised attitude loop on the slower tilt "
          "axis; K_r = 4 att_bandwidth^2 max(J_1, J_2)",
          "controller", "project choice (issue 5): see model/params.py",
          **_POS),
    Param("att_damping", 0.9, "1",
          "variant: damping ratio of the linearised attitude loop on every axis; "
          "Q_i = att_damping sqrt(K_r J_i)",
          "controller", "project choice (issue 5): see model/params.py",
          **_POS),
    # Flip-and-brake recovery.  The tilt rate is steered onto the braking curve
    # omega_des = min(flip_tilt_gain theta, sqrt(2 flip_braking alpha_max theta)),
    # alpha_max the largest angular acceleration the motor box gives about the tilt
    # axis (288 rad/s2 about y, 339 about x); flip_braking < 1 keeps a margin for the
    # gyroscopic torque and for damping the rate across the axis.  The rate loop
    # (flip_rate_gain) is 4 times the tilt gain (critically damped cascade, poles at
    # -80 1/s; 0.16 per sample at 1 kHz).  The tilt gain sets where the curve turns
    # linear: theta = 2 flip_braking alpha_max / flip_tilt_gain^2 = 14 deg about y.
    # flip_braking 0.7, measured (h = 1 ms, true attitude): from the paper's start
    # 0.330 / 0.331 / 0.335 / 0.341 / 0.352 / 0.368 m lost and upright at 0.222 /
    # 0.211 / 0.198 / 0.190 / 0.189 / 0.250 s for 0.5 / 0.6 / 0.7 / 0.8 / 0.9 / 1.0;
    # worst loss over the 500 SO(3) starts of sim/robustness.py 0.510 / 0.457 / 0.454
    # / 0.458 / 0.477 m for 0.5 / 0.6 / 0.7 / 0.8 / 1.0 (a smaller share brakes
    # earlier and spends less time at full torque, whose thrust points down while
    # inverted, but turns slower; a larger one leaves no margin for the gyroscopic
    # torque of a yaw-spinning flip).  The two gains hardly matter: 0.75 / 1.25 times
    # both give 0.336 / 0.334 m from the paper's start.
    Param("flip_braking", 0.7, "1",
          "variant: share of the largest angular acceleration used by the square-root "
          "braking curve of the flip",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0, upper=1.0, lower_open=True),
    Param("flip_tilt_gain", 40.0, "1/s",
          "variant: slope of the flip's desired tilt rate near upright (linear part of "
          "the braking curve)",
          "controller", "project choice (issue 5): see model/params.py",
          **_POS),
    Param("flip_rate_gain", 160.0, "1/s",
          "variant: gain of the flip's rate loop, angular acceleration per rate error",
          "controller", "project choice (issue 5): see model/params.py",
          **_POS),
    # While inverted the tilt axis is taken from the up direction predicted
    # flip_lead_time ahead (weighted by max(0, -cos tilt)), so that a spinning inverted
    # vehicle keeps turning the way it spins even when its attitude estimate is noisy:
    # at 2 pi rad/s the prediction moves 0.63 rad, far more than the EKF's attitude
    # error (~0.1 deg), and a vehicle spinning away from upright goes over the top
    # only within ~36 deg of inverted.  Measured: from the paper's start 0.338 m lost
    # without look-ahead, 0.335 m with 0.05-0.2 s; over the 500 SO(3) starts the
    # worst loss is 0.454-0.457 m for 0 / 0.05 / 0.1 / 0.2 s and the 99th percentile
    # 0.366 m with 0.1 s, 0.409 m with the others: 0.1 s.
    Param("flip_lead_time", 0.1, "s",
          "variant: look-ahead of the up direction (body frame) for the choice of the "
          "flip's tilt axis while inverted",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0, upper=1.0),
    # Thrust of the flip: max(0, cos tilt) min(r m g, m max(0, g - flip_thrust_gain v_z)):
    # none requested while the thrust would point down, the full r m g from a fall of
    # (r - 1) g / 50 = 0.55 m/s, the weight when not falling.  From the paper's start
    # 0.355 / 0.337 / 0.335 / 0.334 / 0.333 m are lost with 20 / 40 / 50 / 60 / 100 1/s.
    Param("flip_thrust_gain", 50.0, "1/s",
          "variant: vertical-speed gain of the flip's thrust request",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0),
    # Hand-over to the nominal law: upright within 5 deg (the target's 'upright'),
    # roll/pitch rate below 1 rad/s (the nominal loop's rate term is then ~0.2 N m), fall
    # slower than 0.2 m/s (the bounded outer loop, at most lambda_1 + lambda_2 =
    # 5 m/s2 up, stops it within 4 mm).
    # Motor lag (issue 11): the variant's motor model is tau_motor itself (the table's
    # vehicle parameters are the model the controller uses, as m and J_i are).  The
    # nominal law allocates in the box of the thrusts the motors reach within
    # lag_response_time and its commands bring the predicted thrust there in that time
    # (gain 1 / (1 - exp(-lag_response_time / tau_motor)), ~10 for 50 ms); the flip
    # drives each motor to its allocated thrust on that horizon.  Measured (realistic
    # vehicle of the SO(3) target, 500 starts, h = 1 ms): 100 % with 5 / 10 / 20 ms,
    # worst height lost 0.628 / 0.631 / 0.635 m, 99th percentile 0.475 / 0.475 / 0.476
    # m; allocating the flip in the reachable box too fails 20 % of the starts with
    # 5 ms (the flip then limit-cycles).  The paper's start with 30 / 50 / 80 ms of lag
    # loses 0.346 / 0.369 / 0.421 m with 5 ms and 10 ms.
    Param("lag_response_time", 0.005, "s",
          "variant: horizon of the lag-aware allocation: the thrusts the motors can "
          "reach within it bound the nominal law's allocation, and the commands bring "
          "the predicted thrust to the allocated one in that time; no effect without "
          "motor lag",
          "controller", "project choice (issue 11): see model/params.py", lower=0.0,
          upper=1.0, lower_open=True),
    # The lead of the flip: its rate loop acts on the state flip_lag_lead tau_motor
    # ahead.  From the paper's start with 30 / 50 / 80 ms of lag: 0.379 / 0.428 / 0.475 m
    # lost with 0.5, 0.346 / 0.369 / 0.421 m with 1, 0.330 / 0.368 / 0.468 m with 1.5,
    # 0.327 / 0.404 / 0.654 m with 2 (upright at 0.22 - 0.73 s); without the lead the
    # flip limit-cycles and loses 0.55 m (30 ms) and 4.6 m (50 ms): 1, the motor time
    # constant itself.
    Param("flip_lag_lead", 1.0, "1",
          "variant: the flip's rate loop acts on the state flip_lag_lead tau_motor ahead "
          "(the motors' lag), and its thrust on the tilt that far ahead; 0: no lead",
          "controller", "project choice (issue 11): see model/params.py", lower=0.0,
          upper=10.0),
    Param("handover_tilt", 5.0, "deg",
          "variant: the flip hands over to the nominal law only when the tilt is below "
          "this (and the rate and fall are small)",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0, upper=45.0, lower_open=True),
    Param("handover_rate", 1.0, "rad/s",
          "variant: the flip hands over to the nominal law only when the roll/pitch rate "
          "|(omega_1, omega_2)| is below this (and the tilt and fall are small)",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0, upper=10.0, lower_open=True),
    Param("handover_vz", 0.2, "m/s",
          "variant: the flip hands over to the nominal law only when the vertical speed "
          "v_z is above minus this, i.e. the fall is arrested (and tilt and rate are small)",
          "controller", "project choice (issue 5): see model/params.py",
          lower=0.0, upper=5.0),
)


def _baseline_rows(table: tuple[Param, ...]) -> tuple[Param, ...]:
    """The baselines' rows (issue 13; model/baseline_lee.py, model/baseline_px4.py).

    Lee's gains are derived from the defaults above (one source): the same
    closed-loop bandwidths as the limits-aware variant.  Linearised at hover,
    Lee's law makes the position error obey ``m e'' + k_v e' + k_x e = 0`` and
    the attitude error ``J_i e_R'' + k_Omega e_R' + k_R e_R = 0`` on each body
    axis (the exact feed-forward of Omega_d cancels the coupling; tested on the
    Jacobian of the closed loop).  The variant's outer loop (Eq 38) linearised is
    ``e'' = -lambda_1 K_p e - lambda_2 K_d e'`` (poles -1.73 and -5.77 1/s), so
    ``k_x = m lambda_1 K_p = 4.29 N/m`` and ``k_v = m lambda_2 K_d = 3.22 N s/m``
    give the same poles; its attitude loop has the natural frequency
    ``att_bandwidth`` (20 rad/s) and the damping ``att_damping`` (0.9) on the
    slower tilt axis, so the scalar gains of Lee's law are ``k_R = w^2 J_t =
    1.99 N m`` and ``k_Omega = 2 zeta w J_t = 0.18 N m s`` with ``J_t =
    max(J_1, J_2)``: pitch 20 rad/s at 0.9, roll 21.7 rad/s at 0.98, yaw 15.1
    rad/s at 0.68 (Lee's gains are scalars, as published).

    The PX4-style cascade takes PX4's default gains (mc_pos_control,
    mc_att_control, mc_rate_control of the v1.14 series): the position and
    velocity gains are accelerations per error (m/s2 per m/s, ...), the attitude
    gains rates per error, so they carry over unchanged; the rate-loop gains act
    on the normalised torque, which is scaled to this vehicle by its largest
    torque about each axis (the motor box: 2 d F_max about x and y, 2 c F_max
    about z; model/baseline_px4.py), and the normalised thrust by its largest
    thrust r m g (hover at 1/r).
    """
    d = {p.name: p.default for p in table}
    J_t = max(d["J_1"], d["J_2"])
    w, zeta = d["att_bandwidth"], d["att_damping"]
    lee = "Lee et al. 2010, tuned here: see model/params.py (_baseline_rows)"
    px4 = "PX4 default (v1.14 series): see model/params.py (_baseline_rows)"
    return (
        # --- both baselines -------------------------------------------------------
        Param("baseline_allocation", 1, "1",
              "baselines (controller_variant 2, 3): 1: the priority allocation of the "
              "limits-aware variant (model/variant.py); 0: M^-1 and the per-motor clip, "
              "as the paper's law", "controller", "project choice (issue 13)", **_SWITCH),
        Param("baseline_ndo", 0, "1",
              "baselines: 1: the disturbance observers' estimates d_hat, tau_d_hat are fed "
              "forward (force into the thrust vector, torque into the torque); 0: not used",
              "controller", "project choice (issue 13)", **_SWITCH),
        Param("baseline_heading", 0.0, "deg",
              "baselines: desired heading psi_d, the body x axis pointed at "
              "(cos psi_d, sin psi_d, 0) (Lee's b1d; PX4's yaw setpoint)",
              "controller", "project choice (issue 13): Lee's examples use b1d = e1",
              lower=-180.0, upper=180.0),
        # --- Lee, Leok, McClamroch 2010 (controller_variant = 2) ------------------
        Param("lee_k_x", d["m"] * d["lambda_1"] * d["K_p"], "N/m",
              "Lee: position gain k_x of f = (-k_x e_x - k_v e_v + m g e3 + m a_d) . R e3",
              "controller", lee, **_POS),
        Param("lee_k_v", d["m"] * d["lambda_2"] * d["K_d"], "N.s/m",
              "Lee: velocity gain k_v of the thrust law", "controller", lee, **_POS),
        Param("lee_k_R", w ** 2 * J_t, "N.m",
              "Lee: attitude gain k_R of M = -k_R e_R - k_Omega e_Omega + ...",
              "controller", lee, **_POS),
        Param("lee_k_Omega", 2 * zeta * w * J_t, "N.m.s",
              "Lee: angular-velocity gain k_Omega of the torque law", "controller", lee,
              **_POS),
        # --- PX4-style cascade (controller_variant = 3) ---------------------------
        Param("px4_pos_p_xy", 0.95, "1/s", "PX4: horizontal position gain (MPC_XY_P), "
              "velocity per position error", "controller", px4, **_POS),
        Param("px4_pos_p_z", 1.0, "1/s", "PX4: vertical position gain (MPC_Z_P)",
              "controller", px4, **_POS),
        Param("px4_vel_p_xy", 1.8, "1/s", "PX4: horizontal velocity gain "
              "(MPC_XY_VEL_P_ACC), acceleration per velocity error", "controller", px4,
              **_POS),
        Param("px4_vel_i_xy", 0.4, "1/s2", "PX4: horizontal velocity integral gain "
              "(MPC_XY_VEL_I_ACC)", "controller", px4, lower=0.0),
        Param("px4_vel_d_xy", 0.2, "1", "PX4: horizontal velocity derivative gain "
              "(MPC_XY_VEL_D_ACC), acceleration per measured acceleration", "controller",
              px4, lower=0.0),
        Param("px4_vel_p_z", 4.0, "1/s", "PX4: vertical velocity gain (MPC_Z_VEL_P_ACC)",
              "controller", px4, **_POS),
        Param("px4_vel_i_z", 2.0, "1/s2", "PX4: vertical velocity integral gain "
              "(MPC_Z_VEL_I_ACC)", "controller", px4, lower=0.0),
        Param("px4_vel_d_z", 0.0, "1", "PX4: vertical velocity derivative gain "
              "(MPC_Z_VEL_D_ACC)", "controller", px4, lower=0.0),
        Param("px4_vel_max_xy", 12.0, "m/s", "PX4: largest horizontal velocity setpoint "
              "(MPC_XY_VEL_MAX)", "controller", px4, **_POS),
        Param("px4_vel_max_up", 3.0, "m/s", "PX4: largest climb rate setpoint "
              "(MPC_Z_VEL_MAX_UP)", "controller", px4, **_POS),
        Param("px4_vel_max_down", 1.5, "m/s", "PX4: largest descent rate setpoint "
              "(MPC_Z_VEL_MAX_DN)", "controller", px4, **_POS),
        Param("px4_veld_cutoff", 5.0, "Hz", "PX4: cut-off of the first-order low-pass "
              "whose derivative is the velocity derivative of the D term (MPC_VELD_LP)",
              "controller", px4, **_POS),
        Param("px4_tilt_max", 45.0, "deg", "PX4: largest tilt of the thrust setpoint "
              "(MPC_TILTMAX_AIR)", "controller", px4, lower=0.0, upper=89.0,
              lower_open=True),
        Param("px4_thr_min", 0.12, "1", "PX4: least vertical component of the normalised "
              "thrust setpoint (MPC_THR_MIN; 1 is r m g)", "controller", px4,
              lower=0.0, upper=1.0, lower_open=True),
        Param("px4_thr_max", 1.0, "1", "PX4: largest normalised thrust (MPC_THR_MAX)",
              "controller", px4, lower=0.0, upper=1.0, lower_open=True),
        Param("px4_att_p_rp", 6.5, "1/s", "PX4: roll and pitch attitude gain (MC_ROLL_P, "
              "MC_PITCH_P), rate per attitude error", "controller", px4, **_POS),
        Param("px4_att_p_yaw", 2.8, "1/s", "PX4: yaw attitude gain (MC_YAW_P)",
              "controller", px4, **_POS),
        Param("px4_yaw_weight", 0.4, "1", "PX4: share of the yaw error kept after the "
              "reduced attitude (MC_YAW_WEIGHT; Brescianini et al. 2013)", "controller", px4,
              lower=0.0, upper=1.0, lower_open=True),
        Param("px4_rate_max_rp", 220.0, "deg/s", "PX4: largest roll and pitch rate "
              "setpoint (MC_ROLLRATE_MAX, MC_PITCHRATE_MAX)", "controller", px4, **_POS),
        Param("px4_rate_max_yaw", 200.0, "deg/s", "PX4: largest yaw rate setpoint "
              "(MC_YAWRATE_MAX)", "controller", px4, **_POS),
        Param("px4_rate_p_rp", 0.15, "s/rad", "PX4: roll and pitch rate gain "
              "(MC_ROLLRATE_P), normalised torque per rate error", "controller", px4, **_POS),
        Param("px4_rate_i_rp", 0.2, "1/rad", "PX4: roll and pitch rate integral gain "
              "(MC_ROLLRATE_I)", "controller", px4, lower=0.0),
        Param("px4_rate_d_rp", 0.003, "s2/rad", "PX4: roll and pitch rate derivative gain "
              "(MC_ROLLRATE_D), on the measured angular acceleration", "controller", px4,
              lower=0.0),
        Param("px4_rate_ff_rp", 0.0, "s/rad", "PX4: roll and pitch rate feed-forward "
              "(MC_ROLLRATE_FF), normalised torque per rate setpoint", "controller", px4,
              lower=0.0),
        Param("px4_rate_int_lim_rp", 0.3, "1", "PX4: roll and pitch rate integrator limit "
              "(MC_RR_INT_LIM), normalised torque", "controller", px4, lower=0.0),
        Param("px4_rate_p_yaw", 0.2, "s/rad", "PX4: yaw rate gain (MC_YAWRATE_P)",
              "controller", px4, **_POS),
        Param("px4_rate_i_yaw", 0.1, "1/rad", "PX4: yaw rate integral gain (MC_YAWRATE_I)",
              "controller", px4, lower=0.0),
        Param("px4_rate_d_yaw", 0.0, "s2/rad", "PX4: yaw rate derivative gain "
              "(MC_YAWRATE_D)", "controller", px4, lower=0.0),
        Param("px4_rate_ff_yaw", 0.0, "s/rad", "PX4: yaw rate feed-forward "
              "(MC_YAWRATE_FF)", "controller", px4, lower=0.0),
        Param("px4_rate_int_lim_yaw", 0.3, "1", "PX4: yaw rate integrator limit "
              "(MC_YR_INT_LIM)", "controller", px4, lower=0.0),
        Param("px4_dgyro_cutoff", 30.0, "Hz", "PX4: cut-off of the first-order low-pass "
              "whose derivative is the angular acceleration of the D term "
              "(IMU_DGYRO_CUTOFF)", "controller", px4, **_POS),
    )


PARAMS += _baseline_rows(PARAMS)

#: The laws ``controller_variant`` selects: value -> (short name, what flies a start
#: outside the cone of Section VI).  Read by the figures and the comparison's report.
CONTROLLER_VARIANTS: Mapping[int, tuple[str, str]] = {
    0: ("the paper's laws", "Section VI's up-down recovery"),
    1: ("the limits-aware variant", "the variant's flip-and-brake recovery"),
    2: ("Lee et al. 2010 (geometric, SE(3))", "no recovery law: Lee et al.'s law itself"),
    3: ("PX4-style cascade", "no recovery law: the cascade itself"),
}

#: Parameter names in vector order.
NAMES: tuple[str, ...] = tuple(p.name for p in PARAMS)
BY_NAME: Mapping[str, Param] = {p.name: p for p in PARAMS}
#: Index of each parameter in the vector ``p``.
INDEX: Mapping[str, int] = {p.name: i for i, p in enumerate(PARAMS)}
NP: int = len(PARAMS)


def defaults() -> dict[str, float]:
    """Default value of every parameter, by name."""
    return {p.name: p.default for p in PARAMS}


class UnknownParameter(KeyError, ValueError):
    """A name that is not in the table (a ``KeyError`` and a ``ValueError``)."""

    def __str__(self) -> str:
        return str(self.args[0])


def resolved(*sources: Mapping[str, float] | None) -> dict[str, float]:
    """Every parameter by name: the defaults, updated by each of ``sources`` in
    turn.  An unknown name raises :class:`UnknownParameter`, a value outside
    its bound ``ValueError``; both messages name the parameter."""
    values = defaults()
    for source in sources:
        for name, value in (source or {}).items():
            if name not in BY_NAME:
                raise UnknownParameter(f"unknown parameter {name!r} (see `mrpquad params`)")
            BY_NAME[name].check(float(value))
            values[name] = float(value)
    return values


def vector(overrides: Mapping[str, float] | None = None) -> list[float]:
    """The numeric parameter vector, defaults updated by ``overrides``
    (checked as by :func:`resolved`)."""
    values = resolved(overrides)
    return [values[n] for n in NAMES]


def for_fmu(fmu: str) -> list[Param]:
    """The parameters that one FMU exposes, in table order."""
    return [p for p in PARAMS if fmu in p.fmus]
