"""A scenario from an OpenStreetMap extract: netconvert with SUMO's OSM typemap, random-trip traffic, a ``.toml``.

``import_osm("map.osm", "out/")`` writes ``out/<name>.net.xml`` and ``out/<name>.toml``; the
scenario's traffic comes from SUMO's randomTrips per episode (``random_trips``), its ego
starts on the entry edge from which the most exits can be reached and drives to a random one.
Nothing is left in ``out`` when an error stops the import.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from scenarios.binaries import sumo_binary, sumo_home
from scenarios.errors import ScenarioError
from scenarios.road import Road, parse_xml

NETCONVERT_OSM_OPTIONS = (
    "--geometry.remove", "true", "--ramps.guess", "true", "--junctions.join", "true",
    "--tls.guess-signals", "true", "--tls.discard-simple", "true", "--tls.join", "true",
    "--tls.default-type", "static", "--remove-edges.isolated", "true", "--keep-edges.by-vclass", "passenger",
    "--no-turnarounds", "true", "--offset.disable-normalization", "false", "--output.street-names", "true",
    "--no-warnings", "true",
)


def osm_net(osm_file: Path, net_file: Path, urban: bool = False) -> None:
    """netconvert an OSM file into a SUMO net with SUMO's OSM typemap; ``urban``: with its German urban speeds on top
    (50 km/h on roads without a ``maxspeed`` below motorways; the plain typemap gives a primary road 100 km/h)."""
    names = ("osmNetconvert.typ.xml", "osmNetconvertUrbanDe.typ.xml") if urban else ("osmNetconvert.typ.xml",)
    typemaps = [sumo_home() / "data" / "typemap" / n for n in names]
    cmd = [str(sumo_binary("netconvert")), "--osm-files", str(osm_file), "--output-file", str(net_file),
           *NETCONVERT_OSM_OPTIONS]
    if all(t.is_file() for t in typemaps):
        cmd += ["--type-files", ",".join(str(t) for t in typemaps)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0 or not net_file.is_file():
        raise ScenarioError(f"netconvert could not build a net from {osm_file}:\n{(done.stderr or done.stdout).strip()}")


def _reachable_exits(edge) -> int:
    """How many edges without onward connections (the net's exits) can be reached from ``edge``."""
    seen, todo, exits = {edge}, [edge], 0
    while todo:
        onward = [e for e in todo.pop().getOutgoing() if e not in seen]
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
    return max(entries, key=lambda e: (_reachable_exits(e), e.getLength(), e.getID())).getID()


def import_osm(osm_file: Path | str, out_dir: Path | str, name: str | None = None,
               density_veh_h_lane: float = 100.0, duration_s: float = 180.0, urban: bool = False) -> Path:
    """Build a scenario from ``osm_file`` into ``out_dir``; returns its ``.toml`` (see the module docstring)."""
    osm_file, out_dir = Path(osm_file), Path(out_dir)
    root = parse_xml(osm_file, "OSM")
    if root.tag != "osm":
        raise ScenarioError(f"OSM file {osm_file} has root <{root.tag}>, expected <osm>")
    if root.find("way") is None:
        raise ScenarioError(f"OSM file {osm_file} has no <way>: no roads to build a net from")
    name = name or osm_file.stem.split(".")[0]
    with tempfile.TemporaryDirectory(prefix="drivestack-osm-") as tmp:
        net_file = Path(tmp) / f"{name}.net.xml"
        osm_net(osm_file, net_file, urban)
        road = Road(net_file)
        origin = ego_origin(road)
        first = road.net.getEdge(origin)
        toml = "\n".join([
            f"# built by drivestack import-osm from {osm_file.name}",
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
        (Path(tmp) / f"{name}.toml").write_text(toml)
        out_dir.mkdir(parents=True, exist_ok=True)
        for built in (net_file, Path(tmp) / f"{name}.toml"):  # the net first: a .toml never names a missing net
            shutil.move(str(built), out_dir / built.name)
    return out_dir / f"{name}.toml"
