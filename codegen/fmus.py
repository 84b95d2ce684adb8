"""What each FMU is: its variables (derived from the model's tables), its model
C file and the generated CasADi modules it is built from.

The value references follow the order of :attr:`FmuSpec.variables`, so they
are stable as long as the tables are: in FMI 2.0 Reals and Integers are
counted separately from 0; in FMI 3.0 all variables share one space, the
independent variable ``time`` is 0 and variable i of :attr:`FmuSpec.variables`
is i + 1 (:meth:`FmuSpec.value_reference`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from mrpquad.model import closed_loop, controller, params, plant

#: unit of the time derivative of a quantity of the given unit
DERIVATIVE_UNITS = {"m": "m/s", "m/s": "m/s2", "1": "1/s", "rad/s": "rad/s2", "N": "N/s"}


@dataclass(frozen=True)
class Var:
    name: str
    type: str            # "Real" | "Integer"
    causality: str       # "parameter" | "input" | "output" | "local" | "independent"
    variability: str     # "fixed" | "continuous"
    kind: str            # C storage: STATE | DERIV | INPUT | PARAM | OUTPUT | TIME
    index: int           # index within that storage
    unit: str
    description: str
    start: float | None = None
    initial: str | None = None
    lower: float | None = None
    upper: float | None = None
    derivative_of: str | None = None
    #: a continuous state that the FMU reinitialises at events (Model Exchange:
    #: the event update changes it; FMI 3.0 ``reinit="true"``)
    reinit: bool = False


@dataclass(frozen=True)
class Capabilities:
    """What a model implements.  Rendered into ``config.h`` as ``HAS_*`` flags, so
    the shared C layer (codegen/c/fmu.c, fmi2Functions.c) compiles and calls only
    the hooks the model has (codegen/c/fmu.h), and into ``modelDescription.xml``
    (the interfaces and their capability attributes)."""

    #: Model Exchange interface: ``model_derivatives`` (x_dot)
    model_exchange: bool = False
    #: exact directional derivatives of x_dot (Model Exchange): ``model_jvp``
    directional_derivatives: bool = False
    #: exact adjoint derivatives of x_dot (Model Exchange, FMI 3.0
    #: fmi3GetAdjointDerivative): ``model_vjp``
    adjoint_derivatives: bool = False
    #: derivatives of x_dot with respect to the parameters (FMI 3.0
    #: Initialization Mode, where the parameters are knowns): ``model_jvp_p``
    parameter_derivatives: bool = False
    #: step events after a completed integrator step (Model Exchange):
    #: ``model_event_update``
    step_events: bool = False
    #: a discrete-time part sampled at every communication point (a controller):
    #: ``model_sample`` computes the outputs, the held input of the continuous
    #: part and the next discrete state from the current state and inputs
    sampled_part: bool = False
    #: checks at fmi2ExitInitializationMode (warnings, the step-size bound):
    #: ``model_initialize``
    initialize_hook: bool = False


@dataclass(frozen=True)
class FmuSpec:
    identifier: str
    description: str
    model_c: str                     # hand-written hooks in codegen/c/
    casadi_modules: tuple[str, ...]  # generated/c/mrpquad_<module>.c it needs
    capabilities: Capabilities
    variables: tuple[Var, ...]
    nz: int = 0
    z_start: tuple[float, ...] = ()
    z_names: tuple[str, ...] = ()
    #: size of the held input of the continuous part (``sampled_part``)
    n_hold: int = 0
    #: log categories of the model's own messages (name, description); the
    #: shared layer's are added by codegen (generate.SHARED_LOG_CATEGORIES)
    log_categories: tuple[tuple[str, str], ...] = ()
    default_step: float = 1e-3
    default_stop: float = 10.0
    extra_defines: dict = field(default_factory=dict)

    @property
    def model_exchange(self) -> bool:
        return self.capabilities.model_exchange

    @property
    def reals(self) -> list[Var]:
        return [v for v in self.variables if v.type == "Real"]

    @property
    def integers(self) -> list[Var]:
        return [v for v in self.variables if v.type == "Integer"]

    def of_kind(self, kind: str) -> list[Var]:
        """Variables stored in one C array (``INPUT``, ``OUTPUT``, ...), by index."""
        out = sorted((v for v in self.variables if v.kind == kind), key=lambda v: v.index)
        assert [v.index for v in out] == list(range(len(out))), f"{kind} indices not dense"
        return out

    def value_reference(self, name: str, fmi_version: int = 2) -> int:
        """The value reference of ``name``: FMI 2.0 counts Reals and Integers
        apart from 0; FMI 3.0 has one space with ``time`` at 0."""
        if fmi_version == 3:
            if name == TIME.name:
                return 0
            return 1 + self.variables.index(self.var(name))
        v = self.var(name)
        same = self.reals if v.type == "Real" else self.integers
        return same.index(v)

    def var(self, name: str) -> Var:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(f"{self.identifier} has no variable {name!r}")


#: FMI 3.0's independent variable (value reference 0 of every FMI 3.0 FMU; the
#: FMI 2.0 FMUs have none): the instance's time
TIME = Var("time", "Real", "independent", "continuous", "TIME", 0, "s",
           "simulation time (the independent variable)")


def _state_vars(start: dict[str, float] | None = None,
                reinit: tuple[str, ...] = ()) -> list[Var]:
    start = start or {}
    return [Var(s.name, "Real", "output", "continuous", "STATE", i, s.unit, s.description,
                start=start.get(s.name, 0.0), initial="exact", reinit=s.name in reinit)
            for i, s in enumerate(plant.STATES)]


def _derivative_vars() -> list[Var]:
    return [Var(f"der({s.name})", "Real", "local", "continuous", "DERIV", i,
                DERIVATIVE_UNITS[s.unit], f"time derivative of {s.name}",
                derivative_of=s.name)
            for i, s in enumerate(plant.STATES)]


def _input_vars(signals=plant.INPUTS) -> list[Var]:
    return [Var(s.name, "Real", "input", "continuous", "INPUT", i, s.unit, s.description,
                start=0.0)
            for i, s in enumerate(signals)]


def _output_vars(signals) -> list[Var]:
    return [Var(s.name, "Real", "output", "continuous", "OUTPUT", i, s.unit, s.description)
            for i, s in enumerate(signals)]


def _param_vars(fmu: str) -> list[Var]:
    """The FMU's parameters.  FMI reads ``min``/``max`` as inclusive, so only a closed
    bound becomes one; an open bound (``m > 0``) is stated in the description (the
    ``bounds_text``) and refused by the C (``P_BOUNDS``), never written as ``min="0.0"``."""
    out = []
    for p in params.for_fmu(fmu):
        out.append(Var(p.name, p.type, "parameter", "fixed", "PARAM", params.INDEX[p.name],
                       p.unit, f"{p.description} ({p.bounds_text}; {p.source})",
                       start=p.default, initial="exact",
                       lower=None if p.lower_open else p.lower,
                       upper=None if p.upper_open else p.upper))
    return out


#: the states the plant's event update changes (the MRP's shadow switch)
_SHADOW_SWITCHED = tuple(s.name for s in plant.STATES.field("sigma").signals)


def plant_fmu() -> FmuSpec:
    """``QuadrotorPlant``: the vehicle alone (README, "The FMUs"), ME and CS."""
    return FmuSpec(
        identifier="QuadrotorPlant",
        description="MRP quadrotor rigid-body plant (Eq 7-10) with motor limits; "
                    "fixed-step RK4 Co-Simulation and Model Exchange",
        model_c="plant_model.c",
        casadi_modules=("mrp", "plant"),
        capabilities=Capabilities(model_exchange=True, directional_derivatives=True,
                                  adjoint_derivatives=True, parameter_derivatives=True,
                                  step_events=True),
        # the step event switches the MRP to its shadow set (plant_model.c)
        variables=tuple(_state_vars(reinit=_SHADOW_SWITCHED)
                        + _derivative_vars() + _input_vars()
                        + _param_vars("QuadrotorPlant")),
        log_categories=(("logEvents", "MRP shadow-set switches (Model Exchange step "
                                      "events)"),),
    )


def quadrotor_fmu() -> FmuSpec:
    """``Quadrotor``: plant plus the paper's controller (README, "The FMUs"), CS only.

    The controller is sampled at every communication point t_k: the outputs
    F_1..F_4, f_B, tau_*, phi and recovery read at t_k are those of the sample at
    t_k, from the state and the inputs at t_k, and fmi2DoStep holds exactly that
    sample over [t_k, t_k + h]."""
    return FmuSpec(
        identifier="Quadrotor",
        description="MRP quadrotor with the paper's controller (observers, bounded outer "
                    "loop, command filter, nonlinear PID inner loop, up-down recovery, "
                    "mixer and motor limits); the outputs at a communication point are "
                    "the controller's sample there, held over the next step while the "
                    "plant is integrated by fixed-step RK4",
        model_c="quadrotor_model.c",
        casadi_modules=("plant", "control"),
        capabilities=Capabilities(sampled_part=True, initialize_hook=True),
        variables=tuple(_state_vars() + _input_vars(closed_loop.INPUTS)
                        + _output_vars(closed_loop.OUTPUTS) + _param_vars("Quadrotor")),
        nz=closed_loop.NZ,
        z_start=tuple(float(z) for z in controller.start()),
        z_names=controller.STATES.names,
        n_hold=plant.NU,  # the plant input [F, d, tau_d] held over the step
        default_stop=40.0,
        extra_defines=_plant_input_defines(),
    )


def _plant_input_defines() -> dict:
    """Sizes of the plant input ``[F, d, tau_d]`` that quadrotor_model.c assembles: the
    held thrusts, then the disturbances copied as one block of the FMU input from
    ``U_<first disturbance>``; and that the controller's measurement, the rigid-body
    state, is the start of the plant state (quadrotor_model.c passes ``x`` itself).
    Refuses layouts for which either would mislabel."""
    if plant.INPUTS.offset(plant.DISTURBANCES) != len(plant.MOTORS):
        raise ValueError("the plant input must be the motor thrusts, then the disturbances")
    closed_loop.INPUTS.offset(plant.DISTURBANCES)  # one block of the Quadrotor input
    if plant.STATES.offset(plant.RIGID_BODY) != 0:
        # the controller reads the rigid-body state as the first entries of x
        raise ValueError("the plant state must begin with the rigid-body state")
    return {"N_MOTORS": len(plant.MOTORS), "N_DISTURBANCES": len(plant.DISTURBANCES),
            "N_PLANT_U": plant.NU}


def all_fmus() -> list[FmuSpec]:
    return [plant_fmu(), quadrotor_fmu()]
