"""The named ``casadi.Function``s that codegen exports to C.

Each entry is built from the model modules with named inputs and outputs; the
C symbol of a function is ``mrpquad_<name>`` and it lives in the generated
file ``generated/c/mrpquad_<module>.c``.  :func:`get` returns the function by
its short name (``get("plant_ode")``) for evaluation in Python.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca

from . import closed_loop, control, ekf, estimator, mrp, plant
from .symbols import symbols

PREFIX = "mrpquad_"


@dataclass(frozen=True)
class Entry:
    module: str
    function: ca.Function

    @property
    def name(self) -> str:
        return self.function.name()[len(PREFIX):]


#: CasADi options of every exported SX function.  ``cse``: common subexpressions
#: are computed once (the laws build the same subexpression more than once, e.g. the
#: paper's and the variant's inner loop share the attitude error and feed-forward,
#: and R(sigma) is rebuilt in each RK4 stage); merging identical operations on
#: identical operands leaves every result bit for bit as it was.
FUNCTION_OPTIONS = {"cse": True}


def _fn(name: str, inputs: dict, outputs: dict) -> ca.Function:
    # outputs densified: the C writes every entry, column-major
    return ca.Function(PREFIX + name, list(inputs.values()),
                       [ca.densify(v) for v in outputs.values()], list(inputs), list(outputs),
                       FUNCTION_OPTIONS)


def _mrp() -> list[ca.Function]:
    s = ca.SX.sym("sigma", 3)
    sc = ca.SX.sym("sigma_c", 3)
    u = ca.SX.sym("u", 3)
    Pc = ca.SX.sym("P", 6, 6)
    Pc9 = ca.SX.sym("P", 9, 9)
    return [
        _fn("mrp_R", {"sigma": s}, {"R": mrp.R(s)}),
        _fn("mrp_G", {"sigma": s}, {"G": mrp.G(s)}),
        _fn("mrp_G_inv", {"sigma": s}, {"G_inv": mrp.G_inv(s)}),
        _fn("mrp_shadow", {"sigma": s}, {"sigma_s": mrp.shadow(s)}),
        _fn("mrp_switch", {"sigma": s}, {"sigma_out": mrp.switch(s)}),
        _fn("mrp_shadow_jacobian", {"sigma": s}, {"S": mrp.shadow_jacobian(s)}),
        _fn("mrp_shadow_covariance", {"sigma": s, "P": Pc},
            {"P_s": mrp.shadow_covariance(s, Pc)}),
        # the same for the EKF state with the gyro bias, [sigma, omega, b] (issue 11)
        _fn("mrp_shadow_covariance_9", {"sigma": s, "P": Pc9},
            {"P_s": mrp.shadow_covariance(s, Pc9)}),
        _fn("mrp_relative", {"sigma": s, "sigma_c": sc},
            {"sigma_e": mrp.relative(s, sc)}),
        _fn("mrp_from_thrust", {"u": u}, {"sigma_d": mrp.from_thrust_direction(u)}),
        _fn("mrp_tilt", {"sigma": s}, {"tilt": mrp.tilt(s)}),
    ]


def _plant() -> list[ca.Function]:
    P = symbols()
    x = ca.SX.sym("x", plant.NX)
    u = ca.SX.sym("u", plant.NU)
    dx = ca.SX.sym("dx", plant.NX)
    du = ca.SX.sym("du", plant.NU)
    dp = ca.SX.sym("dp", P.p.numel())
    xdot_bar = ca.SX.sym("xdot_bar", plant.NX)
    h = ca.SX.sym("h")
    F = ca.SX.sym("F", 4)
    xdot = plant.ode(x, u, P)
    jvp = ca.jtimes(xdot, ca.vertcat(x, u), ca.vertcat(dx, du))
    # reverse mode: xdot_bar' [d xdot/dx, d xdot/du, d xdot/dp] in one sweep
    vjp = ca.jtimes(xdot, ca.vertcat(x, u, P.p), xdot_bar, True)
    F_applied = plant.limit_motors(F, P)
    f_B, tau = plant.wrench(F_applied, P)
    return [
        _fn("plant_ode", {"x": x, "u": u, "p": P.p}, {"xdot": xdot}),
        _fn("plant_ode_jvp", {"x": x, "u": u, "p": P.p, "dx": dx, "du": du},
            {"dxdot": jvp}),
        # the parameter direction (FMI 3.0 Initialization Mode, where the
        # parameters are knowns): d xdot/dp dp
        _fn("plant_ode_jvp_p", {"x": x, "u": u, "p": P.p, "dp": dp},
            {"dxdot": ca.jtimes(xdot, P.p, dp)}),
        _fn("plant_ode_vjp", {"x": x, "u": u, "p": P.p, "xdot_bar": xdot_bar},
            {"x_bar": vjp[:plant.NX], "u_bar": vjp[plant.NX:plant.NX + plant.NU],
             "p_bar": vjp[plant.NX + plant.NU:]}),
        _fn("plant_step", {"x": x, "u": u, "p": P.p, "h": h},
            {"x_next": plant.step(x, u, P, h)}),
        _fn("plant_wrench", {"F": F, "p": P.p},
            {"F_applied": F_applied, "f_B": f_B, "tau": tau}),
        _fn("plant_invariants", {"x": x, "p": P.p},
            {"H_I": plant.angular_momentum_inertial(x, P),
             "E_rot": plant.rotational_energy(x, P)}),
    ]


def _ekf() -> list[ca.Function]:
    P = symbols()
    x = ca.SX.sym("x", ekf.NXA)
    tau = ca.SX.sym("tau", 3)
    tau_d = ca.SX.sym("tau_d", 3)
    Pc = ca.SX.sym("P", ekf.NXA, ekf.NXA)
    Q = ca.SX.sym("Q", ekf.NW, ekf.NW)
    Ts = ca.SX.sym("Ts")
    xn, Pn = ekf.predict(x, Pc, tau, tau_d, Q, P, Ts)
    xb = ca.SX.sym("x", ekf.NXB)
    return [
        _fn("ekf_f", {"x": x, "tau": tau, "tau_d": tau_d, "p": P.p},
            {"xdot": ekf.f(x, tau, tau_d, P)}),
        _fn("ekf_jacobian", {"x": x, "tau": tau, "tau_d": tau_d, "p": P.p},
            {"F": ekf.F(x, tau, tau_d, P)}),
        _fn("ekf_H", {"x": x}, {"H": ekf.H()}),
        _fn("ekf_predict",
            {"x": x, "P": Pc, "tau": tau, "tau_d": tau_d, "Q": Q, "p": P.p, "Ts": Ts},
            {"x_next": xn, "P_next": Pn}),
        # the filter with the gyro bias in its state (issue 11)
        _fn("ekf_bias_f", {"x": xb, "tau": tau, "tau_d": tau_d, "p": P.p},
            {"xdot": ekf.f(xb, tau, tau_d, P, True)}),
        _fn("ekf_bias_jacobian", {"x": xb, "tau": tau, "tau_d": tau_d, "p": P.p},
            {"F": ekf.F(xb, tau, tau_d, P, True)}),
    ]


def _control() -> list[ca.Function]:
    P = symbols()
    xc = ca.SX.sym("xc", closed_loop.NZ)
    x = ca.SX.sym("x", len(plant.RIGID_BODY))
    u = ca.SX.sym("u", closed_loop.NU)
    h = ca.SX.sym("h")
    d_z, a_dz = ca.SX.sym("d_z_bound"), ca.SX.sym("a_dz_bound")
    F, xc_next, y = closed_loop.control_sample(xc, x, u, P, h)
    return [
        _fn("control_sample", {"xc": xc, "x": x, "u": u, "p": P.p, "h": h},
            {"F": F, "xc_next": xc_next, "y": y}),
        # Eq 50, checked by the Quadrotor FMU at initialisation (quadrotor_model.c)
        _fn("control_thrust_margin", {"p": P.p, "d_z_bound": d_z, "a_dz_bound": a_dz},
            {"margin": control.thrust_margin(P, d_z, a_dz)}),
        _fn("control_step_bound", {"p": P.p},
            {"h_max": closed_loop.step_bound(P), "rates": closed_loop.rate_loop_rates(P)}),
    ]


def _estimator() -> list[ca.Function]:
    sensor, step, bias_step = (_fn(name, inputs, outputs)
                               for name, inputs, outputs in estimator.exports())
    # calls sensor and step (CasADi call nodes): their C once, called, not inlined again
    return [sensor, step, bias_step,
            estimator.sample_function(sensor, step, PREFIX + "estimator_sample"),
            estimator.sample_function(sensor, bias_step, PREFIX + "estimator_bias_sample")]


#: module name -> factory; the order is the order of generation.
MODULES = {"mrp": _mrp, "plant": _plant, "ekf": _ekf, "control": _control,
           "estimator": _estimator}


@lru_cache(maxsize=None)
def entries() -> tuple[Entry, ...]:
    """Every exported function, in generation order."""
    return tuple(Entry(mod, fn) for mod, make in MODULES.items() for fn in make())


def get(name: str) -> ca.Function:
    """The function with short name ``name`` (without the ``mrpquad_`` prefix)."""
    for e in entries():
        if e.name == name:
            return e.function
    raise KeyError(f"no generated function named {name!r}; "
                   f"known: {', '.join(e.name for e in entries())}")
