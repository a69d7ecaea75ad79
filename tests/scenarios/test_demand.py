from collections import Counter

import numpy as np
import pytest

from scenarios.demand import trip_rows, write_demand
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import load_scenario


@pytest.fixture(scope="module")
def setup():
    scenario = load_scenario("highway", density_veh_h_lane=1200.0)
    return scenario, Road(scenario.net_file)


def test_arrival_count_follows_density_times_lanes(setup):
    scenario, road = setup
    rows = trip_rows(scenario, road, seed=0, end_s=3600.0)
    per_origin = Counter(r[2] for r in rows)
    for origin, lanes in (("main_in", 3), ("onramp", 1)):
        expected = 1200.0 * lanes
        assert abs(per_origin[origin] - expected) < 4 * np.sqrt(expected)


def test_mix_of_vehicle_types_and_destinations(setup):
    scenario, road = setup
    rows = trip_rows(scenario, road, seed=1, end_s=3600.0)
    types = Counter(r[1] for r in rows)
    assert set(types) == {"car_krauss", "car_idm", "truck"}
    assert 0.15 < types["truck"] / len(rows) < 0.25
    exits = Counter(r[3] for r in rows if r[2] == "main_in")
    assert 0.1 < exits["offramp"] / sum(exits.values()) < 0.2


def test_same_seed_same_demand_other_seed_other_demand(setup, tmp_path):
    scenario, road = setup
    files = [write_demand(scenario, road, seed, 300.0, tmp_path / f"{i}.rou.xml", 4.7, 1.85).read_text()
             for i, seed in enumerate((5, 5, 6))]
    assert files[0] == files[1]
    assert files[0] != files[2]


def test_departures_are_sorted(setup):
    scenario, road = setup
    times = [r[0] for r in trip_rows(scenario, road, seed=2, end_s=600.0)]
    assert times == sorted(times)


def test_negative_density_is_named(setup):
    with pytest.raises(ScenarioError, match="scenario 'highway': density must be a finite number >= 0 veh/h/lane, got -5"):
        load_scenario("highway", density_veh_h_lane=-5.0)
