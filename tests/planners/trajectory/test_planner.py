import math
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.run.closed_loop import LANE_WIDTH_M, SyntheticRoad
from hierarchy.stack import assign_lanes
from hierarchy.types import (
    LEFT,
    RIGHT,
    EgoState,
    FoePath,
    JunctionAhead,
    LanePath,
    Maneuver,
    RouteContext,
    Track,
    WorldModel,
)
from planners.trajectory.frenet import FrenetFrame
from planners.trajectory.planner import FrenetPlanner, TrajectoryConfig, long_vehicles_turning_beside
from planners.trajectory.quintic import Quintic, lane_change_duration_s


def track_at(track_id, x, y, speed):
    return Track(track_id, np.array([x, y, speed, 0.0]), np.zeros((4, 4)))


def test_quintic_meets_its_boundary_conditions():
    q = Quintic.between(1.0, 0.5, -0.2, 3.5, 4.0)
    d, v, a = q.evaluate(np.array([0.0, 4.0, 9.0]))
    assert d == pytest.approx([1.0, 3.5, 3.5]) and v == pytest.approx([0.5, 0.0, 0.0], abs=1e-12)
    assert a == pytest.approx([-0.2, 0.0, 0.0], abs=1e-12)


def test_lane_change_duration_respects_both_comfort_limits():
    duration = lane_change_duration_s(3.5, 1.0, 1.0, 3.0)
    q = Quintic.between(0.0, 0.0, 0.0, 3.5, duration)
    t = np.linspace(0, duration, 2001)
    _, _, a = q.evaluate(t)
    assert np.max(np.abs(a)) <= 1.0 + 1e-6
    assert np.max(np.abs(np.gradient(a, t))) <= 1.0 + 1e-2


def test_frenet_frame_of_a_turn_has_the_curvature_of_the_arc():
    frame = FrenetFrame(SyntheticRoad.turn(12.0).lanes[0])
    middle = (frame.s > 80.0 + 4.0) & (frame.s < 80.0 + 12 * math.pi / 2 - 4.0)
    assert np.allclose(frame.kappa[middle], 1 / 12, rtol=0.03)
    assert abs(frame.theta[-1] - math.pi / 2) < 1e-3


def test_keep_lane_on_a_straight_lane_is_the_centre_line(straight_world):
    ref = FrenetPlanner().plan(straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 20.0)), Maneuver.KEEP_LANE)
    assert np.allclose(ref.y, LANE_WIDTH_M, atol=1e-9) and np.allclose(ref.yaw, 0.0, atol=1e-9)
    assert ref.t[1] - ref.t[0] == pytest.approx(0.1) and len(ref) == 31


def test_lane_change_reference_moves_one_lane_over_within_comfort_limits(straight_world):
    planner = FrenetPlanner(TrajectoryConfig(horizon_s=12.0))
    ref = planner.plan(straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 25.0)), Maneuver.CHANGE_LEFT)
    assert ref.y[0] == pytest.approx(LANE_WIDTH_M) and ref.y[-1] == pytest.approx(2 * LANE_WIDTH_M, abs=1e-6)
    lateral_accel = np.gradient(np.gradient(ref.y, ref.t), ref.t)
    assert np.max(np.abs(lateral_accel)) < 1.1
    # the sideslip-consistent yaw lags the path heading where the path curves left
    heading = np.arctan2(np.gradient(ref.y), np.gradient(ref.x))
    k = int(np.argmax(ref.curvature))
    assert ref.yaw[k] < heading[k]


def test_no_lane_to_the_left_keeps_the_lane(straight_world):
    ref = FrenetPlanner().plan(straight_world(EgoState(0.0, 2 * LANE_WIDTH_M, 0.0, 20.0)), Maneuver.CHANGE_LEFT)
    assert np.allclose(ref.y, 2 * LANE_WIDTH_M)


def test_stops_behind_a_stopped_leader_without_reaching_it(straight_world):
    ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 15.0)
    world = straight_world(ego)
    tracks = assign_lanes([track_at(0, 40.0, LANE_WIDTH_M, 0.0)], world.lanes, world.lanes.ego_lane.ego_s, 1.0)
    ref = FrenetPlanner(TrajectoryConfig(horizon_s=8.0)).plan(straight_world(ego, tracks), Maneuver.KEEP_LANE)
    assert np.all(np.diff(ref.speed_mps) <= 1e-9) and ref.speed_mps[-1] < 0.5
    assert ref.x[-1] < 40.0 - 0.5 * (4.5 + 4.7)


def test_stops_at_a_red_signal_it_can_stop_for(straight_world):
    world = straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 14.0))
    world = replace(world, route=RouteContext(("e",), distance_to_stop_m=40.0))
    ref = FrenetPlanner(TrajectoryConfig(horizon_s=10.0)).plan(world, Maneuver.KEEP_LANE)
    assert ref.speed_mps[-1] < 0.5 and ref.x[-1] < 40.0 + 0.1


def test_a_line_too_close_to_stop_for_is_passed_something_in_the_way_is_braked_for_at_any_cost(straight_world):
    # 14 m/s, 10 m ahead: 9.8 m/s^2 to stop, beyond the 4 m/s^2 a stop line may ask (an amber light: drive on);
    # for a truck crossing into the ego's way the planner brakes as hard as it can
    world = straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 14.0))
    planner = FrenetPlanner(TrajectoryConfig(horizon_s=3.0))
    line = planner.plan(replace(world, route=RouteContext(("e",), distance_to_stop_m=10.0)), Maneuver.KEEP_LANE)
    assert line.speed_mps[10] > 13.0
    obstacle = planner.plan(replace(world, route=RouteContext(("e",), distance_to_obstacle_m=10.0)), Maneuver.KEEP_LANE)
    assert obstacle.speed_mps[10] < 14.0 - 0.9 * TrajectoryConfig().max_decel_mps2 * 1.0


def test_slows_down_before_a_tight_turn():
    road = SyntheticRoad.turn(12.0, speed_limit_mps=14.0)
    lanes = road.geometry(-25.0, 0.0)
    ego = EgoState(-25.0, 0.0, 0.0, 14.0, s=lanes.ego_lane.ego_s)
    ref = FrenetPlanner().plan(WorldModel(0.0, ego, (), lanes, RouteContext(("e",))), Maneuver.KEEP_LANE)
    assert ref.speed_mps[-1] < ref.speed_mps[0] - 1.0
    assert ref.speed_mps[-1] ** 2 * (1 / 12) < 2.0 + 2 * 2.0 * 25.0  # heading for the curve speed


def test_a_tight_turn_is_met_at_its_curve_speed_braking_no_harder_than_comfortably():
    """Random town 3,042,057: the IDM eased towards the falling curve limit, the reference reached a turn at 10 m/s
    (15 m/s^2 of lateral acceleration there), and the MPC braked at 5 m/s^2 just short of it. Driven along its own
    plans from 120 m out at 14 m/s, the ego now reaches a 12-m turn near its curve speed, braking about as comfortably as
    the IDM means to (2 m/s^2) all the way."""
    road, config = SyntheticRoad.turn(12.0, straight_m=150.0, speed_limit_mps=14.0), TrajectoryConfig()
    planner, s, speed, t, decels = FrenetPlanner(config), 30.0, 14.0, 0.0, []
    while s < 150.0 + 5.0:  # 5 m into the turn
        x, y, yaw = (float(v[0]) for v in road.lanes[0].pose_at(np.array([s])))
        lanes = road.geometry(x, y)
        ego = EgoState(x, y, yaw, speed, s=lanes.ego_lane.ego_s)
        ref = planner.plan(WorldModel(t, ego, (), lanes, RouteContext(("e",))), Maneuver.KEEP_LANE)
        next_speed = float(ref.speed_mps[1])
        decels.append((speed - next_speed) / config.dt_s)
        s, speed, t = s + 0.5 * (speed + next_speed) * config.dt_s, next_speed, t + config.dt_s
    assert speed ** 2 / 12.0 <= 1.15 * config.max_lat_accel_mps2  # 1.34 times it before
    assert max(decels) <= 1.25 * config.idm.comfort_decel_mps2  # 3.1 m/s^2 before


def double_left_turn(outer_turns: bool = True) -> SyntheticRoad:
    """Two lanes east along y = -/+ LANE_WIDTH_M / 2 to x = 0, both turning left about (0, 12) into lanes north (the
    right one, outer, goes straight on instead unless ``outer_turns``)."""
    phi = np.linspace(0.0, math.pi / 2, 40)
    lanes = []
    for index, y in enumerate((-LANE_WIDTH_M / 2, LANE_WIDTH_M / 2)):
        radius = 12.0 - y
        arc = np.stack([radius * np.sin(phi), 12.0 - radius * np.cos(phi)], axis=1)
        turn = np.vstack([[[-200.0, y]], arc, [arc[-1] + [0.0, 100.0]]])
        xy = turn if outer_turns or index == 1 else np.array([[-200.0, y], [5.0, y]])
        lanes.append(LanePath.of_polyline(f"lane_{index}", xy, LANE_WIDTH_M, 13.9, index))
    return SyntheticRoad(tuple(lanes))


def world_before_double_left_turn(truck_x: float, truck_speed_mps: float, truck_length_m: float = 12.0,
                                  outer_turns: bool = True) -> WorldModel:
    """The ego (4.7 m) in the inner lane at 5 m/s, its front 20 m short of the turn; a vehicle in the outer lane."""
    road, ego_x, y = double_left_turn(outer_turns), -22.35, LANE_WIDTH_M / 2
    lanes = road.geometry(ego_x, y)
    ego = EgoState(ego_x, y, 0.0, 5.0, lane_id="lane_1", lane_index=1, s=lanes.ego_lane.ego_s, d=0.0)
    exit_lane = LanePath.of_polyline("north", np.array([[12.0 - y, 12.0], [12.0 - y, 112.0]]), LANE_WIDTH_M, 13.9)
    junction = JunctionAhead(20.0, "G", math.pi / 2 * (12.0 - y), exit_lane=exit_lane, turn_rad=math.pi / 2)
    truck = Track(7, np.array([truck_x, -y, truck_speed_mps, 0.0]), np.eye(4) * 0.01, length_m=truck_length_m,
                  width_m=2.5, heading_rad=0.0)
    tracks = assign_lanes([truck], lanes, lanes.ego_lane.ego_s, 0.8)
    return WorldModel(0.0, ego, tracks, lanes, RouteContext(("e",), junction=junction), ego_length_m=4.7)


def test_near_a_double_turn_a_truck_in_the_outer_lane_is_followed_or_let_by_at_the_line_not_driven_beside():
    """Random towns 3,045,015 and 3,045,093: a 12-m truck passing in the outer lane of a triple left turn swept into
    the ego's lane in the turn (its body along the chord of its arc cuts 1.4 m inside it)."""
    config = TrajectoryConfig()
    ahead = world_before_double_left_turn(-2.0, 5.0)  # its rear 12 m past the ego's front
    assert [n.track.track_id for n in long_vehicles_turning_beside(ahead, 0, config)[0]] == [7]
    assert long_vehicles_turning_beside(world_before_double_left_turn(-21.0, 6.0), 0, config) == ([], "passing")
    closing = world_before_double_left_turn(-40.0, 10.0)  # 9.3 m behind, closing at 5 m/s
    assert long_vehicles_turning_beside(closing, 0, config) == ([], "closing")
    assert long_vehicles_turning_beside(world_before_double_left_turn(-21.0, 6.0, 4.5), 0, config) == ([], None)
    straight_on = world_before_double_left_turn(-21.0, 6.0, outer_turns=False)
    assert long_vehicles_turning_beside(straight_on, 0, config) == ([], None)
    free = world_before_double_left_turn(-300.0, 0.0)
    waits = FrenetPlanner(config).plan(closing, Maneuver.KEEP_LANE)
    goes = FrenetPlanner(config).plan(free, Maneuver.KEEP_LANE)
    assert waits.speed_mps[-1] < goes.speed_mps[-1] - 2.0  # it heads for a stop at the line


def test_a_truck_turning_from_the_outer_lane_into_another_exit_by_a_way_touching_the_egos_is_let_by_too():
    """fsm 3,055,144 on town 181: a 12-m truck in the outer lane, whose lane leaves the ego's route, turned into a
    sharper exit than the ego's on the same green by a way whose bodies may touch the ego's (no rule between the two
    in the net), set off beside the ego and swept it from the side."""
    config = TrajectoryConfig()
    other_exit = world_before_double_left_turn(-21.0, 6.0, outer_turns=False)
    assert long_vehicles_turning_beside(other_exit, 0, config) == ([], None)
    junction = other_exit.route.junction
    touching = FoePath(other_exit.lanes.paths[-1], 200.0, 210.0, 8.0, math.nan, link=("lane_0", ":j_4_0"))
    with_way = replace(other_exit, route=replace(other_exit.route, junction=replace(junction, foes=(touching,))))
    assert long_vehicles_turning_beside(with_way, 0, config) == ([], "passing")
    crossing = replace(touching, angle_rad=math.pi / 2)  # a way whose centre line crosses the ego's: the gap's
    with_crossing = replace(other_exit, route=replace(other_exit.route, junction=replace(junction, foes=(crossing,))))
    assert long_vehicles_turning_beside(with_crossing, 0, config) == ([], None)


def test_a_replanned_lane_change_starts_from_how_the_ego_moves_not_from_the_old_plan(straight_world):
    # The seed-88000 merge case, on straight lanes: a slow ego returning right is told to stay in the lane it is
    # in; it still heads left from the first change. The new reference must carry on left, not swing right first.
    planner = FrenetPlanner()
    planner.plan(straight_world(EgoState(0.0, LANE_WIDTH_M, -0.1, 5.0)), Maneuver.CHANGE_RIGHT)
    ego = EgoState(1.0, LANE_WIDTH_M - 1.6, 0.45, 1.0)  # 1.6 m right of lane 1's centre, heading 26 degrees left
    reference = planner.plan(straight_world(ego, t=0.1), Maneuver.KEEP_LANE)
    assert np.all(np.diff(reference.y) >= -1e-9)  # never to the right
    assert reference.yaw[0] > 0.0


def test_a_lane_change_the_ego_fell_behind_is_replanned_from_where_it_stands(straight_world):
    """Random 3,033,013: braked to a stop mid-change, the ego stood 1.5 m short of a lateral plan that had ended; the
    reference ran along the lane's centre beside it, and steering for it at a standstill ran the ego off the road.
    The plan starts again from the ego, and its clock runs by distance when slow: standing, it waits."""
    planner = FrenetPlanner()
    planner.plan(straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 10.0)), Maneuver.CHANGE_LEFT)
    ego = EgoState(30.0, 2 * LANE_WIDTH_M - 1.5, 0.0, 0.0)  # across, in the target lane, 1.5 m short of its centre
    for t in (4.0, 6.0):  # the old plan over; then 2 s standing
        reference = planner.plan(straight_world(ego, t=t), Maneuver.KEEP_LANE)
        assert reference.y[0] == pytest.approx(ego.y, abs=0.05)
        # on towards the centre no more steeply than a change at walking pace (3 s over 9 m)
        assert np.max(np.abs(np.diff(reference.y) / np.diff(reference.x))) < 0.35
    assert reference.y[-1] > ego.y


def test_an_abort_at_walking_pace_comes_back_no_sharper_than_the_curvature_limit(straight_world):
    """Random town 3,043,050: aborted 1.3 m across while braking to 2.7 m/s, the ego came back on a 1-s plan that the
    clock, running by distance, spread over 3 m; the reference swung 1 rad off the lane and the ego left the road on
    the other side. The return may now stray a little further out rather than come back sharper than it can steer."""
    planner = FrenetPlanner()
    planner.plan(straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 5.0)), Maneuver.CHANGE_LEFT)
    ego = EgoState(10.0, LANE_WIDTH_M + 1.45, 0.17, 3.0)  # 1.45 m towards the target lane, still moving out
    reference = planner.plan(straight_world(ego, t=2.0), Maneuver.KEEP_LANE)
    assert np.all(np.abs(reference.curvature) < planner.config.max_curvature_1pm)  # never clipped to the limit
    assert np.max(np.abs(reference.yaw)) < 0.35  # the 1-s return: 0.91 rad
    assert reference.y[-1] < ego.y and np.max(reference.y) < ego.y + 0.3


def test_an_abort_at_town_speed_comes_back_within_its_lateral_acceleration(straight_world):
    """Random town 3,047,127: aborted at 6 m/s 1.4 m across and moving out, the ego came back on a return that asked
    for 7 m/s^2 (the curvature limit at that speed); turned hard and unwound at its rate limit, the wheel swung the
    ego 0.3 rad past its lane's heading, and the next change ran it off the road."""
    def peak_lat_accel_mps2(config: TrajectoryConfig) -> float:
        planner = FrenetPlanner(config)
        planner.plan(straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 6.0)), Maneuver.CHANGE_LEFT)
        ego = EgoState(20.0, LANE_WIDTH_M + 1.37, 0.17, 6.1)
        reference = planner.plan(straight_world(ego, t=2.0), Maneuver.KEEP_LANE)
        return float(np.max(np.abs(reference.curvature * reference.speed_mps ** 2)))
    assert peak_lat_accel_mps2(TrajectoryConfig()) <= 3.0 * 1.05  # the profile's discretisation
    assert peak_lat_accel_mps2(TrajectoryConfig(abort_max_lat_accel_mps2=math.inf)) > 5.0


def on_ramp_world(ramp_end_x, track_x, track_speed, dead_end=True):
    """The ego in lane 1 at x = 0 and 22 m/s; a car in lane 0 (ending at ``ramp_end_x``: with no way on, or turning
    off the route) ahead of it."""
    road = SyntheticRoad.straight(lane_count=3, length_m=2000.0)
    ramp = road.lanes[0]
    keep = ramp.xy[:, 0] < ramp_end_x
    xy = np.vstack([ramp.xy[keep], [[ramp_end_x, 0.0]]])
    ending = LanePath.of_polyline(ramp.lane_id, xy, ramp.width_m, ramp.speed_limit_mps, ramp.lane_index)
    road = SyntheticRoad((replace(ending, dead_end=dead_end), *road.lanes[1:]))
    lanes = road.geometry(0.0, LANE_WIDTH_M)
    path = lanes.ego_lane
    ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 22.0, lane_id=path.lane_id, lane_index=1, s=path.ego_s, d=path.ego_d)
    tracks = assign_lanes([track_at(0, track_x, 0.0, track_speed)], lanes, path.ego_s, 1.0)
    return WorldModel(0.0, ego, tracks, lanes, RouteContext(("e",)))


def test_a_slower_car_that_must_merge_from_an_ending_lane_ahead_is_slowed_for():
    planner = FrenetPlanner(TrajectoryConfig(horizon_s=4.0))
    must_merge = planner.plan(on_ramp_world(ramp_end_x=60.0, track_x=25.0, track_speed=12.0), Maneuver.KEEP_LANE)
    assert must_merge.speed_mps[-1] < 20.0  # it lets the car in
    # its lane runs on for long, or it is behind or alongside, or its lane turns off the route (a turn lane)
    for ramp_end_x, track_x, dead_end in ((600.0, 25.0, True), (60.0, -30.0, True), (40.0, 2.0, True),
                                          (60.0, 25.0, False)):
        free = FrenetPlanner(TrajectoryConfig(horizon_s=4.0)).plan(on_ramp_world(ramp_end_x, track_x, 12.0, dead_end),
                                                                   Maneuver.KEEP_LANE)
        assert free.speed_mps[-1] >= 21.9


def test_a_car_in_the_next_lane_that_a_straddling_ego_overlaps_is_a_leader(straight_world):
    """The ego's body over the lane line (a change begun, or given up) is in both lanes: a standing car in the other
    lane ahead stops it; the same car beside a centred ego does not (town, fsm, seed 6115: hit from behind)."""
    def plan(ego_y: float):
        ego = EgoState(0.0, ego_y, 0.0, 12.0)
        world = straight_world(ego)
        car = track_at(0, 30.0, 2 * LANE_WIDTH_M, 0.0)
        tracks = assign_lanes([car], world.lanes, world.lanes.ego_lane.ego_s, 1.0)
        world = straight_world(ego, tracks)
        return world, FrenetPlanner(TrajectoryConfig(horizon_s=8.0)).plan(world, Maneuver.KEEP_LANE)

    straddling, ref = plan(LANE_WIDTH_M + 1.7)
    assert straddling.neighbours(0)[0] is None and straddling.leader_in_path() is not None  # the lane's own is clear
    assert ref.speed_mps[-1] < 0.5 and ref.x[-1] < 30.0 - 0.5 * (4.5 + 4.7)
    centred, ref = plan(LANE_WIDTH_M)
    assert centred.leader_in_path() is None and ref.speed_mps[-1] > 11.0


def test_a_change_brakes_for_a_body_reaching_into_its_target_lane_from_the_lane_beyond(straight_world):
    """Random town 3,054,105: a 12-m truck stopping halfway through a change away from the ego's target lane, its
    centre in the lane beyond, its rear 1 m into the target, was no leader until the ego's own body reached it."""
    def change_left(track_y: float):
        ego = EgoState(0.0, 0.0, 0.0, 9.0)
        world = straight_world(ego)
        truck = Track(0, np.array([30.0, track_y, 1.0, 0.0]), np.zeros((4, 4)), length_m=12.0, width_m=2.5,
                      heading_rad=0.0)
        world = straight_world(ego, assign_lanes([truck], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
        return world, FrenetPlanner(TrajectoryConfig(horizon_s=8.0)).plan(world, Maneuver.CHANGE_LEFT)

    reaching_in, ref = change_left(1.5 * LANE_WIDTH_M + 0.25)  # its right side 1 m over the line
    assert reaching_in.neighbours(1)[0] is None and reaching_in.leader_in_path() is None  # by centre, and the ego's body
    assert reaching_in.leader_in_path(toward_d=LANE_WIDTH_M).track.track_id == 0
    assert ref.x[-1] < 30.0 + 8.0 * 1.0 - 0.5 * (12.0 + 4.7) and ref.speed_mps[-1] < 1.5  # behind it, at its speed
    centred, ref = change_left(2 * LANE_WIDTH_M)  # in its own lane: passed
    assert centred.leader_in_path(toward_d=LANE_WIDTH_M) is None and ref.speed_mps[-1] > 8.9


def test_a_body_reaching_into_the_egos_way_beyond_a_leader_that_slips_past_it_is_braked_for(straight_world):
    """Round 21's fault soak, dqn 3,061,060 on town 211: a 12-m truck standing at an angle, its centre in the lane
    beside, lay across the ego's way beyond the car ahead, which turned off past it; only the nearest body in the
    way was braked for, and the truck 9.4 m short (with weak brakes: hit at 2.5 m/s)."""
    def plan(truck_heading_rad: float, truck_y: float = 2 * LANE_WIDTH_M):
        ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 11.0)
        world = straight_world(ego)
        leader = track_at(0, 15.0, LANE_WIDTH_M, 11.5)
        truck = Track(1, np.array([40.0, truck_y, 0.0, 0.0]), np.zeros((4, 4)), length_m=12.0, width_m=2.5,
                      heading_rad=truck_heading_rad)
        world = straight_world(ego, assign_lanes([leader, truck], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
        return world, FrenetPlanner(TrajectoryConfig(horizon_s=8.0)).plan(world, Maneuver.KEEP_LANE)

    across, ref = plan(0.75 * math.pi)
    assert across.leader_in_path().track.track_id == 0
    assert [n.track.track_id for n in across.leaders_in_path()] == [0, 1]
    assert ref.speed_mps[-1] < 0.5 and ref.x[-1] < 40.0 - 0.5 * 4.7  # short of the truck's body across the lane
    along, ref = plan(0.0)  # lying along its own lane: out of the way
    assert [n.track.track_id for n in along.leaders_in_path()] == [0] and ref.speed_mps[-1] > 10.0
    in_lane, _ = plan(0.0, LANE_WIDTH_M)  # in the ego's lane: the leader's to stop for, and followed
    assert [n.track.track_id for n in in_lane.leaders_in_path()] == [0]


def test_on_a_road_limited_to_urban_speeds_the_ego_pulls_away_as_briskly_as_a_queue_discharges():
    """The urban car-following (1.0 s headway, 2.0 m/s^2) below 60 km/h; the highway's (1.5 s, 1.5 m/s^2) above."""
    def start_accel(speed_limit_mps: float) -> float:
        lanes = SyntheticRoad.straight(speed_limit_mps=speed_limit_mps).geometry(0.0, LANE_WIDTH_M)
        path = lanes.ego_lane
        ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 0.0, 0.0, 0.0, path.lane_id, lanes.lane_index, path.ego_s, path.ego_d)
        ref = FrenetPlanner().plan(WorldModel(0.0, ego, (), lanes, RouteContext(("e",))), Maneuver.KEEP_LANE)
        return float(ref.speed_mps[1] - ref.speed_mps[0]) / 0.1

    config = TrajectoryConfig()
    assert start_accel(13.89) == pytest.approx(config.urban_idm.max_accel_mps2, rel=0.01)
    assert start_accel(33.3) == pytest.approx(config.idm.max_accel_mps2, rel=0.01)


def test_a_car_ahead_signalling_into_the_lane_the_ego_changes_to_from_the_lane_beyond_gets_room(straight_world):
    """Changing right from lane 2, a truck in lane 0 2.5 m ahead of the ego's front signalling left into lane 1 is
    braked for; not signalling, signalling away, or alongside (its rear behind the ego's front) it is not, nor when
    the ego keeps its lane (highway-exit random 3,040,103: both moved into lane 1, the truck cut in, the ego hit it)."""
    def plan(indicator: int, truck_x: float, maneuver=Maneuver.CHANGE_RIGHT):
        ego = EgoState(0.0, 2 * LANE_WIDTH_M, 0.0, 20.0)
        world = straight_world(ego)
        truck = replace(track_at(0, truck_x, 0.0, 18.0), length_m=12.0, width_m=2.5, indicator=indicator)
        world = straight_world(ego, assign_lanes([truck], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
        return FrenetPlanner(TrajectoryConfig(horizon_s=4.0)).plan(world, maneuver).speed_mps[-1]

    ahead_x = 2.35 + 2.5 + 6.0
    assert plan(LEFT, ahead_x) < 16.0
    assert min(plan(0, ahead_x), plan(RIGHT, ahead_x), plan(LEFT, 4.0), plan(LEFT, ahead_x, Maneuver.KEEP_LANE)) > 20.0


def test_a_car_standing_beside_ahead_signalling_into_the_egos_lane_gets_room(straight_world):
    """In lane 1 at 13 m/s, a car standing 40 m ahead in lane 2 signalling right, into the ego's lane, is braked for,
    3 m short of its rear; signalling away, not signalling, rolling at 8 m/s, less than 3 m clear of the ego's front,
    with its rear past a junction ahead, or the ego inside a junction, it is not (random town fsm 3,052,021: one
    standing at its lane's end turned into the ego's lane 15 m ahead of it)."""
    def plan(indicator: int, x: float = 40.0, speed: float = 0.0, junction_m: float | None = None,
             lane_id: str | None = None, horizon_s: float = 4.0):
        ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 13.0)
        world = straight_world(ego)
        waiting = replace(track_at(0, x, 2 * LANE_WIDTH_M, speed), indicator=indicator)
        world = straight_world(ego, assign_lanes([waiting], world.lanes, world.lanes.ego_lane.ego_s, 1.0))
        if junction_m is not None:
            world = replace(world, route=replace(world.route, junction=JunctionAhead(junction_m, "M", 20.0, ())))
        if lane_id is not None:
            world = replace(world, ego=replace(world.ego, lane_id=lane_id))
        return FrenetPlanner(TrajectoryConfig(horizon_s=horizon_s)).plan(world, Maneuver.KEEP_LANE)

    assert plan(RIGHT).speed_mps[-1] < 6.0
    stopped = plan(RIGHT, horizon_s=12.0)
    assert stopped.speed_mps[-1] < 0.5 and stopped.x[-1] < 40.0 - 0.5 * (4.5 + 4.7) - 3.0
    assert plan(RIGHT, junction_m=60.0).speed_mps[-1] < 6.0
    passed = (plan(LEFT), plan(0), plan(RIGHT, speed=8.0), plan(RIGHT, x=7.0), plan(RIGHT, junction_m=20.0),
              plan(RIGHT, lane_id=":j_0_0"))
    assert min(p.speed_mps[-1] for p in passed) > 12.5
