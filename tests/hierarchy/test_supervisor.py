"""The safety supervisor on staged situations (synthetic straight lanes, tracks placed by hand)."""

import math
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.run.closed_loop import LANE_WIDTH_M
from hierarchy.stack import assign_lanes
from hierarchy.supervisor import SafetySupervisor, SupervisorConfig, rss_safe_distance
from hierarchy.types import LEFT, RIGHT, EgoState, GiveWay, LanePath, Maneuver, Track
from planners.tactical.fsm import FsmPolicy

EGO = EgoState(500.0, LANE_WIDTH_M, 0.0, 25.0)


def staged(straight_world, vehicles, sigma_m=0.2, ego=EGO, **world_changes):
    """A world with vehicles given as (x, y, speed) and a position uncertainty of ``sigma_m``."""
    world = straight_world(ego)
    covariance = np.diag([sigma_m ** 2, sigma_m ** 2, 0.1, 0.1])
    tracks = [Track(i, np.array([x, y, v, 0.0]), covariance) for i, (x, y, v) in enumerate(vehicles)]
    world = straight_world(ego, assign_lanes(tracks, world.lanes, world.lanes.ego_lane.ego_s, 1.0))
    if world_changes:
        from dataclasses import replace

        world = replace(world, **world_changes)
    return world


def test_rss_distance_grows_with_the_rear_speed_and_shrinks_with_the_front_speed():
    assert rss_safe_distance(30, 30, 0.5, 2, 6, 8) > rss_safe_distance(20, 20, 0.5, 2, 6, 8)
    assert rss_safe_distance(25, 30, 0.5, 2, 6, 8) < rss_safe_distance(25, 20, 0.5, 2, 6, 8)
    assert rss_safe_distance(0, 30, 0.5, 2, 6, 8) == 0.0


def test_rejects_a_change_into_a_car_alongside_and_accepts_an_empty_lane(straight_world):
    supervisor = SafetySupervisor()
    beside = staged(straight_world, [(502.0, 2 * LANE_WIDTH_M, 25.0)])
    decision = supervisor.review(beside, Maneuver.CHANGE_LEFT)
    assert decision.approved is Maneuver.KEEP_LANE and decision.override_reason == "unsafe_gap_ahead"
    empty = staged(straight_world, [])
    assert supervisor.review(empty, Maneuver.CHANGE_LEFT).approved is Maneuver.CHANGE_LEFT
    assert supervisor.allowed(empty).tolist() == [True, True, True]


def test_accepts_a_generous_gap_and_rejects_a_fast_follower(straight_world):
    supervisor = SafetySupervisor()
    generous = staged(straight_world, [(600.0, 2 * LANE_WIDTH_M, 25.0), (430.0, 2 * LANE_WIDTH_M, 25.0)])
    assert supervisor.review(generous, Maneuver.CHANGE_LEFT).approved is Maneuver.CHANGE_LEFT
    closing = staged(straight_world, [(440.0, 2 * LANE_WIDTH_M, 38.0)])
    assert supervisor.review(closing, Maneuver.CHANGE_LEFT).override_reason in ("unsafe_gap_behind", "low_ttc_behind")


def test_uncertain_tracks_or_degraded_perception_forbid_lane_changes(straight_world):
    supervisor = SafetySupervisor()
    uncertain = staged(straight_world, [(560.0, 2 * LANE_WIDTH_M, 25.0)], sigma_m=3.0)
    assert supervisor.review(uncertain, Maneuver.CHANGE_LEFT).override_reason == "uncertain_track"
    degraded = staged(straight_world, [], perception_degraded=True)
    assert supervisor.review(degraded, Maneuver.CHANGE_LEFT).override_reason == "perception_degraded"
    assert supervisor.allowed(degraded).tolist() == [True, False, False]
    # no track confirmed yet: the empty lane beside may be a blind sensor's (highway soak 3,005,930)
    unknown = staged(straight_world, [], perception_established=False)
    assert supervisor.review(unknown, Maneuver.CHANGE_LEFT).override_reason == "perception_not_established"
    assert supervisor.allowed(unknown).tolist() == [True, False, False]
    assert supervisor.review(staged(straight_world, []), Maneuver.CHANGE_LEFT).override_reason is None


def test_no_lane_and_the_route_are_respected(straight_world):
    from hierarchy.types import RouteContext

    supervisor = SafetySupervisor()
    rightmost = staged(straight_world, [], ego=EgoState(500.0, 0.0, 0.0, 25.0))
    assert supervisor.review(rightmost, Maneuver.CHANGE_RIGHT).override_reason == "no_lane"
    exit_soon = staged(straight_world, [], route=RouteContext(("e",), required_lane_offset=-1,
                                                               distance_to_mandatory_change_m=200.0))
    assert supervisor.review(exit_soon, Maneuver.CHANGE_LEFT).override_reason == "route_requires_other_side"
    assert supervisor.review(exit_soon, Maneuver.CHANGE_RIGHT).approved is Maneuver.CHANGE_RIGHT


def test_a_rejected_maneuver_falls_back_to_the_fsm_when_its_choice_is_safe(straight_world):
    supervisor = SafetySupervisor(fallback=FsmPolicy())
    # slow leader ahead (4 s away), unsafe left lane, free right lane: the FSM's choice (right) replaces the rejected
    # left
    world = staged(straight_world, [(545.0, LANE_WIDTH_M, 15.0), (505.0, 2 * LANE_WIDTH_M, 25.0)])
    first = supervisor.review(world, Maneuver.CHANGE_LEFT)  # the FSM prepares its change for one decision
    assert first.approved is Maneuver.KEEP_LANE and first.decided_by == "fallback"
    decision = supervisor.review(world, Maneuver.CHANGE_LEFT)
    assert decision.approved is Maneuver.CHANGE_RIGHT and decision.decided_by == "fallback"
    assert decision.override_reason == "unsafe_gap_ahead"


def test_a_lane_change_whose_gap_closes_is_aborted(straight_world):
    supervisor = SafetySupervisor()
    open_gap = staged(straight_world, [(430.0, 2 * LANE_WIDTH_M, 25.0)])
    assert not supervisor.should_abort(open_gap, 1)
    cut_off = staged(straight_world, [(510.0, 2 * LANE_WIDTH_M, 20.0)])
    assert supervisor.should_abort(cut_off, 1)
    assert not supervisor.should_abort(cut_off, 0)


def test_a_change_slowed_into_a_queue_is_aborted_but_not_the_return_from_it(straight_world):
    # Seed 2,000,000,002 at 1,200 veh/h/lane (dqn): straddling the line at 4-5 m/s, each flip of the lane SUMO
    # placed the ego in aborted the return too, towards the other lane, and the ego hovered on the line
    supervisor = SafetySupervisor()
    queue = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, 4.0))
    assert supervisor.should_abort(queue, 1)
    assert not supervisor.should_abort(queue, 1, returning=True)
    cut_off = staged(straight_world, [(504.0, 2 * LANE_WIDTH_M, 4.0)], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, 4.0))
    assert supervisor.should_abort(cut_off, 1, returning=True)  # a closed gap still ends a return


def test_across_a_change_is_aborted_for_a_car_closing_behind_not_for_one_ahead(straight_world):
    # town 3,050,075: across into the route's lane, a car standing in the queue ahead sent the ego back; behind the
    # queue's car it still overlapped it stopped on the line, and stood there until a car in that lane hit it
    supervisor = SafetySupervisor()
    standing_ahead = staged(straight_world, [(515.0, LANE_WIDTH_M, 0.0)])
    assert supervisor.gap_is_safe(standing_ahead, 0, margin=0.5) == "unsafe_gap_ahead"
    assert not supervisor.should_abort(standing_ahead, 0)  # across: brake for it in this lane
    assert supervisor.should_abort(staged(straight_world, [(515.0, 2 * LANE_WIDTH_M, 0.0)]), 1)  # not across: abort
    closing_behind = staged(straight_world, [(485.0, LANE_WIDTH_M, 38.0)])
    assert supervisor.should_abort(closing_behind, 0)


def test_across_a_change_is_not_taken_back_this_near_a_junction_where_ways_cross(straight_world):
    """Round 27, random 3,073,068: across, 12 m before a priority junction at 6 m/s, the change was taken back for a
    car closing behind; the ego stopped astride the line before the junction and that car hit it. Near a junction
    the change is finished in the lane the ego is in, as one would not be begun there; not across, it is still
    aborted (the ego stays in the lane it is in)."""
    from hierarchy.types import FoePath, JunctionAhead, RouteContext

    supervisor = SafetySupervisor()
    across = FoePath(straight_world(EGO).lanes.ego_lane, 100.0, 110.0, 9.0, math.pi / 2)

    def closing_behind(junction_m, ego_y):  # in the lane to the left, 4 m/s faster than the ego, 7 m back
        route = RouteContext(("e",), junction=JunctionAhead(junction_m, "M", 20.0, (across,)))
        return staged(straight_world, [(488.0, 2 * LANE_WIDTH_M, 10.0)], ego=EgoState(500.0, ego_y, 0.0, 6.0),
                      route=route)

    assert supervisor.should_abort(closing_behind(60.0, 2 * LANE_WIDTH_M - 1.4), 0)  # across into that lane
    assert not supervisor.should_abort(closing_behind(12.0, 2 * LANE_WIDTH_M - 1.4), 0)  # 24 m needed at 6 m/s
    assert supervisor.should_abort(closing_behind(12.0, LANE_WIDTH_M + 1.4), 1)  # not across: stay in this lane


def lane_ending_at(world, offset, end_x):
    """``world`` with the lane ``offset`` ending at ``end_x`` with no way on (a lane that leads nowhere)."""
    path = world.lanes.paths[offset]
    short = LanePath.of_polyline(path.lane_id, np.array([[-100.0, path.xy[0, 1]], [end_x, path.xy[0, 1]]]),
                                 path.width_m, path.speed_limit_mps, path.lane_index)
    short = replace(short, ego_s=path.ego_s, ego_d=path.ego_d, dead_end=True)
    return replace(world, lanes=replace(world.lanes, paths={**world.lanes.paths, offset: short}))


def test_a_change_is_not_aborted_into_a_lane_that_ends_before_the_ego_could_stop_in_it(straight_world):
    # round 19, fsm 3,056,108: 5 m before the end of a lane that led nowhere, at 7 m/s, the change out of it was
    # aborted for a car closing behind in the target lane; the ego overran the end into the junction, was sent back
    # there towards the lane it had left, stopped, and the car ran into it
    supervisor = SafetySupervisor()
    ego = EgoState(500.0, LANE_WIDTH_M, 0.0, 10.0)
    closing = staged(straight_world, [(486.0, 2 * LANE_WIDTH_M, 14.0)], ego=ego)  # 9.4 m back, 4 m/s faster
    assert supervisor.should_abort(closing, 1)
    assert not supervisor.should_abort(lane_ending_at(closing, 0, 510.0), 1)  # 10 m: 12.5 m to stop at 4 m/s^2
    assert supervisor.should_abort(lane_ending_at(closing, 0, 530.0), 1)  # 30 m: room to stop in it
    alongside = staged(straight_world, [(497.0, 2 * LANE_WIDTH_M, 10.0)], ego=ego)
    assert supervisor.should_abort(lane_ending_at(alongside, 0, 510.0), 1)  # going on would drive into it
    # across, straddling back towards the lane it left, which ends: the change is finished in this lane
    across = staged(straight_world, [(486.0, 2 * LANE_WIDTH_M, 14.0)], ego=EgoState(500.0, 2 * LANE_WIDTH_M - 1.0,
                                                                                      0.0, 10.0))
    assert supervisor.should_abort(across, 0)
    assert not supervisor.should_abort(lane_ending_at(across, RIGHT, 510.0), 0)


def test_on_degraded_perception_a_lane_change_stays_in_the_lane_the_ego_is_in(straight_world):
    # Soak seed 3,001,412: across into the new lane under a noise fault, the ego was sent back over the
    # boundary on tracks it could not trust, in front of a car closing at 20 m/s that it no longer tracked.
    supervisor = SafetySupervisor()
    closing_behind = staged(straight_world, [(470.0, LANE_WIDTH_M, 35.0)], perception_degraded=True)
    assert not supervisor.should_abort(closing_behind, 0)  # across: finish the change in this lane
    empty = staged(straight_world, [], perception_degraded=True)
    assert supervisor.should_abort(empty, 1)  # not across: keep to the lane it is still in


def test_emergency_braking_on_a_low_time_to_collision_with_hysteresis(straight_world):
    supervisor = SafetySupervisor(SupervisorConfig(aeb_time_to_collision_s=1.5, aeb_release_time_to_collision_s=3.0))
    far = staged(straight_world, [(600.0, LANE_WIDTH_M, 20.0)])
    assert not supervisor.emergency_brake(far)
    stopped_close = staged(straight_world, [(530.0, LANE_WIDTH_M, 0.0)])  # 25 m gap at 25 m/s: TTC 1 s
    assert supervisor.emergency_brake(stopped_close)
    easing = staged(straight_world, [(560.0, LANE_WIDTH_M, 0.0)])  # TTC about 2.2 s: still braking
    assert supervisor.emergency_brake(easing)
    assert not supervisor.emergency_brake(far)


def test_emergency_braking_for_a_car_that_a_straddling_ego_overlaps(straight_world):
    stopped_next_lane = [(530.0, 2 * LANE_WIDTH_M, 0.0)]  # 25 m ahead in the lane to the left, standing
    straddling = staged(straight_world, stopped_next_lane, ego=EgoState(500.0, LANE_WIDTH_M + 1.7, 0.0, 25.0))
    assert straddling.neighbours(0)[0] is None
    assert SafetySupervisor().emergency_brake(straddling)
    assert not SafetySupervisor().emergency_brake(staged(straight_world, stopped_next_lane))  # the ego centred

def test_emergency_braking_for_a_standing_car_in_the_path_beyond_a_faster_one_merging_in_nearer(straight_world):
    merging_in = Track(0, np.array([508.0, 2 * LANE_WIDTH_M - 1.2, 30.0, -1.0]), np.diag([0.04, 0.04, 0.1, 0.1]))
    standing = Track(1, np.array([525.0, LANE_WIDTH_M, 0.0, 0.0]), np.diag([0.04, 0.04, 0.1, 0.1]))
    world = straight_world(EGO)
    world = straight_world(EGO, assign_lanes([merging_in, standing], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
    nearest = world.neighbours(0, 0.5 * SupervisorConfig().merging_horizon_s)[0]
    assert nearest.track.track_id == 0 and nearest.closing_speed_mps < 0  # nearer, pulling away
    assert SafetySupervisor().emergency_brake(world)  # the standing car: 20 m at 25 m/s, 0.8 s


def test_emergency_braking_for_a_body_across_the_path_beyond_a_leader_that_slips_past_it(straight_world):
    leader = Track(0, np.array([510.0, LANE_WIDTH_M, 30.0, 0.0]), np.diag([0.04, 0.04, 0.1, 0.1]))
    truck = Track(1, np.array([528.0, 2 * LANE_WIDTH_M, 0.0, 0.0]), np.diag([0.04, 0.04, 0.1, 0.1]), length_m=12.0,
                  width_m=2.5, heading_rad=0.75 * math.pi)  # its centre in the lane beside, its body across the ego's
    world = straight_world(EGO)
    world = straight_world(EGO, assign_lanes([leader, truck], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
    assert world.leader_in_path().track.track_id == 0 and world.leader_in_path().closing_speed_mps < 0
    assert SafetySupervisor().emergency_brake(world)  # the truck's body: about 20 m at 25 m/s


def test_a_car_stopped_halfway_through_a_change_in_the_next_lane_is_in_the_path_when_it_lies_across_the_line(
        straight_world):
    """Random town 61, random 3,026,048: in a queue, a car stood in the lane to the left, 32 degrees to it, its centre
    2 m left of the ego's and its rear corner across the line 0.1 m ahead of the ego's front; taken to lie along the
    lane it was out of the path, and the ego crept on into it (`front`, at fault)."""
    def beside(heading_rad):
        track = Track(0, np.array([507.0, 2 * LANE_WIDTH_M - 1.4, 0.0, 0.0]), np.diag([0.04, 0.04, 0.1, 0.1]),
                      length_m=4.5, width_m=1.7, heading_rad=heading_rad)
        world = straight_world(EGO)
        return straight_world(EGO, assign_lanes([track], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
    assert beside(math.radians(32.0)).leader_in_path() is not None
    assert beside(math.radians(32.0) + math.pi).leader_in_path() is not None  # a box has no front
    assert beside(0.0).leader_in_path() is None and beside(math.nan).leader_in_path() is None


def test_bad_config_is_named():
    with pytest.raises(ValueError, match="SupervisorConfig.ego_response_s must be a finite number > 0"):
        SupervisorConfig(ego_response_s=0.0)


def test_in_a_queue_only_the_route_may_ask_for_a_lane_change(straight_world):
    from hierarchy.types import RouteContext

    supervisor = SafetySupervisor()
    crawling = EgoState(500.0, LANE_WIDTH_M, 0.0, 2.0)
    queue = staged(straight_world, [], ego=crawling)
    assert supervisor.rejection(queue, Maneuver.CHANGE_LEFT) == "too_slow_for_lane_change"
    exit_right = staged(straight_world, [], ego=crawling, route=RouteContext(("e",), -1, 200.0))
    assert supervisor.rejection(exit_right, Maneuver.CHANGE_RIGHT) is None
    assert supervisor.rejection(exit_right, Maneuver.CHANGE_LEFT) == "route_requires_other_side"


def test_a_lane_change_starts_only_once_the_ego_has_stopped_moving_across_its_lane(straight_world):
    supervisor = SafetySupervisor()
    def heading(yaw_rad: float):
        return staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, yaw_rad, 20.0))
    assert supervisor.rejection(heading(-0.05), Maneuver.CHANGE_LEFT) == "ego_not_settled"  # 1 m/s to the right
    assert supervisor.rejection(heading(0.05), Maneuver.CHANGE_LEFT) == "ego_not_settled"  # overshooting left
    assert supervisor.rejection(heading(0.01), Maneuver.CHANGE_LEFT) is None


def test_blind_the_ego_brakes_for_where_the_last_leader_could_have_stopped_then_stops_in_lane(straight_world):
    from dataclasses import replace

    supervisor = SafetySupervisor()
    leader_ahead = staged(straight_world, [(540.0, LANE_WIDTH_M, 25.0)])  # 35 m bumper to bumper, as fast as the ego
    assert supervisor.minimal_risk_decel_mps2(leader_ahead) is None  # seeing: nothing to do
    blind = replace(staged(straight_world, [], t=0.1), perception_degraded=True)
    # the leader could have braked to a stop within 25^2 / 16 = 39 m: the ego must stop within 35 + 39 - 3 m
    needed = supervisor.minimal_risk_decel_mps2(blind)
    assert needed == pytest.approx(25.0 ** 2 / (2 * (35.0 + 25.0 ** 2 / 16 - 3.0 - 2.5)), rel=0.05)
    still_blind = replace(blind, t=1.2)
    assert supervisor.minimal_risk_decel_mps2(still_blind) >= SupervisorConfig().controlled_stop_decel_mps2


def test_at_a_stop_sign_the_ego_stops_at_the_line_before_it_goes(straight_world):
    from dataclasses import replace

    from hierarchy.types import GiveWay, JunctionAhead

    supervisor = SafetySupervisor()

    def at(distance_m, speed_mps, state="s"):
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, speed_mps))
        return replace(world, route=replace(world.route, junction=JunctionAhead(distance_m, state, 12.0)))

    assert supervisor.give_way(at(30.0, 8.0)) == GiveWay("stop_sign", 30.0)
    assert supervisor.give_way(at(2.0, 0.0)) is None  # stopped at the line: the empty junction may be crossed
    assert supervisor.give_way(at(1.0, 2.0)) is None  # pulling away
    assert supervisor.give_way(at(-1.0, 3.0)) is None  # inside: never stops there
    assert supervisor.give_way(at(40.0, 8.0)) == GiveWay("stop_sign", 40.0)  # the next one asks again
    assert supervisor.give_way(at(40.0, 8.0, state="G")) is None  # priority: nothing to wait for on an empty road


def test_keep_right_caps_the_speed_behind_a_car_on_the_left_and_sends_the_ego_right_when_the_lane_is_free(
        straight_world):
    rules, free_choice = SafetySupervisor(SupervisorConfig(keep_right=True)), SafetySupervisor()
    left_car = staged(straight_world, [(560.0, 2 * LANE_WIDTH_M, 20.0)])  # 60 m ahead in the lane to the left
    ahead, _ = left_car.neighbours(1)
    cap = rules.speed_cap_mps(left_car)  # it can still slow to 20 m/s at 1.5 m/s^2 by the time it is level
    assert cap == pytest.approx(np.sqrt(20.0 ** 2 + 2 * 1.5 * (ahead.gap_m + ahead.track.length_m)))
    assert cap < EGO.speed_mps and free_choice.speed_cap_mps(left_car) is None
    queue_on_the_left = staged(straight_world, [(520.0, 2 * LANE_WIDTH_M, 5.0)])  # congestion: may pass 5.6 faster
    ahead, _ = queue_on_the_left.neighbours(1)
    assert rules.speed_cap_mps(queue_on_the_left) == pytest.approx(
        np.sqrt(10.6 ** 2 + 2 * 1.5 * (ahead.gap_m + ahead.track.length_m)))

    empty = staged(straight_world, [])
    back_right = rules.review(empty, Maneuver.KEEP_LANE)
    assert back_right.approved is Maneuver.CHANGE_RIGHT and back_right.override_reason == "keep_right"
    assert free_choice.review(empty, Maneuver.KEEP_LANE).approved is Maneuver.KEEP_LANE
    right_lane_busy = staged(straight_world, [(600.0, 0.0, 20.0)])  # 100 m ahead there: within 8 s at 25 m/s
    assert rules.review(right_lane_busy, Maneuver.KEEP_LANE).approved is Maneuver.KEEP_LANE


def test_the_minimal_risk_stop_never_ends_inside_a_junction(straight_world):
    """Blind: it stops short of the line of a junction it can stop for (6 m/s^2 at most; 2 m short where it can: one
    stop at the line ended a few centimetres in, town soak 3,004,422), clears one it cannot stop for or is inside,
    and stops as usual when the junction is beyond its stopping distance (town soak, 3,002,112)."""
    from dataclasses import replace

    from hierarchy.types import JunctionAhead

    def blind_at(distance_m, speed_mps=13.0):
        supervisor = SafetySupervisor()
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, speed_mps), t=0.0)
        supervisor.minimal_risk_decel_mps2(world)  # healthy: nothing ahead within clear_ahead_m
        world = replace(world, t=1.5, perception_degraded=True,
                        route=replace(world.route, junction=JunctionAhead(distance_m, "g", 12.0)))
        supervisor.minimal_risk_decel_mps2(replace(world, t=0.1))
        return supervisor.minimal_risk_decel_mps2(world)

    assert blind_at(25.0) == pytest.approx(13.0 ** 2 / (2 * 23.0))  # 2 m short of the line: 3.7 m/s^2, not 2
    assert blind_at(15.0) == pytest.approx(SupervisorConfig().junction_stop_decel_mps2)  # 5.6 to the line: 6 short
    assert blind_at(100.0) == pytest.approx(SupervisorConfig().controlled_stop_decel_mps2)  # stands before it anyway
    assert blind_at(12.0) < 1.5  # 7 m/s^2 to stop short: clear it, braking only for the last leader seen
    assert blind_at(-3.0) < 1.5  # inside: clear it


def test_blind_the_ego_does_not_drive_into_a_junction_before_the_minimal_risk_stop_begins(straight_world):
    """Fsm 3,034,110 (random-town fault soak): a frozen sensor noticed 0.9 m short of a junction where the ego gave way
    to a crossing car; in the second before the stop begins nothing held it, it crept in at 2 m/s and, inside, cleared
    the junction blind into that car. From the first degraded tick it stops short of a junction it can stop for."""
    from hierarchy.types import JunctionAhead

    supervisor = SafetySupervisor()
    world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, 2.5), t=0.0)
    supervisor.minimal_risk_decel_mps2(world)
    just_short = replace(world, t=0.1, perception_degraded=True,
                         route=replace(world.route, junction=JunctionAhead(0.9, "M", 12.0)))
    assert supervisor.minimal_risk_decel_mps2(just_short) == pytest.approx(SupervisorConfig().junction_stop_decel_mps2)
    far = replace(just_short, t=0.2, route=replace(world.route, junction=JunctionAhead(300.0, "M", 12.0)))
    assert supervisor.minimal_risk_decel_mps2(far) < 0.1  # far off: the stop's delay as before


def test_the_minimal_risk_stop_waits_until_the_tail_is_out_of_the_junction(straight_world):
    """SUMO puts the ego on the lane its front is on: out of the junction by the lane, its tail is still inside
    (town soak 3,004,086, where a turning truck clipped it); it stops once the tail is 2 m out."""
    from dataclasses import replace

    from hierarchy.types import JunctionAhead

    supervisor, ego = SafetySupervisor(), EgoState(500.0, LANE_WIDTH_M, 0.0, 3.0)
    inside = staged(straight_world, [], ego=ego, t=0.0)
    supervisor.minimal_risk_decel_mps2(replace(inside, route=replace(inside.route,
                                                                     junction=JunctionAhead(-5.0, "G", 12.0))))

    def blind_at(t):
        return supervisor.minimal_risk_decel_mps2(replace(staged(straight_world, [], ego=ego, t=t),
                                                          perception_degraded=True))

    assert blind_at(0.5) < 0.5 and blind_at(1.5) < 0.5  # 4.5 m on: the tail is 0.2 m out
    assert blind_at(2.5) == pytest.approx(SupervisorConfig().controlled_stop_decel_mps2)  # 7.5 m on: out


def test_a_fault_noticed_late_keeps_the_stop_to_the_leader_seen_just_before_it(straight_world):
    """The last healthy ticks' tracks may be corrupt already (intersection soak 3,004,467: under strong noise the
    car ahead seemed to turn out of the lane just before the fault was flagged): the stop keeps to the nearest
    place a leader seen in the last ``fault_noticed_late_s`` could have stopped."""
    from dataclasses import replace

    ego = EgoState(500.0, LANE_WIDTH_M, 0.0, 4.0)

    def blind_decel(config=SupervisorConfig()):
        supervisor = SafetySupervisor(config)
        supervisor.minimal_risk_decel_mps2(staged(straight_world, [(512.0, LANE_WIDTH_M, 1.0)], ego=ego, t=0.0))
        supervisor.minimal_risk_decel_mps2(staged(straight_world, [], ego=ego, t=0.5))  # the leader seems gone
        return supervisor.minimal_risk_decel_mps2(replace(staged(straight_world, [], ego=ego, t=0.6),
                                                          perception_degraded=True))

    # 7.4 m bumper to bumper at t = 0, the leader could stop within 1 / 16 m, the ego has covered 2.4 m since
    assert blind_decel() == pytest.approx(4.0 ** 2 / (2 * (7.4 + 1.0 / 16 - 2.4 - 3.0)), rel=0.02)
    assert blind_decel(SupervisorConfig(fault_noticed_late_s=0.0)) < 0.5  # the last tick alone: nothing ahead


def test_slow_a_lane_change_for_the_route_starts_only_with_room_to_finish_it(straight_world):
    """At walking pace the change takes many metres; 9 m before a red light the ego would stop across the line
    with its tail in the lane it left (town soak 3,004,178)."""
    from hierarchy.types import RouteContext

    supervisor, slow = SafetySupervisor(), EgoState(500.0, LANE_WIDTH_M, 0.0, 2.0)

    def change_right(stop_m, vehicles=()):
        route = RouteContext(("e",), required_lane_offset=-1, distance_to_mandatory_change_m=60.0,
                             distance_to_stop_m=stop_m)
        return supervisor.review(staged(straight_world, list(vehicles), ego=slow, route=route), Maneuver.CHANGE_RIGHT)

    assert change_right(9.0).override_reason == "no_room_to_finish_lane_change"
    assert change_right(40.0).approved is Maneuver.CHANGE_RIGHT
    assert change_right(40.0, [(515.0, 0.0, 0.5)]).override_reason == "no_room_to_finish_lane_change"  # a queue there


def test_at_any_speed_a_lane_change_starts_only_with_room_to_finish_it_before_a_red_light(straight_world):
    """Begun at 5.06 m/s 10 m before a red light, a change slowed to a creep under the braking and left the ego
    standing across both lanes (town soak 3,004,528): the room it needs grows with the speed."""
    from hierarchy.types import RouteContext

    supervisor = SafetySupervisor()

    def change_right(speed_mps, stop_m):
        route = RouteContext(("e",), required_lane_offset=-1, distance_to_mandatory_change_m=80.0,
                             distance_to_stop_m=stop_m)
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, speed_mps), route=route)
        return supervisor.review(world, Maneuver.CHANGE_RIGHT)

    assert change_right(5.1, 10.0).override_reason == "no_room_to_finish_lane_change"
    assert change_right(5.1, 25.0).approved is Maneuver.CHANGE_RIGHT
    assert change_right(12.0, 40.0).override_reason == "no_room_to_finish_lane_change"
    assert change_right(12.0, 60.0).approved is Maneuver.CHANGE_RIGHT
    assert change_right(12.0, math.inf).approved is Maneuver.CHANGE_RIGHT  # green: no line to stop at


def test_a_lane_change_starts_only_with_room_to_finish_it_before_where_the_target_lanes_car_ahead_would_stand(
        straight_world):
    """Round 25, random 3,070,069: begun at 9.8 m/s 77 m before a red light, 16 m behind a car at 5.1 m/s slowing into
    the queue there, the change braked at 5.5 m/s^2 and left the ego standing with its body over the line. Before a
    red line, or slow, the target lane's car ahead is taken to stand where braking at 3 m/s^2 stops it; elsewhere
    the gap checks alone judge it."""
    from hierarchy.types import RouteContext

    supervisor = SafetySupervisor()

    def change_right(car_x, car_speed_mps, stop_m=77.0):
        route = RouteContext(("e",), required_lane_offset=-1, distance_to_mandatory_change_m=80.0,
                             distance_to_stop_m=stop_m)
        world = staged(straight_world, [(car_x, 0.0, car_speed_mps)], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, 9.8),
                       route=route)
        return supervisor.review(world, Maneuver.CHANGE_RIGHT)

    # 16 m bumper to bumper (centres 20.6 m apart): 16 + 5.1^2 / 6 = 20 m of the 39 m needed at 9.8 m/s
    assert change_right(520.6, 5.1).override_reason == "no_room_to_finish_lane_change"
    assert change_right(540.0, 9.0).approved is Maneuver.CHANGE_RIGHT  # 35 + 13.5 m: room
    assert change_right(520.6, 5.1, stop_m=math.inf).approved is Maneuver.CHANGE_RIGHT  # green, moving: the gaps'
    assert change_right(530.0, 4.0, stop_m=math.inf).override_reason == "no_room_to_finish_lane_change"  # a queue


def test_a_lane_change_starts_only_with_room_to_finish_it_before_a_junction_where_ways_cross(straight_world):
    """Carried into a junction, a change leaves the ego on the connection of the lane it left, aimed at the other's
    (random town dqn 6107: begun 17 m short of the line at 12.7 m/s, it ran off the road); a highway's merges and
    forks, where no way crosses the ego's, do not hold a change."""
    from hierarchy.types import FoePath, JunctionAhead, RouteContext

    supervisor = SafetySupervisor()
    across = FoePath(straight_world(EGO).lanes.ego_lane, 100.0, 110.0, 9.0, math.pi / 2)
    merging = replace(across, angle_rad=0.0)

    def change_right(junction_m, foe, turn_rad=0.0, speed_mps=12.0):
        junction = JunctionAhead(junction_m, "G", 20.0, (foe,), turn_rad=turn_rad)
        route = RouteContext(("e",), required_lane_offset=-1, distance_to_mandatory_change_m=80.0, junction=junction)
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, speed_mps), route=route)
        return supervisor.review(world, Maneuver.CHANGE_RIGHT)

    assert change_right(40.0, across).override_reason == "no_room_to_finish_lane_change"  # 48 m needed at 12 m/s
    assert change_right(60.0, across).approved is Maneuver.CHANGE_RIGHT
    assert change_right(40.0, merging).approved is Maneuver.CHANGE_RIGHT
    assert change_right(40.0, merging, turn_rad=math.pi / 2).override_reason == "no_room_to_finish_lane_change"
    # slower than a lane change's minimum speed, for the route, at least the slow room (random 3,028,130: begun at
    # 4.8 m/s 12 m short of the line, the ego gave way there at 49 degrees, its tail in the lane it left)
    assert change_right(12.0, across, speed_mps=4.8).override_reason == "no_room_to_finish_lane_change"
    assert change_right(25.0, across, speed_mps=4.8).approved is Maneuver.CHANGE_RIGHT
    assert change_right(12.0, merging, speed_mps=4.8).approved is Maneuver.CHANGE_RIGHT


def test_just_out_of_a_junction_no_lane_change_while_a_car_comes_out_of_it_beside(straight_world):
    """A car coming out of the junction's other turns into the lane beside is on the junction's lanes, in no lane the
    gap check sees (random net, dqn, soak 3,020,057: a change begun 3 m past the junction cut into one); until the
    ego's tail is 15 m out, a change waits while a moving track off the lanes is within 30 m."""
    from dataclasses import replace

    from hierarchy.types import JunctionAhead

    supervisor, ego = SafetySupervisor(), EgoState(500.0, LANE_WIDTH_M, 0.0, 6.0)
    inside = staged(straight_world, [], ego=ego, t=0.0)
    supervisor.minimal_risk_decel_mps2(replace(inside, route=replace(inside.route,
                                                                     junction=JunctionAhead(-5.0, "G", 12.0))))
    crossing = Track(7, np.array([492.0, 2 * LANE_WIDTH_M + 6.0, 5.0, -6.0]), np.diag([0.04, 0.04, 0.1, 0.1]))

    def review_at(t, tracks):
        world = staged(straight_world, [], ego=ego, t=t)
        supervisor.minimal_risk_decel_mps2(world)
        return supervisor.review(replace(world, tracks=tracks), Maneuver.CHANGE_LEFT).override_reason

    assert crossing.lane_index is None
    assert review_at(0.5, ()) == "in_junction"  # 3 m on: its tail is still inside
    assert review_at(1.0, (crossing,)) == "traffic_out_of_junction"
    assert review_at(1.25, ()) is None  # nothing comes: the change may start
    assert review_at(1.5, (crossing,)) == "traffic_out_of_junction"
    assert review_at(4.0, (crossing,)) is None  # 24 m on, the tail 19 m out: the gap check sees the lane again


def test_no_lane_change_starts_inside_a_junction(straight_world):
    """Its lanes there are the connections of the lanes before it, each aimed at its own exit (random 3,033,013: the
    route's change right, approved 0.4 m into a left turn and carried through it beside a car taking the other
    connection, which drove into it); the tail too must be out."""
    from hierarchy.types import JunctionAhead

    supervisor, ego = SafetySupervisor(), EgoState(500.0, LANE_WIDTH_M, 0.0, 10.0)
    world = staged(straight_world, [], ego=ego, t=0.0)
    inside = replace(world, route=replace(world.route, junction=JunctionAhead(-0.4, "G", 30.0, turn_rad=1.6)))
    assert supervisor.review(inside, Maneuver.CHANGE_RIGHT).override_reason == "in_junction"
    assert not supervisor.allowed(inside)[1:].any()
    on_its_lanes = replace(world, ego=replace(ego, lane_id=":45_0_1"))
    assert supervisor.review(on_its_lanes, Maneuver.CHANGE_LEFT).override_reason == "in_junction"
    supervisor.minimal_risk_decel_mps2(inside)  # the odometer sees the front inside
    for t, reason in ((0.4, "in_junction"), (0.5, None)):  # 4 m, then 5 m on with a 4.7-m ego
        out = staged(straight_world, [], ego=ego, t=t)
        supervisor.minimal_risk_decel_mps2(out)
        assert supervisor.review(out, Maneuver.CHANGE_LEFT).override_reason == reason


def test_no_lane_change_past_a_car_ahead_it_would_reach_before_it_is_out_of_the_lane(straight_world):
    """Random 3,033,013: the route's change right at 9 m/s, 27 m behind a car standing in the lane it left; it
    braked for it mid-change and stood across the line. A change starts only while the ego keeps 3 m to the car
    ahead for 3 s at their speeds."""
    supervisor, ego = SafetySupervisor(), EgoState(500.0, LANE_WIDTH_M, 0.0, 9.0)
    standing = staged(straight_world, [(500.0 + 27.0 + 4.7, LANE_WIDTH_M, 0.0)], ego=ego)
    assert supervisor.review(standing, Maneuver.CHANGE_RIGHT).override_reason == "origin_leader_too_close"
    farther = staged(straight_world, [(500.0 + 31.0 + 4.7, LANE_WIDTH_M, 0.0)], ego=ego)
    assert supervisor.review(farther, Maneuver.CHANGE_RIGHT).override_reason is None
    as_fast = staged(straight_world, [(500.0 + 8.0 + 4.7, LANE_WIDTH_M, 9.0)], ego=ego)
    assert supervisor.review(as_fast, Maneuver.CHANGE_RIGHT).override_reason is None  # following, not closing
    # at a walk, for the route, as if at 3 m/s: slower, the lateral move takes as many metres
    from hierarchy.types import RouteContext

    walking, route = replace(ego, speed_mps=2.0), RouteContext(("e",), required_lane_offset=-1,
                                                                distance_to_mandatory_change_m=100.0)
    for gap_m, reason in ((11.0, "origin_leader_too_close"), (13.0, None)):
        world = staged(straight_world, [(500.0 + gap_m + 4.7, LANE_WIDTH_M, 0.0)], ego=walking, route=route)
        assert supervisor.review(world, Maneuver.CHANGE_RIGHT).override_reason == reason


def test_at_an_all_way_stop_the_cars_there_first_go_first(straight_world):
    """Random town soak, random policy 3,022,120: the ego, stopped at its line, went while a car that had stood at
    its own line before it waited (SUMO lets it go first), and the two met in the junction."""
    from dataclasses import replace

    from tests.planners.test_right_of_way import junction

    def at(t, tracks, distance_m=1.0):
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, 0.0), t=t)
        return replace(world, tracks=tracks, route=replace(world.route, junction=junction("w", distance_m)))

    there_first = Track(1, np.array([16.5, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    supervisor = SafetySupervisor()
    assert supervisor.give_way(at(0.0, (there_first,))).reason == "there_first"
    assert supervisor.give_way(at(2.0, (there_first,))).reason == "there_first"
    moved_off = Track(1, np.array([12.0, 1.75, -3.0, 0.0]), np.eye(4) * 0.04)
    assert (supervisor.give_way(at(3.0, (moved_off,))) or GiveWay("none", 0.0)).reason != "there_first"
    assert supervisor.give_way(at(3.5, (there_first,))) is None  # back at a line, it came after the ego: not first
    late = SafetySupervisor()
    assert late.give_way(at(0.0, ())) is None  # stopped with nobody there: the ego is first
    assert late.give_way(at(1.0, (there_first,))) is None
    patient = SafetySupervisor()
    patient.give_way(at(0.0, (there_first,)))
    assert patient.give_way(at(6.5, (there_first,))) is None  # it has let the ego go for 6 s: the ego goes


def test_standing_inside_an_all_way_stop_the_ego_names_the_cars_that_stopped_lately_as_may_set_off(straight_world,
                                                                                                  monkeypatch):
    """Random 3,054,071 on town 186: a truck set off 0.5 s after it stopped at its line, across the way of the ego
    standing inside. A car that has stood ``inside_set_off_wait_s`` waits (for the ego, as SUMO's drivers may)."""
    from dataclasses import replace

    import hierarchy.supervisor as supervisor_module
    from tests.planners.test_right_of_way import junction

    named = []
    monkeypatch.setattr(supervisor_module, "crossing_in_path", lambda *args: named.append(args[-1]))

    def at(t, tracks, distance_m=-2.0, ego_speed_mps=0.0, state="w"):
        world = staged(straight_world, [], ego=EgoState(500.0, LANE_WIDTH_M, 0.0, ego_speed_mps), t=t)
        world = replace(world, tracks=tracks, route=replace(world.route, junction=junction(state, distance_m)))
        supervisor.give_way(world)
        return named[-1]

    standing = Track(1, np.array([16.5, 1.75, 0.0, 0.0]), np.eye(4) * 0.04, heading_rad=math.pi)
    moving = replace(standing, mean=np.array([18.0, 1.75, -3.0, 0.0]))
    supervisor = SafetySupervisor()
    assert at(0.0, (moving,)) == frozenset()
    assert at(1.0, (standing,)) == {1}
    assert at(3.9, (standing,)) == {1}
    assert at(4.1, (standing,)) == frozenset()  # it has stood 3.1 s: it waits
    assert at(4.2, (moving,)) == frozenset() and at(4.3, (standing,)) == {1}  # it moved: its stand starts again
    assert at(4.4, (standing,), ego_speed_mps=2.0) == frozenset()  # the ego on its way through: not for it
    assert at(4.5, (standing,), distance_m=3.0) == frozenset()  # not yet in: the gap acceptance's
    supervisor.reset()
    assert at(0.0, (standing,), state="=") == frozenset()  # right before left: a car at its line waits there


def test_a_change_towards_a_car_signalling_into_the_same_lane_from_beyond_it_is_refused_and_aborted(straight_world):
    """Changing right from lane 2 into lane 1 while a truck in lane 0, 2.5 m ahead of the ego's front, signals left
    into lane 1 (highway-exit random 3,040,103: both moved into lane 1, the truck cut in, the ego hit it); without
    the signal, or signalling right, the change goes on."""
    supervisor = SafetySupervisor()
    ego = EgoState(500.0, 2 * LANE_WIDTH_M, 0.0, 19.5)
    def world_with(indicator: int):
        world = staged(straight_world, [(500.0 + 2.25 + 2.5 + 6.0, 0.0, 19.0)], ego=ego)
        truck = replace(world.tracks[0], length_m=12.0, width_m=2.5, indicator=indicator)
        return replace(world, tracks=(truck,))
    signalling = world_with(LEFT)
    assert supervisor.review(signalling, Maneuver.CHANGE_RIGHT).override_reason == "unsafe_gap_ahead"
    assert supervisor.should_abort(signalling, -1)
    for indicator in (0, RIGHT):
        assert supervisor.review(world_with(indicator), Maneuver.CHANGE_RIGHT).approved is Maneuver.CHANGE_RIGHT
        assert not supervisor.should_abort(world_with(indicator), -1)


def test_a_car_signalling_into_the_target_lane_does_not_hide_a_fast_one_behind_it_in_that_lane(straight_world):
    """At 11 m/s in a queue, changing left from lane 0, a slow car 16 m behind in lane 2 signals right into lane 1,
    and a car in lane 1 closes at 35 m/s from 60 m (the signalling car stood for lane 1's follower, a change went on,
    the fast car ran into the ego: highway at 1,600 veh/h/lane, random, seed 88,000, while signals counted from the
    ego's own lane too); the slow one alone would not stop the change."""
    supervisor = SafetySupervisor()
    ego = EgoState(500.0, 0.0, 0.0, 11.0)
    def world_with(vehicles):
        world = staged(straight_world, [(x, y, v) for x, y, v, _ in vehicles], ego=ego)
        return replace(world, tracks=tuple(replace(t, indicator=i) for t, (*_, i) in zip(world.tracks, vehicles)))
    slow_signalling = (500.0 - 4.7 - 16.0, 2 * LANE_WIDTH_M, 11.0, RIGHT)
    assert world_with([slow_signalling]).neighbours(1, 2.0, signalled=True)[1] is not None
    assert supervisor.review(world_with([slow_signalling]), Maneuver.CHANGE_LEFT).approved is Maneuver.CHANGE_LEFT
    both = world_with([slow_signalling, (500.0 - 4.6 - 60.0, LANE_WIDTH_M, 35.0, 0)])
    assert supervisor.review(both, Maneuver.CHANGE_LEFT).override_reason == "unsafe_gap_behind"
    assert supervisor.should_abort(both, 1)
