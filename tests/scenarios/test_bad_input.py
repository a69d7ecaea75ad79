"""Every bad input gives a clear error naming the file or value, and leaves no SUMO running."""

import os
import subprocess

import libsumo
import pytest

from hierarchy.run.episode import RunConfig, run_episode
from scenarios.errors import ScenarioError, SumoStartError
from scenarios.scenario import SCENARIO_DIR, load_scenario
from scenarios.world import SumoWorld, WorldConfig

HIGHWAY_NET = SCENARIO_DIR / "highway" / "highway.net.xml"


def no_sumo_left():
    """Neither libsumo nor a SUMO child of this test process is left running (other test workers may run their own)."""
    assert not libsumo.simulation.isLoaded()
    assert subprocess.run(["pgrep", "-x", "-P", str(os.getpid()), "sumo"], capture_output=True).returncode == 1


def write_scenario(tmp_path, text):
    path = tmp_path / "mine.toml"
    path.write_text(text)
    return path


def test_missing_net_file_is_named(tmp_path):
    path = write_scenario(tmp_path, 'net_file = "nowhere.net.xml"\nego_route = ["a"]\n'
                                    'flows = [{origin = "a", destination = "a"}]\n')
    with pytest.raises(ScenarioError, match=r"net file not found: .*nowhere\.net\.xml"):
        run_episode(RunConfig(scenario=str(path)))
    no_sumo_left()


def test_net_file_that_is_not_xml_is_named(tmp_path):
    (tmp_path / "broken.net.xml").write_text("<net><edge id='a'>\n")
    path = write_scenario(tmp_path, 'net_file = "broken.net.xml"\nego_route = ["a"]\n'
                                    'flows = [{origin = "a", destination = "a"}]\n')
    with pytest.raises(ScenarioError, match=r"broken\.net\.xml is not valid XML"):
        run_episode(RunConfig(scenario=str(path)))
    no_sumo_left()


def test_unknown_key_in_scenario_file_is_named(tmp_path):
    path = write_scenario(tmp_path, f'net_file = "{HIGHWAY_NET}"\ndensity = 100\n')
    with pytest.raises(ScenarioError, match=r"unknown key\(s\) \['density'\]"):
        load_scenario(path)


def test_route_file_with_wrong_root_is_named(tmp_path):
    (tmp_path / "r.rou.xml").write_text("<additional/>")
    scenario = load_scenario("highway", route_files=(tmp_path / "r.rou.xml",), flows=())
    with pytest.raises(ScenarioError, match=r"r\.rou\.xml has root <additional>, expected <routes>"):
        SumoWorld(scenario, ("main_in",), seed=0)


def test_edge_not_in_net_is_named():
    scenario = load_scenario("highway", ego_route=("main_in", "bogus"))
    with pytest.raises(ScenarioError, match=r"edge 'bogus' is not in net .*highway\.net\.xml"):
        SumoWorld(scenario, scenario.ego_route, seed=0)
    no_sumo_left()


def test_route_that_is_not_connected_is_named():
    scenario = load_scenario("highway", ego_route=("main_in", "main_mid"))
    with pytest.raises(ScenarioError, match="not connected: no connection from edge 'main_in' to 'main_mid'"):
        SumoWorld(scenario, scenario.ego_route, seed=0)


def test_unreachable_destination_is_named(tmp_path):
    with pytest.raises(ScenarioError, match="no route from edge 'main_out' to edge 'main_in'"):
        run_episode(RunConfig(scenario=str(_toml_with(tmp_path, ego_origin="main_out", ego_destination="main_in"))))
    no_sumo_left()


def _toml_with(tmp, **fields):
    body = f'net_file = "{HIGHWAY_NET}"\nflows = [{{origin = "main_in", destination = "main_out"}}]\n'
    body += "".join(f'{k} = "{v}"\n' for k, v in fields.items())
    path = tmp / "s.toml"
    path.write_text(body)
    return path


def test_negative_density_is_rejected_before_sumo_runs():
    with pytest.raises(ScenarioError, match="density must be a finite number >= 0 veh/h/lane, got -1"):
        RunConfig(density_veh_h_lane=-1.0)
    no_sumo_left()


def test_sumo_binary_that_cannot_start_is_named():
    scenario = load_scenario("highway")
    world = SumoWorld(scenario, ("main_in", "merge"), seed=0, config=WorldConfig(sumo_binary="/opt/no/such/sumo"))
    with pytest.raises(SumoStartError, match="/opt/no/such/sumo does not exist or is not executable"):
        world.start()
    no_sumo_left()


def test_route_file_that_sumo_rejects_is_reported_with_sumo_s_message(tmp_path):
    routes = tmp_path / "mine.rou.xml"
    routes.write_text('<routes><route id="r" edges="main_in nowhere"/><vehicle id="x" route="r" depart="0"/></routes>')
    scenario = load_scenario("highway", route_files=(routes,), flows=())
    with pytest.raises(SumoStartError, match="(?s)SUMO could not load scenario 'highway'.*nowhere"):
        with SumoWorld(scenario, ("main_in",), seed=0) as world:
            world.start()
    no_sumo_left()


def test_ego_depart_lane_that_does_not_exist_is_named():
    scenario = load_scenario("highway", ego_depart_lane=5)
    with pytest.raises(ScenarioError, match="ego_depart_lane 5 does not exist on edge 'main_in'"):
        SumoWorld(scenario, ("main_in",), seed=0)


def test_ego_depart_speed_above_the_lane_s_limit_is_named_before_sumo_starts():
    scenario = load_scenario("highway", ego_depart_speed_mps=45.0)
    with pytest.raises(ScenarioError, match=r"ego_depart_speed_mps 45.0 exceeds the speed limit \d+\.\d+ m/s of lane "
                                            r"'main_in_1'"):
        SumoWorld(scenario, ("main_in",), seed=0)
    no_sumo_left()


def test_gui_without_a_display_fails_at_once_and_says_so(monkeypatch):
    import time

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    start = time.monotonic()
    with pytest.raises(SumoStartError, match="--gui needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set"):
        run_episode(RunConfig(world=WorldConfig(gui=True)))
    assert time.monotonic() - start < 5.0
    no_sumo_left()


@pytest.mark.parametrize("seed", [-1, 2 ** 31, 3_000_000_000, 1.5])
def test_seed_sumo_cannot_take_is_named_before_sumo_starts(seed):
    with pytest.raises(ValueError, match=rf"seed must be an integer in \[0, 2147483647\].*got {seed!r}"):
        RunConfig(seed=seed)
    scenario = load_scenario("highway")
    with pytest.raises(ValueError, match="seed must be an integer"):
        SumoWorld(scenario, scenario.ego_route, seed=seed)
    no_sumo_left()
