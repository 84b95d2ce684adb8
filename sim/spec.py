"""Campaign specs: a base scenario, N, a seed, and what each flight draws.

A spec is a TOML file (read with the standard library's ``tomllib``; ``tomli``
on Python 3.10) or one of the built-in campaigns (the files of
``sim/campaigns/``, :data:`CAMPAIGNS`: registering a campaign is adding a
file there)::

    description = "hover from attitudes uniform over SO(3), spins up to 2 pi rad/s"
    scenario = "hover-upside-down"   # the base (sim/scenarios.py, `mrpquad scenarios`)
    n = 500                          # draws (flights: n times the variants)
    seed = 0
    duration = 15.0                  # s (default: the scenario's)
    transient = 10.0                 # s: tracking RMS after this (default: the scenario's)
    tolerance = 0.05                 # m: success = upright and this close at the end
    estimator = false                # true: sensors and the MRP-EKF in the loop

    [set]                            # values of every flight
    use_motor_limits = 1

    [draw]                           # values drawn per flight
    sigma = { dist = "uniform_so3" }
    omega = { dist = "isotropic", magnitude = { dist = "uniform", low = 0.0, high = 6.2832 } }
    K_r = { dist = "normal", mean = 5.0, std = 0.5, low = 3.0, high = 7.0 }

    [[fixed]]                        # the first draws take these values
    label = "inverted about x, at rest"
    sigma = [1.0, 0.0, 0.0]
    omega = [0.0, 0.0, 0.0]

    [[variants]]                     # every draw is flown once per variant
    label = "paper law"
    controller_variant = 0

A *value name* (the keys of ``[set]``, ``[draw]``, ``[[fixed]]`` and
``[[variants]]``, and of ``--set``) is a parameter (``mrpquad params``), a
start value (a state of the FMU: ``p_x`` .. ``omega_3``, or a group of them:
``p``, ``v``, ``sigma``, ``omega``), or an argument of the scenario's
reference or disturbance function (``disturbance.frequency``,
``disturbance.force``: a vector).

Distributions (``dist``): ``uniform`` (``low``, ``high``), ``normal``
(``mean``, ``std``, and ``low``/``high`` to truncate it: required for a
parameter with a bound), ``choice`` (``values``, optional ``weights``),
``grid`` (``values``, or ``low``, ``high``, ``num``: draw ``i`` takes the
``i``-th point, several grids cross in the order written), ``uniform_so3``
(the attitude ``sigma``: uniform over SO(3)) and ``isotropic`` (a 3-vector
of uniformly random direction and a ``magnitude`` that is a number or a
distribution).  Vector values are lists; ``low``/``high``/``mean``/``std``
of a vector are a number (every component) or a list.

Every draw ``i`` is seeded from ``(seed, i, the value's name)`` only: a draw
does not depend on ``n`` (a larger ``n`` extends a campaign, the first flights
keep their values) nor on the other values drawn; the sensor noise of an
estimator flight is seeded from ``(seed, i)``, the same for every variant.

Every problem is a :class:`SpecError` whose message names the file, the line
and the key; distributions are checked against the parameters' bounds
(:mod:`mrpquad.model.params`) before anything is flown.
"""
from __future__ import annotations

import copy
import difflib
import inspect
import json
import math
import re
import sys
import zlib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from mrpquad.model import params as ptable

from . import disturbances, scenarios, trajectories
from .flight import STATE_NAMES

#: the built-in campaigns: one TOML file each
CAMPAIGN_DIR = Path(__file__).resolve().parent / "campaigns"
DISTRIBUTIONS = ("uniform", "normal", "choice", "grid", "uniform_so3", "isotropic")
_ARGS = {"uniform": ({"low", "high"}, set()),
         "normal": ({"mean", "std"}, {"low", "high"}),
         "choice": ({"values"}, {"weights"}),
         "grid": (set(), {"values", "low", "high", "num"}),
         "uniform_so3": (set(), set()),
         "isotropic": ({"magnitude"}, set())}
_TOP = {"description", "scenario", "n", "seed", "duration", "transient", "rate", "tolerance",
        "estimator",
        "allow_unstable_rate", "set", "draw", "fixed", "variants"}
#: label of a draw that no [[fixed]] entry gives
RANDOM_LABEL = "random"


class SpecError(ValueError):
    """A bad campaign spec or override: the message says where and what."""


# --------------------------------------------------------------------------- names
def _groups() -> dict[str, tuple[str, ...]]:
    """Start-value groups from the FMU's state names: ``sigma`` for
    ``sigma_1..3``, ``p`` for ``p_x..p_z`` (any prefix with 2+ components)."""
    out: dict[str, list[str]] = {}
    for name in STATE_NAMES:
        m = re.fullmatch(r"(.+)_([0-9]+|[xyz])", name)
        if m:
            out.setdefault(m.group(1), []).append(name)
    return {k: tuple(v) for k, v in out.items() if len(v) > 1}


START_GROUPS = _groups()


@dataclass(frozen=True)
class Target:
    """Where a value name goes in a flight: ``kind`` is ``param``, ``start``,
    ``reference`` or ``disturbance``; ``names`` its components (the columns of
    results.parquet)."""

    key: str
    kind: str
    names: tuple[str, ...]
    arg: str = ""

    @property
    def size(self) -> int:
        return len(self.names)

    @property
    def integer(self) -> bool:
        return self.kind == "param" and ptable.BY_NAME[self.key].type == "Integer"


def _function_args(fn) -> dict[str, Any]:
    return {n: p.default for n, p in inspect.signature(fn).parameters.items() if n != "t"}


def target(key: str, scenario: scenarios.Scenario) -> Target:
    """The :class:`Target` of a value name, or ``KeyError`` saying what is known."""
    if key in ptable.BY_NAME:
        return Target(key, "param", (key,))
    if key in STATE_NAMES:
        return Target(key, "start", (key,))
    if key in START_GROUPS:
        return Target(key, "start", START_GROUPS[key])
    kind, dot, arg = key.partition(".")
    if dot and kind in ("reference", "disturbance"):
        fn = (trajectories.REFERENCES[scenario.reference] if kind == "reference"
              else disturbances.DISTURBANCES[scenario.disturbance])
        args = _function_args(fn)
        if arg not in args:
            raise KeyError(f"{key}: the {kind} {fn.__name__!r} of scenario {scenario.name!r} "
                           f"takes {', '.join(args) or 'no arguments'}")
        default = args[arg]
        if isinstance(default, (list, tuple)):
            return Target(key, kind, tuple(f"{key}_{i + 1}" for i in range(len(default))), arg)
        return Target(key, kind, (key,), arg)
    known = list(ptable.NAMES) + list(STATE_NAMES) + list(START_GROUPS)
    close = difflib.get_close_matches(key, known, n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    raise KeyError(f"unknown value {key!r} (a parameter, a start value, or reference.ARG / "
                   f"disturbance.ARG){hint}")


# --------------------------------------------------------------------------- distributions
@dataclass(frozen=True)
class Dist:
    """One distribution of ``[draw]``, normalised (vectors expanded to the
    target's size)."""

    target: Target
    kind: str
    args: dict

    def sample(self, seed: int, draw: int, grid_index: int | None = None) -> np.ndarray:
        """The value of draw ``draw`` (``grid_index``: this grid's point)."""
        a = self.args
        if self.kind == "grid":
            return np.asarray(a["values"][grid_index], float).reshape(-1)
        rng = np.random.default_rng([seed, draw, zlib.crc32(self.target.key.encode())])
        return _sample(self.kind, a, rng, self.target.size)

    @property
    def grid_size(self) -> int:
        return len(self.args["values"]) if self.kind == "grid" else 1

    def extremes(self) -> list[np.ndarray]:
        """Values that bound what it draws (per component), for the bound check;
        empty for an unbounded normal."""
        return _extremes(self.kind, self.args)

    def as_dict(self) -> dict:
        return {"key": self.target.key, "dist": self.kind, **_plain(self.args)}


def _sample(kind: str, a: dict, rng: np.random.Generator, size: int) -> np.ndarray:
    if kind == "uniform":
        return a["low"] + (a["high"] - a["low"]) * rng.random(size)
    if kind == "normal":
        if "low" not in a:
            return a["mean"] + a["std"] * rng.standard_normal(size)
        from scipy.special import ndtr, ndtri
        lo = ndtr((a["low"] - a["mean"]) / a["std"])
        hi = ndtr((a["high"] - a["mean"]) / a["std"])
        x = a["mean"] + a["std"] * ndtri(lo + (hi - lo) * rng.random(size))
        return np.clip(x, a["low"], a["high"])  # ndtri's last ulp
    if kind == "choice":
        i = rng.choice(len(a["values"]), p=a.get("weights"))
        return np.asarray(a["values"][i], float).reshape(-1)
    if kind == "uniform_so3":
        from scipy.spatial.transform import Rotation
        return Rotation.random(random_state=rng).as_mrp()  # |sigma| <= 1
    if kind == "isotropic":
        d = rng.standard_normal(3)
        d /= np.linalg.norm(d)
        m = a["magnitude"]
        mag = m if isinstance(m, float) else float(_sample(m["dist"], m, rng, 1)[0])
        return mag * d
    raise AssertionError(kind)


def _extremes(kind: str, a: dict) -> list[np.ndarray]:
    if kind == "uniform":
        return [a["low"], a["high"]]
    if kind == "normal":
        return [a["low"], a["high"]] if "low" in a else []
    if kind in ("choice", "grid"):
        return [np.asarray(v, float) for v in a["values"]]
    return []


def _plain(x):
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return [float(v) for v in x] if x.size > 1 else float(x.reshape(-1)[0])
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    return x


# --------------------------------------------------------------------------- the spec
@dataclass(frozen=True)
class Variant:
    """One entry of ``[[variants]]``: a label and values."""

    label: str
    values: dict


@dataclass(frozen=True)
class CampaignSpec:
    """A campaign, checked: see the module docstring for the meaning of each field."""

    name: str
    scenario: str
    n: int
    seed: int = 0
    description: str = ""
    duration: float | None = None
    rate: float | None = None
    #: the time after which the tracking RMS is measured (None: the scenario's, at most
    #: the duration)
    transient: float | None = None
    tolerance: float = 0.05
    estimator: bool = False
    #: fly even where the rate breaks the sampled controller's stability bound
    #: (:func:`sim.flight.check_rate`); otherwise such a flight is not flown
    allow_unstable_rate: bool = False
    values: dict = field(default_factory=dict)          # [set], by value name
    draws: tuple[Dist, ...] = ()
    fixed: tuple[dict, ...] = ()                        # [[fixed]] (with "label")
    variants: tuple[Variant, ...] = (Variant("", {}),)
    source: str = ""

    @property
    def base(self) -> scenarios.Scenario:
        return scenarios.get(self.scenario)

    @property
    def flights(self) -> int:
        return self.n * len(self.variants)

    def flight_ids(self, n: int | None = None) -> range:
        return range((self.n if n is None else n) * len(self.variants))

    def split(self, flight: int) -> tuple[int, int]:
        """``(draw, variant index)`` of a flight id."""
        return divmod(flight, len(self.variants))

    @property
    def drawn_columns(self) -> list[str]:
        """The columns of every drawn, fixed-start and variant value, in order."""
        cols: list[str] = []
        base = self.base
        keys = [d.target.key for d in self.draws]
        keys += [k for f in self.fixed for k in f if k != "label"]
        keys += [k for v in self.variants for k in v.values]
        for k in keys:
            for c in target(k, base).names:
                if c not in cols:
                    cols.append(c)
        return cols

    def identity(self) -> dict:
        """What decides the flights (everything but ``n``, the name, the
        description and where it came from): equal identities resume."""
        d = self.as_dict()
        for k in ("name", "n", "description", "source"):
            d.pop(k)
        return d

    def as_dict(self) -> dict:
        base = self.base
        extra = {} if self.transient is None else {"transient": self.transient}
        return _plain({**extra,
            "name": self.name, "description": self.description, "source": self.source,
            "scenario": self.scenario, "n": self.n, "seed": self.seed,
            "duration": base.duration if self.duration is None else self.duration,
            "rate": base.rate if self.rate is None else self.rate,
            "tolerance": self.tolerance, "estimator": self.estimator,
            "allow_unstable_rate": self.allow_unstable_rate,
            "set": self.values, "draw": [d.as_dict() for d in self.draws],
            "fixed": list(self.fixed),
            "variants": [{"label": v.label, **v.values} for v in self.variants]})

    def to_json(self) -> str:
        return json.dumps(self.as_dict(), sort_keys=True)

    # ---- the flights -------------------------------------------------------
    def draw(self, draw: int) -> dict:
        """The values of draw ``draw`` by value name (``label`` too)."""
        out: dict[str, Any] = {}
        fixed = self.fixed[draw] if draw < len(self.fixed) else {}
        stride = 1
        for d in self.draws:
            gi = None
            if d.kind == "grid":
                gi = (draw // stride) % d.grid_size
                stride *= d.grid_size
            if d.target.key in fixed:
                continue
            out[d.target.key] = d.sample(self.seed, draw, gi)
        for k, v in fixed.items():
            if k != "label":
                out[k] = np.asarray(v, float).reshape(-1)
        out["label"] = fixed.get("label", RANDOM_LABEL)
        return out

    def sensor_seed(self, draw: int) -> int:
        """Seed of the sensor noise of draw ``draw`` (every variant the same)."""
        return int(np.random.SeedSequence([self.seed, draw, zlib.crc32(b"sensors")])
                   .generate_state(1)[0])

    def flight(self, flight: int) -> "Flight":
        """Everything one flight needs (what a worker gets)."""
        draw, vi = self.split(flight)
        base = self.base
        drawn = self.draw(draw)
        label = drawn.pop("label")
        variant = self.variants[vi]
        params = {**base.params, "attitude_source": 1 if self.estimator else 0}
        start = dict(base.start)
        ref_args, dist_args = dict(base.reference_args), dict(base.disturbance_args)
        columns: dict[str, float] = {}
        for source in (self.values, variant.values, drawn):
            for key, value in source.items():
                tg = target(key, base)
                v = np.asarray(value, float).reshape(-1)
                if source is not self.values:
                    columns.update(zip(tg.names, map(float, v)))
                if tg.kind == "param":
                    params[key] = float(v[0])
                elif tg.kind == "start":
                    start.update(zip(tg.names, map(float, v)))
                else:  # a scalar argument has the key as its one name, a vector key_1..
                    args = ref_args if tg.kind == "reference" else dist_args
                    args[tg.arg] = (float(v[0]) if tg.names == (key,)
                                    else [float(x) for x in v])
        sc = replace(base, name=f"{self.name}#{flight}", params=params, start=start,
                     reference_args=ref_args, disturbance_args=dist_args,
                     duration=base.duration if self.duration is None else self.duration,
                     rate=base.rate if self.rate is None else self.rate)
        transient = base.transient if self.transient is None else self.transient
        sc = replace(sc, transient=min(transient, sc.duration))
        return Flight(flight=flight, draw=draw, variant=vi, variant_label=variant.label,
                      label=label, scenario=sc, estimator=self.estimator,
                      seed=self.sensor_seed(draw), tolerance=self.tolerance, columns=columns)


@dataclass(frozen=True)
class Flight:
    """One flight of a campaign: the scenario it flies and the values it drew."""

    flight: int
    draw: int
    variant: int
    variant_label: str
    label: str
    scenario: scenarios.Scenario
    estimator: bool
    seed: int
    tolerance: float
    columns: dict     # the drawn, fixed and variant values by column


# --------------------------------------------------------------------------- reading
def _lines(text: str) -> list[tuple[tuple, int]]:
    """``(key path, line)`` of every table header and assignment of a TOML text
    (a light scan for error messages; ``tomllib`` does the parsing)."""
    out: list[tuple[tuple, int]] = []
    table: tuple = ()
    counts: dict[tuple, int] = {}
    key_re = r'(?:[A-Za-z0-9_-]+|"[^"]*"|\'[^\']*\')'
    path_re = rf"\s*({key_re}(?:\s*\.\s*{key_re})*)\s*"

    def split(p: str) -> tuple:
        return tuple(k.strip().strip("\"'") for k in re.findall(key_re, p))

    for i, line in enumerate(text.splitlines(), 1):
        m = re.match(rf"^\s*\[\[{path_re}\]\]", line)
        if m:
            base = split(m.group(1))
            idx = counts.get(base, -1) + 1
            counts[base] = idx
            table = base + (idx,)
            out.append((table, i))
            continue
        m = re.match(rf"^\s*\[{path_re}\]", line)
        if m:
            table = split(m.group(1))
            out.append((table, i))
            continue
        m = re.match(rf"^{path_re}=", line)
        if m:
            out.append((table + split(m.group(1)), i))
    return out


def _where(text: str | None, path: tuple) -> int | None:
    """The line of the longest prefix of ``path`` (dotted names split)."""
    if not text:
        return None
    flat: tuple = ()
    for p in path:
        flat += tuple(p.split(".")) if isinstance(p, str) else (p,)
    best, line = -1, None
    for keys, ln in _lines(text):
        k = 0
        while k < min(len(keys), len(flat)) and keys[k] == flat[k]:
            k += 1
        if k == len(keys) and k > best:
            best, line = k, ln
    return line


def _flatten(d: Mapping, stop=lambda v: False, prefix: str = "") -> dict:
    """Nested tables as dotted names (``disturbance.frequency``)."""
    out = {}
    for k, v in d.items():
        if isinstance(v, Mapping) and not stop(v):
            out.update(_flatten(v, stop, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


class _Reader:
    """Turns the TOML data into a :class:`CampaignSpec`, with every error
    located (file, line, key)."""

    def __init__(self, where: str, text: str | None) -> None:
        self.file, self.text = where, text

    def fail(self, path: tuple, message: str) -> SpecError:
        line = _where(self.text, path)
        at = f"{self.file} line {line}" if line else self.file
        key = ".".join(str(p) if not isinstance(p, int) else f"[{p}]" for p in path)
        key = key.replace(".[", "[")
        return SpecError(f"{at}: {key}: {message}" if key else f"{at}: {message}")

    # ---- scalars ----------------------------------------------------------
    def number(self, path, v, *, integer=False, positive=False, nonneg=False) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(path, f"expected a number, got {v!r}")
        if not math.isfinite(v):
            raise self.fail(path, f"{v} is not finite")
        if integer and v != int(v):
            raise self.fail(path, f"expected an integer, got {v!r}")
        name = path[-1] if path and isinstance(path[-1], str) else "value"
        if positive and not v > 0:
            raise self.fail(path, f"{name} = {v!r} violates {name} > 0")
        if nonneg and not v >= 0:
            raise self.fail(path, f"{name} = {v!r} violates {name} >= 0")
        return int(v) if integer else float(v)

    def vector(self, path, v, size: int) -> np.ndarray:
        """A number (every component) or a list of ``size`` numbers."""
        if isinstance(v, list):
            if len(v) != size:
                raise self.fail(path, f"needs {size} values, got {len(v)}")
            return np.array([self.number(path, x) for x in v])
        return np.full(size, self.number(path, v))

    def value(self, path, v, tg: Target) -> np.ndarray:
        """A value of ``tg``: a number or (a vector) a list."""
        if tg.size > 1 and not isinstance(v, list):
            raise self.fail(path, f"{tg.key} is a vector of {tg.size} "
                                  f"({', '.join(tg.names)}): give a list")
        out = self.vector(path, v, tg.size)
        self.check(path, tg, out)
        return out

    def check(self, path, tg: Target, v: np.ndarray, what: str = "") -> None:
        """A value within the target's bound (parameters only)."""
        if tg.kind != "param":
            return
        try:
            ptable.BY_NAME[tg.key].check(float(v[0]))
        except ValueError as exc:
            raise self.fail(path, f"{what}{exc}") from None

    # ---- distributions ----------------------------------------------------
    def dist(self, path, spec, tg: Target, nested: bool = False) -> Dist:
        if not isinstance(spec, Mapping):
            raise self.fail(path, "expected a table { dist = ..., ... }")
        kind = spec.get("dist")
        if kind not in DISTRIBUTIONS or (nested and kind in ("uniform_so3", "isotropic", "grid")):
            allowed = [d for d in DISTRIBUTIONS
                       if not nested or d not in ("uniform_so3", "isotropic", "grid")]
            raise self.fail(path + ("dist",), f"dist = {kind!r}; expected one of "
                                              f"{', '.join(allowed)}")
        need, optional = _ARGS[kind]
        given = set(spec) - {"dist"}
        if given - need - optional:
            raise self.fail(path + (sorted(given - need - optional)[0],),
                            f"{kind} takes {', '.join(sorted(need | optional)) or 'nothing'}")
        if kind != "grid" and need - given:
            raise self.fail(path, f"{kind} needs {', '.join(sorted(need - given))}")
        size = tg.size
        if kind in ("uniform", "normal") and tg.integer:
            raise self.fail(path, f"{tg.key} is an integer: draw it with choice or grid")
        a: dict[str, Any] = {}
        if kind == "uniform":
            a["low"] = self.vector(path + ("low",), spec["low"], size)
            a["high"] = self.vector(path + ("high",), spec["high"], size)
            if np.any(a["low"] > a["high"]):
                raise self.fail(path, "low > high")
        elif kind == "normal":
            a["mean"] = self.vector(path + ("mean",), spec["mean"], size)
            a["std"] = self.vector(path + ("std",), spec["std"], size)
            if np.any(a["std"] <= 0):
                raise self.fail(path + ("std",), "violates std > 0")
            if ("low" in spec) != ("high" in spec):
                raise self.fail(path, "a truncated normal needs both low and high")
            if "low" in spec:
                a["low"] = self.vector(path + ("low",), spec["low"], size)
                a["high"] = self.vector(path + ("high",), spec["high"], size)
                if np.any(a["low"] >= a["high"]):
                    raise self.fail(path, "low >= high")
            elif tg.kind == "param" and (ptable.BY_NAME[tg.key].lower is not None
                                         or ptable.BY_NAME[tg.key].upper is not None):
                raise self.fail(path, f"a normal reaches any value, but "
                                      f"{ptable.BY_NAME[tg.key].bounds_text}: truncate it "
                                      f"with low and high")
        elif kind in ("choice", "grid"):
            if kind == "grid" and "values" not in spec:
                if not {"low", "high", "num"} <= given or "values" in given:
                    raise self.fail(path, "grid needs values, or low, high and num")
                num = self.number(path + ("num",), spec["num"], integer=True)
                if num < 2:
                    raise self.fail(path + ("num",), f"num = {num} violates num >= 2")
                lo = self.vector(path + ("low",), spec["low"], size)
                hi = self.vector(path + ("high",), spec["high"], size)
                values = [lo + (hi - lo) * i / (num - 1) for i in range(num)]
            else:
                if kind == "grid" and given - {"values"}:
                    raise self.fail(path, "grid takes values, or low, high and num")
                raw = spec["values"]
                if not isinstance(raw, list) or not raw:
                    raise self.fail(path + ("values",), "expected a non-empty list")
                values = []
                for j, v in enumerate(raw):
                    if size > 1 and not isinstance(v, list):
                        raise self.fail(path + ("values",), f"value {j + 1}: {tg.key} is a "
                                                            f"vector of {size}: give lists")
                    values.append(self.vector(path + ("values",), v, size))
            if tg.integer:
                for v in values:
                    if v[0] != int(v[0]):
                        raise self.fail(path, f"{tg.key} is an integer, got {v[0]:g}")
            a["values"] = values
            if "weights" in spec:
                w = spec["weights"]
                if not isinstance(w, list) or len(w) != len(values):
                    raise self.fail(path + ("weights",), f"needs {len(values)} numbers")
                w = np.array([self.number(path + ("weights",), x, nonneg=True) for x in w])
                if not w.sum() > 0:
                    raise self.fail(path + ("weights",), "the weights sum to 0")
                a["weights"] = w / w.sum()
        elif kind == "uniform_so3":
            if tg.names != START_GROUPS.get("sigma"):
                raise self.fail(path, "uniform_so3 draws the attitude: only for sigma")
        elif kind == "isotropic":
            if size != 3:
                raise self.fail(path, f"isotropic draws a 3-vector; {tg.key} has {size}")
            m = spec["magnitude"]
            scalar = Target(tg.key, "start", (tg.key,))
            if isinstance(m, Mapping):
                inner = self.dist(path + ("magnitude",), m, scalar, nested=True)
                for e in inner.extremes():
                    if np.any(np.asarray(e) < 0):
                        raise self.fail(path + ("magnitude",), "a magnitude cannot be negative")
                if inner.kind == "normal" and "low" not in inner.args:
                    raise self.fail(path + ("magnitude",), "truncate the normal at low >= 0")
                a["magnitude"] = {"dist": inner.kind,
                                  **{k: (v[0] if isinstance(v, np.ndarray) and k != "values"
                                         else v) for k, v in inner.args.items()}}
                if inner.kind == "choice":
                    a["magnitude"]["values"] = [float(v[0]) for v in inner.args["values"]]
            else:
                a["magnitude"] = self.number(path + ("magnitude",), m, nonneg=True)
        d = Dist(tg, kind, a)
        ends = (("low",), ("high",)) if kind in ("uniform", "normal") else None
        for i, e in enumerate(d.extremes()):   # the bound check, before any flight
            where = path + (ends[i] if ends else ("values",) if "values" in spec else ())
            self.check(where, tg, np.asarray(e).reshape(-1),
                       what=f"{kind} reaches {float(np.asarray(e).reshape(-1)[0]):g}: ")
        return d

    # ---- the whole spec -----------------------------------------------------
    def spec(self, data: Mapping, name: str) -> CampaignSpec:
        unknown = sorted(set(data) - _TOP)
        if unknown:
            close = difflib.get_close_matches(unknown[0], _TOP, n=1)
            hint = f"; did you mean {close[0]}?" if close else ""
            raise self.fail((unknown[0],), f"unknown key; known: {', '.join(sorted(_TOP))}{hint}")
        if "scenario" not in data:
            raise self.fail((), "needs scenario = NAME (the base scenario, `mrpquad scenarios`)")
        sc_name = data["scenario"]
        if sc_name not in scenarios.SCENARIOS:
            raise self.fail(("scenario",), f"unknown scenario {sc_name!r}; known: "
                                           f"{', '.join(scenarios.SCENARIOS)}")
        base = scenarios.get(sc_name)
        kw: dict[str, Any] = {"name": name, "scenario": sc_name, "source": self.file}
        kw["n"] = self.number(("n",), data.get("n", 100), integer=True, positive=True)
        kw["seed"] = self.number(("seed",), data.get("seed", 0), integer=True, nonneg=True)
        for key in ("duration", "rate", "transient"):
            if key in data:
                kw[key] = self.number((key,), data[key], positive=True)
        kw["tolerance"] = self.number(("tolerance",), data.get("tolerance", 0.05),
                                      positive=True)
        for key in ("estimator", "allow_unstable_rate"):
            flag = data.get(key, False)
            if not isinstance(flag, bool):
                raise self.fail((key,), f"expected true or false, got {flag!r}")
            kw[key] = flag
        desc = data.get("description", "")
        if not isinstance(desc, str):
            raise self.fail(("description",), "expected a string")
        kw["description"] = desc

        def tgt(path, key):
            try:
                return target(key, base)
            except KeyError as exc:
                raise self.fail(path, exc.args[0].split(": ", 1)[-1]
                                if exc.args[0].startswith(key + ":") else exc.args[0]) from None

        def table(path, v) -> Mapping:
            if not isinstance(v, Mapping):
                raise self.fail(path, "expected a table")
            return v

        values = {}
        for key, v in _flatten(table(("set",), data.get("set", {}))).items():
            values[key] = self.value(("set", key), v, tgt(("set", key), key))
        kw["values"] = values

        draws = []
        is_dist = lambda v: "dist" in v  # noqa: E731
        for key, v in _flatten(table(("draw",), data.get("draw", {})), is_dist).items():
            path = ("draw", key)
            tg = tgt(path, key)
            if key in values:
                raise self.fail(path, "both set and drawn")
            for other in draws:
                if set(other.target.names) & set(tg.names):
                    raise self.fail(path, f"drawn twice (also as {other.target.key})")
            draws.append(self.dist(path, v, tg))
        kw["draws"] = tuple(draws)
        drawn_names = {c for d in draws for c in d.target.names}

        def entries(key: str) -> list[Mapping]:
            raw = data.get(key, [])
            if not isinstance(raw, list) or not all(isinstance(e, Mapping) for e in raw):
                raise self.fail((key,), f"expected [[{key}]] tables")
            return raw

        fixed = []
        for i, e in enumerate(entries("fixed")):
            out = {}
            for key, v in _flatten(e).items():
                path = ("fixed", i, key)
                if key == "label":
                    if not isinstance(v, str):
                        raise self.fail(path, "expected a string")
                    out["label"] = v
                    continue
                tg = tgt(path, key)
                if not set(tg.names) <= drawn_names or not any(d.target.key == key
                                                               for d in draws):
                    raise self.fail(path, f"{key} is not drawn in [draw]: a fixed value "
                                          f"replaces a drawn one")
                out[key] = [float(x) for x in self.value(path, v, tg)]
            fixed.append(out)
        kw["fixed"] = tuple(fixed)

        raw_variants = data.get("variants")
        variants = []
        if isinstance(raw_variants, Mapping):   # a table of lists: their product
            import itertools
            keys = list(_flatten(raw_variants))
            lists = []
            for key in keys:
                v = _flatten(raw_variants)[key]
                if not isinstance(v, list) or not v:
                    raise self.fail(("variants", key), "expected a non-empty list")
                lists.append(v)
            raw_variants = [dict(zip(keys, combo)) for combo in itertools.product(*lists)]
            for e in raw_variants:
                e["label"] = ", ".join(f"{k}={_fmt(v)}" for k, v in e.items())
        elif raw_variants is not None:
            raw_variants = entries("variants")
        for i, e in enumerate(raw_variants or []):
            vals = {}
            label = None
            for key, v in _flatten(e).items():
                path = ("variants", i, key)
                if key == "label":
                    if not isinstance(v, str):
                        raise self.fail(path, "expected a string")
                    label = v
                    continue
                tg = tgt(path, key)
                if key in values or set(tg.names) & drawn_names:
                    raise self.fail(path, f"{key} is also set or drawn")
                vals[key] = [float(x) for x in self.value(path, v, tg)]
            if label is None:
                label = ", ".join(f"{k}={_fmt(v)}" for k, v in vals.items()) or f"variant {i}"
            variants.append(Variant(label, vals))
        if variants:
            labels = [v.label for v in variants]
            for i, lab in enumerate(labels):
                if lab in labels[:i]:
                    raise self.fail(("variants", i, "label"),
                                    f"label {lab!r} is already variant {labels.index(lab)}'s")
            kw["variants"] = tuple(variants)
        spec = CampaignSpec(**kw)
        # every value of every flight within its bound, together (a set value may
        # meet a drawn one): checked on the first draw of each variant
        for vi in range(len(spec.variants)):
            sc = spec.flight(vi).scenario
            try:
                ptable.resolved(sc.params)
            except ValueError as exc:
                raise self.fail((), str(exc)) from None
        return spec


def _fmt(v) -> str:
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return f"{v:g}" if isinstance(v, (int, float)) else str(v)


def parse(text: str, *, name: str, where: str) -> CampaignSpec:
    """A spec from TOML text; ``where`` names it in errors (a file name)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{where}: {exc}") from None
    return _Reader(where, text).spec(data, name)


def from_dict(data: Mapping, *, name: str, where: str = "spec") -> CampaignSpec:
    """A spec from the same data as a TOML file (e.g. a dict in Python)."""
    return _Reader(where, None).spec(copy.deepcopy(dict(data)), name)


def is_suite(data: Mapping) -> bool:
    """Whether TOML data is a suite of several parts (``[[parts]]``, :mod:`sim.suite`)
    rather than one campaign."""
    return "parts" in data


def campaigns() -> dict[str, Path]:
    """The built-in campaigns of one base scenario: name -> TOML file (the files
    with ``[[parts]]`` are suites: :func:`sim.suite.suites`)."""
    return {p.stem: p for p in sorted(CAMPAIGN_DIR.glob("*.toml"))
            if not is_suite(tomllib.loads(p.read_text()))}


def load(name_or_path: str) -> CampaignSpec:
    """A built-in campaign by name, or a TOML file by path."""
    p = Path(name_or_path)
    known = campaigns()
    if name_or_path in known:
        path = known[name_or_path]
        return parse(path.read_text(), name=name_or_path, where=f"campaign {name_or_path} "
                                                                 f"({path.name})")
    if p.suffix == ".toml" or p.exists():
        try:
            text = p.read_text()
        except OSError as exc:
            raise SpecError(f"cannot read {p}: {exc.strerror or exc}") from None
        return parse(text, name=p.stem, where=str(p))
    close = difflib.get_close_matches(name_or_path, known, n=1)
    hint = f"; did you mean {close[0]}?" if close else ""
    raise SpecError(f"unknown campaign {name_or_path!r}; known: {', '.join(known)} "
                    f"(or give a SPEC.toml){hint}")


# --------------------------------------------------------------------------- overrides
def parse_set(items: Sequence[str]) -> dict[str, list[float]]:
    """``--set NAME=VALUE`` items (a vector as ``a,b,c``) by name."""
    out: dict[str, list[float]] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise SpecError(f"--set takes NAME=VALUE, got {item!r}")
        try:
            out[name] = [float(x) for x in value.split(",")]
        except ValueError:
            raise SpecError(f"--set {name}: {value!r} is not a number "
                            f"(a vector: a,b,c)") from None
    return out


def with_overrides(spec: CampaignSpec, *, n: int | None = None, seed: int | None = None,
                   duration: float | None = None, rate: float | None = None,
                   tolerance: float | None = None, transient: float | None = None,
                   estimator: bool | None = None,
                   allow_unstable_rate: bool | None = None,
                   sets: Mapping | None = None) -> CampaignSpec:
    """The spec with the command line's values; ``sets`` (from :func:`parse_set`)
    fix a value for every flight: a drawn value is no longer drawn."""
    if n is not None and not n >= 1:
        raise SpecError(f"--n = {n} violates n >= 1")
    if seed is not None and not seed >= 0:
        raise SpecError(f"--seed = {seed} violates seed >= 0")
    for opt, v in (("--duration", duration), ("--rate", rate), ("--tolerance", tolerance),
                   ("--transient", transient)):
        if v is not None and not (v > 0 and math.isfinite(v)):
            raise SpecError(f"{opt} = {v:g} violates {opt[2:]} > 0")
    values = dict(spec.values)
    draws = list(spec.draws)
    fixed = [dict(f) for f in spec.fixed]
    base = spec.base
    for key, v in (sets or {}).items():
        try:
            tg = target(key, base)
        except KeyError as exc:
            raise SpecError(f"--set {exc.args[0]}") from None
        if len(v) != tg.size:
            raise SpecError(f"--set {key}: needs {tg.size} values "
                            f"({', '.join(tg.names)}), got {len(v)}")
        if tg.kind == "param":
            try:
                ptable.BY_NAME[key].check(v[0])
            except ValueError as exc:
                raise SpecError(f"--set {exc}") from None
        elif not all(math.isfinite(x) for x in v):
            raise SpecError(f"--set {key}: not finite")
        if any(key in var.values or set(tg.names) & {c for k in var.values
                                                     for c in target(k, base).names}
               for var in spec.variants):
            raise SpecError(f"--set {key}: the campaign's variants set it")
        for d in list(draws):
            overlap = set(d.target.names) & set(tg.names)
            if overlap and d.target.key != key:
                raise SpecError(f"--set {key}: it is drawn as part of {d.target.key} "
                                f"({d.kind}); set {d.target.key} as a whole")
            if overlap:
                draws.remove(d)
        for f in fixed:
            f.pop(key, None)
        values[key] = v if tg.size > 1 else v[0]
    # fixed entries keep only keys that are still drawn
    still = {d.target.key for d in draws}
    fixed = tuple({k: v for k, v in f.items() if k == "label" or k in still} for f in fixed)
    out = replace(spec, values=values, draws=tuple(draws), fixed=fixed,
                  n=spec.n if n is None else int(n), seed=spec.seed if seed is None else int(seed),
                  duration=spec.duration if duration is None else float(duration),
                  rate=spec.rate if rate is None else float(rate),
                  tolerance=spec.tolerance if tolerance is None else float(tolerance),
                  transient=spec.transient if transient is None else float(transient),
                  estimator=spec.estimator if estimator is None else bool(estimator),
                  allow_unstable_rate=(spec.allow_unstable_rate if allow_unstable_rate is None
                                       else bool(allow_unstable_rate)))
    for vi in range(len(out.variants)):
        try:
            ptable.resolved(out.flight(vi).scenario.params)
        except ValueError as exc:
            raise SpecError(f"--set: {exc}") from None
    return out
