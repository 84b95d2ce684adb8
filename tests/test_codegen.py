"""Code generation: up to date, self-contained C, deterministic build, clear
CLI errors, and a modelDescription.xml that says what the model is.
"""
from __future__ import annotations

import os
import re
import shutil
import stat
import subprocess
import sys
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from mrpquad import codegen
from mrpquad.model import params, plant, registry, units

REPO = codegen.REPO
GENERATED = codegen.GENERATED


# ---------------------------------------------------------------- staleness
def test_check_cli_passes_on_this_tree():
    r = subprocess.run([sys.executable, "-m", "mrpquad.codegen", "--check"], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "up to date" in r.stdout


def test_stale_files_names_the_changed_file(tmp_path):
    gen = tmp_path / "generated"
    shutil.copytree(GENERATED, gen)
    assert codegen.stale_files(gen) == []
    target = gen / "c" / "mrpquad_plant.c"
    target.write_text(target.read_text() + "/* edited by hand */\n")
    assert codegen.stale_files(gen) == ["c/mrpquad_plant.c"]
    # a missing and an extra file are named too
    (gen / "QuadrotorPlant" / "config.h").unlink()
    (gen / "c" / "stray.h").write_text("/* not generated */\n")
    assert sorted(codegen.stale_files(gen)) == ["QuadrotorPlant/config.h", "c/mrpquad_plant.c",
                                                "c/stray.h"]


# ---------------------------------------------------------------- the C
ALLOWED_SYSTEM = {"<math.h>", "<string.h>", "<stdio.h>", "<stdlib.h>"}
INCLUDE = re.compile(r"^\s*#\s*include\s*(\S+)", re.M)


def test_generated_c_needs_no_casadi():
    files = sorted(GENERATED.glob("c/*.c")) + sorted(GENERATED.glob("c/*.h")) \
        + sorted(GENERATED.glob("*/*.h"))
    generated_headers = {f'"{p.name}"' for p in GENERATED.rglob("*.h")}
    assert any(p.suffix == ".c" for p in files)
    seen = set()
    for path in files:
        text = path.read_text()
        for inc in INCLUDE.findall(text):
            seen.add(inc)
            assert "casadi" not in inc.lower(), f"{path.name} includes {inc}"
            assert inc in ALLOWED_SYSTEM or inc in generated_headers, \
                f"{path.relative_to(GENERATED)} includes {inc}"
    assert "<math.h>" in seen  # the pattern does find the includes


# ---------------------------------------------------------------- the build
def _zip_members(path: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(path) as zf:
        return {i.filename: zf.read(i) for i in zf.infolist()}


def test_build_is_deterministic(tmp_path):
    dirs = [tmp_path / "one", tmp_path / "two"]
    with ThreadPoolExecutor(2) as pool:  # the work is in the compiler processes
        outs = list(pool.map(lambda d: codegen.build_all(build=d, regenerate=False), dirs))
    names = [sorted(p.name for p in out) for out in outs]
    assert names[0] == names[1] and "QuadrotorPlant.fmu" in names[0]
    for a, b in zip(sorted(outs[0]), sorted(outs[1])):
        if a.suffix == ".fmu":
            ma, mb = _zip_members(a), _zip_members(b)
            assert ma.keys() == mb.keys()
            for member in ma:
                assert ma[member] == mb[member], f"{a.name}: {member} differs"
        assert a.read_bytes() == b.read_bytes(), f"{a.name} differs between two builds"
    members = _zip_members(dirs[0] / "QuadrotorPlant.fmu")
    md = members["modelDescription.xml"].decode()
    guid = re.search(r'guid="([^"]+)"', md).group(1)
    config = (GENERATED / "QuadrotorPlant" / "config.h").read_text()
    assert re.search(r'#define MODEL_GUID "([^"]+)"', config).group(1) == guid
    assert re.fullmatch(r"\{[0-9a-f]{8}(-[0-9a-f]{4}){3}-[0-9a-f]{12}\}", guid)
    assert members["sources/config.h"].decode() == config
    assert md == (GENERATED / "QuadrotorPlant" / "modelDescription.xml").read_text()


# ---------------------------------------------------------------- CLI errors
@pytest.fixture
def repo_copy(tmp_path):
    """A copy of generated/: the CLI run with ``--generated`` regenerates the
    copy, never the package's own generated/."""
    root = tmp_path / "repo"
    shutil.copytree(GENERATED, root / "generated", ignore=shutil.ignore_patterns("__pycache__"))
    return root


def _snapshot(folder: Path) -> dict:
    return {p.relative_to(folder).as_posix(): (p.stat().st_mtime_ns, p.read_bytes())
            for p in folder.rglob("*") if p.is_file()}


def _run_cli(root: Path, cc: str, out: Path):
    env = dict(os.environ, CC=cc)
    env.pop("PYTHONPATH", None)
    before = _snapshot(GENERATED)
    r = subprocess.run([sys.executable, "-m", "mrpquad.codegen", "--out", str(out),
                        "--generated", str(root / "generated")], cwd=root,
                       env=env, capture_output=True, text=True, timeout=300)
    assert _snapshot(GENERATED) == before  # the repository's generated/ is untouched
    assert codegen.stale_files(root / "generated") == []  # the copy was regenerated alike
    return r


def test_cli_reports_a_missing_compiler(repo_copy, tmp_path):
    out = tmp_path / "out"
    r = _run_cli(repo_copy, "/nonexistent/cc", out)
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "compiler" in lines[0] and "/nonexistent/cc" in lines[0]
    assert "Traceback" not in r.stderr
    assert not (out.exists() and list(out.glob("*.fmu")))


@pytest.mark.parametrize("says", ["fakecc: error: simulated compiler failure", None])
def test_cli_reports_a_failing_compiler(repo_copy, tmp_path, says):
    fake = tmp_path / "fakecc"
    fake.write_text("#!/bin/sh\n" + (f"echo '{says}' >&2\n" if says else "") + "exit 1\n")
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    out = tmp_path / "out"
    r = _run_cli(repo_copy, str(fake), out)
    assert r.returncode != 0
    assert "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert lines and "fakecc failed (exit 1)" in lines[0]
    if says:  # the compiler's own words follow
        assert lines[1:] == [says]
    else:  # a silent failure is still one complete line
        assert lines == [lines[0]] and lines[0].endswith("(no output)")
    assert not (out.exists() and list(out.glob("*.fmu")))


# ---------------------------------------------------------------- modelDescription
def test_model_description_parameters_and_units(plant_fmu):
    md = plant_fmu.md
    declared = {u.name: u for u in md.unitDefinitions}
    variables = plant_fmu.variables
    table = params.for_fmu("QuadrotorPlant")
    assert {"m", "d", "c", "r", "J_1", "J_2", "J_3", "g", "use_motor_limits",
            "n_substeps"} <= {p.name for p in table}
    for p in table:
        v = variables.get(p.name)
        assert v is not None, f"parameter {p.name} missing"
        assert (v.causality, v.variability, v.type) == ("parameter", "fixed", p.type)
        assert v.description.startswith(p.description) and p.bounds_text in v.description
        if p.type == "Real":
            assert v.unit == p.unit, p.name
            assert float(v.start) == p.default, p.name
        else:  # FMI 2.0 Integers carry no unit
            assert int(v.start) == p.default, p.name
        # FMI's min/max are inclusive: only closed bounds are written as such
        for attr, bound in (("min", None if p.lower_open else p.lower),
                            ("max", None if p.upper_open else p.upper)):
            got = getattr(v, attr)
            assert (got is None) if bound is None else float(got) == bound, (p.name, attr)
    # states and inputs with the model's units
    for s in plant.STATES + plant.INPUTS:
        assert variables[s.name].unit == s.unit, s.name
    for s in plant.STATES:
        assert variables[f"der({s.name})"].derivative.name == s.name
    # every unit used is declared, with the SI exponents of model/units.py
    for v in md.modelVariables:
        if v.type == "Real":
            assert v.unit in declared, f"{v.name}: unit {v.unit} not in UnitDefinitions"
    for name, u in declared.items():
        exps, factor = units.UNITS[name]
        for base in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
            assert getattr(u.baseUnit, base) == exps.get(base, 0), (name, base)
        assert u.baseUnit.factor == factor


def test_derivative_dependencies_match_casadi_sparsity(plant_fmu):
    f = registry.get("plant_ode")
    x, u, p = ca.SX.sym("x", plant.NX), ca.SX.sym("u", plant.NU), ca.SX.sym("p", params.NP)
    sp = ca.jacobian(f(x, u, p), ca.vertcat(x, u)).sparsity()
    knowns = [s.name for s in plant.STATES + plant.INPUTS]
    index = {v.name: i for i, v in enumerate(plant_fmu.md.modelVariables)}
    deps = {d.variable.name: [v.name for v in d.dependencies]
            for d in plant_fmu.md.derivatives}
    assert list(deps) == [f"der({s.name})" for s in plant.STATES]
    rows, cols = sp.get_triplet()
    want = {f"der({s.name})": set() for s in plant.STATES}
    for r, c in zip(rows, cols):
        want[f"der({plant.STATES[r].name})"].add(knowns[c])
    for der, names in deps.items():
        assert set(names) == want[der], der
        assert [index[n] for n in names] == sorted(index[n] for n in names)
    # numerically: what really moves der(x) is declared, and everything declared
    # moves it somewhere (finite differences at random points)
    rng = np.random.default_rng(3)
    seen = {der: set() for der in deps}
    for k in range(6):
        x0 = np.concatenate([rng.normal(size=6), rng.uniform(-0.5, 0.5, 3), rng.normal(size=3),
                             rng.uniform(0.5, 3, 4)])
        u0 = np.concatenate([rng.uniform(0.5, 3, 4), rng.normal(size=6)])
        # the structure covers both motor models: with lag (the forces from F_act, which
        # follows F) and without (the forces from F, der(F_act) = 0); drag on
        pv = params.vector({"use_motor_limits": int(rng.integers(0, 2)),
                            "tau_motor": 0.05 * (k % 2), "drag_xy": 0.1, "drag_z": 0.05})
        z0 = np.concatenate([x0, u0])
        f0 = np.asarray(f(x0, u0, pv)).ravel()
        for j, name in enumerate(knowns):
            z = z0.copy()
            z[j] += 1e-6
            df = (np.asarray(f(z[:plant.NX], z[plant.NX:], pv)).ravel() - f0) / 1e-6
            for i in np.flatnonzero(np.abs(df) > 1e-6):
                der = f"der({plant.STATES[i].name})"
                assert name in deps[der], f"{der} depends on {name}, not declared"
                seen[der].add(name)
    assert seen == {der: set(names) for der, names in deps.items()}
