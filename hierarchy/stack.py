"""The Stack: one control tick through perception, tactical, supervisor, trajectory and control."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from hierarchy.layers import (
    ActuatorHealth,
    Controller,
    Perception,
    SteeringFallback,
    SupervisedPolicy,
    Supervisor,
    TacticalPolicy,
    TrajectoryPlanner,
    require_layer,
    reset_if_supported,
)
from hierarchy.types import (
    Command,
    Decision,
    EgoState,
    GroundTruth,
    LaneGeometry,
    Maneuver,
    RouteContext,
    Track,
    Trajectory,
    WorldModel,
    wrap_angle,
)


@dataclass(frozen=True)
class StackConfig:
    tactical_period_s: float = 0.5
    lane_change_centred_m: float = 0.2
    lane_assignment_max_heading_rad: float = 1.0
    ego_length_m: float = 4.7
    ego_width_m: float = 1.85

    def __post_init__(self) -> None:
        if not self.tactical_period_s > 0:
            raise ValueError(f"StackConfig.tactical_period_s must be > 0, got {self.tactical_period_s}")


@dataclass(frozen=True)
class TickOutput:
    """What one tick decided: the world model, a decision (on tactical ticks), the reference, the command."""

    world: WorldModel
    decision: Decision | None
    maneuver: Maneuver
    trajectory: Trajectory
    command: Command
    aborted: bool = False
    emergency_braking: bool = False
    minimal_risk: bool = False
    giving_way: str | None = None  # why the ego waits at the junction ahead where no red light stops it


def assign_lanes(tracks: list[Track], lanes: LaneGeometry, ego_s: float, max_heading_rad: float) -> tuple[Track, ...]:
    """Tracks with lane index and Frenet (s relative to the ego, d) in the ego's lane frame.

    Tracks heading across or against the ego's lane (at a junction) get no lane.
    """
    if not tracks:
        return ()
    path = lanes.ego_lane
    mean = np.array([t.mean for t in tracks])
    s, d = path.project(mean[:, :2])
    _, _, heading = path.pose_at(s)
    track_heading = np.arctan2(mean[:, 3], mean[:, 2])
    moving = np.hypot(mean[:, 2], mean[:, 3]) > 0.5
    aligned = ~moving | (np.abs(wrap_angle(track_heading - heading)) < max_heading_rad)
    index = lanes.lane_index + np.rint(d / path.width_m).astype(int)
    valid = aligned & (index >= 0) & (index < lanes.lane_count)
    return tuple(
        t.placed(int(index[i]) if valid[i] else None, float(s[i] - ego_s), float(d[i])) for i, t in enumerate(tracks))


class Stack:
    """Runs the layers at their rates; a lane change, once approved, runs until the ego is centred.

    The supervisor's ``should_abort(world, target_offset, returning)`` is asked every tick of a lane
    change (True keeps the ego in the lane it is still in, or, once it is across, sends it
    back to its origin lane; a return is itself abandoned only before it is across) and
    ``emergency_brake(world)`` every tick (True overrides the controller with full braking), as is
    ``minimal_risk_decel_mps2(world)`` (the least braking while perception cannot be trusted). With the steering
    stuck, a ``steering_fallback`` adds to that stop's command what keeps the ego in its lane (the brakes' yaw moment).
    A policy that has ``attach_supervisor`` is handed this supervisor.
    """

    def __init__(self, policy: TacticalPolicy, supervisor: Supervisor, planner: TrajectoryPlanner,
                 controller: Controller, perception: Perception, config: StackConfig = StackConfig(),
                 max_decel_mps2: float = 8.0, actuator_health: ActuatorHealth | None = None,
                 steering_fallback: SteeringFallback | None = None):
        for layer, protocol, role in ((policy, TacticalPolicy, "tactical policy"), (supervisor, Supervisor, "supervisor"),
                                      (planner, TrajectoryPlanner, "trajectory planner"),
                                      (controller, Controller, "controller"), (perception, Perception, "perception")):
            require_layer(layer, protocol, role)
        if actuator_health is not None:
            require_layer(actuator_health, ActuatorHealth, "actuator health monitor")
        if steering_fallback is not None:
            require_layer(steering_fallback, SteeringFallback, "steering fallback")
        self.actuator_health, self.steering_fallback = actuator_health, steering_fallback
        self.policy, self.supervisor, self.planner = policy, supervisor, planner
        self.controller, self.perception, self.config = controller, perception, config
        self.max_decel_mps2 = max_decel_mps2
        if isinstance(policy, SupervisedPolicy):
            policy.attach_supervisor(supervisor)
        self.reset()

    def reset(self) -> None:
        for layer in (self.policy, self.supervisor, self.planner, self.controller, self.perception,
                      self.actuator_health, self.steering_fallback):
            reset_if_supported(layer)
        self._last_command: Command | None = None
        self._next_decision_t = -math.inf
        self._target_lanes: frozenset[str] | None = None
        self._origin_lanes: frozenset[str] | None = None

    @property
    def changing_lanes(self) -> bool:
        return self._target_lanes is not None

    def force_decision(self) -> None:
        """Ask the tactical layer at the next tick (unless a lane change runs); for callers that set the rate."""
        if not self.changing_lanes:
            self._next_decision_t = -math.inf

    def decision_due(self, t: float) -> bool:
        """Whether the tick at time ``t`` asks the tactical layer for a decision."""
        return not self.changing_lanes and t >= self._next_decision_t - 1e-9

    def perceive(self, t: float, ego: EgoState, ground_truth: GroundTruth, lanes: LaneGeometry,
                 route: RouteContext) -> WorldModel:
        """Perception and the world model of this tick (call once per tick)."""
        tracks = self.perception.update(ground_truth, t)
        actuator_fault = None if self.actuator_health is None else self.actuator_health.update(ego, self._last_command)
        return WorldModel(t, ego, assign_lanes(tracks, lanes, lanes.ego_lane.ego_s,
                                               self.config.lane_assignment_max_heading_rad),
                          lanes, route, bool(self.perception.degraded), self.config.ego_length_m, actuator_fault,
                          self.config.ego_width_m, getattr(self.perception, "coverage", None),
                          bool(getattr(self.perception, "established", True)))

    def tick(self, t: float, ego: EgoState, ground_truth: GroundTruth, lanes: LaneGeometry,
             route: RouteContext) -> TickOutput:
        return self.step(self.perceive(t, ego, ground_truth, lanes, route))

    def step(self, world: WorldModel) -> TickOutput:
        """Decide (when due), watch a running lane change, plan, control, and brake in an emergency."""
        decision = None
        if self.decision_due(world.t):
            self._next_decision_t = world.t + self.config.tactical_period_s
            decision = self.supervisor.review(world, self._proposal(world))
            lanes = world.lanes
            if decision.approved is not Maneuver.KEEP_LANE and lanes.has_lane(decision.approved.lane_offset):
                self._target_lanes = frozenset(lanes.paths[decision.approved.lane_offset].lane_ids)
                self._origin_lanes = frozenset(lanes.ego_lane.lane_ids)
        maneuver = self._maneuver_now(world)
        aborted = False
        across = maneuver.lane_offset == 0
        if self.changing_lanes and (not across or self._origin_lanes is not None) \
                and self.supervisor.should_abort(world, maneuver.lane_offset, returning=self._origin_lanes is None):
            aborted = True
            # not across yet: stay in the lane the ego is in (the origin, or on a return the lane it left);
            # across: go back to the origin lane, once
            self._target_lanes = frozenset(world.lanes.ego_lane.lane_ids) if not across else self._origin_lanes
            self._origin_lanes = None
            maneuver = self._maneuver_now(world)
        wait = self.supervisor.give_way(world)
        planned, giving_way = world, None
        if wait is not None and wait.in_the_way:
            planned = replace(world, route=replace(world.route, distance_to_obstacle_m=wait.stop_m))
            giving_way = wait.reason
        elif wait is not None and wait.stop_m < world.route.distance_to_stop_m:
            # where the ego waits becomes the planner's stop line (a red light there already stops the ego)
            planned = replace(world, route=replace(world.route, distance_to_stop_m=wait.stop_m))
            giving_way = wait.reason
        speed_cap = getattr(self.supervisor, "speed_cap_mps", None)  # optional: keep-right rules
        cap = speed_cap(world) if speed_cap is not None else None
        if cap is not None:
            paths = {k: replace(p, speed_limit_mps=min(p.speed_limit_mps, cap)) for k, p in planned.lanes.paths.items()}
            planned = replace(planned, lanes=replace(planned.lanes, paths=paths))
        trajectory = self.planner.plan(planned, maneuver)
        command = self.controller.control(world.ego, trajectory)
        minimal_risk_decel = self.supervisor.minimal_risk_decel_mps2(world)
        if minimal_risk_decel is not None:
            command = replace(command, accel_mps2=min(command.accel_mps2, -min(minimal_risk_decel, self.max_decel_mps2)))
        braking = bool(self.supervisor.emergency_brake(world))
        if braking:
            command = replace(command, accel_mps2=-self.max_decel_mps2)
        elif world.actuator_fault == "steering" and self.steering_fallback is not None:
            command = self.steering_fallback.command(command, world.ego, world.lanes.ego_lane)
        if self.actuator_health is not None:
            command = self.actuator_health.compensate(command)
        self._last_command = command
        return TickOutput(world, decision, maneuver, trajectory, command, aborted, braking,
                          minimal_risk_decel is not None, giving_way)

    def _proposal(self, world: WorldModel) -> Maneuver:
        """The tactical policy's maneuver; anything else is an error that names the policy."""
        proposed = self.policy.act(world)
        if not isinstance(proposed, Maneuver):
            name = getattr(self.policy, "name", type(self.policy).__name__)
            raise TypeError(f"tactical policy '{name}' returned {proposed!r}; act(world) must return a Maneuver "
                            f"({', '.join(f'{m.name} = {m.value}' for m in Maneuver)})")
        return proposed

    def _maneuver_now(self, world: WorldModel) -> Maneuver:
        """The running lane change seen from the current lane: change until across, then centre, then done."""
        if self._target_lanes is None:
            return Maneuver.KEEP_LANE
        for offset, path in world.lanes.paths.items():
            if path.lane_id in self._target_lanes:
                if offset == 0 and abs(world.ego.d) < self.config.lane_change_centred_m:
                    break
                if offset == 0:
                    return Maneuver.KEEP_LANE
                return Maneuver.toward(offset)
        self._target_lanes = self._origin_lanes = None
        self._next_decision_t = world.t
        return Maneuver.KEEP_LANE
