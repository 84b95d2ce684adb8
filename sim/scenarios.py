"""Named scenarios: each a full set of parameter values, start state, reference,
disturbance and duration.  ``mrpquad scenarios`` lists them.

Parameter values not given here are the defaults of ``model/params.py``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

#: Section VII: p = [2, 2, 8] m, v = 0, omega = [0, 2 pi, 0] rad/s,
#: sigma = [0, 1, 0] (upside down: half turn about y).
PAPER_START = {"p_x": 2.0, "p_y": 2.0, "p_z": 8.0, "sigma_1": 0.0, "sigma_2": 1.0,
               "sigma_3": 0.0, "omega_1": 0.0, "omega_2": 2 * math.pi, "omega_3": 0.0}


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    params: dict = field(default_factory=dict)
    start: dict = field(default_factory=dict)
    reference: str = "figure8"
    reference_args: dict = field(default_factory=dict)
    disturbance: str = "paper"
    disturbance_args: dict = field(default_factory=dict)
    duration: float = 40.0
    rate: float = 1000.0
    #: time after which tracking and observer errors are measured, s
    transient: float = 10.0
    #: the goal (sim.metrics.goal): upright and within this distance of the
    #: reference at the end of the flight, m
    goal_tolerance: float = 0.05
    #: whether the scenario is expected to meet its goal, and if not, why
    expect_goal: bool = True
    why_not: str = ""

    def with_params(self, name: str, description: str, *, expect_goal: bool = True,
                    why_not: str = "", **params) -> "Scenario":
        return replace(self, name=name, description=description,
                       params={**self.params, **params}, expect_goal=expect_goal,
                       why_not=why_not)


_PAPER = Scenario(
    name="paper",
    description="Section VII as printed: upside down and spinning at 2 pi rad/s about y, "
                "figure-8 at 10 m, sinusoidal wind; up-down recovery on; motors unlimited "
                "(as the paper's own simulation evidently was); MRP-EKF in the loop",
    params={"use_motor_limits": 0, "use_recovery": 1, "attitude_source": 1},
    start=PAPER_START,
)

SCENARIOS: dict[str, Scenario] = {s.name: s for s in (
    _PAPER,
    _PAPER.with_params("paper-no-recovery",
                       "the paper's flight without the up-down recovery of Section VI "
                       "(its Fig 6 and 10)", use_recovery=0, expect_goal=False,
                       why_not="without Section VI's recovery the vehicle falls about 47 m "
                               "and is still about 9 m off the figure-8 at 40 s (the "
                               "paper's Fig 10: z converges only after a long time)"),
    _PAPER.with_params("paper-limited",
                       "the paper's flight with each motor held in [0, r m g / 4]: what a "
                       "real vehicle with the paper's thrust-to-weight ratio would do",
                       use_motor_limits=1),
    _PAPER.with_params("limited",
                       "the paper's flight on a vehicle that could exist: each motor held in "
                       "[0, r m g / 4], flown by the limits-aware variant (priority "
                       "allocation, flip-and-brake recovery, retuned attitude gains; "
                       "controller_variant = 1); MRP-EKF in the loop",
                       use_motor_limits=1, controller_variant=1),
    _PAPER.with_params("realistic",
                       "the paper's flight on a realistic vehicle (issue 11), flown by the "
                       "limits-aware variant with the MRP-EKF: motors limited with a 40 ms "
                       "lag, idle at the start; drag 0.1 / 0.05 N s/m; 10 % heavier and 10 % "
                       "less inertia than the controller and the EKF believe; a gyro bias "
                       "of 0.02 rad/s (standard deviation, drawn from the seed) that the EKF "
                       "estimates; the attitude solution 10 ms late",
                       use_motor_limits=1, controller_variant=1, tau_motor=0.04,
                       drag_xy=0.1, drag_z=0.05, mass_error=0.1, inertia_error=-0.1,
                       gyro_bias=0.02, attitude_latency=0.01, ekf_gyro_bias=1),
    Scenario(
        name="hover-upside-down",
        description="exactly inverted at rest (half turn about x), hover at [0, 0, 10] m, "
                    "no wind, motors limited, MRP-EKF in the loop",
        params={"use_motor_limits": 1, "use_recovery": 1, "attitude_source": 1},
        start={"p_x": 0.0, "p_y": 0.0, "p_z": 10.0, "sigma_1": 1.0, "sigma_2": 0.0,
               "sigma_3": 0.0},
        reference="hover", reference_args={"x": 0.0, "y": 0.0, "z": 10.0},
        disturbance="none", duration=10.0, transient=5.0, expect_goal=False,
        why_not="with limited motors the paper's law rights itself from exactly inverted "
                "at rest only after losing about 7 m and drifting about 55 m sideways; its "
                "bounded outer loop (Eq 38) closes that gap at about 1 m/s, too slowly for "
                "10 s (with --set controller_variant=1, or with unlimited motors, it meets "
                "the goal)"),
)}


def get(name: str) -> Scenario:
    try:
        return SCENARIOS[name]
    except KeyError:
        raise KeyError(f"unknown scenario {name!r}; known: {', '.join(SCENARIOS)}") from None
