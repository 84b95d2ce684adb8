"""Suites: a campaign of several parts, the same variants flown in each
(``mrpquad campaign compare``).

A suite is a TOML file with ``[[parts]]`` (the built-in ones are the files of
``sim/campaigns/`` that have them, :func:`suites`)::

    description = "every law on the same draws"
    n = 200                        # draws per part (flights: n x variants per part)
    seed = 0
    tolerance = 0.05               # shared keys: every part's, unless the part gives its own
    transient = 10.0               # s: the tracking RMS is measured after it
    estimator = false

    [[variants]]                   # every draw of every part is flown once per variant
    label = "paper law (0)"
    controller_variant = 0

    [[parts]]
    name = "so3"                   # the part's folder DIR/so3/ and its rows' `part`
    campaign = "so3"               # start from a built-in campaign (or a SPEC.toml) ...
    duration = 15.0                # ... and change what differs

    [[parts]]
    name = "wind"
    scenario = "paper-limited"     # or a part of its own: any key of a campaign spec
    [parts.draw]
    "disturbance.frequency" = { dist = "uniform", low = 0.05, high = 1.0 }

A part is a campaign of its own (:class:`sim.spec.CampaignSpec`, named
``SUITE.PART``): its keys over the suite's shared keys (:data:`SHARED`) over
the inherited campaign's; its ``[parts.set]`` and ``[parts.draw]`` add to (and
replace keys of) the inherited ones, its ``[[parts.fixed]]`` replace them.
``n``, ``seed`` and ``[[variants]]`` are the suite's only (the inherited
campaign's variants are replaced), so that every part is flown by every
variant on draws that do not depend on the variant (the engine's rule: draw
``i`` is seeded from ``(seed, i, name)``, the sensor noise from ``(seed, i)``).

:func:`run` flies the parts one after the other on one cluster, each into
``DIR/PART/`` by :func:`sim.campaign.run` (a campaign folder: its own
``results.parquet``, ``summary.json``, ``report.md`` and figures, resumable on
its own), then writes ``DIR/results.parquet`` (every part's rows, the column
``part`` first; the columns a part does not draw are null in the other parts'
rows), ``DIR/summary.json`` (the figures per part and variant, and over every
part), ``DIR/report.md`` (the one table) and ``DIR/figures/`` (the variants
overlaid).  ``DIR/suite.json`` says what the folder is: a changed or removed
part needs a new folder; a larger ``n`` or a new part extends it (the parts
already flown are resumed, the new one flown).
"""
from __future__ import annotations

import copy
import json
import math
import os
import re
import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping

import numpy as np

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from . import spec as specmod
from .campaign_report import Z95, _dist_text, _f, figures_section, wilson
from .spec import CampaignSpec, SpecError
from .stops import DIVERGENCE_DISTANCE

#: the keys of a suite's top level
TOP = {"description", "n", "seed", "tolerance", "transient", "estimator", "rate", "duration",
       "allow_unstable_rate", "variants", "parts"}
#: the top-level keys every part takes unless it gives its own
SHARED = ("tolerance", "transient", "estimator", "rate", "duration", "allow_unstable_rate")
#: keys only the suite gives
SUITE_ONLY = ("n", "seed", "variants")
#: what the suite's folder holds besides the parts' folders
ENTRIES = ("suite.json", "results.parquet", "summary.json", "report.md", "figures",
           ".suite.json.tmp", ".results.parquet.tmp", ".summary.json.tmp")
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")


@dataclass(frozen=True)
class Part:
    """One part: its name (folder, column ``part``) and its campaign."""

    name: str
    spec: CampaignSpec


@dataclass(frozen=True)
class Suite:
    name: str
    description: str
    parts: tuple[Part, ...]
    source: str = ""

    @property
    def n(self) -> int:
        return self.parts[0].spec.n

    @property
    def variants(self):
        return self.parts[0].spec.variants

    @property
    def flights(self) -> int:
        return sum(p.spec.flights for p in self.parts)

    def identity(self) -> dict:
        """What decides the flights: each part's campaign identity."""
        return {p.name: p.spec.identity() for p in self.parts}

    def as_dict(self) -> dict:
        return {"name": self.name, "description": self.description, "source": self.source,
                "n": self.n, "parts": {p.name: p.spec.as_dict() for p in self.parts}}


# --------------------------------------------------------------------------- reading
def _campaign_data(ref: str, where: str) -> dict:
    """The TOML data of the campaign a part starts from (a built-in name or a file)."""
    known = specmod.campaigns()
    path = {**suites(), **known}.get(ref, Path(ref))
    try:
        data = tomllib.loads(Path(path).read_text())
    except OSError:
        raise SpecError(f"{where}: campaign = {ref!r}: neither a built-in campaign "
                        f"({', '.join(known)}) nor a readable file") from None
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{where}: campaign = {ref!r}: {exc}") from None
    if specmod.is_suite(data):
        raise SpecError(f"{where}: campaign = {ref!r} is a suite itself; a part starts "
                        f"from a campaign of one scenario")
    return data


def from_dict(data: Mapping, *, name: str, where: str = "suite") -> Suite:
    """A :class:`Suite` from the data of its TOML file; every problem a
    :class:`sim.spec.SpecError` that names the part and the key."""
    data = copy.deepcopy(dict(data))
    unknown = sorted(set(data) - TOP)
    if unknown:
        raise SpecError(f"{where}: {unknown[0]}: unknown key of a suite; known: "
                        f"{', '.join(sorted(TOP))}")
    raw = data.get("parts")
    if not isinstance(raw, list) or not raw or not all(isinstance(p, Mapping) for p in raw):
        raise SpecError(f"{where}: parts: expected one or more [[parts]] tables")
    desc = data.get("description", "")
    if not isinstance(desc, str):
        raise SpecError(f"{where}: description: expected a string")
    parts: list[Part] = []
    for i, p in enumerate(raw):
        p = dict(p)
        pname = p.pop("name", None)
        at = f"{where}: parts[{i}]"
        if not isinstance(pname, str) or not _NAME.fullmatch(pname):
            raise SpecError(f"{at}: name: expected a name of letters, digits, - and _ "
                            f"(the part's folder), got {pname!r}")
        if pname in [q.name for q in parts]:
            raise SpecError(f"{at}: name: {pname!r} is already part "
                            f"{[q.name for q in parts].index(pname)}'s")
        at = f"{where}: parts[{i}] ({pname})"
        for key in SUITE_ONLY:
            if key in p:
                raise SpecError(f"{at}: {key}: given once for the whole suite (its top "
                                f"level), so that every part flies the same variants and "
                                f"draws")
        merged: dict[str, Any] = {}
        ref = p.pop("campaign", None)
        if ref is not None:
            if not isinstance(ref, str):
                raise SpecError(f"{at}: campaign: expected a name or a file")
            merged = _campaign_data(ref, at)
            merged.pop("variants", None)
        for key in SHARED:
            if key in data:
                merged[key] = data[key]
        for key, value in p.items():
            if key in ("set", "draw") and isinstance(value, Mapping) and \
                    isinstance(merged.get(key), Mapping):
                merged[key] = {**merged[key], **value}
            else:
                merged[key] = value
        for key in SUITE_ONLY:
            if key in data:
                merged[key] = data[key]
        merged.setdefault("description", f"part {pname} of {name}")
        spec = specmod.from_dict(merged, name=f"{name}.{pname}", where=at)
        parts.append(Part(pname, spec))
    return Suite(name, desc, tuple(parts))


def parse(text: str, *, name: str, where: str) -> Suite:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{where}: {exc}") from None
    return replace(from_dict(data, name=name, where=where), source=where)


def suites() -> dict[str, Path]:
    """The built-in suites: name -> TOML file."""
    return {p.stem: p for p in sorted(specmod.CAMPAIGN_DIR.glob("*.toml"))
            if specmod.is_suite(tomllib.loads(p.read_text()))}


def find(name_or_path: str) -> Path | None:
    """The file of a suite (a built-in name or a TOML file with ``[[parts]]``), or
    None when ``name_or_path`` is not one."""
    known = suites()
    if name_or_path in known:
        return known[name_or_path]
    p = Path(name_or_path)
    if p.suffix == ".toml" and p.is_file():
        try:
            if specmod.is_suite(tomllib.loads(p.read_text())):
                return p
        except (OSError, tomllib.TOMLDecodeError):
            return None
    return None


def load(name_or_path: str) -> Suite:
    path = find(name_or_path)
    if path is None:
        raise SpecError(f"{name_or_path!r} is not a suite (known: {', '.join(suites())})")
    name = name_or_path if name_or_path in suites() else path.stem
    where = f"campaign {name} ({path.name})" if name_or_path in suites() else str(path)
    return parse(path.read_text(), name=name, where=where)


def with_overrides(suite: Suite, **kw) -> Suite:
    """Every part with :func:`sim.spec.with_overrides` (the command line's values);
    an error names the part."""
    parts = []
    for p in suite.parts:
        try:
            parts.append(Part(p.name, specmod.with_overrides(p.spec, **kw)))
        except SpecError as exc:
            raise SpecError(f"part {p.name}: {exc}") from None
    return replace(suite, parts=tuple(parts))


# --------------------------------------------------------------------------- the folder
def check_out(out: Path, suite: Suite) -> str:
    """``"new"`` (absent or empty) or ``"suite"`` (a folder of this suite, to
    resume or extend); anything else is refused (:class:`sim.store.FolderError`,
    :class:`sim.runfolder.OutFolderError`) before anything is written."""
    from . import runfolder, store
    out = runfolder.check(out)
    if not out.is_dir() or not any(out.iterdir()):
        return "new"
    marker = runfolder.read_marker(out) or {}
    if marker.get("command") != store.MARKER or not (out / "suite.json").is_file():
        raise store.FolderError(f"--out {out} is not a folder of the suite {suite.name}: "
                                f"give another")
    old = json.loads((out / "suite.json").read_text()).get("identity", {})
    new = suite.identity()
    # the folder's parts must be parts of this suite, unchanged; a new part extends it
    diff = sorted(k for k in old if old[k] != new.get(k))
    if diff:
        raise store.FolderError(f"{out} holds the suite {suite.name!r} with other parts "
                                f"(differs in {', '.join(diff)}); give a new --out")
    for p in suite.parts:
        sub = out / p.name
        if store.check_out_folder(sub) == "campaign":
            store.ResultStore(sub, p.spec).check_resume()
    return "suite"


def _write_json(path: Path, data) -> None:
    from .output import json_safe
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(json_safe(data), indent=1) + "\n")
    os.replace(tmp, path)


@dataclass
class SuiteResult:
    suite: Suite
    parts: dict          # part name -> sim.campaign.Result
    rows: list[dict]     # every part's rows, with "part"
    folder: Path | None
    summary: dict

    @property
    def flown(self) -> int:
        return sum(r.flown for r in self.parts.values())


def run(suite: Suite, out: Path, *, workers: int | None = None, scheduler: str | None = None,
        security=None, timeout: float | None = None, connect_timeout: float | None = None,
        progress: bool = True, report: bool = True, client=None, command: str = "",
        flight_fn=None) -> SuiteResult:
    """Fly every part (what ``out`` does not hold yet) on one cluster and write
    the suite's folder (see the module docstring)."""
    from . import campaign, runfolder
    out = Path(out)
    check_out(out, suite)
    kw: dict[str, Any] = {}
    if timeout is not None:
        kw["timeout"] = timeout
    cl = None
    if client is None:
        ckw = {} if connect_timeout is None else {"connect_timeout": connect_timeout}
        cl = campaign.connect(workers=workers, scheduler=scheduler, security=security, **ckw)
        client = cl.client
    results: dict[str, Any] = {}
    try:
        out.mkdir(parents=True, exist_ok=True)
        _write_json(out / runfolder.MARKER,
                    {"format": runfolder.MARKER_FORMAT, "command": "campaign",
                     "entries": list(ENTRIES) + [p.name for p in suite.parts]})
        _write_json(out / "suite.json", {"mrpquad": "suite", "name": suite.name,
                                          "identity": suite.identity(),
                                          "suite": suite.as_dict(), "command": command})
        for p in suite.parts:
            results[p.name] = campaign.run(p.spec, out / p.name, client=client,
                                           progress=progress, report=report, command=command,
                                           flight_fn=flight_fn, **kw)
    finally:
        if cl is not None:
            cl.close()
    rows = [{"part": name, **r} for name, res in results.items() for r in res.rows]
    _write_results(out, rows)
    summary = summarize(suite, rows)
    names = write_figures(suite, rows, out / "figures") if report else []
    summary["figures"] = names
    summary["command"] = command
    summary["parts_wall_s"] = {k: r.wall_s for k, r in results.items()}
    summary["flights_per_s"] = {k: r.flights_per_s for k, r in results.items()}
    _write_json(out / "summary.json", summary)
    (out / "report.md").write_text(render(suite, summary, names))
    return SuiteResult(suite, results, rows, out, summary)


def _write_results(out: Path, rows: list[dict]) -> None:
    """Every part's rows in one Parquet file (the union of the parts' columns)."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    cols: list[str] = []
    for r in rows:
        cols += [c for c in r if c not in cols]
    table = pa.Table.from_pydict({c: [r.get(c) for r in rows] for c in cols})
    tmp = out / ".results.parquet.tmp"
    pq.write_table(table, tmp)
    os.replace(tmp, out / "results.parquet")


# --------------------------------------------------------------------------- figures of merit
def _col(rows, name) -> np.ndarray:
    return np.array([np.nan if r.get(name) is None else float(r[name]) for r in rows])


def _fin(x: np.ndarray) -> np.ndarray:
    return x[np.isfinite(x)]


def _med(x) -> float:
    x = _fin(x)
    return float(np.median(x)) if x.size else math.nan


def stats(rows: list[dict]) -> dict:
    """The one table's figures of a group of flights: success with its 95 %
    Wilson interval; the height lost (median, worst); the time to upright
    (median over the flights that got upright, and how many did); the tracking
    RMS after the transient (median over the flights that flew past it); the
    saturation share (mean over the flights: the share of samples with a motor
    at 0 or at its maximum)."""
    n = len(rows)
    k = sum(bool(r["success"]) for r in rows)
    lo, hi = wilson(k, n)
    h = _fin(_col(rows, "height_lost"))
    up = _col(rows, "upright_time")
    sat = _fin(_col(rows, "saturation_fraction"))
    return {"flights": n, "successes": k, "success_rate": k / n if n else math.nan,
            "wilson95": [lo, hi], "height_lost_median": _med(h),
            "height_lost_max": float(h.max()) if h.size else math.nan,
            "upright_time_median": _med(up), "upright_flights": int(np.isfinite(up).sum()),
            "tracking_rms_median": _med(_col(rows, "tracking_rms")),
            "saturation_share": float(sat.mean()) if sat.size else math.nan,
            "diverged": sum(r["failure"] == "diverged" for r in rows),
            "failures": _failures(rows)}


def _failures(rows) -> dict:
    out: dict[str, int] = {}
    for r in rows:
        if not r["success"]:
            out[r["failure"]] = out.get(r["failure"], 0) + 1
    return dict(sorted(out.items(), key=lambda kv: -kv[1]))


def _labels(suite: Suite) -> list[str]:
    return [v.label or f"variant {i}" for i, v in enumerate(suite.variants)]


def summarize(suite: Suite, rows: list[dict]) -> dict:
    """``summary.json``: the figures per part and variant, and per variant over
    every part (``"all parts"``)."""
    labels = _labels(suite)
    parts: dict[str, dict] = {}
    for p in [q.name for q in suite.parts] + ["all parts"]:
        pr = rows if p == "all parts" else [r for r in rows if r["part"] == p]
        parts[p] = {labels[i]: stats([r for r in pr if r["variant"] == i])
                    for i in range(len(labels))}
    variants = []
    for i, v in enumerate(suite.variants):
        values = suite.parts[0].spec.flight(i).scenario.params
        variants.append({"label": labels[i], **{k: v for k, v in v.values.items()},
                         "controller_variant": int(values.get("controller_variant", 0))})
    return {"mrpquad": "suite", "suite": suite.as_dict(), "flights": len(rows),
            "variants": variants, "parts": parts}


def render(suite: Suite, data: dict, figures: list[str]) -> str:
    L = [f"# Suite `{suite.name}`", ""]
    if suite.description:
        L += [suite.description, ""]
    L += [f"{data['flights']} flights: {suite.n} draws in each of {len(suite.parts)} parts, "
          f"each draw flown by every one of {len(suite.variants)} variants (the same starts, "
          f"winds and sensor noise). Success: at the end within the tolerance of the "
          f"reference, upright (tilt below 5 deg of what the reference needs) and steady "
          f"(|omega| < 1 rad/s).", "", "## Parts", ""]
    for p in suite.parts:
        d = p.spec.as_dict()
        sets = ", ".join(f"`{k} = {v}`" for k, v in d["set"].items()) or "nothing"
        drawn = "; ".join(_dist_text(x) for x in d["draw"]) or "nothing"
        fixed = f" (the first {len(d['fixed'])} draws fixed)" if d["fixed"] else ""
        transient = min(d.get("transient", p.spec.base.transient), d["duration"])
        L.append(f"* `{p.name}`: {p.spec.description}. Base scenario `{p.spec.scenario}`, "
                 f"{d['duration']:g} s at {d['rate']:g} Hz, tolerance {d['tolerance']:g} m, "
                 f"tracking RMS after {transient:g} s, "
                 f"{'sensors and MRP-EKF' if d['estimator'] else 'true attitude'}; set: "
                 f"{sets}; drawn: {drawn}{fixed}; its own report: "
                 f"[{p.name}/report.md]({p.name}/report.md).")
    L += ["", "## The comparison", "",
          "Per part and variant, and per variant over every part. Success rate with its "
          "95 % Wilson score interval; height lost = start height minus the lowest height "
          f"(median / worst; a diverged flight stops {DIVERGENCE_DISTANCE:g} m from the "
          "reference); upright at = the first time tilt < 5 deg and |omega| < 1 rad/s "
          "(median over the flights that got upright, and how many did); tracking RMS = the "
          "position error's RMS after the transient (median); saturation = the mean share of "
          "controller samples with a motor at 0 or at r m g / 4.", "",
          "| part | variant | flights | success (95 % Wilson) | height lost median / worst "
          "| upright at (flights) | tracking RMS | saturation | failures |",
          "|---|---|---|---|---|---|---|---|---|"]
    for part, by_variant in data["parts"].items():
        for label, s in by_variant.items():
            lo, hi = s["wilson95"]
            rate = (f"{100 * s['success_rate']:.1f} % [{_f(100 * lo, '.1f')}, "
                    f"{_f(100 * hi, '.1f')}]" if s["flights"] else "-")
            fails = ", ".join(f"{k} {c}" for k, c in s["failures"].items()) or "-"
            L.append(f"| {part} | {label} | {s['flights']} | {rate} | "
                     f"{_f(s['height_lost_median'])} / {_f(s['height_lost_max'])} m | "
                     f"{_f(s['upright_time_median'])} s ({s['upright_flights']}) | "
                     f"{_f(s['tracking_rms_median'])} m | "
                     f"{_f(100 * s['saturation_share'], '.1f')} % | {fails} |")
    L += figures_section(figures)
    L += ["## Reading the results", "", "```python", "import pandas as pd",
          "df = pd.read_parquet(\"results.parquet\")   # every part, the column `part` first",
          "df.groupby([\"part\", \"variant_label\"]).success.mean()", "```", ""]
    return "\n".join(L)


# --------------------------------------------------------------------------- figures
def _grid(spec: CampaignSpec):
    """The first grid of a part's draws: ``(key, columns, values)``, or None."""
    for d in spec.draws:
        if d.kind == "grid":
            return d.target.key, list(d.target.names), [np.asarray(v, float).reshape(-1)
                                                        for v in d.args["values"]]
    return None


def write_figures(suite: Suite, rows: list[dict], folder: Path) -> list[str]:
    """The figures overlaying the variants; returns their file names."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder.mkdir(parents=True, exist_ok=True)
    if not rows:
        return []
    names = [_success(plt, suite, rows, folder / "success.png"),
             _cdfs(plt, suite, rows, "height_lost", "height lost [m]",
                   folder / "height_lost_cdf.png"),
             _cdfs(plt, suite, rows, "tracking_rms", "tracking RMS after the transient [m]",
                   folder / "tracking_rms_cdf.png")]
    for p in suite.parts:
        g = _grid(p.spec)
        if g is not None:
            names.append(_sweep(plt, suite, p, g, [r for r in rows if r["part"] == p.name],
                                folder / f"sweep_{p.name}.png"))
    plt.close("all")
    return names


def _colors(n):
    import matplotlib
    cmap = matplotlib.colormaps["tab10"]
    return [cmap(i % 10) for i in range(n)]


def _success(plt, suite, rows, path) -> str:
    """Success rate per part, one bar per variant, with the Wilson interval."""
    labels = _labels(suite)
    parts = [p.name for p in suite.parts]
    colors = _colors(len(labels))
    fig, ax = plt.subplots(figsize=(max(7.0, 1.6 * len(parts) * len(labels) / 3), 4.4))
    width = 0.8 / len(labels)
    for i, lab in enumerate(labels):
        rates, errs = [], [[], []]
        for p in parts:
            rr = [r for r in rows if r["part"] == p and r["variant"] == i]
            k, n = sum(bool(r["success"]) for r in rr), len(rr)
            lo, hi = wilson(k, n)
            rate = k / n if n else math.nan
            rates.append(100 * rate)
            errs[0].append(100 * max(rate - lo, 0.0) if n else 0.0)   # rounding at 0 and 1
            errs[1].append(100 * max(hi - rate, 0.0) if n else 0.0)
        x = np.arange(len(parts)) + (i - (len(labels) - 1) / 2) * width
        ax.bar(x, rates, width, yerr=errs, capsize=2, color=colors[i], label=lab)
    ax.set_xticks(np.arange(len(parts)), parts)
    ax.set_ylabel("success [%] (95 % Wilson interval)")
    ax.set_ylim(0, 105)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1),
              ncol=min(3, len(labels)))
    ax.set_title(f"suite {suite.name}: success per part ({suite.n} draws each, "
                 f"z = {Z95:.2f})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def _cdfs(plt, suite, rows, column, xlabel, path) -> str:
    """One panel per part: the CDF of ``column`` per variant (log axis; zeros
    at its left end, NaN left out)."""
    labels = _labels(suite)
    colors = _colors(len(labels))
    parts = [p.name for p in suite.parts]
    ncol = min(3, len(parts))
    nrow = math.ceil(len(parts) / ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(4.6 * ncol, 3.6 * nrow + 0.8), squeeze=False)
    floor = 1e-4
    for ax, p in zip(axs.flat, parts):
        top = 1.0
        for i, lab in enumerate(labels):
            x = _fin(_col([r for r in rows if r["part"] == p and r["variant"] == i], column))
            if not x.size:
                continue
            x = np.sort(np.maximum(x, floor))
            top = max(top, float(x[-1]))
            ax.step(x, np.arange(1, x.size + 1) / x.size, where="post", color=colors[i],
                    label=lab)
        ax.set_xscale("log")
        ax.set_xlim(0.7 * floor, 1.5 * top)   # whole decades: readable ticks
        ax.set_title(p, fontsize=9)
        ax.set_xlabel(f"{xlabel} (below {floor:g}: at {floor:g})", fontsize=8)
        ax.set_ylabel("share of flights", fontsize=8)
        ax.grid(alpha=0.3)
    for ax in list(axs.flat)[len(parts):]:
        ax.set_visible(False)
    handles, labs = axs.flat[0].get_legend_handles_labels()
    fig.legend(handles, labs, loc="lower center", ncol=min(3, len(labels)), fontsize=7)
    fig.tight_layout(rect=(0, 0.12 if nrow == 1 else 0.07, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def _sweep(plt, suite, part, grid, rows, path) -> str:
    """A part with a grid: success and the median tracking RMS per grid point
    (its norm over the first point's: x1, x2, ...) per variant."""
    key, cols, values = grid
    labels = _labels(suite)
    colors = _colors(len(labels))
    ref = float(np.linalg.norm(values[0])) or 1.0
    scale = [float(np.linalg.norm(v)) / ref for v in values]
    point = np.array([np.linalg.norm([r.get(c, np.nan) for c in cols]) / ref for r in rows])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, lab in enumerate(labels):
        ys, lo_, hi_, trk = [], [], [], []
        for s in scale:
            rr = [r for r, x in zip(rows, point) if r["variant"] == i and abs(x - s) < 1e-9]
            k, n = sum(bool(r["success"]) for r in rr), len(rr)
            lo, hi = wilson(k, n)
            ys.append(100 * k / n if n else math.nan)
            lo_.append(100 * lo)
            hi_.append(100 * hi)
            trk.append(_med(_col(rr, "tracking_rms")))
        # side by side about each point, so that equal rates stay apart
        x = np.asarray(scale) + 0.05 * (i - (len(labels) - 1) / 2)
        ys_ = np.asarray(ys)
        a1.errorbar(x, ys_, yerr=[np.maximum(ys_ - lo_, 0), np.maximum(np.asarray(hi_) - ys_, 0)],
                    fmt="o-", color=colors[i], label=lab, capsize=2, ms=4, lw=1)
        a2.plot(scale, trk, "o-", color=colors[i], label=lab, ms=4, lw=1)
    a1.set_ylabel("success [%] (95 % Wilson interval)")
    a1.set_ylim(-3, 103)
    a2.set_ylabel("median tracking RMS [m]")
    a2.set_yscale("log")
    for a in (a1, a2):
        a.set_xlabel(f"|{key}| over its first value")
        a.grid(alpha=0.3)
    a1.legend(fontsize=7)
    fig.suptitle(f"part {part.name}: {part.spec.description}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name
