"""Hypothesis strategies of the tests, one definition each.

* the attitude space of the MRP toolkit (model/mrp.py): unit vectors, norms
  with weight on 0, the switching surface |sigma| = 1 (both sides) and large
  values, and MRPs built from them;
* the plant's states, inputs and parameter vectors (model/plant.py);
* the attitude-rate EKF's states, torques and parameter vectors (model/ekf.py).
"""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from mrpquad.model import params


def vectors(lo: float, hi: float, n: int = 3):
    """numpy vectors of n floats in [lo, hi]."""
    return st.tuples(*[st.floats(lo, hi)] * n).map(np.asarray)


#: unit vectors (directions), not too close to the zero vector before normalising
unit_vectors = vectors(-1.0, 1.0).filter(lambda v: float(np.linalg.norm(v)) > 0.1).map(
    lambda v: np.asarray(v) / np.linalg.norm(v))
seeds = st.integers(0, 2**32 - 1)

# ---------------------------------------------------------------- MRPs (model/mrp.py)
#: Vectors whose norm is exactly 1 in floating point (on the switching surface).
EXACT_UNIT = [
    [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0],
    [0.6, 0.8, 0.0], [0.0, -0.6, 0.8], [-0.8, 0.0, 0.6], [0.5, 0.5, 0.5 * np.sqrt(2.0)],
]
EXACT_UNIT = [v for v in EXACT_UNIT if float(np.dot(v, v)) == 1.0]
assert len(EXACT_UNIT) >= 6  # the axis vectors at least

SPECIAL_NORMS = [0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.1, 0.5, 1 - 1e-6, 1 - 1e-9, 1.0,
                 1 + 1e-9, 1 + 1e-6, 2.0, 10.0, 1e2, 1e3]


def norms(lo=0.0, hi=1e3):
    """|sigma| in [lo, hi] with explicit weight on 0, ~1 (both sides) and hi."""
    lo_exp = np.log10(max(lo, 1e-12))
    return st.one_of(
        st.sampled_from([n for n in SPECIAL_NORMS if lo <= n <= hi]),
        st.floats(max(lo, 0.0), min(1.0, hi)) if lo <= 1.0 else st.nothing(),
        st.floats(max(lo, 1 - 1e-7), min(hi, 1 + 1e-7)),
        st.floats(lo_exp, np.log10(hi)).map(lambda e: float(10.0 ** e)),
    ).filter(lambda n: lo <= n <= hi and (n == 0.0 or n >= 1e-12))
    # 0 < |sigma| < 1e-12 is left out of the random sampling: below
    # |sigma| ~ 1e-150 the model's guarded shadow is not the shadow, a known
    # bug covered deterministically by test_eq53_relative_tiny_sigma.


def sigmas(lo=0.0, hi=1e3):
    """MRPs over the whole attitude space (|sigma| in [lo, hi])."""
    scaled = st.builds(lambda n, d: n * d, norms(lo, hi), unit_vectors)
    exact = st.sampled_from([np.array(v) for v in EXACT_UNIT])
    return st.one_of(exact, scaled) if lo <= 1.0 <= hi else scaled


#: body rates of the MRP toolkit's tests, rad/s
omegas = vectors(-10.0, 10.0)
#: thrust magnitudes from 1e-6 to 1e6 N (Eq 49 at any scale)
thrust_mags = st.one_of(st.sampled_from([1e-6, 1.0, 4.2, 1e6]),
                        st.floats(-6, 6).map(lambda e: float(10.0 ** e)))


def _sigmas_around_the_ball(norm_strategy):
    """MRPs of the given norms (plus the exact half turns about y and x)."""
    return st.one_of(st.sampled_from([np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])]),
                     st.builds(lambda n, d: n * d, norm_strategy, unit_vectors))


# ---------------------------------------------------------------- the plant (model/plant.py)
plant_sigmas = _sigmas_around_the_ball(st.one_of(
    st.sampled_from([0.0, 1e-6, 1 - 1e-9, 1.0, 1 + 1e-9, 10.0]),
    st.floats(0.0, 1.0), st.floats(-3.0, 2.0).map(lambda e: 10.0**e)))
# Per-motor limit at the defaults is r m g / 4 = 4.02 N: thrusts from -2 to 7 N
# are inside and outside the bounds on both sides.
thrusts = vectors(-2.0, 7.0, 4)
#: [p, v, sigma, omega, F_act]: the rigid body and the motors' actual thrusts
plant_states = st.builds(lambda p, v, s, w, Fa: np.concatenate([p, v, s, w, Fa]),
                         vectors(-10.0, 10.0), vectors(-5.0, 5.0), plant_sigmas,
                         vectors(-20.0, 20.0), vectors(0.0, 5.0, 4))
plant_inputs = st.builds(lambda F, d, t: np.concatenate([F, d, t]),
                         thrusts, vectors(-2.0, 2.0), vectors(-0.1, 0.1))
plant_parameters = st.builds(
    lambda lim, m, d, c, r, J, g, real: params.vector(
        {"use_motor_limits": lim, "m": m, "d": d, "c": c, "r": r,
         "J_1": J[0], "J_2": J[1], "J_3": J[2], "g": g,
         "tau_motor": real[0], "drag_xy": real[1], "drag_z": real[2],
         "mass_error": real[3], "inertia_error": real[4]}),
    st.sampled_from([0, 1]), st.floats(0.2, 2.0), st.floats(0.05, 0.5),
    st.floats(0.0, 0.1), st.floats(1.5, 5.0), vectors(1e-3, 2e-2),
    st.sampled_from([0.0, 9.81]),
    # the realistic vehicle (issue 11): motor lag (0 = none), drag, model error
    st.tuples(st.one_of(st.just(0.0), st.floats(1e-3, 0.2)), st.floats(0.0, 0.5),
              st.floats(0.0, 0.5), st.floats(-0.5, 0.5), st.floats(-0.5, 0.5)))
limit_flags = st.sampled_from([0, 1])

# ---------------------------------------------------------------- the EKF (model/ekf.py)
ekf_sigmas = _sigmas_around_the_ball(st.one_of(
    st.sampled_from([0.0, 1e-6, 1 - 1e-9, 1.0, 1 + 1e-9, 3.0]),
    st.floats(0.0, 1.0), st.floats(1.0, 3.0)))
ekf_omegas = vectors(-20.0, 20.0)
ekf_states = st.builds(lambda s, w: np.r_[s, w], ekf_sigmas, ekf_omegas)
#: torques, N m; magnitudes below 1e-12 N m are taken as 0 (physically nothing, and
#: near-underflow values such as 1.7e-163 break solve_ivp's step-size heuristic)
torques = vectors(-0.1, 0.1).map(lambda v: np.where(np.abs(v) < 1e-12, 0.0, v))
ekf_parameters = st.one_of(
    st.just(params.vector()),
    st.builds(lambda J: params.vector({"J_1": J[0], "J_2": J[1], "J_3": J[2]}),
              vectors(1e-3, 2e-2)))
