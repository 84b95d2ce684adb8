"""``mrpquad``: the project's command line.

Exit codes (the README's table):

* 0: success (``fly``: the flight met its scenario's goal);
* 1: a build failed, or a flight stopped early (diverged, not finite); what it
  had is still written;
* 2: bad usage or bad input, with one line on stderr naming the input and the
  bound it broke; nothing is written;
* 3: ``fly`` only: the flight ran to its end but missed its scenario's goal
  (``mrpquad scenarios`` says which scenarios are expected to).

Every number an option takes is a :class:`Num`: its bound is declared with the
option (and shown in ``--help``), checked when the command line is parsed, and
walked by the tests, which generate a value outside every bound.
"""
from __future__ import annotations

import argparse
import math
import re
import sys
import time
from pathlib import Path

#: exit code of a flight that ran to its end but missed its scenario's goal
EXIT_GOAL_MISSED = 3


class UsageError(Exception):
    """Bad usage or bad input: exit 2 with this one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one readable line, exit 2
        raise UsageError(f"{self.prog}: {message}")


# ----------------------------------------------------------------- options
class Num:
    """An argparse ``type=`` for a number with a bound: parses, checks, and
    raises :class:`UsageError` naming the option and the bound it breaks.

    ``kind`` is ``int`` or ``float``; ``lower``/``upper`` the admissible range,
    ``lower_open``/``upper_open`` exclusive ends.  A float must be finite.
    """

    def __init__(self, option: str, kind=float, *, lower: float | None = None,
                 upper: float | None = None, lower_open: bool = False,
                 upper_open: bool = False) -> None:
        self.option, self.kind = option, kind
        self.lower, self.upper = lower, upper
        self.lower_open, self.upper_open = lower_open, upper_open
        self.__name__ = kind.__name__  # argparse names the type in its messages

    @property
    def name(self) -> str:
        return self.option.lstrip("-").replace("-", "_")

    @property
    def bounds_text(self) -> str:
        """The admissible range, e.g. ``0 < duration < inf``."""
        lo = "" if self.lower is None else f"{self.lower:g} {'<' if self.lower_open else '<='} "
        if self.upper is not None:
            hi = f" {'<' if self.upper_open else '<='} {self.upper:g}"
        else:
            hi = " < inf" if self.kind is float else ""
        return ("an integer, " if self.kind is int else "") + f"{lo}{self.name}{hi}"

    def __call__(self, text: str):
        s = text.strip()
        try:
            value = self.kind(s)
        except ValueError:
            what = "an integer" if self.kind is int else "a number"
            raise UsageError(f"{self.option} = {text!r} is not {what} "
                             f"({self.bounds_text})") from None
        if self.kind is float and not math.isfinite(value):
            raise UsageError(f"{self.option} = {text} is not finite ({self.bounds_text})")
        n = self.name
        if self.lower is not None:
            ok = value > self.lower if self.lower_open else value >= self.lower
            if not ok:
                raise UsageError(f"{self.option} = {value:g} violates {n} "
                                 f"{'>' if self.lower_open else '>='} {self.lower:g}")
        if self.upper is not None:
            ok = value < self.upper if self.upper_open else value <= self.upper
            if not ok:
                raise UsageError(f"{self.option} = {value:g} violates {n} "
                                 f"{'<' if self.upper_open else '<='} {self.upper:g}")
        return value

    def bad_values(self) -> list[str]:
        """Command-line values outside the bound (and not numbers at all)."""
        out = ["abc", ""]
        if self.kind is int:
            out.append("1.5")
        else:
            out += ["nan", "inf", "-inf"]
        if self.lower is not None:
            out.append(f"{self.lower - 1:g}")
            if self.lower_open:
                out.append(f"{self.lower:g}")
        if self.upper is not None:
            out.append(f"{self.upper + 1:g}" if self.kind is float else f"{int(self.upper) + 1}")
            if self.upper_open:
                out.append(f"{self.upper:g}")
        return out


def _num(parser, option: str, kind=float, *, help: str, default=None, metavar=None,
         **bounds) -> None:
    """Add a numeric option whose help ends with its bound."""
    t = Num(option, kind, **bounds)
    parser.add_argument(option, type=t, metavar=metavar, default=default,
                        help=f"{help} [{t.bounds_text}]")


def _parse_sets(items: list[str] | None) -> dict[str, float]:
    out: dict[str, float] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise UsageError(f"--set takes NAME=VALUE, got {item!r}")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise UsageError(f"--set {name}: {value!r} is not a number") from None
    return out


def _check_sets(resolve, *args):
    """``resolve(*args)``, with an unknown or out-of-bound parameter as a usage error."""
    from mrpquad.model.params import UnknownParameter
    try:
        return resolve(*args)
    except UnknownParameter as exc:
        raise UsageError(str(exc)) from None
    except ValueError as exc:
        raise UsageError(f"--set: {exc}") from None


def _stderr(line: str) -> None:
    sys.stderr.write(line + "\n")
    sys.stderr.flush()


def _check_flight(args, values: dict, duration: float, rate: float) -> int:
    """Steps of the flight; a duration/rate outside its bounds or a rate the
    sampled controller cannot take (unless ``--allow-unstable-rate``: then one
    warning line) is a usage error."""
    from mrpquad.sim import flight
    try:
        n = flight.flight_steps(duration, rate)
    except ValueError as exc:
        raise UsageError(f"--duration/--rate: {exc}") from None
    broken = flight.check_rate(values, rate)
    if broken is not None:
        msg = flight.unstable_rate_message(broken, rate)
        if not args.allow_unstable_rate:
            raise UsageError(f"{msg} (choose --rate or the gains, or --allow-unstable-rate to "
                             "fly it anyway)")
        _stderr(f"mrpquad {args.command}: warning: {msg}; flying it because of "
                "--allow-unstable-rate")
        args.rate_said = True
    return n


def _check_out(out, option: str = "--out") -> Path:
    from mrpquad.sim import runfolder
    try:
        return runfolder.check(out, option)
    except runfolder.OutFolderError as exc:
        raise UsageError(str(exc)) from None


def _ensure_built() -> None:
    """Build the FMUs on first use, saying so once on stderr."""
    from mrpquad import codegen
    if codegen.is_built():
        return
    t0 = time.perf_counter()
    _stderr(f"mrpquad: first use: building the FMUs and libmrpquad from the shipped C into "
            f"{codegen.build_dir()} (10-30 s, once) ...")
    codegen.ensure_built(announce=False)
    _stderr(f"mrpquad: built in {time.perf_counter() - t0:.1f} s")


class _Warnings:
    """The FMUs' warning messages, each reported once as one line.  With
    ``rate_said`` (the command has already warned that the rate breaks a
    stability bound) an FMU's own warning about its step is not said again; it
    is still recorded."""

    #: an FMU warning about its communication step (the FMU's check of the same bound)
    STEP = re.compile(r"(?i)\b(step|sampl)")

    def __init__(self, command: str, rate_said: bool = False) -> None:
        self.command, self.seen, self.rate_said = command, set(), rate_said

    def report(self, messages) -> None:
        for m in messages:
            if m not in self.seen:
                self.seen.add(m)
                if self.rate_said and self.STEP.search(m):
                    continue
                _stderr(f"mrpquad {self.command}: FMU warning: {' '.join(m.split())}")


def _fmt(value, unit: str, digits: int = 3) -> str:
    if unit == "m" and abs(value) < 0.1:
        return f"{1e3 * value:.1f} mm"
    return f"{value:.{digits}g} {unit}"


def _metric(m: dict, na: dict, key: str, unit: str, digits: int = 3) -> str:
    """A metric as text, or ``n/a (why)``."""
    if key in na:
        return f"n/a ({na[key]})"
    return _fmt(m[key], unit, digits)


def _metrics_line(sc, m: dict, na: dict) -> str:
    if "tracking_rms" in na:
        track = f"tracking n/a ({na['tracking_rms']})"
    else:
        track = (f"tracking RMS {_fmt(m['tracking_rms'], 'm')} (max "
                 f"{_fmt(m['tracking_max'], 'm')}) after {sc.transient:g} s")
    if "ekf_attitude_rms_deg" in na:
        ekf = f"EKF n/a ({na['ekf_attitude_rms_deg']})"
    else:
        ekf = (f"EKF attitude RMS {_metric(m, na, 'ekf_attitude_rms_deg', 'deg')} "
               f"(measurement {_metric(m, na, 'measurement_attitude_rms_deg', 'deg', 3)})")
    upright = (f"upright at {_fmt(m['time_upright'], 's', 4)}" if "time_upright" not in na
               else na["time_upright"])
    return f"  height lost {_metric(m, na, 'height_lost', 'm')}, {upright}, {track}, {ekf}"


# ----------------------------------------------------------------- commands
def _cmd_build(args: argparse.Namespace) -> int:
    from mrpquad.codegen import cli as codegen_cli
    for option, folder in (("--out", args.out), ("--generated", args.generated)):
        if folder is not None:
            _check_writable_folder(option, Path(folder))
    return codegen_cli.run(args)


class _FolderArg:
    """argparse ``type=`` of a folder option: a Path, but never from ``""``."""

    def __init__(self, option: str) -> None:
        self.option = option

    def __call__(self, text: str) -> Path:
        if text.strip() == "":
            raise UsageError(f"{self.option} is empty; give a folder name")
        return Path(text)


def _check_writable_folder(option: str, folder: Path) -> None:
    """A folder a build may create or write into (its files have fixed names)."""
    import os
    if str(folder).strip() == "":
        raise UsageError(f"{option} is empty; give a folder name")
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"{option} {folder} exists and is not a folder")
    parent = folder
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(f"cannot write to {option} {folder}: {parent} is not a writable "
                         "folder")
    import tempfile
    try:
        tempfile.NamedTemporaryFile(dir=parent, prefix=".mrpquad-probe-").close()
    except OSError as exc:
        raise UsageError(f"cannot write to {option} {folder}: "
                         f"{exc.strerror or exc}") from None


def _cmd_params(args: argparse.Namespace) -> int:
    from mrpquad.model import params
    rows = [p for p in params.PARAMS if args.fmu is None or args.fmu in p.fmus]
    w = max(len(p.name) for p in rows)
    for p in rows:
        default = f"{p.default:g}"
        print(f"{p.name:<{w}}  {default:>10} {p.unit:<6} {p.bounds_text:<28} {p.description}")
    return 0


def _cmd_scenarios(args: argparse.Namespace) -> int:
    from mrpquad.sim import scenarios
    for s in scenarios.SCENARIOS.values():
        print(f"{s.name:<20} {s.description}")
        changes = ", ".join(f"{k}={v:g}" for k, v in s.params.items())
        print(f"{'':<20} {s.duration:g} s, {s.reference} reference, {s.disturbance} "
              f"disturbance; {changes}")
        goal = (f"goal: at the end within {s.goal_tolerance:g} m of the reference, upright "
                f"and steady; ")
        print(f"{'':<20} {goal}" + ("expected to meet it" if s.expect_goal else
                                    f"expected to miss it: {s.why_not}"))
    return 0


def _cmd_fly(args: argparse.Namespace) -> int:
    from mrpquad.sim import flight, metrics, output, runfolder, scenarios
    try:
        sc = scenarios.get(args.scenario)
    except KeyError as exc:
        raise UsageError(str(exc.args[0])) from None
    sets = _parse_sets(args.set)
    values = _check_sets(flight.resolve_values, sc, sets)
    duration = sc.duration if args.duration is None else args.duration
    rate = sc.rate if args.rate is None else args.rate
    n = _check_flight(args, values, duration, rate)
    out = _check_out(Path("runs") / sc.name if args.out is None else args.out)
    log_every = args.log_every
    if log_every is None:
        log_every = flight.default_log_every(n)
        if log_every > 1:
            _stderr(f"mrpquad fly: logging one step in {log_every} (--log-every "
                    f"{log_every}) to keep the log within {flight.MAX_ROWS:,} rows; "
                    "--log-every 1 keeps every step")
    _ensure_built()
    warn = _Warnings("fly", getattr(args, "rate_said", False))
    kw = dict(duration=duration, rate=rate, seed=args.seed, log_every=log_every,
              allow_unstable_rate=args.allow_unstable_rate)
    log = flight.fly(sc, overrides=sets, progress=f"flying {sc.name}", **kw)
    warn.report(log.fmu_warnings)
    if log.stopped:
        _stderr(f"mrpquad fly: the flight stopped early: {log.stopped}")
    m = metrics.compute(log)
    na = metrics.unavailable(log, m)
    goal = metrics.goal(log, sc.goal_tolerance)
    companion = None
    # the twin without recovery: only the paper's law and the variant have a recovery law
    # (the baselines, controller_variant 2 and 3, fly every start with their own law)
    if args.compare and values["use_recovery"] == 1 and values["controller_variant"] < 2:
        other = flight.fly(sc, overrides={**sets, "use_recovery": 0},
                           progress=f"flying {sc.name} without recovery", **kw)
        warn.report(other.fmu_warnings)
        companion = (other, metrics.compute(other))
    try:
        output.write_run(out, log, m, args.seed, rate, plots=not args.plots_off,
                         companion=companion, goal=goal, unavailable=na,
                         extra={"command": "fly", "argv": args.argv})
    except runfolder.OutFolderError as exc:
        raise UsageError(str(exc)) from None
    if goal.met:
        head = f"{sc.name}: goal met {goal.describe()}"
    else:
        head = f"{sc.name}: goal missed: {goal.reason}; {goal.describe()}"
        if not sc.expect_goal:
            head += " (this scenario is expected to miss it: `mrpquad scenarios`)"
    print(head)
    print(_metrics_line(sc, m, na))
    if companion:
        c = companion[1]
        cna = metrics.unavailable(companion[0], c)
        track = ("tracking n/a" if "tracking_rms" in cna
                 else f"tracking RMS {_fmt(c['tracking_rms'], 'm')} after {sc.transient:g} s")
        print(f"  without recovery: height lost {_metric(c, cna, 'height_lost', 'm')}, {track}")
    print(f"wrote {out}/ (trajectory.csv, summary.json, report.md"
          f"{', figures/' if not args.plots_off else ''}) in "
          f"{time.perf_counter() - args.t_start:.1f} s")
    if log.stopped:
        return 1
    return 0 if goal.met else EXIT_GOAL_MISSED


def _format_values(values: dict, marked: set) -> list[str]:
    """Every parameter as ``name=value`` (``*`` where not the table's default),
    wrapped into lines."""
    items = [f"{k}={v:g}" + ("*" if k in marked else "") for k, v in values.items()]
    lines, line = [], "  "
    for it in items:
        if len(line) + len(it) > 92:
            lines.append(line.rstrip())
            line = "  "
        line += it + " "
    return lines + [line.rstrip()]


def _worst_height(worst, diverged: str) -> str:
    """The worst height lost as printed: a flight stopped at the divergence distance
    is said so (``diverged`` names it) rather than given as a height."""
    from .stops import DIVERGENCE_DISTANCE
    if worst is not None and worst >= DIVERGENCE_DISTANCE:
        return f"over {DIVERGENCE_DISTANCE:g} m ({diverged})"
    return f"{_g(worst)} m"


def _engine_options(args, security) -> dict:
    """The options a campaign and a suite take alike from the command line."""
    return {"workers": args.workers, "scheduler": args.scheduler, "security": security,
            "timeout": args.timeout, "report": not args.plots_off,
            "connect_timeout": args.connect_timeout,
            "command": " ".join(["mrpquad"] + args.argv)}


def _security(args: argparse.Namespace):
    """``distributed`` security from the TLS options (None: dask's own config)."""
    files = {"tls_ca_file": args.tls_ca_file, "tls_client_cert": args.tls_cert,
             "tls_client_key": args.tls_key}
    if not any(files.values()):
        return None
    for opt, path in zip(("--tls-ca-file", "--tls-cert", "--tls-key"), files.values()):
        if path is not None and not Path(path).is_file():
            raise UsageError(f"{opt} {path}: no such file")
    if not (args.scheduler or "").startswith("tls://"):
        raise UsageError("the --tls-* options need --scheduler tls://HOST:PORT")
    from distributed.security import Security
    return Security(**{k: v for k, v in files.items() if v}, require_encryption=True)


def _cmd_campaign(args: argparse.Namespace) -> int:
    """``mrpquad campaign`` (and ``mrpquad robustness``, its short name for so3)."""
    from mrpquad.model import params as ptable
    from mrpquad.sim import campaign, runfolder, spec as specmod, store
    from mrpquad.sim import suite as suitemod
    if args.list:
        for name, path in specmod.campaigns().items():
            s = specmod.load(name)
            print(f"{name:<16} {s.description} ({s.n} draws x {len(s.variants)} variants; "
                  f"{path})")
        for name, path in suitemod.suites().items():
            s = suitemod.load(name)
            print(f"{name:<16} {s.description} (a suite: {len(s.parts)} parts "
                  f"({', '.join(p.name for p in s.parts)}) x {s.n} draws x "
                  f"{len(s.variants)} variants; {path})")
        return 0
    if not args.campaign:
        raise UsageError("campaign: give NAME or SPEC.toml (see `mrpquad campaign --list`)")
    if suitemod.find(args.campaign) is not None:
        return _cmd_suite(args)
    try:
        spec = specmod.load(args.campaign)
        spec = specmod.with_overrides(spec, n=args.n, seed=args.seed, duration=args.duration,
                                      rate=args.rate, tolerance=args.tolerance,
                                      transient=args.transient,
                                      estimator=True if args.estimator else None,
                                      allow_unstable_rate=(True if args.allow_unstable_rate
                                                           else None),
                                      sets=specmod.parse_set(args.set))
    except specmod.SpecError as exc:
        raise UsageError(str(exc)) from None
    if args.workers is not None and args.scheduler:
        raise UsageError("--workers starts a LocalCluster; with --scheduler the cluster's "
                         "workers fly")
    # every variant's values (its first draw) against the flight's bounds and the
    # sampled controller's rate bound, as `mrpquad fly` checks them
    used = {}
    for i, v in enumerate(spec.variants):
        sc = spec.flight(i).scenario
        values = _check_sets(ptable.resolved, sc.params)
        _check_flight(args, values, sc.duration, sc.rate)
        used[v.label or "all flights"] = values
    out = _check_out(Path("runs") / spec.name if args.out is None else args.out)
    try:
        kind = store.check_out_folder(out)
        if kind == "campaign":
            store.ResultStore(out, spec).check_resume()
    except (store.FolderError, runfolder.OutFolderError) as exc:
        raise UsageError(str(exc)) from None
    security = _security(args)
    if args.scheduler is None:
        _ensure_built()   # once, here; the workers of a LocalCluster find it built
    defaults = ptable.defaults()
    d = spec.as_dict()
    print(f"campaign {spec.name}: {spec.n} draws x {len(spec.variants)} variants of "
          f"{d['duration']:g} s at {d['rate']:g} Hz from {spec.scenario}, "
          f"{'sensors and EKF in the loop' if spec.estimator else 'true attitude'}; "
          f"drawn: {', '.join(x.target.key for x in spec.draws) or 'nothing'}; "
          f"parameters (* not the table's default):")
    for label, values in used.items():
        if len(used) > 1:
            print(f" {label}:")
        changed = {k for k, v in values.items() if v != defaults[k]}
        print("\n".join(_format_values(values, changed)))
    sys.stdout.flush()
    try:
        r = campaign.run(spec, out, **_engine_options(args, security))
    except (campaign.SchedulerError, store.FolderError, runfolder.OutFolderError) as exc:
        raise UsageError(str(exc)) from None
    except campaign.CampaignError as exc:
        _stderr(f"mrpquad {args.command}: {exc}")
        return 1
    except KeyboardInterrupt as exc:
        r = exc.args[0] if exc.args and isinstance(exc.args[0], campaign.Result) else None
        done = f"{len(r.rows)} flights are in {out}/; " if r is not None else ""
        _stderr(f"mrpquad: interrupted; {done}run the same command to resume")
        return 130
    _Warnings(args.command, getattr(args, "rate_said", False)).report(
        w for row in r.rows for w in (row.get("fmu_warnings") or "").split("\n") if w)
    s = r.summary
    rate = f", {r.flights_per_s:.1f} flights/s" if r.flown else ""
    print(f"campaign {spec.name}: {s['flights']} flights ({r.flown} flown now{rate}, "
          f"{r.wall_s:.1f} s in all, {r.where})")
    for label, v in s["variants"].items():
        h = v["height_lost"]
        lo, hi = v["wilson95"]
        worst = _worst_height(h["max"], "a flight diverged")
        print(f"  {label}: success {100 * v['success_rate']:.2f} % [{100 * lo:.2f}, "
              f"{100 * hi:.2f}] ({v['successes']}/{v['flights']}), height lost median "
              f"{_g(h['median'])} m, p99 {_g(h['p99'])} m, max {worst} "
              f"({_g(h['max_among_successes'])} m among successes), NaN: "
              f"{'yes' if v['any_nan'] else 'no'}")
    for cat, c in s["failures_by_category"].items():
        print(f"  failed, {cat}: {c['count']} (e.g. flight {c['example_flight']}: "
              f"{c['example']})")
    print(f"wrote {out}/ (results.parquet, summary.json, report.md"
          f"{', figures/' if not args.plots_off else ''}) in "
          f"{time.perf_counter() - args.t_start:.1f} s")
    errors = sum(c["count"] for k, c in s["failures_by_category"].items()
                 if k in ("raised", "timeout", "hung", "killed"))
    if errors:
        _stderr(f"mrpquad {args.command}: {errors} flights could not be flown to their end "
                f"(raised, timed out, hung or killed their worker): see report.md")
        return 1
    return 0


def _g(x) -> str:
    return "-" if x is None else f"{x:.3g}"


def _cmd_bench(args: argparse.Namespace) -> int:
    from mrpquad.sim import flight, scenarios
    sc = scenarios.get(args.scenario)
    sets = _parse_sets(args.set)
    values = _check_sets(flight.resolve_values, sc, sets)
    n = _check_flight(args, values, args.duration, args.rate)
    t0 = time.perf_counter()
    _ensure_built()
    kw = dict(overrides=sets, allow_unstable_rate=args.allow_unstable_rate)
    flight.fly(sc, duration=min(0.01, args.duration), rate=args.rate, **kw)  # warm-up
    startup = time.perf_counter() - t0
    rows = []
    for _ in range(args.repeat):
        log = flight.fly(sc, duration=args.duration, rate=args.rate, **kw)
        rows.append(log.wall)
    best = min(rows, key=lambda w: w["total"])
    print(f"mrpquad bench: scenario {sc.name}, {args.duration:g} s at {args.rate:g} Hz "
          f"({n} steps) with the MRP-EKF in the loop, best of {args.repeat}")
    print(f"  start-up (build check, FMU load, warm-up): {startup:.2f} s (excluded)")
    print(f"  wall time {best['total']:.3f} s, real-time factor "
          f"{args.duration / best['total']:.0f}x, {1e6 * best['total'] / n:.2f} us/step")
    _breakdown(best, n)
    # the same flight with the loop in Python (the reference), timed by part
    ref = min((flight.fly(sc, duration=args.duration, rate=args.rate, fast=False, **kw).wall
               for _ in range(args.repeat)), key=lambda w: w["total"])
    print(f"  with the loop in Python (the reference; the same numbers bit for bit): "
          f"{ref['total']:.3f} s, {args.duration / ref['total']:.0f}x")
    _breakdown(ref, n)
    # the same flight with sensors and EKF as separate calls, to time them apart
    sep = min((flight.fly(sc, duration=args.duration, rate=args.rate, estimator="separate",
                          **kw).wall for _ in range(args.repeat)),
              key=lambda w: w["total"])
    print(f"  with sensors and EKF as separate calls (sim.sensors + sim.ekf.MrpEkf): "
          f"{sep['total']:.3f} s, {args.duration / sep['total']:.0f}x")
    _breakdown(sep, n)
    return 0


def _breakdown(wall: dict, n: int) -> None:
    what = {"fast_loop": "steps 1..n: the master loop in C (sim/fastloop.py), one "
                         "Python/C crossing per 1024 steps",
            "fmu": "fmi2SetReal, fmi2GetReal, fmi2DoStep, fmi2GetReal (state)",
            "estimator": "sensors + MRP-EKF, one call of generated C",
            "sensors": "sensor model", "ekf": "MRP-EKF step",
            "logging": "inputs, log rows, checks, the Python loop",
            "setup": "FMU instance, initialisation, estimator (once)"}
    # a part below 0.5 % of the flight is not shown (the C loop leaves step 0's parts)
    parts = [p for p in what if p in wall and wall[p] >= 0.005 * wall["total"]]
    for part in parts:
        print(f"    {part:<9} {wall[part]:7.3f} s  {1e6 * wall[part] / n:6.2f} us/step  "
              f"{100 * wall[part] / wall['total']:5.1f} %  {what[part]}")
    other = wall["total"] - sum(wall[p] for p in parts)
    if other > 1e-3 * wall["total"]:
        print(f"    {'other':<9} {other:7.3f} s  {100 * other / wall['total']:5.1f} %")


# ----------------------------------------------------------------- the parser
def _parents(scenario_names):
    """Option groups shared by several commands (argparse ``parents=``); a fresh
    set per command, since ``parents=`` shares the option objects and a
    command's own defaults (``set_defaults``) would otherwise leak into another's."""
    def parent():
        return argparse.ArgumentParser(add_help=False)

    scenario = parent()
    scenario.add_argument("--scenario", default="paper", choices=list(scenario_names),
                          metavar="NAME",
                          help="scenario name (default: paper; see `mrpquad scenarios`)")
    flight = parent()
    _num(flight, "--duration", help="flight time, s (default: the scenario's)",
         lower=0.0, lower_open=True, metavar="S")
    _num(flight, "--rate", help="communication and control rate, Hz (default: the "
                                "scenario's, 1000)", lower=0.0, lower_open=True, metavar="HZ")
    flight.add_argument("--set", action="append", metavar="NAME=VALUE",
                        help="override a parameter (repeatable; see `mrpquad params`)")
    flight.add_argument("--allow-unstable-rate", action="store_true",
                        help="fly even when 1/rate breaks a stability bound of the sampled "
                             "controller (one warning line instead of exit 2)")
    seed = parent()
    _num(seed, "--seed", int, help="seed of the random numbers (default: 0)", lower=0,
         metavar="N", default=0)
    return scenario, flight, seed


def _cmd_suite(args: argparse.Namespace) -> int:
    """``mrpquad campaign SUITE``: a campaign of several parts (sim/suite.py), e.g. compare."""
    from mrpquad.model import params as ptable
    from mrpquad.sim import campaign, runfolder, spec as specmod, store
    from mrpquad.sim import suite as suitemod
    try:
        su = suitemod.with_overrides(
            suitemod.load(args.campaign), n=args.n, seed=args.seed, duration=args.duration,
            rate=args.rate, tolerance=args.tolerance, transient=args.transient,
            estimator=True if args.estimator else None,
            allow_unstable_rate=True if args.allow_unstable_rate else None,
            sets=specmod.parse_set(args.set))
    except specmod.SpecError as exc:
        raise UsageError(str(exc)) from None
    if args.workers is not None and args.scheduler:
        raise UsageError("--workers starts a LocalCluster; with --scheduler the cluster's "
                         "workers fly")
    for p in su.parts:   # every part's variants against the bounds, as a campaign's
        for i in range(len(p.spec.variants)):
            sc = p.spec.flight(i).scenario
            _check_flight(args, _check_sets(ptable.resolved, sc.params), sc.duration, sc.rate)
    out = _check_out(Path("runs") / su.name if args.out is None else args.out)
    try:
        suitemod.check_out(out, su)
    except (store.FolderError, runfolder.OutFolderError) as exc:
        raise UsageError(str(exc)) from None
    security = _security(args)
    if args.scheduler is None:
        _ensure_built()
    print(f"campaign {su.name}: a suite of {len(su.parts)} parts x {su.n} draws x "
          f"{len(su.variants)} variants ({su.flights} flights): "
          + ", ".join(f"{p.name} ({p.spec.scenario}, {p.spec.as_dict()['duration']:g} s)"
                      for p in su.parts))
    sys.stdout.flush()
    try:
        r = suitemod.run(su, out, **_engine_options(args, security))
    except (campaign.SchedulerError, store.FolderError, runfolder.OutFolderError) as exc:
        raise UsageError(str(exc)) from None
    except campaign.CampaignError as exc:
        _stderr(f"mrpquad {args.command}: {exc}")
        return 1
    except KeyboardInterrupt:
        _stderr(f"mrpquad: interrupted; the parts flown so far are in {out}/; run the same "
                f"command to resume")
        return 130
    _Warnings(args.command, getattr(args, "rate_said", False)).report(
        w for row in r.rows for w in (row.get("fmu_warnings") or "").split("\n") if w)
    print(f"campaign {su.name}: {len(r.rows)} flights ({r.flown} flown now) in "
          f"{time.perf_counter() - args.t_start:.1f} s")
    for part, by_variant in r.summary["parts"].items():
        print(f" {part}:")
        for label, v in by_variant.items():
            lo, hi = v["wilson95"]
            worst = _worst_height(v["height_lost_max"], "diverged")
            print(f"  {label}: success {100 * v['success_rate']:.1f} % [{100 * lo:.1f}, "
                  f"{100 * hi:.1f}] ({v['successes']}/{v['flights']}), height lost median "
                  f"{_g(v['height_lost_median'])} m, worst {worst}, tracking RMS median "
                  f"{_g(v['tracking_rms_median'])} m")
    print(f"wrote {out}/ (results.parquet, summary.json, report.md"
          f"{', figures/' if not args.plots_off else ''}, one folder per part)")
    errors = sum(c for v in r.summary["parts"]["all parts"].values()
                 for k, c in v["failures"].items() if k in ("raised", "timeout", "hung", "killed"))
    if errors:
        _stderr(f"mrpquad {args.command}: {errors} flights could not be flown to their end "
                f"(raised, timed out, hung or killed their worker): see report.md")
        return 1
    return 0


def _campaign_options(p: argparse.ArgumentParser, out_default: str) -> None:
    """The options of ``campaign`` and ``robustness`` (the spec's value where not given)."""
    _num(p, "--n", int, help="draws (flights: N times the variants; default: the spec's)",
         lower=1, upper=10 ** 7, metavar="N")
    _num(p, "--seed", int, help="seed of the draws (default: the spec's)", lower=0,
         metavar="N")
    _num(p, "--duration", help="flight time, s (default: the spec's)", lower=0.0,
         lower_open=True, metavar="S")
    _num(p, "--rate", help="communication and control rate, Hz (default: the spec's, 1000)",
         lower=0.0, lower_open=True, metavar="HZ")
    _num(p, "--tolerance", help="distance from the reference at the end that counts as "
                                "success, m (default: the spec's, 0.05)", lower=0.0,
         lower_open=True, metavar="M")
    _num(p, "--transient", help="the tracking RMS is measured after this, s (default: the "
                                "spec's, else the scenario's)", lower=0.0, lower_open=True,
         metavar="S")
    p.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="fix a value for every flight: a parameter (`mrpquad params`), a start "
                        "value or reference./disturbance.ARG; a vector as a,b,c (repeatable)")
    p.add_argument("--estimator", action="store_true",
                   help="fly with the sensors and the MRP-EKF in the loop (attitude_source=1)")
    p.add_argument("--allow-unstable-rate", action="store_true",
                   help="fly even when 1/rate breaks a stability bound of the sampled "
                        "controller (one warning line instead of exit 2)")
    _num(p, "--workers", int, help="processes of the LocalCluster (default: the cores)",
         lower=1, upper=1024, metavar="N")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="an existing Dask scheduler, tcp://HOST:PORT or tls://HOST:PORT "
                        "(see the README's warning)")
    p.add_argument("--tls-ca-file", metavar="FILE", help="CA certificate for tls://")
    p.add_argument("--tls-cert", metavar="FILE", help="client certificate for tls://")
    p.add_argument("--tls-key", metavar="FILE", help="client private key for tls://")
    _num(p, "--connect-timeout", help="give up reaching --scheduler after this, s "
                                      "(default: 5)", lower=0.0, lower_open=True, default=5.0,
         metavar="S")
    _num(p, "--timeout", help="time limit of one flight, s (default: 60)", lower=0.0,
         lower_open=True, default=60.0, metavar="S")
    p.add_argument("--out", metavar="DIR", help=f"output folder (default: {out_default})")
    p.add_argument("--no-plots", dest="plots_off", action="store_true",
                   help="do not draw figures")


def parser() -> argparse.ArgumentParser:
    from mrpquad._version import __version__
    from mrpquad.codegen import cli as codegen_cli
    from mrpquad.sim import scenarios
    ap = _Parser(
        prog="mrpquad",
        description="MRP-based quadrotor control: symbolic model, generated C, FMUs for FMI 2.0 and 3.0.",
        epilog="exit codes: 0 success; 1 a build failed or a flight stopped early; 2 bad "
               "usage or input (one line on stderr, nothing written); 3 fly: the flight "
               "missed its scenario's goal")
    ap.add_argument("--version", action="version", version=f"mrpquad {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True,
                            parser_class=_Parser)

    b = sub.add_parser("build", help="regenerate generated/ and build the FMUs",
                       description="Regenerate generated/ from model/ (in a checkout) and "
                                   "build the FMUs and libmrpquad into build/ (a checkout) or "
                                   "the per-user cache (an installed copy).")
    codegen_cli.add_arguments(b)
    for a in b._actions:   # a folder option that is "" names no folder (Path("") is ".")
        if a.dest in ("out", "generated"):
            a.type = _FolderArg(a.option_strings[0])
    b.set_defaults(func=_cmd_build)

    p = sub.add_parser("params", help="list the parameters with defaults, units and bounds")
    p.add_argument("--fmu", choices=["QuadrotorPlant", "Quadrotor"],
                   help="only the parameters this FMU exposes")
    p.set_defaults(func=_cmd_params)

    s = sub.add_parser("scenarios", help="list the named scenarios and their goals")
    s.set_defaults(func=_cmd_scenarios)

    scenario, flight, seed = _parents(scenarios.SCENARIOS)
    f = sub.add_parser(
        "fly", parents=[scenario, flight, seed],
        help="fly a scenario through the Quadrotor FMU with the MRP-EKF in the loop",
        description="Fly a named scenario through Quadrotor.fmu (built if missing) with "
                    "sensors and the MRP-EKF in the loop; write trajectory.csv, summary.json, "
                    "report.md and figures/ into --out (a new or empty folder, or an earlier "
                    "run, which is replaced; any other folder is refused).")
    f.add_argument("--out", metavar="DIR", help="output folder (default: runs/NAME)")
    from mrpquad.sim.flight import MAX_ROWS
    _num(f, "--log-every", int, help=f"log every N-th step and the last (default: every "
                                     f"step up to {MAX_ROWS:,} rows, then the smallest N that "
                                     f"keeps that many)", lower=1, metavar="N")
    f.add_argument("--no-plots", dest="plots_off", action="store_true",
                   help="do not draw figures")
    f.add_argument("--no-compare", dest="compare", action="store_false",
                   help="do not also fly the flight without recovery for Figs 6 and 10 "
                        "(flown only for controller_variant 0 and 1)")
    f.set_defaults(func=_cmd_fly)

    c = sub.add_parser(
        "campaign", help="many flights on Dask: success rate, distributions, results.parquet",
        description="Fly a campaign (a base scenario plus distributions; built in: "
                    "`mrpquad campaign --list`, or a SPEC.toml) as Dask tasks of a few flights "
                    "each on a LocalCluster or an existing scheduler; write results.parquet (one "
                    "row per flight, as they come), summary.json, report.md and figures/ into "
                    "--out. Re-running into the same folder flies only what is missing.")
    c.add_argument("campaign", nargs="?", metavar="NAME|SPEC.toml",
                   help="a built-in campaign or a TOML spec file; a suite of several parts "
                        "(e.g. compare: every controller_variant on the same draws over "
                        "several base scenarios) writes one folder per part and the table "
                        "over them")
    c.add_argument("--list", action="store_true", help="list the built-in campaigns")
    _campaign_options(c, "runs/NAME")
    c.set_defaults(func=_cmd_campaign)
    r = sub.add_parser(
        "robustness", help="the campaign so3: hover from attitudes over SO(3) with spins",
        description="The campaign so3 (`mrpquad campaign so3`, the same command): hover at "
                    "[0, 0, 10] m from N attitudes drawn uniformly over SO(3) (the special "
                    "starts first) with spins up to 2 pi rad/s, true attitude fed back (or "
                    "sensors and EKF with --estimator); the share that ends at the setpoint, "
                    "upright and steady, with every failure's reason.")
    _campaign_options(r, "runs/robustness")
    r.set_defaults(func=_cmd_campaign, campaign="so3", list=False, out="runs/robustness")

    scenario, flight, _ = _parents(scenarios.SCENARIOS)
    bn = sub.add_parser("bench", parents=[scenario, flight],
                        help="wall time and real-time factor of a flight with the EKF",
                        description="Fly a scenario with the MRP-EKF in the loop and print "
                                    "the wall time, the real-time factor (start-up excluded) "
                                    "and where the time goes.")
    _num(bn, "--repeat", int, help="runs; the best is shown (default: 3)", lower=1,
         upper=1000)
    bn.set_defaults(func=_cmd_bench, duration=40.0, rate=1000.0, repeat=3)
    return ap


def main(argv: list[str] | None = None) -> int:
    t_start = time.perf_counter()
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = parser().parse_args(argv)
        args.t_start, args.argv = t_start, argv
        return args.func(args)
    except UsageError as exc:
        msg = " ".join(str(exc).split())
        print(msg if msg.startswith("mrpquad") else f"mrpquad: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("mrpquad: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
