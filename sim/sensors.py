"""Sensor models of the flight: a gyro and an attitude solution (Section III).

The paper's EKF fuses "IMU measurements only": an attitude solution (an MRP
from accelerometer and magnetometer, e.g. TRIAD/QUEST or the MRP algorithm of
its ref [5]) and a gyro.  Modelled here (levels and rates from the parameter
table, group "estimator"):

* gyro, every communication step: ``omega_meas = omega_true + b + n``,
  ``n ~ N(0, sensor_gyro_std^2 I)``, with the flight's constant bias ``b ~ N(0,
  gyro_bias^2 I)`` (issue 11; drawn once per flight from the first child of the
  seed's ``SeedSequence``, so the noise rows are the same with and without a bias);
* attitude solution, every ``round(rate / sensor_attitude_rate)`` steps
  (step 0 included): the generated C function ``sensor_attitude``
  (:mod:`model.estimator`), i.e. the true attitude followed by a small body-axis
  rotation with rotation vector ``~ N(0, sensor_attitude_std^2 I)``, reported
  with ``|sigma| <= 1`` or, on a random share ``sensor_shadow_probability`` of
  the samples and only when ``|sigma| > sensor_shadow_threshold``, in the shadow
  set (a solver does not know which set the estimator is in, and near 180 deg
  either may come out).  Between attitude samples ``sigma_meas`` is NaN.  With
  ``attitude_latency`` the solution that arrives at step k is that of the
  attitude ``delay = round(attitude_latency * rate)`` steps earlier (issue 11): the
  solutions still arrive every ``every`` steps, each describing step ``k - delay``;
  none arrives before the first one of a time after the start (``k - delay >= 1``),
  and the estimator is started from a solution of the start attitude at step 0.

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



def latency_steps(values, rate: float) -> int:
    """The attitude solution's latency in steps at ``rate`` (Hz):
    ``round(attitude_latency * rate)``; ``values`` by name (``attitude_latency``, s)."""
    return int(round(values["attitude_latency"] * rate))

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
        #: the flight's constant gyro bias, rad/s: its own stream (the first child of
        #: the seed's SeedSequence), so that the noise rows do not depend on it
        bias_rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(0,)))
        self.bias = v["gyro_bias"] * bias_rng.standard_normal(3)
        #: the attitude solution arriving at step k is that of step k - delay
        self.delay = latency_steps(v, self.rate)
        # the true attitude of the last delay + 1 steps (measure() is called in order)
        self._history = np.zeros((self.delay + 1, 3))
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
        return k % self.every == 0 and (k == 0 or k > self.delay)

    def attitude_time(self, k: int) -> int:
        """The step whose attitude the solution arriving at step ``k`` describes."""
        return max(k - self.delay, 0)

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
        block[:, _GYRO] = draws[:, 0:3] * self.gyro_std + self.bias   # noise and bias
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
        ``sigma_meas`` NaN when no attitude solution arrives at step ``k``; with a
        latency it is the solution of step :meth:`attitude_time` ``(k)``, so the
        steps must be measured in order (the true attitudes are kept for that)."""
        if not 0 <= k < self.n_steps:
            raise IndexError(f"step k = {k} outside 0 .. {self.n_steps - 1}")
        z = np.empty(6)
        z[3:6] = np.asarray(omega_true, float) + self.noise(k)[_GYRO]
        have = self.have_attitude(k)
        if self.delay:
            self._history[k % (self.delay + 1)] = sigma_true
            sigma_true = self._history[self.attitude_time(k) % (self.delay + 1)]
        z[0:3] = self.attitude(k, sigma_true) if have else np.nan
        return z, have
