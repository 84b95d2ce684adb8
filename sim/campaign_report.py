"""A campaign's ``summary.json``, ``report.md`` and ``figures/``.

``summary.json``: the spec, the success rate with its 95 % Wilson score
interval (overall and per variant), the distribution of the height lost, the
failures by category, the worst flights, the sessions (wall time, flights per
second, cluster) and the versions (:func:`sim.provenance.versions`; the
workers' when they differ).  Figures: the success map over the initial tilt
and spin (and the spin about body z), the CDF of the height lost, the worst
starts, one sensitivity plot per varied parameter.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .outcome import CATEGORIES

#: the 97.5 % quantile of the standard normal (two-sided 95 %)
Z95 = 1.959963984540054
#: flights in the tables of worst starts
N_WORST = 10


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a proportion ``k / n`` (NaN for ``n = 0``)."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    d = 1.0 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z / d * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    # at k = 0 (k = n) the bound is exactly 0 (1): c - h (c + h) only to rounding
    return (0.0 if k == 0 else max(0.0, c - h)), (1.0 if k == n else min(1.0, c + h))


def _col(rows, name) -> np.ndarray:
    return np.array([np.nan if r.get(name) is None else float(r[name]) for r in rows])


def _stats(rows: list[dict]) -> dict:
    n = len(rows)
    ok = [r for r in rows if r["success"]]
    k = len(ok)
    lo, hi = wilson(k, n)
    h = _col(rows, "height_lost")
    hf = h[np.isfinite(h)]
    h_ok = _col(ok, "height_lost")
    up = _col(ok, "upright_time")
    st = _col(ok, "settling_time")

    def q(x, p):
        x = x[np.isfinite(x)]
        return float(np.quantile(x, p)) if x.size else math.nan

    def mx(x):
        x = x[np.isfinite(x)]
        return float(x.max()) if x.size else math.nan
    return {
        "flights": n, "successes": k, "failures": n - k,
        "success_rate": k / n if n else math.nan, "wilson95": [lo, hi],
        "any_nan": any(bool(r["nan"]) for r in rows),
        "height_lost": {"median": q(hf, 0.5), "p90": q(hf, 0.9), "p99": q(hf, 0.99),
                        "max": mx(hf), "max_among_successes": mx(h_ok)},
        "upright_time": {"median": q(up, 0.5), "max": mx(up)},
        "settling_time": {"median": q(st, 0.5), "max": mx(st)},
        "saturation_fraction_mean": float(np.nanmean(_col(rows, "saturation_fraction")))
        if n and np.isfinite(_col(rows, "saturation_fraction")).any() else math.nan,
    }


def varied(spec) -> list[tuple[str, list[str]]]:
    """The drawn parameters and scenario arguments: ``(name, columns)`` (a
    vector's columns are plotted as its norm)."""
    out = []
    for d in spec.draws:
        if d.target.kind in ("param", "reference", "disturbance"):
            out.append((d.target.key, list(d.target.names)))
    return out


def summarize(spec, rows: list[dict]) -> dict:
    """The figures of ``summary.json`` (without the sessions and versions)."""
    by_cat: dict[str, dict] = {}
    for r in rows:
        if r["success"]:
            continue
        c = by_cat.setdefault(r["failure"], {"count": 0, "meaning": CATEGORIES.get(
            r["failure"], ""), "example": r["reason"], "example_flight": r["flight"]})
        c["count"] += 1
    h = _col(rows, "height_lost")
    order = sorted((i for i in range(len(rows)) if np.isfinite(h[i])), key=lambda i: -h[i])
    worst = [_brief(rows[i]) for i in order[:N_WORST]]
    variants = {}
    for vi, v in enumerate(spec.variants):
        vr = [r for r in rows if r["variant"] == vi]
        variants[v.label or ("all flights" if len(spec.variants) == 1 else f"variant {vi}")] = \
            _stats(vr)
    return {"campaign": spec.name, **_stats(rows), "variants": variants,
            "failures_by_category": dict(sorted(by_cat.items(), key=lambda kv: -kv[1]["count"])),
            "worst": worst,
            "failed_flights": [_brief(r) for r in rows if not r["success"]][:200]}


def _brief(r: dict) -> dict:
    keys = ("flight", "draw", "variant_label", "label", "success", "failure", "reason",
            "height_lost", "upright_time", "final_error", "tilt0_deg", "spin0", "spin0_z")
    return {k: r.get(k) for k in keys}


def write(result, store, figures: bool = True) -> dict:
    """``summary.json``, ``report.md`` and ``figures/`` of a finished (or
    interrupted) run; returns the summary."""
    from .output import json_safe
    folder = Path(store.folder)
    spec, rows = result.spec, result.rows
    marker = store.read_marker()
    from mrpquad.model import params as ptable
    # every parameter value the flights used, per variant (a drawn one: its first draw)
    parameters = {v.label or "all flights": ptable.resolved(spec.flight(i).scenario.params)
                  for i, v in enumerate(spec.variants)}
    data = {"mrpquad": "campaign", "spec": spec.as_dict(), **summarize(spec, rows),
            "parameters": parameters, "drawn": [d.target.key for d in spec.draws],
            "complete": len(rows) >= marker.get("n", spec.n) * len(spec.variants),
            "interrupted": result.interrupted,
            "this_session": {"flown": result.flown, "wall_s": result.wall_s,
                             "flights_per_s": result.flights_per_s, "cluster": result.where},
            "sessions": marker.get("sessions", []),
            "versions": marker["sessions"][-1]["versions"],
            "columns": [n for n, _ in store.columns]}
    names: list[str] = []
    if figures:
        names = write_figures(spec, rows, folder / "figures")
    data["figures"] = names
    data = json_safe(data)
    tmp = folder / ".summary.json.tmp"
    tmp.write_text(json.dumps(data, indent=1) + "\n")
    tmp.replace(folder / "summary.json")
    (folder / "report.md").write_text(render(spec, data, names))
    return data


# ------------------------------------------------------------------ report.md
def _f(x, fmt=".3g", unit="") -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x:{fmt}}{unit}"


def figures_section(figures: list[str]) -> list[str]:
    """The lines of a report's ``## Figures`` section (none without figures)."""
    lines = []
    if figures:
        lines += ["", "## Figures", ""]
        for name in figures:
            lines += [f"![{name}](figures/{name})", ""]
    return lines


def _pct(s: dict) -> str:
    lo, hi = s["wilson95"]
    return (f"{100 * s['success_rate']:.2f} % [{_f(100 * lo, '.2f')}, {_f(100 * hi, '.2f')}]"
            if s["flights"] else "-")


def render(spec, data: dict, figures: list[str]) -> str:
    L = [f"# Campaign `{spec.name}`", ""]
    if spec.description:
        L += [spec.description, ""]
    d = spec.as_dict()
    L += [f"Base scenario `{spec.scenario}`, {d['duration']:g} s at {d['rate']:g} Hz, "
          f"{'sensors and MRP-EKF in the loop' if spec.estimator else 'true attitude'}, "
          f"seed {spec.seed}; success: tilt below 5 deg and within {spec.tolerance:g} m of the "
          f"reference at the end. {data['flights']} flights"
          f" ({len(spec.variants)} variant{'s' if len(spec.variants) > 1 else ''})"
          + ("" if data["complete"] else " (incomplete: run the same command to resume)") + ".",
          ""]
    if spec.values:
        L += ["Set for every flight: " + ", ".join(
            f"`{k} = {_vfmt(v)}`" for k, v in d["set"].items()) + ".", ""]
    if spec.draws:
        L += ["Drawn per flight: " + "; ".join(_dist_text(x) for x in d["draw"]) + "."
              + (f" The first {len(spec.fixed)} draws are fixed starts (below)." if spec.fixed
                 else ""), ""]
    L += ["## Success", "",
          "| variant | flights | success (95 % Wilson interval) | height lost median / p99 / "
          "max | max among successes | upright median | settling max | saturation | NaN |",
          "|---|---|---|---|---|---|---|---|---|"]
    for label, s in data["variants"].items():
        h = s["height_lost"]
        sat = s["saturation_fraction_mean"]
        L.append(f"| {label or '-'} | {s['flights']} | {_pct(s)} | {_f(h['median'])} / "
                 f"{_f(h['p99'])} / {_f(h['max'])} m | {_f(h['max_among_successes'])} m | "
                 f"{_f(s['upright_time']['median'])} s | {_f(s['settling_time']['max'])} s | "
                 f"{_f(None if sat is None else 100 * sat, '.2f')} % | "
                 f"{'yes' if s['any_nan'] else 'no'} |")
    L += ["", "## Failure reasons", ""]
    if data["failures_by_category"]:
        L += ["| category | flights | meaning | example (flight) |", "|---|---|---|---|"]
        for cat, c in data["failures_by_category"].items():
            L.append(f"| {cat} | {c['count']} | {c['meaning']} | {c['example']} "
                     f"({c['example_flight']}) |")
    else:
        L.append("None: every flight succeeded.")
    L += ["", "## The worst starts (largest height lost)", "",
          "| flight | variant | start | tilt0 | spin | spin z | height lost | upright at | "
          "outcome |", "|---|---|---|---|---|---|---|---|---|"]
    for w in data["worst"]:
        L.append(f"| {w['flight']} | {w['variant_label'] or '-'} | {w['label']} | "
                 f"{_f(w['tilt0_deg'], '.1f')} deg | {_f(w['spin0'], '.2f')} rad/s | "
                 f"{_f(w['spin0_z'], '.2f')} rad/s | {_f(w['height_lost'])} m | "
                 f"{_f(w['upright_time'])} s | "
                 f"{'success' if w['success'] else w['reason']} |")
    L += figures_section(figures)
    s = data["this_session"]
    L += ["## Runs", "", f"This run: {s['flown']} flights in {_f(s['wall_s'], '.1f')} s "
          f"(the whole command), {_f(s['flights_per_s'], '.1f')} flights/s, on "
          f"{s['cluster']}. Sessions in this folder: {len(data['sessions'])}.", "",
          "Read the results with pandas (`pip install pandas`):", "", "```python",
          "import pandas as pd", "df = pd.read_parquet(\"results.parquet\")",
          "df.groupby(\"variant_label\").success.mean()", "```", ""]
    v = data["versions"]
    L += [f"Versions: mrpquad {v.get('mrpquad')} (commit {v.get('git_commit')}), CasADi "
          f"{v.get('casadi')}, fmpy {v.get('fmpy')}, NumPy {v.get('numpy')}, Python "
          f"{v.get('python')}, {v.get('platform')}.", ""]
    return "\n".join(L)


def _vfmt(v) -> str:
    if isinstance(v, list):
        return "[" + ", ".join(f"{x:g}" for x in v) + "]"
    return f"{v:g}"


def _dist_text(x: dict) -> str:
    a = {k: v for k, v in x.items() if k not in ("key", "dist")}
    args = ", ".join(f"{k} = {_vfmt(v) if not isinstance(v, dict) else _dist_text({'key': '', **v})}"
                     for k, v in a.items() if k != "values")
    if "values" in a:
        vals = a["values"]
        args = (args + ", " if args else "") + (f"{len(vals)} values" if len(vals) > 6 else
                                                 "values " + ", ".join(_vfmt(v) for v in vals))
    return f"`{x['key']}` {x['dist']}({args})".replace("`` ", "")


# ------------------------------------------------------------------ figures
def write_figures(spec, rows: list[dict], folder: Path) -> list[str]:
    """The figures; returns their file names."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder.mkdir(parents=True, exist_ok=True)
    names = []
    if not rows:
        return names
    names.append(_success_map(plt, spec, rows, folder / "success_map.png"))
    names.append(_cdf(plt, spec, rows, folder / "height_lost_cdf.png"))
    names.append(_worst(plt, spec, rows, folder / "worst_starts.png"))
    for key, cols in varied(spec):
        names.append(_sensitivity(plt, spec, rows, key, cols,
                                  folder / f"sensitivity_{key.replace('.', '_')}.png"))
    return names


def _variants(spec, rows):
    return [(v.label or spec.name, [r for r in rows if r["variant"] == i])
            for i, v in enumerate(spec.variants)]


def _success_map(plt, spec, rows, path) -> str:
    """Success over the initial tilt and spin, and the spin about body z; one
    row of panels per variant.  Starts that fall on one point (the special
    starts: inverted at rest about x, y and a diagonal are all at 180 deg, 0
    rad/s) are ringed with their count; the largest height losses are marked;
    the legend sits below the panels, off the data."""
    groups = [g for g in _variants(spec, rows) if g[1]]
    fig, axs = plt.subplots(len(groups), 2, figsize=(11, 4.4 * len(groups) + 0.6),
                            squeeze=False)
    handles = {}
    for row_axs, (label, rr) in zip(axs, groups):
        tilt, spin, spin_z = (_col(rr, c) for c in ("tilt0_deg", "spin0", "spin0_z"))
        ok = np.array([bool(r["success"]) for r in rr])
        h = _col(rr, "height_lost")
        worst = np.argsort(-np.where(np.isfinite(h), h, -np.inf))[:N_WORST]
        size = 6 if len(rr) > 2000 else 14
        for ax, y, ylab in ((row_axs[0], spin, "initial spin |omega| [rad/s]"),
                            (row_axs[1], spin_z, "initial |omega_3| (about body z) [rad/s]")):
            for mask, c, m, lab in ((ok, "tab:green", "o", "success"),
                                    (~ok, "tab:red", "x", "failure")):
                hd = ax.scatter(tilt[mask], y[mask], s=size if m == "o" else 1.6 * size,
                                c=c, marker=m, linewidths=1.0 if m == "x" else 0, zorder=2)
                handles.setdefault(lab, hd)
            hd = ax.scatter(tilt[worst], y[worst], s=90, marker="s", facecolors="none",
                            edgecolors="tab:purple", linewidths=1.0, zorder=3)
            handles.setdefault(f"the {len(worst)} largest height losses", hd)
            # starts drawn on top of each other: ring them and say how many
            key = np.round(np.column_stack([tilt, y]), 6)
            good = np.all(np.isfinite(key), axis=1)
            uniq, inv, count = np.unique(key[good], axis=0, return_inverse=True,
                                         return_counts=True)
            for j in np.flatnonzero(count > 1):
                members = np.flatnonzero(good)[inv.reshape(-1) == j]
                hd = ax.scatter([uniq[j, 0]], [uniq[j, 1]], s=180, facecolors="none",
                                edgecolors="k", linewidths=1.0, zorder=4)
                handles.setdefault("several starts at one point", hd)
                ax.annotate(f"{count[j]} starts ({int(ok[members].sum())} ok)",
                            (uniq[j, 0], uniq[j, 1]), xytext=(-8, 10),
                            textcoords="offset points", ha="right", fontsize=8)
            ax.set_xlabel("initial tilt [deg]")
            ax.set_ylabel(ylab)
            ax.set_xlim(-5, 190)
            ax.grid(alpha=0.3)
        n_ok = int(ok.sum())
        row_axs[0].set_title(f"{label}: {n_ok} of {len(rr)} succeed", fontsize=10, loc="left")
    fig.legend(list(handles.values()), list(handles), loc="lower center",
               ncol=len(handles), fontsize=9, frameon=False)
    fig.suptitle(f"campaign {spec.name}: success over the initial attitude and spin")
    fig.tight_layout(rect=(0, 0.6 / fig.get_figheight(), 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def _cdf(plt, spec, rows, path) -> str:
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for label, rr in _variants(spec, rows):
        h = _col(rr, "height_lost")
        h = np.sort(h[np.isfinite(h)])
        if not h.size:
            continue
        y = np.arange(1, h.size + 1) / h.size
        ax.step(np.maximum(h, 1e-3), y, where="post",
                label=f"{label}: median {np.median(h):.3g} m, max {h[-1]:.3g} m")
    ax.set_xscale("log")
    ax.set_xlabel("height lost [m] (log; below 1 mm shown at 1 mm)")
    ax.set_ylabel("share of flights")
    ax.set_ylim(0, 1.005)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title(f"campaign {spec.name}: CDF of the height lost")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def _worst(plt, spec, rows, path) -> str:
    h = _col(rows, "height_lost")
    idx = [i for i in np.argsort(-np.where(np.isfinite(h), h, -np.inf)) if np.isfinite(h[i])]
    idx = idx[:20][::-1]
    fig, ax = plt.subplots(figsize=(9, 0.32 * max(len(idx), 4) + 1.2))
    labels = []
    for i in idx:
        r = rows[i]
        v = f" {r['variant_label']}," if len(spec.variants) > 1 else ""
        labels.append(f"#{r['flight']}{v} tilt {r['tilt0_deg']:.0f} deg, spin "
                      f"{r['spin0']:.1f} (z {r['spin0_z']:.1f}) rad/s")
    colors = ["tab:green" if rows[i]["success"] else "tab:red" for i in idx]
    ax.barh(range(len(idx)), [h[i] for i in idx], color=colors)
    ax.set_yticks(range(len(idx)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.set_xlabel("height lost [m] (green: success, red: failure)")
    if idx and h[idx[-1]] > 50 * max(h[idx[0]], 1e-3):
        ax.set_xscale("log")
    ax.set_title(f"campaign {spec.name}: the {len(idx)} starts with the largest height lost")
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def _sensitivity(plt, spec, rows, key, cols, path) -> str:
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    x = np.linalg.norm(np.column_stack([_col(rows, c) for c in cols]), axis=1) \
        if len(cols) > 1 else _col(rows, cols[0])
    h = _col(rows, "height_lost")
    ok = np.array([bool(r["success"]) for r in rows])
    ax.scatter(x[ok], h[ok], s=8, c="tab:green", lw=0, label="success")
    ax.scatter(x[~ok], h[~ok], s=14, c="tab:red", lw=0, label="failure")
    ax.set_xlabel(f"{key}{' (norm)' if len(cols) > 1 else ''}")
    ax.set_ylabel("height lost [m]")
    if np.isfinite(h).any() and np.nanmax(h) > 50 * max(np.nanmedian(h), 1e-3):
        ax.set_yscale("symlog", linthresh=0.1)
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    good = np.isfinite(x)
    if good.sum() >= 2:
        edges = np.unique(np.quantile(x[good], np.linspace(0, 1, 11)))
        if edges.size >= 2:
            b = np.clip(np.searchsorted(edges, x[good], side="right") - 1, 0, edges.size - 2)
            rate = [ok[good][b == i].mean() if (b == i).any() else np.nan
                    for i in range(edges.size - 1)]
            mid = 0.5 * (edges[1:] + edges[:-1])
            ax2.plot(mid, rate, "k.-", label="success rate (deciles)")
    ax2.set_ylim(-0.02, 1.02)
    ax2.set_ylabel("success rate")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper left")
    ax.set_title(f"campaign {spec.name}: sensitivity to {key}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name
