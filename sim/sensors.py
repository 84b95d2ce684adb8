"""Sensor models of the flight: a gyro and an attitude solution (Section III).

The paper's EKF fuses "IMU measurements only": an attitude solution (an MRP
from accelerometer and magnetometer, e.g. TRIAD/QUEST or the MRP algorithm of
its ref [5]) and a gyro.  Modelled here (levels and rates from the parameter
table, group "estimator"):

* gyro, every communication step: ``omega_meas = omega_true + n``,
  ``n ~ N(0, sensor_gyro_std^2 I)``;
* attitude solution, every ``round(rate / sensor_attitude_rate)`` steps
  (step 0 included): the generated C function ``sensor_attitude``
  (:mod:`model.estimator`), i.e. the true attitude followed by a small body-axis
  rotation with rotation vector ``~ N(0, sensor_attitude_std^2 I)``, reported
  with ``|sigma| <= 1`` or, on a random share ``sensor_shadow_probability`` of
  the samples and only when ``|sigma| > sensor_shadow_threshold``, in the shadow
  set (a solver does not know which set the estimator is in, and near 180 deg
  either may come out).  Between attitude samples ``sigma_meas`` is NaN.

Position and velocity are taken as measured perfectly, as in the paper
(Section III: camera or GPS sense them; the EKF is for the attitude only), so
the controller gets the true ``p`` and ``v``.

All noise comes from one ``numpy.random.Generator(seed)``, one row of seven
standard normals per step (gyro, attitude, shadow choice), so a run is
reproducible and the noise of step ``k`` depends neither on what was measured
before nor on ``n_steps``.  The rows are drawn in blocks of :data:`BLOCK` steps
as the flight reaches them (the same numbers as one draw of all rows), so the
memory does not grow with the length of the flight.
"""
from __future__ import annotations

import math
from statistics import NormalDist
from typing import Mapping

import numpy as np

from mrpquad.model import params
from mrpquad.model.estimator import NOISE

#: noise rows drawn at a time
BLOCK = 4096
_GYRO, _ATT, _SHADOW = NOISE.slice("gyro"), NOISE.slice("attitude_rotvec"), NOISE.slice("use_shadow")


class Sensors:
    """Measurements for steps ``k = 0 .. n_steps - 1`` at communication rate
    ``rate`` (Hz).  ``values``: parameter overrides (or a full table)."""

    def __init__(self, n_steps: int, rate: float, seed: int = 0,
                 values: Mapping[str, float] | None = None, lib=None) -> None:
        from mrpquad.codegen.clib import CLibrary
        if int(n_steps) != n_steps or n_steps < 1:
            raise ValueError(f"n_steps = {n_steps} violates n_steps >= 1 (an integer)")
        if not (rate > 0 and math.isfinite(rate)):
            raise ValueError(f"rate = {rate} violates rate > 0")
        self.n_steps = int(n_steps)
        self.rate = float(rate)
        self.p = np.array(params.vector(values), dtype=float)
        v = dict(zip(params.NAMES, self.p))
        self.gyro_std = v["sensor_gyro_std"]
        self.attitude_std = v["sensor_attitude_std"]
        self.attitude_rate = v["sensor_attitude_rate"]
        self.shadow_probability = v["sensor_shadow_probability"]
        #: the attitude solution arrives every ``every`` steps
        self.every = max(1, int(round(self.rate / self.attitude_rate)))
        prob = self.shadow_probability
        # the shadow choice compares a standard normal with the normal quantile of
        # the probability (0 and 1 exactly: never, always)
        self._shadow_q = (-math.inf if prob <= 0.0 else math.inf if prob >= 1.0
                          else NormalDist().inv_cdf(prob))
        self.seed = seed
        self._rng = None
        self._block_start = 0
        self._block = np.empty((0, 7))
        lib = lib or CLibrary()
        self._att = lib.function("sensor_attitude")
        self._flag = np.zeros(1)

    def have_attitude(self, k: int) -> bool:
        """Whether an attitude solution is due at step ``k``."""
        return k % self.every == 0

    def noise(self, k: int) -> np.ndarray:
        """Row ``k`` of the noise, laid out as the model's noise row
        (:data:`mrpquad.model.estimator.NOISE`: ``gyro`` (rad/s),
        ``attitude_rotvec`` (rad), ``use_shadow`` (1.0: report in the shadow
        set)); a view, read it before the next call."""
        i = k - self._block_start
        if 0 <= i < len(self._block):
            return self._block[i]
        return self._draw(k)

    def noise_block(self, k: int) -> tuple[int, np.ndarray]:
        """``(start, block)``: the block of noise rows that holds step ``k``
        (rows of :meth:`noise` from step ``start`` on), for code that reads
        the rows itself (the C loop of :mod:`sim.fastloop`)."""
        self.noise(k)
        return self._block_start, self._block

    def _draw(self, k: int) -> np.ndarray:
        """Draw the block of rows that holds step ``k`` (restarting the stream
        when ``k`` lies before the current block)."""
        if not 0 <= k < self.n_steps:
            raise IndexError(f"step k = {k} outside 0 .. {self.n_steps - 1}")
        start = self._block_start
        if self._rng is None or k < start:
            self._rng = np.random.default_rng(self.seed)
            start = -BLOCK
        while not k < start + BLOCK:
            start += BLOCK
            draws = self._rng.standard_normal((min(BLOCK, self.n_steps - start), 7))
        # the stream's order (gyro, attitude, shadow choice) into the model's layout
        block = np.empty((len(draws), len(NOISE)))
        block[:, _GYRO] = draws[:, 0:3] * self.gyro_std
        block[:, _ATT] = draws[:, 3:6] * self.attitude_std
        block[:, _SHADOW] = draws[:, 6:7] < self._shadow_q
        self._block_start, self._block = start, block
        return block[k - start]

    def attitude(self, k: int, sigma_true) -> np.ndarray:
        """The attitude solution of step ``k`` (whether or not one is due)."""
        row = self.noise(k)
        self._flag[0] = row[_SHADOW][0]
        return self._att(sigma_true, row[_ATT], self._flag, self.p)

    def measure(self, k: int, sigma_true, omega_true) -> tuple[np.ndarray, bool]:
        """``(z, have_attitude)`` of step ``k``: ``z = [sigma_meas, omega_meas]``,
        ``sigma_meas`` NaN when no attitude solution is due at step ``k``."""
        if not 0 <= k < self.n_steps:
            raise IndexError(f"step k = {k} outside 0 .. {self.n_steps - 1}")
        z = np.empty(6)
        z[3:6] = np.asarray(omega_true, float) + self.noise(k)[_GYRO]
        have = self.have_attitude(k)
        z[0:3] = self.attitude(k, sigma_true) if have else np.nan
        return z, have
