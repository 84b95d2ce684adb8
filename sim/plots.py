"""Figures of a flight: the counterparts of the paper's Figs 5-18, the recovery
and the EKF error.

Each ``fig_*`` function draws one figure from a :class:`sim.flight.FlightLog`
and returns it; :func:`write_all` saves them as PNG files, in the paper's
order (:data:`ORDER`).  Every axis carries its unit.  Figures whose first
second is dominated by the recovery (net thrust, torques, motor thrusts) have a
panel for the recovery (the first :data:`RECOVERY_WINDOW` s) and one for the
rest, each with its own scale.  Controller outputs (``F_*``, ``tau_*``,
``d_hat_*``, ``sigma_c_*``, ``phi``, ``recovery``) are drawn at the time of the
controller sample they belong to (:meth:`sim.flight.FlightLog.controller_samples`).
"""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mrpquad.model import params as ptable  # noqa: E402
from mrpquad.model.plant import max_motor_thrust  # noqa: E402

from .ekf import mrp_error  # noqa: E402
from .flight import STD_NAMES  # noqa: E402

DPI = 110
#: the first seconds of a flight shown apart: the recovery and the hand-over
RECOVERY_WINDOW = 2.0
#: rows drawn per line outside the recovery window (a long flight is thinned)
MAX_POINTS = 20000
#: the figures, in the paper's order (Figs 5-18), then the project's own
ORDER = ("path3d.png", "path3d_no_recovery.png", "position.png", "recovery_comparison.png",
         "mrp.png", "disturbances.png", "thrust.png", "torques.png", "motors.png",
         "recovery.png", "ekf_error.png")
AXES = ("x", "y", "z")
COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red")


def controller_samples(log, names):
    """``(t, values)`` of controller outputs at their sample times (the one place
    that aligns them: :meth:`sim.flight.FlightLog.controller_samples`)."""
    return log.controller_samples(names)


def _thin(t, *ys, start: float | None = None):
    """Rows from ``start`` on, at most about :data:`MAX_POINTS` of them."""
    keep = np.ones(len(t), bool) if start is None else t >= start
    idx = np.flatnonzero(keep)
    step = max(1, len(idx) // MAX_POINTS)
    idx = idx[::step]
    return (t[idx],) + tuple(y[idx] for y in ys)


def _handover(log):
    """Time of the first controller sample after the recovery (None: no recovery ran)."""
    ts, rec = controller_samples(log, ["recovery"])
    on = rec[:, 0] > 0.5
    if not on.any():
        return None
    after = np.flatnonzero(~on & (np.arange(len(on)) > np.flatnonzero(on)[0]))
    return float(ts[after[0]]) if after.size else None


def _mark_handover(ax, log, label=True):
    t_h = _handover(log)
    if t_h is not None:
        ax.axvline(t_h, color="k", ls=":", lw=1,
                   label=f"hand-over to the nominal law ({t_h:.3f} s)" if label else None)
    return t_h


def _window(log) -> float | None:
    """End of the recovery panel, s (None when the flight is too short to split)."""
    t_end = float(log.column("t")[-1])
    return RECOVERY_WINDOW if t_end > 1.5 * RECOVERY_WINDOW else None


def _split(title: str, ylabel: str, log, height: float = 3.8):
    """A figure with a recovery panel and a rest-of-the-flight panel (or one)."""
    w = _window(log)
    if w is None:
        fig, ax = plt.subplots(figsize=(9, height))
        axs = [ax]
    else:
        fig, axs = plt.subplots(1, 2, figsize=(11, height),
                                gridspec_kw={"width_ratios": [1, 1.6]})
        axs[0].set_title(f"recovery: first {w:g} s", fontsize=9)
        axs[1].set_title(f"the rest: t >= {w:g} s (own scale)", fontsize=9)
    for ax in axs:
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    return fig, axs, w


def _legend_below(fig, axs, ncol: int = 6) -> None:
    """One legend for all panels, below them (off the data)."""
    seen = {}
    for ax in axs:
        for hnd, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, hnd)
    fig.legend(list(seen.values()), list(seen), loc="lower center", ncol=min(ncol, len(seen)),
               fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.1 if len(seen) <= ncol else 0.15, 1, 1))


def _draw_split(axs, w, t, ys, labels, colors=COLORS, linear: float | None = None, **kw):
    """Draw ``ys`` into the recovery and the rest panels.  ``linear``: the range
    a real vehicle gives (e.g. ``r m g / 4`` for a motor); when the recovery
    panel's data exceed it ten times (the paper's unlimited motors), that panel
    gets a symmetric-log scale, linear within ``+-linear``, so that both the
    spike and the normal range can be read."""
    for y, lab, c in zip(ys, labels, colors):
        if w is None:
            axs[0].plot(*_thin(t, y), lw=1, color=c, label=lab, **kw)
            continue
        first = t <= w
        axs[0].plot(t[first], y[first], lw=1, color=c, label=lab, **kw)
        axs[1].plot(*_thin(t, y, start=w), lw=1, color=c, label=lab, **kw)
    if linear:
        first = t <= (w if w is not None else np.inf)
        peak = max((np.nanmax(np.abs(y[first])) for y in ys if np.isfinite(y[first]).any()),
                   default=0.0)
        if peak > 10 * linear:
            _symlog(axs[0], linear, [y[first] for y in ys])


def _symlog(ax, linear: float, ys) -> None:
    """A symmetric-log y scale, linear within ``+-linear``, with the extremes noted."""
    lo = min(np.nanmin(y) for y in ys)
    hi = max(np.nanmax(y) for y in ys)
    ax.set_yscale("symlog", linthresh=linear, linscale=1.5)
    top = max(abs(lo), abs(hi))
    decades = [10.0 ** k for k in range(int(np.ceil(np.log10(linear * 1.5))),
                                        int(np.ceil(np.log10(top))) + 1)]
    ticks = sorted({0.0, linear, -linear, *decades, *(-d for d in decades)})
    y0, y1 = 1.3 * min(lo, -linear), 1.3 * max(hi, linear)
    ax.set_yticks([v for v in ticks if y0 <= v <= y1])
    ax.set_ylim(y0, y1)
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:.3g}"))
    ax.yaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_ylabel(f"{ax.get_ylabel()}\n(symlog: linear within +-{linear:.3g})")
    ax.text(0.98, 0.04, f"extremes {lo:.3g} .. {hi:.3g}", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=8,
            bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})


def fig_path3d(log, title="3-D path against the reference (Fig 5)", label=None):
    """Fig 5 (and, for the flight without recovery, Fig 6): the 3-D path."""
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(projection="3d")
    t = log.column("t")
    _, *pd = _thin(t, *log.columns(["p_d_x", "p_d_y", "p_d_z"]).T)
    _, *p = _thin(t, *log.columns(["p_x", "p_y", "p_z"]).T)
    ax.plot(*pd, "r--", lw=1, label="reference")
    ax.plot(*p, "b", lw=1, label=label or log.scenario.name)
    ax.scatter(p[0][0], p[1][0], p[2][0], color="k", s=15, label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    return fig


def fig_path3d_no_recovery(other):
    """Fig 6: the 3-D path of the flight without the recovery of Section VI."""
    return fig_path3d(other, "3-D path without the up-down recovery (Fig 6)",
                      label="without recovery")


def fig_position(log):
    """Figs 7-9: x, y, z against the reference, hand-over marked."""
    t = log.column("t")
    fig, axs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, a in zip(axs, AXES):
        ax.plot(*_thin(t, log.column(f"p_d_{a}")), "r--", lw=1, label="reference")
        ax.plot(*_thin(t, log.column(f"p_{a}")), "b", lw=1, label="actual")
        _mark_handover(ax, log, label=a == "x")
        ax.set_ylabel(f"{a} [m]")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=8, loc="best")
    axs[0].set_title("position against the reference (Figs 7-9)")
    axs[-1].set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def fig_recovery_comparison(log, other):
    """Figs 9 and 10: height with and without the up-down recovery."""
    fig, ax = plt.subplots(figsize=(8, 4))
    t = log.column("t")
    ax.plot(*_thin(t, log.column("p_d_z")), "r--", lw=1, label="reference")
    ax.plot(*_thin(t, log.column("p_z")), "b", lw=1, label="with recovery (Fig 9)")
    ax.plot(*_thin(other.column("t"), other.column("p_z")), color="tab:orange", lw=1,
            label="without recovery (Fig 10)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("z [m]")
    ax.set_title("height with and without the recovery of Section VI")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _switches(t, s):
    """Times where an MRP jumps (a switch to the shadow set, Eq 2), s."""
    jump = np.linalg.norm(np.diff(s, axis=0), axis=1) > 0.5
    return t[1:][jump]


def fig_mrp(log):
    """Figs 11-13: the MRPs, true, estimated and commanded; right: the first
    second, where the paper's start (on the switching surface |sigma| = 1)
    switches to the shadow set."""
    t = log.column("t")
    s = log.columns([f"sigma_{i}" for i in "123"])
    s_hat = log.columns([f"sigma_hat_{i}" for i in "123"])
    ts, s_c = controller_samples(log, [f"sigma_c_{i}" for i in "123"])
    sw = _switches(t, s)
    zoom = min(1.0, float(t[-1]))
    fig, axs = plt.subplots(3, 2, figsize=(11, 7.5), sharex="col",
                            gridspec_kw={"width_ratios": [1.6, 1]})
    for i in range(3):
        for ax, rng in ((axs[i, 0], None), (axs[i, 1], zoom)):
            sel = (lambda tt: tt <= rng) if rng else (lambda tt: np.ones(len(tt), bool))
            a, b = sel(t), sel(ts)
            ax.plot(*_thin(t[a], s[a, i]), "b", lw=1, label="true")
            ax.plot(*_thin(t[a], s_hat[a, i]), "g:", lw=1.2, label="EKF estimate")
            ax.plot(*_thin(ts[b], s_c[b, i]), "r--", lw=1, label="commanded")
            ax.set_ylabel(f"sigma_{i + 1} [1]")
            ax.grid(alpha=0.3)
            for k, tw in enumerate(sw[sw <= (rng or np.inf)]):
                ax.axvline(tw, color="m", lw=0.8, alpha=0.6,
                           label="shadow-set switch" if k == 0 else None)
    handles, labels = axs[0, 1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("Modified Rodrigues Parameters (Figs 11-13)")
    if sw.size and sw[0] <= zoom:
        axs[1, 1].annotate(f"switch at t = {sw[0]:.3f} s:\nsigma -> -sigma/|sigma|^2\n"
                           "(same attitude)", (sw[0], 0.0), xytext=(0.25, 0.5),
                           textcoords="axes fraction", fontsize=8,
                           arrowprops={"arrowstyle": "->", "lw": 0.8})
    axs[0, 0].set_title("the whole flight", fontsize=9)
    axs[0, 1].set_title(f"the first {zoom:g} s (the paper's start sits on |sigma| = 1)",
                        fontsize=9)
    axs[-1, 0].set_xlabel("t [s]")
    axs[-1, 1].set_xlabel("t [s]")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return fig


def fig_disturbances(log):
    """Figs 14-15: true (thick, light) and estimated (thin, dashed) disturbances
    and the estimation error (estimate - true)."""
    t = log.column("t")
    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    groups = [(0, [f"d_{a}" for a in AXES], [f"d_hat_{a}" for a in AXES], "force [N]"),
              (1, [f"tau_d_{i}" for i in "123"], [f"tau_d_hat_{i}" for i in "123"],
               "torque [N m]")]
    for row, true, est, unit in groups:
        ts, e = controller_samples(log, est)
        # the true disturbance at the sample times (a row's own time: the same rows)
        d = log.columns(true) if np.array_equal(ts, t) else \
            np.column_stack([np.interp(ts, t, log.column(n)) for n in true])
        for j, c in enumerate(COLORS[:3]):
            axs[row].plot(*_thin(t, log.column(true[j])), color=c, lw=3, alpha=0.35,
                          label=f"{true[j]} true")
            axs[row].plot(*_thin(ts, e[:, j]), color=c, lw=1, ls="--",
                          label=f"{est[j]} estimate")
            axs[row + 2].plot(*_thin(ts, e[:, j] - d[:, j]), color=c, lw=0.8,
                              label=f"{est[j]} - {true[j]}")
        axs[row].set_ylabel(unit)
        axs[row + 2].set_ylabel(f"error [{unit.split('[')[1]}")
        after = ts >= min(2.0, float(ts[-1]) / 2) if len(ts) else ts
        err = e - d
        if len(ts) and np.isfinite(err[after]).any():
            span = np.nanmax(np.abs(err[after]))
            if span > 0:
                axs[row + 2].set_ylim(-1.5 * span, 1.5 * span)
    axs[0].set_title("disturbances: true (thick, light) and estimated (dashed) (Figs 14-15)")
    axs[2].set_title("estimation error, estimate - true (scaled to t >= 2 s)", fontsize=9)
    for i, ax in enumerate(axs):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=3, loc="upper left" if i < 2 else "best")
    axs[-1].set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def fig_thrust(log):
    """Fig 16: net thrust."""
    ts, f = controller_samples(log, ["f_B"])
    fig, axs, w = _split("net thrust f_B (Fig 16)", "f_B [N]", log)
    v = SimpleNamespace(**log.values)
    _draw_split(axs, w, ts, [f[:, 0]], ["f_B"], linear=4 * max_motor_thrust(v))
    for ax in axs:
        ax.axhline(v.m * v.g, color="0.4", ls="--", lw=0.8, label="weight m g")
        ax.axhline(4 * max_motor_thrust(v), color="k", ls=":", lw=1,
                   label="four motors at r m g / 4")
    _mark_handover(axs[0], log)
    axs[0].legend(fontsize=7)
    return fig


def fig_torques(log):
    """Fig 17: applied torques, the recovery apart from the rest."""
    names = [f"tau_{i}" for i in "123"]
    ts, tau = controller_samples(log, names)
    fig, axs, w = _split("applied torques (Fig 17)", "torque [N m]", log)
    v = SimpleNamespace(**log.values)
    # the largest roll/pitch torque the motors give: two at r m g / 4 on a lever 2 d
    _draw_split(axs, w, ts, tau.T, names, linear=2 * v.d * max_motor_thrust(v))
    _mark_handover(axs[0], log)
    _legend_below(fig, axs)
    return fig


def fig_motors(log):
    """Fig 18: the four motor thrusts with the motor limit ``r m g / 4`` drawn
    (whether or not the FMU applies it), the recovery apart from the rest."""
    names = [f"F_{i}" for i in "1234"]
    ts, F = controller_samples(log, names)
    fig, axs, w = _split("motor thrusts (Fig 18)", "thrust [N]", log)
    F_lim = max_motor_thrust(SimpleNamespace(**log.values))
    _draw_split(axs, w, ts, F.T, names, linear=F_lim)
    applied = "applied" if log.values["use_motor_limits"] else "not applied: limits off"
    for ax in axs:
        ax.axhline(F_lim, color="darkred", ls="--", lw=1.2,
                   label=f"motor limit r m g / 4 = {F_lim:.2f} N ({applied})")
        ax.axhline(0.0, color="0.5", lw=0.8)
    _mark_handover(axs[0], log)
    _legend_below(fig, axs, ncol=4)
    return fig


def fig_recovery(log):
    """The recovery: tilt, body rate, height and the four motor thrusts over the
    first :data:`RECOVERY_WINDOW` s, with the hand-over to the nominal law."""
    w = min(RECOVERY_WINDOW, float(log.column("t")[-1]))
    t = log.column("t")
    a = t <= w
    ts, ctrl = controller_samples(log, ["phi", "F_1", "F_2", "F_3", "F_4"])
    b = ts <= w
    v = log.values
    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axs[0].plot(ts[b], ctrl[b, 0], "b", lw=1, label="tilt phi (Eq 65)")
    axs[0].axhline(v["cone_angle"], color="0.4", ls="--", lw=0.8,
                   label=f"cone angle {v['cone_angle']:g} deg")
    axs[0].set_ylabel("tilt phi [deg]")
    omega = np.linalg.norm(log.columns([f"omega_{i}" for i in "123"]), axis=1)
    axs[1].plot(t[a], omega[a], "b", lw=1, label="|omega|")
    axs[1].set_ylabel("|omega| [rad/s]")
    axs[2].plot(t[a], log.column("p_d_z")[a], "r--", lw=1, label="reference z")
    axs[2].plot(t[a], log.column("p_z")[a], "b", lw=1, label="z")
    axs[2].set_ylabel("height z [m]")
    for j in range(4):
        axs[3].plot(ts[b], ctrl[b, j + 1], color=COLORS[j], lw=1, label=f"F_{j + 1}")
    F_lim = max_motor_thrust(SimpleNamespace(**v))
    axs[3].axhline(F_lim, color="darkred", ls="--", lw=1.2,
                   label=f"r m g / 4 = {F_lim:.2f} N"
                         + ("" if v["use_motor_limits"] else " (limits off)"))
    axs[3].set_ylabel("motor thrust [N]")
    if len(ctrl[b]) and np.nanmax(np.abs(ctrl[b, 1:5])) > 10 * F_lim:
        _symlog(axs[3], F_lim, [ctrl[b, j] for j in range(1, 5)])
    axs[3].set_xlabel("t [s]")
    t_h = _handover(log)
    for i, ax in enumerate(axs):
        if t_h is not None and t_h <= w:
            ax.axvline(t_h, color="k", ls=":", lw=1,
                       label=f"hand-over ({t_h:.3f} s)" if i == 0 else None)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=2 if i == 3 else 1)
    what = ptable.CONTROLLER_VARIANTS[int(v["controller_variant"])][1]
    axs[0].set_title(f"the recovery ({what}): the first {w:g} s")
    fig.tight_layout()
    return fig


def fig_ekf(log):
    """EKF attitude error (in the filter's MRP chart) with its 3-sigma bounds."""
    t = log.column("t")
    e = mrp_error(log.columns([f"sigma_hat_{i}" for i in "123"]),
                  log.columns([f"sigma_{i}" for i in "123"]))
    std = log.columns(STD_NAMES[:3])
    fig, axs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    settled = t >= min(0.5, t[-1] / 2)  # scale to the filter after its start-up
    for i, ax in enumerate(axs):
        ax.plot(*_thin(t, e[:, i]), "b", lw=0.8, label="estimate - truth")
        ax.plot(*_thin(t, 3 * std[:, i]), "r--", lw=0.8, label="+-3 sigma (EKF)")
        ax.plot(*_thin(t, -3 * std[:, i]), "r--", lw=0.8)
        with np.errstate(invalid="ignore"):
            span = np.nanmax(np.abs(np.r_[e[settled, i], 3 * std[settled, i]])) \
                if np.isfinite(np.r_[e[settled, i], std[settled, i]]).any() else np.nan
        if np.isfinite(span) and span > 0:
            ax.set_ylim(-1.5 * span, 1.5 * span)
        ax.set_ylabel(f"d sigma_{i + 1} [1]")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=8)
    axs[0].set_title("MRP-EKF attitude error and its 3-sigma bounds (scaled to t >= 0.5 s)")
    axs[-1].set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def write_all(log, folder: Path, other=None) -> list[str]:
    """Save every figure into ``folder``; return the file names in :data:`ORDER`."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    makers = {
        "path3d.png": lambda: fig_path3d(log),
        "position.png": lambda: fig_position(log),
        "mrp.png": lambda: fig_mrp(log),
        "disturbances.png": lambda: fig_disturbances(log),
        "thrust.png": lambda: fig_thrust(log),
        "torques.png": lambda: fig_torques(log),
        "motors.png": lambda: fig_motors(log),
        "recovery.png": lambda: fig_recovery(log),
    }
    if np.isfinite(log.meas).any():
        makers["ekf_error.png"] = lambda: fig_ekf(log)
    if other is not None:
        makers["path3d_no_recovery.png"] = lambda: fig_path3d_no_recovery(other)
        makers["recovery_comparison.png"] = lambda: fig_recovery_comparison(log, other)
    names = [n for n in ORDER if n in makers]
    for name in names:
        fig = makers[name]()   # each figure lays itself out
        fig.savefig(folder / name, dpi=DPI)
        plt.close(fig)
    return names
