"""The shape of model/: modules that depend one way, a parameter table that is
pure data, and each table derived rather than typed twice."""
from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from mrpquad.model import params

MODEL_DIR = Path(params.__file__).parent


def _imports(package: str) -> dict[str, set[str]]:
    """module -> the modules of ``mrpquad.<package>`` it imports (at any depth of the
    file, functions too: a deferred import is a dependency all the same)."""
    pkg_dir = MODEL_DIR.parent / package
    prefix = f"mrpquad.{package}"
    mods = {p.stem for p in pkg_dir.glob("*.py") if p.stem != "__init__"}
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m in mods:
        tree = ast.parse((pkg_dir / f"{m}.py").read_text())
        for node in ast.walk(tree):
            names: list[str] = []
            if isinstance(node, ast.ImportFrom):
                if node.level == 1:  # from . import a, b / from .a import x
                    names = [node.module] if node.module else [a.name for a in node.names]
                elif node.module and node.module.startswith(prefix):
                    rest = node.module[len(prefix):].lstrip(".")
                    names = [rest] if rest else [a.name for a in node.names]
            elif isinstance(node, ast.Import):
                names = [a.name[len(prefix) + 1:] for a in node.names
                         if a.name.startswith(prefix + ".")]
            graph[m] |= {n.split(".")[0] for n in names if n and n.split(".")[0] in mods}
    return graph


def _model_imports() -> dict[str, set[str]]:
    return _imports("model")


def _assert_acyclic(graph: dict[str, set[str]]) -> list[str]:
    """A topological order of ``graph``, or an AssertionError naming a cycle."""
    order, done = [], set()

    def visit(m, path):
        if m in path:
            raise AssertionError(f"import cycle: {' -> '.join(path[path.index(m):] + [m])}")
        if m not in done:
            for d in sorted(graph[m]):
                visit(d, path + [m])
            done.add(m)
            order.append(m)

    for m in sorted(graph):
        visit(m, [])
    return order


@pytest.mark.parametrize("package", ["sim", "codegen"])
def test_sim_and_codegen_modules_depend_one_way(package):
    """No import cycle among the modules of sim/ or codegen/ either: the two loops of
    a flight share their stop conditions through ``sim.stops``, not each other."""
    graph = _imports(package)
    assert len(graph) > 3
    _assert_acyclic(graph)
    if package == "sim":
        assert "flight" not in graph["fastloop"] and graph["stops"] == set()


def test_the_cycle_check_finds_a_cycle():
    with pytest.raises(AssertionError, match="import cycle: a -> b -> a"):
        _assert_acyclic({"a": {"b"}, "b": {"a"}})


def test_model_modules_depend_one_way():
    """No import cycle among the modules of model/ (a topological order exists), and
    the laws do not know the sampled step or the FMU ports that use them."""
    graph = _model_imports()
    _assert_acyclic(graph)
    assert {"control", "controller", "variant", "signals", "symbols"} <= set(graph)
    for law in ("control", "observer", "variant", "plant", "mrp", "ekf"):
        assert not graph[law] & {"controller", "closed_loop", "registry"}, law
    assert "control" not in graph["variant"]  # the variant builds on the vehicle, not the laws
    assert graph["params"] == set() and graph["signals"] == set()


def test_parameter_table_needs_no_casadi():
    """Reading the table imports neither CasADi nor numpy (``-X importtime`` lists
    every module a fresh interpreter imports)."""
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "mrpquad.model.params"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    imported = {line.split("|")[-1].strip() for line in done.stderr.splitlines()
                if "|" in line}
    assert "mrpquad.model" in imported
    assert not {m for m in imported if m.split(".")[0] in ("casadi", "numpy")}


def test_fmus_follow_from_the_group():
    """Which FMU exposes a parameter is a property of its group (one table), and a
    row with an unknown group is refused by name."""
    for p in params.PARAMS:
        assert p.fmus == params.GROUP_FMUS[p.group], p.name
    assert {p.group for p in params.PARAMS} == set(params.GROUP_FMUS)
    plant_names = [p.name for p in params.for_fmu("QuadrotorPlant")]
    assert plant_names == ["m", "d", "c", "r", "J_1", "J_2", "J_3", "g", "use_motor_limits",
                           "tau_motor", "drag_xy", "drag_z", "mass_error", "inertia_error",
                           "n_substeps"]
    quad = {p.name for p in params.for_fmu("Quadrotor")}
    assert set(plant_names) <= quad and {"K_p", "L", "controller_variant"} <= quad
    assert not quad & {p.name for p in params.PARAMS if p.group == "estimator"}
    with pytest.raises(ValueError, match="parameter x: unknown group 'plnt'"):
        params.Param("x", 1.0, "1", "a typo", "plnt", "test")


@pytest.mark.parametrize("fmu", ["QuadrotorPlant", "Quadrotor"])
def test_open_bounds_reach_the_model_description_honestly(fmu):
    """FMI 2.0 reads ``min``/``max`` as inclusive.  A closed bound is written as
    one; an open bound (``m > 0``, ``alpha < 1``) is not (``min="0.0"`` would claim
    that 0 is admitted): the description states it, and the C's bound table,
    which refuses it, marks it open.  (Parsed from the committed XML.)"""
    import re
    import xml.etree.ElementTree as ET

    from mrpquad.codegen import GENERATED
    root = ET.parse(GENERATED / fmu / "modelDescription.xml").getroot()
    seen_open = seen_closed = 0
    for sv in root.iter("ScalarVariable"):
        if sv.get("causality") != "parameter":
            continue
        p = params.BY_NAME[sv.get("name")]
        (typed,) = list(sv)
        assert f"({p.bounds_text}; " in sv.get("description"), p.name
        for attr, bound, is_open in (("min", p.lower, p.lower_open),
                                     ("max", p.upper, p.upper_open)):
            got = typed.get(attr)
            if bound is None or is_open:
                assert got is None, (p.name, attr, got)
                seen_open += bound is not None
            else:
                assert float(got) == bound, (p.name, attr)
                seen_closed += 1
    assert seen_open >= (2 if fmu == "QuadrotorPlant" else 20) and seen_closed >= 4
    # the C refuses the open ends: P_BOUNDS = {has_lo, lo_open, has_hi, hi_open, lo, hi}
    tables = (GENERATED / fmu / "tables.h").read_text()
    rows = re.findall(r"\{(\d), (\d), (\d), (\d), ([^,]+), ([^}]+)\}, /\* (.*?) \*/", tables)
    assert len(rows) == params.NP
    for p, (has_lo, lo_open, has_hi, hi_open, lo, hi, text) in zip(params.PARAMS, rows):
        assert text == p.bounds_text
        assert (int(has_lo), int(lo_open), int(has_hi), int(hi_open)) == (
            p.lower is not None, p.lower_open, p.upper is not None, p.upper_open), p.name
        if p.lower is not None:
            assert float(lo) == p.lower, p.name


# --------------------------------------------------------------------------
# equations written once
# --------------------------------------------------------------------------
def test_eq50_margin_is_generated_once_and_the_fmu_uses_it(quadrotor_fmu):
    """The Eq 50 margin is the generated ``control_thrust_margin`` (CasADi and its C
    agree bit for bit, and equal the closed form), and the Quadrotor FMU warns at
    initialisation exactly when that margin, with no disturbance bound, is not
    positive, on both sides of and on the boundary lambda_1 + lambda_2 = g."""
    import numpy as np

    from mrpquad.codegen.clib import CLibrary
    from mrpquad.model import registry
    f_ca = registry.get("control_thrust_margin")
    f_c = CLibrary().function("control_thrust_margin")
    rng = np.random.default_rng(50)
    for _ in range(50):
        values = {"g": rng.uniform(1, 20), "m": rng.uniform(0.1, 3),
                  "lambda_1": rng.uniform(0.1, 8), "lambda_2": rng.uniform(0.1, 8)}
        p = params.vector(values)
        dz, adz = rng.uniform(0, 5, 2)
        want = values["g"] - (values["lambda_1"] + values["lambda_2"]) \
            - (dz / values["m"] + adz)
        a, c = float(f_ca(p, dz, adz)), float(f_c(p, dz, adz)[0])
        assert a == c and a == pytest.approx(want, rel=1e-12, abs=1e-12)
    g = params.BY_NAME["g"].default
    for lam1, lam2 in ((2.5, 2.5), (g / 2, g / 2), (g / 2, g / 2 + 1e-9), (g / 2, g / 2 - 1e-9),
                       (6.0, 6.0), (0.5, g - 0.5)):
        margin = float(f_c(params.vector({"lambda_1": lam1, "lambda_2": lam2}), 0.0, 0.0)[0])
        run = quadrotor_fmu.open(lambda_1=lam1, lambda_2=lam2)
        try:
            warned = [m for s, _, m in run.messages if "Eq 50" in m]
            assert not run.errors()
        finally:
            run.close()
        assert bool(warned) == (not margin > 0), (lam1, lam2, margin, warned)
        if warned:
            assert f"= {margin:g} is not positive" in warned[0] and \
                "lambda_1 + lambda_2" in warned[0]


# --------------------------------------------------------------------------
# generated C once
# --------------------------------------------------------------------------
def test_estimator_sample_calls_the_sensor_and_the_ekf_step():
    """``estimator_sample`` is the sensors and one EKF step, bit for bit: at random
    inputs (both MRP sets, with and without an attitude solution and a shadow
    report) its outputs equal ``sensor_attitude`` followed by ``ekf_step`` on
    ``z = [sigma_meas, omega_true + gyro]``, in CasADi and in the compiled C; and
    its generated C calls those two functions instead of inlining them again."""
    import re

    import numpy as np

    from mrpquad.codegen import GENERATED
    from mrpquad.codegen.clib import CLibrary
    from mrpquad.model import estimator, registry
    lib = CLibrary()
    impls = {"CasADi": {n: registry.get(n) for n in ("estimator_sample", "sensor_attitude",
                                                     "ekf_step")},
             "C": {n: lib.function(n) for n in ("estimator_sample", "sensor_attitude",
                                                "ekf_step")}}
    rng = np.random.default_rng(7)
    seen = set()
    for i in range(300):
        s = rng.normal(0, 0.7, 3)
        x = np.r_[s if i % 4 else -s / (s @ s), rng.normal(0, 4, 3)]
        A = rng.normal(size=(6, 6))
        Pc = A @ A.T * 10.0 ** rng.uniform(-6, -1) + 1e-6 * np.eye(6)
        tau, tau_d = rng.normal(0, 0.5, 3), rng.normal(0, 0.05, 3)
        sigma_true, omega_true = rng.normal(0, 0.7, 3), rng.normal(0, 4, 3)
        noise_named = {"gyro": rng.normal(0, 0.01, 3),
                       "attitude_rotvec": rng.normal(0, 0.05, 3),
                       "use_shadow": float(rng.integers(0, 2))}
        noise = estimator.NOISE.assemble(noise_named)
        have = float(rng.integers(0, 2))
        p = params.vector({"sensor_shadow_threshold": rng.uniform(0, 1),
                           "ekf_omega_dot_std": rng.uniform(0.1, 20)})
        Ts = rng.uniform(1e-4, 1e-2)
        for kind, f in impls.items():
            def col(a):
                return np.asarray(a, float).ravel(order="F")
            x_next, P_next, z = (col(o) for o in f["estimator_sample"](
                x, Pc, tau, tau_d, sigma_true, omega_true, noise, have, p, Ts))
            sigma_meas = col(f["sensor_attitude"](sigma_true, noise_named["attitude_rotvec"],
                                                  noise_named["use_shadow"], p))
            z_want = estimator.MEASUREMENT.assemble(sigma_meas=sigma_meas,
                                                    omega_meas=omega_true + noise_named["gyro"])
            out = f["ekf_step"](x, Pc, tau, tau_d, z_want, have, p, Ts)
            for got, want in ((z, z_want), (x_next, col(out[0])), (P_next, col(out[1]))):
                assert np.all(np.isfinite(want))
                assert got.tobytes() == want.tobytes(), (kind, i)
            seen.add((have, noise_named["use_shadow"], bool(col(out[6])[0])))
    assert {(0.0, 0.0, False), (1.0, 1.0, False), (1.0, 0.0, True)} <= seen
    c = (GENERATED / "c" / "mrpquad_estimator.c").read_text()
    body = c[c.index("/* mrpquad_estimator_sample:"):]
    body = body[:body.index("\n}\n")]
    assert re.search(r"= mrpquad_sensor_attitude\(", body) and \
        re.search(r"= mrpquad_ekf_step\(", body), "estimator_sample must call, not inline"
    assert body.count("\n") < 100  # the calls and the copies, nothing of the filter itself


def test_common_subexpressions_computed_once_and_bit_for_bit(monkeypatch):
    """The exported functions are built with CasADi's ``cse`` (a subexpression the
    laws build twice, e.g. the attitude error of the paper's and the variant's inner
    loop, is computed once): fewer operations, and the same results bit for bit as
    the functions built without it, at random inputs."""
    import numpy as np

    from mrpquad.model import controller, registry
    names = ("control_sample", "ekf_step", "plant_step", "sensor_attitude")
    merged = {n: registry.get(n) for n in names}
    monkeypatch.setattr(registry, "FUNCTION_OPTIONS", {})
    registry.entries.cache_clear()
    try:
        plain = {n: registry.get(n) for n in names}
    finally:
        registry.entries.cache_clear()
    assert merged["control_sample"].n_instructions() < 0.7 * \
        plain["control_sample"].n_instructions()
    rng = np.random.default_rng(12)
    for n in names:
        f, g = merged[n], plain[n]
        assert f.n_instructions() <= g.n_instructions(), n
        for k in range(100):
            args = {}
            for i in range(f.n_in()):
                name, shape = f.name_in(i), f.size_in(i)
                if name == "p":
                    args[name] = params.vector({"controller_variant": k % 2,
                                                "use_motor_limits": (k // 2) % 2,
                                                "attitude_source": (k // 4) % 2})
                elif name in ("h", "Ts"):
                    args[name] = rng.uniform(1e-4, 1e-2)
                elif name == "P":
                    A = rng.normal(size=shape)
                    args[name] = A @ A.T * 1e-3 + 1e-4 * np.eye(shape[0])
                else:
                    args[name] = rng.normal(0, 2, shape)
            if n == "control_sample":
                args["xc"] = controller.STATES.replace(args["xc"].ravel(),
                                                       recovery_latch=k % 3 == 0,
                                                       initialised=k % 5 != 0)
            a, b = f(**args), g(**args)
            for out in a:
                assert np.asarray(a[out]).tobytes() == np.asarray(b[out]).tobytes(), (n, out, k)
