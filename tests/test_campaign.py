"""The campaign engine on real Dask clusters: a small campaign on a LocalCluster
through the command line; the same flights through an external `dask scheduler`
with two `dask worker` processes (and over TLS); resume after a crash of the
command, extension by a larger --n, refusal of a changed spec and of a folder of
other files; a flight that raises, kills its worker, hangs, and a worker killed
from outside; bad input (exit 2, one line, nothing written).

Flights are short (1-2 s of flight, a few ms of wall time each)."""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from mrpquad.sim import campaign, cli, flight, runfolder, spec, store

pd = pytest.importorskip("pandas")

#: the columns the issue names, and the start values of so3
REQUIRED = ["flight", "controller_variant", "success", "reason", "height_lost",
            "upright_time", "settling_time", "final_error", "max_excursion", "nan", "wall_s",
            "worker", "seed", "sigma_1", "sigma_2", "sigma_3", "omega_1", "omega_2", "omega_3"]
#: columns that say where and how fast a flight ran, not what it did
RUN_COLUMNS = ("wall_s", "worker")


def _so3(n: int, duration: float = 1.5, **kw) -> spec.CampaignSpec:
    return spec.with_overrides(spec.load("so3"), n=n, duration=duration,
                               sets={"controller_variant": [1.0]}, **kw)


def _same_flight(a: dict, b: dict) -> None:
    """Two rows of the same flight: every column but where and how fast it ran."""
    for k in a:
        if k in RUN_COLUMNS:
            continue
        x, y = a[k], b[k]
        if isinstance(x, float) and np.isnan(x):
            assert isinstance(y, float) and np.isnan(y), k
        else:
            assert x == y, (k, x, y)


def _rows(folder: Path) -> list[dict]:
    return pd.read_parquet(folder / "results.parquet").to_dict("records")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _dask() -> str:
    exe = Path(sys.executable).with_name("dask")
    return str(exe) if exe.exists() else shutil.which("dask")


@pytest.fixture(scope="module")
def client():
    """One LocalCluster (the product's own, campaign.connect) for the tests that
    do not break workers."""
    cl = campaign.connect(workers=2)
    yield cl.client
    cl.close()


# --------------------------------------------------------------- LocalCluster
def test_a_small_campaign_on_a_local_cluster(tmp_path, capsys):
    out = tmp_path / "so3"
    code = cli.main(["campaign", "so3", "--n", "8", "--duration", "1.5", "--workers", "2",
                     "--set", "controller_variant=1", "--out", str(out)])
    text = capsys.readouterr()
    assert code == 0, text.err
    assert "campaign so3: 8 flights (8 flown now" in text.out
    df = pd.read_parquet(out / "results.parquet")   # what the README shows
    assert list(df.flight) == list(range(8)) and set(REQUIRED) <= set(df.columns)
    assert df.success.dtype == bool and df.height_lost.dtype == np.float64
    assert (df.controller_variant == 1).all() and df.label[0] == "inverted about x, at rest"
    assert df.worker.str.startswith("tcp://127.0.0.1:").all()
    # each row is what flying that flight here gives: the workers run the same code
    s = _so3(8)
    for r in df.to_dict("records")[:4]:
        _same_flight(r, campaign.fly_one(s, r["flight"], 60.0))
    summ = json.loads((out / "summary.json").read_text())
    k = int(df.success.sum())
    assert summ["successes"] == k and summ["flights"] == 8
    lo, hi = summ["wilson95"]
    assert lo <= k / 8 <= hi
    assert summ["height_lost"]["max"] == pytest.approx(df.height_lost.max())
    assert summ["spec"]["n"] == 8 and summ["spec"]["set"]["controller_variant"] == 1.0
    from mrpquad.model import params
    used = summ["parameters"]["all flights"]   # every parameter value the flights used
    assert set(used) == set(params.NAMES) and used["controller_variant"] == 1
    assert used["use_motor_limits"] == 1 and used["attitude_source"] == 0
    from mrpquad.sim.provenance import versions
    assert summ["versions"] == json.loads(json.dumps(versions()))
    report = (out / "report.md").read_text()
    for part in ("## Success", "## Failure reasons", "## The worst starts", "pd.read_parquet"):
        assert part in report
    for name in ("success_map.png", "height_lost_cdf.png", "worst_starts.png"):
        assert (out / "figures" / name).stat().st_size > 10_000
    assert json.loads((out / "campaign.json").read_text())["mrpquad"] == "campaign"
    assert not (out / "parts").exists()


def test_robustness_is_the_campaign_so3(tmp_path, capsys):
    out = tmp_path / "rob"
    code = cli.main(["robustness", "--n", "3", "--duration", "1", "--workers", "1",
                     "--set", "use_motor_limits=0", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    summ = json.loads((out / "summary.json").read_text())
    assert summ["campaign"] == "so3" and summ["flights"] == 3
    assert summ["spec"]["set"]["use_motor_limits"] == 0.0
    assert _rows(out)[0]["label"] == "inverted about x, at rest"


def test_resume_extend_and_refuse(tmp_path, client):
    out = tmp_path / "c"
    s4 = _so3(4)
    first = campaign.run(s4, out, client=client, progress=False, report=False)
    assert first.flown == 4 and [r["flight"] for r in first.rows] == [0, 1, 2, 3]
    rows4 = _rows(out)
    again = campaign.run(s4, out, client=client, progress=False, report=False)
    assert again.flown == 0 and len(_rows(out)) == 4
    more = campaign.run(_so3(7), out, client=client, progress=False, report=False)
    assert more.flown == 3
    rows7 = _rows(out)
    assert [r["flight"] for r in rows7] == list(range(7))
    for a, b in zip(rows4, rows7):   # kept as they were, not flown again
        _same_flight(a, b)
        assert (a["wall_s"], a["worker"]) == (b["wall_s"], b["worker"])
    data = json.loads((out / "campaign.json").read_text())
    assert [x["n"] for x in data["sessions"]] == [4, 4, 7] and data["n"] == 7
    # a changed spec is refused, before anything is written
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*")}
    with pytest.raises(store.FolderError, match="another spec .*differs in seed"):
        campaign.run(_so3(7, seed=1), out, client=client, progress=False)
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*")} == before
    # a folder of a user's files is refused and left alone
    user = tmp_path / "mine"
    user.mkdir()
    (user / "notes.txt").write_text("mine")
    with pytest.raises(runfolder.OutFolderError, match="mrpquad did not write"):
        campaign.run(s4, user, client=client, progress=False)
    # a user's file put into the campaign's folder makes it the user's: refused, kept
    (out / "notes.txt").write_text("mine")
    with pytest.raises(runfolder.OutFolderError, match="notes.txt.*they are kept"):
        campaign.run(_so3(8), out, client=client, progress=False)
    assert (out / "notes.txt").read_text() == "mine" and len(_rows(out)) == 7
    assert [p.name for p in user.iterdir()] == ["notes.txt"]


def test_a_campaign_of_drawn_parameters_has_a_sensitivity_plot_each(tmp_path, client):
    s = spec.with_overrides(spec.load("disturbance"), n=6, duration=1.0)
    r = campaign.run(s, tmp_path / "wind", client=client, progress=False)
    figures = sorted(p.name for p in (tmp_path / "wind" / "figures").iterdir())
    assert figures == sorted(r.summary["figures"]) == [
        "height_lost_cdf.png", "sensitivity_disturbance_force.png",
        "sensitivity_disturbance_frequency.png", "success_map.png", "worst_starts.png"]
    df = pd.read_parquet(tmp_path / "wind" / "results.parquet")
    assert {"disturbance.force_1", "disturbance.frequency"} <= set(df.columns)
    assert "sensitivity_disturbance_frequency.png" in (tmp_path / "wind" / "report.md").read_text()


#: issue 11's SO(3) vehicle, the centre of realistic-so3's draws, and their truncation
REALISTIC = {"tau_motor": (0.05, 0.03, 0.07), "mass_error": (0.1, 0.0, 0.2),
             "inertia_error": (-0.1, -0.2, 0.0), "drag_xy": (0.1, 0.05, 0.15),
             "drag_z": (0.05, 0.025, 0.075)}


def test_the_campaign_realistic_so3_draws_the_vehicle_around_issue_11s(tmp_path, client):
    s = spec.load("realistic-so3")
    assert s.values == {"controller_variant": 1.0, "use_motor_limits": 1.0}
    # the draws (no flight): normal around the vehicle, within two standard deviations
    draws = [s.draw(i) for i in range(len(s.fixed), len(s.fixed) + 2000)]
    for name, (centre, lo, hi) in REALISTIC.items():
        x = np.array([d[name][0] for d in draws])
        assert lo <= x.min() and x.max() <= hi, name
        assert abs(np.median(x) - centre) < 0.05 * (hi - lo), name
        assert 0.08 < np.std(x) / (hi - lo) < 0.25, name   # not a constant, not uniform
    # four flights, 2 s: the special starts first, each on its drawn vehicle
    small = spec.with_overrides(s, n=4, duration=2.0)
    out = tmp_path / "real"
    campaign.run(small, out, client=client, progress=False)
    df = pd.read_parquet(out / "results.parquet")
    assert set(REQUIRED) <= set(df.columns) and set(REALISTIC) <= set(df.columns)
    assert list(df.label[:2]) == ["inverted about x, at rest", "inverted about y, at rest"]
    assert (df.controller_variant == 1).all() and not df.nan.any()
    assert np.isfinite(df[["height_lost", "final_error", "max_excursion"]]).all().all()
    for r in df.to_dict("records"):
        f = small.flight(r["flight"])
        for name in REALISTIC:   # the row's value is the one its flight flew
            assert f.scenario.params[name] == r[name]
    for r in df.to_dict("records")[:2]:   # what flying it here gives, the motor lag in it
        _same_flight(r, campaign.fly_one(small, r["flight"], 60.0))
    log = flight.fly(small.flight(0).scenario, estimator="none", log_every=10)
    assert log.loop == "c" and log.values["tau_motor"] == df.tau_motor[0]
    assert (log.column("F_act_1")[0] == 0.0) and np.abs(log.column("F_1")
                                                         - log.column("F_act_1")).max() > 0.1
    summ = json.loads((out / "summary.json").read_text())
    assert summ["campaign"] == "realistic-so3" and summ["flights"] == 4
    assert {f"sensitivity_{n}.png" for n in REALISTIC} <= set(summ["figures"])
    # --set fixes a drawn term for every flight: issue 11's vehicle itself
    fixed = spec.with_overrides(s, n=8, sets={n: [c] for n, (c, _, _) in REALISTIC.items()})
    for i in range(8):
        p = fixed.flight(i).scenario.params
        assert {n: p[n] for n in REALISTIC} == {n: c for n, (c, _, _) in REALISTIC.items()}
    # with the sensors of the scenario realistic (biased gyro, 10 ms late attitude: the
    # Python loop, sim.latency.DelayedEkf) the outcome has the EKF's attitude error
    ekf = spec.with_overrides(s, n=1, duration=1.0, estimator=True,
                              sets={"gyro_bias": [0.02], "attitude_latency": [0.01],
                                    "ekf_gyro_bias": [1.0]})
    r = campaign.fly_one(ekf, 0, 60.0)
    assert 0.0 < r["ekf_attitude_rms_deg"] < 1.0 and not r["nan"]
    p = ekf.flight(0).scenario.params
    assert (p["attitude_latency"], p["attitude_source"]) == (0.01, 1)
    assert r["tau_motor"] == p["tau_motor"]   # still drawn


def test_resume_after_the_command_was_interrupted_or_killed(tmp_path):
    """Ctrl-C (SIGINT) once rows are on disk: exit 130, what was flown kept and
    reported as incomplete.  Then SIGKILL of the whole command and its workers
    once more rows are on disk.  The same command then flies only the rest, and
    the rows written before survive unchanged."""
    out = tmp_path / "crash"
    n = 300
    cmd = [sys.executable, "-m", "mrpquad.sim.cli", "campaign", "so3", "--n", str(n),
           "--duration", "2", "--workers", "2", "--set", "controller_variant=1",
           "--no-plots", "--out", str(out)]

    def start_and_wait_for_a_part(before: int) -> subprocess.Popen:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True, start_new_session=True)
        t0 = time.monotonic()
        while proc.poll() is None:
            parts = list((out / "parts").glob("part-*.parquet")) if out.is_dir() else []
            if len(parts) > before:
                return proc
            assert time.monotonic() - t0 < 120, "no part file appeared"
            time.sleep(0.05)
        raise AssertionError(f"the campaign ended before it could be stopped: {proc.stderr.read()}")

    proc = start_and_wait_for_a_part(0)
    os.kill(proc.pid, signal.SIGINT)           # Ctrl-C: the command itself
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "interrupted" in err and "run the same command to resume" in err
    summ = json.loads((out / "summary.json").read_text())
    first = _rows(out)
    assert summ["interrupted"] and not summ["complete"] and 0 < len(first) < n
    proc = start_and_wait_for_a_part(0)
    os.killpg(proc.pid, signal.SIGKILL)        # a crash: the command and its workers
    proc.wait()
    saved = store.ResultStore(out, _so3(n, duration=2)).load()
    assert len(first) < len(saved) < n
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    rows = _rows(out)
    assert [x["flight"] for x in rows] == list(range(n))
    assert f"({n - len(saved)} flown now" in r.stdout
    by_id = {x["flight"]: x for x in rows}
    for fid, x in saved.items():
        assert by_id[fid]["wall_s"] == x["wall_s"] and by_id[fid]["worker"] == x["worker"]
    for x in first:
        assert by_id[x["flight"]]["wall_s"] == x["wall_s"]
    assert json.loads((out / "summary.json").read_text())["complete"]


# --------------------------------------------------------------- faults
def test_a_flight_that_raises_kills_its_worker_or_hangs_loses_only_itself(tmp_path):
    """Tasks of 3 flights: [0 1 2] [3 4 5] [6 7 8] [9].  Flight 2 raises (inside its
    task); 4 hangs (its task is cancelled, 3 and 5 are flown again one by one);
    7 kills its worker at every attempt (its task dies twice, then each of 6, 7
    and 8 is flown alone: 7 dies twice more and is recorded); the worker flying 9
    is killed from outside once (flown again).  Every other flight has the row
    that flying it alone here gives."""
    import cloudpickle

    import campaign_faults
    cloudpickle.register_pickle_by_value(campaign_faults)
    pid_file = tmp_path / "pid"
    faults = campaign_faults.Faults({2: "raise", 4: "hang", 7: "exit", 9: "pause"},
                                    pid_file=str(pid_file), pause_s=5.0)
    killed = []

    def kill_from_outside():   # the worker that flies flight 9, once, with SIGKILL
        t0 = time.monotonic()
        while not pid_file.exists():
            if time.monotonic() - t0 > 180:
                return
            time.sleep(0.02)
        pid = int(pid_file.read_text())
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    killer = threading.Thread(target=kill_from_outside, daemon=True)
    killer.start()
    s = _so3(10, duration=1.0)
    result = campaign.run(s, tmp_path / "faults", workers=2, timeout=2.0, flight_fn=faults,
                          chunk=3, progress=False, report=False)
    killer.join(5)
    assert killed, "flight 9 never started"
    rows = {r["flight"]: r for r in _rows(tmp_path / "faults")}
    assert sorted(rows) == list(range(10))
    assert rows[2]["failure"] == "raised"
    assert rows[2]["reason"] == "RuntimeError: injected failure of flight 2"
    assert rows[4]["failure"] == "hung"
    assert "past the time limit of 2 s; its worker was restarted" in rows[4]["reason"]
    assert rows[7]["failure"] == "killed" and "on each of 2 attempts" in rows[7]["reason"]
    # the start values of a flight that gave no outcome are still recorded
    assert rows[7]["sigma_1"] == s.flight(7).columns["sigma_1"]
    for fid in (0, 1, 3, 5, 6, 8, 9):
        assert rows[fid]["failure"] not in ("killed", "raised", "hung", "timeout"), fid
        _same_flight(rows[fid], campaign.fly_one(s, fid, 60.0))
    engine = {"raised", "killed", "hung", "timeout"} & set(result.summary["failures_by_category"])
    assert engine == {"raised", "killed", "hung"}


# --------------------------------------------------------------- external cluster
class _Processes:
    """Processes started by a test, torn down at its end (SIGTERM, then SIGKILL)."""

    def __init__(self) -> None:
        self.procs: list[subprocess.Popen] = []

    def start(self, args, log: Path, env=None) -> subprocess.Popen:
        fh = open(log, "w")
        p = subprocess.Popen(args, stdout=fh, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        self.procs.append(p)
        return p

    def close(self) -> None:
        for p in self.procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in self.procs:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def _start_cluster(tmp_path: Path, procs: _Processes, workers: int, tls: list[str] | None = None,
                   env=None) -> str:
    port = _free_port()
    scheme = "tls" if tls else "tcp"
    sched_file = tmp_path / "scheduler.json"
    procs.start([_dask(), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                 "--no-dashboard", "--protocol", scheme, "--scheduler-file", str(sched_file),
                 *(tls or [])], tmp_path / "scheduler.log", env=env)
    t0 = time.monotonic()
    while not sched_file.exists():
        assert time.monotonic() - t0 < 60, (tmp_path / "scheduler.log").read_text()
        time.sleep(0.1)
    address = json.loads(sched_file.read_text())["address"]
    assert address == f"{scheme}://127.0.0.1:{port}"
    for i in range(workers):
        procs.start([_dask(), "worker", address, "--nthreads", "1", "--host", "127.0.0.1",
                     "--no-dashboard", "--name", f"w{i}", *(tls or [])],
                    tmp_path / f"worker{i}.log", env=env)
    return address


def _wait_for_workers(address: str, n: int, security=None) -> list[str]:
    from distributed import Client
    with Client(address, security=security, timeout=30) as c:
        c.wait_for_workers(n, timeout=90)
        return sorted(c.scheduler_info(n_workers=-1)["workers"])


def test_the_same_campaign_on_an_external_scheduler_with_two_worker_processes(tmp_path,
                                                                              capsys):
    procs = _Processes()
    env = {**os.environ, "DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION": "1.0"}
    try:
        address = _start_cluster(tmp_path, procs, 2, env=env)
        workers = _wait_for_workers(address, 2)
        out = tmp_path / "ext"
        code = cli.main(["campaign", "so3", "--n", "8", "--duration", "1.5", "--set",
                         "controller_variant=1", "--scheduler", address, "--out", str(out)])
        text = capsys.readouterr()
        assert code == 0, text.err
        assert address in text.out
        # the scheduler dies in the middle of a campaign: what was flown is kept,
        # the command says so and exits 1 (after the client's reconnect time)
        lost = tmp_path / "lost"
        proc = subprocess.Popen(
            [sys.executable, "-m", "mrpquad.sim.cli", "campaign", "so3", "--n", "2000",
             "--duration", "2", "--scheduler", address, "--connect-timeout", "2",
             "--no-plots", "--out", str(lost)], stdout=subprocess.PIPE,
            stderr=subprocess.PIPE, text=True)
        t0 = time.monotonic()
        while not (lost / "parts").is_dir() or not list((lost / "parts").iterdir()):
            assert proc.poll() is None and time.monotonic() - t0 < 120
            time.sleep(0.05)
        os.killpg(procs.procs[0].pid, signal.SIGKILL)      # the scheduler
        _, err = proc.communicate(timeout=120)
        assert proc.returncode == 1, err
        assert "the cluster failed (lost the scheduler" in err and \
            "run the same command to resume" in err
        saved = _rows(lost)
        assert 0 < len(saved) < 2000
        assert not json.loads((lost / "summary.json").read_text())["complete"]
    finally:
        procs.close()
    rows = _rows(out)
    assert [r["flight"] for r in rows] == list(range(8))
    assert {r["worker"] for r in rows} == set(workers)   # both worker processes flew
    s = _so3(8)
    for r in rows:
        _same_flight(r, campaign.fly_one(s, r["flight"], 60.0))
    summ = json.loads((out / "summary.json").read_text())
    assert summ["sessions"][-1]["cluster"] == address and summ["sessions"][-1]["workers"] == 2


def _certificates(folder: Path) -> dict[str, Path]:
    """A CA and a certificate it signed for 127.0.0.1 (scheduler, workers, client)."""
    import datetime

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID
    import ipaddress
    now = datetime.datetime.now(datetime.timezone.utc)
    day = datetime.timedelta(days=1)

    def name(cn):
        return x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])
    ca_key = ec.generate_private_key(ec.SECP256R1())
    ca = (x509.CertificateBuilder().subject_name(name("mrpquad test CA"))
          .issuer_name(name("mrpquad test CA")).public_key(ca_key.public_key())
          .serial_number(1).not_valid_before(now - day).not_valid_after(now + day)
          .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
          .sign(ca_key, hashes.SHA256()))
    key = ec.generate_private_key(ec.SECP256R1())
    cert = (x509.CertificateBuilder().subject_name(name("127.0.0.1"))
            .issuer_name(ca.subject).public_key(key.public_key()).serial_number(2)
            .not_valid_before(now - day).not_valid_after(now + day)
            .add_extension(x509.SubjectAlternativeName(
                [x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
            .sign(ca_key, hashes.SHA256()))
    paths = {"ca": folder / "ca.pem", "cert": folder / "cert.pem", "key": folder / "key.pem"}
    paths["ca"].write_bytes(ca.public_bytes(serialization.Encoding.PEM))
    paths["cert"].write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    paths["key"].write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                               serialization.PrivateFormat.PKCS8,
                                               serialization.NoEncryption()))
    return paths


def test_a_campaign_over_tls_with_certificate_files(tmp_path, capsys):
    pytest.importorskip("cryptography")
    from distributed.security import Security
    c = _certificates(tmp_path)
    tls = ["--tls-ca-file", str(c["ca"]), "--tls-cert", str(c["cert"]), "--tls-key",
           str(c["key"])]
    procs = _Processes()
    try:
        address = _start_cluster(tmp_path, procs, 1, tls=tls)
        assert address.startswith("tls://")
        _wait_for_workers(address, 1, Security(tls_ca_file=str(c["ca"]),
                                               tls_client_cert=str(c["cert"]),
                                               tls_client_key=str(c["key"]),
                                               require_encryption=True))
        out = tmp_path / "tls"
        # without the certificates the scheduler cannot be reached
        code = cli.main(["campaign", "so3", "--n", "2", "--duration", "1", "--scheduler",
                         address, "--connect-timeout", "2", "--out", str(out)])
        assert code == 2 and not out.exists()
        capsys.readouterr()
        code = cli.main(["campaign", "so3", "--n", "2", "--duration", "1", "--scheduler",
                         address, *tls, "--out", str(out)])
        assert code == 0, capsys.readouterr().err
    finally:
        procs.close()
    rows = _rows(out)
    assert len(rows) == 2 and all(r["worker"].startswith("tls://127.0.0.1:") for r in rows)


# --------------------------------------------------------------- bad input
@pytest.mark.parametrize("args, message", [
    (["so33"], "unknown campaign 'so33'"),
    (["so3", "--set", "K_r=-1"], "--set K_r = -1.0 violates K_r > 0"),
    (["so3", "--n", "0"], "--n = 0 violates n >= 1"),
    (["so3", "--workers", "0"], "--workers = 0 violates workers >= 1"),
    (["so3", "--timeout", "0"], "--timeout = 0 violates timeout > 0"),
    (["so3", "--scheduler", "http://127.0.0.1:1"], "give tcp://HOST:PORT or tls://HOST:PORT"),
    (["so3", "--scheduler", "tcp://127.0.0.1:{port}", "--connect-timeout", "1"],
     "cannot reach the scheduler at tcp://127.0.0.1:{port} within 1 s"),
    (["so3", "--scheduler", "tls://127.0.0.1:{port}"], "tls:// needs certificates"),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, args, message):
    port = str(_free_port())
    args = [a.replace("{port}", port) for a in args]
    message = message.replace("{port}", port)
    out = tmp_path / "out"
    t0 = time.monotonic()
    assert cli.main(["campaign", *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()
    assert time.monotonic() - t0 < 30


def test_a_malformed_spec_file_exits_2_naming_line_and_key(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('scenario = "hover-upside-down"\nn = 4\n\n[draw]\n'
                   'K_r = { dist = "uniform", low = 0.0, high = 3.0 }\n')
    out = tmp_path / "out"
    assert cli.main(["campaign", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err == (f"mrpquad: {bad} line 5: draw.K_r.low: uniform reaches 0: K_r = 0.0 "
                   f"violates K_r > 0\n")
    assert not out.exists()


def test_campaign_list(capsys):
    assert cli.main(["campaign", "--list"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("disturbance ") and "\nso3 " in text and "\nrealistic-so3 " in text
