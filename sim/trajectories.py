"""Reference trajectories: desired position and its first four derivatives.

Each function maps a time vector ``t`` (s, shape (N,)) to an array (N, 15) of
``[p_d, v_d, a_d, j_d, s_d]`` (position, velocity, acceleration, jerk, snap) in
the inertial frame, laid out as :data:`mrpquad.model.control.REFERENCE`, with
the derivatives in closed form.
"""
from __future__ import annotations

from typing import Callable

import numpy as np


def figure8(t, center_x: float = 5.0, amp_x: float = 5.0, amp_y: float = 1.0,
            height: float = 10.0, period: float = 36.0) -> np.ndarray:
    """The paper's figure-8 (Section VII): ``p_d = [5 (1 - cos(pi t/18)),
    sin(pi t/9), 10]`` with the default arguments (period 36 s)."""
    t = np.asarray(t, dtype=float)
    w1 = 2 * np.pi / period
    w2 = 2 * w1
    z = np.zeros_like(t)
    c1, s1, c2, s2 = np.cos(w1 * t), np.sin(w1 * t), np.cos(w2 * t), np.sin(w2 * t)
    p = [center_x - amp_x * c1, amp_y * s2, z + height]
    v = [amp_x * w1 * s1, amp_y * w2 * c2, z]
    a = [amp_x * w1**2 * c1, -amp_y * w2**2 * s2, z]
    j = [-amp_x * w1**3 * s1, -amp_y * w2**3 * c2, z]
    snap = [-amp_x * w1**4 * c1, amp_y * w2**4 * s2, z]
    return np.column_stack(p + v + a + j + snap)


def hover(t, x: float = 0.0, y: float = 0.0, z: float = 10.0) -> np.ndarray:
    """A fixed setpoint."""
    t = np.asarray(t, dtype=float)
    out = np.zeros((t.size, 15))
    out[:, 0:3] = (x, y, z)
    return out


def circle(t, radius: float = 2.0, period: float = 10.0, height: float = 10.0) -> np.ndarray:
    """A horizontal circle about the origin, counter-clockwise."""
    t = np.asarray(t, dtype=float)
    w = 2 * np.pi / period
    c, s, z = np.cos(w * t), np.sin(w * t), np.zeros_like(t)
    return np.column_stack([radius * c, radius * s, z + height,
                            -radius * w * s, radius * w * c, z,
                            -radius * w**2 * c, -radius * w**2 * s, z,
                            radius * w**3 * s, -radius * w**3 * c, z,
                            radius * w**4 * c, radius * w**4 * s, z])


REFERENCES: dict[str, Callable[..., np.ndarray]] = {
    "figure8": figure8, "hover": hover, "circle": circle}
