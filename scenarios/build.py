"""Build the shipped scenarios: netconvert the plain-XML sources, write a sample demand and .sumocfg.

Run ``python -m scenarios.build`` after editing a source file; the built files are committed.
"""

from __future__ import annotations

import argparse
import subprocess
from pathlib import Path

from scenarios.binaries import sumo_binary
from scenarios.demand import write_demand
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import SCENARIO_DIR, load_scenario

NETS = ("highway", "intersection", "town")
SOURCE_KINDS = (("nod", "--node-files"), ("edg", "--edge-files"), ("con", "--connection-files"),
                ("tll", "--tllogic-files"))
SAMPLE_SEED = 0
SAMPLE_DURATION_S = 600.0


def netconvert(name: str, out_dir: Path) -> Path:
    """Run netconvert on the sources of ``name``; returns the built net file."""
    src = SCENARIO_DIR / name
    net_file = out_dir / f"{name}.net.xml"
    cmd = [str(sumo_binary("netconvert"))]
    for kind, option in SOURCE_KINDS:
        path = src / f"{name}.{kind}.xml"
        if path.is_file():
            cmd += [option, str(path)]
    cmd += ["--output-file", str(net_file), "--no-turnarounds", "true", "--offset.disable-normalization", "true",
            "--output.street-names", "false", "--no-warnings", "true"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise ScenarioError(f"netconvert failed for scenario '{name}':\n{done.stderr.strip()}")
    return net_file


def write_sample(name: str) -> None:
    """A sample demand and a .sumocfg next to the net, for sumo-gui and as a template."""
    scenario = load_scenario(name)
    road = Road(scenario.net_file)
    routes = write_demand(scenario, road, SAMPLE_SEED, SAMPLE_DURATION_S, SCENARIO_DIR / name / f"{name}.rou.xml")
    (SCENARIO_DIR / name / f"{name}.sumocfg").write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n    <input>\n'
        f'        <net-file value="{name}.net.xml"/>\n        <route-files value="{routes.name}"/>\n'
        '    </input>\n    <time>\n        <step-length value="0.1"/>\n    </time>\n</configuration>\n')


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=None, help="write nets here instead of next to the sources")
    args = parser.parse_args()
    for name in NETS:
        out = args.out or SCENARIO_DIR / name
        out.mkdir(parents=True, exist_ok=True)
        print(f"built {netconvert(name, out)}")
        if args.out is None:
            write_sample(name)


if __name__ == "__main__":
    main()
