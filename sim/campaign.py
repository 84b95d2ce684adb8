"""The campaign engine: many flights as tasks on ``dask.distributed``.

:func:`run` flies every flight of a :class:`sim.spec.CampaignSpec` that its
folder does not hold yet, in tasks of a few flights (:func:`chunk_size`), on a
``LocalCluster`` of ``workers`` processes (one thread each, listening on
127.0.0.1 only) or on an existing cluster (``scheduler``: ``tcp://`` or
``tls://`` with the ``distributed`` security options), and writes each row as
it comes (:mod:`sim.store`), then ``summary.json``, ``report.md`` and
``figures/`` (:mod:`sim.campaign_report`).

What a flight can do to the campaign, and what is recorded:

* it raises: caught on the worker, recorded as failed (``raised``) with the
  exception; nothing else happens;
* it runs past the per-flight time limit: the flight loop checks its deadline
  between blocks of steps and stops it (``timeout``); a flight that does not
  return at all (stuck in C, or in a loop that never checks) is found by the
  client's watchdog (:func:`running` on every worker), recorded (``hung``), its
  task cancelled and its worker restarted by its nanny;
* it kills its worker process: the scheduler retries its task once
  (``allowed-failures = 1`` on the LocalCluster), then reports it
  ``KilledWorker``; the task's flights are flown again one per task, and the
  one that kills its worker again is recorded (``killed``); a task that was
  only queued on that worker is flown again elsewhere;
* the scheduler goes away: the command ends (:class:`CampaignError`) with
  what was flown saved.

The FMU and libmrpquad reach the workers as the installed package: every
worker imports ``mrpquad`` (it must be installed there, the same version) and
builds the FMUs into its own build folder on first use
(:func:`mrpquad.codegen.ensure_built`, safe under concurrent processes);
:func:`_warm_up` does it on every worker before the first flight and reports
each worker's versions.  Nothing but the spec and the flight ids is sent.
"""
from __future__ import annotations

import logging
import math
import os
import queue
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from . import outcome as outcome_mod
from .spec import CampaignSpec

#: seconds a flight may take before it is stopped (``--timeout``)
DEFAULT_TIMEOUT = 60.0
#: seconds to reach an existing scheduler before giving up
CONNECT_TIMEOUT = 5.0
#: a flight seen running this long past its time limit is taken as hung
HANG_GRACE = (2.0, 0.5, 60.0)   # max(2 s, 0.5 timeout), at most 60 s
#: seconds between two looks of the watchdog at the running flights
WATCH_EVERY = 1.0
#: retries of a flight whose worker died (the scheduler's allowed-failures)
ALLOWED_FAILURES = 1


class CampaignError(RuntimeError):
    """The campaign could not run (no cluster, workers without mrpquad, ...)."""


class SchedulerError(CampaignError, ValueError):
    """The scheduler address is bad or cannot be reached (a usage error)."""


# ============================================================ the worker side
#: flights running in this (worker) process: flight id -> time.monotonic() at start
_RUNNING: dict[int, float] = {}
_FMU: dict[str, Path] = {}


def running() -> dict[int, float]:
    """Seconds each flight of this process has been running (for the watchdog)."""
    now = time.monotonic()
    return {fid: now - t0 for fid, t0 in list(_RUNNING.items())}


def _known(dask_scheduler, keys) -> list:
    """The ``keys`` the scheduler still has tasks for."""
    return [k for k in keys if k in dask_scheduler.tasks]


def _cancel(client, futures, timeout: float = 10.0) -> None:
    """Cancel ``futures`` and wait until the scheduler has let them go: a cancel
    travels on the client's batched stream and could otherwise arrive after the
    worker restart that follows it, and the scheduler would fly the task again."""
    if not futures:
        return
    client.cancel(futures)
    keys = [f.key for f in futures]
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if not client.run_on_scheduler(_known, keys=keys):
                return
        except Exception:
            return
        time.sleep(0.05)


def _pause(dask_worker) -> None:
    """Pause this worker (the scheduler gives a paused worker no tasks)."""
    from distributed.core import Status
    dask_worker.status = Status.paused


def _worker_name() -> str:
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return f"local:{os.getpid()}"


def _fmu_path() -> Path:
    """The Quadrotor FMU, built and checked once per process."""
    if "Quadrotor" not in _FMU:
        from mrpquad.codegen import fmu_path
        _FMU["Quadrotor"] = fmu_path("Quadrotor")
    return _FMU["Quadrotor"]


def _warm_up() -> dict:
    """Build (if needed) and load the FMU and the library in this process;
    return the versions and the FMU's GUID."""
    from mrpquad.codegen.clib import CLibrary
    from fmpy import read_model_description

    from .provenance import versions
    path = _fmu_path()
    CLibrary.shared()
    return {"versions": versions(), "guid": read_model_description(str(path)).guid,
            "pid": os.getpid()}


def fly_one(spec: CampaignSpec, flight: int, timeout: float) -> dict:
    """Fly flight ``flight`` of ``spec`` here and return its row."""
    from . import flight as flight_mod
    from .stops import FlightTimeout
    f = spec.flight(flight)
    t0 = time.perf_counter()
    try:
        log = flight_mod.fly(f.scenario, seed=f.seed,
                             estimator="fused" if f.estimator else "none",
                             fmu_path=_fmu_path(), reuse_instance=True, deadline=t0 + timeout,
                             allow_unstable_rate=spec.allow_unstable_rate)
        out = outcome_mod.evaluate(log, f.tolerance)
    except FlightTimeout as exc:
        out = outcome_mod.failed("timeout", f"{exc} (limit {timeout:g} s)", f.scenario.start)
    except flight_mod.UnstableRate as exc:   # a drawn gain can break the bound
        out = outcome_mod.failed("unstable rate", str(exc), f.scenario.start)
    return row(spec, f, out, wall_s=time.perf_counter() - t0, worker=_worker_name())


def _task(fn: Callable, spec: CampaignSpec, flights: list[int], timeout: float) -> list[dict]:
    """What a worker runs per task: ``fn`` (default :func:`fly_one`) for each of
    ``flights`` in turn, each watched (:func:`running`), any exception recorded
    as that flight's failure."""
    rows = []
    for flight in flights:
        _RUNNING[flight] = time.monotonic()
        t0 = time.perf_counter()
        try:
            rows.append(fn(spec, flight, timeout))
        except Exception as exc:  # the flight's failure, not the campaign's
            rows.append(failure_row(spec, flight, "raised", f"{type(exc).__name__}: {exc}",
                                    worker=_worker_name(), wall_s=time.perf_counter() - t0))
        finally:
            _RUNNING.pop(flight, None)
    return rows


def row(spec: CampaignSpec, f, out: outcome_mod.Outcome, *, wall_s: float, worker: str) -> dict:
    """The row of results.parquet of one flight."""
    values = f.scenario.params
    cv = values.get("controller_variant")
    if cv is None:
        from mrpquad.model import params as ptable
        cv = ptable.BY_NAME["controller_variant"].default
    return {"flight": f.flight, "draw": f.draw, "variant": f.variant,
            "variant_label": f.variant_label, "label": f.label, "seed": spec.seed,
            "sensor_seed": f.seed, "controller_variant": int(cv), **f.columns,
            **out.as_row(), "wall_s": float(wall_s), "worker": worker}


def failure_row(spec: CampaignSpec, flight: int, category: str, reason: str, *,
                worker: str = "", wall_s: float = math.nan) -> dict:
    """The row of a flight that gave no outcome (raised, hung, killed)."""
    f = spec.flight(flight)
    return row(spec, f, outcome_mod.failed(category, reason, f.scenario.start),
               wall_s=wall_s, worker=worker)


# ============================================================ the cluster
def _check_address(address: str) -> None:
    from urllib.parse import urlsplit
    scheme, sep, rest = address.partition("://")
    if not sep or scheme not in ("tcp", "tls") or not rest:
        raise SchedulerError(f"--scheduler {address!r}: give tcp://HOST:PORT or "
                             f"tls://HOST:PORT")
    host = urlsplit(f"{scheme}://{rest}").hostname or ""
    if scheme == "tcp" and host not in ("127.0.0.1", "localhost", "::1"):
        print(f"mrpquad: warning: plain tcp:// to {host}: the scheduler runs whatever code "
              f"any client on the network sends it; use tls:// with certificates beyond "
              f"one machine", file=sys.stderr)


@dataclass
class Cluster:
    """A client and, for a LocalCluster, the cluster it owns."""

    client: object
    cluster: object = None
    where: str = ""

    def close(self) -> None:
        for x in (self.client, self.cluster):
            if x is not None:
                try:
                    x.close()
                except Exception:  # closing is best effort; the flights are saved
                    pass


def connect(*, workers: int | None = None, scheduler: str | None = None, security=None,
            connect_timeout: float = CONNECT_TIMEOUT) -> Cluster:
    """A client of a new LocalCluster (``workers`` processes, default: the
    cores) or of the scheduler at ``scheduler``."""
    import dask
    from distributed import Client, LocalCluster
    # one task per worker thread at a time (none waits queued on a worker, so a
    # dying worker takes only the flight it was flying) and one retry of it
    dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
                     "distributed.scheduler.worker-saturation": 1.0})
    if scheduler:
        _check_address(scheduler)
        if scheduler.startswith("tls://") and security is None and not dask.config.get(
                "distributed.comm.tls.ca-file", None):
            raise SchedulerError(f"--scheduler {scheduler}: tls:// needs certificates: "
                                 f"--tls-ca-file, --tls-cert and --tls-key, or dask's "
                                 f"distributed.comm.tls configuration")
        try:
            client = Client(scheduler, security=security, timeout=connect_timeout,
                            set_as_default=False)
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            detail = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise SchedulerError(f"cannot reach the scheduler at {scheduler} within "
                                 f"{connect_timeout:g} s: {detail}") from None
        return Cluster(client, None, scheduler)
    if workers is not None and workers < 1:
        raise ValueError(f"--workers = {workers} violates workers >= 1")
    n = workers or os.cpu_count() or 1
    # everything on 127.0.0.1 (the scheduler, its HTTP server on a free port, the workers)
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address=":0", scheduler_port=0,
                           silence_logs=logging.CRITICAL)
    client = Client(cluster, set_as_default=False)
    return Cluster(client, cluster, f"LocalCluster of {n} worker processes on 127.0.0.1")


# ============================================================ progress
class Progress:
    """Flights done, failures so far, rate and time left, on stderr: a bar
    redrawn in place on a terminal, a line every 10 % (or minute) otherwise."""

    def __init__(self, total: int, label: str, *, stream=None, enabled: bool = True) -> None:
        self.total, self.label = total, label
        self.stream = stream or sys.stderr
        self.tty = enabled and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.enabled = enabled
        self.t0 = time.monotonic()
        self.done = self.failed = 0
        self._last = 0.0
        self._next_line = 0.1

    def _text(self) -> str:
        el = time.monotonic() - self.t0
        rate = self.done / el if el > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else math.nan
        frac = self.done / self.total if self.total else 1.0
        return (f"{self.label} {self.done}/{self.total} flights, {self.failed} failed, "
                f"{rate:.1f}/s, {_duration(el)} elapsed, "
                f"{_duration(left) if math.isfinite(left) else '?'} left"), frac

    def update(self, done: int, failed: int, force: bool = False) -> None:
        self.done, self.failed = done, failed
        if not self.enabled:
            return
        now = time.monotonic()
        text, frac = self._text()
        if self.tty:
            if force or now - self._last >= 0.2:
                self._last = now
                bar = "#" * int(30 * frac)
                self.stream.write(f"\r[{bar:<30}] {text}\x1b[K")
                self.stream.flush()
        elif force or frac >= self._next_line or now - self._last >= 60.0:
            self._last = now
            while self._next_line <= frac:
                self._next_line += 0.1
            self.stream.write(text + "\n")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            if self.tty or self._next_line <= 1.0:  # the last line is not out yet
                self.update(self.done, self.failed, force=True)
            if self.tty:
                self.stream.write("\n")
                self.stream.flush()


def _duration(s: float) -> str:
    s = max(0.0, s)
    if s < 60:
        return f"{s:.0f}s"
    if s < 3600:
        return f"{int(s // 60)}m{int(s % 60):02d}s"
    return f"{int(s // 3600)}h{int(s % 3600 // 60):02d}m"


# ============================================================ the run
@dataclass
class Result:
    """What :func:`run` did: every row (this session's and the folder's), and
    the figures of this session."""

    spec: CampaignSpec
    rows: list[dict]
    folder: Path | None
    flown: int                      # flights flown in this session
    wall_s: float                   # the whole run
    flights_per_s: float            # this session's flights over its flying time
    where: str
    interrupted: bool = False
    summary: dict = field(default_factory=dict)
    workers: dict = field(default_factory=dict)

    def failed(self) -> list[dict]:
        return [r for r in self.rows if not r["success"]]


def run(spec: CampaignSpec, out: Path | None = None, *, workers: int | None = None,
        scheduler: str | None = None, security=None, timeout: float = DEFAULT_TIMEOUT,
        connect_timeout: float = CONNECT_TIMEOUT, progress: bool = True,
        flight_fn: Callable | None = None, report: bool = True, client=None,
        chunk: int | None = None, command: str = "") -> Result:
    """Fly the campaign (what ``out`` does not hold yet) and write its folder.

    ``out`` None keeps the rows in memory only.  ``flight_fn(spec, flight,
    timeout) -> row`` replaces :func:`fly_one` (the tests inject faults with
    it).  ``client``: fly on this ``distributed.Client`` (kept open) instead of
    a new cluster.  ``chunk``: flights per task (default :func:`chunk_size`).
    Bad input (a folder of other files, a changed spec, an unreachable
    scheduler) raises before anything is written."""
    from . import store as store_mod
    from .provenance import versions
    if not (timeout > 0 and math.isfinite(timeout)):
        raise ValueError(f"--timeout = {timeout:g} violates timeout > 0")
    t_start = time.perf_counter()
    st = None
    rows: dict[int, dict] = {}
    if out is not None:
        kind = store_mod.check_out_folder(Path(out))
        st = store_mod.ResultStore(Path(out), spec)
        if kind == "campaign":
            st.check_resume()
            rows = st.load()     # read only: nothing is written before the cluster answers
    todo = [fid for fid in spec.flight_ids() if fid not in rows]
    session = {"started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "command": command,
               "n": spec.n, "timeout_s": timeout, "versions": versions()}
    interrupted, flown, fly_s, warm, where = False, 0, 0.0, {}, "nothing to fly"
    lost: Exception | None = None
    cl = None
    if todo and client is not None:
        cl = Cluster(client, None, f"the given client of {client.scheduler.address}")
        where = cl.where
    elif todo:
        cl = connect(workers=workers, scheduler=scheduler, security=security,
                     connect_timeout=connect_timeout)
        where = cl.where
    try:
        if cl is not None:
            try:
                warm = cl.client.run(_warm_up)
            except Exception as exc:
                raise CampaignError(f"the workers cannot fly: {type(exc).__name__}: "
                                    f"{exc}") from None
            guids = _distinct([w["guid"] for w in warm.values()])
            wv = _distinct([w["versions"] for w in warm.values()])
            session.update(cluster=where, workers=len(warm), worker_versions=wv,
                           fmu_guid=guids)
            _check_builds(guids, wv, session["versions"], st)
        if st is not None:
            st.open(session)
            rows = st.rows
        if todo:
            bar = Progress(len(todo), f"campaign {spec.name}:", enabled=progress)
            t_fly = time.perf_counter()
            try:
                flown = _fly(cl.client, spec, todo, rows, st, timeout, flight_fn or fly_one,
                             bar, chunk)
            except KeyboardInterrupt:
                interrupted = True
                flown = len([f for f in todo if f in rows])
            except Exception as exc:   # the cluster went away: keep what was flown
                lost = exc if not isinstance(exc, CampaignError) else RuntimeError(str(exc))
                flown = len([f for f in todo if f in rows])
            finally:
                bar.close()
                fly_s = time.perf_counter() - t_fly
    finally:
        if cl is not None and client is None:
            cl.close()
    if st is not None:
        st.consolidate()
    all_rows = [rows[k] for k in sorted(rows)]
    result = Result(spec, all_rows, Path(out) if out is not None else None, flown,
                    time.perf_counter() - t_start, flown / fly_s if fly_s > 0 else math.nan,
                    where, interrupted, workers=warm)
    if st is not None:
        from . import campaign_report
        st.update_session(flown=flown, wall_s=time.perf_counter() - t_start,
                          flights_per_s=result.flights_per_s, interrupted=interrupted)
        result.summary = campaign_report.write(result, st, figures=report)
        result.wall_s = time.perf_counter() - t_start
        st.update_session(wall_s=result.wall_s)
    else:
        from .campaign_report import summarize
        result.summary = summarize(spec, all_rows)
    if interrupted:
        raise KeyboardInterrupt(result)
    if lost is not None:
        raise CampaignError(f"the cluster failed ({lost}); {len(all_rows)} flights are "
                            f"saved: run the same command to resume") from lost
    return result


def _check_builds(guids: list, worker_versions: list, here: dict, st) -> None:
    """Workers that fly different builds of the FMU are refused (their flights
    would not be one sample); other versions on the workers than here, or a
    folder whose earlier flights came from another build, are said on stderr."""
    if len(guids) > 1:
        raise CampaignError(f"the workers run different builds of the Quadrotor FMU "
                            f"(GUIDs {', '.join(guids)}): install one mrpquad on all of them")
    key = ("mrpquad", "git_commit")
    if any(tuple(v.get(k) for k in key) != tuple(here.get(k) for k in key)
           for v in worker_versions):
        print(f"mrpquad: warning: the workers run mrpquad "
              f"{', '.join(str(v.get('mrpquad')) + ' ' + str(v.get('git_commit')) for v in worker_versions)}"
              f", this command {here.get('mrpquad')} {here.get('git_commit')}", file=sys.stderr)
    if st is not None and st.marker.is_file():
        before = {g for x in st.read_marker().get("sessions", []) for g in x.get("fmu_guid", [])}
        if before and guids and not set(guids) <= before:
            print(f"mrpquad: warning: {st.folder} holds flights of another build of the FMU "
                  f"({', '.join(sorted(before))}; now {guids[0]}): the sample mixes them",
                  file=sys.stderr)


def _distinct(items: list) -> list:
    out = []
    for x in items:
        if x not in out:
            out.append(x)
    return out


#: steps of flight per task (about 0.2-0.5 s of work): a task of several short
#: flights spends less of its time waiting for the scheduler
STEPS_PER_TASK = 250_000
#: flights per task at most
MAX_CHUNK = 32


def chunk_size(spec: CampaignSpec, todo: int, threads: int) -> int:
    """Flights per task: :data:`STEPS_PER_TASK` steps, and at least four tasks
    per worker thread (balance at the end of a campaign)."""
    base = spec.base
    steps = ((base.duration if spec.duration is None else spec.duration)
             * (base.rate if spec.rate is None else spec.rate))
    by_work = max(1, int(STEPS_PER_TASK // max(steps, 1.0)))
    return max(1, min(MAX_CHUNK, by_work, todo // (4 * max(threads, 1))))


def _fly(client, spec, todo, rows, st, timeout, fn, bar, chunk: int | None = None) -> int:
    """Submit ``todo`` in tasks of ``chunk`` flights (default :func:`chunk_size`)
    through a window of tasks, collect rows as they come, watch for hung flights.

    A task whose worker died (twice: the scheduler retries it once) or that was
    cancelled for a hung flight is split into tasks of one flight each, so that
    the one flight that caused it is found and recorded, and the others are
    flown again.  Returns the flights recorded."""
    import collections

    from distributed import KilledWorker
    token = uuid.uuid4().hex[:8]
    nthreads = sum(client.nthreads().values()) or 1
    if chunk is None:
        chunk = chunk_size(spec, len(todo), nthreads)
    window = 2 * nthreads     # one flying and one waiting per worker thread
    grace = min(max(HANG_GRACE[0], HANG_GRACE[1] * timeout), HANG_GRACE[2])
    done_q: queue.Queue = queue.Queue()
    pending: dict[str, tuple[object, list[int]]] = {}
    tasks = collections.deque(list(todo[i:i + chunk]) for i in range(0, len(todo), chunk))
    counter = iter(range(1 << 62))
    cancelled: set[str] = set()     # the keys this loop cancelled itself
    recorded = failed = 0
    last_watch = time.monotonic()

    def record(r: dict) -> None:
        nonlocal recorded, failed
        if r["flight"] in rows:
            return
        if st is not None:
            st.add(r)
        else:
            rows[r["flight"]] = r
        recorded += 1
        failed += not r["success"]
        bar.update(recorded, failed)

    def split(fids: list[int]) -> None:
        """Fly these again, one per task, first."""
        for fid in reversed([f for f in fids if f not in rows]):
            tasks.appendleft([fid])

    def submit() -> None:
        batch = []
        while tasks and len(pending) + len(batch) < window:
            batch.append(tasks.popleft())
        if not batch:
            return
        # the spec travels with each task (1.5 kB): no data that a dying worker could lose
        keys = [f"mrpquad-flights-{token}-{next(counter)}" for _ in batch]
        futs = client.map(_task, [fn] * len(batch), [spec] * len(batch), batch,
                          [timeout] * len(batch), key=keys)
        for fut, fids in zip(futs, batch):
            pending[fut.key] = (fut, fids)
            fut.add_done_callback(done_q.put)

    try:
        submit()
        while pending or tasks:
            ready = []
            try:
                ready.append(done_q.get(timeout=0.25))
                while True:
                    ready.append(done_q.get_nowait())
            except queue.Empty:
                pass
            finished = []
            for f in {f.key: f for f in ready}.values():
                if f.key not in pending:
                    continue     # dealt with already (a hung flight's cancelled task)
                if f.status == "finished":
                    finished.append(f)
                elif f.status == "error":
                    fids = pending.pop(f.key)[1]
                    exc = f.exception()
                    if len(fids) > 1:
                        split(fids)
                    else:
                        record(_error_row(spec, fids[0], exc, KilledWorker))
                    f.release()
                elif f.status == "cancelled":
                    fids = pending.pop(f.key)[1]
                    if f.key not in cancelled:   # not by us (the cluster's doing): again
                        tasks.appendleft(fids)
                    f.release()
                else:  # finished, then its worker died with the result: flown again
                    f.add_done_callback(done_q.put)
            if finished:
                try:
                    results = client.gather(finished)
                except Exception:  # one by one, so that one lost result loses one task
                    results = []
                    for f in finished:
                        try:
                            results.append(f.result())
                        except Exception:
                            results.append(None)
                for f, res in zip(finished, results):
                    fids = pending.pop(f.key)[1]
                    if res is None:
                        split(fids) if len(fids) > 1 else record(_error_row(
                            spec, fids[0], RuntimeError("its result was lost"), KilledWorker))
                    else:
                        for r in res:
                            record(r)
                    f.release()
            if client.status in ("closing", "closed", "failed"):
                # the scheduler went away and did not come back within the client's
                # reconnect time: what was flown is saved (the caller says so)
                raise CampaignError(f"lost the scheduler (the client is {client.status})")
            if client.status != "running":   # reconnecting: wait
                continue
            submit()
            if time.monotonic() - last_watch >= WATCH_EVERY:
                last_watch = time.monotonic()
                _watch(client, spec, pending, timeout, grace, record, split, tasks.appendleft,
                       cancelled)
                submit()
    except BaseException:
        try:
            client.cancel([fut for fut, _ in pending.values()])
        except Exception:  # the cluster may be gone
            pass
        raise
    finally:
        if st is not None:
            st.flush()
    return recorded


def _error_row(spec, fid: int, exc: BaseException, killed_type) -> dict:
    """The row of a task that ended in an error (not a flight's own exception,
    which the task records itself)."""
    if isinstance(exc, killed_type):
        return failure_row(spec, fid, "killed",
                           f"the worker process died while flying it, on each of "
                           f"{exc.allowed_failures + 1} attempts (the last on "
                           f"{exc.last_worker.address})", worker=exc.last_worker.address)
    return failure_row(spec, fid, "raised", f"{type(exc).__name__}: {exc}")


def _watch(client, spec, pending: dict, timeout: float, grace: float, record, split,
           requeue, cancelled: set) -> None:
    """Record flights running past ``timeout + grace``, cancel their tasks (the
    task's other flights are flown again) and restart their workers."""
    by_fid = {fid: key for key, (_, fids) in pending.items() for fid in fids}
    try:
        seen = client.run(running, on_error="return")
    except Exception:  # a worker going away mid-call: look again next time
        return
    for addr, flights in seen.items():
        if isinstance(flights, BaseException):
            continue
        hung = [(fid, el) for fid, el in flights.items()
                if el > timeout + grace and fid in by_fid and by_fid[fid] in pending]
        if hung:
            # paused first: the scheduler sends it nothing new once the task is cancelled;
            # the tasks that wait on it go elsewhere, fresh (the restart would count
            # against them as a worker that died running them)
            try:
                client.run(_pause, workers=[addr])
                queued = client.processing(workers=[addr]).get(addr, ())
            except Exception:  # it is restarted below anyway
                queued = ()
            hung_keys = {by_fid[fid] for fid, _ in hung}
            gone = []
            for key in queued:
                if key in pending and key not in hung_keys:
                    fut, fids = pending.pop(key)
                    gone.append(fut)
                    requeue(fids)
        for fid, el in hung:
            fut, fids = pending.pop(by_fid[fid])
            gone.append(fut)
            record(failure_row(spec, fid, "hung",
                               f"still running {el:.0f} s after it started, past the time "
                               f"limit of {timeout:g} s; its worker was restarted",
                               worker=addr, wall_s=el))
            split([f for f in fids if f != fid])
        if hung:
            cancelled.update(f.key for f in gone)
            _cancel(client, gone)
            try:
                client.restart_workers([addr], raise_for_error=True)
            except Exception as exc:
                print(f"mrpquad: could not restart worker {addr} ({type(exc).__name__}: "
                      f"{exc}); it stays busy with flight {hung[0][0]}", file=sys.stderr)
