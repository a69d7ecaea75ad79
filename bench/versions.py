"""This checkout against an earlier revision: full-stack ticks/s and the world's steps/s, run in turn.

    python bench/versions.py --baseline HEAD~1 --json runs/bench/versions.json [--scenario town --density 100]

The baseline is checked out into a temporary git worktree; each round runs the same episode
(fsm; by default the highway at 1,200 veh/h/lane, 60 s of warm-up, 60 s) and the same world-only loop once in the
baseline and once here, each in a fresh process, so that the machine's drift (its speed moves
within minutes here) falls on both alike. Reported: the medians and their ratios, this over the
baseline (> 1 is faster). Only public calls both revisions have are used.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path[0] = str(Path(__file__).resolve().parents[1])

from tqdm import tqdm  # noqa: E402

from bench.common import bench_parser, write_figures  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MEASURE = """
import json, sys, time
sys.path[0] = {root!r}
from hierarchy.run.assembly import plan_ego_route
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from scenarios.road import Road
from scenarios.scenario import load_scenario
from scenarios.world import SumoWorld, lane_following_pose

result = run_episode(RunConfig(scenario={scenario!r}, policy="fsm", seed={seed}, duration_s={seconds},
                               density_veh_h_lane={density}, warmup_s=60.0))
stack = len(result.trace.t) / result.loop_wall_s
scenario = load_scenario({scenario!r}, density_veh_h_lane={density}, warmup_s=60.0)
road = Road(scenario.net_file)
with SumoWorld(scenario, plan_ego_route(scenario, road), {seed}, road=road) as world:
    speed = world.start().speed_mps
    start = time.perf_counter()
    for _ in range({steps}):
        world.step(lane_following_pose(world, speed))
        world.ground_truth()
        world.route_context()
        world.outcome()
    world_rate = {steps} / (time.perf_counter() - start)
print(json.dumps([stack, world_rate]))
"""


def measure(root: Path, seed: int, seconds: float, scenario: str, density: float) -> tuple[float, float]:
    """(full-stack ticks/s, world steps/s) of the code at ``root``, in a fresh process."""
    code = MEASURE.format(root=str(root), seed=seed, seconds=seconds, steps=int(seconds * 10), scenario=scenario,
                          density=density)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=root, check=True)
    stack, world = json.loads(done.stdout.strip().splitlines()[-1])
    return stack, world


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--baseline", default="HEAD~1", help="the git revision to compare with")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--scenario", default="highway", help="a built-in scenario")
    parser.add_argument("--density", type=float, default=1200.0, help="veh/h/lane")
    args = parser.parse_args()
    seconds, rounds = (3.0, 1) if args.smoke else (60.0, args.rounds)
    revision = subprocess.run(["git", "rev-parse", "--short", args.baseline], cwd=ROOT, capture_output=True,
                              text=True, check=True).stdout.strip()
    with tempfile.TemporaryDirectory(prefix="drivestack-baseline-") as tmp:
        baseline = Path(tmp) / "tree"
        subprocess.run(["git", "worktree", "add", "--detach", str(baseline), revision], cwd=ROOT, check=True,
                       capture_output=True)
        try:
            runs: dict[str, list[tuple[float, float]]] = {"baseline": [], "this": []}
            for _ in tqdm(range(rounds), desc="rounds"):
                runs["baseline"].append(measure(baseline, args.seed, seconds, args.scenario, args.density))
                runs["this"].append(measure(ROOT, args.seed, seconds, args.scenario, args.density))
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(baseline)], cwd=ROOT, capture_output=True)
    medians = {name: [statistics.median(r[k] for r in rows) for k in (0, 1)] for name, rows in runs.items()}
    write_figures({
        "baseline": revision, "rounds": rounds, "scenario": args.scenario, "density_veh_h_lane": args.density,
        "stack_ticks_per_s": {name: m[0] for name, m in medians.items()},
        "world_steps_per_s": {name: m[1] for name, m in medians.items()},
        "stack_this_over_baseline": medians["this"][0] / medians["baseline"][0],
        "world_this_over_baseline": medians["this"][1] / medians["baseline"][1],
    }, args.json)


if __name__ == "__main__":
    main()
