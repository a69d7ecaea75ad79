"""A scenario from an OpenStreetMap extract: netconvert with SUMO's OSM typemap, random-trip traffic, a ``.toml``.

``import_osm("map.osm", "out/")`` writes ``out/<name>.net.xml`` and ``out/<name>.toml``
(``scenarios.net_scenario``: random-trip traffic, the ego from the fringe to a random exit).
Nothing is left in ``out`` when an error stops the import.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from scenarios.binaries import sumo_binary, sumo_home
from scenarios.errors import ScenarioError
from scenarios.net_scenario import install, scenario_toml
from scenarios.road import parse_xml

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
        toml = scenario_toml(net_file, name, density_veh_h_lane, duration_s,
                             f"drivestack import-osm from {osm_file.name}")
        return install(net_file, toml, out_dir, name)
