"""Gap acceptance at a junction on staged tracks: a left turn on a green without priority across an oncoming lane."""

import math
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.types import LEFT, RIGHT, FoePath, JunctionAhead, LanePath, Track
from planners.right_of_way import (
    GapAcceptance,
    conflict_reach_m,
    crossing_in_path,
    crossing_speed_mps,
    distance_speeding_up_m,
    ego_zone_start_m,
    give_way,
    moving_heading_rad,
    reason_to_wait,
    time_to_cover_s,
    travel_to_standing_m,
)

# The ego's stop line is at x = 0 (it drives east in y = -1.75); its connection turns left on a 12 m
# radius into a lane heading north at x = 12. Oncoming traffic drives west along y = +1.75 and enters
# the junction at x = 14.
_phi = np.linspace(0.0, math.pi / 2, 40)
TURN = LanePath.of_polyline(":c_0", np.stack([12.0 * np.sin(_phi), -1.75 + 12.0 * (1 - np.cos(_phi))], axis=1),
                            3.5, 13.9)
ONCOMING = LanePath.of_polyline("east_in_0", np.array([[214.0, 1.75], [14.0, 1.75], [-14.0, 1.75]]), 3.5, 13.9)
ENTRY_S = 200.0
EXIT = LanePath.of_polyline("north_out_0", np.array([[12.0, 10.25], [12.0, 200.0]]), 3.5, 13.9)


def junction(state="g", distance_m=2.0):
    ego_s, foe_s, angle = TURN.first_crossing(ONCOMING)
    foe = FoePath(ONCOMING, ENTRY_S, foe_s, ego_s, angle)
    return JunctionAhead(distance_m, state, TURN.length_m, (foe,), EXIT, frozenset({"east_in_0"}), math.pi / 2)


def car(x, y, vx, vy=0.0):
    return Track(1, np.array([x, y, vx, vy]), np.eye(4) * 0.04)


def test_paths_cross_where_the_geometry_says():
    ego_s, foe_s, angle = TURN.first_crossing(ONCOMING)
    # the arc reaches y = 1.75 at cos(phi) = 1 - 3.5/12
    phi = math.acos(1 - 3.5 / 12.0)
    assert ego_s == pytest.approx(12.0 * phi, abs=0.1)
    assert foe_s == pytest.approx(200.0 + 14.0 - 12.0 * math.sin(phi), abs=0.1)
    assert angle == pytest.approx(phi, abs=0.05)
    assert TURN.first_crossing(EXIT) is None


def test_time_to_cover_from_standstill_at_speed_and_up_to_a_top_speed():
    assert time_to_cover_s(12.0, 0.0, 1.5) == pytest.approx(4.0)
    assert time_to_cover_s(20.0, 10.0, 1.5) == pytest.approx((np.sqrt(160.0) - 10.0) / 1.5)  # 20 = 10 t + 0.75 t^2
    assert time_to_cover_s(-5.0, 3.0, 1.5) == 0.0
    assert time_to_cover_s(30.0, 0.0, 1.5, top_speed_mps=6.0) == pytest.approx(4.0 + 18.0 / 6.0)  # 12 m to reach 6


def test_the_turn_caps_the_speed_the_clearing_time_assumes():
    config = GapAcceptance()
    assert crossing_speed_mps(junction(), config) == pytest.approx(math.sqrt(config.turn_lat_accel_mps2 * 12.0), rel=0.05)


def test_an_oncoming_car_too_close_makes_the_ego_wait_a_far_one_does_not():
    j, config = junction(), GapAcceptance()
    foe = j.foes[0]
    reach = config.clearance_m / math.sin(foe.angle_rad)
    clear_s = time_to_cover_s(2.0 + foe.ego_conflict_s + reach + 4.7, 0.0, config.start_accel_mps2,
                              crossing_speed_mps(j, config))
    conflict_x = 214.0 - (foe.conflict_s - reach)  # where the oncoming car's front enters the conflict zone

    def oncoming(arrives_s):  # at the lane's speed limit, so it does not speed up
        return Track(1, np.array([conflict_x + 13.9 * arrives_s + 2.25, 1.75, -13.9, 0.0]), np.eye(4) * 0.04)

    assert reason_to_wait(j, (oncoming(clear_s + 0.5),), 0.0, 4.7) == "foe_approaching"  # inside the 1 s margin
    assert reason_to_wait(j, (oncoming(clear_s + 1.5),), 0.0, 4.7) is None


def test_who_does_not_count():
    standing_at_red = car(17.0, 1.75, 0.0)  # its front 0.75 m short of the junction
    assert reason_to_wait(replace(junction(), foe_link_states=("r",)), (standing_at_red,), 0.0, 4.7) is None
    going_away = car(60.0, 1.75, 14.0)  # on the foe lane's line but driving the other way
    beside_the_lane = car(40.0, 8.0, -14.0)
    past_the_conflict = car(-3.0, 1.75, -10.0)  # through the ego's path already, driving away from it
    for track in (going_away, beside_the_lane, past_the_conflict):
        assert reason_to_wait(junction(), (track,), 0.0, 4.7) is None


def test_a_car_standing_at_its_line_may_set_off_at_once():
    """Random town 103, dqn 3,040,098: a car the ego gives way to stood at its line waiting for a gap of its own; taken
    for one that waits, the ego drove on at 11 m/s, and the car set off as the ego came 15 m from the junction, too
    late to stop for it. At a red light it waits; farther back than ``at_line_m`` it does not count; at an all-way
    stop the supervisor's first come, first served keeps the order."""
    at_the_line = Track(2, np.array([17.0, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    assert reason_to_wait(junction(), (at_the_line,), 8.0, 4.7) == "foe_approaching"
    assert reason_to_wait(replace(junction(), foe_link_states=("G",)), (at_the_line,), 8.0, 4.7) == "foe_approaching"
    assert reason_to_wait(replace(junction(), foe_link_states=("r",)), (at_the_line,), 8.0, 4.7) is None
    assert reason_to_wait(junction("w"), (at_the_line,), 0.0, 4.7) is None
    back_m = GapAcceptance().at_line_m + 1.0
    farther_back = Track(2, np.array([17.0 + back_m, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    assert reason_to_wait(junction(), (farther_back,), 8.0, 4.7) is None



def test_a_car_creeping_in_a_queue_behind_one_standing_short_of_the_junction_does_not_count_until_that_one_goes():
    standing = Track(2, np.array([25.0, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)  # 8.75 m short
    creeping = car(36.0, 1.75, -1.0)  # 11 m behind it, creeping up the queue
    assert reason_to_wait(junction(), (creeping,), 0.0, 4.7) == "foe_approaching"  # alone, it could speed up
    assert reason_to_wait(junction(), (standing, creeping), 0.0, 4.7) is None
    moving_off = Track(2, np.array([25.0, 1.75, -1.0, 0.0]), np.eye(4) * 0.04)
    assert reason_to_wait(junction(), (moving_off, creeping), 0.0, 4.7) == "foe_approaching"


def test_a_foe_inside_the_junction_before_the_conflict_makes_the_ego_wait():
    assert reason_to_wait(junction(), (car(10.0, 1.75, -3.0),), 0.0, 4.7) == "foe_in_junction"


def test_a_foe_that_leaves_the_conflict_zone_a_margin_before_the_ego_could_reach_it_does_not_hold_it():
    j, config = junction(), GapAcceptance()
    foe = j.foes[0]
    reach = conflict_reach_m(foe.angle_rad, config)
    soonest_s = time_to_cover_s(2.0 + foe.ego_conflict_s - reach, 0.0, config.ego_max_accel_mps2)
    zone_end_x = 214.0 - (foe.conflict_s + reach)  # where the oncoming car's rear leaves the conflict zone

    def passing(leaves_s):  # at the lane's speed limit, so it does not speed up
        return Track(1, np.array([zone_end_x - 2.25 + 13.9 * leaves_s, 1.75, -13.9, 0.0]), np.eye(4) * 0.04)

    assert reason_to_wait(j, (passing(soonest_s - config.margin_s - 0.2),), 0.0, 4.7) is None
    assert reason_to_wait(j, (passing(soonest_s - config.margin_s + 0.2),), 0.0, 4.7) == "foe_approaching"


def test_a_car_standing_in_the_junction_counts_on_a_foe_lane_only_if_it_stood_still_heading_that_lane_s_way():
    # standing in the conflict zone, 0.5 m off the oncoming lane's centre line (in a seed-6115 case it was a car
    # ahead of the ego at the left turn's waiting point, heading north-east, taken for a standing oncoming car)
    where = np.array([8.0, 2.25, 0.0, 0.0])
    headed = {"west, the lane's way": math.pi, "never seen moving": math.nan, "north-east, across it": 0.6}
    waits = {name: reason_to_wait(junction(), (Track(1, where, np.eye(4) * 0.04, heading_rad=h),), 0.0, 4.7)
             for name, h in headed.items()}
    assert waits == {"west, the lane's way": "foe_in_junction", "never seen moving": "foe_in_junction",
                     "north-east, across it": None}



def signalling(x, vx, side, on_s):
    """A car on the oncoming lane at ``x`` showing the turn signal ``side`` for ``on_s`` seconds."""
    return Track(1, np.array([x, 1.75, vx, 0.0]), np.eye(4) * 0.04, indicator=side, indicator_on_s=on_s)


def test_a_car_long_signalling_a_turn_its_lane_takes_away_from_the_ego_is_taken_at_its_word_if_slow_enough_for_it():
    turns_away = replace(junction(), foes=(replace(junction().foes[0], indicators_away=frozenset({LEFT})),))
    assert reason_to_wait(turns_away, (signalling(44.0, -8.0, LEFT, 5.0),), 0.0, 4.7) is None
    held = {"signalled 3 s (a lane change's)": (turns_away, signalling(44.0, -8.0, LEFT, 3.0)),
            "the other side": (turns_away, signalling(44.0, -8.0, RIGHT, 5.0)),
            "its lane's left turn meets the ego's": (junction(), signalling(44.0, -8.0, LEFT, 5.0)),
            "too fast to turn 8 m before the junction": (turns_away, signalling(24.0, -13.9, LEFT, 5.0))}
    assert {name: reason_to_wait(j, (track,), 0.0, 4.7) for name, (j, track) in held.items()} == \
        dict.fromkeys(held, "foe_approaching")


def test_behind_a_car_standing_short_of_the_conflict_nothing_reaches_it_first_seen_or_not():
    inside = junction(distance_m=-1.0)  # the ego inside, clearing: a car standing short of the conflict lets it go
    standing_inside = Track(2, np.array([13.7, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    creeping = car(21.0, 1.75, -1.0)
    assert reason_to_wait(inside, (creeping,), 0.0, 4.7) == "foe_approaching"
    assert reason_to_wait(inside, (standing_inside, creeping), 0.0, 4.7) is None
    unseen_s = (185.0,)  # a car the sensors cannot see may be 15 m short of the junction
    in_front_of_it = Track(2, np.array([24.0, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)  # 7.75 m short
    assert reason_to_wait(junction(), (), 0.0, 4.7, unseen=unseen_s) == "view_blocked"
    assert reason_to_wait(junction(), (in_front_of_it,), 0.0, 4.7, unseen=unseen_s) is None


def test_with_priority_only_the_exit_counts():
    oncoming_close = car(20.0, 1.75, -14.0)
    assert reason_to_wait(junction("G"), (oncoming_close,), 8.0, 4.7) is None
    queue_on_the_exit = car(12.0, 14.0, 0.0, 0.0)  # standing 4 m into the exit lane: no room for the ego
    assert reason_to_wait(junction("G"), (queue_on_the_exit,), 8.0, 4.7) == "exit_blocked"
    still_turned = Track(1, np.array([12.0, 14.0, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=0.3)  # stopped mid-turn
    assert reason_to_wait(junction("G"), (still_turned,), 8.0, 4.7) == "exit_blocked"
    assert reason_to_wait(junction("G"), (car(12.0, 40.0, 0.0, 0.0),), 8.0, 4.7) is None


def test_with_the_right_of_way_where_no_signal_rules_a_car_that_can_no_longer_stop_at_its_line_counts():
    """Random-town fault soak 3,034,122: a car from a minor road entered at 9.5 m/s past the ego's right of way (`M`),
    its first reason to wait 1 m short of the line, and the ego met it inside. A car that could stop at its line only
    braking harder than 4 m/s^2 will not give way; one farther out still may; at a signal the signal rules."""
    too_close_to_stop = car(14.0 + 10.0 + 2.25, 1.75, -14.0)  # front 10 m short of its line: 9.8 m/s^2 to stop
    assert reason_to_wait(junction("M"), (too_close_to_stop,), 8.0, 4.7) == "foe_not_giving_way"
    far_enough = car(14.0 + 40.0 + 2.25, 1.75, -14.0)  # 2.5 m/s^2 would stop it
    assert reason_to_wait(junction("M"), (far_enough,), 8.0, 4.7) is None
    assert reason_to_wait(junction("G"), (too_close_to_stop,), 8.0, 4.7) is None


def test_bad_gap_acceptance_is_named():
    with pytest.raises(ValueError, match="start_accel_mps2"):
        GapAcceptance(start_accel_mps2=0.0)


def test_a_turn_with_a_waiting_point_waits_inside_once_its_way_there_is_clear():
    j = replace(junction(), wait_at_m=5.0, wait_lane=":c_0")
    foe = j.foes[0]
    assert foe.ego_conflict_s - 2.5 > 5.0  # the oncoming lane is beyond the waiting point
    oncoming = car(40.0, 1.75, -13.9)
    wait = give_way(j, (oncoming,), 0.0, 4.7)
    assert wait.reason == "foe_approaching" and wait.stop_m == pytest.approx(2.0 + 5.0)  # the line, then 5 m on
    assert give_way(replace(j, wait_at_m=0.0), (oncoming,), 0.0, 4.7).stop_m == pytest.approx(2.0)
    assert give_way(j, (oncoming,), 0.0, 4.7, GapAcceptance(wait_inside=False)).stop_m == pytest.approx(2.0)
    inside = give_way(replace(j, distance_m=-3.0), (oncoming,), 0.0, 4.7)  # 3 m past the line, 2 m short of the point
    assert inside.stop_m == pytest.approx(2.0)
    assert give_way(replace(j, distance_m=-3.0), (), 0.0, 4.7) is None


def test_at_amber_or_red_a_foe_that_can_stop_does_not_count_one_that_cannot_does():
    far = car(60.0, 1.75, -13.9)  # 46 m from the line: stops at 2.1 m/s^2
    close = car(26.0, 1.75, -13.9)  # 12 m: would need 8 m/s^2
    for state in "yr":
        j = replace(junction(), foe_link_states=(state,))
        assert reason_to_wait(j, (far,), 0.0, 4.7) is None
        assert reason_to_wait(j, (close,), 0.0, 4.7) == "foe_approaching"


def test_once_the_egos_green_is_over_traffic_entering_on_its_own_green_lets_it_clear():
    waiting = replace(junction(), distance_m=-3.0, foe_link_states=("G",))
    approaching = car(40.0, 1.75, -13.9)
    assert reason_to_wait(waiting, (approaching,), 0.0, 4.7) == "foe_approaching"
    assert reason_to_wait(replace(waiting, phase_over=True), (approaching,), 0.0, 4.7) is None
    in_the_junction = car(10.0, 1.75, -8.0)
    assert reason_to_wait(replace(waiting, phase_over=True), (in_the_junction,), 0.0, 4.7) == "foe_in_junction"


def test_where_a_car_may_be_unseen_the_ego_waits_as_for_one_at_the_speed_limit_and_creeps_up_to_see():
    j, config = junction(), GapAcceptance()
    foe = j.foes[0]
    reach = conflict_reach_m(foe.angle_rad, config)
    clear_s = time_to_cover_s(2.0 + foe.ego_conflict_s + reach + 4.7, 0.0, config.start_accel_mps2,
                              crossing_speed_mps(j, config))

    def unseen_arriving_in(arrives_s):  # the front of a car not seen, at the lane's speed limit
        return (foe.conflict_s - reach - 13.9 * arrives_s,)

    assert reason_to_wait(j, (), 0.0, 4.7, unseen=unseen_arriving_in(clear_s + 0.5)) == "view_blocked"
    assert reason_to_wait(j, (), 0.0, 4.7, unseen=unseen_arriving_in(clear_s + 1.5)) is None
    assert reason_to_wait(j, (), 0.0, 4.7, unseen=(None,)) is None  # it sees all it needs
    close = unseen_arriving_in(1.0)
    assert reason_to_wait(replace(j, foe_link_states=("r",)), (), 0.0, 4.7, unseen=close) is None  # red: none comes
    assert reason_to_wait(replace(j, distance_m=-3.0, phase_over=True), (), 0.0, 4.7, unseen=close) is None  # clears
    assert reason_to_wait(replace(j, distance_m=60.0), (), 10.0, 4.7, unseen=close) is None  # far: it will see more
    assert reason_to_wait(j, (), 0.0, 4.7, GapAcceptance(check_view=False), unseen=close) is None
    wait = give_way(j, (), 0.0, 4.7, unseen=close)  # creeps past the line to short of the oncoming lane's zone
    assert wait.reason == "view_blocked"
    assert wait.stop_m == pytest.approx(2.0 + foe.ego_conflict_s - reach - config.crossing_clearance_m)
    inside = give_way(replace(j, distance_m=-2.0), (), 0.0, 4.7, unseen=close)  # crept in: waits there
    assert inside.reason == "view_blocked" and inside.stop_m < foe.ego_conflict_s - reach - 2.0


def test_a_track_crossing_the_path_ahead_inside_the_junction_stops_the_ego_short_of_it():
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path = replace(straight, ego_s=48.0)  # the ego's centre 2 m short of the junction, its front 0.35 m in
    crossing = Track(2, np.array([12.0, 6.0, 0.0, -4.0]), np.eye(4) * 0.04, lane_index=None)  # southbound at x = 12
    inside = replace(junction(), area_xy=area)
    wait = crossing_in_path(path, 6.0, 4.7, 1.85, (crossing,), inside)
    assert wait is not None and wait.reason == "crossing_traffic"
    assert wait.stop_m == pytest.approx(12.0 - 0.35 - 0.9 - 0.5, abs=0.5)  # short of its near side
    assert crossing_in_path(path, 6.0, 4.7, 1.85, (crossing,), junction()) is None  # no outline: not a junction
    outside = Track(3, np.array([12.0, 30.0, 0.0, -4.0]), np.eye(4) * 0.04, lane_index=None)
    assert crossing_in_path(path, 6.0, 4.7, 1.85, (outside,), inside) is None  # still outside: gap acceptance's
    gone = Track(4, np.array([12.0, -7.0, 0.0, -8.0]), np.eye(4) * 0.04, lane_index=None)  # through the path already
    assert crossing_in_path(path, 6.0, 4.7, 1.85, (gone,), inside) is None


def test_a_track_crossing_the_path_holds_a_standing_ego_as_it_holds_a_moving_one():
    """Town dqn 6112: a standing ego "never arrived" where a creeping car crossed, so it was let go, moved off into
    that car's way, was stopped again at the next tick, and crept into the car's side as the car crept on."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path, inside = replace(straight, ego_s=48.0), replace(junction(), area_xy=area)
    creeping = Track(2, np.array([12.0, 3.0, 0.0, -1.0]), np.eye(4) * 0.04, lane_index=None)  # southbound at 1 m/s
    for ego_speed_mps in (0.0, 1.0, 3.0):
        wait = crossing_in_path(path, ego_speed_mps, 4.7, 1.85, (creeping,), inside)
        assert wait is not None and wait.reason == "crossing_traffic", ego_speed_mps
    gone = replace(creeping, mean=np.array([12.0, -6.0, 0.0, -1.0]))  # its body past the ego's path
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (gone,), inside) is None


def test_not_yet_in_the_ego_waits_for_a_track_crossing_inside_at_its_line_where_it_can_stop_there():
    """Random town 3,043,118: a 12-m truck crossing inside was waited for where the ways met, 9-17 m past the line; the
    ego rolled in after it, and the truck's turning body swept it where it stopped. Now it stops at its line when
    braking less than ``line_stop_decel_mps2`` will do; faster, or at 0 (never), where the ways meet."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path, ahead = replace(straight, ego_s=40.0), replace(junction(), distance_m=10.0, area_xy=area)
    crossing = Track(2, np.array([14.0, 6.0, 0.0, -3.0]), np.eye(4) * 0.04, lane_index=None)  # southbound at 3 m/s
    config = GapAcceptance()
    assert crossing_in_path(path, 6.0, 4.7, 1.85, (crossing,), ahead, config).stop_m == 10.0  # 1.8 m/s^2 will do
    where_ways_meet = crossing_in_path(path, 6.0, 4.7, 1.85, (crossing,), ahead, replace(config, line_stop_decel_mps2=0.0))
    assert where_ways_meet.stop_m > 10.0 + 5.0
    assert crossing_in_path(path, 9.5, 4.7, 1.85, (crossing,), ahead, config).stop_m > 10.0  # 4.5 m/s^2 would not


def test_a_long_vehicle_crossing_into_the_path_stops_the_ego_short_of_its_body_not_its_centre():
    """A 12-m truck heading south-west across the ego's way (town soak 3,004,422, the truck turning left into the
    ego's exit): its front reaches the ego's path 6 m before its centre would. By its centre it stopped the ego later
    than a car's 4.5-m body at the same place did; the stop is something in the way, braked for at any cost."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path, inside = replace(straight, ego_s=48.0), replace(junction(), area_xy=area)
    south_west = -3 * math.pi / 4
    velocity = [3.0 * math.cos(south_west), 3.0 * math.sin(south_west)]
    car_there = Track(2, np.array([16.0, 8.0, *velocity]), np.eye(4) * 0.04, length_m=4.5, width_m=1.8, lane_index=None)
    truck_there = replace(car_there, length_m=12.0, width_m=2.5)
    where_ways_meet = GapAcceptance(line_stop_decel_mps2=0.0)  # not at the line, 2 m ahead
    car_wait = crossing_in_path(path, 3.0, 4.7, 1.85, (car_there,), inside, where_ways_meet)
    truck_wait = crossing_in_path(path, 3.0, 4.7, 1.85, (truck_there,), inside, where_ways_meet)
    assert truck_wait.in_the_way and truck_wait.stop_m < car_wait.stop_m - 3.0


def test_a_car_standing_across_the_path_inside_the_junction_stops_the_ego_one_beside_it_does_not():
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    inside = replace(junction(), distance_m=-1.0, area_xy=area)
    path = replace(TURN, ego_s=1.0)
    across = Track(5, np.array([8.5, 1.75, 0.0, 0.0]), np.eye(4) * 0.01, lane_index=None)  # on the oncoming lane
    wait = crossing_in_path(path, 3.0, 4.7, 1.85, (across,), inside)
    assert wait is not None and wait.reason == "crossing_traffic"
    ego_s_at_it = path.project(across.mean[None, :2])[0][0]
    assert wait.stop_m < ego_s_at_it - path.ego_s - 2.35 - 0.9  # short of its body, which lies across the path
    beside = Track(6, np.array([16.0, 1.75, 0.0, 0.0]), np.eye(4) * 0.01, lane_index=None)  # 4 m clear of the path
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (beside,), inside) is None
    # 3 m left of the turn's centre line (radius 12 about (0, 10.25)), on no foe lane, stopped after driving along
    # the turn (60 degrees round it): lies along the path, its corners clear of the ego's widened swept body
    uncertain = replace(across, mean=np.array([9.0 * math.sin(math.pi / 3), 10.25 - 9.0 * math.cos(math.pi / 3), 0, 0]),
                        covariance=np.eye(4) * 0.25, heading_rad=math.pi / 3)
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (replace(uncertain, covariance=np.eye(4) * 0.01),), inside) is None
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (uncertain,), inside) is not None  # 2 sigma = 1 m wider


def test_after_its_green_the_ego_clears_once_past_the_waiting_point_but_yields_at_it():
    after_green = replace(junction(), foe_link_states=("G",), phase_over=True, wait_at_m=5.0)
    slow_inside = car(15.5, 1.75, -2.0)  # just in, 2 m short of the conflict zone: can stop at 1 m/s^2
    fast_inside = car(15.5, 1.75, -8.0)  # would need 16 m/s^2
    at_the_waiting_point = replace(after_green, distance_m=-4.0)
    assert reason_to_wait(at_the_waiting_point, (slow_inside,), 0.0, 4.7) == "foe_in_junction"
    past_it = replace(after_green, distance_m=-6.0)
    assert reason_to_wait(past_it, (slow_inside,), 2.0, 4.7) is None
    assert reason_to_wait(past_it, (fast_inside,), 2.0, 4.7) == "foe_in_junction"


def test_a_long_vehicle_standing_with_its_centre_outside_the_junction_counts_where_its_body_reaches_in():
    """A 12-m truck's centre outside the junction, its front across the ego's path (town soak, 3,002,540): it counts
    lying the way it last moved, or any way when never seen moving; lying along its own road clear of the path, not."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path, inside = replace(straight, ego_s=48.0), replace(junction(), area_xy=area)
    truck = Track(7, np.array([12.0, -8.0, 0.0, 0.0]), np.eye(4) * 0.01, length_m=12.0, width_m=2.5, lane_index=None)
    came_north = replace(truck, heading_rad=math.pi / 2)  # its front at y = -2, over the ego's path
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (came_north,), inside).reason == "crossing_traffic"
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (truck,), inside).reason == "crossing_traffic"  # never seen moving
    along_its_road = replace(truck, heading_rad=0.0)  # from x = 6 to 18 at y = -8: outside, 6 m clear of the path
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (along_its_road,), inside) is None


TURN_AND_EXIT = LanePath.of_polyline(":c_0", np.vstack([TURN.xy, [[12.0, 40.0]]]), 3.5, 13.9)


def test_a_truck_whose_front_corner_reaches_into_the_turning_ego_s_sweep_is_in_its_way():
    """Town soak, fsm 3,002,408: a 12-m truck waiting along the lane beside the ego's exit, its centre 3 m from the
    ego's path (clear by centre offsets: 0.93 + 1.25 + 0.7 m), its front corner where the turning ego's rear swings."""
    path = replace(TURN_AND_EXIT, ego_s=1.0)
    truck = Track(8, np.array([9.0, 10.5, 0.0, 0.0]), np.eye(4) * 0.01, length_m=12.0, width_m=2.5, lane_index=None)
    south = -math.pi / 2
    assert path.project(truck.mean[None, :2])[1][0] == pytest.approx(3.0)
    touching = travel_to_standing_m(path, 4.7, 1.85, truck, south, 0.0, 40.0)
    assert touching is not None and 8.0 < touching < 10.0  # on the curve, short of the straight exit
    assert travel_to_standing_m(path, 4.7, 1.85, truck, south, 0.5, 40.0) < touching
    a_metre_west = replace(truck, mean=np.array([8.0, 10.5, 0.0, 0.0]))
    assert travel_to_standing_m(path, 4.7, 1.85, a_metre_west, south, 0.0, 40.0) is None
    assert travel_to_standing_m(path, 4.7, 1.85, a_metre_west, south, 0.5, 40.0) is not None
    behind = Track(9, np.array([-3.5, -1.75, 0.0, 0.0]), np.eye(4) * 0.01, lane_index=None)  # 0.1 m behind: it drives away
    assert travel_to_standing_m(path, 4.7, 1.85, behind, 0.0, 0.5, 40.0) is None


def test_a_truck_waiting_at_its_line_beside_the_ego_s_exit_is_passed_closer_than_one_inside():
    """Random town 3,043,118: a 12-m truck waiting at its line in the lane beside the ego's exit, 0.5-0.7 m from the
    ego's sweep, stopped the ego mid-turn with its nose over that lane's line; the truck set off into it. Waiting
    outside the junction, it is passed at ``waiting_outside_clearance_m`` (0.25 m); the same body inside, at 0.5 m, and
    so is one whose front is more than ``waiting_front_in_m`` in, though its centre is outside."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    inside = replace(junction(), distance_m=-1.0, area_xy=area)
    path = replace(TURN_AND_EXIT, ego_s=1.0)
    config = GapAcceptance()
    gap_m = 0.6  # between the two bodies on the straight exit
    x = 12.0 - 1.85 / 2 - 2.5 / 2 - gap_m
    waiting = Track(10, np.array([x, 20.8, 0.0, 0.0]), np.eye(4) * 0.01, length_m=12.0, width_m=2.5, lane_index=None,
                    heading_rad=-math.pi / 2)  # its front 0.2 m past its line, into the junction
    assert config.waiting_outside_clearance_m + 0.2 < gap_m < config.crossing_clearance_m + 0.2
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (waiting,), inside, config) is None
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (replace(waiting, mean=np.array([x + 0.2, 20.8, 0.0, 0.0])),),
                            inside, config) is not None  # 0.4 m: nearer than that
    in_the_junction = replace(waiting, mean=np.array([x, 14.0, 0.0, 0.0]))
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (in_the_junction,), inside, config) is not None
    # random town 3,046,035: its centre still outside, but its front 3 m in: it stands in the junction
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (replace(waiting, mean=np.array([x, 18.0, 0.0, 0.0])),), inside,
                            config) is not None


def test_a_truck_standing_beside_the_path_on_a_connection_that_gives_way_to_the_ego_s_is_passed_closer():
    """dqn 3,054,009 on town 184: a 12-m truck waiting inside to turn left across the ego's way stood 0.64 m beside
    the ego's path; at 0.5 m the ego stopped by it inside the junction for 15 s, in the way of the traffic it had
    priority over, while the truck waited for it. On a connection that gives way to the ego's, it is passed at
    ``priority_crossing_clearance_m``; on one the ego yields to, or on none, at ``crossing_clearance_m``."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    path = replace(TURN_AND_EXIT, ego_s=1.0)
    x = 12.0 - 1.85 / 2 - 2.5 / 2 - 0.6  # 0.6 m between the two bodies on the straight exit
    truck = Track(10, np.array([x, 17.0, 0.0, 0.0]), np.eye(4) * 0.01, length_m=12.0, width_m=2.5, lane_index=None,
                  heading_rad=-math.pi / 2)
    southbound = LanePath.of_polyline("north_in_0", np.array([[x, 215.0], [x, 15.0], [x, 0.0]]), 3.5, 13.9)

    def standing_on(yields_to_it):
        foe = FoePath(southbound, 200.0, 210.0, 20.0, math.pi / 2, yields_to_it=yields_to_it)
        return replace(junction(), distance_m=-1.0, area_xy=area, foes=(foe,))

    assert crossing_in_path(path, 3.0, 4.7, 1.85, (truck,), standing_on(yields_to_it=False)) is None
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (truck,), standing_on(yields_to_it=True)) is not None
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (truck,), replace(standing_on(False), foes=())) is not None


def test_a_car_leaving_the_junction_on_a_way_apart_is_predicted_along_it_not_straight_on():
    """dqn 3,054,009 on town 184: a truck leaving the junction towards the ego where the road bends, predicted
    straight on, cut across the ego's approach 40 m short of the junction, and the ego braked to a stop there, to be
    run into from behind. On one of the junction's ``ways_apart`` (and on no connection the ego has priority over) a
    car is predicted along that way."""
    area = np.array([[-10.0, -12.0], [20.0, -12.0], [20.0, 12.0], [-10.0, 12.0]])
    approach = LanePath.of_polyline("west_in_0", np.array([[-40.0, 28.25], [-10.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path = replace(approach, ego_s=30.0 * math.sqrt(2.0) - 20.0 - 2.35)  # its front 20 m short of the bend
    way_apart = LanePath.of_polyline("east_in_0", np.array([[60.0, 1.75], [-8.56, 1.75], [-38.56, 31.75]]), 3.5, 13.9)
    leaving = Track(11, np.array([-5.0, 1.75, -14.0, 0.0]), np.eye(4) * 0.04, lane_index=None)  # westbound, inside
    bare = replace(junction(), distance_m=20.0, area_xy=area, foes=())
    assert crossing_in_path(path, 10.0, 4.7, 1.85, (leaving,), bare).reason == "crossing_traffic"  # straight on
    apart = replace(bare, ways_apart=(way_apart,))
    assert crossing_in_path(path, 10.0, 4.7, 1.85, (leaving,), apart) is None
    # on a connection the ego has priority over too, which is not predicted along: straight on as well
    giving_way = FoePath(way_apart, 10.0, 60.0, 30.0, math.pi / 2, yields_to_it=False)
    assert crossing_in_path(path, 10.0, 4.7, 1.85, (leaving,), replace(apart, foes=(giving_way,))) is not None


def test_for_a_truck_standing_in_its_way_the_ego_waits_short_of_the_conflict_zones_it_would_stand_in():
    """The same truck waited for the oncoming traffic the ego, stopped just short of the truck, then held up: the ego
    waits short of the oncoming lane's conflict zone instead; inside that zone already, just short of the truck."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    truck = Track(8, np.array([9.0, 10.5, 0.0, 0.0]), np.eye(4) * 0.01, length_m=12.0, width_m=2.5, lane_index=None,
                  heading_rad=-math.pi / 2)
    config = GapAcceptance()
    at_waiting_point = replace(junction(), distance_m=-1.0, area_xy=area)
    zone_start_m = ego_zone_start_m(at_waiting_point.foes[0], config)
    wait = crossing_in_path(replace(TURN_AND_EXIT, ego_s=1.0), 0.0, 4.7, 1.85, (truck,), at_waiting_point)
    assert wait.stop_m == pytest.approx(zone_start_m - config.crossing_clearance_m - 1.0)
    in_zone = replace(at_waiting_point, distance_m=-(zone_start_m + 1.0))
    path = replace(TURN_AND_EXIT, ego_s=zone_start_m + 1.0)
    clearance = config.crossing_clearance_m + 2.0 * 0.1
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), in_zone).stop_m == \
        pytest.approx(travel_to_standing_m(path, 4.7, 1.85, truck, -math.pi / 2, clearance, 40.0))


def test_the_cars_standing_at_their_lines_are_those_an_all_way_stop_lets_go_first():
    from planners.right_of_way import waiting_at_their_lines

    at_line = Track(1, np.array([16.5, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)  # front 0.25 m short
    queued = Track(2, np.array([40.0, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    pulling_off = Track(3, np.array([17.0, 1.75, -3.0, 0.0]), np.eye(4) * 0.04)
    assert waiting_at_their_lines(junction("w"), (at_line, queued, pulling_off), GapAcceptance()) == {1}


def test_inside_the_ego_waits_for_what_it_cannot_see_only_where_it_stands_clear_of_every_conflict_zone():
    """Two roads cross the ego's straight way 9 and 16 m past its line. Short of the first zone, the ego waits there
    while a car it cannot see might reach either: it could not stand between the two. Once in the first zone, what
    it cannot see on the second no longer stops it short of the second, where its tail would stand in the first
    (random town priority-33, fsm and dqn 6106: the ego crept zone by zone for view, stopped with its body in a
    zone it had entered, and a car from there hit it); a car it sees coming on the second still does."""
    straight = LanePath.of_polyline(":c_0", np.array([[0.0, 0.0], [30.0, 0.0]]), 3.5, 13.9)
    crossing_at = {x: LanePath.of_polyline(f"n{x}", np.array([[x, -200.0], [x, 20.0]]), 3.5, 13.9) for x in (9.0, 16.0)}
    first, second = (FoePath(crossing_at[x], 195.0, 200.0, x, math.pi / 2) for x in (9.0, 16.0))
    config = GapAcceptance()
    reach = conflict_reach_m(math.pi / 2, config)

    def inside(past_m):
        return JunctionAhead(-past_m, "m", straight.length_m, (first, second))

    unseen_on_the_second = (None, 200.0 - reach - 13.9)  # a car not seen, 1 s from the second zone
    wait = give_way(inside(2.0), (), 2.0, 4.7, config, unseen=unseen_on_the_second)
    assert wait.reason == "view_blocked"
    assert wait.stop_m == pytest.approx(9.0 - reach - config.crossing_clearance_m - 2.0)  # short of the first zone
    assert give_way(inside(8.0), (), 2.0, 4.7, config, unseen=unseen_on_the_second) is None  # in the first zone
    coming = car(16.0, -20.0, 0.0, 10.0)  # seen on the second road, 1.8 s from its zone
    assert give_way(inside(8.0), (coming,), 2.0, 4.7, config).reason == "foe_approaching"


def test_a_track_its_filter_sees_turning_is_predicted_along_its_turn_too():
    """A car beside the ego's path inside the junction, turning left into it: predicted straight on it passes clear;
    along the turn its filter sees, it comes into the ego's way (random town 3,023,141: the ego crept on towards
    where the straight-line prediction had a left-turner pass, and met it turning)."""
    area = np.array([[0.0, -12.0], [30.0, -12.0], [30.0, 12.0], [0.0, 12.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, 0.0], [60.0, 0.0]]), 3.5, 13.9)
    path = replace(straight, ego_s=49.65)  # the ego's front 2 m into the junction
    inside = replace(junction(), area_xy=area)
    beside = Track(5, np.array([5.0, -4.5, 6.0, 0.0]), np.eye(4) * 0.04, lane_index=None)  # eastbound, 4.5 m right
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (beside,), inside) is None
    turning = replace(beside, turn_rate_radps=0.5)  # left, on a 12-m radius
    wait = crossing_in_path(path, 3.0, 4.7, 1.85, (turning,), inside)
    assert wait is not None and wait.reason == "crossing_traffic" and wait.stop_m < 10.0  # short of x = 12
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (turning,), inside, GapAcceptance(min_turn_rate_radps=0.6)) is None


def test_distance_speeding_up_to_a_top_speed():
    steps = np.array([0.0, 1.0, 2.0, 4.0])
    assert distance_speeding_up_m(steps, 1.0, 2.0, 5.0) == pytest.approx([0.0, 2.0, 6.0, 16.0])  # 5 m/s after 2 s
    assert distance_speeding_up_m(steps, 6.0, 2.0, 5.0) == pytest.approx(6.0 * steps)  # above it: on at its speed


def test_a_truck_setting_off_across_the_egos_way_is_predicted_speeding_up_along_its_connection():
    """Fsm 3,054,131 on town 186 (all-way stops): a 12-m truck setting off at 0.5 m/s across the ego's way, predicted
    at that speed, came 1.5 m on in 3 s and let the standing ego move off into its conflict zone; it came 13 m on
    and swept the ego. Along a connection the ego yields to, it may speed up to the lane's limit as well."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path = replace(straight, ego_s=49.65)  # the ego's front 2 m into the junction
    south = LanePath.of_polyline("north_in_0", np.array([[12.0, 215.0], [12.0, -50.0]]), 3.5, 13.9)
    ego_s, foe_s, angle = straight.first_crossing(south)
    inside = replace(junction(), area_xy=area, foes=(FoePath(south, 200.0, foe_s, ego_s - 50.0, angle),))
    truck = Track(8, np.array([12.0, 14.0, 0.0, -0.6]), np.eye(4) * 0.04, lane_index=None, length_m=12.0,
                  width_m=2.5, heading_rad=-math.pi / 2)  # its front 6.25 m from the ego's side
    wait = crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), inside)
    assert wait is not None and wait.reason == "crossing_traffic" and wait.stop_m < 10.0
    at_its_speed = GapAcceptance(foe_start_accel_mps2=1e-9)  # predicted on at 0.6 m/s only: 1.8 m in 3 s
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), inside, at_its_speed) is None
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), replace(inside, foes=())) is None  # on no foe's way


def test_a_truck_clearing_the_junction_on_its_red_is_predicted_along_its_connection_as_one_the_ego_yields_to():
    """Round 27, dqn 3,073,096 on town 271: a 12-m truck that had waited inside at its left turn's waiting point through
    its green set off to clear the junction on its red, across the way of the ego, which had entered on its own fresh
    green. Its connection does not hold the ego, so it was predicted straight on only; turning towards the ego, it
    swept it standing. On a red, a car inside is clearing the junction and is predicted along its connection."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 15.0], [0.0, 15.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path = replace(straight, ego_s=49.65)  # the ego's front 2 m into the junction
    south = LanePath.of_polyline("north_in_0", np.array([[12.0, 215.0], [12.0, -50.0]]), 3.5, 13.9)
    ego_s, foe_s, angle = straight.first_crossing(south)
    foe = FoePath(south, 200.0, foe_s, ego_s - 50.0, angle, yields_to_it=False)
    truck = Track(8, np.array([12.0, 14.0, 0.0, -0.6]), np.eye(4) * 0.04, lane_index=None, length_m=12.0,
                  width_m=2.5, heading_rad=-math.pi / 2)  # its front 6.25 m from the ego's side, setting off

    def on_its(state):
        return replace(junction(), area_xy=area, foes=(foe,), foe_link_states=(state,))

    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), on_its("G")) is None  # it gives way to the ego
    clearing = crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), on_its("r"))
    assert clearing is not None and clearing.reason == "crossing_traffic" and clearing.stop_m < 10.0


def test_standing_inside_the_ego_does_not_move_off_across_the_way_of_a_car_that_may_set_off_from_its_line():
    """Random 3,054,071 on town 186 (all-way stops): standing inside, the ego moved off 1.4 m into the way of a 12-m
    truck that had stopped at its line 0.5 s before; the truck set off and swept it (standing on, it would have been
    passed 0.25 m off). A car the supervisor names (``may_set_off``) is taken as setting off from rest now."""
    area = np.array([[0.0, -5.0], [20.0, -5.0], [20.0, 6.0], [0.0, 6.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, -1.75], [60.0, -1.75]]), 3.5, 13.9)
    path = replace(straight, ego_s=49.65)  # the ego's front 2 m into the junction
    south = LanePath.of_polyline("north_in_0", np.array([[12.0, 206.0], [12.0, -50.0]]), 3.5, 13.9)
    ego_s, foe_s, angle = straight.first_crossing(south)
    foe = FoePath(south, 200.0, foe_s, ego_s - 50.0, angle)
    inside = replace(junction("w", -2.0), area_xy=area, foes=(foe,))
    truck = Track(8, np.array([12.0, 12.5, 0.0, 0.0]), np.eye(4) * 0.04, lane_index=1, length_m=12.0, width_m=2.5,
                  heading_rad=-math.pi / 2)  # its front 0.5 m short of its line; given the lane beside the ego's
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), inside) is None  # standing, it waits
    wait = crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), inside, may_set_off=frozenset({8}))
    assert wait is not None and wait.reason == "crossing_traffic"
    assert wait.stop_m == pytest.approx(12.0 - 1.25 - 0.5 - 2.0, abs=0.3)  # short of its body, 0.5 m off
    gives_way = replace(inside, foes=(replace(foe, yields_to_it=False),))
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (truck,), gives_way, may_set_off=frozenset({8})) is None
    farther_back = replace(truck, mean=np.array([12.0, 22.0, 0.0, 0.0]))  # queued, not at its line
    assert crossing_in_path(path, 0.0, 4.7, 1.85, (farther_back,), inside, may_set_off=frozenset({8})) is None
    past_its_way = replace(path, ego_s=50.0 + 12.0 + 1.25 + 0.5 + 2.35 + 0.1)  # the ego's rear 0.6 m past its body
    assert crossing_in_path(past_its_way, 0.0, 4.7, 1.85, (truck,), inside, may_set_off=frozenset({8})) is None


def test_a_creeping_track_is_predicted_along_its_body_not_its_swinging_velocity():
    """A 12-m truck creeping off in the lane beside the ego's way out, its velocity swung 0.3 rad towards the ego's
    lane (a creeping track's velocity does that; its boxes' heading does not): laid along the velocity, its body's
    end swept 1.8 m into the ego's way and stopped the ego there (town fsm 6112); along its heading it passes."""
    area = np.array([[0.0, -12.0], [30.0, -12.0], [30.0, 12.0], [0.0, 12.0]])
    straight = LanePath.of_polyline(":s_0", np.array([[-50.0, 0.0], [60.0, 0.0]]), 3.5, 13.9)
    path = replace(straight, ego_s=49.65)
    inside = replace(junction(), area_xy=area, foes=())
    swing = math.pi + 0.3
    truck = Track(7, np.array([25.0, 3.2, 0.6 * math.cos(swing), 0.6 * math.sin(swing)]), np.eye(4) * 0.04,
                  lane_index=None, length_m=12.0, width_m=2.5, heading_rad=math.pi)
    assert moving_heading_rad(truck) == pytest.approx(math.pi)
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (truck,), inside) is None
    never_seen_moving = replace(truck, heading_rad=math.nan)  # no heading but its velocity's
    assert moving_heading_rad(never_seen_moving) == pytest.approx(math.remainder(swing, 2 * math.pi))
    assert crossing_in_path(path, 3.0, 4.7, 1.85, (never_seen_moving,), inside).reason == "crossing_traffic"
    reversing = replace(truck, heading_rad=0.0)  # a box has no front: it goes the way its velocity says
    assert math.cos(moving_heading_rad(reversing)) == pytest.approx(-1.0)
