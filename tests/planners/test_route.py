import pytest
import sumolib

from planners.route import RouteNotFoundError, ShortestPathRoutePlanner
from scenarios.scenario import SCENARIO_DIR


@pytest.fixture(scope="module")
def highway_net():
    return sumolib.net.readNet(str(SCENARIO_DIR / "highway" / "highway.net.xml"))


@pytest.fixture(scope="module")
def intersection_net():
    return sumolib.net.readNet(str(SCENARIO_DIR / "intersection" / "intersection.net.xml"))


def test_highway_exit_route_passes_the_merge_and_leaves_by_the_off_ramp(highway_net):
    route = ShortestPathRoutePlanner().route(highway_net, "main_in", "offramp")
    assert route.edges == ("main_in", "merge", "main_mid", "diverge", "offramp")
    assert route.length_m == pytest.approx(sum(highway_net.getEdge(e).getLength() for e in route.edges))


def test_left_turn_at_the_intersection(intersection_net):
    assert ShortestPathRoutePlanner().route(intersection_net, "west_in", "north_out").edges == ("west_in", "north_out")


def test_no_route_against_the_direction_of_travel(highway_net):
    with pytest.raises(RouteNotFoundError, match="no route from edge 'main_out' to edge 'main_in'"):
        ShortestPathRoutePlanner().route(highway_net, "main_out", "main_in")


def test_unknown_edge_is_named(highway_net):
    with pytest.raises(RouteNotFoundError, match="'nowhere'"):
        ShortestPathRoutePlanner().route(highway_net, "main_in", "nowhere")
