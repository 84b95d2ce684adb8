"""Tests of the named layouts (model/signals.py) and of their use by the model.

A layout hands out parts by name and assembles vectors by name, requiring every
field exactly once; the model reads and writes its vectors only through them.
The strongest check of that: with every layout the controller and the
closed-loop sample use shuffled, the same named inputs give the same named
outputs, bit for bit.
"""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from mrpquad.model import closed_loop, control, controller, ekf, estimator, params, plant
from mrpquad.model.signals import Layout, Signal, scalar, vector
from mrpquad.model.symbols import symbols

ABC = Layout(vector("a", "xyz", "m", "a vector"), scalar("b", "1", "a flag"),
             vector("c", "12", "N", "another"), label="abc")


# --------------------------------------------------------------------------
# the layout itself
# --------------------------------------------------------------------------
def test_names_slices_and_signals():
    assert ABC.names == ("a_x", "a_y", "a_z", "b", "c_1", "c_2")
    assert ABC.field_names == ("a", "b", "c")
    assert len(ABC) == 6 and list(ABC)[3] == Signal("b", "1", "a flag")
    assert ABC[0] == Signal("a_x", "m", "a vector, x component")
    assert (ABC.slice("a"), ABC.slice("b"), ABC.slice("c")) == (slice(0, 3), slice(3, 4),
                                                                slice(4, 6))
    assert (ABC.index("b"), ABC.index("c_2"), ABC.slice("a_y")) == (3, 5, slice(1, 2))
    with pytest.raises(KeyError, match="no signal 'd'"):
        ABC.index("d")
    with pytest.raises(KeyError, match="no field 'd'"):
        ABC.field("d")


def test_split_and_assemble_round_trip_numeric():
    v = np.arange(6.0)
    parts = ABC.split(v)
    assert list(parts) == ["a", "b", "c"]
    assert np.array_equal(parts.a, [0, 1, 2]) and parts["b"] == 3.0
    assert np.array_equal(ABC.assemble(parts), v)
    assert np.array_equal(ABC.assemble(c=[4, 5], a=[0, 1, 2], b=3), v)  # keyword order free
    assert ABC.named(v) == {"a_x": 0, "a_y": 1, "a_z": 2, "b": 3, "c_1": 4, "c_2": 5}
    assert np.array_equal(ABC.replace(v, b=9.0, c_1=7.0), [0, 1, 2, 9, 7, 5])
    assert np.array_equal(v, np.arange(6.0))  # replace copies
    # rows: (n, 3) and (n,) parts give (n, 6) rows, a scalar field also as (n, 1)
    rows = ABC.assemble(a=np.ones((4, 3)), b=np.arange(4) > 1, c=np.zeros((4, 2)))
    assert rows.shape == (4, 6) and np.array_equal(rows[:, 3], [0, 0, 1, 1])
    assert np.array_equal(ABC.get(rows, "a"), np.ones((4, 3)))
    assert np.array_equal(ABC.assemble(a=np.ones((4, 3)), b=np.ones((4, 1)),
                                       c=np.zeros((4, 2)))[:, 3], np.ones(4))


def test_split_and_assemble_symbolic():
    v = ca.SX.sym("v", 6)
    parts = ABC.split(v)
    w = ABC.assemble(a=parts.a, b=parts.b, c=parts.c)
    assert isinstance(w, ca.SX) and w.shape == (6, 1)
    assert ca.is_equal(ca.simplify(w - v), ca.SX.zeros(6), 1)
    m = ca.MX.sym("m", 6)
    assert ABC.assemble(ABC.split(m)).shape == (6, 1)
    with pytest.raises(ValueError, match="abc has 6 entries"):
        ABC.split(ca.SX.sym("short", 5))


@pytest.mark.parametrize("kwargs, message", [
    ({"a": [0, 1, 2], "b": 3}, r"missing c"),
    ({"a": [0, 1, 2], "b": 3, "c": [4, 5], "d": 1}, r"unknown d"),
    ({"b": 3, "c": [4, 5], "e": 1}, r"missing a; unknown e"),
    ({"a": [0, 1], "b": 3, "c": [4, 5]}, r"a must have 3 entries"),
    ({"a": [0, 1, 2], "b": [3, 4], "c": [4, 5]}, r"b must have 1 entries"),
])
def test_assemble_requires_every_field_exactly_once(kwargs, message):
    with pytest.raises(ValueError, match=message):
        ABC.assemble(**kwargs)
    sym = {k: ca.SX.sym(k, len(np.atleast_1d(v))) for k, v in kwargs.items()}
    with pytest.raises(ValueError, match=message.replace("entries", "entries|a column of")
                       .replace("must have", "must")):
        ABC.assemble(sym)


def test_assemble_refuses_a_name_given_twice_and_layouts_refuse_duplicates():
    with pytest.raises(ValueError, match="b given twice"):
        ABC.assemble({"a": [0, 1, 2], "b": 3}, b=3, c=[4, 5])
    with pytest.raises(ValueError, match="'a_x' is used twice"):
        Layout(vector("a", "xyz", "m", "a"), scalar("a_x", "m", "b"))
    with pytest.raises(ValueError, match="'a' is used twice"):
        Layout(scalar("a", "m", "a"), vector("a", "12", "m", "b"))
    with pytest.raises(ValueError, match="'b' is used twice"):
        ABC + Layout(scalar("b", "1", "again"))


def test_offset_select_extract():
    sub = ABC.select("b", "c")
    assert sub.names == ("b", "c_1", "c_2") and ABC.offset(sub) == 3
    with pytest.raises(ValueError, match="not a contiguous part"):
        ABC.offset(ABC.select("c", "b"))
    v = np.arange(6.0)
    assert np.array_equal(ABC.extract(v, ABC.select("c", "a")), [4, 5, 0, 1, 2])


# --------------------------------------------------------------------------
# the model's layouts
# --------------------------------------------------------------------------
def test_model_layouts_are_the_contract():
    """The vectors the FMUs expose, in the order of the names contract (DESIGN.md)."""
    assert plant.STATES.names == ("p_x", "p_y", "p_z", "v_x", "v_y", "v_z", "sigma_1",
                                  "sigma_2", "sigma_3", "omega_1", "omega_2", "omega_3",
                                  "F_act_1", "F_act_2", "F_act_3", "F_act_4")
    # the controller measures the rigid body, the start of the plant state
    assert plant.STATES.offset(plant.RIGID_BODY) == 0 and len(plant.RIGID_BODY) == 12
    assert plant.INPUTS.names == ("F_1", "F_2", "F_3", "F_4", "d_x", "d_y", "d_z",
                                  "tau_d_1", "tau_d_2", "tau_d_3")
    assert closed_loop.INPUTS.names == (
        tuple(f"{v}_d_{a}" for v in "pvajs" for a in "xyz")
        + tuple(f"{v}_hat_{i}" for v in ("sigma", "omega") for i in "123")
        + plant.DISTURBANCES.names)
    assert closed_loop.OUTPUTS.names == plant.MOTORS.names + controller.OUTPUTS.names
    assert closed_loop.OUTPUTS[0].description == (
        "motor thrust along body z, 1 component, applied (after limits) from this "
        "communication point on, held over the next step")
    # the Quadrotor FMU's C takes the disturbances as one block of the input
    assert closed_loop.INPUTS.offset(plant.DISTURBANCES) == 21
    assert plant.INPUTS.offset(plant.DISTURBANCES) == len(plant.MOTORS)
    # the estimator: its state, the measurement and the noise row of estimator_sample
    assert ekf.STATES.names == plant.STATES.select("sigma", "omega").names
    assert len(ekf.STATES) == ekf.NXA == 6
    assert estimator.MEASUREMENT.names == tuple(f"{v}_meas_{i}" for v in ("sigma", "omega")
                                                for i in "123")
    assert estimator.NOISE.names == ("gyro_1", "gyro_2", "gyro_3", "attitude_rotvec_1",
                                     "attitude_rotvec_2", "attitude_rotvec_3", "use_shadow")
    start = controller.STATES.named(controller.start())
    assert start.pop("recovery_latch") == 1.0 and start.pop("initialised") == 0.0
    assert set(start.values()) == {0.0}


def _shuffled(layout: Layout, rng) -> Layout:
    order = list(layout.fields)
    while [f.name for f in order] == list(layout.field_names):
        rng.shuffle(order)
    return Layout(*order, label=layout.label)


#: every layout that the sampled controller and the closed-loop sample read or write
SHUFFLED = [(plant, "STATES"), (plant, "RIGID_BODY"), (control, "REFERENCE"),
            (controller, "STATES"),
            (controller, "ESTIMATE"), (controller, "OUTPUTS"), (closed_loop, "INPUTS"),
            (closed_loop, "OUTPUTS")]


def _named_run(n_steps=25):
    """Fly control_sample + plant_step from the same named inputs with the current
    layouts; returns every output by its signal name, per step."""
    P = symbols()
    xc, x = ca.SX.sym("xc", len(controller.STATES)), ca.SX.sym("x", plant.NX)
    u, h = ca.SX.sym("u", closed_loop.NU), ca.SX.sym("h")
    sample = ca.Function("sample", [xc, x, u, P.p, h],
                         list(closed_loop.control_sample(xc, plant.STATES.extract(
                             x, plant.RIGID_BODY), u, P, h)))
    up = ca.SX.sym("up", plant.NU)
    step = ca.Function("step", [x, up, P.p, h], [plant.step(x, up, P, h)])
    rng = np.random.default_rng(11)
    named = []
    for variant, sigma0 in ((0, [0.1, 0.9, -0.2]), (1, [0.1, 0.9, -0.2]), (0, [0.1, 0, 0]),
                            (1, [0.05, -0.1, 0.2]),  # inverted (recovery) and upright
                            (2, [0.1, 0.9, -0.2]), (3, [0.05, -0.1, 0.2])):  # the baselines
        # with motor lag, drag and model error: every part of the state moves
        p = params.vector({"controller_variant": variant, "use_motor_limits": 1,
                           "tau_motor": 0.03, "drag_xy": 0.1, "mass_error": 0.1})
        x_named = {"p": [0.0, 0.0, 10.0], "v": [0.5, -0.2, 0.0], "sigma": sigma0,
                   "omega": [0.3, 6.0, -1.0], "F_act": [0.5, 1.0, 1.5, 2.0]}
        xv = plant.STATES.assemble(x_named)
        xcv = controller.start()
        for _ in range(n_steps):
            u_named = {"p_d": rng.normal(0, 1, 3) + [0, 0, 10], "v_d": rng.normal(0, 1, 3),
                       "a_d": rng.normal(0, 1, 3), "j_d": rng.normal(0, 1, 3),
                       "s_d": rng.normal(0, 1, 3), "sigma_hat": rng.normal(0, 0.3, 3),
                       "omega_hat": rng.normal(0, 1, 3), "d": rng.normal(0, 0.5, 3),
                       "tau_d": rng.normal(0, 0.01, 3)}
            uv = closed_loop.INPUTS.assemble(u_named)
            F, xcv, y = (np.asarray(a, float).ravel() for a in sample(xcv, xv, uv, p, 1e-3))
            upv = plant.INPUTS.assemble(F=F, d=u_named["d"], tau_d=u_named["tau_d"])
            xv = np.asarray(step(xv, upv, p, 1e-3), float).ravel()
            named.append({**controller.STATES.named(xcv), **closed_loop.OUTPUTS.named(y),
                          **{f"x.{k}": v for k, v in plant.STATES.named(xv).items()}})
    return named


def test_shuffled_layouts_give_the_same_named_outputs(monkeypatch):
    """Reorder every layout the controller step and the closed-loop sample use: the
    vectors change order, but every named output is the same, bit for bit (a
    positional read or write anywhere would mislabel at least one of them)."""
    reference = _named_run()
    rng = np.random.default_rng(3)
    for module, name in SHUFFLED:
        monkeypatch.setattr(module, name, _shuffled(getattr(module, name), rng))
    assert plant.STATES.names[:3] != ("p_x", "p_y", "p_z") or \
        controller.OUTPUTS.names[0] != "f_B"  # the layouts really moved
    shuffled = _named_run()
    assert len(shuffled) == len(reference) == 150
    recovered = set()
    for a, b in zip(reference, shuffled):
        assert a.keys() == b.keys()
        for k in a:
            assert np.float64(a[k]).tobytes() == np.float64(b[k]).tobytes(), k
        recovered.add(a["recovery"])
    assert recovered == {0.0, 1.0}  # with the recovery and without
