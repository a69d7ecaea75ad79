"""Right of way read from small crafted nets in real SUMO: who yields to whom, and the gap acceptance on top of it.

Each net is one four-arm junction with 120-m arms, built here with netconvert: a priority junction
(major east-west road), a right-before-left one, and a signal whose left turns are permissive. The
ego rides its lane towards the junction until it is 30 m short of it; then the junction the world
reports is checked, and tracks staged on the foes' paths are handed to the gap acceptance.
"""

import math
import subprocess
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.types import LEFT, RIGHT, SensorCoverage, Track
from perception.sensor import DEFAULT_FIELDS_OF_VIEW
from planners.right_of_way import GapAcceptance, conflict_reach_m, conflict_zone, give_way, reason_to_wait
from planners.unseen_traffic import EgoView, UnseenTraffic
from scenarios.binaries import sumo_binary
from scenarios.scenario import Scenario
from scenarios.world import SumoWorld, lane_following_pose

NODES = {"c": (0, 0), "w": (-120, 0), "e": (120, 0), "n": (0, 120), "s": (0, -120)}


def build_net(folder, junction_type: str, lanes: int = 1):
    typed = f' type="{junction_type}"'
    nodes = "".join(f'<node id="{k}" x="{x}" y="{y}"{typed if k == "c" else ""}/>' for k, (x, y) in NODES.items())
    edges = ""
    for arm in "wens":
        major = arm in "we"
        attributes = f'numLanes="{lanes}" speed="13.89" priority="{3 if major else 1}"'
        edges += f'<edge id="{arm}_in" from="{arm}" to="c" {attributes}/>'
        edges += f'<edge id="{arm}_out" from="c" to="{arm}" {attributes}/>'
    (folder / "x.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / "x.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = folder / f"{junction_type}.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(folder / "x.nod.xml"), "-e", str(folder / "x.edg.xml"),
                    "-o", str(net), "--no-turnarounds", "true", "--no-warnings", "true"], check=True,
                   capture_output=True)
    (folder / "none.rou.xml").write_text("<routes/>")
    return net


def junction_seen_on(net, route: tuple[str, ...], depart_lane: int = 0):
    """The JunctionAhead the world reports once the ego is 30 m short of the junction."""
    return approach(net, route, depart_lane)[0]


def approach(net, route: tuple[str, ...], depart_lane: int = 0, short_m: float = 30.0):
    """The JunctionAhead the world reports once the ego is ``short_m`` short of the junction, and its pose there."""
    scenario = Scenario("crafted", net, route_files=(net.parent / "none.rou.xml",), ego_route=route,
                        ego_depart_lane=depart_lane, ego_depart_pos_m=10.0, ego_depart_speed_mps=10.0, warmup_s=0.0)
    with SumoWorld(scenario, route, seed=1) as world:
        world.start()
        for _ in range(200):
            junction = world.route_context().junction
            if junction is not None and junction.distance_m <= short_m:
                return junction, world.ego_pose
            world.step(lane_following_pose(world, 10.0))
    raise AssertionError(f"the ego never came within {short_m} m of the junction")


def car_on(foe, s_m: float, speed_mps: float) -> Track:
    """A track on a foe's path at arc length ``s_m``, driving along it."""
    x, y, heading = (float(v[0]) for v in foe.path.pose_at(np.array([s_m])))
    velocity = speed_mps * np.array([math.cos(heading), math.sin(heading)])
    return Track(1, np.array([x, y, *velocity]), np.eye(4) * 0.04, lane_index=None)


def foe_from(junction, approach: str):
    return next(f for f in junction.foes if f.path.lane_ids[0].startswith(approach) and f.yields_to_it)


@pytest.fixture(scope="module")
def nets(tmp_path_factory):
    folder = tmp_path_factory.mktemp("right_of_way")
    return {kind: build_net(folder, kind) for kind in ("priority", "right_before_left")} | \
        {"traffic_light": build_net(folder, "traffic_light", lanes=2)}


def test_the_minor_road_yields_to_the_major_one_and_not_the_other_way(nets):
    minor = junction_seen_on(nets["priority"], ("s_in", "n_out"))
    assert minor.link_state == "m" and minor.gives_way
    assert {f.path.lane_ids[0].rsplit("_", 1)[0] for f in minor.foes if f.yields_to_it} == {"w_in", "e_in"}
    major = junction_seen_on(nets["priority"], ("w_in", "e_out"))
    assert major.link_state == "M" and not major.gives_way
    # the ego at 10 m/s clears the conflict in about 3.3 s: a car on the major road 3 s from it makes the ego
    # wait, one 7 s away does not
    from_west = foe_from(minor, "w_in")
    assert reason_to_wait(minor, (car_on(from_west, from_west.conflict_s - 3.0 * 13.9, 13.9),), 10.0, 4.7) \
        == "foe_approaching"
    assert reason_to_wait(minor, (car_on(from_west, from_west.conflict_s - 7.0 * 13.9, 13.9),), 10.0, 4.7) is None
    # the major-road ego does not wait for the minor road while its car can still stop at its line (at 4 m/s^2)
    from_south = next(f for f in major.foes if f.path.lane_ids[0].startswith("s_in"))
    assert reason_to_wait(major, (car_on(from_south, from_south.conflict_s - 20.0, 8.0),), 8.0, 4.7) is None


def test_the_ways_through_that_meet_the_egos_nowhere_run_on_along_their_exit_lanes(nets):
    straight_on = junction_seen_on(nets["priority"], ("w_in", "e_out"))
    ends = {(way.lane_ids[0], way.lane_ids[-1]) for way in straight_on.ways_apart}
    # the oncoming straight way and right turn and the right turn from the north pass clear of the ego's way east
    assert ends == {("e_in_0", "w_out_0"), ("e_in_0", "n_out_0"), ("n_in_0", "w_out_0")}
    foes = {(f.path.lane_ids[0], f.link[1]) for f in straight_on.foes}
    assert not any((way.lane_ids[0], way.lane_ids[1]) in foes for way in straight_on.ways_apart)
    assert all(way.length_m > 120.0 + 100.0 for way in straight_on.ways_apart)  # approach, junction, exit lane


def test_a_trucks_body_turning_into_the_road_beside_the_ego_widens_the_conflict_to_the_egos_line(nets):
    """The major road's left turn into the road the minor-road ego comes from: the two centre lines cross 6.9 m past
    the ego's line, but a 12-m truck of the traffic, laid along the chord of its turn, sweeps over the line, and the
    ego's creep for view must stop short of where bodies can touch, not of where centre lines cross (random town
    priority-15, random policy 3,022,088: a truck turning there hit the creeping ego 3.6 m past its line)."""
    minor = junction_seen_on(nets["priority"], ("s_in", "n_out"))
    config = GapAcceptance()
    into_the_egos_road = next(f for f in minor.foes if f.path.lane_ids[0].startswith("e_in")
                              and abs(f.path.segment_headings()[-1] + math.pi / 2) < 0.3)
    centre_lines_m = into_the_egos_road.ego_conflict_s - conflict_reach_m(into_the_egos_road.angle_rad, config)
    assert centre_lines_m > 3.0 and conflict_zone(into_the_egos_road, config).ego_start_m <= 0.5
    everything_unseen = tuple(f.entry_s - 10.0 for f in minor.foes)
    wait = give_way(replace(minor, distance_m=1.0), (), 0.0, 4.7, config, unseen=everything_unseen)  # at the line
    assert wait.reason == "view_blocked" and wait.stop_m <= 1.0 + 0.5


def test_inside_a_junction_entered_with_priority_the_world_still_gives_the_junction(nets):
    """So that what stands in the ego's path through it is checked (town soak 3,004,086); it asks no yielding."""
    scenario = Scenario("crafted", nets["priority"], route_files=(nets["priority"].parent / "none.rou.xml",),
                        ego_route=("w_in", "e_out"), ego_depart_lane=0, ego_depart_pos_m=90.0, ego_depart_speed_mps=10.0,
                        warmup_s=0.0)
    with SumoWorld(scenario, scenario.ego_route, seed=1) as world:
        world.start()
        while not world.ego_lane_id.startswith(":"):
            world.step(lane_following_pose(world, 10.0))
        inside = world.route_context().junction
    assert inside is not None and inside.distance_m < 0.0 and not inside.gives_way and inside.area_xy is not None
    assert give_way(inside, (), 10.0, 4.7) is None


def test_on_the_minor_road_the_ego_needs_to_see_far_enough_along_the_major_one(nets):
    """With the front corner radars the major road is in view far enough 20 m short of the line at 10 m/s; without
    them (front and side cones only: what the sensor had before) a car may come unseen and the ego waits."""
    minor, pose = approach(nets["priority"], ("s_in", "n_out"), short_m=20.0)
    config = GapAcceptance()
    zone_s = tuple(conflict_zone(f, config).start_s for f in minor.foes)
    view_of = {}
    for name, cones in (("default", DEFAULT_FIELDS_OF_VIEW),
                        ("no corner radars", tuple(f for f in DEFAULT_FIELDS_OF_VIEW if "corner" not in f.name))):
        unseen = UnseenTraffic()
        unseen.update(minor, zone_s, (), EgoView(SensorCoverage(cones), np.array([pose.x, pose.y]), pose.yaw), 0.0)
        view_of[name] = tuple(unseen.nearest_s(i) for i in range(len(minor.foes)))
    assert reason_to_wait(minor, (), 10.0, 4.7, config, unseen=view_of["default"]) is None
    assert reason_to_wait(minor, (), 10.0, 4.7, config, unseen=view_of["no corner radars"]) == "view_blocked"


def test_right_before_left_yields_to_the_right_only(nets):
    from_south = junction_seen_on(nets["right_before_left"], ("s_in", "n_out"))  # heading north: east is its right
    assert from_south.link_state == "=" and from_south.gives_way
    # (by the net's rule, among the connections whose paths cross the ego's; where only the bodies may touch, a
    # left turn from the west into the ego's road beside it, the ego giving way yields to any)
    yielded = {f.path.lane_ids[0].rsplit("_", 1)[0] for f in from_south.foes
               if f.yields_to_it and not math.isnan(f.angle_rad)}
    assert "e_in" in yielded and "w_in" not in yielded
    right = foe_from(from_south, "e_in")
    assert reason_to_wait(from_south, (car_on(right, right.conflict_s - 25.0, 10.0),), 10.0, 4.7) == "foe_approaching"
    left = next(f for f in from_south.foes if f.path.lane_ids[0].startswith("w_in"))
    assert reason_to_wait(from_south, (car_on(left, left.conflict_s - 25.0, 10.0),), 10.0, 4.7) is None


def test_a_permissive_left_yields_to_oncoming_traffic_and_may_wait_inside(nets):
    left = junction_seen_on(nets["traffic_light"], ("w_in", "n_out"), depart_lane=1)
    assert left.link_state == "g" and left.gives_way
    oncoming = foe_from(left, "e_in")
    assert 0.0 < oncoming.ego_conflict_s < left.crossing_m and oncoming.angle_rad > 0.5  # crossed, not merged
    assert left.wait_at_m > 0.0 and left.wait_lane.startswith(":c")  # SUMO's internal junction: a waiting point
    close = car_on(oncoming, oncoming.conflict_s - 3.0 * 13.9, 13.9)
    wait = give_way(left, (close,), 10.0, 4.7)  # approaching at 10 m/s: it would be there as the car passes
    assert wait.reason == "foe_approaching"
    assert wait.stop_m == pytest.approx(left.distance_m + left.wait_at_m)  # nothing in its way up to that point
    straight = junction_seen_on(nets["traffic_light"], ("w_in", "e_out"))
    assert straight.link_state == "G" and reason_to_wait(straight, (close,), 8.0, 4.7) is None
    # a car on the oncoming left lane signalling left turns away (to s_out), one on the right lane signalling right
    # too (to n_out's right lane, beside the ego's): neither signal there can mean a lane change
    away = {f.link[0]: f.indicators_away for f in left.foes if f.link[0].startswith("e_in")}
    assert away == {"e_in_0": {RIGHT}, "e_in_1": {LEFT}}


def test_the_ego_does_not_enter_a_junction_whose_exit_is_blocked(nets):
    major = junction_seen_on(nets["priority"], ("w_in", "e_out"))
    x, y, heading = (float(v[0]) for v in major.exit_lane.pose_at(np.array([4.0])))
    queued = Track(2, np.array([x, y, 0.0, 0.0]), np.eye(4) * 0.04)  # standing 4 m into the exit lane
    assert reason_to_wait(major, (queued,), 8.0, 4.7) == "exit_blocked"
    wait = give_way(major, (queued,), 8.0, 4.7)
    assert wait.stop_m == pytest.approx(major.distance_m)  # at the stop line, not inside


def test_an_all_way_stop_asks_for_a_full_stop_right_before_left_does_not(nets, tmp_path):
    from hierarchy.supervisor import FULL_STOP_LINK_STATES

    all_way = junction_seen_on(build_net(tmp_path, "allway_stop"), ("s_in", "n_out"))
    assert all_way.link_state == "w" and all_way.link_state in FULL_STOP_LINK_STATES
    assert junction_seen_on(nets["right_before_left"], ("s_in", "n_out")).link_state not in FULL_STOP_LINK_STATES



def test_a_car_moving_off_ahead_in_the_egos_own_lane_is_a_leader_not_a_foe(nets):
    left, pose = approach(nets["traffic_light"], ("w_in", "n_out"), depart_lane=1)
    assert all(f.link[0] != "w_in_1" for f in left.foes)  # not its straight-on connection out of the same lane
    ahead_x = pose.x + left.distance_m + 4.0  # the ego heads east: 4 m past its stop line, on its way in
    leader = Track(3, np.array([ahead_x, pose.y, 1.0, 0.0]), np.eye(4) * 0.04, lane_index=None, heading_rad=0.0)
    assert reason_to_wait(left, (leader,), 0.0, 4.7) is None  # moving off from the waiting point: the IDM follows it
