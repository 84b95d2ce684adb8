"""SI units used by the model, as exponents of the SI base units.

``modelDescription.xml`` renders its ``UnitDefinitions`` from this table; each
parameter and signal names its unit by a key of :data:`UNITS`.
"""
from __future__ import annotations

import math

# name -> (exponents of kg, m, s, rad), factor to the base unit
UNITS: dict[str, tuple[dict[str, int], float]] = {
    "1": ({}, 1.0),
    "kg": ({"kg": 1}, 1.0),
    "m": ({"m": 1}, 1.0),
    "s": ({"s": 1}, 1.0),
    "m/s": ({"m": 1, "s": -1}, 1.0),
    "m/s2": ({"m": 1, "s": -2}, 1.0),
    "m/s3": ({"m": 1, "s": -3}, 1.0),
    "m/s4": ({"m": 1, "s": -4}, 1.0),
    "N": ({"kg": 1, "m": 1, "s": -2}, 1.0),
    "N.m": ({"kg": 1, "m": 2, "s": -2}, 1.0),
    "N/s": ({"kg": 1, "m": 1, "s": -3}, 1.0),
    "N.s/m": ({"kg": 1, "s": -1}, 1.0),
    "kg.m2": ({"kg": 1, "m": 2}, 1.0),
    "rad": ({"rad": 1}, 1.0),
    "rad/s": ({"rad": 1, "s": -1}, 1.0),
    "rad/s2": ({"rad": 1, "s": -2}, 1.0),
    "1/s": ({"s": -1}, 1.0),
    "1/m": ({"m": -1}, 1.0),
    "s/m": ({"s": 1, "m": -1}, 1.0),
    "N.m.s": ({"kg": 1, "m": 2, "s": -1}, 1.0),
    "1/(kg.m2)": ({"kg": -1, "m": -2}, 1.0),
    "deg": ({"rad": 1}, math.pi / 180.0),
    # the baselines' gains (issue 13)
    "N/m": ({"kg": 1, "s": -2}, 1.0),
    "N.s/m": ({"kg": 1, "s": -1}, 1.0),
    "1/s2": ({"s": -2}, 1.0),
    "Hz": ({"s": -1}, 1.0),
    "deg/s": ({"rad": 1, "s": -1}, math.pi / 180.0),
    "s/rad": ({"s": 1, "rad": -1}, 1.0),
    "1/rad": ({"rad": -1}, 1.0),
    "s2/rad": ({"s": 2, "rad": -1}, 1.0),
}
