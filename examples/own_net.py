"""A SUMO net of one's own, from plain XML to an evaluated scenario: a two-lane road with a lane drop and a junction.

    .venv/bin/python examples/own_net.py --out runs/own_net

Writes nodes and edges, builds the net with netconvert (from the eclipse-sumo package), writes a
scenario file, and drives the FSM and the shipped DQN through it on the same seeds.
"""

import argparse
import subprocess
from pathlib import Path

from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import evaluate
from scenarios.binaries import sumo_binary

NODES = """<nodes>
    <node id="west" x="0" y="0"/> <node id="mid" x="800" y="0" type="priority"/>
    <node id="east" x="1400" y="0"/> <node id="north" x="800" y="500"/>
</nodes>"""
EDGES = """<edges>
    <edge id="approach" from="west" to="mid" numLanes="2" speed="25"/>
    <edge id="onward" from="mid" to="east" numLanes="1" speed="25"/>
    <edge id="branch" from="mid" to="north" numLanes="1" speed="14"/>
</edges>"""
SCENARIO = """net_file = "own.net.xml"
ego_origin = "approach"
ego_destination = "onward"
ego_depart_speed_mps = 15.0
duration_s = 120.0
warmup_s = 20.0
density_veh_h_lane = 400
flows = [{ origin = "approach", destination = "onward", share = 0.7 },
         { origin = "approach", destination = "branch", share = 0.3 }]
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("runs/own_net"))
    parser.add_argument("--episodes", type=int, default=3)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "own.nod.xml").write_text(NODES)
    (args.out / "own.edg.xml").write_text(EDGES)
    subprocess.run([str(sumo_binary("netconvert")), "-n", "own.nod.xml", "-e", "own.edg.xml", "-o", "own.net.xml",
                    "--no-warnings"], cwd=args.out, check=True, capture_output=True)
    scenario = args.out / "own.toml"
    scenario.write_text(SCENARIO)
    report = evaluate(RunConfig(scenario=str(scenario), seed=0), ["fsm", "dqn"], args.episodes, workers=2,
                      progress=False)
    for name, metrics in report["policies"].items():
        print(f"{name}: {metrics['goal_reached_rate']:.0%} reached the end, {metrics['mean_speed_mps']:.1f} m/s, "
              f"{metrics['collisions_at_fault']} at fault, {metrics['lane_changes_per_km']:.1f} lane changes/km")


if __name__ == "__main__":
    main()
