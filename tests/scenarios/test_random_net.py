"""drivestack generate-net: a random town from netgenerate, of the junction kinds asked, that the stack drives."""

from collections import Counter

import pytest

from hierarchy.cli import main
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from scenarios.errors import ScenarioError
from scenarios.random_net import RandomNetConfig, generate_random_net
from scenarios.road import Road
from scenarios.scenario import load_scenario


def _junction_kinds(toml) -> Counter:
    return Counter(node.getType() for node in Road(toml.parent / f"{toml.stem}.net.xml").net.getNodes())


def test_mixed_junctions_are_signals_and_priority_ones_and_the_seed_fixes_the_net(tmp_path):
    assert main(["generate-net", "--out", str(tmp_path / "a"), "--seed", "7"]) == 0
    first = tmp_path / "a" / "random-mixed-7.toml"
    kinds = _junction_kinds(first)
    assert kinds["traffic_light"] >= 3 and kinds["priority"] >= 3, kinds
    again = generate_random_net(tmp_path / "b", RandomNetConfig(seed=7))
    other = generate_random_net(tmp_path / "c", RandomNetConfig(seed=8))
    shapes = [sorted((e.getID(), e.getShape()) for e in Road(t.parent / f"{t.stem}.net.xml").net.getEdges())
              for t in (first, again, other)]
    assert shapes[0] == shapes[1] and shapes[0] != shapes[2]
    scenario = load_scenario(first)
    assert scenario.random_trips and scenario.ego_destination == "random"


def test_one_junction_kind_throughout(tmp_path):
    kinds = _junction_kinds(generate_random_net(tmp_path, RandomNetConfig(seed=3, junctions="right_before_left")))
    assert set(kinds) == {"right_before_left", "dead_end"}, kinds


def test_a_bad_setting_is_named_and_nothing_is_written(tmp_path):
    with pytest.raises(ScenarioError, match="unknown kind 'roundabout'"):
        RandomNetConfig(junctions="roundabout")
    with pytest.raises(ScenarioError, match="min_edge_m <= max_edge_m"):
        generate_random_net(tmp_path / "out", RandomNetConfig(min_edge_m=300.0, max_edge_m=100.0))
    assert not (tmp_path / "out").exists()


def test_the_stack_drives_a_random_town_to_its_destination(tmp_path):
    toml = generate_random_net(tmp_path, RandomNetConfig(seed=7))
    result = run_episode(RunConfig(scenario=str(toml), policy="fsm", seed=5))
    assert result.outcome == "goal" and result.collisions == ()
    assert result.metrics["red_light_violations"] == 0


def test_the_ego_starts_where_exits_can_be_reached_by_the_turns_it_can_drive(tmp_path):
    """Town 21 of the random-town soak: the fringe edge with the most exits by any turn reached none by the turns the
    ego can drive, and all 24 of its episodes stopped before SUMO started."""
    from controllers.vehicle import VehicleParams
    from hierarchy.run.assembly import plan_ego_route
    from scenarios.net_scenario import DEFAULT_CAR_TURN_CURVATURE_1PM

    assert DEFAULT_CAR_TURN_CURVATURE_1PM == pytest.approx(VehicleParams().drivable_turn_curvature_1pm, abs=1e-3)
    toml = generate_random_net(tmp_path, RandomNetConfig(seed=21))
    scenario = load_scenario(toml)
    road = Road(tmp_path / f"{toml.stem}.net.xml", max_turn_curvature_1pm=DEFAULT_CAR_TURN_CURVATURE_1PM)
    assert len(plan_ego_route(scenario, road, seed=1)) >= 2
