"""drivestack import-osm on a small OSM extract written here: a net, random-trip traffic and a .toml that drives."""

import pytest

from hierarchy.cli import main
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from scenarios.errors import ScenarioError
from scenarios.osm import import_osm
from scenarios.road import Road
from scenarios.scenario import load_scenario

# Main Street (primary, two lanes) from west to east with a signal at node 2; two residential streets across it.
SMALL_TOWN = """<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="drivestack-tests">
  <node id="1" lat="52.5000" lon="13.3960" version="1"/>
  <node id="2" lat="52.5000" lon="13.4000" version="1"><tag k="highway" v="traffic_signals"/></node>
  <node id="3" lat="52.5000" lon="13.4040" version="1"/>
  <node id="4" lat="52.5000" lon="13.4080" version="1"/>
  <node id="5" lat="52.5020" lon="13.4000" version="1"/>
  <node id="6" lat="52.4980" lon="13.4000" version="1"/>
  <node id="7" lat="52.5020" lon="13.4040" version="1"/>
  <node id="8" lat="52.4980" lon="13.4040" version="1"/>
  <way id="10" version="1"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/>
    <tag k="highway" v="primary"/><tag k="lanes" v="2"/><tag k="name" v="Main Street"/></way>
  <way id="11" version="1"><nd ref="5"/><nd ref="2"/><nd ref="6"/><tag k="highway" v="residential"/></way>
  <way id="12" version="1"><nd ref="7"/><nd ref="3"/><nd ref="8"/><tag k="highway" v="residential"/></way>
</osm>
"""


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    folder = tmp_path_factory.mktemp("osm")
    (folder / "small.osm").write_text(SMALL_TOWN)
    assert main(["import-osm", str(folder / "small.osm"), "--out", str(folder / "out"), "--density", "80",
                 "--urban"]) == 0
    return folder / "out" / "small.toml"


def test_main_street_is_a_50_kmh_road_with_urban_speeds_and_a_100_kmh_one_without(imported, tmp_path):
    (tmp_path / "small.osm").write_text(SMALL_TOWN)
    rural = import_osm(tmp_path / "small.osm", tmp_path / "rural")
    for toml, speed_mps in ((imported, 13.89), (rural, 27.78)):
        main_street = Road(toml.parent / "small.net.xml").net.getEdge("10#1")
        assert main_street.getSpeed() == pytest.approx(speed_mps, abs=0.01)


def test_the_import_builds_a_net_with_the_signal_and_the_priority_junction(imported):
    road = Road(imported.parent / "small.net.xml")
    kinds = {j.getID(): j.getType() for j in road.net.getNodes()}
    assert kinds["2"] == "traffic_light" and kinds["3"] == "priority"
    scenario = load_scenario(imported)
    assert scenario.random_trips and scenario.density_veh_h_lane == 80.0 and scenario.ego_destination == "random"
    assert road.net.getEdge(scenario.ego_origin).getFromNode().getType() == "dead_end"


def test_the_imported_scenario_drives_in_real_sumo_to_random_destinations(imported):
    ends = set()
    for seed in (1, 2):
        result = run_episode(RunConfig(scenario=str(imported), policy="fsm", seed=seed))
        assert result.collisions == () and result.outcome == "goal"
        assert result.metrics["distance_km"] > 0.3
        ends.add(result.trace.lane_ids[-1].rsplit("_", 1)[0])
    assert len(ends) == 2  # two seeds, two destinations


def test_a_missing_or_non_osm_file_is_named_and_nothing_is_written(tmp_path):
    with pytest.raises(ScenarioError, match="OSM file not found: .*nowhere.osm"):
        import_osm(tmp_path / "nowhere.osm", tmp_path / "out")
    html = tmp_path / "page.osm"
    html.write_text("<html><body>not a map</body></html>")
    with pytest.raises(ScenarioError, match=f"OSM file {html} has root <html>, expected <osm>"):
        import_osm(html, tmp_path / "out")
    empty = tmp_path / "empty.osm"
    empty.write_text('<osm version="0.6"><node id="1" lat="52.5" lon="13.4"/></osm>')
    with pytest.raises(ScenarioError, match="has no <way>"):
        import_osm(empty, tmp_path / "out")
    assert not (tmp_path / "out").exists()
