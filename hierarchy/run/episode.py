"""Running one episode: the SUMO world, the vehicle plant and the Stack, tick by tick."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from tqdm import tqdm

from controllers.vehicle import DynamicBicycle
from hierarchy.layers import RoutePlanner, TacticalPolicy
from hierarchy.policies import SumoReferenceDriver, resolve_policy
from hierarchy.run.assembly import build_control_faults, build_stack, plan_ego_route, resolve_scenario
from hierarchy.run.config import RunConfig
from hierarchy.run.metrics import EpisodeSummary, MetricsRecorder, lateral_error_m, summarize
from hierarchy.run.replay import ReplayRecorder
from hierarchy.stack import TickOutput
from hierarchy.types import Command, Decision, EgoState, GroundTruth, Maneuver, WorldModel
from perception.metrics import PerceptionEvaluator
from perception.pipeline import SensorTracker
from planners.route import RouteNotFoundError, ShortestPathRoutePlanner
from scenarios.road import Road
from scenarios.world import DEFAULT_CONTEXT_RANGE_M, EgoPose, SumoWorld, WorldConfig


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
    maneuvers: tuple[str, ...] = ()  # the maneuver in force ("" where SUMO drives the ego)
    giving_way: tuple[str, ...] = ()  # why the ego waits at a junction where no red light stops it ("": it does not)


@dataclass(frozen=True)
class EpisodeResult:
    summary: EpisodeSummary
    metrics: dict[str, Any]
    outcome: str
    collisions: tuple
    trace: EgoTrace
    loop_wall_s: float
    traffic_mean_speed_mps: float | None = None


LONGEST_VEHICLE_M = 20.0  # SUMO measures the context range to a vehicle's front; a truck's rear may be this far in


def ground_truth_range_m(world: WorldConfig, perception: object) -> float:
    """How far around the ego the world reads SUMO's vehicles: ``world.context_range_m`` when set, else as far as
    the sensor model reaches, plus a long vehicle's length (a car beyond the world's range vanished from the
    sensor's view while the tracker still expected it there: with one or two tracks about, the health monitor
    called the sensor blind, and the stack stopped on a free highway)."""
    if world.context_range_m is not None:
        return world.context_range_m
    if isinstance(perception, SensorTracker):
        return perception.config.sensor.max_range_m + LONGEST_VEHICLE_M
    return DEFAULT_CONTEXT_RANGE_M


class EpisodeRunner:
    """One episode, tick by tick: the SUMO world, the vehicle plant, the Stack and the metrics.

    ``run_episode`` drives it to the end; the Gymnasium environment drives it one
    tactical decision at a time. Always ``close()`` it (or use it as a context manager).
    """

    def __init__(self, config: RunConfig, policy: TacticalPolicy | Callable | str | None = None,
                 route_planner: RoutePlanner | None = None):
        self.config = config
        self.scenario = resolve_scenario(config)
        sharpest = config.vehicle.drivable_turn_curvature_1pm
        self.road = Road(self.scenario.net_file, max_turn_curvature_1pm=sharpest)
        self.route_planner = route_planner or ShortestPathRoutePlanner(max_turn_curvature_1pm=sharpest)
        self.route = plan_ego_route(self.scenario, self.road, self.route_planner, config.seed)
        self.policy = resolve_policy(policy if policy is not None else config.policy, config.seed)
        self.control_faults = build_control_faults(config, self.scenario.duration_s)
        self.stack = build_stack(config, self.policy, self.scenario.duration_s, self.control_faults)
        self.world_config = replace(config.world, ego_length_m=config.vehicle.length_m,
                                    ego_width_m=config.vehicle.width_m,
                                    context_range_m=ground_truth_range_m(config.world, self.stack.perception))
        self.dt = self.world_config.step_length_s
        self.steps = int(round(self.scenario.duration_s / self.dt))
        self.recorder = MetricsRecorder(dt_s=self.dt)
        self.evaluator = PerceptionEvaluator(range_m=config.sensing.sensor.max_range_m) \
            if config.perception_diagnostics and isinstance(self.stack.perception, SensorTracker) else None
        self.sumo_drives = isinstance(self.policy, SumoReferenceDriver)
        self.world = SumoWorld(self.scenario, self.route, config.seed, self.world_config, self.road,
                               sumo_drives=self.sumo_drives)
        self.outcome: str | None = None
        self.tick_count = 0
        self.loop_wall_s = 0.0
        self._rows: list[tuple] = []
        self._lanes_seen: list[str] = []
        self._maneuvers: list[str] = []
        self._giving_way: list[str] = []
        self._traffic_speed_sum = 0.0
        self._traffic_speed_samples = 0
        self._pending: WorldModel | None = None
        self._truth = None
        self.replay: ReplayRecorder | None = None  # frames for a bird's-eye replay, when one is wanted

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
        if isinstance(self.stack.perception, SensorTracker):
            self.stack.perception.set_time_origin(self.world.t)  # fault times count from the episode's start
        self.control_faults.reset(self.world.t)
        return self.perceive()

    def perceive(self) -> WorldModel:
        """The world model of the current tick (perception runs here, once per tick)."""
        world = self.world
        lanes = world.lane_geometry()
        if self.sumo_drives:
            pose = world.ego_pose
            self.plant.state = EgoState(pose.x, pose.y, pose.yaw, pose.speed_mps, world.sumo_acceleration_mps2())
        ego = replace(self.plant.state, lane_id=world.ego_lane_id, lane_index=lanes.lane_index,
                      s=lanes.ego_lane.ego_s, d=lanes.ego_lane.ego_d)
        self._truth = world.ground_truth()
        self._pending = self.stack.perceive(world.t, ego, self._truth, lanes, world.route_context())
        return self._pending

    @property
    def ground_truth(self) -> GroundTruth | None:
        """The ground truth of the tick that runs next (for replays; the decision layers never see it)."""
        return self._truth

    @property
    def world_model(self) -> WorldModel:
        """The world model of the tick that runs next."""
        return self._pending

    @property
    def done(self) -> bool:
        return self.outcome is not None

    def tick(self) -> TickOutput | None:
        """Run the current tick: decide, plan, control, move the plant and SUMO; then perceive the next.

        With the ``sumo`` reference driver SUMO moves the ego itself and there is no stack output (``None``)."""
        began = time.perf_counter()
        world_model, truth = self._pending, self._truth
        ego = world_model.ego
        leader = world_model.neighbours(0)[0]
        gap_ahead_m = None if leader is None else leader.gap_m
        if self.sumo_drives:
            out = None
            self.recorder.on_tick(ego, None, self._sumo_lane_change(ego), Command(ego.accel_mps2, 0.0), truth,
                                  degraded=world_model.perception_degraded, gap_ahead_m=gap_ahead_m)
        else:
            out = self.stack.step(world_model)
            self.recorder.on_tick(ego, lateral_error_m(ego, out.trajectory), out.decision, out.command, truth,
                                  aborted=out.aborted, emergency_braking=out.emergency_braking,
                                  degraded=world_model.perception_degraded, minimal_risk=out.minimal_risk,
                                  actuator_fault=world_model.actuator_fault is not None,
                                  giving_way=out.giving_way, gap_ahead_m=gap_ahead_m)
        if self.replay is not None:
            self.replay.on_tick(world_model, truth, out)
        if self.evaluator is not None:
            self.evaluator.on_tick(truth, list(world_model.tracks))
        if len(truth):
            self._traffic_speed_sum += float(np.sum(truth.speed_mps))
            self._traffic_speed_samples += len(truth)
        self._rows.append((self.world.t, ego.x, ego.y, ego.yaw, ego.speed_mps, ego.d))
        self._lanes_seen.append(self.world.ego_lane_id)
        self._maneuvers.append("" if out is None else out.maneuver.name.lower())
        self._giving_way.append("" if out is None else out.giving_way or "")
        if self.sumo_drives:
            self.world.step(None)
        else:
            state = self.plant.step(self.control_faults.actuate(out.command, self.plant.state, self.world.t), self.dt)
            self.world.step(EgoPose(state.x, state.y, state.yaw, state.speed_mps))
        self.tick_count += 1
        if self.world.missed_turn():
            self._reroute()
        self.outcome = self.world.outcome() or ("time_limit" if self.tick_count >= self.steps else None)
        if not self.done:
            self.perceive()
        self.loop_wall_s += time.perf_counter() - began
        return out

    def _reroute(self) -> None:
        """The strategic layer again, after a missed turn: the fastest way on from the ego's lane (which it can no
        longer leave sideways) to the destination, or, where that is out of reach, to the nearest exit of the net.
        A route planner of the user's own plans the first route; the lane graph's planner plans this one."""
        router = self.route_planner if isinstance(self.route_planner, ShortestPathRoutePlanner) \
            else ShortestPathRoutePlanner(max_turn_curvature_1pm=self.road.max_turn_curvature_1pm)
        net, world = self.road.net, self.world
        try:
            best = router.route_from_lane(net, world.ego_lane_id, [world.destination])
        except RouteNotFoundError:
            try:
                best = router.route_from_lane(net, world.ego_lane_id, router.exits(net, world.route[world.route_index]))
            except RouteNotFoundError:
                return  # nowhere to go from this lane: the episode ends at its end
        world.reroute(best.edges)

    def _sumo_lane_change(self, ego: EgoState) -> Decision | None:
        """SUMO's own lane change of the ego, as a decision (the lane index changed on the same edge)."""
        before = self._lanes_seen[-1] if self._lanes_seen else ""
        edge_before, edge_now = before.rsplit("_", 1)[0], ego.lane_id.rsplit("_", 1)[0]
        if before.startswith(":") or ego.lane_id.startswith(":") or edge_before != edge_now:
            return None
        offset = int(ego.lane_id.rsplit("_", 1)[1]) - int(before.rsplit("_", 1)[1])
        return Decision(Maneuver.KEEP_LANE, Maneuver.toward(offset), decided_by="sumo") if offset else None

    def result(self) -> EpisodeResult:
        world = self.world
        perception_stats = self.evaluator.stats(world.t) if self.evaluator is not None else None
        replaced = self.policy.replaced_choices() if hasattr(self.policy, "replaced_choices") else None
        summary = self.recorder.finish(self.outcome or "time_limit", world.collisions, world.red_light_violations,
                                       perception_stats, len(world.sumo_lane_contacts), world.reroutes, replaced)
        table = np.array(self._rows, dtype=float).reshape(-1, 6)
        trace = EgoTrace(*table.T, lane_ids=tuple(self._lanes_seen), maneuvers=tuple(self._maneuvers),
                         giving_way=tuple(self._giving_way))
        traffic = self._traffic_speed_sum / self._traffic_speed_samples if self._traffic_speed_samples else None
        return EpisodeResult(summary, summarize([summary]), summary.outcome, tuple(world.collisions), trace,
                             self.loop_wall_s, traffic)


def run_episode(config: RunConfig, policy: TacticalPolicy | Callable | str | None = None,
                progress: bool = False, route_planner: RoutePlanner | None = None,
                replay: ReplayRecorder | None = None) -> EpisodeResult:
    """Run one episode and return its metrics (``replay`` collects its frames); SUMO is closed whatever happens."""
    with EpisodeRunner(config, policy, route_planner) as runner:
        runner.replay = replay
        runner.start()
        name = f"{runner.scenario.name} seed {config.seed}"
        with tqdm(total=runner.steps, desc=name, disable=not progress, leave=False) as bar:
            while not runner.done:
                runner.tick()
                bar.update()
        return runner.result()
