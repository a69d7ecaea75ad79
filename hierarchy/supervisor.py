"""Supervisors that review the tactical layer's proposals.

The ``SafetySupervisor`` checks every proposed maneuver for legality (the lane exists,
the route allows it; none while the ego's front or tail is inside a junction, nor where it would come within
``standstill_gap_m`` of the car ahead in its own lane within ``origin_leader_clear_s``; until the ego's tail is
``junction_exit_room_m`` out of the junction it came through, not while a track moves off the lanes within
``junction_exit_clearance_m``: a car coming out of the junction's other turns into the lane beside is on the
junction's lanes, in no lane the gap check sees; in a queue, slower than ``min_lane_change_speed_mps``, only the
route may ask for a lane change: there it means metres of creeping sideways across two lanes, and only with
``slow_lane_change_room_m`` free ahead, lest it stop across the line with its tail in the lane it
leaves, before a red light or the target lane's queue; faster, a change starts only
``lane_change_room_s`` of driving, and at least that room, before a red or amber line, a junction where
the ego turns or another way crosses its own, or where the target lane's car ahead would stand at the end of a
queue), safety
(gap acceptance on tracks inflated by their uncertainty: an RSS safe longitudinal distance to
the new leader and follower, and a floor on the time to collision) and certainty (no lane
change on degraded perception, on perception not yet established - an empty road and a blind sensor look
alike until a track is confirmed - or on too uncertain tracks in the target lane). A rejected
maneuver is replaced by the fallback policy's choice when that one passes, else by keeping the
lane. While a lane change runs it is watched every tick and aborted when its gap closes (once across, not
within that room of a junction or red line) or, before the ego is across, when it slows into a queue;
automatic emergency braking overrides the controller when the time to collision with
the leader falls below its threshold. Every override carries its reason.

Keep-right rules (``keep_right``, off by default: free lane choice): no overtaking on the
right - the ego's speed is capped so that it can still slow to the speed of the nearest car
ahead in each lane to its left by the time it reaches it (braking at ``keep_right_decel_mps2``);
where that car is slower than ``congestion_speed_mps`` the ego may pass it
``congestion_pass_mps`` faster - and back to the right when the lane there is free: a proposal
to keep the lane becomes a change to the right when that change passes every check and the
right lane has no car ahead within ``keep_right_free_headway_s`` at the ego's speed.

While perception is degraded the tracks cannot be trusted: the ego brakes as hard as it
must to stop short of where the leader seen before the fault could at worst have stopped
(braking at ``front_brake_max_mps2`` from its last speed; with no leader, short of
``clear_ahead_m``; the nearest such place over the last ``fault_noticed_late_s`` before the fault
was noticed, for a fault may corrupt the tracks before its monitor flags it), and once the fault
has lasted ``minimal_risk_after_s`` it stops in its lane at ``controlled_stop_decel_mps2`` or
harder (the minimal-risk maneuver). An actuator fault forbids lane changes and starts that stop
at once; with the steering stuck, at ``stuck_steering_stop_decel_mps2`` (as hard as the brakes
go), for the ego drifts sideways until it stands, by the length of its stop times its heading off
the lane and more: stuck mid-change at 26 m/s, at 6 m/s^2 it drifted two lanes (the Stack's steering fallback then
trades some of that braking for a yaw moment by the brakes: ``controllers.brake_steer``). The stop never
ends inside a junction: with one ahead that the ego can still stop for at
``junction_stop_decel_mps2``, it stops at its line; one it cannot stop for, or is inside, it
clears first, until its tail is ``junction_clear_margin_m`` out (braking meanwhile only for the
last leader seen).

RSS parameters (Shalev-Shwartz et al. 2017, "On a formal model of safe and scalable
self-driving cars"): response time 0.5 s for the ego and 1.0 s for others, at most
2 m/s^2 of acceleration during the response, at least 4 m/s^2 of braking by the rear
vehicle, at most 8 m/s^2 by the front one.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field, fields

import numpy as np

from hierarchy.layers import TacticalPolicy, reset_if_supported
from hierarchy.types import ALL_WAY_STOP, LEFT, RIGHT, Decision, GiveWay, JunctionAhead, Maneuver, Neighbour, WorldModel
from hierarchy.validation import require_finite
from planners.right_of_way import (
    GapAcceptance,
    conflict_zone,
    crossing_in_path,
    view_matters,
    waiting_at_their_lines,
)
from planners.right_of_way import give_way as right_of_way
from planners.unseen_traffic import EgoView, UnseenTraffic, UnseenTrafficConfig

MANEUVERS = tuple(Maneuver)
FULL_STOP_LINK_STATES = "sw"  # a stop sign, an all-way stop (SUMO link states)


class PassThroughSupervisor:
    """Approves every maneuver whose target lane exists, never aborts or brakes: the 'no supervisor' ablation."""

    name = "none"

    def review(self, world: WorldModel, proposed: Maneuver) -> Decision:
        if world.lanes.has_lane(proposed.lane_offset):
            return Decision(proposed=proposed, approved=proposed)
        return Decision(proposed=proposed, approved=Maneuver.KEEP_LANE, decided_by="supervisor",
                        override_reason="no_lane")

    def allowed(self, world: WorldModel) -> np.ndarray:
        return np.array([world.lanes.has_lane(m.lane_offset) for m in MANEUVERS])

    def should_abort(self, world: WorldModel, target_offset: int, returning: bool = False) -> bool:
        return False

    def emergency_brake(self, world: WorldModel) -> bool:
        return False

    def give_way(self, world: WorldModel) -> GiveWay | None:
        return None

    def minimal_risk_decel_mps2(self, world: WorldModel) -> float | None:
        return None


@dataclass(frozen=True)
class SupervisorConfig:
    ego_response_s: float = 0.5
    other_response_s: float = 0.75
    response_accel_mps2: float = 2.0
    rear_brake_min_mps2: float = 6.0
    front_brake_max_mps2: float = 8.0
    uncertainty_sigmas: float = 2.0
    min_time_to_collision_s: float = 3.0
    max_track_sigma_m: float = 1.5
    mandatory_margin_m: float = 150.0
    lane_end_margin_m: float = 200.0
    aeb_time_to_collision_s: float = 1.5
    aeb_release_time_to_collision_s: float = 3.0
    abort_gap_factor: float = 0.5
    abort_stop_decel_mps2: float = 4.0  # a change is aborted only where the ego can stop braking at this in the lane
    # it is in before that lane ends
    merging_horizon_s: float = 2.0
    min_lane_change_speed_mps: float = 5.0
    slow_lane_change_room_m: float = 20.0  # slower than that, a lane change starts only with this much room ahead
    lane_change_room_s: float = 4.0  # at any speed, a change starts only this many seconds' drive before a red line
    # or a junction where the ego turns or a foe crosses its path at more than this angle (not a highway's merges),
    crossing_junction_angle_rad: float = 0.3
    queue_stop_decel_mps2: float = 3.0  # or before where the target lane's car ahead would stand braking at this
    # (before a red or amber line, or slower than min_lane_change_speed_mps: at the end of a queue)
    origin_leader_clear_s: float = 3.0  # a change starts only if the ego keeps standstill_gap_m this long to the car
    # ahead in the lane it leaves, at their speeds (about the time the lateral move takes to leave the lane), the ego's
    lane_change_creep_speed_mps: float = 3.0  # at least this (slower, the planner's lateral move runs by distance)
    lane_change_max_lateral_speed_mps: float = 0.5  # a change starts only with the ego moving across its lane no
    # faster (town 3,047,127: the change left begun 0.6 s after an abort's return, swinging right at 2.8 m/s, ran
    # the ego off the road to the right)
    minimal_risk_after_s: float = 1.0
    fault_noticed_late_s: float = 1.0  # the health monitor may flag a fault this late: the tracks before are suspect
    controlled_stop_decel_mps2: float = 2.0
    stuck_steering_stop_decel_mps2: float = 8.0
    established_perception_for_lane_change: bool = True  # no change until a track is confirmed (or the window ran)
    junction_stop_decel_mps2: float = 6.0  # the minimal-risk stop brakes up to this to stop short of a junction
    junction_clear_margin_m: float = 2.0  # it stops only once its tail is this far out of the junction
    junction_stop_short_m: float = 2.0  # before a junction, it aims to stand this far short of the line
    junction_exit_room_m: float = 15.0  # until the ego's tail is this far out of a junction, a lane change starts
    junction_exit_clearance_m: float = 30.0  # only with no moving track off the lanes (in the junction) this near
    gap_acceptance: GapAcceptance = field(default_factory=GapAcceptance)
    unseen_traffic: UnseenTrafficConfig = field(default_factory=UnseenTrafficConfig)
    clear_ahead_m: float = 100.0
    stop_line_reach_m: float = 3.0  # a stop this close to the line counts as the full stop a stop sign asks for
    all_way_first_wait_s: float = 6.0  # at an all-way stop, how long the ego lets go first a car that was there first
    inside_set_off_wait_s: float = 3.0  # standing inside an all-way stop, how long after a car stops at its line the
    # ego takes it as setting off across its way (after that, it waits for the ego)
    standstill_gap_m: float = 3.0
    keep_right: bool = False  # keep-right rules (see the module docstring); False: free lane choice
    keep_right_decel_mps2: float = 1.5
    keep_right_lookahead_m: float = 120.0
    congestion_speed_mps: float = 16.7  # 60 km/h
    congestion_pass_mps: float = 5.6  # 20 km/h
    keep_right_free_headway_s: float = 8.0

    def __post_init__(self) -> None:
        may_be_zero = ("slow_lane_change_room_m", "lane_change_room_s", "fault_noticed_late_s", "junction_clear_margin_m",
                       "junction_stop_short_m", "junction_exit_room_m")
        require_finite(self, (f.name for f in fields(self)
                              if f.name not in ("gap_acceptance", "unseen_traffic", "keep_right",
                                                "established_perception_for_lane_change", *may_be_zero)))
        require_finite(self, may_be_zero, strict=False)


def room_to_change_lanes_m(world: WorldModel, offset: int) -> float:
    """How far the ego can drive on while it changes ``offset`` lanes: to the stop line of a red or amber light, or
    to the nearest track ahead in the target lane."""
    ahead, _ = world.neighbours(offset)
    return min(world.route.distance_to_stop_m, math.inf if ahead is None else ahead.gap_m)


def gap_to_leader_after_m(world: WorldModel, after_s: float, min_speed_mps: float = 0.0) -> float:
    """The gap to the car ahead in the ego's lane ``after_s`` on, both at their speeds, the ego's at least
    ``min_speed_mps`` (inf: none ahead)."""
    ahead = world.neighbours(0)[0]
    if ahead is None:
        return math.inf
    closing_mps = max(world.ego.speed_mps, min_speed_mps) - ahead.track.speed_mps
    return ahead.gap_m - max(closing_mps, 0.0) * after_s


def distance_to_crossing_m(junction: JunctionAhead | None, min_angle_rad: float) -> float:
    """How far ahead the ego's lane ends in a junction where its connection turns, or another crosses it, by more than
    ``min_angle_rad`` (inf: none ahead, or the ego is inside one)."""
    if junction is None or junction.distance_m < 0.0:
        return math.inf
    crossed = any(f.angle_rad > min_angle_rad for f in junction.foes)  # (nan, where only bodies touch: no)
    return junction.distance_m if crossed or junction.turn_rad > min_angle_rad else math.inf


def rss_safe_distance(rear_speed_mps: float, front_speed_mps: float, response_s: float, accel_mps2: float,
                      rear_brake_mps2: float, front_brake_mps2: float) -> float:
    """RSS minimum longitudinal gap between a rear and a front vehicle driving the same way (m)."""
    v_r, v_f = max(rear_speed_mps, 0.0), max(front_speed_mps, 0.0)
    v_after = v_r + response_s * accel_mps2
    d = v_r * response_s + 0.5 * accel_mps2 * response_s ** 2 + v_after ** 2 / (2 * rear_brake_mps2) \
        - v_f ** 2 / (2 * front_brake_mps2)
    return max(d, 0.0)


def _traffic_off_the_lanes_near(world: WorldModel, within_m: float) -> bool:
    """Whether a moving track with no lane (crossing, or on a junction's lanes) is within ``within_m`` of the ego."""
    ego = world.ego
    return any(t.lane_index is None and t.speed_mps > 1.0 and math.hypot(t.mean[0] - ego.x, t.mean[1] - ego.y) < within_m
               for t in world.tracks)


def _distinct(*neighbours: Neighbour | None) -> list[Neighbour]:
    """The neighbours given, without None and without a second one of the same track."""
    found: list[Neighbour] = []
    for n in neighbours:
        if n is not None and all(n.track.track_id != m.track.track_id for m in found):
            found.append(n)
    return found


def lane_ends_sooner(world: WorldModel, offset: int, margin_m: float) -> bool:
    """Whether the lane ``offset`` ends before the goal and before the ego's own lane does (less a margin)."""
    left_on_target = world.lane_left_m(offset)
    return world.lane_ends_before_goal(offset) and (left_on_target < margin_m
                                                     or left_on_target + margin_m < world.lane_left_m(0))




class SafetySupervisor:
    """Legality, safety and certainty checks with fallback, lane-change abort and AEB (see the module docstring)."""

    name = "safety"

    def __init__(self, config: SupervisorConfig = SupervisorConfig(), fallback: TacticalPolicy | None = None):
        self.config = config
        self.fallback = fallback
        self.unseen = UnseenTraffic(config.unseen_traffic)
        self.reset()

    def reset(self) -> None:
        self._braking = False
        self._odometer_m, self._last_t = 0.0, None
        # (t, odometer, worst-case stop of the leader ahead) on the healthy ticks of the last fault_noticed_late_s
        self._healthy: deque[tuple[float, float, float]] = deque()
        self._degraded_since: float | None = None
        self._in_junction_at_m = -math.inf  # the odometer when the ego's front was last inside a junction
        self._stopped_at_line = False  # at the stop sign or all-way stop ahead
        self._there_first: frozenset[int] = frozenset()  # at an all-way stop: the cars standing at their lines then
        self._stopped_at_t = 0.0
        self._standing_since: dict[int, float] = {}  # near an all-way stop: since when each standing track stands
        self.unseen.reset()
        reset_if_supported(self.fallback)

    # --- checks --------------------------------------------------------------------------

    def gap_is_safe(self, world: WorldModel, offset: int, margin: float = 1.0, ahead_too: bool = True) -> str | None:
        """None when the lane ``offset`` has safe gaps ahead (unless not ``ahead_too``) and behind, else the reason it
        has not."""
        c = self.config
        # the lane's own neighbours and those coming into it: one changing in must not hide one in the lane behind it
        in_lane, coming_in = world.neighbours(offset), world.neighbours(offset, c.merging_horizon_s, signalled=True)
        v = world.ego.speed_mps
        for ahead in _distinct(in_lane[0], coming_in[0]) if ahead_too else ():
            gap = ahead.gap_m - c.uncertainty_sigmas * ahead.track.position_sigma_m
            need = rss_safe_distance(v, ahead.track.speed_mps, c.ego_response_s, c.response_accel_mps2,
                                     c.rear_brake_min_mps2, c.front_brake_max_mps2)
            if gap < margin * need:
                return "unsafe_gap_ahead"
            if ahead.closing_speed_mps > 0 and gap / ahead.closing_speed_mps < margin * c.min_time_to_collision_s:
                return "low_ttc_ahead"
        for behind in _distinct(in_lane[1], coming_in[1]):
            gap = behind.gap_m - c.uncertainty_sigmas * behind.track.position_sigma_m
            need = rss_safe_distance(behind.track.speed_mps, v, c.other_response_s, c.response_accel_mps2,
                                     c.rear_brake_min_mps2, c.front_brake_max_mps2)
            if gap < margin * need:
                return "unsafe_gap_behind"
            if behind.closing_speed_mps > 0 and gap / behind.closing_speed_mps < margin * c.min_time_to_collision_s:
                return "low_ttc_behind"
        return None

    def rejection(self, world: WorldModel, maneuver: Maneuver) -> str | None:
        """Why ``maneuver`` may not start now (None: it may)."""
        offset = maneuver.lane_offset
        if offset == 0:
            return None
        c, lanes, route = self.config, world.lanes, world.route
        if not lanes.has_lane(offset):
            return "no_lane"
        if self._in_junction(world):
            # its lanes there are the connections of the lanes before, each aimed at its own exit lane (random
            # 3,033,013: the route's change right, approved 0.4 m into a left turn, ran on through it beside a car
            # taking the other connection, which drove into it)
            return "in_junction"
        if route.required_lane_offset * offset <= 0 and route.required_lane_offset != 0 \
                and route.distance_to_mandatory_change_m < c.mandatory_margin_m * (1 + abs(route.required_lane_offset)):
            return "route_requires_other_side"
        if lane_ends_sooner(world, offset, c.lane_end_margin_m) and route.required_lane_offset * offset <= 0:
            return "target_lane_ends"
        crossing = distance_to_crossing_m(route.junction, c.crossing_junction_angle_rad)
        if world.ego.speed_mps < c.min_lane_change_speed_mps:
            if route.required_lane_offset * offset <= 0:
                # in a queue a lane change takes many metres of sideways creeping, straddling two lanes: only for the route
                return "too_slow_for_lane_change"
            # it would stop across the line, its tail in the lane it left (random 3,028,130: begun for the route at
            # 4.8 m/s 12 m short of a junction, where it gave way at 49 degrees to its lane, a car passing in the lane
            # it had left ran into its tail)
            if min(room_to_change_lanes_m(world, offset), crossing) < c.slow_lane_change_room_m:
                return "no_room_to_finish_lane_change"
        elif self._no_room_for_a_lane_change(world, offset):
            # braking for a red light it would slow to a creep mid-change; a change carried into a junction leaves
            # the ego on the connection of the lane it left, aimed at the other's (random town dqn 6107: off the road)
            return "no_room_to_finish_lane_change"
        if gap_to_leader_after_m(world, c.origin_leader_clear_s, c.lane_change_creep_speed_mps) < c.standstill_gap_m:
            # it would brake for that car before it is out of its lane, and stop across the line (random 3,033,013:
            # the route's change right at 9 m/s 27 m behind a car standing in the lane it left)
            return "origin_leader_too_close"
        if self._out_of_junction_m < world.ego_length_m + c.junction_exit_room_m \
                and _traffic_off_the_lanes_near(world, c.junction_exit_clearance_m):
            return "traffic_out_of_junction"
        if abs(world.ego_lateral_speed_mps()) > c.lane_change_max_lateral_speed_mps:
            return "ego_not_settled"
        if world.perception_degraded:
            return "perception_degraded"
        if not world.perception_established and c.established_perception_for_lane_change:
            return "perception_not_established"
        if world.actuator_fault is not None:
            return "actuator_fault"
        for neighbour in world.neighbours(offset):
            if neighbour is not None and neighbour.gap_m < 60.0 and neighbour.track.position_sigma_m > c.max_track_sigma_m:
                return "uncertain_track"
        return self.gap_is_safe(world, offset)

    def _no_room_for_a_lane_change(self, world: WorldModel, offset: int = 0) -> bool:
        """Whether a red or amber line, a junction where ways cross, or where the nearest car ahead in the lane
        ``offset`` would stand is nearer than ``lane_change_room_s`` of driving (at least ``slow_lane_change_room_m``):
        a lateral move begun now would end there, or not end. That car counts before a red or amber line (it joins
        the queue there) or slower than ``min_lane_change_speed_mps`` (in one), standing after braking at
        ``queue_stop_decel_mps2``."""
        c, route = self.config, world.route
        room_m = min(route.distance_to_stop_m, distance_to_crossing_m(route.junction, c.crossing_junction_angle_rad))
        ahead = world.neighbours(offset)[0] if offset else None
        if ahead is not None and (math.isfinite(route.distance_to_stop_m)
                                  or ahead.track.speed_mps < c.min_lane_change_speed_mps):
            # round 25, random 3,070,069: begun at 9.8 m/s 77 m before a red light, 16 m behind a car at 5.1 m/s
            # slowing into the queue there, the change braked at 5.5 m/s^2 and left the ego standing with its body
            # over the line, where a car passing in the lane it had left hit it
            room_m = min(room_m, ahead.gap_m + ahead.track.speed_mps ** 2 / (2.0 * c.queue_stop_decel_mps2))
        return room_m < max(c.slow_lane_change_room_m, world.ego.speed_mps * c.lane_change_room_s)

    @property
    def _out_of_junction_m(self) -> float:
        """How far the ego has driven since its front was last inside a junction (by the odometer)."""
        return self._odometer_m - self._in_junction_at_m

    def _in_junction(self, world: WorldModel) -> bool:
        """Whether the ego's front is inside a junction, or its tail still is (by the odometer of the ticks before)."""
        junction = world.route.junction
        return (junction is not None and junction.distance_m < 0.0) or world.ego.lane_id.startswith(":") \
            or self._out_of_junction_m < world.ego_length_m

    def allowed(self, world: WorldModel) -> np.ndarray:
        """Mask of the maneuvers that would be approved now, in Maneuver order."""
        return np.array([self.rejection(world, m) is None for m in MANEUVERS])

    # --- decisions -------------------------------------------------------------------------

    def review(self, world: WorldModel, proposed: Maneuver) -> Decision:
        reason = self.rejection(world, proposed)
        if reason is None:
            if proposed is Maneuver.KEEP_LANE and self._right_lane_is_free(world):
                return Decision(proposed, Maneuver.CHANGE_RIGHT, decided_by="supervisor", override_reason="keep_right")
            return Decision(proposed=proposed, approved=proposed)
        if self.fallback is not None:
            alternative = self.fallback.act(world)
            if alternative is not proposed and self.rejection(world, alternative) is None:
                return Decision(proposed, alternative, decided_by="fallback", override_reason=reason)
        return Decision(proposed, Maneuver.KEEP_LANE, decided_by="supervisor", override_reason=reason)

    def _right_lane_is_free(self, world: WorldModel) -> bool:
        """Under keep-right rules: a change to the right would pass every check and nothing drives ahead there within
        the free headway."""
        c = self.config
        if not c.keep_right or self.rejection(world, Maneuver.CHANGE_RIGHT) is not None:
            return False
        ahead, _ = world.neighbours(-1)
        return ahead is None or ahead.gap_m > c.keep_right_free_headway_s * world.ego.speed_mps

    def speed_cap_mps(self, world: WorldModel) -> float | None:
        """Under keep-right rules, the highest speed at which the ego does not overtake on the right (see the module
        docstring), or None."""
        c = self.config
        if not c.keep_right:
            return None
        cap = None
        for offset in range(1, world.lanes.lane_count - world.lanes.lane_index):  # every lane to the left
            ahead, _ = world.neighbours(offset)
            if ahead is None or ahead.gap_m > c.keep_right_lookahead_m:
                continue
            v_left = ahead.track.speed_mps
            if v_left < c.congestion_speed_mps:
                v_left += c.congestion_pass_mps
            v = (v_left ** 2 + 2.0 * c.keep_right_decel_mps2 * max(ahead.gap_m + ahead.track.length_m, 0.0)) ** 0.5
            cap = v if cap is None else min(cap, v)
        return cap

    def should_abort(self, world: WorldModel, target_offset: int, returning: bool = False) -> bool:
        """A running lane change whose target-lane gap has closed to under half the safe distance: ahead and behind
        before the ego is across, behind only once it is.

        Asked until the ego is centred, so ``target_offset`` is 0 once it is across. Across, the car ahead is the
        ego's leader, braked for in this lane; taking the ego back over the line for it does not help and, slowing
        into a queue, stopped it on the line. A change not yet across is
        also aborted when the ego has slowed into a queue (unless the route needs it): creeping sideways at walking
        pace cannot be steered cleanly. Never where the lane it is in ends before the ego could stop in it
        (``_would_run_out_of_lane``). Not a return from an abort (``returning``): the ego straddles the line, the
        lane SUMO places it in flips as it creeps, and each flip would abort the return towards the other lane. On
        degraded perception the ego stays in the lane it is in: a change not across is aborted, one across is
        finished there, never taken back over the boundary.
        """
        c, route = self.config, world.route
        if world.perception_degraded or world.actuator_fault is not None:
            return target_offset != 0  # cross no boundary on untrusted tracks or actuators: stay in this lane
        if self._would_run_out_of_lane(world, target_offset):
            return False
        if target_offset == 0 and self._no_room_for_a_lane_change(world):
            # across, this near a junction the way back over the line would end in it, or with the ego standing on
            # the line before it (round 27, random 3,073,068: taken back 12 m before a priority junction for a car
            # closing behind, the ego stopped astride the line, and that car hit it)
            return False
        if target_offset != 0 and not returning and world.ego.speed_mps < c.min_lane_change_speed_mps \
                and route.required_lane_offset * target_offset <= 0:
            return True
        # across, the car ahead does not count (town 3,050,075, docs/reliability.md: fled back from a queue's car, the
        # ego stopped on the line and was hit there from behind 24 s later)
        return self.gap_is_safe(world, target_offset, margin=c.abort_gap_factor, ahead_too=target_offset != 0) \
            is not None

    def _would_run_out_of_lane(self, world: WorldModel, target_offset: int) -> bool:
        """Whether an abort now would leave the ego in a lane that stops nearer than it could stop in it (braking at
        ``abort_stop_decel_mps2``): the change goes on (not across, unless a car in the target lane is alongside).
        That lane is the one the ego is in while not across, else the one it left, on the side it still straddles
        towards. Round 19's fsm 3,056,108: aborted 5 m before its lane's end at 7 m/s for a car closing behind in the
        target lane, the ego overran the end into the junction; there, placed in the target lane, it was sent back
        towards the lane it had left, stopped, and that car ran into it."""
        stay = 0 if target_offset != 0 else (LEFT if world.ego.d > 0.0 else RIGHT)
        speed = world.ego.speed_mps
        if not world.lanes.has_lane(stay) or not world.lane_is_dropped(stay) \
                or world.lane_left_m(stay) >= speed ** 2 / (2.0 * self.config.abort_stop_decel_mps2):
            return False
        # the ego leaves its lane either way, into the target lane or over the lane's end; not into a car alongside
        return target_offset == 0 or all(n is None or n.gap_m > 0.0 for n in world.neighbours(
            target_offset, self.config.merging_horizon_s, True))

    def emergency_brake(self, world: WorldModel) -> bool:
        """AEB: brake fully while the time to collision with the leader, or a track the ego's body overlaps, is short
        (with hysteresis)."""
        # the shortest time to collision, not the nearest track's: one merging in ahead, faster than the ego, must not
        # hide a standing car in its path beyond it, nor one that turns off past a body reaching in from beside
        ttc = min((max(n.gap_m, 0.0) / n.closing_speed_mps
                   for n in (world.neighbours(0, 0.5 * self.config.merging_horizon_s)[0], *world.leaders_in_path())
                   if n is not None and n.closing_speed_mps > 0.0), default=np.inf)
        threshold = self.config.aeb_release_time_to_collision_s if self._braking else self.config.aeb_time_to_collision_s
        self._braking = ttc < threshold
        return self._braking

    def give_way(self, world: WorldModel) -> GiveWay | None:
        """Whether and where the ego waits at the junction ahead (planners/right_of_way.py) or for a track crossing its
        path there, or None. Inside a junction only at a turn's waiting point or short of a conflict it can still stop
        for; inside one entered with priority only for a track in its path.

        At a stop sign or an all-way stop the ego first comes to a full stop at the line; at an all-way stop it then
        lets go first the cars that stood at their lines when it stopped (``there_first``), as SUMO's drivers do.
        """
        junction, c = world.route.junction, self.config
        if junction is None or junction.distance_m < 0.0:  # inside: the next stop sign asks for its own stop
            self._stopped_at_line, self._there_first = False, frozenset()
        if junction is None:
            self._standing_since = {}
            return None
        if junction.distance_m >= 0.0 and junction.link_state in FULL_STOP_LINK_STATES and not self._stopped_at_line:
            self._stopped_at_line = world.ego.speed_mps < 0.1 and junction.distance_m <= c.stop_line_reach_m
            if not self._stopped_at_line:
                return GiveWay("stop_sign", junction.distance_m)
            self._there_first = waiting_at_their_lines(junction, world.tracks, c.gap_acceptance) \
                if junction.link_state == ALL_WAY_STOP else frozenset()
            self._stopped_at_t = world.t
        if self._there_first and junction.distance_m >= 0.0:
            # first come, first served: a car that stood at its line when the ego stopped at its own goes first; once
            # it moves, the gap acceptance has it; if it has not moved off in all_way_first_wait_s, it lets the ego go
            self._there_first &= waiting_at_their_lines(junction, world.tracks, c.gap_acceptance)
            if self._there_first and world.t - self._stopped_at_t < c.all_way_first_wait_s:
                return GiveWay("there_first", junction.distance_m)
        entered_with_priority = junction.distance_m < 0.0 and not junction.gives_way  # nothing to yield to inside
        wait = None if entered_with_priority else \
            right_of_way(junction, world.tracks, world.ego.speed_mps, world.ego_length_m, c.gap_acceptance,
                         self._unseen_traffic(world))
        crossing = crossing_in_path(world.lanes.ego_lane, world.ego.speed_mps, world.ego_length_m, world.ego_width_m,
                                    world.tracks, junction, c.gap_acceptance, self._may_set_off(world, junction))
        return min((w for w in (wait, crossing) if w is not None), key=lambda w: w.stop_m, default=None)

    def _may_set_off(self, world: WorldModel, junction: JunctionAhead) -> frozenset[int]:
        """The ego standing inside an all-way stop: the tracks that have stood for less than ``inside_set_off_wait_s``,
        which, at their lines, may set off across its way. A SUMO driver goes after its stop whether it sees the
        ego or not: a 12-m truck did, 0.5 s after it stopped, and swept the ego that had moved off 1.4 m into its
        way (random 3,054,071 on town 186; standing on, the ego would have been passed 0.25 m off)."""
        if junction.link_state != ALL_WAY_STOP:
            self._standing_since = {}
            return frozenset()
        moving_mps = self.config.gap_acceptance.moving_mps
        self._standing_since = {t.track_id: self._standing_since.get(t.track_id, world.t)
                                for t in world.tracks if t.speed_mps <= moving_mps}
        if junction.distance_m >= 0.0 or world.ego.speed_mps > moving_mps:
            return frozenset()
        return frozenset(i for i, since in self._standing_since.items()
                         if world.t - since < self.config.inside_set_off_wait_s)

    def _unseen_traffic(self, world: WorldModel) -> tuple[float | None, ...] | None:
        """Per foe of the junction ahead, the nearest place on its path where a car not seen may be (None where the
        view does not count or the perception sees everything). The grids are kept up to date from 30 m before
        the view counts, so that what the ego saw on its way in is remembered."""
        junction, ga = world.route.junction, self.config.gap_acceptance
        if world.sensor_coverage is None or not view_matters(junction, world.ego.speed_mps, ga, early_m=30.0):
            return None
        zone_s = tuple(conflict_zone(f, ga).start_s for f in junction.foes)
        view = EgoView(world.sensor_coverage, np.array([world.ego.x, world.ego.y]), world.ego.yaw)
        self.unseen.update(junction, zone_s, world.tracks, view, world.t)
        return tuple(self.unseen.nearest_s(i) for i in range(len(junction.foes)))

    def minimal_risk_decel_mps2(self, world: WorldModel) -> float | None:
        """The braking the degraded-perception or actuator-fault response needs now (see the module docstring), or None."""
        c, v = self.config, world.ego.speed_mps
        if self._last_t is not None:
            self._odometer_m += v * (world.t - self._last_t)
        self._last_t = world.t
        junction = world.route.junction
        if junction is not None and junction.distance_m < 0.0:
            self._in_junction_at_m = self._odometer_m  # SUMO's lane is the front's: the tail is still inside after it
        actuator_stop = None if world.actuator_fault is None else \
            c.stuck_steering_stop_decel_mps2 if world.actuator_fault == "steering" else c.controlled_stop_decel_mps2
        if not world.perception_degraded:
            self._degraded_since = None
            leaders = (n for n in (world.neighbours(0)[0], world.leader_in_path()) if n is not None)
            worst_stop_m = min((n.gap_m + n.track.speed_mps ** 2 / (2.0 * c.front_brake_max_mps2) for n in leaders),
                               default=c.clear_ahead_m)
            self._healthy.append((world.t, self._odometer_m, worst_stop_m))
            while world.t - self._healthy[0][0] > c.fault_noticed_late_s + 1e-9:
                self._healthy.popleft()
            return actuator_stop
        if self._degraded_since is None:
            self._degraded_since = world.t
        room_m = min((worst_stop_m - (self._odometer_m - odometer) for _, odometer, worst_stop_m in self._healthy),
                     default=0.0) - c.standstill_gap_m
        stop = actuator_stop or 0.0
        if world.t - self._degraded_since >= c.minimal_risk_after_s - 1e-9:
            stop = max(stop, c.controlled_stop_decel_mps2)
        needed = max(v ** 2 / (2.0 * max(room_m, 0.1)), self._stop_outside_junctions(world, stop))
        return needed if needed > 0.0 else None  # at a standstill after the delay: holds the brake

    def _stop_outside_junctions(self, world: WorldModel, decel_mps2: float) -> float:
        """The minimal-risk stop's braking, so that the ego stands outside junctions: at the line of the one ahead
        when it can stop there at ``junction_stop_decel_mps2``; none until its tail has cleared one it cannot stop
        for."""
        junction, v = world.route.junction, world.ego.speed_mps
        if v < 0.1 or world.actuator_fault == "steering":
            return decel_mps2  # with the steering stuck the ego drifts sideways: it stops at once wherever it is
        if self._out_of_junction_m < world.ego_length_m + self.config.junction_clear_margin_m:
            return 0.0  # inside, or its tail is: clear it
        if junction is None:
            return decel_mps2
        c = self.config
        if v ** 2 / (2.0 * max(junction.distance_m, 0.1)) > c.junction_stop_decel_mps2:
            return 0.0  # too close to stop short of it: clear it
        # short of the line, not at it: a stop at the line ended with the front a few centimetres in, where the
        # stack, inside, drove on into the junction at the amber once the sensor came back (town soak 3,004,422)
        aim_m = junction.distance_m - c.junction_stop_short_m
        to_aim_decel = min(v ** 2 / (2.0 * max(aim_m, 0.1)), c.junction_stop_decel_mps2)
        # (before the stop begins, with no braking asked yet, the ego does not drive on into the junction either: fsm
        # 3,034,110, a frozen sensor noticed 0.9 m short of a junction where it gave way to a crossing car, crept in
        # blind during the stop's delay and ran into that car)
        stands_beyond_m = v ** 2 / (2.0 * decel_mps2) if decel_mps2 > 0.0 else math.inf
        return max(decel_mps2, to_aim_decel) if stands_beyond_m > aim_m else decel_mps2

