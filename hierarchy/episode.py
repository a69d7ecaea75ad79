"""Running one episode: the SUMO world, the vehicle plant and the Stack, tick by tick."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields, replace
from typing import Any

import numpy as np
from tqdm import tqdm

from controllers.mpc_common import MpcConfig
from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import DynamicBicycle, VehicleParams
from hierarchy.layers import Controller, Perception, TacticalPolicy
from hierarchy.metrics import EpisodeSummary, MetricsRecorder, lateral_error_m, summarize
from hierarchy.perception_metrics import PerceptionEvaluator
from hierarchy.policies import resolve_policy
from hierarchy.seeding import derive_seed
from hierarchy.stack import Stack, StackConfig
from hierarchy.supervisor import PassThroughSupervisor
from hierarchy.types import EgoState
from perception.oracle import GroundTruthOracle
from perception.pipeline import PerceptionConfig, SensorTracker
from planners.route import ShortestPathRoutePlanner
from planners.trajectory import FrenetPlanner, TrajectoryConfig
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import Scenario, load_scenario
from scenarios.world import EgoPose, SumoWorld, WorldConfig

CONTROLLERS = ("osqp", "casadi-ipopt", "casadi-rti", "pure-pursuit")
PERCEPTIONS = ("tracker", "oracle")


@dataclass(frozen=True)
class RunConfig:
    """Everything one episode needs; defaults run the highway demo."""

    scenario: str = "highway"
    policy: str = "keep-lane"
    seed: int = 0
    duration_s: float | None = None
    density_veh_h_lane: float | None = None
    perception: str = "tracker"
    sensing: PerceptionConfig = field(default_factory=PerceptionConfig)
    world: WorldConfig = field(default_factory=WorldConfig)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    stack: StackConfig = field(default_factory=StackConfig)
    planner: TrajectoryConfig = field(default_factory=TrajectoryConfig)
    controller: str = "osqp"
    mpc: MpcConfig = field(default_factory=MpcConfig)

    def __post_init__(self) -> None:
        if self.controller not in CONTROLLERS:
            raise ValueError(f"unknown controller '{self.controller}': available: {', '.join(CONTROLLERS)}")
        if self.perception not in PERCEPTIONS:
            raise ValueError(f"unknown perception '{self.perception}': available: {', '.join(PERCEPTIONS)}")
        if self.duration_s is not None and not (math.isfinite(self.duration_s) and self.duration_s > 0):
            raise ValueError(f"duration must be a finite number of seconds > 0, got {self.duration_s!r}")
        if self.density_veh_h_lane is not None and not (
                math.isfinite(self.density_veh_h_lane) and self.density_veh_h_lane >= 0):
            raise ScenarioError(f"density must be a finite number >= 0 veh/h/lane, got {self.density_veh_h_lane!r}")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> RunConfig:
        """Build from a flat mapping (a parsed TOML/YAML file); unknown keys are an error."""
        known = {f.name for f in fields(cls)}
        unknown = set(values) - known
        if unknown:
            raise ValueError(f"unknown RunConfig key(s) {sorted(unknown)}; known keys: {sorted(known)}")
        return cls(**values)


@dataclass(frozen=True)
class EgoTrace:
    """The ego's ground-truth trace, one row per tick (for determinism checks and --record)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed_mps: np.ndarray
    d_m: np.ndarray
    lane_ids: tuple[str, ...]


@dataclass(frozen=True)
class EpisodeResult:
    summary: EpisodeSummary
    metrics: dict[str, Any]
    outcome: str
    collisions: tuple
    trace: EgoTrace
    loop_wall_s: float


def resolve_scenario(config: RunConfig) -> Scenario:
    """The scenario with the run's duration and density applied."""
    overrides: dict[str, Any] = {}
    if config.duration_s is not None:
        overrides["duration_s"] = config.duration_s
    if config.density_veh_h_lane is not None:
        overrides["density_veh_h_lane"] = config.density_veh_h_lane
    return load_scenario(config.scenario, **overrides)


def plan_ego_route(scenario: Scenario, road: Road) -> tuple[str, ...]:
    """The scenario's ego route, or the strategic layer's shortest route from origin to destination."""
    if scenario.ego_route:
        return tuple(scenario.ego_route)
    if not (scenario.ego_origin and scenario.ego_destination):
        raise ScenarioError(f"scenario '{scenario.name}' gives neither ego_route nor ego_origin and ego_destination")
    try:
        return ShortestPathRoutePlanner().route(road.net, scenario.ego_origin, scenario.ego_destination).edges
    except ValueError as err:
        raise ScenarioError(f"scenario '{scenario.name}': {err} ({road.net_file})") from err


def build_controller(name: str, params: VehicleParams, mpc: MpcConfig) -> Controller:
    """A controller by name: the OSQP LTV-MPC (default), CasADi NMPC (ipopt or real-time iteration), pure pursuit."""
    if name == "osqp":
        from controllers.mpc_osqp import LtvMpcOsqp

        return LtvMpcOsqp(params, mpc)
    if name in ("casadi-ipopt", "casadi-rti"):
        from controllers.mpc_casadi import NonlinearMpcCasadi

        return NonlinearMpcCasadi(params, mpc, mode=name.split("-")[1])
    if name == "pure-pursuit":
        return PurePursuitController(params)
    raise ValueError(f"unknown controller '{name}': available: {', '.join(CONTROLLERS)}")


def build_perception(config: RunConfig) -> Perception:
    """The sensor model and tracker (default), or the ground-truth oracle for ablations."""
    if config.perception == "oracle":
        return GroundTruthOracle()
    return SensorTracker(config.sensing, seed=derive_seed(config.seed, "sensor"))


def build_stack(config: RunConfig, policy: TacticalPolicy) -> Stack:
    planner = FrenetPlanner(replace(config.planner, ego_length_m=config.vehicle.length_m,
                                    cg_to_rear_m=config.vehicle.cg_to_rear_m))
    return Stack(policy=policy, supervisor=PassThroughSupervisor(), planner=planner,
                 controller=build_controller(config.controller, config.vehicle, config.mpc),
                 perception=build_perception(config), config=config.stack)


def run_episode(config: RunConfig, policy: TacticalPolicy | Callable | str | None = None,
                progress: bool = False) -> EpisodeResult:
    """Run one episode and return its metrics; SUMO is closed whatever happens."""
    scenario = resolve_scenario(config)
    road = Road(scenario.net_file)
    route = plan_ego_route(scenario, road)
    world_config = replace(config.world, ego_length_m=config.vehicle.length_m, ego_width_m=config.vehicle.width_m)
    stack = build_stack(config, resolve_policy(policy if policy is not None else config.policy))
    dt = world_config.step_length_s
    steps = int(round(scenario.duration_s / dt))
    recorder = MetricsRecorder(dt_s=dt)
    evaluator = PerceptionEvaluator(range_m=config.sensing.sensor.max_range_m) \
        if isinstance(stack.perception, SensorTracker) else None
    rows: list[tuple] = []
    lanes_seen: list[str] = []
    with SumoWorld(scenario, route, config.seed, world_config, road) as world:
        pose = world.start()
        plant = DynamicBicycle(EgoState(pose.x, pose.y, pose.yaw, pose.speed_mps), config.vehicle)
        outcome = "time_limit"
        loop_start = time.perf_counter()
        for _ in tqdm(range(steps), desc=f"{scenario.name} seed {config.seed}", disable=not progress, leave=False):
            lanes = world.lane_geometry()
            ego = replace(plant.state, lane_id=world.ego_lane_id, lane_index=lanes.lane_index,
                          s=lanes.ego_lane.ego_s, d=lanes.ego_lane.ego_d)
            truth = world.ground_truth()
            out = stack.tick(world.t, ego, truth, lanes, world.route_context())
            recorder.on_tick(ego, lateral_error_m(ego, out.trajectory), out.decision, out.command, truth)
            if evaluator is not None:
                evaluator.on_tick(truth, list(out.world.tracks), dt)
            rows.append((world.t, ego.x, ego.y, ego.yaw, ego.speed_mps, ego.d))
            lanes_seen.append(world.ego_lane_id)
            state = plant.step(out.command, dt)
            world.step(EgoPose(state.x, state.y, state.yaw, state.speed_mps))
            ended = world.outcome()
            if ended is not None:
                outcome = ended
                break
        loop_wall_s = time.perf_counter() - loop_start
        perception_stats = evaluator.stats(world.t) if evaluator is not None else None
        summary = recorder.finish(outcome, world.collisions, world.red_light_violations, perception_stats)
        collisions = tuple(world.collisions)
    table = np.array(rows, dtype=float).reshape(-1, 6)
    trace = EgoTrace(*table.T, lane_ids=tuple(lanes_seen))
    return EpisodeResult(summary, summarize([summary]), outcome, collisions, trace, loop_wall_s)
