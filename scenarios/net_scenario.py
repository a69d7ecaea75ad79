"""A ready ``.toml`` scenario for a SUMO net of one's own: random-trip traffic, the ego from the fringe to a random exit.

Shared by ``drivestack import-osm`` (``scenarios.osm``) and ``drivestack generate-net``
(``scenarios.random_net``): the ego starts on the entry edge from which the most exits can be
reached and drives to a random destination drawn per episode from the run seed; reached by the turns the ego can
drive (``Road.drivable`` at ``DEFAULT_CAR_TURN_CURVATURE_1PM``, the default car's).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from scenarios.errors import ScenarioError
from scenarios.road import Road

DEFAULT_CAR_TURN_CURVATURE_1PM = 0.2  # controllers.vehicle.VehicleParams().drivable_turn_curvature_1pm (a test holds it)


def _reachable_exits(road: Road, edge) -> int:
    """How many edges without onward connections (the net's exits) can be reached from ``edge`` by drivable turns."""
    seen, todo, exits = {edge}, [edge], 0
    while todo:
        onward = [e for e, connections in todo.pop().getOutgoing().items()
                  if e not in seen and any(road.drivable(c) for c in connections)]
        for e in onward:
            seen.add(e)
            todo.append(e)
            exits += not e.getOutgoing()
    return exits


def ego_origin(road: Road) -> str:
    """The passenger edge entering the net at its fringe from which the most exits can be reached (then the longest)."""
    entries = [e for e in road.net.getEdges(withInternal=False)
               if not e.getIncoming() and e.getOutgoing() and e.allows("passenger")]
    if not entries:
        raise ScenarioError(f"net {road.net_file} has no edge entering it from its fringe for the ego to start on")
    return max(entries, key=lambda e: (_reachable_exits(road, e), e.getLength(), e.getID())).getID()


def scenario_toml(net_file: Path, name: str, density_veh_h_lane: float, duration_s: float, built_by: str) -> str:
    """The ``.toml`` text of a random-trip scenario on the net ``net_file`` (named ``<name>.net.xml`` beside it)."""
    road = Road(net_file, max_turn_curvature_1pm=DEFAULT_CAR_TURN_CURVATURE_1PM)
    origin = ego_origin(road)
    first = road.net.getEdge(origin)
    return "\n".join([
        f"# built by {built_by}",
        f'name = "{name}"',
        f'net_file = "{name}.net.xml"',
        "random_trips = true",
        f"density_veh_h_lane = {density_veh_h_lane}",
        f'ego_origin = "{origin}"',
        'ego_destination = "random"',
        "ego_depart_lane = 0",
        f"ego_depart_pos_m = {min(20.0, first.getLength() / 2):.1f}",
        f"ego_depart_speed_mps = {min(8.0, first.getSpeed()):.1f}",
        "warmup_s = 60.0",
        f"duration_s = {duration_s}",
        "",
    ])


def install(net_file: Path, toml_text: str, out_dir: Path, name: str) -> Path:
    """Move a built net and write its ``.toml`` into ``out_dir`` (the net first: a ``.toml`` never names a missing
    net); returns the ``.toml``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    shutil.move(str(net_file), out_dir / f"{name}.net.xml")
    toml = out_dir / f"{name}.toml"
    toml.write_text(toml_text)
    return toml
