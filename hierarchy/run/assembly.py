"""Assembling one episode's layers from a RunConfig: scenario, ego route, perception, supervisor, controller, Stack."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from controllers.brake_steer import BrakeSteering
from controllers.faults import ControlFaults
from controllers.health import ActuatorMonitor
from controllers.mpc_common import GuardedMpc, MpcConfig
from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import VehicleParams
from hierarchy.faults import Fault, random_faults
from hierarchy.layers import Controller, Perception, RoutePlanner, Supervisor, TacticalPolicy
from hierarchy.run.config import CONTROLLERS, RunConfig
from hierarchy.seeding import derive_seed
from hierarchy.stack import Stack
from hierarchy.supervisor import PassThroughSupervisor, SafetySupervisor
from hierarchy.validation import SpecError, build_with, import_attribute
from perception.oracle import GroundTruthOracle
from perception.pipeline import SensorTracker
from planners.route import ShortestPathRoutePlanner
from planners.tactical.fsm import FsmPolicy
from planners.trajectory.planner import FrenetPlanner
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import Scenario, load_scenario


def resolve_scenario(config: RunConfig) -> Scenario:
    """The scenario with the run's duration and density applied."""
    overrides: dict[str, Any] = {}
    if config.duration_s is not None:
        overrides["duration_s"] = config.duration_s
    if config.density_veh_h_lane is not None:
        overrides["density_veh_h_lane"] = config.density_veh_h_lane
    if config.warmup_s is not None:
        overrides["warmup_s"] = config.warmup_s
    if isinstance(config.scenario, Scenario):
        return config.scenario.with_options(**overrides) if overrides else config.scenario
    return load_scenario(config.scenario, **overrides)


RANDOM_DESTINATION = "random"


def plan_ego_route(scenario: Scenario, road: Road, planner: RoutePlanner | None = None,
                   seed: int = 0) -> tuple[str, ...]:
    """The scenario's ego route, or the strategic layer's route from origin to destination (fastest by default);
    destination ``random``: an exit of the net reachable from the origin, drawn from the run seed."""
    if scenario.ego_route:
        return tuple(scenario.ego_route)
    if not (scenario.ego_origin and scenario.ego_destination):
        raise ScenarioError(f"scenario '{scenario.name}' gives neither ego_route nor ego_origin and ego_destination "
                            "(on the command line: --ego-route E1,E2,... or --origin and --destination)")
    planner = planner or ShortestPathRoutePlanner(max_turn_curvature_1pm=road.max_turn_curvature_1pm)
    try:
        destination = scenario.ego_destination
        if destination == RANDOM_DESTINATION:
            ours = planner if isinstance(planner, ShortestPathRoutePlanner) \
                else ShortestPathRoutePlanner(max_turn_curvature_1pm=road.max_turn_curvature_1pm)
            exits = [e for e in ours.exits(road.net, scenario.ego_origin) if e != scenario.ego_origin]
            if not exits:
                raise ValueError(f"no exit of the net can be reached from edge '{scenario.ego_origin}'")
            destination = exits[int(np.random.default_rng(derive_seed(seed, "destination")).integers(len(exits)))]
        return planner.route(road.net, scenario.ego_origin, destination).edges
    except ValueError as err:
        raise ScenarioError(f"scenario '{scenario.name}': {err} ({road.net_file})") from err


def build_controller(name: str | Controller, params: VehicleParams, mpc: MpcConfig) -> Controller:
    """A controller by name: the OSQP LTV-MPC (default), CasADi NMPC (ipopt or real-time iteration), pure pursuit;
    or one of the user's: ``module:attribute`` of a controller, or of a class or factory making one (given the
    vehicle's parameters when it takes ``params``), or the object itself."""
    if not isinstance(name, str) or ":" in name:
        return _user_controller(name, params)
    if name == "osqp":
        from controllers.mpc_osqp import LtvMpcOsqp

        return LtvMpcOsqp(params, mpc)
    if name in ("casadi-ipopt", "casadi-rti"):
        from controllers.mpc_casadi import NonlinearMpcCasadi

        return NonlinearMpcCasadi(params, mpc, mode=name.split("-")[1])
    if name == "pure-pursuit":
        return PurePursuitController(params)
    raise ValueError(f"unknown controller '{name}': available: {', '.join(CONTROLLERS)}")


def _user_controller(spec: str | Controller, params: VehicleParams) -> Controller:
    what = f"controller '{spec}'" if isinstance(spec, str) else f"controller {spec!r}"
    target = import_attribute(spec, what) if isinstance(spec, str) else spec
    if isinstance(target, type) or (callable(target) and not hasattr(target, "control")):
        target = build_with(target, (), what, params=params)
    if not callable(getattr(target, "control", None)):
        raise SpecError(f"{what} is not a controller: give an object with control(ego, trajectory) -> Command, or a "
                        f"class or factory that makes one; got {target!r}")
    return target


def build_perception(config: RunConfig, duration_s: float) -> Perception:
    """The sensor model (with the run's faults) and tracker (default), or the ground-truth oracle for ablations."""
    if config.perception == "oracle":
        return GroundTruthOracle()
    faults = config.sensing.sensor.faults + run_faults(config, duration_s)
    sensing = replace(config.sensing, sensor=replace(config.sensing.sensor, faults=faults))
    return SensorTracker(sensing, seed=derive_seed(config.seed, "sensor"))


def build_supervisor(config: RunConfig) -> Supervisor:
    """The safety supervisor with the FSM as its fallback (default), or none (the ablation)."""
    if config.supervisor == "none":
        return PassThroughSupervisor()
    return SafetySupervisor(config.safety, fallback=FsmPolicy())


def run_faults(config: RunConfig, duration_s: float) -> tuple[Fault, ...]:
    """The run's faults: those it names and, with ``random_faults``, one drawn from its seed."""
    drawn = random_faults(derive_seed(config.seed, "faults"), duration_s, config.random_fault_kinds) \
        if config.random_faults else ()
    return config.faults + drawn


def build_control_faults(config: RunConfig, duration_s: float) -> ControlFaults:
    """The run's solver and actuator faults (times from the episode's start)."""
    return ControlFaults(run_faults(config, duration_s), seed=derive_seed(config.seed, "control_faults"))


def build_stack(config: RunConfig, policy: TacticalPolicy, duration_s: float,
                control_faults: ControlFaults | None = None) -> Stack:
    """The Stack of one episode: ``policy`` behind the run's supervisor, planner, controller and perception."""
    planner = FrenetPlanner(replace(config.planner, cg_to_rear_m=config.vehicle.cg_to_rear_m))
    controller = build_controller(config.controller, config.vehicle, config.mpc)
    if control_faults is not None and isinstance(controller, GuardedMpc):
        controller.fail_solve = control_faults.solve_fails
    return Stack(policy=policy, supervisor=build_supervisor(config), planner=planner, controller=controller,
                 perception=build_perception(config, duration_s),
                 config=replace(config.stack, ego_length_m=config.vehicle.length_m, ego_width_m=config.vehicle.width_m),
                 max_decel_mps2=-config.vehicle.min_accel_mps2,
                 actuator_health=ActuatorMonitor(config.vehicle, config.world.step_length_s),
                 steering_fallback=None if config.brake_steer is None else
                 BrakeSteering(config.vehicle, config.world.step_length_s, config.brake_steer))
