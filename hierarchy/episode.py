"""Running one episode: the SUMO world, the vehicle plant and the Stack, tick by tick."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from tqdm import tqdm

from controllers.mpc_common import MpcConfig
from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import DynamicBicycle, VehicleParams
from hierarchy.layers import Controller, Perception, Supervisor, TacticalPolicy
from hierarchy.metrics import EpisodeSummary, MetricsRecorder, lateral_error_m, summarize
from hierarchy.perception_metrics import PerceptionEvaluator
from hierarchy.policies import resolve_policy
from hierarchy.seeding import derive_seed
from hierarchy.stack import Stack, StackConfig, TickOutput
from hierarchy.supervisor import PassThroughSupervisor, SafetySupervisor, SupervisorConfig
from hierarchy.types import EgoState, WorldModel
from perception.oracle import GroundTruthOracle
from perception.pipeline import PerceptionConfig, SensorTracker
from planners.fsm import FsmPolicy
from planners.route import ShortestPathRoutePlanner
from planners.trajectory import FrenetPlanner, TrajectoryConfig
from scenarios.errors import ScenarioError, reject_unknown_keys
from scenarios.road import Road
from scenarios.scenario import Scenario, load_scenario
from scenarios.world import EgoPose, SumoWorld, WorldConfig, check_seed

CONTROLLERS = ("osqp", "casadi-ipopt", "casadi-rti", "pure-pursuit")
PERCEPTIONS = ("tracker", "oracle")
SUPERVISORS = ("safety", "none")


@dataclass(frozen=True)
class RunConfig:
    """Everything one episode needs; the defaults drive the highway with the keep-lane policy."""

    scenario: str = "highway"
    policy: str = "keep-lane"
    seed: int = 0
    duration_s: float | None = None
    density_veh_h_lane: float | None = None
    warmup_s: float | None = None
    perception: str = "tracker"
    sensing: PerceptionConfig = field(default_factory=PerceptionConfig)
    world: WorldConfig = field(default_factory=WorldConfig)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    stack: StackConfig = field(default_factory=StackConfig)
    planner: TrajectoryConfig = field(default_factory=TrajectoryConfig)
    controller: str = "osqp"
    supervisor: str = "safety"
    safety: SupervisorConfig = field(default_factory=SupervisorConfig)
    mpc: MpcConfig = field(default_factory=MpcConfig)

    def __post_init__(self) -> None:
        check_seed(self.seed)
        if self.controller not in CONTROLLERS:
            raise ValueError(f"unknown controller '{self.controller}': available: {', '.join(CONTROLLERS)}")
        if self.supervisor not in SUPERVISORS:
            raise ValueError(f"unknown supervisor '{self.supervisor}': available: {', '.join(SUPERVISORS)}")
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
        reject_unknown_keys(values, cls, noun="RunConfig key")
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
    traffic_mean_speed_mps: float | None = None


def resolve_scenario(config: RunConfig) -> Scenario:
    """The scenario with the run's duration and density applied."""
    overrides: dict[str, Any] = {}
    if config.duration_s is not None:
        overrides["duration_s"] = config.duration_s
    if config.density_veh_h_lane is not None:
        overrides["density_veh_h_lane"] = config.density_veh_h_lane
    if config.warmup_s is not None:
        overrides["warmup_s"] = config.warmup_s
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


def build_supervisor(config: RunConfig) -> Supervisor:
    """The safety supervisor with the FSM as its fallback (default), or none (the ablation)."""
    if config.supervisor == "none":
        return PassThroughSupervisor()
    return SafetySupervisor(config.safety, fallback=FsmPolicy())


def build_stack(config: RunConfig, policy: TacticalPolicy) -> Stack:
    planner = FrenetPlanner(replace(config.planner, cg_to_rear_m=config.vehicle.cg_to_rear_m))
    return Stack(policy=policy, supervisor=build_supervisor(config), planner=planner,
                 controller=build_controller(config.controller, config.vehicle, config.mpc),
                 perception=build_perception(config),
                 config=replace(config.stack, ego_length_m=config.vehicle.length_m),
                 max_decel_mps2=-config.vehicle.min_accel_mps2)


class EpisodeRunner:
    """One episode, tick by tick: the SUMO world, the vehicle plant, the Stack and the metrics.

    ``run_episode`` drives it to the end; the Gymnasium environment drives it one
    tactical decision at a time. Always ``close()`` it (or use it as a context manager).
    """

    def __init__(self, config: RunConfig, policy: TacticalPolicy | Callable | str | None = None):
        self.config = config
        self.scenario = resolve_scenario(config)
        self.road = Road(self.scenario.net_file)
        self.route = plan_ego_route(self.scenario, self.road)
        self.world_config = replace(config.world, ego_length_m=config.vehicle.length_m,
                                    ego_width_m=config.vehicle.width_m)
        self.policy = resolve_policy(policy if policy is not None else config.policy, config.seed)
        self.stack = build_stack(config, self.policy)
        self.dt = self.world_config.step_length_s
        self.steps = int(round(self.scenario.duration_s / self.dt))
        self.recorder = MetricsRecorder(dt_s=self.dt)
        self.evaluator = PerceptionEvaluator(range_m=config.sensing.sensor.max_range_m) \
            if isinstance(self.stack.perception, SensorTracker) else None
        self.world = SumoWorld(self.scenario, self.route, config.seed, self.world_config, self.road)
        self.outcome: str | None = None
        self.tick_count = 0
        self.loop_wall_s = 0.0
        self._rows: list[tuple] = []
        self._lanes_seen: list[str] = []
        self._traffic_speed_sum = 0.0
        self._traffic_speed_samples = 0
        self._pending: WorldModel | None = None
        self._truth = None

    def __enter__(self) -> EpisodeRunner:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        self.world.close()

    def start(self) -> WorldModel:
        """Start SUMO, insert the ego; returns the first world model."""
        pose = self.world.start()
        self.plant = DynamicBicycle(EgoState(pose.x, pose.y, pose.yaw, pose.speed_mps), self.config.vehicle)
        self.stack.reset()
        return self.perceive()

    def perceive(self) -> WorldModel:
        """The world model of the current tick (perception runs here, once per tick)."""
        world = self.world
        lanes = world.lane_geometry()
        ego = replace(self.plant.state, lane_id=world.ego_lane_id, lane_index=lanes.lane_index,
                      s=lanes.ego_lane.ego_s, d=lanes.ego_lane.ego_d)
        self._truth = world.ground_truth()
        self._pending = self.stack.perceive(world.t, ego, self._truth, lanes, world.route_context())
        return self._pending

    @property
    def world_model(self) -> WorldModel:
        """The world model of the tick that runs next."""
        return self._pending

    @property
    def done(self) -> bool:
        return self.outcome is not None

    def tick(self) -> TickOutput:
        """Run the current tick: decide, plan, control, move the plant and SUMO; then perceive the next."""
        began = time.perf_counter()
        world_model, truth = self._pending, self._truth
        out = self.stack.step(world_model)
        ego = world_model.ego
        self.recorder.on_tick(ego, lateral_error_m(ego, out.trajectory), out.decision, out.command, truth,
                              aborted=out.aborted, emergency_braking=out.emergency_braking)
        if self.evaluator is not None:
            self.evaluator.on_tick(truth, list(world_model.tracks))
        if len(truth):
            self._traffic_speed_sum += float(np.sum(truth.speed_mps))
            self._traffic_speed_samples += len(truth)
        self._rows.append((self.world.t, ego.x, ego.y, ego.yaw, ego.speed_mps, ego.d))
        self._lanes_seen.append(self.world.ego_lane_id)
        state = self.plant.step(out.command, self.dt)
        self.world.step(EgoPose(state.x, state.y, state.yaw, state.speed_mps))
        self.tick_count += 1
        self.outcome = self.world.outcome() or ("time_limit" if self.tick_count >= self.steps else None)
        if not self.done:
            self.perceive()
        self.loop_wall_s += time.perf_counter() - began
        return out

    def result(self) -> EpisodeResult:
        world = self.world
        perception_stats = self.evaluator.stats(world.t) if self.evaluator is not None else None
        summary = self.recorder.finish(self.outcome or "time_limit", world.collisions, world.red_light_violations,
                                       perception_stats)
        table = np.array(self._rows, dtype=float).reshape(-1, 6)
        trace = EgoTrace(*table.T, lane_ids=tuple(self._lanes_seen))
        traffic = self._traffic_speed_sum / self._traffic_speed_samples if self._traffic_speed_samples else None
        return EpisodeResult(summary, summarize([summary]), summary.outcome, tuple(world.collisions), trace,
                             self.loop_wall_s, traffic)


def run_episode(config: RunConfig, policy: TacticalPolicy | Callable | str | None = None,
                progress: bool = False) -> EpisodeResult:
    """Run one episode and return its metrics; SUMO is closed whatever happens."""
    with EpisodeRunner(config, policy) as runner:
        runner.start()
        name = f"{runner.scenario.name} seed {config.seed}"
        with tqdm(total=runner.steps, desc=name, disable=not progress, leave=False) as bar:
            while not runner.done:
                runner.tick()
                bar.update()
        return runner.result()
