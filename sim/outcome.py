"""The outcome of one flight of a campaign: success, its reason, the figures of merit.

A flight succeeds when it meets its goal, :func:`sim.metrics.goal` (the one
``mrpquad fly`` judges by): it ran to its end (not stopped: no FMU error, no
divergence, no NaN), and at its end it is within ``tolerance`` of the
reference, upright (its thrust axis within 5 deg of the one the reference
needs; in a hover without wind: tilt below 5 deg) and steady (``|omega|``
below 1 rad/s).  Every failure gets the goal's reason (one phrase) and a
category (:data:`CATEGORIES`), for the table of failure reasons.

The figures (the columns of ``results.parquet``), from the true state at the
logged communication points (row k: the state at ``t_k`` and the controller
sample applied from ``t_k`` on):

* ``height_lost``: the start height minus the lowest height of the flight, m;
* ``upright_time``: the first time the tilt is below 5 deg with ``|omega|``
  below 1 rad/s (upright, not swinging through), s;
* ``settling_time``: the time from which the position error stays below
  ``tolerance`` (NaN if it does not by the end), s;
* ``final_error``/``max_excursion``: the position error from the reference at
  the end / its largest value, m; ``final_tilt_deg``;
* ``recovery_end``: the end of the last controller sample with the recovery
  on (0 if it never ran; the end of the flight if it was on in the last one), s;
* ``tracking_rms``: RMS of the position error after the scenario's transient,
  m; ``saturation_fraction``: the share of samples with a motor at 0 or at
  ``r m g / 4`` (limits on); ``ekf_attitude_rms_deg``: the attitude error of
  the estimate (estimator flights);
* ``tilt0_deg``, ``spin0`` (``|omega|``), ``spin0_z`` (``|omega_3|``): the start;
* ``nan``: a non-finite value was met; ``fmu_warnings``: the FMU's warnings.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from types import SimpleNamespace

import numpy as np

from mrpquad.model.plant import max_motor_thrust

from . import metrics
from .metrics import UPRIGHT_DEG, UPRIGHT_RATE

#: failure categories: of the flight itself, then of running it
CATEGORIES = {
    "": "success",
    "off the reference": "not within the tolerance of the reference at the end",
    "not upright": "the thrust axis more than 5 deg from the one the reference needs at the end",
    "still turning": "|omega| at least 1 rad/s at the end",
    "recovery": "the recovery was still on at the end",
    "diverged": "stopped: more than 1000 m from the reference",
    "nan": "a non-finite value",
    "fmu error": "the FMU refused a call (its message in the reason)",
    "unstable rate": "the communication step breaks the sampled controller's stability bound "
                     "for these gains (not flown)",
    "raised": "the flight raised an exception (not a result of the controller)",
    "timeout": "the flight ran past the per-flight time limit and was stopped",
    "hung": "the flight did not return within the time limit; its worker was restarted",
    "killed": "the worker process died while flying it (twice: it was retried once)",
}


@dataclass
class Outcome:
    success: bool
    reason: str
    failure: str
    height_lost: float = math.nan
    upright_time: float = math.nan
    settling_time: float = math.nan
    final_error: float = math.nan
    max_excursion: float = math.nan
    final_tilt_deg: float = math.nan
    recovery_end: float = math.nan
    tracking_rms: float = math.nan
    saturation_fraction: float = math.nan
    ekf_attitude_rms_deg: float = math.nan
    tilt0_deg: float = math.nan
    spin0: float = math.nan
    spin0_z: float = math.nan
    duration_flown: float = math.nan
    nan: bool = False
    fmu_warnings: str = ""    #: the FMU's warnings of the flight, one a line

    def as_row(self) -> dict:
        return asdict(self)


#: the columns of an outcome, in order, with their types
COLUMNS = [(f.name, {"bool": bool, "str": str, "float": float}[f.type]) for f in fields(Outcome)]


def failed(category: str, reason: str, start: dict | None = None) -> Outcome:
    """The outcome of a flight that gave no log (``category`` of :data:`CATEGORIES`);
    ``start``: its start values by name, for the start columns."""
    if category not in CATEGORIES:
        raise ValueError(f"unknown failure category {category!r}")
    out = Outcome(False, reason, category)
    if start:
        s = np.array([start.get(f"sigma_{i}", 0.0) for i in "123"])
        w = np.array([start.get(f"omega_{i}", 0.0) for i in "123"])
        out.tilt0_deg = float(metrics.tilt_deg(s[None, :])[0])
        out.spin0, out.spin0_z = float(np.linalg.norm(w)), float(abs(w[2]))
    return out


def _cos_tilt(s1, s2, s3) -> np.ndarray:
    """``cos`` of the tilt for MRP components (rows): ``R_33 = 1 - 8 (s_1^2 +
    s_2^2) / (1 + |s|^2)^2`` (the tests check it against SciPy), so that a
    threshold on the tilt is a comparison per row, with no rotation per row."""
    n2 = s1 * s1 + s2 * s2 + s3 * s3
    return 1.0 - 8.0 * (s1 * s1 + s2 * s2) / ((1.0 + n2) * (1.0 + n2))


_COS_UPRIGHT = math.cos(math.radians(UPRIGHT_DEG))
#: the plant states in the log's order (p, v, sigma, omega)
_STATES = ["p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1", "sigma_2", "sigma_3",
           "omega_1", "omega_2", "omega_3"]


def evaluate(log, tolerance: float) -> Outcome:
    """The :class:`Outcome` of a :class:`sim.flight.FlightLog`.

    Written for speed (it runs once per flight of a campaign): the state
    columns are copied once into contiguous rows and compared squared, the tilt
    through its cosine, so that no square root, arccos or rotation runs per row."""
    c, cols = log.column, log.columns
    t = c("t")
    v = log.values
    X = np.ascontiguousarray(cols(_STATES).T)        # (12, rows), one row per state
    px, py, pz = X[0], X[1], X[2]
    s1, s2, s3, w1, w2, w3 = X[6], X[7], X[8], X[9], X[10], X[11]
    pd = np.ascontiguousarray(cols(["p_d_x", "p_d_y", "p_d_z"]).T)
    ex, ey, ez = px - pd[0], py - pd[1], pz - pd[2]
    err2 = ex * ex + ey * ey + ez * ez
    cos_tilt = _cos_tilt(s1, s2, s3)
    rate2 = w1 * w1 + w2 * w2 + w3 * w3
    finite = bool(np.isfinite(X[0:9]).all())
    nan = not finite or bool(log.stopped and "not finite" in log.stopped)
    tilt = metrics.tilt_deg(X[6:9, [0, -1]].T)       # the start and the end
    out = Outcome(False, "", "", nan=nan, duration_flown=float(t[-1]),
                  fmu_warnings="\n".join(log.fmu_warnings),
                  tilt0_deg=float(tilt[0]), spin0=math.sqrt(rate2[0]),
                  spin0_z=abs(float(w3[0])))
    out.height_lost = float(pz[0] - np.min(pz))
    out.final_error = math.sqrt(err2[-1])
    out.max_excursion = math.sqrt(np.max(err2))
    out.final_tilt_deg = float(tilt[-1])
    up = np.flatnonzero((cos_tilt > _COS_UPRIGHT) & (rate2 < UPRIGHT_RATE ** 2))
    out.upright_time = float(t[up[0]]) if up.size else math.nan
    outside = np.flatnonzero(~(err2 < tolerance * tolerance))
    if not outside.size:
        out.settling_time = 0.0
    elif outside[-1] + 1 < len(t):
        out.settling_time = float(t[outside[-1] + 1])
    # row k holds the controller sample taken at t_k, applied over [t_k, t_k+1]
    on = np.flatnonzero(c("recovery") > 0.5)
    out.recovery_end = float(t[min(on[-1] + 1, len(t) - 1)]) if on.size else 0.0
    after = t >= log.scenario.transient
    if after.any() and log.scenario.transient < t[-1]:
        out.tracking_rms = math.sqrt(float(np.mean(err2[after])))
    F = np.ascontiguousarray(cols(["F_1", "F_2", "F_3", "F_4"]).T)
    F = F[:, np.isfinite(F).all(axis=0)]  # a flight stopped by the FMU: a row without a sample
    if F.shape[1]:
        if v["use_motor_limits"]:
            hi = max_motor_thrust(SimpleNamespace(**v)) * (1 - 1e-9)
            sat = np.zeros(F.shape[1], bool)
            for f in F:
                sat |= (f <= 1e-9) | (f >= hi)
            out.saturation_fraction = float(np.mean(sat))
        else:
            out.saturation_fraction = 0.0
    if np.isfinite(log.meas[:log.n_done, 3]).any():   # the estimator flew
        e = metrics.attitude_error_deg(cols(["sigma_hat_1", "sigma_hat_2", "sigma_hat_3"]),
                                       X[6:9].T)
        e = e[np.isfinite(e)]
        if e.size:
            out.ekf_attitude_rms_deg = float(np.sqrt(np.mean(e * e)))

    goal = metrics.goal(log, tolerance)
    out.success, out.reason = goal.met, goal.reason
    if goal.met:
        out.failure = ""
    elif log.stopped:
        out.failure = ("nan" if "not finite" in log.stopped else
                       "diverged" if log.stopped.startswith("flight diverged") else "fmu error")
    elif not finite or not np.isfinite([goal.upright_error_deg, goal.rate, goal.error]).all():
        out.failure = "nan"
    elif on.size and on[-1] == len(t) - 1:          # still on in the last sample
        out.failure = "recovery"
        out.reason += f"; the recovery was still on at the end ({t[-1]:g} s)"
    elif not goal.error < tolerance:
        out.failure = "off the reference"
    elif not goal.upright_error_deg < UPRIGHT_DEG:
        out.failure = "not upright"
    else:
        out.failure = "still turning"
    return out
