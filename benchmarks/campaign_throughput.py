"""Throughput of the campaign engine: flights per second, whole-command wall time.

Not a test (no figure here can fail): it prints what this machine does.  Each
mode runs the real command, ``python -m mrpquad.sim.cli campaign so3 ...``, as
a subprocess into a fresh temporary folder and times it from start to exit:

* ``serial``: the flights one after another in this process (``fly_one``, no
  Dask): the cost of a flight alone;
* ``local1``, ``local2``: ``--workers 1`` / ``2`` (a LocalCluster);
* ``external2``: a ``dask scheduler`` and two ``dask worker`` processes started
  here on 127.0.0.1 (their start-up not counted), then ``--scheduler``.

``flights/s`` is the command's own figure (flights over the time spent flying
them); ``wall`` is the whole command (cluster start, flights, report and
figures).  The load average of the machine is printed with each line: other
work on the machine slows everything down.

    python benchmarks/campaign_throughput.py --n 1000
    python benchmarks/campaign_throughput.py --n 1000 --estimator --modes local2
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MODES = ("serial", "local1", "local2", "external2")


def _cli(args: list[str]) -> tuple[float, str]:
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "mrpquad.sim.cli", *args], capture_output=True,
                       text=True)
    wall = time.perf_counter() - t0
    if r.returncode not in (0, 1):
        raise SystemExit(f"campaign failed ({r.returncode}): {r.stderr.strip()}")
    return wall, r.stdout


def _rate(stdout: str) -> float:
    m = re.search(r"flown now, ([0-9.]+) flights/s", stdout)
    return float(m.group(1)) if m else float("nan")


def _serial(n: int, duration: float, estimator: bool) -> tuple[float, float]:
    from mrpquad.sim import campaign, spec
    s = spec.with_overrides(spec.load("so3"), n=n, duration=duration, estimator=estimator,
                            sets={"controller_variant": [1.0]})
    campaign.fly_one(s, 0, 600.0)    # warm-up: build check, FMU load
    t0 = time.perf_counter()
    for fid in range(n):
        campaign.fly_one(s, fid, 600.0)
    wall = time.perf_counter() - t0
    return wall, n / wall


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _External:
    """A dask scheduler and two workers on 127.0.0.1, for the ``external2`` mode."""

    def __init__(self, folder: Path, workers: int = 2) -> None:
        dask = str(Path(sys.executable).with_name("dask"))
        if not Path(dask).exists():
            dask = shutil.which("dask")
        env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION": "1.0",
               "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "1"}
        port = _free_port()
        self.address = f"tcp://127.0.0.1:{port}"
        sf = folder / "scheduler.json"
        self.procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port",
                                        str(port), "--no-dashboard", "--scheduler-file",
                                        str(sf)], env=env, stdout=subprocess.DEVNULL,
                                       stderr=subprocess.DEVNULL, start_new_session=True)]
        while not sf.exists():
            time.sleep(0.1)
        for i in range(workers):
            self.procs.append(subprocess.Popen(
                [dask, "worker", self.address, "--nthreads", "1", "--host", "127.0.0.1",
                 "--no-dashboard", "--name", f"w{i}"], env=env, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, start_new_session=True))
        from distributed import Client
        with Client(self.address, timeout=30) as c:
            c.wait_for_workers(workers, timeout=120)

    def close(self) -> None:
        for p in self.procs:
            os.killpg(p.pid, signal.SIGTERM)
        for p in self.procs:
            p.wait(timeout=30)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=1000, help="flights per mode (default 1000)")
    ap.add_argument("--duration", type=float, default=15.0, help="flight time, s (15)")
    ap.add_argument("--estimator", action="store_true", help="sensors and EKF in the loop")
    ap.add_argument("--modes", default=",".join(MODES),
                    help=f"comma-separated, of {', '.join(MODES)}")
    args = ap.parse_args()
    common = ["campaign", "so3", "--n", str(args.n), "--duration", str(args.duration),
              "--set", "controller_variant=1"] + (["--estimator"] if args.estimator else [])
    what = "sensors + MRP-EKF" if args.estimator else "true attitude"
    print(f"so3, controller_variant 1, {args.n} flights of {args.duration:g} s at 1 kHz, "
          f"{what}, {os.cpu_count()} cores")
    print(f"{'mode':<10} {'flights/s':>10} {'wall [s]':>9}  load average (1, 5 min) before")
    rows = {}
    for mode in args.modes.split(","):
        load = os.getloadavg()[:2]
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "run"
            if mode == "serial":
                wall, rate = _serial(args.n, args.duration, args.estimator)
            elif mode in ("local1", "local2"):
                wall, stdout = _cli(common + ["--workers", mode[-1], "--out", str(out)])
                rate = _rate(stdout)
            elif mode == "external2":
                ext = _External(Path(tmp))
                try:
                    wall, stdout = _cli(common + ["--scheduler", ext.address, "--out",
                                                  str(out)])
                finally:
                    ext.close()
                rate = _rate(stdout)
            else:
                raise SystemExit(f"unknown mode {mode!r}; known: {', '.join(MODES)}")
        rows[mode] = {"flights_per_s": rate, "wall_s": wall, "load": load}
        print(f"{mode:<10} {rate:>10.1f} {wall:>9.1f}  {load[0]:.2f}, {load[1]:.2f}",
              flush=True)
    print(json.dumps(rows))


if __name__ == "__main__":
    main()
