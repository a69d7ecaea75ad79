"""Trajectory planner: a maneuver becomes a time-stamped reference in the Frenet frame of the target lane.

Laterally a quintic moves the ego from where it is to the target lane's centre in a
time set by comfort limits on lateral acceleration and jerk, on a clock that runs in time and,
slower than ``lateral_clock_speed_mps``, by distance; the plan is kept while the
target lane stays the same (across edges and junctions), and re-planned from the
current lateral state when the target changes (a new lane change, or an abort back to
the origin lane) or the ego fell more than ``replan_lateral_lag_m`` behind it.
Longitudinally IDM runs over the horizon behind the nearest leader in the origin and target
lanes, under the speed limit, a curve speed and a stop line.
The reference yaw is sideslip-consistent, for a model referenced at the centre of gravity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from hierarchy.types import LEFT, RIGHT, LanePath, Maneuver, Neighbour, Trajectory, WorldModel
from hierarchy.validation import require_finite
from planners.right_of_way import time_to_cover_s
from planners.trajectory.frenet import FrenetFrame
from planners.trajectory.idm import IDMParams, idm_accel
from planners.trajectory.quintic import Quintic, lane_change_duration_s


@dataclass(frozen=True)
class TrajectoryConfig:
    horizon_s: float = 3.0
    dt_s: float = 0.1
    cg_to_rear_m: float = 1.5
    max_speed_mps: float = 33.4
    max_lat_accel_mps2: float = 2.0
    lane_change_lat_accel_mps2: float = 1.0
    lane_change_lat_jerk_mps3: float = 1.0
    min_lane_change_s: float = 3.0
    replan_lateral_speed_tolerance_mps: float = 0.3
    replan_lateral_lag_m: float = 1.0  # the ego this far off its lateral plan: re-planned from where it is
    lateral_clock_speed_mps: float = 3.0  # slower, the lateral plan runs by distance, not time
    abort_margin_m: float = 0.3
    curve_preview_m: float = 150.0
    max_stop_decel_mps2: float = 4.0
    max_decel_mps2: float = 8.0
    max_curvature_1pm: float = 0.2
    long_vehicle_m: float = 7.0  # a vehicle this long is not driven beside in a turn ...
    long_vehicle_moving_mps: float = 0.5  # ... moving faster than this, alongside
    turn_beside_min_rad: float = 0.5  # a turn through at least this ...
    turn_beside_preview_m: float = 40.0  # ... within this ahead of the ego's front, or inside it
    curve_brake_onset_mps2: float = 2.0  # a curve ahead asking for braking this hard is braked for at that rate (inf:
    # never; the IDM alone eases towards the curve limit)
    abort_max_curvature_1pm: float = 0.2  # an abort's return no sharper, at the slowest its clock runs (inf: no bound)
    abort_max_lat_accel_mps2: float = 3.0  # ... and with no more lateral acceleration than this (inf: no bound)
    idm: IDMParams = field(default_factory=IDMParams)
    # on roads limited to urban speeds: queues discharge at a signal's green as SUMO's drivers do
    urban_idm: IDMParams = field(default_factory=lambda: IDMParams(time_headway_s=1.0, max_accel_mps2=2.0))
    urban_speed_limit_mps: float = 16.7  # 60 km/h
    clearing_accel_mps2: float = 2.5  # inside a junction entered without priority: clear it briskly
    clearing_lat_accel_mps2: float = 3.0
    merge_anticipation_s: float = 4.0  # a car ahead whose lane beside the ego's ends within this (at its speed) merges
    waiting_to_come_in_mps: float = 3.0  # a car ahead beside, signalling into the ego's lane, slower than this: a leader
    waiting_to_come_in_room_m: float = 3.0  # ... braked for this much short of its rear: room for it to come in

    def __post_init__(self) -> None:
        if not (self.dt_s > 0 and self.horizon_s >= 2 * self.dt_s):
            raise ValueError(f"TrajectoryConfig: need dt_s > 0 and horizon_s >= 2 dt_s, got {self.dt_s}, {self.horizon_s}")
        require_finite(self, ("max_lat_accel_mps2", "lane_change_lat_accel_mps2", "lane_change_lat_jerk_mps3",
                              "max_stop_decel_mps2", "replan_lateral_lag_m", "lateral_clock_speed_mps"))


def merging_leaders(world: WorldModel, offset: int, anticipation_s: float) -> list[Neighbour]:
    """Cars ahead in a lane beside the lane ``offset`` that stops with no way on (an acceleration lane, a lane
    drop), so near its end that they must merge into it within ``anticipation_s``: leaders already. A car not
    yet clear ahead of the ego's front (gap <= 0) can only merge behind it and is not braked for."""
    found = []
    for beside in (offset - 1, offset + 1):
        if beside == 0 or not world.lanes.has_lane(beside) or not world.lane_is_dropped(beside):
            continue
        ahead = world.neighbours(beside)[0]
        if ahead is not None and ahead.gap_m > 0.0 and world.lane_left_m(beside) - ahead.track.s < \
                max(ahead.track.speed_mps, 1.0) * anticipation_s:
            found.append(ahead)
    return found


def signalling_leaders(world: WorldModel, offset: int) -> list[Neighbour]:
    """During a change to the lane ``offset``, the nearest car ahead, clear of the ego's front, in the lane beyond it,
    if it signals towards the target: it is changing into it, and gets room (highway-exit random 3,040,103: a truck
    changing left from the lane beyond the ego's target as the ego changed right, 2.4 m ahead of its front)."""
    if offset == 0:
        return []
    ahead = _signalling_into(world, offset + (1 if offset > 0 else -1), offset)
    return [ahead] if ahead is not None and ahead.gap_m > 0.0 else []


def _signalling_into(world: WorldModel, lane: int, into: int) -> Neighbour | None:
    """The nearest car ahead in the lane ``lane`` if it signals towards the lane ``into`` beside it (None where there
    is no such lane)."""
    ahead = world.neighbours(lane)[0]
    return ahead if ahead is not None and ahead.track.indicator == (RIGHT if lane > into else LEFT) else None


def waiting_to_come_in(world: WorldModel, offset: int, max_speed_mps: float, room_m: float) -> list[Neighbour]:
    """The nearest car ahead in each lane beside the lane ``offset``, ``room_m`` clear of the ego's front, that signals
    towards it, standing or creeping (slower than ``max_speed_mps``): it waits to come in, as at the end of a lane it must
    leave, and is a leader ``room_m`` short of its rear, where SUMO's driver finds the gap it needs behind (random
    town fsm 3,052,021: a car standing at its lane's end 40 m ahead signalled into the ego's lane for 2 s, then turned
    into it 15 m ahead of the ego at 13 m/s, which only the AEB braked for). Only before a junction, and only for a
    car with its rear before it: in a junction the lanes beside are other connections, and a signal there means a turn
    (random 3,052,068 stopped 16 s inside for one in the other lane of its exit)."""
    if world.ego.lane_id.startswith(":"):
        return []
    junction = world.route.junction
    before_m = junction.distance_m if junction is not None else math.inf
    found = []
    for beside in (offset - 1, offset + 1):
        ahead = _signalling_into(world, beside, offset)
        # one less than room_m ahead has no gap to come into ahead of the ego, nor would the ego's waiting give it one
        if ahead is not None and room_m < ahead.gap_m < before_m and ahead.track.speed_mps < max_speed_mps:
            found.append(replace(ahead, gap_m=ahead.gap_m - room_m))
    return found


def long_vehicles_turning_beside(world: WorldModel, offset: int,
                                 config: TrajectoryConfig) -> tuple[list[Neighbour], str | None]:
    """Near a turn that the lane beside on its outer side takes too, a long vehicle in that lane is not driven beside:
    one clear ahead of the ego's front is a leader; one to let by is "passing" (moving alongside, its centre ahead) or
    "closing" (alongside from behind, or closing so fast that it would be before the ego is out of the turn). In a
    turn a 12-m body cuts about 1.4 m inside its arc (SUMO lays it along the chord from front to rear, as a real
    truck's rear wheels off-track): in random towns 3,042,129, 3,042,057, 3,045,015 and 3,045,093 one swept into the
    ego's lane, passing it in the turn."""
    junction = world.route.junction
    if junction is None or junction.exit_lane is None or junction.turn_rad < config.turn_beside_min_rad \
            or junction.distance_m > config.turn_beside_preview_m:
        return [], None
    path = world.lanes.paths[offset]
    entry_heading = float(path.pose_at(path.ego_s + junction.distance_m)[2])
    exit_heading = float(junction.exit_lane.pose_at(0.0)[2])
    outer = offset + (RIGHT if math.remainder(exit_heading - entry_heading, math.tau) > 0.0 else LEFT)
    if not world.lanes.has_lane(outer):
        return [], None
    # it turns with the ego's on the route, or into another exit by a way whose bodies may touch the ego's (fsm
    # 3,055,144 on town 181: a 12-m truck turning left from the outer lane into a sharper exit set off beside the
    # ego on the same green and swept it from the side)
    beside_lane = world.lanes.paths[outer].lane_id
    if world.lane_left_m(outer) < junction.distance_m + junction.crossing_m and not any(
            f.link[0] == beside_lane and math.isnan(f.angle_rad) for f in junction.foes):
        return [], None
    ahead, behind = world.neighbours(outer)
    leaders, let_by = [], None
    if ahead is not None and ahead.track.length_m >= config.long_vehicle_m:
        if ahead.gap_m > 0.0:
            leaders.append(ahead)
        elif ahead.track.speed_mps > config.long_vehicle_moving_mps:
            let_by = "passing"
    if behind is not None and behind.track.length_m >= config.long_vehicle_m and let_by is None:
        speed = world.ego.speed_mps
        turn_speed = math.sqrt(config.clearing_lat_accel_mps2 * junction.crossing_m / junction.turn_rad)
        out_of_turn_s = time_to_cover_s(junction.distance_m + junction.crossing_m + world.ego_length_m, speed,
                                        config.urban_idm.max_accel_mps2, max(turn_speed, speed))
        alongside = behind.gap_m <= 0.0 and behind.track.speed_mps > config.long_vehicle_moving_mps
        if alongside or 0.0 < behind.gap_m < behind.closing_speed_mps * out_of_turn_s:
            let_by = "closing"
    return leaders, let_by


def curve_speed_limit(frame: FrenetFrame, ego_s: float, preview_m: float, max_lat_accel_mps2: float,
                      decel_mps2: float, speed_mps: float = 0.0) -> tuple[float, float, float]:
    """Highest speed now from which every curve within ``preview_m`` ahead is met at comfortable braking; and the
    curve that asks for the hardest braking from ``speed_mps``: how far ahead it is and the square of its speed."""
    ahead = (frame.s >= ego_s) & (frame.s <= ego_s + preview_m)
    if not np.any(ahead):
        return math.inf, math.inf, math.inf
    v_curve_sq = max_lat_accel_mps2 / np.maximum(np.abs(frame.kappa[ahead]), 1e-9)
    distance = frame.s[ahead] - ego_s
    limit_mps = float(np.sqrt(np.min(v_curve_sq + 2.0 * decel_mps2 * distance)))
    braked_for = distance >= 1.0  # the curve where the ego is already is the desired speed's (by the IDM)
    if not np.any(braked_for):
        return limit_mps, math.inf, math.inf
    distance, v_curve_sq = distance[braked_for], v_curve_sq[braked_for]
    hardest = int(np.argmax((speed_mps ** 2 - v_curve_sq) / distance))
    return limit_mps, float(distance[hardest]), float(v_curve_sq[hardest])


def lateral_clock_rate(speed_mps: float | np.ndarray, config: TrajectoryConfig) -> np.ndarray:
    """How fast the lateral plan's clock runs at ``speed_mps``: in time, and by distance when slower than
    ``lateral_clock_speed_mps`` (standing, it stops)."""
    return np.minimum(np.asarray(speed_mps, dtype=float) / config.lateral_clock_speed_mps, 1.0)


def staying_in_lane(comfortable: Quintic, d0: float, v0: float, a0: float, half_width_m: float,
                    max_lat_accel_mps2: float = math.inf) -> Quintic:
    """The slowest return to the lane centre, no slower than ``comfortable`` and with no lateral acceleration (on the
    plan's clock) above ``max_lat_accel_mps2``, whose reference never leaves the lane (|d| <= ``half_width_m``); the
    one that strays least when none stays inside (``comfortable`` when none is within the acceleration)."""
    candidates = [comfortable] + [Quintic.between(d0, v0, a0, 0.0, T) for T in np.arange(comfortable.duration_s, 0.9, -0.25)]
    def excursion_and_accel(q: Quintic) -> tuple[float, float]:
        d, _, d_ddot = q.evaluate(np.linspace(0.0, q.duration_s, 41))
        return float(np.max(np.abs(d))), float(np.max(np.abs(d_ddot)))
    scored = [(q, *excursion_and_accel(q)) for q in candidates]
    drivable = [(q, excursion) for q, excursion, accel in scored if accel <= max_lat_accel_mps2] or [scored[0][:2]]
    inside = [q for q, excursion in drivable if excursion <= half_width_m]
    return inside[0] if inside else min(drivable, key=lambda pair: pair[1])[0]


@dataclass(frozen=True)
class LateralPlan:
    """The running lateral motion: a quintic in the target lane's frame, ``elapsed_s`` into it at time ``t``.

    Its clock runs at ``lateral_clock_rate`` of the ego's speed: in time, and slower than ``lateral_clock_speed_mps``
    by distance, so that a stop does not run the plan on without the ego."""

    t: float
    elapsed_s: float
    quintic: Quintic
    lane_ids: frozenset[str]


class FrenetPlanner:
    """The default trajectory planner (see the module docstring)."""

    def __init__(self, config: TrajectoryConfig = TrajectoryConfig()):
        self.config = config
        self._frames: dict[tuple[str, ...], FrenetFrame] = {}
        self._plan: LateralPlan | None = None

    def reset(self) -> None:
        self._plan = None

    def frame(self, path: LanePath) -> FrenetFrame:
        """The (cached) Frenet frame of a lane path."""
        frame = self._frames.get(path.lane_ids)
        if frame is None:
            frame = self._frames[path.lane_ids] = FrenetFrame(path)
        return frame

    def _lateral_plan(self, world: WorldModel, path: LanePath, offset: int, slowest_mps: float) -> LateralPlan:
        """The lateral plan kept, or a new one; ``slowest_mps``: the speed profile's lowest speed."""
        c, plan = self.config, self._plan
        if plan is not None:
            elapsed = plan.elapsed_s + (world.t - plan.t) * lateral_clock_rate(world.ego.speed_mps, c)
            plan = replace(plan, t=world.t, elapsed_s=elapsed)
            # kept while the target lane stays, unless the ego fell behind it (random 3,033,013: braked hard
            # mid-change, it stood 1.5 m short of a plan that had ended; steering for it at a standstill ran it off
            # the road)
            d_plan, v_plan, a_plan = (float(x) for x in plan.quintic.evaluate(elapsed))
            if path.lane_id in plan.lane_ids and abs(path.ego_d - d_plan) <= c.replan_lateral_lag_m:
                if path.lane_ids[-1] not in plan.lane_ids:
                    plan = replace(plan, lane_ids=plan.lane_ids | frozenset(path.lane_ids))
                return plan
        # from the old plan's lateral motion while the ego follows it (a smooth reference), else from the ego's own:
        # after an abort at low speed the two can point in opposite directions, and the old one steered into the
        # lane the ego was leaving
        _, _, lane_heading = path.pose_at(path.ego_s)
        v0 = max(world.ego.speed_mps, c.lateral_clock_speed_mps) \
            * math.sin(math.remainder(world.ego.yaw - float(lane_heading), math.tau))  # per second of the plan's clock
        a0 = 0.0
        if plan is not None and abs(v_plan - v0) <= c.replan_lateral_speed_tolerance_mps:
            v0, a0 = v_plan, a_plan
        d0 = path.ego_d
        duration = lane_change_duration_s(d0, c.lane_change_lat_accel_mps2, c.lane_change_lat_jerk_mps3,
                                          c.min_lane_change_s if abs(d0) > 0.5 else 1.0)
        quintic = Quintic.between(d0, float(v0), float(a0), 0.0, duration)
        if offset == 0 and abs(d0) > 0.5:  # back to the centre of the lane the ego is in: an abort
            # no sharper than the curvature limit at the slowest the plan's clock runs (in time at speed, by distance
            # below lateral_clock_speed_mps): random town 3,043,050, aborted at 4.8 m/s braking to 2.7, 1.3 m across,
            # returned on a 1-s plan run by distance over 3 m; its reference swung 1 rad off the lane and ran it off
            # the road on the other side
            # (town 3,047,127: aborted at 6 m/s, 1.4 m across, the return asked for 7 m/s^2; the wheel, turned hard
            # and unwound at its rate limit, swung the ego 0.3 rad past its lane's heading)
            clock_speed = max(slowest_mps, c.lateral_clock_speed_mps)
            quintic = staying_in_lane(quintic, d0, float(v0), float(a0), 0.5 * path.width_m - c.abort_margin_m,
                                      min(c.abort_max_curvature_1pm * clock_speed ** 2, c.abort_max_lat_accel_mps2))
        return LateralPlan(world.t, 0.0, quintic, frozenset(path.lane_ids))

    def _speed_profile(self, world: WorldModel, path: LanePath, offset: int, frame: FrenetFrame):
        c = self.config
        turning_beside, let_by = long_vehicles_turning_beside(world, offset, c)
        # during a lane change, mind the leader in the origin lane too, and any body ahead across the ego's way to
        # its lateral target (the target lane's centre, in the ego lane's frame)
        in_path, *beyond = world.leaders_in_path(toward_d=world.ego.d - path.ego_d, lane_offset=offset) or (None,)
        leaders = [n for n in (world.neighbours(offset)[0], world.neighbours(0)[0] if offset else None,
                               in_path, *merging_leaders(world, offset, c.merge_anticipation_s),
                               *signalling_leaders(world, offset), *turning_beside,
                               *waiting_to_come_in(world, offset, c.waiting_to_come_in_mps, c.waiting_to_come_in_room_m))
                   if n is not None]
        nearest = min(leaders, key=lambda n: n.gap_m, default=None)
        gap, leader_speed = (nearest.gap_m, nearest.track.speed_mps) if nearest is not None else (np.inf, 0.0)
        to_path_end = world.lane_left_m(offset)
        if world.lane_ends_before_goal(offset) and to_path_end < gap:
            gap, leader_speed = to_path_end, 0.0  # the lane ends before the goal
        if world.route.distance_to_obstacle_m < gap:
            gap, leader_speed = world.route.distance_to_obstacle_m, 0.0
        speed0 = world.ego.speed_mps
        to_stop = world.route.distance_to_stop_m
        if to_stop < gap and speed0 ** 2 / (2.0 * max(to_stop, 0.1)) <= c.max_stop_decel_mps2:
            gap, leader_speed = to_stop, 0.0
        junction = world.route.junction
        # a long vehicle to let by: waited for at the line where the ego can stop there, else, passing, dropped back
        # from (one closing from behind would be beside the ego the longer)
        drop_back = False
        if let_by is not None:
            if 0.0 < junction.distance_m < gap and speed0 ** 2 / (2.0 * junction.distance_m) <= c.max_stop_decel_mps2:
                gap, leader_speed = junction.distance_m, 0.0
            else:
                drop_back = let_by == "passing"
        clearing = junction is not None and junction.distance_m < 0.0 and junction.gives_way  # entered giving way
        idm = c.urban_idm if path.speed_limit_mps <= c.urban_speed_limit_mps else c.idm
        if clearing:
            idm = replace(idm, max_accel_mps2=c.clearing_accel_mps2)
        curve_limit_mps, curve_m, curve_speed_sq = curve_speed_limit(
            frame, path.ego_s, c.curve_preview_m, c.clearing_lat_accel_mps2 if clearing else c.max_lat_accel_mps2,
            c.idm.comfort_decel_mps2, speed0)
        desired = min(path.speed_limit_mps, c.max_speed_mps, curve_limit_mps)
        # the IDM only eases towards a desired speed that falls as a curve nears: the reference met a turn at 10 m/s
        # (15 m/s^2 of lateral acceleration), and the MPC braked at 5 m/s^2 short of it (town 3,042,057); besides it,
        # brake at the rate that meets the curve at its speed, once that rate reaches curve_brake_onset_mps2
        onset = c.curve_brake_onset_mps2
        n = int(round(c.horizon_s / c.dt_s)) + 1
        # plain floats: thirty tiny steps cost more in numpy's indexing than in their arithmetic
        dt, min_accel, max_accel = c.dt_s, -c.max_decel_mps2, idm.max_accel_mps2
        v, distance = float(speed0), 0.0
        speed, travelled, accel = [v], [0.0], []
        # what lies in the ego's way beyond the leader, reaching in from beside: braked for too, where it asks more
        far = [(body.gap_m, body.track.speed_mps) for body in beyond if body.gap_m > gap]
        for _ in range(1, n):
            wanted = idm_accel(v, desired, gap, v - leader_speed, idm)
            for far_gap, far_speed in far:
                wanted = min(wanted, idm_accel(v, desired, far_gap, v - far_speed, idm))
            if drop_back:
                wanted = min(wanted, -c.idm.comfort_decel_mps2)
            if v * v > curve_speed_sq and distance < curve_m - 1.0:
                for_curve = (v * v - curve_speed_sq) / (2.0 * (curve_m - distance))
                if for_curve >= onset:
                    wanted = min(wanted, -for_curve)
            v_next = max(v + min(max(wanted, min_accel), max_accel) * dt, 0.0)
            accel.append((v_next - v) / dt)
            step = 0.5 * (v + v_next) * dt
            distance += step
            gap += leader_speed * dt - step
            far = [(far_gap + far_speed * dt - step, far_speed) for far_gap, far_speed in far]
            speed.append(v_next)
            travelled.append(distance)
            v = v_next
        accel.append(accel[-1])
        return np.array(speed), np.array(travelled), np.array(accel)

    def plan(self, world: WorldModel, maneuver: Maneuver) -> Trajectory:
        c = self.config
        lanes = world.lanes
        offset = maneuver.lane_offset if lanes.has_lane(maneuver.lane_offset) else 0
        path = lanes.paths[offset]
        frame = self.frame(path)
        speed, travelled, accel = self._speed_profile(world, path, offset, frame)
        self._plan = plan = self._lateral_plan(world, path, offset, float(speed.min()))
        times = np.arange(len(speed)) * c.dt_s
        clock = plan.elapsed_s + np.concatenate(([0.0], np.cumsum(lateral_clock_rate(speed[:-1], c) * c.dt_s)))
        d, d_dot, d_ddot = plan.quintic.evaluate(clock)
        # derivatives on the plan's clock become derivatives along the path (slower than lateral_clock_speed_mps the
        # clock runs by distance)
        s_dot = np.maximum(speed, c.lateral_clock_speed_mps)
        d_prime = d_dot / s_dot
        d_second = (d_ddot - d_prime * np.where(speed > c.lateral_clock_speed_mps, accel, 0.0)) / s_dot ** 2
        # a minimum spacing keeps headings defined at standstill
        s = path.ego_s + np.maximum(travelled, times * 0.05)
        x, y, heading, curvature = frame.to_cartesian(s, d, d_prime, d_second)
        curvature = np.clip(curvature, -c.max_curvature_1pm, c.max_curvature_1pm)
        sideslip = np.arcsin(np.clip(c.cg_to_rear_m * curvature, -0.9, 0.9))
        return Trajectory(t=world.t + times, x=x, y=y, yaw=heading - sideslip, speed_mps=speed,
                          curvature=curvature, maneuver=maneuver)
