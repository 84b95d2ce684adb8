"""Faults injected at the flight boundary of the campaign engine, for the tests.

The engine runs ``flight_fn(spec, flight, timeout)`` per task (default
:func:`mrpquad.sim.campaign.fly_one`, the product); :class:`Faults` is such a
function that misbehaves on chosen flights the way a real flight can (a
Python exception, a process that dies as on a segfault, a call that never
returns) and flies every other flight with ``fly_one``.  It exists only here:
nothing in the package knows of it.  The tests ship it to the workers by value
(``cloudpickle.register_pickle_by_value``), so a worker needs no tests folder.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field


@dataclass
class Faults:
    """``plan``: flight id -> ``"raise"`` | ``"exit"`` (the worker process dies,
    at every attempt) | ``"hang"`` (never returns) | ``"pause"`` (the first
    attempt writes its pid to ``pid_file`` and waits ``pause_s`` before
    flying, for a test that kills that process from outside)."""

    plan: dict = field(default_factory=dict)
    pid_file: str = ""
    pause_s: float = 5.0

    def __call__(self, spec, flight: int, timeout: float) -> dict:
        from mrpquad.sim.campaign import fly_one
        what = self.plan.get(flight)
        if what == "raise":
            raise RuntimeError(f"injected failure of flight {flight}")
        if what == "exit":
            os._exit(70)      # as a crash in C would: no cleanup, no exception
        if what == "hang":
            while True:       # never returns, never looks at a deadline
                time.sleep(1.0)
        if what == "pause" and not os.path.exists(self.pid_file):
            tmp = self.pid_file + ".tmp"
            with open(tmp, "w") as fh:
                fh.write(str(os.getpid()))
            os.replace(tmp, self.pid_file)
            time.sleep(self.pause_s)
        return fly_one(spec, flight, timeout)
