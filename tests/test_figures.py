"""The figures of a run, looked at by what they draw: the paper's order, a unit
on every axis, the flight apart from its no-recovery twin, the recovery apart
from the rest, the motor limit, the recovery figure, the disturbance error, the
shadow switch, and the campaign's success map (legend, overlapping starts)."""
from __future__ import annotations

from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from mrpquad.codegen import ensure_built  # noqa: E402
from mrpquad.model.plant import max_motor_thrust  # noqa: E402
from mrpquad.sim import flight, plots, report, robustness, scenarios  # noqa: E402


@pytest.fixture(scope="module")
def logs():
    ensure_built()
    sc = scenarios.get("paper")
    log = flight.fly(sc, duration=6.0)
    twin = flight.fly(sc, duration=6.0, overrides={"use_recovery": 0})
    return log, twin


def _lines(ax):
    return [ln for ln in ax.get_lines()]


def test_every_figure_in_the_papers_order(logs, tmp_path):
    log, twin = logs
    names = plots.write_all(log, tmp_path / "f", twin)
    assert names == list(plots.ORDER)
    assert set(report.CAPTIONS) == set(plots.ORDER)
    alone = plots.write_all(log, tmp_path / "g")
    assert alone == [n for n in plots.ORDER
                     if n not in ("path3d_no_recovery.png", "recovery_comparison.png")]


def _figures(log, twin):
    return {"path3d": plots.fig_path3d(log), "path3d_no_recovery":
            plots.fig_path3d_no_recovery(twin), "position": plots.fig_position(log),
            "recovery_comparison": plots.fig_recovery_comparison(log, twin),
            "mrp": plots.fig_mrp(log), "disturbances": plots.fig_disturbances(log),
            "thrust": plots.fig_thrust(log), "torques": plots.fig_torques(log),
            "motors": plots.fig_motors(log), "recovery": plots.fig_recovery(log),
            "ekf": plots.fig_ekf(log)}


def test_every_axis_has_its_unit(logs):
    log, twin = logs
    for name, fig in _figures(log, twin).items():
        for ax in fig.axes:
            labels = [ax.get_xlabel(), ax.get_ylabel()]
            if hasattr(ax, "get_zlabel"):
                labels.append(ax.get_zlabel())
            for lab in labels:
                if lab:   # shared x axes label only the bottom panel
                    assert "[" in lab and "]" in lab, (name, lab)
            assert ax.get_ylabel(), (name, "no y label")
        plt.close(fig)


def test_path3d_is_the_flight_alone_and_the_twin_has_its_own(logs):
    log, twin = logs
    fig = plots.fig_path3d(log)
    ax = fig.axes[0]
    assert [ln.get_label() for ln in ax.get_lines()] == ["reference", "paper"]
    x = np.concatenate([ln.get_data_3d()[0] for ln in ax.get_lines()])
    assert x.min() > -5 and x.max() < 15   # the figure-8's scale, not the twin's
    plt.close(fig)
    fig = plots.fig_path3d_no_recovery(twin)
    assert [ln.get_label() for ln in fig.axes[0].get_lines()] == ["reference",
                                                                 "without recovery"]
    assert "Fig 6" in fig.axes[0].get_title()
    plt.close(fig)


@pytest.mark.parametrize("maker, scale", [(plots.fig_thrust, "linear"),
                                          (plots.fig_torques, "symlog"),
                                          (plots.fig_motors, "symlog")])
def test_recovery_apart_from_the_rest(logs, maker, scale):
    log, _ = logs
    fig = maker(log)
    rec, rest = fig.axes
    for ln in _lines(rec):
        t = np.asarray(ln.get_xdata(), float)
        if t.size > 2:
            assert t.max() <= plots.RECOVERY_WINDOW + 1e-9
    data = [ln for ln in _lines(rest) if np.asarray(ln.get_xdata()).size > 2]
    assert data and all(np.min(ln.get_xdata()) >= plots.RECOVERY_WINDOW for ln in data)
    # the paper's unlimited motors spike to 20 times what a motor gives (the net
    # thrust only to about the four motors' sum): a symlog scale where they do
    assert rec.get_yscale() == scale and rest.get_yscale() == "linear"
    plt.close(fig)


def test_motor_limit_drawn_also_when_limits_are_off(logs):
    log, _ = logs
    assert log.values["use_motor_limits"] == 0
    F_lim = max_motor_thrust(SimpleNamespace(**log.values))
    fig = plots.fig_motors(log)
    for ax in fig.axes:
        flat = [ln for ln in _lines(ax) if np.allclose(ln.get_ydata(), F_lim)]
        assert flat and "not applied" in flat[0].get_label()
    plt.close(fig)


def test_recovery_figure(logs):
    log, _ = logs
    fig = plots.fig_recovery(log)
    assert len(fig.axes) == 4
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert ylabels[0].startswith("tilt phi [deg]") and ylabels[1] == "|omega| [rad/s]"
    assert ylabels[2] == "height z [m]" and ylabels[3].startswith("motor thrust [N]")
    t_h = plots._handover(log)
    ts, rec = log.controller_samples(["recovery"])
    assert t_h == pytest.approx(ts[np.flatnonzero(rec[:, 0] < 0.5)[0]])
    for ax in fig.axes:
        v = [ln for ln in _lines(ax) if np.ptp(ln.get_xdata()) == 0 and
             np.asarray(ln.get_xdata()).size == 2]
        assert any(abs(ln.get_xdata()[0] - t_h) < 1e-12 for ln in v), "hand-over not marked"
        assert ax.get_xlim()[1] <= plots.RECOVERY_WINDOW * 1.06
    motors = [ln.get_label() for ln in _lines(fig.axes[3])]
    assert {"F_1", "F_2", "F_3", "F_4"} <= set(motors)
    plt.close(fig)


def test_disturbance_figure_draws_the_estimation_error(logs):
    log, _ = logs
    fig = plots.fig_disturbances(log)
    assert len(fig.axes) == 4
    err = {ln.get_label(): ln for ln in _lines(fig.axes[2])}
    ln = err["d_hat_x - d_x"]
    ts, d_hat = log.controller_samples(["d_hat_x"])
    d = log.column("d_x")             # the true value at each sample's time (its row)
    np.testing.assert_allclose(ln.get_ydata(), d_hat[:, 0] - d, rtol=0, atol=1e-15)
    styles = {ln.get_label(): (ln.get_linestyle(), ln.get_linewidth())
              for ln in _lines(fig.axes[0])}
    assert styles["d_x true"] != styles["d_hat_x estimate"]   # distinguishable
    plt.close(fig)


def test_mrp_figure_marks_the_shadow_switch(logs):
    log, _ = logs
    fig = plots.fig_mrp(log)
    t = log.column("t")
    s2 = log.column("sigma_2")
    t_switch = t[1:][np.abs(np.diff(s2)) > 0.5][0]     # the paper's start: at once
    marks = [ln for ax in fig.axes for ln in _lines(ax)
             if ln.get_label() == "shadow-set switch" or
             (np.asarray(ln.get_xdata()).size == 2 and np.ptp(ln.get_xdata()) == 0)]
    assert any(abs(ln.get_xdata()[0] - t_switch) < 1e-12 for ln in marks)
    zoom = fig.axes[1]
    assert zoom.get_xlim()[1] <= 1.06                  # the first second, zoomed
    assert any("switch at t" in tx.get_text() for ax in fig.axes for tx in ax.texts)
    plt.close(fig)


def test_success_map_legend_off_the_data_and_overlaps_marked(tmp_path):
    """The campaign's success map (``mrpquad robustness`` is the campaign so3): the
    six special starts flown (briefly), the legend below the panels, the starts
    that fall on one point ringed with their count."""
    from mrpquad.sim import campaign, campaign_report, spec
    s = spec.with_overrides(spec.load("so3"), n=6, duration=0.2,
                            sets={"controller_variant": [1.0]})
    rows = [campaign.fly_one(s, fid, 60.0) for fid in range(6)]
    assert [r["label"] for r in rows] == [lab for _, _, lab in robustness.special_starts()]
    captured = {}
    orig = plt.Figure.savefig

    def keep(fig, *a, **k):
        captured["fig"] = fig
        return orig(fig, *a, **k)
    plt.Figure.savefig = keep
    try:
        campaign_report._success_map(plt, s, rows, tmp_path / "s.png")
    finally:
        plt.Figure.savefig = orig
    fig = captured["fig"]
    assert fig.legends and all(ax.get_legend() is None for ax in fig.axes)
    ok = sum(r["success"] for r in rows[:3])
    notes = [tx.get_text() for tx in fig.axes[0].texts]
    # inverted at rest about x, y and the diagonal; the two inverted 2 pi rad/s spins
    assert sorted(notes) == sorted([f"3 starts ({ok} ok)",
                                    f"2 starts ({rows[4]['success'] + rows[5]['success']} ok)"])
    assert (tmp_path / "s.png").stat().st_size > 10_000


def test_every_figure_can_be_redrawn_from_the_run_folder(tmp_path):
    """trajectory.csv (with the EKF's standard deviations) and summary.json are all
    a figure needs: redrawn from the folder, each figure draws the same data (to
    the 10 digits of the CSV)."""
    import mrpquad
    run = mrpquad.fly_to("limited", tmp_path / "run", duration=3.0, plots=False)
    back = run.flight_log()
    log = flight.fly(scenarios.get("limited"), duration=3.0)
    assert plots.write_all(back, tmp_path / "again") == plots.write_all(log, tmp_path / "f")
    for maker in (plots.fig_motors, plots.fig_recovery, plots.fig_ekf, plots.fig_mrp,
                  plots.fig_disturbances):
        a, b = maker(log), maker(back)
        for ax_a, ax_b in zip(a.axes, b.axes):
            for la, lb in zip(ax_a.get_lines(), ax_b.get_lines()):
                np.testing.assert_allclose(lb.get_xdata(), la.get_xdata(), rtol=1e-9,
                                           atol=1e-12)
                # 10 digits of O(1) columns; a difference of two (an error) keeps 1e-10
                np.testing.assert_allclose(lb.get_ydata(), la.get_ydata(), rtol=1e-8,
                                           atol=1e-9)
        plt.close(a)
        plt.close(b)
