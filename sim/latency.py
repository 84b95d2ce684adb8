"""The attitude solution's latency in the MRP-EKF (issue 11): the delayed
solution is fused at its own time and the estimate propagated forward again.

With ``attitude_latency`` the solution that arrives at step ``k`` describes the
attitude of step ``j = k - delay`` (:class:`sim.sensors.Sensors`), while the
gyro of step ``k`` is current.  :class:`DelayedEkf` keeps two MRP-EKFs:

* the *lagged* filter runs ``delay`` steps behind, at step ``j``: it propagates
  with the torques and the gyro of step ``j`` (kept in a buffer of the last
  ``delay`` steps) and fuses the solution of step ``j`` when it arrives (at
  ``k``) -- every measurement at its own time, so this is the filter that the
  solutions arriving on time would have given, exactly;
* the *current* filter is the estimate at step ``k`` that the controller uses:
  when the lagged filter has fused a solution, it is the lagged filter's state
  and covariance propagated again through the ``delay`` buffered steps (torques
  and gyro, no attitude); otherwise it advances by one step with the gyro of
  step ``k``.  Both give the same numbers as re-running the whole filter from the
  start with every solution that has arrived by step ``k`` at its own time (the
  tests check it bit for bit): the "re-propagate the delayed measurement" method.

Why not a cheaper method: Alexander's or Larsen's (1998) correction applies the
delayed residual to the current state through an extrapolated gain, which is
exact only for linear systems with the delayed state's covariance stored; the
MRP chart switches sets and the rate equation is nonlinear, so the correction is
approximate exactly during the flip, where the latency matters (the vehicle turns
through 0.2 rad in 10 ms).  Re-propagating costs ``delay`` extra filter steps per
attitude solution (at 100 Hz with 10 ms of latency: one extra step per step) and
is exact.  The naive filter, which fuses the delayed solution as if it were
current, is what the tests compare it with.
"""
from __future__ import annotations

from collections import deque
from typing import Mapping

import numpy as np

from .ekf import MrpEkf


class DelayedEkf:
    """MRP-EKF fed with attitude solutions ``delay`` steps late (see the module
    docstring); the same interface as :class:`sim.ekf.MrpEkf` for the flight loop
    (:meth:`reset`, :meth:`step`, :attr:`x`, :attr:`P`, :attr:`std`).

    Parameters
    ----------
    values : mapping, optional
        Parameter values (``ekf_gyro_bias`` selects the state with the bias).
    delay : int
        Steps between a solution's time and its arrival, ``>= 1``.
    """

    def __init__(self, values: Mapping[str, float] | None = None, *, delay: int,
                 lib=None) -> None:
        from mrpquad.codegen.clib import CLibrary
        if int(delay) != delay or delay < 1:
            raise ValueError(f"delay = {delay} violates delay >= 1 (an integer); without a "
                             "latency use sim.ekf.MrpEkf")
        lib = lib or CLibrary()
        self.delay = int(delay)
        self.lagged = MrpEkf(values, lib=lib)
        self.current = MrpEkf(values, lib=lib)
        self.nx = self.current.nx
        #: (tau, tau_d, gyro, Ts) of the steps the lagged filter has not taken yet
        self._pending: deque = deque()
        self._z = np.full(6, np.nan)

    @property
    def x(self) -> np.ndarray:
        """The current estimate (step k)."""
        return self.current.x

    @property
    def P(self) -> np.ndarray:
        return self.current.P

    @property
    def std(self) -> np.ndarray:
        return self.current.std

    @property
    def nis(self) -> float:
        """The normalised innovation of the lagged filter's last update."""
        return self.lagged.nis

    def reset(self, x0, P0=None) -> np.ndarray:
        """Start both filters from ``x0`` (the solution of the start attitude and the
        gyro at step 0)."""
        self.lagged.reset(x0, P0)
        self._pending.clear()
        out = self.current.reset(x0, P0)
        return out

    def step(self, tau, tau_d, z, have_attitude, Ts) -> np.ndarray:
        """One step ``k``: the torques applied over the step before it, ``z = [the
        solution of step k - delay (when have_attitude), the gyro of step k]``.
        Returns the current estimate."""
        self._pending.append((np.array(tau, float), np.array(tau_d, float),
                              np.array(z[3:6], float), float(Ts)))
        zb = self._z
        if len(self._pending) > self.delay:           # the lagged filter takes step j
            tau_j, tau_d_j, gyro_j, Ts_j = self._pending.popleft()
            zb[0:3] = z[0:3] if have_attitude else np.nan
            zb[3:6] = gyro_j
            self.lagged.step(tau_j, tau_d_j, zb, have_attitude, Ts_j)
            if have_attitude:   # propagate the fused solution forward to step k again
                self.current.x, self.current.P = self.lagged.x, self.lagged.P
                zb[0:3] = np.nan
                for tau_i, tau_d_i, gyro_i, Ts_i in self._pending:
                    zb[3:6] = gyro_i
                    self.current.step(tau_i, tau_d_i, zb, False, Ts_i)
                return self.current.x
        elif have_attitude:
            raise ValueError("an attitude solution arrived before the first step it can "
                             f"describe (delay = {self.delay} steps)")
        zb[0:3] = np.nan
        zb[3:6] = z[3:6]
        return self.current.step(tau, tau_d, zb, False, Ts)
