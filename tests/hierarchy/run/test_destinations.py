"""Random destinations: an exit of the net reachable from the origin, drawn from the run seed."""

import pytest

from hierarchy.run.assembly import plan_ego_route
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import load_scenario


@pytest.fixture(scope="module")
def intersection():
    scenario = load_scenario("intersection").with_options(ego_destination="random", ego_route=())
    return scenario, Road(scenario.net_file)


def test_a_random_destination_follows_the_seed_and_covers_every_exit(intersection):
    scenario, road = intersection
    routes = {seed: plan_ego_route(scenario, road, seed=seed) for seed in range(40)}
    assert routes[7] == plan_ego_route(scenario, road, seed=7)
    assert {r[-1] for r in routes.values()} == {"north_out", "east_out", "south_out"}  # every way out, never back
    assert all(r[0] == "west_in" for r in routes.values())


def test_an_origin_with_no_way_out_is_named(intersection):
    scenario, road = intersection
    with pytest.raises(ScenarioError, match="no exit of the net can be reached from edge 'north_out'"):
        plan_ego_route(scenario.with_options(ego_origin="north_out"), road, seed=1)
