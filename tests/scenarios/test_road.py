import numpy as np
import pytest

from scenarios.build import netconvert
from scenarios.road import Road
from scenarios.scenario import SCENARIO_DIR

THROUGH = ("main_in", "merge", "main_mid", "diverge", "main_out")
EXIT = ("main_in", "merge", "main_mid", "diverge", "offramp")


@pytest.fixture(scope="module")
def highway():
    return Road(SCENARIO_DIR / "highway" / "highway.net.xml")


def test_highway_is_three_lanes_and_at_least_3_km(highway):
    assert sum(highway.edge_length(e) for e in THROUGH) >= 3000.0
    assert [highway.lane_count(e) for e in THROUGH] == [3, 4, 3, 4, 3]
    assert highway.lane_count("onramp") == 1 and highway.lane_count("offramp") == 1


def test_exit_route_requires_the_rightmost_lane_before_the_diverge(highway):
    lanes = highway.route_lanes(EXIT)
    assert lanes.best == tuple(frozenset({i}) for i in (0, 1, 0, 0, 0))
    # only the deceleration lane (lane 0 of "diverge") leads to the off-ramp without a change
    assert lanes.reaches_goal[3] == (True, False, False, False)
    assert not any(lanes.reaches_goal[2])


def test_through_route_leaves_the_acceleration_lane(highway):
    lanes = highway.route_lanes(THROUGH)
    assert lanes.best[1] == frozenset({1, 2, 3})
    assert lanes.continuation_m[1][0] == pytest.approx(highway.net.getLane("merge_0").getLength())


def test_lane_path_is_continuous_through_junctions(highway):
    path = highway.lane_path("main_in_1", THROUGH, 0)
    assert path.lane_ids[:3] == ("main_in_1", ":m1_1_1", "merge_2")
    steps = np.linalg.norm(np.diff(path.xy, axis=0), axis=1)
    assert steps.max() < 1100 and np.all(steps > 0)
    assert path.length_m > 1000 + 300


def test_only_a_lane_with_no_way_on_is_a_dead_end(highway):
    assert highway.lane_path("merge_0", THROUGH, 1).dead_end  # the acceleration lane
    assert not highway.lane_path("diverge_0", THROUGH, 3).dead_end  # turns off to the off-ramp
    assert not highway.lane_path("diverge_1", THROUGH, 3).dead_end  # runs on
    assert not highway.lane_path("main_out_0", THROUGH, 4).dead_end  # the route's end


def test_projection_is_signed_left_positive(highway):
    path = highway.lane_path("main_in_1", THROUGH, 0)
    y = path.xy[0, 1]
    s, d = path.project(np.array([[500.0, y + 1.0], [500.0, y - 2.0]]))
    assert s == pytest.approx([500.0, 500.0])
    assert d == pytest.approx([1.0, -2.0])


def test_internal_lane_maps_to_its_incoming_lane(highway):
    assert highway.base_lane(":m1_1_1") == "main_in_1"
    assert highway.base_lane("merge_2") == "merge_2"


@pytest.mark.parametrize("name", ["highway", "intersection"])
def test_committed_net_matches_its_sources(tmp_path, name):
    built = Road(netconvert(name, tmp_path))
    shipped = Road(SCENARIO_DIR / name / f"{name}.net.xml")

    def signature(road):
        lanes = {(ln.getID(), round(ln.getLength(), 2)) for e in road.net.getEdges() for ln in e.getLanes()}
        conns = {(c.getFromLane().getID(), c.getToLane().getID()) for e in road.net.getEdges()
                 for ln in e.getLanes() for c in ln.getOutgoing()}
        return lanes, conns

    assert signature(built) == signature(shipped), f"run: python -m scenarios.build ({name} is out of date)"
