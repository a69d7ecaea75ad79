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


@pytest.mark.parametrize("name", ["highway", "intersection"])
def test_routes_equal_sumos_own_router_on_every_pair_of_edges(name):
    import itertools

    import libsumo

    from scenarios.binaries import sumo_binary

    path = SCENARIO_DIR / name / f"{name}.net.xml"
    net = sumolib.net.readNet(str(path))
    planners = (ShortestPathRoutePlanner(), ShortestPathRoutePlanner("astar"))
    libsumo.start([str(sumo_binary("sumo")), "-n", str(path), "--no-step-log", "true", "--no-warnings", "true"])
    try:
        routed = 0
        for start, goal in itertools.permutations([e.getID() for e in net.getEdges(withInternal=False)], 2):
            sumo = tuple(libsumo.simulation.findRoute(start, goal).edges)
            for planner in planners:
                try:
                    ours = planner.route(net, start, goal).edges
                except RouteNotFoundError:
                    ours = ()
                assert ours == sumo, (planner.algorithm, start, goal)
            routed += bool(sumo)
        assert routed >= 12
    finally:
        libsumo.close()


def test_lanes_closed_to_cars_are_not_routed_through(tmp_path):
    import xml.etree.ElementTree as ET

    tree = ET.parse(SCENARIO_DIR / "highway" / "highway.net.xml")
    for lane in tree.getroot().iter("lane"):
        if lane.get("id", "").startswith("onramp_"):
            lane.set("disallow", "passenger")
    closed = tmp_path / "closed.net.xml"
    tree.write(closed)
    net = sumolib.net.readNet(str(closed))
    with pytest.raises(RouteNotFoundError, match="'onramp' is not in the net"):
        ShortestPathRoutePlanner().route(net, "onramp", "main_out")
    assert ShortestPathRoutePlanner().route(net, "main_in", "main_out").edges[0] == "main_in"


def test_an_unknown_routing_algorithm_is_named():
    with pytest.raises(ValueError, match="unknown routing algorithm 'bfs'"):
        ShortestPathRoutePlanner("bfs")


@pytest.fixture(scope="module")
def highway_net_with_junctions():
    return sumolib.net.readNet(str(SCENARIO_DIR / "highway" / "highway.net.xml"), withInternal=True)


def test_from_a_lane_the_route_goes_where_its_connections_lead(highway_net_with_junctions):
    net, planner = highway_net_with_junctions, ShortestPathRoutePlanner()
    assert planner.route_from_lane(net, "diverge_0", ["offramp", "main_out"]).edges == ("diverge", "offramp")
    assert planner.route_from_lane(net, "diverge_2", ["offramp", "main_out"]).edges == ("diverge", "main_out")
    with pytest.raises(RouteNotFoundError, match="no route from lane 'diverge_2'"):
        planner.route_from_lane(net, "diverge_2", ["offramp"])  # too late to change over
    # with lane changes allowed the lane graph finds the edge graph's route
    assert planner.route_from_lane(net, "main_in_0", ["offramp"], change_first=True).edges == \
        planner.route(net, "main_in", "offramp").edges


def test_the_lane_graph_follows_the_nets_connections_and_neighbours(highway_net_with_junctions):
    from planners.route import LANE_CHANGE_S, lane_graph

    net = highway_net_with_junctions
    graph = lane_graph(net)
    assert set(graph.nodes) == {lane.getID() for e in net.getEdges(withInternal=False) for lane in e.getLanes()}
    for lane_id in graph.nodes:
        follows = {v for _, v, kind in graph.out_edges(lane_id, data="kind") if kind == "follow"}
        assert follows == {c.getToLane().getID() for c in net.getLane(lane_id).getOutgoing()}
        for _, v, arc in graph.out_edges(lane_id, data=True):
            if arc["kind"] == "change":
                assert arc["weight"] == LANE_CHANGE_S
                assert abs(net.getLane(v).getIndex() - net.getLane(lane_id).getIndex()) == 1
            else:  # at least the lane entered, at its speed limit
                assert arc["weight"] >= net.getLane(v).getLength() / net.getLane(v).getSpeed() - 1e-9


def test_a_turn_sharper_than_the_ego_can_drive_is_off_its_routes(tmp_path):
    """netgenerate's random town with its defaults has right turns of 135 degrees on a 4-m radius (SUMO's drivers
    follow the lane; the ego, turning 4.8 m at full lock, swung into the oncoming lane and hit a car waiting there:
    random net soak)."""
    from controllers.vehicle import VehicleParams
    from planners.route import edge_graph, lane_graph
    from scenarios.errors import ScenarioError
    from scenarios.random_net import RandomNetConfig, generate_random_net
    from scenarios.road import Road

    toml = generate_random_net(tmp_path, RandomNetConfig(seed=7, min_angle_deg=45.0, junction_radius_m=4.0))
    limit = VehicleParams().drivable_turn_curvature_1pm
    road = Road(tmp_path / f"{toml.stem}.net.xml", max_turn_curvature_1pm=limit)
    sharp = next(c for c in road.net.getEdge("-22").getOutgoing()[road.net.getEdge("102")])
    assert road.turn_curvature_1pm(sharp) > 0.2 > limit and not road.drivable(sharp)
    assert edge_graph(road.net).has_edge("-22", "102") and not edge_graph(road.net, max_turn_curvature_1pm=limit) \
        .has_edge("-22", "102")
    assert not lane_graph(road.net, max_turn_curvature_1pm=limit).has_edge("-22_0", "102_0")
    with pytest.raises(ScenarioError, match="the turn from edge '-22' to '102' .* is sharper than the ego can drive "
                                            r"\(a radius of 2\.5 m"):
        road.check_route(("-22", "102"))
    route = ShortestPathRoutePlanner(max_turn_curvature_1pm=limit).route(road.net, "-22", "102").edges
    assert len(route) > 2  # around, by turns it can drive
    road.check_route(route)


@pytest.mark.parametrize("name", ["town", "intersection", "highway"])
def test_the_shipped_nets_have_no_turn_the_ego_cannot_drive(name):
    """So the ego's routes there are SUMO's findRoute routes (above) with the vehicle's limit too."""
    from controllers.vehicle import VehicleParams
    from planners.route import edge_graph, lane_graph

    net = sumolib.net.readNet(str(SCENARIO_DIR / name / f"{name}.net.xml"), withInternal=True)
    limit = VehicleParams().drivable_turn_curvature_1pm
    assert set(edge_graph(net, max_turn_curvature_1pm=limit).edges) == set(edge_graph(net).edges)
    assert set(lane_graph(net, max_turn_curvature_1pm=limit).edges) == set(lane_graph(net).edges)
