"""The package as a user installs it: one import namespace, a wheel that works
from any folder without the source tree, FMUs built into a per-user cache,
``--version``, the versions recorded in every JSON, the API, and documentation
that points only at what exists."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import numpy as np
import pytest

import mrpquad
from mrpquad import codegen
from mrpquad.model import params

REPO = Path(__file__).resolve().parent.parent


def _source_files() -> list[str]:
    """What a clean clone holds (tracked files and new ones that are not ignored)."""
    r = subprocess.run(["git", "-C", str(REPO), "ls-files", "--cached", "--others",
                        "--exclude-standard"], capture_output=True, text=True, check=True)
    return [f for f in r.stdout.splitlines() if (REPO / f).is_file()]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """A wheel built from a copy of the clean-clone files (not from this tree, so
    that nothing untracked or built here can leak into it)."""
    src = tmp_path_factory.mktemp("src")
    for f in _source_files():
        (src / f).parent.mkdir(parents=True, exist_ok=True)
        (src / f).write_bytes((REPO / f).read_bytes())
    out = tmp_path_factory.mktemp("wheel")
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                        "--no-build-isolation", "-q", "-w", str(out), str(src)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    (whl,) = out.glob("mrpquad-*.whl")
    return whl


def test_wheel_has_one_top_level_package_and_the_generated_c(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert tops == {"mrpquad", f"mrpquad-{mrpquad.__version__}.dist-info"}, tops
    for needed in ("mrpquad/generated/c/manifest.json", "mrpquad/generated/c/mrpquad_plant.c",
                   "mrpquad/generated/Quadrotor/modelDescription.xml",
                   "mrpquad/generated/QuadrotorPlant/config.h", "mrpquad/codegen/c/fmu.c",
                   "mrpquad/model/params.py", "mrpquad/sim/cli.py",
                   "mrpquad/codegen/c/flight_loop.c", "mrpquad/sim/campaigns/so3.toml"):
        assert needed in names, needed
    lic = [n for n in names if n.endswith("LICENSE")]
    assert lic, "the wheel carries no LICENSE"


def test_installed_wheel_flies_from_any_folder(wheel, tmp_path):
    target = tmp_path / "site"
    r = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target",
                        str(target), str(wheel)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    before = sorted(p.relative_to(target).as_posix() for p in target.rglob("*"))
    cache, work = tmp_path / "cache", tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("MRPQUAD_BUILD_DIR", "PYTHONPATH")}
    env.update(PYTHONPATH=str(target), XDG_CACHE_HOME=str(cache))
    script = Path(__file__).with_name("installed_copy.py")
    r = subprocess.run([sys.executable, str(script), "first"], cwd=work, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout.splitlines()[0])
    assert r.stdout.splitlines()[1] == "no model"
    assert Path(info["file"]).is_relative_to(target) and info["repo"]
    assert info["rows"] == 51 and np.isfinite(info["z"])
    assert info["version"]["mrpquad"] == mrpquad.__version__
    assert info["version"]["git_commit"] is None  # not a checkout
    build = Path(info["build"])
    assert build.parent == cache / "mrpquad"
    assert re.fullmatch(rf"{re.escape(mrpquad.__version__)}-[0-9a-f]{{16}}", build.name)
    assert {"Quadrotor.fmu", "QuadrotorPlant.fmu"} <= {p.name for p in build.iterdir()}
    assert "building the FMUs" in r.stderr  # the first use says so, once
    after = sorted(p.relative_to(target).as_posix() for p in target.rglob("*")
                   if "__pycache__" not in p.parts)
    assert after == [p for p in before if "__pycache__" not in p]  # nothing written there
    # the second use builds nothing
    r2 = subprocess.run([sys.executable, str(script), "again"], cwd=work, env=env,
                        capture_output=True, text=True, timeout=600)
    assert r2.returncode == 0 and "building" not in r2.stderr, r2.stderr
    # a campaign: its spec from the package data, its worker processes import the
    # installed package and use the same per-user build
    r3 = subprocess.run([sys.executable, "-m", "mrpquad.sim.cli", "campaign", "so3", "--n",
                         "2", "--duration", "0.2", "--workers", "1", "--no-plots", "--out",
                         "c"], cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert r3.returncode == 0 and "building" not in r3.stderr, r3.stderr
    assert (work / "c" / "results.parquet").is_file()


def test_version_option():
    r = subprocess.run([sys.executable, "-m", "mrpquad.sim.cli", "--version"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == f"mrpquad {mrpquad.__version__}"


def test_versions_name_what_produced_a_result():
    v = mrpquad.versions()
    import casadi
    import fmpy
    assert v["mrpquad"] == mrpquad.__version__ and v["casadi"] == casadi.__version__
    assert v["fmpy"] == fmpy.__version__ and v["numpy"] == np.__version__
    assert v["python"] == sys.version.split()[0] and v["platform"]
    assert re.fullmatch(r"[0-9a-f]{40}(\+dirty)?", v["git_commit"])  # this is a checkout


def test_api_fly_and_read_run_agree(tmp_path):
    run = mrpquad.fly_to("paper", tmp_path / "run", duration=0.2, plots=False)
    log = mrpquad.fly("paper", duration=0.2)
    assert run.columns[0] == "t" and run.data.shape[0] == log.n_done
    for name in ("t", "p_z", "sigma_2", "omega_hat_2", "F_1"):
        np.testing.assert_allclose(run.column(name), log.column(name), rtol=1e-9, atol=1e-12)
    assert run.units["p_z"] == "m" and run.units["omega_1"] == "rad/s" and run.units["t"] == "s"
    assert set(run.units) == set(run.columns)
    assert run.summary["versions"]["mrpquad"] == mrpquad.__version__
    with pytest.raises(KeyError, match="no column 'nope'"):
        run.column("nope")
    with pytest.raises(FileNotFoundError, match="not a run folder"):
        mrpquad.read_run(tmp_path)
    with pytest.raises(ValueError, match="K_r"):
        mrpquad.fly("paper", duration=0.01, params={"K_r": -1})
    assert "paper" in mrpquad.scenarios() and mrpquad.parameters() == params.PARAMS


def test_license_matches_pyproject():
    meta = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    assert meta["license"]["text"] == "MIT"
    assert (REPO / "LICENSE").read_text().startswith("MIT License")


# ------------------------------------------------------------ documentation
_DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
_PATH = re.compile(r"`((?:model|codegen|sim|tests|generated|docs|mrpquad|\.ci)/[\w./-]*?)`")
_MD = re.compile(r"`([\w./-]+\.md)`")
#: files the commands write into a run folder (named in the docs, not in the repository)
_OUTPUTS = {"report.md"}


@pytest.mark.parametrize("doc", _DOCS, ids=lambda p: p.name)
def test_documentation_points_only_at_files_that_exist(doc):
    text = doc.read_text()
    named = set(_PATH.findall(text)) | (set(_MD.findall(text)) - _OUTPUTS)
    assert named, f"{doc.name} names no files (the pattern is broken)"
    missing = sorted(n for n in named if not (REPO / n.rstrip("/")).exists()
                     and not (doc.parent / n).exists())
    assert not missing, f"{doc.name} points at files that do not exist: {missing}"


@pytest.mark.parametrize("doc", _DOCS, ids=lambda p: p.name)
def test_documentation_sets_only_parameters_that_exist(doc):
    text = doc.read_text()
    set_names = set(re.findall(r"--set ([A-Za-z_][\w]*)=", text)) - {"NAME"}  # placeholder
    # a parameter, or (campaigns) a start value or a group of them
    from mrpquad.sim.spec import START_GROUPS, STATE_NAMES
    known = set(params.NAMES) | set(STATE_NAMES) | set(START_GROUPS)
    assert not set_names - known, sorted(set_names - known)


def test_docstrings_point_only_at_files_in_the_repository():
    bad = []
    for f in _source_files():
        if f.endswith(".py") and not f.startswith("tests/"):
            text = (REPO / f).read_text()
            bad += [f"{f}: {m}" for m in re.findall(r"\b(?:DESIGN|NOTES)\.md|\.\./shared", text)]
    assert not bad, bad
