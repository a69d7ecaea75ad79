"""Assembling an episode from a RunConfig: injected layers reach the Stack (no SUMO is started here)."""

import pytest

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import EpisodeRunner
from hierarchy.supervisor import SupervisorConfig
from hierarchy.types import Route
from scenarios.errors import ScenarioError


class FixedRoute:
    """A route planner of one's own: always the same edges."""

    def __init__(self, *edges):
        self.edges, self.asked = edges, []

    def route(self, net, start, goal):
        self.asked.append((start, goal))
        return Route(self.edges, 0.0)


def test_an_injected_route_planner_plans_the_egos_route():
    straight_on = FixedRoute("west_in", "east_out")
    with EpisodeRunner(RunConfig(scenario="intersection"), route_planner=straight_on) as runner:
        assert runner.route == ("west_in", "east_out") and runner.world.route == runner.route
    assert straight_on.asked == [("west_in", "north_out")]


def test_a_route_that_is_not_connected_is_named_before_sumo_starts():
    with pytest.raises(ScenarioError, match="no connection from edge 'west_in' to 'west_out'"):
        EpisodeRunner(RunConfig(scenario="intersection"), route_planner=FixedRoute("west_in", "west_out"))


def test_the_runs_supervisor_configuration_reaches_the_dqns_mask():
    safety = SupervisorConfig(min_time_to_collision_s=9.0)
    with EpisodeRunner(RunConfig(policy="dqn", safety=safety)) as runner:
        supervisor = runner.stack.supervisor
        assert supervisor.config is safety
        assert runner.policy._allowed == supervisor.allowed  # the mask is this run's supervisor's


def test_a_scenario_path_may_be_a_path_object_and_anything_else_is_named():
    from pathlib import Path

    assert RunConfig(scenario=Path("runs/nets/town.toml")).scenario == "runs/nets/town.toml"
    with pytest.raises(ValueError, match="RunConfig.scenario must be a name, a path or a Scenario, got 3"):
        RunConfig(scenario=3)
