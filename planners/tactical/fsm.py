"""The rule-based baseline: a finite-state machine over MOBIL lane-change decisions.

States: keep lane, prepare change left/right (the wish must hold for one more decision),
changing left/right (the Stack carries the change out). The wish comes from MOBIL
(Kesting, Treiber and Helbing 2007) over IDM predictions of the ego, its new follower
and its old follower: change when the ego's gain plus politeness times the followers'
gains beats the switching threshold (with a keep-right bias), and only when the new
follower need not brake harder than the safe limit. The route's mandatory lane changes
come first: close to an exit or a lane end the FSM moves towards the required lane
whenever MOBIL's safety criterion allows, and never away from it.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from hierarchy.types import Maneuver, Neighbour, WorldModel
from planners.trajectory.idm import IDMParams, idm_accel


class FsmState(enum.Enum):
    KEEP_LANE = "keep_lane"
    PREPARE_LEFT = "prepare_left"
    PREPARE_RIGHT = "prepare_right"
    CHANGING_LEFT = "changing_left"
    CHANGING_RIGHT = "changing_right"


@dataclass(frozen=True)
class MobilParams:
    """Published defaults (Kesting et al. 2007; Treiber and Kesting, Traffic Flow Dynamics, 2013)."""

    politeness: float = 0.2
    switching_threshold_mps2: float = 0.1
    safe_braking_mps2: float = 4.0
    keep_right_bias_mps2: float = 0.3
    keep_right: bool = True


@dataclass(frozen=True)
class FsmConfig:
    mobil: MobilParams = field(default_factory=MobilParams)
    idm: IDMParams = field(default_factory=IDMParams)
    desired_speed_mps: float = 33.3
    mandatory_start_m: float = 600.0
    mandatory_per_lane_m: float = 300.0
    prepare_decisions: int = 1


def _accel(speed: float, desired: float, leader: Neighbour | None, idm: IDMParams) -> float:
    """IDM acceleration behind ``leader`` (a free road when None)."""
    if leader is None:
        return idm_accel(speed, desired, float("inf"), 0.0, idm)
    return idm_accel(speed, desired, leader.gap_m, speed - leader.track.speed_mps, idm)


class FsmPolicy:
    """The FSM baseline (see the module docstring); deterministic."""

    name = "fsm"

    def __init__(self, config: FsmConfig = FsmConfig()):
        self.config = config
        self.state = FsmState.KEEP_LANE
        self._prepared = 0

    def reset(self) -> None:
        self.state = FsmState.KEEP_LANE
        self._prepared = 0

    def mobil_gain(self, world: WorldModel, offset: int) -> float | None:
        """MOBIL incentive of changing by ``offset`` lanes, or None when the change is unsafe or impossible."""
        if not world.lanes.has_lane(offset):
            return None
        if world.lane_ends_before_goal(offset) and world.lane_left_m(offset) < world.lane_left_m(0) \
                and world.route.required_lane_offset * offset <= 0:
            return None  # the target lane ends first (an acceleration lane): not worth it
        c, m = self.config, self.config.mobil
        v = world.ego.speed_mps
        desired = min(c.desired_speed_mps, world.lanes.paths[offset].speed_limit_mps)
        ahead_now, behind_now = world.neighbours(0)
        ahead_new, behind_new = world.neighbours(offset)
        if (ahead_new is not None and ahead_new.gap_m < 0) or (behind_new is not None and behind_new.gap_m < 0):
            return None
        ego_now = _accel(v, desired, ahead_now, c.idm)
        ego_new = _accel(v, desired, ahead_new, c.idm)
        gain_new_follower = 0.0
        if behind_new is not None:
            follower = behind_new.track
            after = idm_accel(follower.speed_mps, desired, behind_new.gap_m, follower.speed_mps - v, c.idm)
            if after < -m.safe_braking_mps2:
                return None
            before_gap = (ahead_new.gap_m + behind_new.gap_m + world.ego_length_m) if ahead_new is not None else float("inf")
            before_lead_speed = ahead_new.track.speed_mps if ahead_new is not None else follower.speed_mps
            before = idm_accel(follower.speed_mps, desired, before_gap, follower.speed_mps - before_lead_speed, c.idm)
            gain_new_follower = after - before
        gain_old_follower = 0.0
        if behind_now is not None:
            follower = behind_now.track
            before = idm_accel(follower.speed_mps, desired, behind_now.gap_m, follower.speed_mps - v, c.idm)
            if ahead_now is not None:
                gap = ahead_now.gap_m + behind_now.gap_m + world.ego_length_m
                after = idm_accel(follower.speed_mps, desired, gap, follower.speed_mps - ahead_now.track.speed_mps, c.idm)
            else:
                after = idm_accel(follower.speed_mps, desired, float("inf"), 0.0, c.idm)
            gain_old_follower = after - before
        bias = 0.0
        if m.keep_right:
            bias = -m.keep_right_bias_mps2 if offset > 0 else m.keep_right_bias_mps2
        return ego_new - ego_now + m.politeness * (gain_new_follower + gain_old_follower) + bias

    def route_change_due(self, world: WorldModel) -> bool:
        """Whether the route needs a lane change within the window of mandatory changes (the FSM then makes it)."""
        c, route = self.config, world.route
        required = route.required_lane_offset
        return required != 0 and \
            route.distance_to_mandatory_change_m < c.mandatory_start_m + c.mandatory_per_lane_m * abs(required)

    def wish(self, world: WorldModel) -> int:
        """The lane offset the FSM wants now: -1, 0 or +1."""
        required = world.route.required_lane_offset
        if self.route_change_due(world):
            step = 1 if required > 0 else -1
            return step if self.mobil_gain(world, step) is not None else 0
        gains = {}
        for offset in (-1, 1):
            if required != 0 and offset * required < 0:
                continue  # never away from the lane the route needs
            gain = self.mobil_gain(world, offset)
            if gain is not None and gain > self.config.mobil.switching_threshold_mps2:
                gains[offset] = gain
        return max(gains, key=gains.get) if gains else 0

    def act(self, world: WorldModel) -> Maneuver:
        if self.state in (FsmState.CHANGING_LEFT, FsmState.CHANGING_RIGHT):
            self.state = FsmState.KEEP_LANE  # asked again: the Stack finished (or aborted) the change
        offset = self.wish(world)
        if offset == 0:
            self.state, self._prepared = FsmState.KEEP_LANE, 0
            return Maneuver.KEEP_LANE
        prepare = FsmState.PREPARE_LEFT if offset > 0 else FsmState.PREPARE_RIGHT
        if self.state is not prepare:
            self.state, self._prepared = prepare, 0
        self._prepared += 1
        urgent = world.route.required_lane_offset * offset > 0 and \
            world.route.distance_to_mandatory_change_m < self.config.mandatory_per_lane_m
        if self._prepared > self.config.prepare_decisions or urgent:
            self.state = FsmState.CHANGING_LEFT if offset > 0 else FsmState.CHANGING_RIGHT
            return Maneuver.toward(offset)
        return Maneuver.KEEP_LANE
