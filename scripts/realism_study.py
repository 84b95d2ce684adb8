"""What the realistic vehicle (issue 11) does to the laws: the README's tables.

Two studies, every flight through ``sim.flight.fly`` (the Quadrotor FMU at 1 kHz,
the paper's start and figure-8 in the paper's wind, seed 0):

1. the paper's law (``controller_variant = 0``) and the limits-aware variant (1)
   on the scenarios ``paper`` (motors unlimited), ``paper-limited`` (limited) and
   ``realistic`` (limited, with the realistic vehicle and sensors), each as the
   scenario defines it (sensors and the MRP-EKF in the loop);
2. each realism term alone, on the variant flying the ``limited`` scenario (motors
   limited, idle at t = 0): motor lag 0-80 ms, mass error -20..+20 %, inertia
   error, drag with the true attitude fed back (the term alone); gyro bias and
   attitude latency with the sensors and the EKF in the loop (they act only
   through it), the bias with and without the bias state, the latency fused at
   its own time and naively.

Run by nobody's CI (it is a measurement, about a minute on two cores)::

    python scripts/realism_study.py [--duration 40] [--workers 2] [--json out.json]

It prints both tables as Markdown, the way the README shows them.
"""
from __future__ import annotations

import argparse
import json
import math
import os
from concurrent.futures import ProcessPoolExecutor

from mrpquad.sim import flight, metrics, scenarios

#: the realism terms of study 2: (term, parameter values, with the EKF)
TERMS = (
    [("motor lag", {"tau_motor": t}, False) for t in (0.0, 0.01, 0.02, 0.03, 0.04, 0.05,
                                                       0.06, 0.07, 0.08)]
    + [("mass error", {"mass_error": e}, False) for e in (-0.2, -0.1, 0.1, 0.2)]
    + [("inertia error", {"inertia_error": e}, False) for e in (-0.2, -0.1, 0.1, 0.2)]
    + [("drag", d, False) for d in ({"drag_xy": 0.1}, {"drag_z": 0.05},
                                    {"drag_xy": 0.1, "drag_z": 0.05},
                                    {"drag_xy": 0.3, "drag_z": 0.15})]
    + [("sensors and EKF", {}, True)]
    + [("gyro bias", {"gyro_bias": b, "ekf_gyro_bias": e}, True)
       for b in (0.01, 0.02, 0.05) for e in (0, 1)]
    + [("attitude latency", {"attitude_latency": lat, "ekf_latency_compensation": c}, True)
       for lat in (0.005, 0.01, 0.02, 0.03) for c in (1, 0)]
)
#: the metrics of a row
KEYS = ("height_lost", "time_upright", "tracking_rms", "ekf_attitude_rms_deg",
        "saturation_fraction", "F_min", "F_max")


def _fly(job) -> dict:
    name, values, estimator, duration = job
    log = flight.fly(scenarios.get(name), duration=duration, seed=0,
                     overrides=values, with_estimator=estimator)
    m = metrics.compute(log)
    return {"scenario": name, "values": values, "estimator": estimator,
            "stopped": log.stopped, **{k: m.get(k) for k in KEYS}}


def jobs(duration: float) -> tuple[list, list]:
    side = [(name, {"controller_variant": v}, True, duration)
            for name in ("paper", "paper-limited", "realistic") for v in (0, 1)]
    terms = [("limited", {**values, **({} if ekf else {"attitude_source": 0})}, ekf,
              duration) for _, values, ekf in TERMS]
    return side, terms


def _fmt(v, unit="", scale=1.0, digits=3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    return f"{v * scale:.{digits}f}{unit}"


def side_by_side_table(rows) -> str:
    head = ("| | " + " | ".join(f"`{r['scenario']}`, {'paper law' if r['values']['controller_variant'] == 0 else 'variant'}"
                                for r in rows) + " |")
    lines = [head, "|---" * (len(rows) + 1) + "|"]
    spec = [("height lost", "height_lost", " m", 1, 3),
            ("upright (tilt < 5 deg, rate < 1 rad/s) at", "time_upright", " s", 1, 3),
            ("tracking RMS after 10 s", "tracking_rms", " mm", 1e3, 1),
            ("EKF attitude error RMS", "ekf_attitude_rms_deg", " deg", 1, 2),
            ("saturated samples", "saturation_fraction", " %", 100, 2)]
    for label, key, unit, scale, digits in spec:
        lines.append(f"| {label} | " + " | ".join(_fmt(r[key], unit, scale, digits)
                                                for r in rows) + " |")
    lines.append("| motor thrusts | " + " | ".join(
        f"{r['F_min']:.2f}..{r['F_max']:.2f} N" for r in rows) + " |")
    lines.append("| stopped | " + " | ".join(r["stopped"] or "no" for r in rows) + " |")
    return "\n".join(lines)


def terms_table(rows) -> str:
    lines = ["| term | value | height lost | upright at | tracking RMS after 10 s | "
             "EKF attitude RMS |", "|---|---|---|---|---|---|"]
    for (term, values, ekf), r in zip(TERMS, rows):
        shown = ", ".join(f"{k} = {v:g}" for k, v in values.items()) or \
            ("the ideal vehicle" if not ekf else "no bias, no latency")
        lines.append(f"| {term} | {shown} | {_fmt(r['height_lost'], ' m')} | "
                     f"{_fmt(r['time_upright'], ' s')} | "
                     f"{_fmt(r['tracking_rms'], ' mm', 1e3, 1)} | "
                     f"{_fmt(r['ekf_attitude_rms_deg'], ' deg', 1, 2) if ekf else '(true attitude)'} |")
    return "\n".join(lines)


def main() -> None:
    from mrpquad.codegen import ensure_built
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=40.0, help="flight time, s (40)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--json", default=None, help="also write the rows to this JSON file")
    a = ap.parse_args()
    ensure_built()
    side, terms = jobs(a.duration)
    with ProcessPoolExecutor(max_workers=a.workers) as ex:
        side_rows = list(ex.map(_fly, side))
        term_rows = list(ex.map(_fly, terms))
    print("## The laws on the scenarios (EKF in the loop, seed 0)\n")
    print(side_by_side_table(side_rows))
    print("\n## Each realism term alone (the variant, the `limited` scenario)\n")
    print(terms_table(term_rows))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"duration": a.duration, "side_by_side": side_rows,
                       "terms": term_rows}, fh, indent=1)


if __name__ == "__main__":
    main()
