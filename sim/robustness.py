"""Robustness over the attitude space: the campaign ``so3`` under its old name.

``mrpquad robustness`` is ``mrpquad campaign so3`` (the same command
function); this module keeps the study's Python names on top of the campaign
engine (:mod:`sim.campaign`), with no flight logic of its own: the starts are
those of ``sim/campaigns/so3.toml`` (its ``[[fixed]]`` special starts first,
then attitudes uniform over SO(3) with spins up to 2 pi rad/s), each outcome
is :func:`sim.outcome.evaluate`'s.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

#: the setpoint of the hover (the base scenario's reference)
SETPOINT = (0.0, 0.0, 10.0)


def _so3():
    from .spec import load
    return load("so3")


def special_starts() -> list[tuple[np.ndarray, np.ndarray, str]]:
    """The deterministic starts of the so3 campaign: ``(sigma0, omega0, label)``."""
    return [(np.array(f["sigma"]), np.array(f["omega"]), f["label"]) for f in _so3().fixed]


def study(n: int = 500, seed: int = 0, duration: float = 10.0, tolerance: float = 0.05,
          params: dict | None = None, workers: int | None = None, progress: bool = False,
          estimator: bool = False) -> list[SimpleNamespace]:
    """Fly the so3 campaign's first ``n`` starts on a LocalCluster of
    ``workers`` processes (in memory, no folder) and return their rows, with
    ``sigma0``, ``omega0`` (lists) as attributes beside the columns of
    results.parquet (``success``, ``reason``, ``height_lost``, ...)."""
    from . import campaign, spec as specmod
    sets = {k: [float(v)] for k, v in (params or {}).items()}
    s = specmod.with_overrides(_so3(), n=n, seed=seed, duration=duration, tolerance=tolerance,
                               estimator=estimator, sets=sets)
    result = campaign.run(s, None, workers=workers, progress=progress)
    return [SimpleNamespace(**r, sigma0=[r[f"sigma_{i}"] for i in "123"],
                            omega0=[r[f"omega_{i}"] for i in "123"]) for r in result.rows]


def summarize(outcomes: list) -> dict:
    """The study's figures over rows of :func:`study`."""
    ok = [o for o in outcomes if o.success]
    return {
        "n": len(outcomes),
        "success_rate": len(ok) / len(outcomes) if outcomes else math.nan,
        "failures": len(outcomes) - len(ok),
        "any_nan": any(o.nan for o in outcomes),
        "worst_height_lost": max(o.height_lost for o in outcomes),
        "worst_height_lost_success": max((o.height_lost for o in ok), default=math.nan),
        "worst_settling_time": max((o.settling_time for o in ok), default=math.nan),
        "median_settling_time": float(np.median([o.settling_time for o in ok])) if ok
        else math.nan,
        "longest_recovery": max(o.recovery_end for o in outcomes),
    }
