"""Right of way at a junction, on tracked vehicles: whether the ego must wait at the stop line.

The net says which connections meet the ego's (``JunctionAhead.foes``, each with the point where the two
paths cross and where the two bodies may touch: the ``conflict_zone``); the tracks say who is on them. Where the
ego's link gives way, it goes only when every vehicle on a connection it yields to reaches the conflict zone at least
``margin_s`` after the ego would have cleared it (from where it is, at ``start_accel_mps2``),
and the exit lane has room for the ego beyond the junction. A vehicle already inside the
junction counts on any connection that meets the ego's; one standing at its line may set off at
any moment and counts as if it did, except at a red light or an all-way stop (whose order the
supervisor keeps); one standing farther back does not, nor one (seen or not) queued behind a car
standing in its lane short of the conflict. A car that has signalled a turn for ``indicator_trust_s``, where its lane's
turn that way leads away from the ego's path and the signal cannot mean a lane change, is taken at
its word while it is slow enough to make the turn, also by the check on tracks moving across the
ego's path inside the junction (whose straight-line prediction a turning car would cross). Timing
to the conflict point, not to the far side of the junction, is what lets a left turn go through a
gap in the oncoming traffic; where the net has a waiting point inside the junction (SUMO's
internal junction), a left turn waits there and clears when its green ends (``give_way``).
Wherever its link has priority, only the exit's room is checked.

What the sensors cannot see may hold a car: given, per foe, the nearest place on its path where a
car not seen may be (``unseen_traffic.py``), a car there at the lane's speed limit that would arrive
too soon makes the ego wait ('view_blocked'). Checked from where the ego could still stop at the
line braking at ``view_check_decel_mps2``, not on a red foe light, not while the ego clears after its
own green; at the line the ego then creeps up to short of the first conflict zone, where it sees
more, and waits there.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields

import numpy as np

from hierarchy.geometry import bodies_along, boxes_overlap, boxes_overlap_pairwise
from hierarchy.types import ALL_WAY_STOP, FoePath, GiveWay, JunctionAhead, LanePath, Track
from hierarchy.validation import require_finite


@dataclass(frozen=True)
class GapAcceptance:
    margin_s: float = 1.0
    start_accel_mps2: float = 2.0  # below the planner's clearing_accel_mps2 (2.5), with which the ego crosses
    ego_max_accel_mps2: float = 3.0  # the plant's: the soonest the ego could reach a conflict zone
    foe_start_accel_mps2: float = 2.6  # how hard a foe below its lane's speed limit may speed up towards it
    lane_match_m: float = 2.5
    blocking_match_m: float = 1.0  # a car standing this near a lane's centre line blocks the lane behind it
    heading_match_rad: float = 0.8
    lookahead_m: float = 150.0
    moving_mps: float = 0.5
    exit_room_m: float = 2.0
    clearance_m: float = 2.0  # between the two paths' centre lines, across the conflict point, for both bodies
    max_conflict_reach_m: float = 12.0  # how far along the paths a shallow crossing or a merge is a conflict
    turn_lat_accel_mps2: float = 3.0  # the planner's clearing_lat_accel_mps2: a turn caps the ego's speed through it
    wait_inside: bool = True  # a turn across oncoming traffic may wait at the net's waiting point inside the junction
    yellow_stop_decel_mps2: float = 3.0  # a foe at amber or red that can stop at this braking stops
    not_giving_way_decel_mps2: float = 4.0  # a car that gives way to the ego but could stop only braking harder (a
    # SUMO car brakes at up to 4.5 m/s^2) will not
    crossing_horizon_s: float = 3.0  # how far ahead a track moving across the ego's path is predicted
    min_turn_rate_radps: float = 0.1  # a track turning faster is predicted along its turn too
    crossing_lookahead_m: float = 40.0
    crossing_clearance_m: float = 0.5  # beside both bodies, when a crossing track is in the ego's way
    priority_crossing_clearance_m: float = 0.25  # the same, for a car (moving or standing) whose connection gives
    # way to the ego's
    waiting_outside_clearance_m: float = 0.25  # the same, for a standing one waiting at its line outside the junction
    waiting_front_in_m: float = 1.0  # a standing car with its front at most this far into the junction waits at its line
    check_view: bool = True  # count a car where the sensors cannot see
    view_check_decel_mps2: float = 3.0  # the view is checked from where the ego stops at the line braking at this
    indicator_trust_s: float = 4.0  # a turn signal shown this long is no lane change's (traffic's last 3 s)
    turning_speed_mps: float = 8.0  # the fastest a car takes a turn at a junction
    line_stop_decel_mps2: float = 4.0  # for a track crossing inside, the ego stops at its line if braking less will do
    # (0: never)
    at_line_m: float = 5.0  # a car standing with its front this near its line may set off before the ego clears

    def __post_init__(self) -> None:
        require_finite(self, (f.name for f in fields(self)
                              if f.name not in ("wait_inside", "check_view", "line_stop_decel_mps2")))
        require_finite(self, ("line_stop_decel_mps2",), strict=False)


Unseen = Sequence[float | None] | None  # per foe of the junction: where on its path a car not seen may be


def time_to_cover_s(distance_m: float, speed_mps: float, accel_mps2: float, top_speed_mps: float = math.inf) -> float:
    """Time to drive ``distance_m`` from ``speed_mps`` accelerating at ``accel_mps2`` up to ``top_speed_mps``."""
    distance_m = max(distance_m, 0.0)
    speed_mps = min(speed_mps, top_speed_mps)
    to_top_m = (top_speed_mps ** 2 - speed_mps ** 2) / (2.0 * accel_mps2)
    if distance_m <= to_top_m:
        return (-speed_mps + math.sqrt(speed_mps ** 2 + 2.0 * accel_mps2 * distance_m)) / accel_mps2
    return (top_speed_mps - speed_mps) / accel_mps2 + (distance_m - to_top_m) / top_speed_mps


def distance_speeding_up_m(steps_s: np.ndarray, speed_mps: float, accel_mps2: float,
                           top_speed_mps: float) -> np.ndarray:
    """How far a vehicle drives in ``steps_s`` from ``speed_mps``, accelerating at ``accel_mps2`` up to
    ``top_speed_mps``."""
    to_top_s = max(top_speed_mps - speed_mps, 0.0) / accel_mps2
    speeding = np.minimum(steps_s, to_top_s)
    return speed_mps * speeding + 0.5 * accel_mps2 * speeding ** 2 + max(top_speed_mps, speed_mps) * (steps_s - speeding)


def crossing_speed_mps(junction: JunctionAhead, config: GapAcceptance) -> float:
    """The ego's top speed through the junction: its connection's mean curvature at ``turn_lat_accel_mps2``."""
    turn = junction.turn_rad / max(junction.crossing_m, 1.0)
    return math.sqrt(config.turn_lat_accel_mps2 / turn) if turn > 1e-6 else math.inf


def conflict_reach_m(angle_rad: float, config: GapAcceptance) -> float:
    """How far along either path, before and after the crossing point, the two bodies could touch."""
    return min(config.clearance_m / max(math.sin(angle_rad), 1e-3), config.max_conflict_reach_m)


@dataclass(frozen=True)
class ConflictZone:
    """Where the ego and a car on a foe's path may meet: on the ego's connection, metres past its stop line, from
    its front's first place to its rear's last; on the foe's path, the same of that car."""

    ego_start_m: float
    ego_end_m: float
    start_s: float
    end_s: float


def conflict_zone(foe: FoePath, config: GapAcceptance) -> ConflictZone:
    """The conflict zone with ``foe``: ``conflict_reach_m`` either side of where the two centre lines cross, and
    wherever the two bodies may touch (``FoePath.contact``: a truck turning beside the ego's path, say)."""
    if math.isnan(foe.angle_rad):  # the centre lines stay apart: the bodies alone
        assert foe.contact is not None
        return ConflictZone(*foe.contact)
    reach = conflict_reach_m(foe.angle_rad, config)
    zone = ConflictZone(foe.ego_conflict_s - reach, foe.ego_conflict_s + reach, foe.conflict_s - reach,
                        foe.conflict_s + reach)
    if foe.contact is None:
        return zone
    ego_first, ego_last, first, last = foe.contact
    return ConflictZone(min(zone.ego_start_m, ego_first), max(zone.ego_end_m, ego_last), min(zone.start_s, first),
                        max(zone.end_s, last))


def ego_zone_start_m(foe: FoePath, config: GapAcceptance) -> float:
    """Where the conflict zone with ``foe`` begins on the ego's connection, metres past its stop line."""
    return conflict_zone(foe, config).ego_start_m


def _on_path(track: Track, path: LanePath, config: GapAcceptance, standing_any_way: bool = False,
             match_m: float | None = None) -> tuple[bool, float]:
    """Whether the track drives along ``path`` (within ``match_m``, by default ``lane_match_m``, of its centre line,
    heading its way; standing, the way it last moved, unless ``standing_any_way``), and its arc length."""
    s, _ = path.project_point(float(track.mean[0]), float(track.mean[1]))
    x, y, heading = path.pose_at(s)
    if math.hypot(track.mean[0] - x, track.mean[1] - y) > (config.lane_match_m if match_m is None else match_m):
        return False, 0.0
    if track.speed_mps > config.moving_mps:
        track_heading = math.atan2(track.mean[3], track.mean[2])
    elif standing_any_way:
        track_heading = math.nan
    else:
        track_heading = track.heading_rad  # nan: never seen moving, it may lie any way
    if math.isfinite(track_heading) and abs(math.remainder(track_heading - heading, math.tau)) > config.heading_match_rad:
        return False, 0.0
    return True, s


def arrival_at_conflict_s(track: Track, foe: FoePath, zone: ConflictZone, config: GapAcceptance,
                          link_state: str = "G", ego_inside: bool = False, queue_rear_s: float = -math.inf,
                          not_stopping_only: bool = False,
                          standing_at_line_counts: bool = True) -> tuple[float, bool, float] | None:
    """When the track's front reaches the conflict zone on ``foe`` (0: it is in it), whether it is inside the
    junction, and when its rear leaves the zone at its speed (inf: standing); None when it does not count (not on
    the path, past the conflict, too far, turning away from it, queued behind a car standing short of the conflict
    (its front short of ``queue_rear_s``, that car's rear: it cannot get there first), standing farther than
    ``at_line_m`` short of its line, standing or stopping at a red light, on a connection the ego need not yield to
    and not yet inside, or, once the ego is inside clearing the junction, standing short of the conflict: it lets the
    moving ego pass); a car standing at its line may set off at once (``standing_at_line_counts``; not at an
    all-way stop, whose order the supervisor keeps); ``not_stopping_only``: only a car not yet inside that could stop
    at its line only braking harder than ``not_giving_way_decel_mps2`` counts, on any connection."""
    on, s = _on_path(track, foe.path, config)
    rear = s - track.length_m / 2
    if not on or rear > zone.end_s:
        return None
    front = s + track.length_m / 2
    inside = front >= foe.entry_s
    moving = track.speed_mps > config.moving_mps
    if front < queue_rear_s or turning_away(track, foe, front, config):
        return None
    to_line_m = foe.entry_s - front
    to_stop_at_line_mps2 = track.speed_mps ** 2 / (2.0 * max(to_line_m, 0.1))
    if not_stopping_only:
        if inside or not moving or to_stop_at_line_mps2 <= config.not_giving_way_decel_mps2:
            return None
    elif not inside and (not (moving or standing_at_line_counts and to_line_m <= config.at_line_m)
                         or not foe.yields_to_it or to_line_m > config.lookahead_m):
        return None
    if not inside and link_state in ("y", "r") and to_stop_at_line_mps2 <= config.yellow_stop_decel_mps2:
        return None  # it can stop at the amber or red light, and will
    if inside and not moving and not foe.yields_to_it:  # it waits for the ego (or for others)
        return None
    to_go = zone.start_s - front
    leaves_s = (zone.end_s - rear) / track.speed_mps if moving else math.inf
    if to_go <= 0:
        return 0.0, inside, leaves_s
    if ego_inside and not moving:
        return None
    # a foe below its lane's speed limit may speed up to it (one pulling away at a green does)
    speed = track.speed_mps if moving else 0.0
    top_speed = max(foe.path.speed_limit_mps, speed)
    return time_to_cover_s(to_go, speed, config.foe_start_accel_mps2, top_speed), inside, leaves_s


def _signal_trusted(track: Track, config: GapAcceptance) -> bool:
    """Whether the track has shown a turn signal for ``indicator_trust_s``."""
    return track.indicator != 0 and track.indicator_on_s >= config.indicator_trust_s


def turning_away(track: Track, foe: FoePath, front_s: float, config: GapAcceptance) -> bool:
    """Whether the track, its front at ``front_s`` on the foe's path, signals a turn its approach lane takes away
    from the ego's path (``FoePath.indicators_away``), has for ``indicator_trust_s``, and is slow enough to make the
    turn (``turning_speed_mps`` once in the junction, braking at ``yellow_stop_decel_mps2`` until then)."""
    if not _signal_trusted(track, config) or track.indicator not in foe.indicators_away:
        return False
    to_entry_m = max(foe.entry_s - front_s, 0.0)
    return track.speed_mps ** 2 <= config.turning_speed_mps ** 2 + 2.0 * config.yellow_stop_decel_mps2 * to_entry_m


def standing_queue_rear_s(foe: FoePath, zone: ConflictZone, tracks: tuple[Track, ...], config: GapAcceptance) -> float:
    """The rear, as arc length on the foe's path, of the foremost car standing in its lane (within
    ``blocking_match_m`` of its centre line) short of the conflict zone (-inf: none): a car behind it, even
    creeping, seen or not, reaches the zone only after it."""
    rears = [s - t.length_m / 2 for t in tracks if t.speed_mps <= config.moving_mps
             for on, s in (_on_path(t, foe.path, config, match_m=config.blocking_match_m),)
             if on and s + t.length_m / 2 < zone.start_s]
    return max(rears, default=-math.inf)


def clearing_after_its_green(junction: JunctionAhead) -> bool:
    """The ego's green has ended and it is past where it may wait inside (SUMO's internal junction; the stop line
    where there is none): traffic entering on its own fresh green must let it clear. At the waiting point it
    still yields, as SUMO's own drivers there do."""
    return junction.phase_over and -junction.distance_m > junction.wait_at_m


def _can_stop_short(track: Track, foe: FoePath, zone: ConflictZone, config: GapAcceptance) -> bool:
    """Whether the track can still stop before the conflict zone on ``foe``, braking at ``yellow_stop_decel_mps2``."""
    s = _on_path(track, foe.path, config)[1]
    to_go = zone.start_s - (s + track.length_m / 2)
    return to_go > 0.0 and track.speed_mps ** 2 / (2.0 * to_go) <= config.yellow_stop_decel_mps2


def _exit_blocked(junction: JunctionAhead, tracks: tuple[Track, ...], ego_length_m: float,
                  config: GapAcceptance) -> bool:
    if junction.exit_lane is None:
        return False
    for track in (t for t in tracks if t.speed_mps <= config.moving_mps):
        on, s = _on_path(track, junction.exit_lane, config, standing_any_way=True)  # one turned into it blocks it too
        if on and s < ego_length_m + config.exit_room_m + track.length_m:
            return True
    return False


def _foe_arriving(junction: JunctionAhead, foes: list[int], tracks: tuple[Track, ...], ego_speed_mps: float,
                  ego_length_m: float, config: GapAcceptance, unseen: Unseen = None,
                  not_stopping_only: bool = False) -> str | None:
    """'foe_in_junction' or 'foe_approaching' when a track reaches one of the ``foes``' conflicts before the ego
    would have cleared it plus ``margin_s`` and has not left it ``margin_s`` before the ego could be there (at
    ``ego_max_accel_mps2``, the way SUMO's junction model compares the two vehicles' times); 'view_blocked' when a
    car the sensors cannot see might (``unseen``: per foe, the nearest place on its path where one may be)."""
    top_speed = crossing_speed_mps(junction, config)
    states = junction.foe_link_states or ("G",) * len(junction.foes)
    clearing = clearing_after_its_green(junction)
    ego_inside, standing_at_line_counts = junction.distance_m < 0.0, junction.link_state != ALL_WAY_STOP
    if not view_matters(junction, ego_speed_mps, config):
        unseen = None
    for i in foes:
        foe = junction.foes[i]
        zone = conflict_zone(foe, config)
        clear_s = time_to_cover_s(junction.distance_m + zone.ego_end_m + ego_length_m, ego_speed_mps,
                                  config.start_accel_mps2, top_speed)
        soonest_there_s = time_to_cover_s(junction.distance_m + zone.ego_start_m, ego_speed_mps,
                                          config.ego_max_accel_mps2)
        queue_rear = standing_queue_rear_s(foe, zone, tracks, config)
        for track in tracks:
            arrival = arrival_at_conflict_s(track, foe, zone, config, states[i], ego_inside, queue_rear,
                                            not_stopping_only, standing_at_line_counts)
            if arrival is None or (clearing and states[i] in ("g", "G")
                                   and (not arrival[1] or _can_stop_short(track, foe, zone, config))):
                continue  # traffic entering on its own green must let the ego clear
            arrives_s, inside, leaves_s = arrival
            if arrives_s < clear_s + config.margin_s and leaves_s + config.margin_s >= soonest_there_s:
                return "foe_in_junction" if inside else "foe_approaching"
        if unseen is not None and unseen[i] is not None and unseen[i] >= queue_rear and foe.yields_to_it \
                and states[i] not in ("r", "u") \
                and _unseen_car_arrival_s(foe, unseen[i], zone, states[i], config) < clear_s + config.margin_s:
            return "view_blocked"  # (on a red foe light nothing comes; behind a standing car nothing comes first)
    return None


def view_matters(junction: JunctionAhead, ego_speed_mps: float, config: GapAcceptance, early_m: float = 0.0) -> bool:
    """Whether what the ego cannot see counts now (or ``early_m`` before it does): near enough to the line that it
    must decide, and not while it clears the junction after its own green."""
    return config.check_view and not junction.phase_over and \
        junction.distance_m - early_m <= ego_speed_mps ** 2 / (2.0 * config.view_check_decel_mps2) + 5.0


def _unseen_car_arrival_s(foe: FoePath, unseen_s: float, zone: ConflictZone, state: str,
                          config: GapAcceptance) -> float:
    """When a car not seen, its front at ``unseen_s`` on the foe's path, at the lane's speed limit, reaches the
    conflict zone (inf when it would stop at its amber light)."""
    speed = foe.path.speed_limit_mps
    if state == "y" and speed ** 2 / (2.0 * max(foe.entry_s - unseen_s, 0.1)) <= config.yellow_stop_decel_mps2:
        return math.inf
    return max(zone.start_s - unseen_s, 0.0) / max(speed, 0.1)


def reason_to_wait(junction: JunctionAhead, tracks: tuple[Track, ...], ego_speed_mps: float, ego_length_m: float,
                   config: GapAcceptance = GapAcceptance(), unseen: Unseen = None) -> str | None:
    """Why the ego must wait for the junction now ('foe_approaching', 'foe_in_junction', 'view_blocked',
    'exit_blocked'; with the right of way, 'foe_not_giving_way'), or None when it may go."""
    if _exit_blocked(junction, tracks, ego_length_m, config):
        return "exit_blocked"
    foes = list(range(len(junction.foes)))
    if not junction.gives_way:
        # with the right of way where no signal rules: for a car that can no longer stop at its line, which will not
        # give way (random-town fault soak 3,034,122: a car merging from a minor road entered at 9.5 m/s, SUMO's
        # driver not seeing the ego, and the ego, its first reason to wait 1 m short of its line, met it inside)
        if junction.link_state != "M" or _foe_arriving(
                junction, foes, tracks, ego_speed_mps, ego_length_m, config, not_stopping_only=True) is None:
            return None
        return "foe_not_giving_way"
    return _foe_arriving(junction, foes, tracks, ego_speed_mps, ego_length_m, config, unseen)


def give_way(junction: JunctionAhead, tracks: tuple[Track, ...], ego_speed_mps: float, ego_length_m: float,
             config: GapAcceptance = GapAcceptance(), unseen: Unseen = None) -> GiveWay | None:
    """Whether and where the ego waits: at the stop line, or, on a green without priority where the net has a
    waiting point inside the junction, there, once nothing crosses its way to that point; inside, past where it
    may wait, short of a conflict a foe in the junction reaches first (or one it cannot see might), while it can
    still stop; at the line when it cannot see enough, creeping up to short of the first conflict zone; None: go."""
    past_m = -junction.distance_m
    if past_m > junction.wait_at_m + 0.5:
        return _yield_inside(junction, tracks, ego_speed_mps, ego_length_m, config, unseen)
    reason = reason_to_wait(junction, tracks, ego_speed_mps, ego_length_m, config, unseen)
    if reason is None:
        return None
    if junction.wait_at_m > 0 and junction.link_state == "g" and (config.wait_inside or past_m > 0):
        if past_m > 0:  # inside already: wait at the waiting point
            return GiveWay(reason, max(junction.wait_at_m - past_m, 0.0))
        on_the_way = [i for i, f in enumerate(junction.foes)
                      if ego_zone_start_m(f, config) < junction.wait_at_m]
        if reason != "exit_blocked" and \
                _foe_arriving(junction, on_the_way, tracks, ego_speed_mps, ego_length_m, config, unseen) is None:
            return GiveWay(reason, junction.distance_m + junction.wait_at_m)
    if reason == "view_blocked":  # creep up to short of the first conflict zone: the ego sees more from there
        creep_m = min(ego_zone_start_m(f, config) for f in junction.foes)
        return GiveWay(reason, junction.distance_m + max(creep_m - config.crossing_clearance_m, 0.0))
    return GiveWay(reason, junction.distance_m)


def _yield_inside(junction: JunctionAhead, tracks: tuple[Track, ...], ego_speed_mps: float, ego_length_m: float,
                  config: GapAcceptance, unseen: Unseen) -> GiveWay | None:
    """Inside, past where it may wait: short of the nearest conflict zone it can still stop for, when a car on its
    foe's connection, or on that of a zone beyond it before the ego could stand clear of every zone again, would
    get there first, or one it cannot see might. Where stopping short of a zone would leave its body in another it
    has entered, only a car seen coming to the zone ahead stops it: waiting there for what it cannot see would hold
    it in the way of the traffic whose zone it stands in (a car from there hit an ego that had crept in that far)."""
    past_m = -junction.distance_m
    zones = [conflict_zone(foe, config) for foe in junction.foes]
    order = sorted(range(len(zones)), key=lambda i: zones[i].ego_start_m)
    for k, i in enumerate(order):
        stop_front_m = zones[i].ego_start_m - config.crossing_clearance_m
        to_zone_m = stop_front_m - past_m
        if to_zone_m <= 0 or ego_speed_mps ** 2 / (2.0 * to_zone_m) > config.yellow_stop_decel_mps2:
            continue  # behind the ego, or too close to stop for: committed
        if any(z.ego_start_m < stop_front_m and stop_front_m - ego_length_m < z.ego_end_m for z in zones):
            reason = _foe_arriving(junction, [i], tracks, ego_speed_mps, ego_length_m, config)
        else:
            reason = _foe_arriving(junction, _zones_until_clear(order[k:], zones, ego_length_m, config), tracks,
                                   ego_speed_mps, ego_length_m, config, unseen)
        if reason is not None:
            return GiveWay(reason, to_zone_m)
    return None


def _zones_until_clear(order: list[int], zones: list[ConflictZone], ego_length_m: float,
                       config: GapAcceptance) -> list[int]:
    """The first of the zones in ``order`` (by where they begin on the ego's connection) and those after it that the
    ego enters before it could stand clear of every one it has entered."""
    block, end_m = [order[0]], zones[order[0]].ego_end_m
    for i in order[1:]:
        if zones[i].ego_start_m - config.crossing_clearance_m - ego_length_m >= end_m:
            break
        block.append(i)
        end_m = max(end_m, zones[i].ego_end_m)
    return block


def inside_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Which of the (n, 2) ``points`` lie inside the closed ``polygon`` (even-odd rule)."""
    x, y = points[:, 0:1], points[:, 1:2]
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.append(x0[1:], x0[0]), np.append(y0[1:], y0[0])  # each vertex's successor
    straddles = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return np.sum(straddles & (x < x_cross), axis=1) % 2 == 1


def _heading_at(path: LanePath, point: np.ndarray) -> float:
    """The heading of ``path`` where the (1, 2) ``point`` projects onto it."""
    return float(path.pose_at(path.project_point(float(point[0, 0]), float(point[0, 1]))[0])[2])


def _turns_away_from_all(track: Track, foes: tuple[FoePath, ...], config: GapAcceptance) -> bool:
    """Whether the track drives on some foe's path and, by its turn signal, turns away from the ego's
    (``turning_away``)."""
    if not _signal_trusted(track, config):
        return False  # (no projection needed)
    for foe in foes:
        on, s = _on_path(track, foe.path, config)
        if on and turning_away(track, foe, s + track.length_m / 2, config):
            return True
    return False


def _waiting_at_its_line(track: Track, heading_rad: float, area_xy: np.ndarray, config: GapAcceptance) -> bool:
    """Whether a standing track lying along ``heading_rad`` waits at its line outside the junction: its front no more
    than ``waiting_front_in_m`` in (its centre outside, when which way it lies is unknown). A 12-m truck standing
    inside on its connection, its centre just outside, was passed as if at its line, at 0.25 m: its box, estimated
    0.4 m short of its body, let the ego creep up to it, 5 cm off, and into it (random town 3,046,035)."""
    point = track.mean[:2]
    if math.isfinite(heading_rad):
        point = point + (track.length_m / 2 - config.waiting_front_in_m) * np.array([math.cos(heading_rad),
                                                                                    math.sin(heading_rad)])
    return not inside_polygon(point[None, :], area_xy)[0]


def _foe_of(track: Track, foes: tuple[FoePath, ...], config: GapAcceptance) -> int | None:
    """Which of the ``foes``' connections the track drives (or stands) on, or None."""
    for i, foe in enumerate(foes):
        on, s = _on_path(track, foe.path, config)
        if on and 0.0 < s < foe.path.length_m:
            return i
    return None


def waiting_at_their_lines(junction: JunctionAhead, tracks: tuple[Track, ...], config: GapAcceptance,
                           within_m: float = 5.0) -> frozenset[int]:
    """The tracks standing on a foe's connection with their fronts within ``within_m`` short of the junction: at an
    all-way stop, those there before the ego go before it."""
    waiting = set()
    for track in tracks:
        if track.speed_mps > config.moving_mps:
            continue
        for foe in junction.foes:
            on, s = _on_path(track, foe.path, config)
            if on and 0.0 <= foe.entry_s - (s + track.length_m / 2) <= within_m:
                waiting.add(track.track_id)
                break
    return frozenset(waiting)


def _reaches_into(track: Track, area_xy: np.ndarray, area_low: np.ndarray, area_high: np.ndarray) -> bool:
    """Whether the track's body may lie partly inside the area (within the box ``area_low`` to ``area_high``): its
    centre, either end along its known heading, or (standing, never seen moving, so lying any way) a point half its
    length from its centre in one of 8 directions. A centre farther than that from the box is out at once."""
    x, y, reach = float(track.mean[0]), float(track.mean[1]), 0.5 * track.length_m + 1e-6  # rounding's margin
    if not (area_low[0] - reach <= x <= area_high[0] + reach and area_low[1] - reach <= y <= area_high[1] + reach):
        return False
    centre = track.mean[:2]
    if math.isfinite(track.heading_rad):
        angles = np.array([track.heading_rad, track.heading_rad + math.pi])
    else:
        angles = np.arange(8) * (math.pi / 4)
    ends = centre + 0.5 * track.length_m * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return bool(inside_polygon(np.vstack([centre, ends]), area_xy).any())


@dataclass(frozen=True)
class EgoSweep:
    """The ego's body laid along its path every ``step_m`` from where it is, widened by a clearance on every side."""

    travel_m: np.ndarray
    centres: np.ndarray
    yaw: np.ndarray
    half_size: tuple[float, float]

    @classmethod
    def along(cls, path: LanePath, ego_length_m: float, ego_width_m: float, clearance_m: float, lookahead_m: float,
              step_m: float = 0.25) -> EgoSweep:
        travel = np.arange(0.0, min(lookahead_m, path.length_m - path.ego_s) + 1e-9, step_m)
        x, y, yaw = path.pose_at(path.ego_s + travel)
        return cls(travel, np.stack([x, y], axis=1), yaw, (ego_length_m / 2 + clearance_m, ego_width_m / 2 + clearance_m))

    def first_meeting(self, centre: np.ndarray, heading_rad: float, half_size: tuple[float, float]) -> int | None:
        """The first pose of the sweep at which the ego's body meets the box at ``centre`` lying along ``heading_rad``
        (nan: any way, a square of its half diagonal turned with the ego); None when the sweep stays clear of it."""
        if not len(self.travel_m):
            return None
        if math.isfinite(heading_rad):
            meets = boxes_overlap(self.centres, self.yaw, self.half_size, centre, heading_rad, half_size)
        else:
            r = math.hypot(*half_size)
            local = centre[None, :] - self.centres
            along = local[:, 0] * np.cos(self.yaw) + local[:, 1] * np.sin(self.yaw)
            beside = -local[:, 0] * np.sin(self.yaw) + local[:, 1] * np.cos(self.yaw)
            meets = (np.abs(along) < self.half_size[0] + r) & (np.abs(beside) < self.half_size[1] + r)
        return int(np.argmax(meets)) if meets.any() else None

    def first_meetings(self, centres: np.ndarray, headings_rad: np.ndarray, half_size: tuple[float, float]) -> np.ndarray:
        """For each of the boxes at ``centres`` (m, 2) lying along ``headings_rad``, the first pose of the sweep at
        which the ego's body meets it, -1 where the sweep stays clear of it (``first_meeting`` of many at once)."""
        if not len(self.travel_m):
            return np.full(len(centres), -1)
        meets = boxes_overlap_pairwise(self.centres, self.yaw, self.half_size, centres, headings_rad, half_size)
        return np.where(meets.any(axis=0), np.argmax(meets, axis=0), -1)

    def travel_before_m(self, pose: int) -> float:
        """How far the ego may drive short of the sweep's ``pose``."""
        return float(self.travel_m[pose - 1]) if pose > 0 else 0.0


def travel_to_standing_m(path: LanePath, ego_length_m: float, ego_width_m: float, track: Track, heading_rad: float,
                         clearance_m: float, lookahead_m: float, step_m: float = 0.25) -> float | None:
    """How far the ego may drive along ``path`` before its body, widened by ``clearance_m`` on every side, meets a
    standing track's box lying along ``heading_rad`` (nan: it may lie any way); None when the ego's sweep stays clear
    of it within ``lookahead_m``, or it is beside or behind the ego already (the ego drives away from it)."""
    sweep = EgoSweep.along(path, ego_length_m, ego_width_m, clearance_m, lookahead_m, step_m)
    pose = sweep.first_meeting(track.mean[:2], heading_rad, (track.length_m / 2, track.width_m / 2))
    if pose is None or pose == 0 and path.project_point(float(track.mean[0]), float(track.mean[1]))[0] < path.ego_s:
        return None
    return sweep.travel_before_m(pose)


def short_of_conflict_zones(junction: JunctionAhead, travel_m: float, ego_length_m: float,
                            config: GapAcceptance) -> float:
    """Where the ego, stopping ``travel_m`` ahead for something standing in its way, stops instead so as not to
    stand in a conflict zone it is not in yet: short of the first such zone (a standing ego there would hold up
    the traffic on that connection, which may be what the thing in its way waits for)."""
    past_m = -junction.distance_m
    stop_front_m = past_m + travel_m
    for zone in (conflict_zone(foe, config) for foe in junction.foes):
        if past_m < zone.ego_start_m < stop_front_m and stop_front_m - ego_length_m < zone.ego_end_m:
            travel_m = min(travel_m, max(zone.ego_start_m - config.crossing_clearance_m - past_m, 0.0))
    return travel_m


def moving_heading_rad(track: Track) -> float:
    """Which way a moving track goes: along its body's heading (``Track.heading_rad``, its boxes' orientation while it
    creeps), forwards or backwards as its velocity says, else along its velocity. A creeping truck's velocity swung
    +-0.3 rad about its heading; laid along it, the 12-m body swept 1.8 m into the lane beside (town fsm 6112: the
    ego, turning out alongside it, stopped with its tail in the truck's lane, and the truck drove into it)."""
    along_velocity = math.atan2(track.mean[3], track.mean[2])
    if not math.isfinite(track.heading_rad):
        return along_velocity
    forwards = math.cos(along_velocity - track.heading_rad) >= 0.0
    return track.heading_rad if forwards else math.remainder(track.heading_rad + math.pi, 2 * math.pi)


def predicted_motions(track: Track, steps_s: np.ndarray, config: GapAcceptance, foes: tuple[FoePath, ...] = (),
                      ways_apart: tuple[LanePath, ...] = ()) -> list[tuple[np.ndarray, np.ndarray]]:
    """Where a moving track may be at ``steps_s`` ahead, and heading which way: along each of the ``foes``'
    connections and ``ways_apart`` it drives on, at its speed; straight on (``moving_heading_rad``) unless on one
    of ``ways_apart`` (dqn 3,054,009 on town 184: a truck leaving the junction towards the ego where the road bends,
    predicted straight on, cut across the ego's lane 40 m short of the junction, and the ego stopped there, to be
    run into from behind); and, while its filter sees it turn (``Track.turn_rate_radps`` beyond
    ``min_turn_rate_radps``), along that turn (random town 3,023,141: a car turning left out of the junction beside
    the ego, predicted straight on, passed clear of the ego's path, and turning met the ego's front; its filter saw
    the turn 1 s late, the net's connection at once). Along a foe's connection below its speed limit, also
    speeding up to it at ``foe_start_accel_mps2``, as the gap acceptance takes a foe outside (fsm 3,054,131 on
    town 186: a 12-m truck setting off at 0.5 m/s across the ego's way at an all-way stop, predicted 1.5 m on in
    3 s, let the ego move off into its conflict zone; it covered 13 m and swept the ego)."""
    speed, heading = track.speed_mps, moving_heading_rad(track)

    def along(paths, speeding_up: bool = False) -> list[tuple[np.ndarray, np.ndarray]]:
        motions = []  # its front on each path, its body along the chord, as SUMO lays it
        for path in paths:
            on, s = _on_path(track, path, config)
            if not on or s >= path.length_m:
                continue
            travels = [speed * steps_s]
            if speeding_up and speed < path.speed_limit_mps:
                travels.append(distance_speeding_up_m(steps_s, speed, config.foe_start_accel_mps2,
                                                      path.speed_limit_mps))
            motions += [bodies_along(path, s + track.length_m / 2 + travel, track.length_m) for travel in travels]
        return motions

    motions = along(ways_apart) or [(track.mean[:2] + (speed * steps_s)[:, None] * np.array([math.cos(heading),
                                                                                           math.sin(heading)]),
                                     np.full(len(steps_s), heading))]
    motions += along((foe.path for foe in foes), speeding_up=True)
    rate = track.turn_rate_radps
    if abs(rate) >= config.min_turn_rate_radps:
        headings = heading + rate * steps_s
        motions.append((track.mean[:2] + (speed / rate) * np.stack([np.sin(headings) - math.sin(heading),
                                                                     math.cos(heading) - np.cos(headings)], axis=1),
                        headings))
    return motions


def _gap_to_moving_m(track: Track, points: np.ndarray, headings: np.ndarray, steps_s: np.ndarray, path: LanePath,
                     sweep_of: Callable[[], EgoSweep], front_s: float, ego_speed_mps: float, ego_length_m: float,
                     ego_width_m: float, clearance_m: float, own_green: bool, config: GapAcceptance,
                     speeding_up_mps2: float = 0.0) -> float | None:
    """How far the ego may drive short of a moving track at ``points`` (``headings``) ``steps_s`` ahead, or None when
    it passes clear of the ego's sweep (``sweep_of``: built only for a track that comes near the ego's path), passes
    before the ego could get there, or comes after the ego has cleared;
    ``own_green``: it entered on its own fresh green while the ego clears after its own, and lets the ego clear
    when it can stop; ``speeding_up_mps2``: how hard it speeds up along ``points`` (it passes the ego's path at the
    speed it has there)."""
    half_along_m = track.width_m / 2  # it lies across the path
    s, d = path.project(points)
    corridor = ego_width_m / 2 + track.length_m / 2 + clearance_m
    in_way = (np.abs(d) < corridor) & (s > front_s - 2 * half_along_m) \
        & (s < front_s + config.crossing_lookahead_m) & (s < path.length_m)
    # where its body meets the ego's sweep, not its centre: a 12-m truck turning into the ego's exit reached 6 m
    # nearer than its centre (town soak 3,004,422 with the minimal-risk stop at the line)
    if not in_way.any():
        return None
    sweep, steps = sweep_of(), np.flatnonzero(in_way)
    poses = sweep.first_meetings(points[steps], headings[steps], (track.length_m / 2, track.width_m / 2))
    met = poses >= 0
    if not met.any():
        return None
    gap = sweep.travel_before_m(int(poses[met].min()))  # the sweep's travel grows pose by pose
    enters_s = float(steps_s[steps[met][0]])
    if own_green and track.speed_mps / (2.0 * max(enters_s, 0.05)) <= config.yellow_stop_decel_mps2:
        return None  # it can stop (v^2 / 2d, d = v t): it lets the ego clear
    passed_s = enters_s + (track.length_m + 2 * corridor) / max(track.speed_mps + speeding_up_mps2 * enters_s, 0.1)
    clear_s = time_to_cover_s(gap + ego_length_m + 2 * (half_along_m + clearance_m), ego_speed_mps,
                              config.start_accel_mps2)
    # the earliest it could get there, going now: standing is no arrival "never", or the ego, let go, moves off into
    # the track's way and stops again at the next tick
    arrive_s = time_to_cover_s(gap, ego_speed_mps, config.start_accel_mps2)
    if clear_s + config.margin_s < enters_s or arrive_s > passed_s + config.margin_s:
        return None
    return gap


def standing_clearance_m(track: Track, lies_rad: float, junction: JunctionAhead, foe: int | None,
                         config: GapAcceptance) -> float:
    """How far from a standing track's body, lying along ``lies_rad`` on the junction's foe connection ``foe`` (or
    None), the ego's passes: ``crossing_clearance_m``; ``waiting_outside_clearance_m`` for one waiting at its line
    outside the junction; ``priority_crossing_clearance_m`` for one on a connection that gives way to the ego's; plus
    twice its position's standard deviation.

    At its line: the ego's exit lane runs 0.5-1 m beside a truck at the line of the lane beside it; stopped for it
    mid-turn, the ego stood with its nose over that lane's line, and the truck, setting off, drove into it (town
    3,043,118). Giving way: a truck waiting inside to turn left across the ego's way stood 0.64 m beside the ego's
    path, and the ego stopped by it in the junction for 15 s, in the way of the traffic it had priority over, while
    the truck waited for it (dqn 3,054,009 on town 184)."""
    if _waiting_at_its_line(track, lies_rad, junction.area_xy, config):
        clearance = config.waiting_outside_clearance_m
    elif foe is not None and not junction.foes[foe].yields_to_it:
        clearance = config.priority_crossing_clearance_m
    else:
        clearance = config.crossing_clearance_m
    return clearance + 2.0 * math.sqrt(float(np.max(np.linalg.eigvalsh(track.covariance[:2, :2]))))


def foes_predicted_along(foes: tuple[FoePath, ...], states: tuple[str, ...]) -> tuple[FoePath, ...]:
    """The foe connections (their signal ``states``) along which a car inside the junction is predicted: those the
    ego yields to, and those on red, whose cars inside are clearing the junction, as SUMO's drivers let them (round
    27, dqn 3,073,096: a 12-m truck leaving its left turn's waiting point after its green, predicted straight on,
    turned towards the ego as it met it, and swept it standing). One that gives way to the ego's is taken to (its
    car, crept in from a minor road, predicted on along it, stopped the ego mid-turn in its way, and SUMO's driver
    drove into its side)."""
    return tuple(f for f, state in zip(foes, states) if f.yields_to_it or state in "rR")


def crossing_in_path(path: LanePath, ego_speed_mps: float, ego_length_m: float, ego_width_m: float,
                     tracks: tuple[Track, ...], junction: JunctionAhead | None,
                     config: GapAcceptance = GapAcceptance(), may_set_off: frozenset[int] = frozenset()
                     ) -> GiveWay | None:
    """Stop short of a track inside the junction, on no lane of the ego's, that moves across the ego's path ahead
    (any of its ``predicted_motions``) and will be in the ego's way when the ego gets there, or stands where the
    ego's body would sweep; None when
    every such track passes clear; for a standing one, short of any conflict zone the ego would stand in on the way;
    for a moving one, at the line while the ego is not in yet and can stop there.

    A standing track's box lies along the foe connection it stands on, else the way it last moved, else (never seen
    moving) any way; one whose centre is outside the junction counts when its body may reach in, and is passed at
    ``waiting_outside_clearance_m``. Clearance beside it grows by twice its position's standard deviation. While
    the ego clears after its green, a track that entered on its own green and can still stop short of the ego's path
    must let the ego clear. A moving track that signals a turn away from the ego's path (``turning_away``) is taken
    at its word here too; one on a connection that gives way to the ego's is passed at
    ``priority_crossing_clearance_m``. A track of ``may_set_off`` (whatever its lane) standing at its line on a
    connection the ego yields to is also taken as setting off now, speeding up from rest at ``foe_start_accel_mps2``:
    the ego does not move off across its way unless it clears before the track could get there. Tracks still
    outside the junction are the gap acceptance's."""
    if junction is None or junction.area_xy is None:
        return None
    area_low, area_high = junction.area_xy.min(axis=0), junction.area_xy.max(axis=0)
    across = [t for t in tracks if t.lane_index is None and _reaches_into(t, junction.area_xy, area_low, area_high)]
    if not across and not may_set_off:
        return None
    states = junction.foe_link_states or ("G",) * len(junction.foes)
    clearing = clearing_after_its_green(junction)
    steps = np.arange(0.0, config.crossing_horizon_s + 1e-9, 0.25)
    front_s = path.ego_s + ego_length_m / 2
    stops: list[float] = []  # where the ego stops short of each track in its way
    sweeps: dict[float, EgoSweep] = {}  # for the moving tracks, by clearance: each built once, when first needed

    def sweep_of(clearance_m: float) -> Callable[[], EgoSweep]:
        def sweep() -> EgoSweep:
            if clearance_m not in sweeps:
                sweeps[clearance_m] = EgoSweep.along(path, ego_length_m, ego_width_m, clearance_m,
                                                     config.crossing_lookahead_m)
            return sweeps[clearance_m]
        return sweep

    predicted_along = foes_predicted_along(junction.foes, states)
    for track in across:
        moving = track.speed_mps > config.moving_mps
        foe = _foe_of(track, junction.foes, config)
        if moving:
            if _turns_away_from_all(track, junction.foes, config):
                continue  # its straight-line prediction would cross the ego's path; the turn it signals does not
            # a car on a connection that gives way to the ego's: the ego, with the right of way, passes it closer
            # rather than stop across its path (stopped there, it stood with its tail in that car's lane)
            clearance = config.crossing_clearance_m if foe is None or junction.foes[foe].yields_to_it \
                else config.priority_crossing_clearance_m
            sweep = sweep_of(clearance)
            own_green = clearing and foe is not None and states[foe] in ("g", "G")
            # on a way apart, it is predicted along it unless it may also take a connection the ego has the right
            # of way over, which is not predicted along
            apart = () if _foe_of(track, tuple(f for f in junction.foes if not f.yields_to_it), config) is not None \
                else junction.ways_apart
            gaps = [_gap_to_moving_m(track, points, headings, steps, path, sweep, front_s, ego_speed_mps,
                                     ego_length_m, ego_width_m, clearance, own_green, config)
                    for points, headings in predicted_motions(track, steps, config, predicted_along, apart)]
            if all(gap is None for gap in gaps):
                continue
            gap = min(gap for gap in gaps if gap is not None)
            # not yet in, the ego waits at its line, not at the meeting inside: stopped there, a 12-m truck turning
            # across it swept its body (random town 3,043,118)
            if 0.0 < junction.distance_m < gap \
                    and ego_speed_mps ** 2 < 2.0 * config.line_stop_decel_mps2 * junction.distance_m:
                gap = junction.distance_m
        else:
            lies = _heading_at(junction.foes[foe].path, track.mean[None, :2]) if foe is not None \
                else track.heading_rad
            clearance = standing_clearance_m(track, lies, junction, foe, config)
            gap = travel_to_standing_m(path, ego_length_m, ego_width_m, track, lies, clearance,
                                       config.crossing_lookahead_m)
            if gap is None:
                continue
            gap = short_of_conflict_zones(junction, gap, ego_length_m, config)
        stops.append(max(gap, 0.0))
    # whatever lane it was given: inside, the lanes beside the ego's path are its approach's, and a truck facing the
    # ego at its line on the road the ego turns into was the lane beside (random 3,054,071 on town 186)
    for track in (t for t in tracks if t.track_id in may_set_off and t.speed_mps <= config.moving_mps):
        gap = _gap_to_setting_off_m(track, junction, path, sweep_of(config.crossing_clearance_m), steps, front_s,
                                    ego_speed_mps, ego_length_m, ego_width_m, config)
        if gap is not None:
            stops.append(max(gap, 0.0))
    return GiveWay("crossing_traffic", min(stops), in_the_way=True) if stops else None


def _gap_to_setting_off_m(track: Track, junction: JunctionAhead, path: LanePath, sweep_of: Callable[[], EgoSweep],
                          steps_s: np.ndarray, front_s: float, ego_speed_mps: float, ego_length_m: float,
                          ego_width_m: float, config: GapAcceptance) -> float | None:
    """How far the ego may drive short of a standing track waiting at its line on a connection the ego yields to,
    were it to set off now speeding up from rest at ``foe_start_accel_mps2``; None when it waits elsewhere, signals
    a turn away from the ego's path, or would pass clear or after the ego."""
    foe = _foe_of(track, junction.foes, config)
    if foe is None or not junction.foes[foe].yields_to_it or _turns_away_from_all(track, junction.foes, config):
        return None
    foe_path = junction.foes[foe].path
    if not _waiting_at_its_line(track, _heading_at(foe_path, track.mean[None, :2]), junction.area_xy, config):
        return None
    front = _on_path(track, foe_path, config)[1] + track.length_m / 2
    travel = distance_speeding_up_m(steps_s, 0.0, config.foe_start_accel_mps2, foe_path.speed_limit_mps)
    points, headings = bodies_along(foe_path, front + travel, track.length_m)
    return _gap_to_moving_m(track, points, headings, steps_s, path, sweep_of, front_s, ego_speed_mps, ego_length_m,
                            ego_width_m, config.crossing_clearance_m, False, config, config.foe_start_accel_mps2)
