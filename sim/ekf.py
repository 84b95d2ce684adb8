"""The MRP-EKF of Section III on the Python side.

:class:`MrpEkf` keeps the filter state ``x = [sigma, omega]`` and its
covariance ``P`` and advances them one sample per :meth:`MrpEkf.step`: one
call of the generated C function ``mrpquad_ekf_step`` (:mod:`model.estimator`)
per sample, through :mod:`codegen.clib` with preallocated buffers.
:class:`FusedEstimator` runs the sensors and the filter of one sample as one
call of generated C (``mrpquad_estimator_sample``), in place on the master's
buffers.  An independent numpy implementation of the same filter, written
from the paper's equations, is the tests' reference (``tests/reference_ekf.py``).

Filter choices (the paper gives none; documented in ``model/params.py``):

* ``Q = ekf_omega_dot_std^2 Ts I`` (an unmodelled angular acceleration, white over
  each sample), on the rate equation only (Eq 17);
* ``R = diag(r_att I3, sensor_gyro_std^2 I3)`` with
  ``r_att = ((1 + |sigma_hat|^2)/4)^2 sensor_attitude_std^2``: the attitude
  solution's body-axis angle noise mapped into the MRP chart by ``G(sigma)``
  (Eq 3; ``G G' = ((1 + s's)/4)^2 I``), evaluated at the prior;
* without an attitude solution in a sample, only the gyro rows are used
  (``H = [0 I3]``); the gyro arrives every sample.
"""
from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from mrpquad.model import params
#: the filter state dimension (from the model)
from mrpquad.model.ekf import NXA as NX, NXB


# --------------------------------------------------------------------------
# errors and consistency
# --------------------------------------------------------------------------
def mrp_error(sigma_hat, sigma_true) -> np.ndarray:
    """``sigma_hat - sigma_true`` in the estimate's own MRP chart: of the two MRPs
    of the true attitude (the set and its shadow, Eq 2) the one nearer to
    ``sigma_hat`` is used.  Row-wise over arrays of shape ``(..., 3)``; a NaN
    row gives NaN."""
    s_hat = np.asarray(sigma_hat, dtype=float)
    s = np.asarray(sigma_true, dtype=float)
    n2 = np.sum(s * s, axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        shadow = np.where(n2 > 0, -s / np.where(n2 > 0, n2, 1.0), np.inf)  # Eq 2
        e1, e2 = s_hat - s, s_hat - shadow
        use = np.sum(e2 * e2, axis=-1) < np.sum(e1 * e1, axis=-1)
    return np.where(use[..., None], e2, e1)


def estimation_error(x_hat, x_true) -> np.ndarray:
    """``x_true - x_hat`` of ``[sigma, omega]`` with the attitude part in the
    estimate's MRP set (:func:`mrp_error`); row-wise over ``(..., 6)``."""
    x_hat = np.asarray(x_hat, dtype=float)
    x_true = np.asarray(x_true, dtype=float)
    return np.concatenate([-mrp_error(x_hat[..., 0:3], x_true[..., 0:3]),
                           x_true[..., 3:6] - x_hat[..., 3:6]], axis=-1)


def nees(x_hat, P, x_true) -> float:
    """Normalised estimation error squared ``e' P^-1 e`` (chi-square, 6 dof,
    for a consistent filter), ``e`` from :func:`estimation_error`."""
    e = estimation_error(x_hat, x_true)
    return float(e @ np.linalg.solve(P, e))


def default_P0(values: Mapping[str, float] | None = None) -> np.ndarray:
    """``diag(ekf_P0_sigma_std^2 I3, ekf_P0_omega_std^2 I3)`` from the table, and
    ``ekf_P0_bias_std^2 I3`` for the gyro bias when ``ekf_gyro_bias = 1``."""
    pv = params.vector(values)
    a = pv[params.INDEX["ekf_P0_sigma_std"]]
    b = pv[params.INDEX["ekf_P0_omega_std"]]
    diag = [a * a] * 3 + [b * b] * 3
    if with_gyro_bias(values):
        c = pv[params.INDEX["ekf_P0_bias_std"]]
        diag += [c * c] * 3
    return np.diag(diag)


def with_gyro_bias(values: Mapping[str, float] | None = None) -> bool:
    """Whether the filter estimates the gyro bias (``ekf_gyro_bias = 1``)."""
    return params.resolved(values)["ekf_gyro_bias"] > 0.5


def state_size(values: Mapping[str, float] | None = None) -> int:
    """The filter state's size: 9 (``[sigma, omega, b]``) with the gyro bias, else 6."""
    return NXB if with_gyro_bias(values) else NX


class _Switch:
    """Eq 20-21 on numbers through the generated C (``mrp_switch``,
    ``mrp_shadow_covariance``, or ``mrp_shadow_covariance_9`` for the state with the
    gyro bias): ``(x, P)`` in the set with ``|sigma| <= 1``."""

    def __init__(self, lib) -> None:
        self._switch = lib.function("mrp_switch")
        self._cov = {NX: lib.function("mrp_shadow_covariance"),
                     NXB: lib.function("mrp_shadow_covariance_9")}

    def __call__(self, x, P):
        x = np.asarray(x, dtype=float)
        s = x[0:3]
        if s @ s > 1.0:
            return (np.concatenate([self._switch(s), x[3:]]),
                    np.asarray(self._cov[len(x)](s, P)))
        return x, np.asarray(P, dtype=float)


# --------------------------------------------------------------------------
# the filter object
# --------------------------------------------------------------------------
class MrpEkf:
    """MRP-EKF with state ``x = [sigma, omega]`` and covariance ``P``; with
    ``ekf_gyro_bias = 1`` the state is ``[sigma, omega, b]`` (the gyro measures
    ``omega + b``; the generated ``ekf_bias_step``).

    ``values``: parameter overrides (or a full table of values), checked by
    :func:`model.params.vector`.  After :meth:`step` the diagnostics of the
    sample are in :attr:`x_prior`, :attr:`P_prior`, :attr:`residual`,
    :attr:`nis` and :attr:`meas_shadow`.
    """

    def __init__(self, values: Mapping[str, float] | None = None, *, lib=None) -> None:
        from mrpquad.codegen.clib import CLibrary
        self.values = dict(values or {})
        self.p = np.array(params.vector(values), dtype=float)
        #: the filter state's size, 6 or 9 (with the gyro bias)
        self.nx = state_size(values)
        lib = lib or CLibrary()
        self._step_c = lib.function("ekf_bias_step" if self.nx == NXB else "ekf_step",
                                    private=True)  # the state lives in its buffers
        self._switch = _Switch(lib)
        self._P0 = default_P0(values)
        # the filter works in place on the generated function's buffers
        (self._bx, self._bP, self._btau, self._btaud, self._bz, self._bhave, bp,
         self._bTs) = self._step_c.inputs
        bp[:] = self.p
        self.x = np.zeros(self.nx)
        self.P = self._P0.copy()
        self._clear_diagnostics()

    @property
    def x(self) -> np.ndarray:
        """The estimate ``[sigma, omega]`` (``[sigma, omega, b]`` with the bias)."""
        return self._bx.copy()

    @x.setter
    def x(self, value) -> None:
        self._bx[:] = value

    @property
    def P(self) -> np.ndarray:
        """The covariance (6 x 6, or 9 x 9 with the bias)."""
        return self._bP.reshape(self.nx, self.nx, order="F").copy()

    @P.setter
    def P(self, value) -> None:
        self._bP[:] = np.asarray(value, dtype=float).reshape(-1, order="F")

    def _clear_diagnostics(self) -> None:
        self._diag = None

    # diagnostics of the last sample (read from the buffers on access)
    @property
    def x_prior(self) -> np.ndarray:
        return self._diag[0].copy() if self._diag else np.full(self.nx, np.nan)

    @property
    def P_prior(self) -> np.ndarray:
        return (self._diag[1].reshape(self.nx, self.nx, order="F").copy() if self._diag
                else np.full((self.nx, self.nx), np.nan))

    @property
    def residual(self) -> np.ndarray:
        return self._diag[2].copy() if self._diag else np.full(NX, np.nan)

    @property
    def nis(self) -> float:
        return float(self._diag[3][0]) if self._diag else math.nan

    @property
    def meas_shadow(self) -> bool:
        return bool(self._diag[4][0] > 0.5) if self._diag else False

    def reset(self, x0, P0=None) -> np.ndarray:
        """Start from ``x0 = [sigma, omega]`` (e.g. the first measurement) with
        covariance ``P0`` (default: :func:`default_P0`).  A ``sigma`` with
        ``|sigma| > 1`` is switched to the shadow set first; a given ``P0`` is
        mapped with it (Eq 21), the default is taken in the switched set."""
        x0 = np.array(x0, dtype=float).reshape(-1)
        if self.nx == NXB and x0.shape == (NX,):
            x0 = np.concatenate([x0, np.zeros(NXB - NX)])   # the bias at its prior mean
        if x0.shape != (self.nx,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"x0 must be {self.nx} finite numbers, got {x0}")
        if P0 is None:
            x0, _ = self._switch(x0, self._P0)
            P0 = self._P0.copy()
        else:
            P0 = np.array(P0, dtype=float)
            if P0.shape != (self.nx, self.nx) or not np.all(np.isfinite(P0)):
                raise ValueError(f"P0 must be a finite {self.nx} x {self.nx} matrix")
            x0, P0 = self._switch(x0, 0.5 * (P0 + P0.T))
        self.x, self.P = x0, P0
        self._clear_diagnostics()
        return self.x.copy()

    @property
    def std(self) -> np.ndarray:
        """Square roots of the diagonal of ``P``."""
        return np.sqrt(self._bP[::self.nx + 1])

    def step(self, tau, tau_d, z, have_attitude, Ts) -> np.ndarray:
        """Propagate over ``Ts`` with the torque ``tau`` and the torque disturbance
        (estimate) ``tau_d`` held, update with ``z = [sigma_meas, omega_meas]``
        (``sigma_meas`` is ignored, and may be NaN, when ``have_attitude`` is
        false) and return the new estimate ``x`` (``P`` in :attr:`P`)."""
        if not (Ts > 0 and math.isfinite(Ts)):
            raise ValueError(f"Ts = {Ts} violates Ts > 0")
        have = bool(have_attitude)
        zb = self._bz
        zb[:] = z
        if not have:
            zb[0:3] = 0.0
        self._btau[:] = tau
        self._btaud[:] = tau_d
        self._bhave[0] = 1.0 if have else 0.0
        self._bTs[0] = Ts
        self._step_c.run()
        xn, Pn, *diag = self._step_c.outputs   # x_prior, P_prior, residual, nis, shadow
        if not math.isfinite(float(xn.sum()) + float(Pn.sum())):  # any NaN/inf
            raise FloatingPointError(
                f"MRP-EKF step gave a non-finite estimate (inputs: tau={np.asarray(tau)}, "
                f"tau_d={np.asarray(tau_d)}, z={np.asarray(z)}, have_attitude={have}, "
                f"Ts={Ts}); the state before it was x={self._bx}")
        self._bx[:] = xn
        self._bP[:] = Pn
        self._diag = tuple(diag)
        return xn.copy()


class FusedEstimator:
    """Sensors and EKF of one sample in one call of generated C
    (``mrpquad_estimator_sample``, or ``mrpquad_estimator_bias_sample`` with
    ``ekf_gyro_bias = 1``), in place on the master's buffers.

    It reads the true attitude and rate, the applied torque and the torque
    estimate from ``y`` (the FMU output port's values, at the given offsets)
    and writes the estimate into ``est`` (a view of the FMU input port's
    values): per sample the Python side only copies the noise row in (laid
    out as :data:`mrpquad.model.estimator.NOISE`, :meth:`Sensors.noise`).  Same
    arithmetic as :class:`Sensors` + :class:`MrpEkf` (tested), about three
    times less overhead.  :meth:`sample` returns nothing; the measurement is
    in :attr:`z`, the covariance in :attr:`P_flat` (column-major).
    """

    def __init__(self, sensors, y: np.ndarray, offsets: Mapping[str, int], est: np.ndarray,
                 values: Mapping[str, float] | None = None, lib=None) -> None:
        from mrpquad.codegen.clib import CLibrary
        lib = lib or CLibrary()
        self.sensors = sensors
        self.p = np.array(params.vector(values), dtype=float)
        if sensors.delay:
            raise ValueError(f"attitude_latency = {sensors.delay} steps: the fused estimator "
                             "measures the current attitude (use sim.latency.DelayedEkf)")
        self.nx = state_size(values)
        f = lib.function("estimator_bias_sample" if self.nx == NXB else "estimator_sample",
                         private=True)
        self._f = f
        (self.x, self.P_flat, _, _, _, _, self._noise, self._have, bp, self._Ts) = f.inputs
        self._Ts_set = None
        bp[:] = self.p
        for i, name in ((2, "tau"), (3, "tau_d"), (4, "sigma"), (5, "omega")):
            f.bind("in", i, y[offsets[name]:offsets[name] + 3])
        if self.nx == NX:
            f.bind("out", 0, est)   # the estimate is the filter state
        self._x_next = f.outputs[0]
        self.est = est
        self.P_next, self.z = f.outputs[1], f.outputs[2]
        self._P0 = default_P0(values).reshape(-1, order="F")
        self._every = sensors.every
        self._switch = _Switch(lib)

    def reset(self, k: int, sigma_true, omega_true) -> None:
        """Start from the measurement of sample ``k`` with the default ``P0``."""
        z, _ = self.sensors.measure(k, sigma_true, omega_true)
        x0, _ = self._switch(np.concatenate([z, np.zeros(self.nx - NX)]),
                             self._P0.reshape(self.nx, self.nx, order="F"))
        self.x[:] = x0
        self.est[:] = x0[0:NX]
        self.P_flat[:] = self._P0
        self.z[:] = z

    def sample(self, k: int, Ts: float) -> None:
        """Measure sample ``k`` and update the estimate (in :attr:`est`)."""
        self._noise[:] = self.sensors.noise(k)
        self._have[0] = 1.0 if k % self._every == 0 else 0.0
        if Ts != self._Ts_set:   # a Python float: cheaper to compare than the buffer
            self._Ts[0] = self._Ts_set = Ts
        self._f.run()
        if self.nx == NX:
            self.x[:] = self.est
        else:
            self.x[:] = self._x_next
            self.est[:] = self._x_next[0:NX]
        self.P_flat[:] = self.P_next
