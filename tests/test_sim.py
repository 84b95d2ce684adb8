"""The co-simulation side: `mrpquad fly` end to end, its files, its bad inputs,
and the master loop's contract (names, clock, errors)."""
from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mrpquad.codegen import ensure_built, fmu_path
from mrpquad.model import closed_loop, plant
from mrpquad.sim import cli, flight, metrics, scenarios
from mrpquad.sim.cosim import CoSimulation

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module", autouse=True)
def built():
    ensure_built()


def _run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "mrpquad.sim.cli", *args], capture_output=True,
                          text=True, cwd=cwd or REPO, timeout=600)


# --------------------------------------------------------------- end to end
@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    """A 12 s `paper` flight through the CLI, with figures and the no-recovery twin."""
    out = tmp_path_factory.mktemp("runs") / "paper"
    r = _run_cli("fly", "--duration", "12", "--out", str(out))
    assert r.returncode == 0, r.stderr
    return out, r


def test_fly_writes_every_file(paper_run):
    out, r = paper_run
    for name in ("trajectory.csv", "summary.json", "report.md"):
        assert (out / name).is_file(), name
    figs = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert figs == sorted(["path3d.png", "path3d_no_recovery.png", "position.png", "mrp.png",
                           "disturbances.png", "thrust.png", "torques.png", "motors.png",
                           "recovery.png", "ekf_error.png", "recovery_comparison.png"])
    for f in figs:
        assert (out / "figures" / f).stat().st_size > 10_000  # a real plot, not empty
    report = (out / "report.md").read_text()
    for f in figs:
        assert f"figures/{f}" in report
    assert "| height_lost | m |" in report
    assert "wrote" in r.stdout
    # no staging folder left behind
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]


def test_csv_columns_match_design(paper_run):
    out, _ = paper_run
    with open(out / "trajectory.csv") as fh:
        header = next(csv.reader(fh))
    states = [s.name for s in plant.STATES]
    outputs = ["F_1", "F_2", "F_3", "F_4", "f_B", "tau_1", "tau_2", "tau_3", "d_hat_x",
               "d_hat_y", "d_hat_z", "tau_d_hat_1", "tau_d_hat_2", "tau_d_hat_3", "sigma_c_1",
               "sigma_c_2", "sigma_c_3", "phi", "recovery", "tau_act_1", "tau_act_2",
               "tau_act_3"]
    inputs = ([f"p_d_{a}" for a in "xyz"] + [f"v_d_{a}" for a in "xyz"]
              + [f"a_d_{a}" for a in "xyz"] + [f"j_d_{a}" for a in "xyz"]
              + [f"s_d_{a}" for a in "xyz"] + [f"sigma_hat_{i}" for i in "123"]
              + [f"omega_hat_{i}" for i in "123"] + ["d_x", "d_y", "d_z", "tau_d_1",
                                                     "tau_d_2", "tau_d_3"])
    meas = [f"sigma_meas_{i}" for i in "123"] + [f"omega_meas_{i}" for i in "123"]
    std = [f"sigma_hat_std_{i}" for i in "123"] + [f"omega_hat_std_{i}" for i in "123"]
    # the FMU contract (README), in this order
    assert header == ["t"] + states + outputs + inputs + meas + std
    data = np.genfromtxt(out / "trajectory.csv", delimiter=",", skip_header=1)
    assert data.shape == (12001, len(header))
    # t = k h exactly as written (10 significant digits)
    np.testing.assert_allclose(data[:, 0], np.arange(12001) * 1e-3, rtol=0, atol=1e-9)
    # the start state of the paper (Section VII)
    np.testing.assert_allclose(data[0, 1:13], [2, 2, 8, 0, 0, 0, 0, 1, 0, 0, 2 * math.pi, 0],
                               atol=1e-9)
    # gyro every step, attitude solution at 100 Hz (NaN in between)
    gyro = data[:, header.index("omega_meas_1")]
    att = data[:, header.index("sigma_meas_1")]
    assert np.isfinite(gyro).all()
    assert np.isfinite(att[::10]).all() and np.isnan(att[1::10]).all()
    # nothing else is NaN
    other = [i for i, h in enumerate(header) if not h.startswith("sigma_meas")]
    assert np.isfinite(data[:, other]).all()


def test_paper_recovers_and_no_recovery_loses_more(paper_run):
    out, _ = paper_run
    s = json.loads((out / "summary.json").read_text())
    m, c = s["metrics"], s["comparison"]["metrics"]
    assert s["scenario"]["name"] == "paper" and s["stopped"] is None
    assert s["parameters"]["use_recovery"] == 1 and s["parameters"]["use_motor_limits"] == 0
    assert s["parameters"]["attitude_source"] == 1  # the EKF estimate flies the vehicle
    assert m["height_lost"] < 1.0                    # the paper: about 0.5 m
    assert m["time_to_cone"] < 0.5
    assert m["tracking_rms"] < 0.05 and m["final_position_error"] < 0.05
    assert c["height_lost"] > 5 * m["height_lost"]   # Fig 10: far worse without recovery
    # the EKF is better than its raw attitude measurement
    assert m["ekf_attitude_rms_deg"] < 0.3 * m["measurement_attitude_rms_deg"]
    assert set(s["parameters"]) >= {"K_r", "Q_r", "alpha", "sensor_attitude_std"}


def test_metrics_against_hand_computation(paper_run):
    out, _ = paper_run
    s = json.loads((out / "summary.json").read_text())
    data = np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True)
    t = data["t"]
    after = t >= 10.0
    err = np.sqrt((data["p_x"] - data["p_d_x"]) ** 2 + (data["p_y"] - data["p_d_y"]) ** 2
                  + (data["p_z"] - data["p_d_z"]) ** 2)
    assert s["metrics"]["tracking_rms"] == pytest.approx(np.sqrt(np.mean(err[after] ** 2)),
                                                         rel=1e-6)
    assert s["metrics"]["height_lost"] == pytest.approx(8.0 - data["p_z"][t <= 10].min(),
                                                        abs=1e-8)
    # the first sample inside the cone: row k is the state and the sample at t_k
    phi = data["phi"]
    k = int(np.argmax(phi < 30.0))
    assert s["metrics"]["time_to_cone"] == pytest.approx(t[k], abs=1e-12)


# --------------------------------------------------------------- bad input
@pytest.mark.parametrize("args, message", [
    (["--scenario", "nope"], "invalid choice: 'nope'"),
    (["--set", "zz=1"], "unknown parameter 'zz'"),
    (["--set", "m=-1"], "m = -1.0 violates m > 0"),
    (["--set", "alpha=1"], "alpha = 1.0 violates alpha < 1"),
    (["--set", "use_recovery=0.5"], "use_recovery = 0.5 must be an integer"),
    (["--set", "K_r"], "--set takes NAME=VALUE"),
    (["--set", "K_r=abc"], "is not a number"),
    (["--duration", "-1"], "--duration = -1 violates duration > 0"),
    (["--rate", "0"], "--rate = 0 violates rate > 0"),
    (["--duration", "x"], "--duration = 'x' is not a number"),
])
def test_bad_input_exits_2_with_one_line(args, message, tmp_path, capsys):
    out = tmp_path / "run"
    code = cli.main(["fly", "--out", str(out), *args])
    err = capsys.readouterr().err
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1, err
    assert not out.exists() and list(tmp_path.iterdir()) == []  # nothing half-written


def test_unwritable_out_exits_2(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code = cli.main(["fly", "--duration", "0.01", "--out", str(blocker)])
    err = capsys.readouterr().err
    assert code == 2 and "exists and is not a folder" in err
    assert len(err.strip().splitlines()) == 1
    assert blocker.read_text() == "not a folder"
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if not _writable(ro):  # root can write anywhere: only check where it can't
            code = cli.main(["fly", "--duration", "0.01", "--out", str(ro / "run")])
            assert code == 2
    finally:
        ro.chmod(0o700)


def _writable(path: Path) -> bool:
    try:
        (path / ".probe").write_text("")
        (path / ".probe").unlink()
        return True
    except OSError:
        return False


def test_console_script_bad_input_subprocess():
    r = _run_cli("fly", "--set", "J_2=0")
    assert r.returncode == 2
    assert r.stderr.strip() == "mrpquad: --set: J_2 = 0.0 violates J_2 > 0"


def test_diverging_flight_stops_and_still_writes(tmp_path):
    # thrust-to-weight 0.1: the vehicle cannot hold itself and falls away
    out = tmp_path / "fall"
    r = _run_cli("fly", "--scenario", "paper-limited", "--set", "r=0.1", "--duration", "30",
                 "--no-plots", "--no-compare", "--out", str(out))
    assert r.returncode == 1
    assert "flight diverged at t =" in r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert "diverged" in s["stopped"]
    data = np.genfromtxt(out / "trajectory.csv", delimiter=",", skip_header=1)
    assert 1000 < len(data) < 30001 and np.isfinite(data[:, 1:13]).all()
    assert "stopped early" in (out / "report.md").read_text()


# --------------------------------------------------------------- other commands
def test_scenarios_lists_the_required_names(capsys):
    assert cli.main(["scenarios"]) == 0
    text = capsys.readouterr().out
    for name in ("paper", "paper-no-recovery", "paper-limited", "hover-upside-down"):
        assert f"\n{name} " in "\n" + text
    assert scenarios.get("paper-no-recovery").params["use_recovery"] == 0
    assert scenarios.get("paper-limited").params["use_motor_limits"] == 1
    assert scenarios.get("paper").params["use_motor_limits"] == 0


def test_params_lists_the_table(capsys):
    from mrpquad.model import params
    assert cli.main(["params"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [ln.split()[0] for ln in lines] == list(params.NAMES)


def test_bench_prints_figures(capsys):
    assert cli.main(["bench", "--duration", "0.5", "--repeat", "1"]) == 0
    out = capsys.readouterr().out
    assert "real-time factor" in out
    for part in ("fmu", "estimator", "ekf", "sensors", "logging"):
        assert f"    {part} " in out and "us/step" in out


def test_robustness_small_sample(tmp_path, capsys):
    out = tmp_path / "rob"
    code = cli.main(["robustness", "--n", "6", "--duration", "4", "--workers", "1",
                     "--set", "use_motor_limits=0", "--out", str(out)])
    assert code == 0
    # `mrpquad robustness` is `mrpquad campaign so3`: the campaign's folder
    data = json.loads((out / "summary.json").read_text())
    assert data["flights"] == 6 and not data["any_nan"] and data["campaign"] == "so3"
    assert (out / "figures" / "success_map.png").stat().st_size > 10_000
    from mrpquad.sim import robustness
    labels = {o["label"] for o in data["worst"]}   # all six (fewer than ten flights)
    assert labels == {s[2] for s in robustness.special_starts()}


def test_robustness_with_the_estimator_in_the_loop():
    from mrpquad.sim import robustness
    out = robustness.study(n=4, duration=3.0, workers=1, estimator=True,
                           params={"use_motor_limits": 1, "controller_variant": 1})
    assert [o.label for o in out] == [s[2] for s in robustness.special_starts()[:4]]
    assert all(o.success for o in out), [o.reason for o in out]
    assert not any(o.nan for o in out)


# --------------------------------------------------------------- master loop
def test_cosim_names_and_errors():
    with CoSimulation(fmu_path("Quadrotor")) as sim:
        with pytest.raises(KeyError, match="did you mean K_r"):
            sim.variable("K_rr")
        with pytest.raises(ValueError, match="L = 0 violates L > 0"):
            sim.initialize(params={"L": 0.0})
    with CoSimulation(fmu_path("Quadrotor")) as sim:
        with pytest.raises(KeyError, match="not parameters"):
            sim.initialize(params={"p_x": 1.0})


def test_flight_clock_and_outputs_without_estimator():
    sc = scenarios.get("paper")
    log = flight.fly(sc, duration=0.5, overrides={"attitude_source": 0},
                     with_estimator=False)
    assert log.stopped is None and log.n_done == 501
    assert np.array_equal(log.t, np.arange(501) * 1e-3)  # t = k h, not accumulated
    # the estimate inputs carry the true attitude when no estimator runs
    np.testing.assert_array_equal(log.column("sigma_hat_2")[:-1], log.column("sigma_2")[:-1])
    assert np.isnan(log.meas).all()
    assert flight.INPUT_NAMES == [s.name for s in closed_loop.INPUTS]
    m = metrics.compute(log)
    assert m["duration_flown"] == pytest.approx(0.5)


def test_flight_stops_on_fmu_error_and_keeps_what_it_had():
    # a non-finite reference input: the FMU refuses it, the loop stops and says why
    from dataclasses import replace
    sc = scenarios.get("hover-upside-down")
    bad = replace(sc, reference_args={"x": 0.0, "y": 0.0, "z": math.inf})
    log = flight.fly(bad, duration=0.2, with_estimator=False)
    assert log.stopped == ("fmi2SetReal failed (error): fmi2SetReal: input p_d_z = inf is "
                           "not finite")
    # the state at t = 0 is kept; that row has no controller sample (the inputs it
    # needed were refused)
    nx = len(flight.STATE_NAMES)
    assert log.n_done == 1 and np.isfinite(log.outputs[0, :nx]).all()
    assert np.isnan(log.outputs[0, nx:]).all()


def test_fused_estimator_equals_separate_sensors_and_ekf():
    """One call of generated C per sample gives bit for bit what Sensors + MrpEkf
    give, through a flip (the paper's start) with attitude solutions in both sets."""
    sc = scenarios.get("paper")
    a = flight.fly(sc, duration=2.0, seed=3)
    b = flight.fly(sc, duration=2.0, seed=3, fused_estimator=False)
    assert a.stopped is None and b.stopped is None
    for x, y in ((a.outputs, b.outputs), (a.inputs, b.inputs), (a.ekf_std, b.ekf_std)):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(np.isnan(a.meas), np.isnan(b.meas))
    np.testing.assert_array_equal(a.meas[np.isfinite(a.meas)], b.meas[np.isfinite(b.meas)])
    assert set(a.wall) >= {"fmu", "estimator", "logging"}
    assert set(b.wall) >= {"fmu", "sensors", "ekf", "logging"}
