"""The command line as a user meets it: run folders that never destroy a user's
files, every option's bound refused with one line and nothing written, the
sampled controller's rate bound, FMU warnings, honest output (goals, exit
codes, n/a metrics, progress), the robustness record, decimated logs."""
from __future__ import annotations

import json
import math
import os
import re
import stat
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from mrpquad.codegen import ensure_built
from mrpquad.model import params
from mrpquad.sim import cli, flight, metrics, runfolder, scenarios
from mrpquad.sim.progress import Progress

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module", autouse=True)
def built():
    ensure_built()


def mrpquad(*args, cwd, check_warnings=True):
    """``mrpquad ARGS`` as a user runs it (console entry point's module), with
    Python warnings turned into errors: output must come from mrpquad alone."""
    cmd = [sys.executable] + (["-W", "error"] if check_warnings else []) + \
        ["-m", "mrpquad.sim.cli", *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, timeout=900)


def tree(folder: Path) -> dict:
    """Every file below ``folder`` with its bytes and mode, every folder by name."""
    out = {}
    for p in sorted(folder.rglob("*")):
        rel = p.relative_to(folder).as_posix()
        out[rel] = (p.read_bytes(), stat.S_IMODE(p.stat().st_mode)) if p.is_file() else "dir"
    return out


def user_folder(path: Path) -> Path:
    path.mkdir(parents=True)
    (path / "notes.txt").write_text("my notes\n")
    (path / "data").mkdir()
    (path / "data" / "flight.csv").write_text("1,2,3\n")
    return path


# ============================================================ 1. a user's files
@pytest.mark.parametrize("command", [
    ["fly", "--duration", "0.05", "--no-plots", "--no-compare"],
    ["robustness", "--n", "1", "--duration", "0.05", "--workers", "1"],
])
def test_a_users_folder_survives_out(command, tmp_path):
    folder = user_folder(tmp_path / "mine")
    before = tree(folder)
    r = mrpquad(*command, "--out", str(folder), cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and str(folder) in r.stderr
    assert "did not write" in r.stderr
    assert tree(folder) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine"]  # nothing written beside


def test_out_dot_in_a_folder_with_files_keeps_them(tmp_path):
    work = user_folder(tmp_path / "project")
    before = tree(work)
    r = mrpquad("fly", "--duration", "0.05", "--no-compare", "--out", ".", cwd=work)
    assert r.returncode == 2 and "--out . is a folder that mrpquad did not write" in r.stderr
    assert tree(work) == before


def test_empty_out_is_refused(tmp_path):
    r = mrpquad("fly", "--duration", "0.05", "--out", "", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.strip() == "mrpquad: --out is empty; give a folder name"
    assert list(tmp_path.iterdir()) == []


def test_a_previous_run_is_replaced_and_nothing_else(tmp_path):
    out = tmp_path / "run"
    r = mrpquad("fly", "--duration", "0.05", "--no-compare", "--out", str(out), cwd=tmp_path)
    assert r.returncode in (0, 3), r.stderr
    first = tree(out)
    assert "figures/motors.png" in first and runfolder.MARKER in first
    marker = json.loads((out / runfolder.MARKER).read_text())
    assert marker["command"] == "fly"
    assert set(marker["entries"]) == {"trajectory.csv", "summary.json", "report.md", "figures"}
    # normal permissions (the umask's), not mkdtemp's 0700
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o777 & ~mask
    assert stat.S_IMODE((out / "figures").stat().st_mode) == 0o777 & ~mask
    assert stat.S_IMODE((out / "summary.json").stat().st_mode) == 0o666 & ~mask
    # again, without figures: the earlier run's own files go, the new ones come
    r = mrpquad("fly", "--duration", "0.1", "--no-plots", "--out", str(out), cwd=tmp_path)
    assert r.returncode in (0, 3), r.stderr
    second = tree(out)
    assert "figures" not in second and "figures/motors.png" not in second
    assert json.loads((out / "summary.json").read_text())["steps"] == 100
    # a run into which a user dropped a file is no longer only mrpquad's: refused
    (out / "my-analysis.ipynb").write_text("{}")
    before = tree(out)
    r = mrpquad("fly", "--duration", "0.05", "--out", str(out), cwd=tmp_path)
    assert r.returncode == 2 and "my-analysis.ipynb" in r.stderr and "kept" in r.stderr
    assert tree(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]   # no stage left over


def test_an_empty_folder_takes_a_robustness_campaign_that_then_resumes(tmp_path):
    # `mrpquad robustness` is the campaign so3: its folder is a run folder of the
    # campaign, taken up again by the same command (nothing flown twice) and
    # refused to another spec
    empty = tmp_path / "empty"
    empty.mkdir()
    args = ["robustness", "--n", "2", "--duration", "0.2", "--workers", "1", "--out",
            str(empty)]
    r = mrpquad(*args, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert {"campaign.json", "results.parquet", "summary.json", "report.md", "figures",
            runfolder.MARKER} == {p.name for p in empty.iterdir()}
    assert json.loads((empty / runfolder.MARKER).read_text())["command"] == "campaign"
    r = mrpquad(*args, cwd=tmp_path)
    assert r.returncode == 0 and "(0 flown now" in r.stdout, r.stderr
    before = tree(empty)
    r = mrpquad(*args[:-2], "--seed", "1", "--out", str(empty), cwd=tmp_path)
    assert r.returncode == 2 and "another spec (differs in seed)" in r.stderr
    assert tree(empty) == before


def test_runfolder_staged_is_atomic_on_failure(tmp_path):
    out = tmp_path / "run"
    with runfolder.staged(out, "test") as stage:
        (stage / "a.txt").write_text("1")
    with pytest.raises(RuntimeError, match="half-way"):
        with runfolder.staged(out, "test") as stage:
            (stage / "b.txt").write_text("2")
            raise RuntimeError("half-way")
    assert sorted(p.name for p in out.iterdir()) == sorted(["a.txt", runfolder.MARKER])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]
    assert runfolder.is_run(out)
    with pytest.raises(runfolder.OutFolderError, match="exists and is not a folder"):
        runfolder.check(out / "a.txt")


# ============================================================ 2. bad input
def _numeric_options():
    """(command, option, Num) for every numeric option of every command, from
    the parser itself."""
    import argparse
    ap = cli.parser()
    sub = next(a for a in ap._actions if isinstance(a, argparse._SubParsersAction))
    out = []
    for name, p in sub.choices.items():
        for a in p._actions:
            if isinstance(a.type, cli.Num):
                out.append((name, a.option_strings[0], a.type))
    return out


NUMERIC = _numeric_options()


def test_every_command_with_numbers_is_walked():
    found = {(c, o) for c, o, _ in NUMERIC}
    assert {("fly", "--duration"), ("fly", "--rate"), ("fly", "--seed"), ("fly", "--log-every"),
            ("bench", "--duration"), ("bench", "--rate"), ("bench", "--repeat"),
            ("robustness", "--duration"), ("robustness", "--tolerance"),
            ("robustness", "--workers"), ("robustness", "--n"), ("robustness", "--seed"),
            ("robustness", "--rate"), ("campaign", "--n"), ("campaign", "--seed"),
            ("campaign", "--duration"), ("campaign", "--rate"), ("campaign", "--tolerance"),
            ("campaign", "--workers"), ("campaign", "--timeout"),
            ("campaign", "--connect-timeout"), ("robustness", "--timeout")} <= found


@pytest.mark.parametrize("command, option, value",
                         [(c, o, v) for c, o, t in NUMERIC for v in t.bad_values()])
def test_every_bound_of_every_option_is_refused(command, option, value, tmp_path, capsys,
                                                monkeypatch):
    """Generated from the option definitions: each value outside an option's
    bound (and NaN, infinities, non-numbers, fractions for integers) exits 2 with
    one line naming the option, and nothing is written."""
    monkeypatch.chdir(tmp_path)
    extra = (["--out", str(tmp_path / "out")] if command in ("fly", "robustness")
             else ["so3", "--out", str(tmp_path / "out")] if command == "campaign" else [])
    code = cli.main([command, f"{option}={value}", *extra])
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and option in lines[0], err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, message", [
    (["fly", "--duration", "1e300"], "violates steps <= 1e+09"),
    (["fly", "--duration", "1e-9"], "violates steps >= 1"),
    (["fly", "--set", "K_r=nan"], "K_r = nan is not finite"),
    (["fly", "--set", "m="], "is not a number"),
    (["fly", "--set", "=3"], "--set takes NAME=VALUE"),
    (["fly", "--rate", "0.5"], "violates h < 2 / a = 4.15 ms"),
    (["bench", "--rate", "100"], "the rate must exceed 241 Hz"),
    (["robustness", "--set", "Q_r=100"], "the rate must exceed 1.18e+04 Hz"),
    (["fly", "--scenario", "limited", "--rate", "20"], "h < 2 / a = 40.78 ms"),
    (["fly", "--scenario", "nope"], "invalid choice: 'nope'"),
    (["robustness", "--set", "zz=1"], "unknown value 'zz'"),
    (["campaign", "so3", "--set", "K_r=0"], "--set K_r = 0.0 violates K_r > 0"),
    (["campaign", "nope"], "unknown campaign 'nope'"),
    (["build", "--out", "/proc/x"], "cannot write to --out /proc/x"),
    (["build", "--out", ""], "--out is empty"),
    (["params", "--fmu", "x"], "invalid choice: 'x'"),
])
def test_more_bad_input(args, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = cli.main(args)
    err = capsys.readouterr().err
    assert code == 2 and message in err and len(err.strip().splitlines()) == 1, err
    assert list(tmp_path.iterdir()) == []


def test_build_out_under_proc_exits_2_through_the_console(tmp_path):
    r = mrpquad("build", "--out", "/proc/x", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1


# ============================================================ the rate bound
def test_the_cli_refuses_at_the_bound_the_fmu_warns_at():
    """One source: the CLI's bound (sim.flight.step_bound) is the generated
    function the FMU checks; just below it the FMU is silent, just above it warns."""
    for over in ({}, {"controller_variant": 1}, {"Q_r": 3.0, "L_r": 20.0}):
        sc = scenarios.Scenario(name="hover", description="level", params={
            "attitude_source": 0, **over}, start={"p_z": 10.0}, reference="hover",
            reference_args={"z": 10.0}, disturbance="none", duration=0.2)
        v = flight.resolve_values(sc)
        b = flight.step_bound(v)
        assert flight.check_rate(v, 1 / (0.999 * b.value)) is None
        assert flight.check_rate(v, 1 / (1.001 * b.value)) == b
        quiet = flight.fly(sc, rate=1 / (0.999 * b.value), estimator="none")
        loud = flight.fly(sc, rate=1 / (1.001 * b.value), estimator="none",
                          allow_unstable_rate=True)
        assert quiet.fmu_warnings == []
        assert len(loud.fmu_warnings) == 1 and f"{b.value:g}" in loud.fmu_warnings[0]


def test_step_bound_brackets_the_fmu():
    """Through the FMU (paper's gains, motors unlimited so that nothing
    saturates): 1 % inside the bound a roll-rate kick dies out, 3 % outside it
    grows without end.  (The bound counts the torque observer's feedthrough as
    rate damping; bisected, the loop's own limit lies 2.1 % above it.)"""
    v = flight.resolve_values(scenarios.get("hover-upside-down"))
    h_max = flight.step_bound(v).value
    sc = scenarios.Scenario(name="hover", description="level, a small roll rate",
                            params={"attitude_source": 0, "use_motor_limits": 0},
                            start={"p_z": 10.0, "omega_1": 0.5}, reference="hover",
                            reference_args={"z": 10.0}, disturbance="none", duration=3.0)
    late = {}
    for f in (0.99, 1.03):
        log = flight.fly(sc, rate=1 / (f * h_max), estimator="none", allow_unstable_rate=True)
        t, w = log.column("t"), log.column("omega_1")
        late[f] = np.abs(w[t > 2.5]).max()
    assert late[0.99] < 1e-3 and late[1.03] > 1e3, late
    with pytest.raises(flight.UnstableRate, match="h < 2 / a"):
        flight.fly(sc, rate=1 / (1.03 * h_max), estimator="none")


def test_unstable_rate_flown_on_request_gives_one_warning_and_no_python_warning(tmp_path):
    r = mrpquad("fly", "--rate", "230", "--allow-unstable-rate", "--duration", "2",
                "--no-compare", "--out", "u", cwd=tmp_path)   # -W error: no Python warning
    assert r.returncode == 1, r.stderr   # it diverges, and says so
    warn = [ln for ln in r.stderr.splitlines() if "warning" in ln.lower()]
    assert len(warn) == 1 and warn[0].startswith("mrpquad fly: warning: rate = 230 Hz")
    assert "Traceback" not in r.stderr
    assert "stopped early" in r.stderr


def test_the_fmus_eq50_warning_reaches_the_user_once(tmp_path):
    r = mrpquad("fly", "--set", "lambda_1=8", "--duration", "0.3", "--no-plots",
                "--out", "w", cwd=tmp_path)     # with the twin: two FMU instances
    lines = [ln for ln in r.stderr.splitlines() if "Eq 50" in ln]
    assert len(lines) == 1 and lines[0].startswith("mrpquad fly: FMU warning: Eq 50 violated")
    s = json.loads((tmp_path / "w" / "summary.json").read_text())
    assert len(s["fmu_warnings"]) == 1 and "lambda_1 = 8" in s["fmu_warnings"][0]


# ============================================================ 3. honest output
def test_a_short_flight_says_n_a_and_why(tmp_path):
    r = mrpquad("fly", "--duration", "5", "--no-compare", "--out", "s", cwd=tmp_path)
    assert r.returncode == 3, r.stderr            # 1.5 m behind the figure-8 at 5 s
    assert "nan" not in r.stdout.lower()
    assert "tracking n/a (the flight (5 s) ends before the 10 s transient" in r.stdout
    s = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert s["metrics"]["tracking_rms"] is None
    assert "transient" in s["metrics_unavailable"]["tracking_rms"]
    report = (tmp_path / "s" / "report.md").read_text()
    assert "| tracking_rms | m | n/a (the flight (5 s) ends before" in report
    assert not re.search(r"\|\s*nan\s*\|", report, re.IGNORECASE)


def test_a_flight_that_stops_says_so_before_its_metrics(tmp_path):
    r = mrpquad("fly", "--scenario", "paper-limited", "--set", "r=0.1", "--duration", "30",
                "--no-plots", "--no-compare", "--out", "f", cwd=tmp_path)
    assert r.returncode == 1
    err = r.stderr.splitlines()
    assert any(ln.startswith("mrpquad fly: the flight stopped early: flight diverged")
               for ln in err)
    first = r.stdout.splitlines()[0]
    assert first.startswith("paper-limited: goal missed: the flight stopped early")


@pytest.mark.parametrize("name", list(scenarios.SCENARIOS))
def test_each_scenario_meets_or_misses_its_goal_as_documented(name, tmp_path, capsys):
    """The exit code tells: 0 goal met, 3 missed; which scenario is expected to
    miss is written with the scenario (and in the README).  (In-process: the
    console script is the same main(), run through a subprocess in other tests.)"""
    sc = scenarios.get(name)
    code = cli.main(["fly", "--scenario", name, "--no-plots", "--no-compare", "--out",
                     str(tmp_path / "g")])
    out, err = capsys.readouterr()
    r = SimpleNamespace(returncode=code, stdout=out, stderr=err)
    head = r.stdout.splitlines()[0]
    s = json.loads((tmp_path / "g" / "summary.json").read_text())
    if sc.expect_goal:
        assert r.returncode == 0 and head.startswith(f"{name}: goal met"), r.stdout + r.stderr
        assert s["goal"]["met"] is True
    else:
        assert r.returncode == cli.EXIT_GOAL_MISSED, r.stdout + r.stderr
        assert head.startswith(f"{name}: goal missed") and "expected to miss" in head
        assert s["goal"]["met"] is False and s["goal"]["reason"]
    readme = (REPO / "README.md").read_text()
    assert f"| `{name}` |" in readme


def test_goal_against_hand_computation():
    """The goal of the paper's flight in wind: the thrust axis against the one
    that holding the figure-8 needs (m (a_d + g e3) - d), by SciPy."""
    from scipy.spatial.transform import Rotation
    sc = scenarios.get("limited")
    log = flight.fly(sc, duration=12.0, log_every=100)
    g = metrics.goal(log, 0.05)
    row = {n: log.column(n)[-1] for n in flight.CSV_COLUMNS}
    p = np.array([row[f"p_{a}"] for a in "xyz"])
    p_d = np.array([row[f"p_d_{a}"] for a in "xyz"])
    assert g.error == pytest.approx(np.linalg.norm(p - p_d), rel=1e-12)
    rot = Rotation.from_mrp([row[f"sigma_{i}"] for i in "123"])
    body_z = rot.as_matrix()[:, 2]                     # R^T e3: body z in the inertial frame
    m, grav = log.values["m"], log.values["g"]
    need = m * (np.array([row[f"a_d_{a}"] for a in "xyz"]) + [0, 0, grav]) \
        - np.array([row[f"d_{a}"] for a in "xyz"])
    ang = np.degrees(np.arccos(body_z @ need / np.linalg.norm(need)))
    assert g.upright_error_deg == pytest.approx(ang, abs=1e-9)
    assert g.tilt_deg == pytest.approx(np.degrees(np.arccos(body_z[2])), abs=1e-9)
    assert g.tilt_deg > 8 and g.upright_error_deg < 1   # in wind upright is not level
    assert g.met == (g.error < 0.05 and ang < 5 and g.rate < 1) and g.met


def test_progress_is_labelled_and_sparse_when_not_a_terminal(tmp_path):
    r = mrpquad("fly", "--duration", "3", "--no-plots", "--out", "p", cwd=tmp_path)
    lines = r.stderr.splitlines()
    main = [ln for ln in lines if ln.startswith("flying paper:")]
    twin = [ln for ln in lines if ln.startswith("flying paper without recovery:")]
    assert main and twin and main[-1].startswith("flying paper: 100%")
    assert twin[-1].startswith("flying paper without recovery: 100%")
    assert len(main) <= 11 and len(twin) <= 11
    # the wall time printed covers the whole command: both flights and the writing
    wrote = [ln for ln in r.stdout.splitlines() if ln.startswith("wrote p/")][0]
    total = float(wrote.rsplit(" in ", 1)[1].split()[0])
    s = json.loads((tmp_path / "p" / "summary.json").read_text())
    assert total >= s["wall_time_s"]["total"]


class _Stream:
    def __init__(self, tty):
        self.text, self.tty = "", tty

    def write(self, s):
        self.text += s

    def flush(self):
        pass

    def isatty(self):
        return self.tty


def test_progress_helper():
    s = _Stream(tty=False)
    with Progress(1000, "work", unit="steps", stream=s) as bar:
        for k in range(1, 1001):
            bar.update(k)
    assert s.text.splitlines()[-1].startswith("work: 100% (1000/1000 steps")
    assert len(s.text.splitlines()) <= 11
    t = _Stream(tty=True)
    with Progress(10, "bar", stream=t) as bar:
        bar.update(10)
    assert t.text.startswith("\rbar [") and "100.0%" in t.text and t.text.endswith("\n")
    q = _Stream(tty=True)
    Progress(10, "off", stream=q, enabled=False).update(5)
    assert q.text == ""


def test_robustness_prints_and_records_every_parameter(tmp_path):
    r = mrpquad("robustness", "--n", "2", "--duration", "0.5", "--workers", "1",
                "--set", "alpha=0.2", "--out", "rob", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    data = json.loads((tmp_path / "rob" / "summary.json").read_text())
    used = data["parameters"]["all flights"]
    assert set(used) == set(params.NAMES)
    assert used["use_motor_limits"] == 1       # the base scenario's, used
    assert used["alpha"] == 0.2 and data["spec"]["set"] == {"alpha": 0.2}
    assert used["attitude_source"] == 0
    for name in params.NAMES:
        assert f"{name}=" in r.stdout
    assert "alpha=0.2*" in r.stdout and "use_motor_limits=1 " in r.stdout + " "
    assert data["versions"]["mrpquad"]


# ============================================================ the log
def test_trajectory_has_the_ekf_standard_deviations_and_every_unit(tmp_path):
    out = tmp_path / "run"
    assert cli.main(["fly", "--duration", "0.3", "--no-plots", "--no-compare",
                     "--out", str(out)]) in (0, 3)
    from mrpquad import read_run
    run = read_run(out)
    assert set(run.units) == set(run.columns) == set(flight.CSV_COLUMNS)
    assert run.units["omega_hat_std_2"] == "rad/s" and run.units["sigma_hat_std_1"] == "1"
    log = flight.fly(scenarios.get("paper"), duration=0.3)
    for name in flight.STD_NAMES:
        np.testing.assert_allclose(run.column(name), log.column(name), rtol=1e-9)
    # the standard deviations are those of the filter's covariance
    from mrpquad.sim.ekf import MrpEkf
    from mrpquad.sim.sensors import Sensors
    sens = Sensors(2, 1000.0, seed=0)
    ekf = MrpEkf(values=log.values)
    z, _ = sens.measure(0, log.columns([f"sigma_{i}" for i in "123"])[0],
                        log.columns([f"omega_{i}" for i in "123"])[0])
    ekf.reset(z)
    np.testing.assert_allclose(log.ekf_std[0], ekf.std, rtol=1e-12)


def test_log_every_decimates_and_keeps_the_last_row():
    sc = scenarios.get("limited")
    full = flight.fly(sc, duration=1.003)
    thin = flight.fly(sc, duration=1.003, log_every=10)
    assert full.n_done == 1004 and thin.n_done == 102
    np.testing.assert_array_equal(thin.t, np.r_[np.arange(0, 1003, 10), 1003] * 1e-3)
    rows = np.r_[np.arange(0, 1003, 10), 1003]
    np.testing.assert_array_equal(thin.outputs, full.outputs[rows])   # the same flight
    np.testing.assert_array_equal(thin.inputs, full.inputs[rows])
    ts, F = thin.controller_samples(["F_1"])
    np.testing.assert_array_equal(ts, rows * 1e-3)   # a row's sample is taken at its time
    np.testing.assert_array_equal(F[:, 0], full.column("F_1")[rows])


def test_controller_samples_are_the_one_alignment():
    log = flight.fly(scenarios.get("paper"), duration=0.2, estimator="none",
                     overrides={"attitude_source": 0})
    ts, phi = log.controller_samples(["phi"])
    # row k: the state at t_k and the sample taken at t_k (FMU outputs describe the point)
    np.testing.assert_array_equal(ts, log.column("t"))
    np.testing.assert_array_equal(phi[:, 0], log.column("phi"))
    assert phi[0, 0] == pytest.approx(180.0, abs=1e-9)   # the paper's start, inverted
    with pytest.raises(KeyError, match="not controller outputs"):
        log.controller_samples(["p_x"])


def test_sensor_noise_in_blocks_is_one_stream():
    from mrpquad.model.estimator import NOISE
    from mrpquad.sim import sensors
    s = sensors.Sensors(3 * sensors.BLOCK + 17, 1000.0, seed=9)
    draws = np.random.default_rng(9).standard_normal((3 * sensors.BLOCK + 17, 7))
    for k in (0, 1, sensors.BLOCK - 1, sensors.BLOCK, 2 * sensors.BLOCK + 5,
              3 * sensors.BLOCK + 16, 3, sensors.BLOCK + 1):   # also backwards
        row = NOISE.split(s.noise(k))   # the model's noise row, by name
        np.testing.assert_array_equal(row["gyro"], draws[k, 0:3] * s.gyro_std)
        np.testing.assert_array_equal(row["attitude_rotvec"], draws[k, 3:6] * s.attitude_std)
        assert float(row["use_shadow"]) == float(draws[k, 6] < 0.0)   # p = 0.5: the median
    with pytest.raises(IndexError):
        s.noise(3 * sensors.BLOCK + 17)


def test_a_long_flight_needs_no_memory_for_its_inputs():
    """Reference, disturbance and sensor noise come in blocks: a flight's arrays
    beyond its log do not grow with its length."""
    import tracemalloc
    sc = scenarios.get("paper")
    peaks = []
    for duration in (10.0, 40.0):   # both several blocks long
        tracemalloc.start()
        log = flight.fly(sc, duration=duration, log_every=1000)
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        assert log.n_done == int(duration) + 1
    # four times the flight, not four times the memory (~2.5 MB, two blocks at most)
    assert peaks[1] < 1.2 * peaks[0], peaks


def test_no_nan_text_anywhere_for_a_flight_without_estimator(tmp_path):
    from mrpquad.sim import output
    sc = scenarios.get("hover-upside-down")
    log = flight.fly(sc, duration=0.5, estimator="none", overrides={"attitude_source": 0})
    m = metrics.compute(log)
    na = metrics.unavailable(log, m)
    assert na["ekf_attitude_rms_deg"] == "no sensors or EKF in the loop"
    assert all(isinstance(v, str) and v for v in na.values())
    assert all(math.isnan(m[k]) for k in na)
    output.write_run(tmp_path / "r", log, m, 0, 1000.0, plots=True, unavailable=na,
                     goal=metrics.goal(log, sc.goal_tolerance))
    report = (tmp_path / "r" / "report.md").read_text()
    assert not re.search(r"\|\s*nan\s*\|", report, re.IGNORECASE)
    assert "| ekf_attitude_rms_deg | deg | n/a (no sensors or EKF in the loop) |" in report
    assert not (tmp_path / "r" / "figures" / "ekf_error.png").exists()  # no EKF flew


def test_the_first_use_build_is_announced_once(tmp_path):
    """A fresh build folder: the command says once, on stderr, that it builds the
    FMUs and how long that takes, then flies (both flights use the one build)."""
    import os
    env = {**os.environ, "MRPQUAD_BUILD_DIR": str(tmp_path / "build")}
    r = subprocess.run([sys.executable, "-m", "mrpquad.sim.cli", "fly", "--duration", "0.05",
                        "--no-plots", "--out", "run"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode in (0, 3), r.stderr
    building = [ln for ln in r.stderr.splitlines() if "building" in ln]
    assert len(building) == 1 and building[0].startswith("mrpquad: first use: building the FMUs")
    assert str(tmp_path / "build") in building[0] and "once" in building[0]
    assert sum(ln.startswith("mrpquad: built in ") for ln in r.stderr.splitlines()) == 1
    assert (tmp_path / "build" / "Quadrotor.fmu").is_file()


def test_fmu_warnings_are_said_once_and_a_step_warning_not_twice(capsys):
    w = cli._Warnings("fly")
    w.report(["Eq 50 violated: a", "Eq 50 violated: a", "the communication step h = 5 ms "
              "breaks\n the rate loop"])
    err = capsys.readouterr().err.splitlines()
    assert err == ["mrpquad fly: FMU warning: Eq 50 violated: a",
                   "mrpquad fly: FMU warning: the communication step h = 5 ms breaks the "
                   "rate loop"]
    w = cli._Warnings("fly", rate_said=True)   # the CLI already warned about the rate
    w.report(["the communication step h = 5 ms breaks the rate loop", "Eq 50 violated: b"])
    assert capsys.readouterr().err.splitlines() == ["mrpquad fly: FMU warning: Eq 50 violated: b"]
    assert len(w.seen) == 2   # still recorded
