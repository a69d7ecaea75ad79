"""Steps per second: bare SUMO, the world with an externally driven ego, and the full skeleton stack.

    python bench/sumo_throughput.py --json runs/bench/sumo_throughput.json

The world runs once more with SUMO's sublane model (``--lateral-resolution 0.8``) to
show what it costs. All of them run the ``highway`` scenario at 1,200 veh/h/lane after the same warm-up,
one after another in this process (libsumo runs one simulation per process).
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, write_figures  # noqa: E402
from hierarchy.run.assembly import plan_ego_route  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.episode import run_episode  # noqa: E402
from scenarios.demand import write_demand  # noqa: E402
from scenarios.road import Road  # noqa: E402
from scenarios.scenario import load_scenario  # noqa: E402
from scenarios.world import SumoWorld, WorldConfig, lane_following_pose  # noqa: E402

DENSITY = 1200.0


def bare_sumo(steps: int, seed: int, warmup_s: float) -> tuple[float, float]:
    """Steps/s of libsumo alone; returns (steps/s, mean vehicles in the net)."""
    import libsumo

    scenario = load_scenario("highway", density_veh_h_lane=DENSITY)
    road = Road(scenario.net_file)
    tmp = Path(tempfile.mkdtemp(prefix="drivestack-bench-"))
    try:
        demand = write_demand(scenario, road, seed, warmup_s + steps * 0.1 + 10, tmp / "d.rou.xml", 4.7, 1.85)
        libsumo.start(["sumo", "-n", str(scenario.net_file), "-r", str(demand), "--step-length", "0.1",
                       "--seed", str(seed), "--no-step-log", "true", "--no-warnings", "true"])
        libsumo.simulationStep(warmup_s)
        vehicles = 0
        start = time.perf_counter()
        for _ in range(steps):
            libsumo.simulationStep()
            vehicles += libsumo.vehicle.getIDCount()
        elapsed = time.perf_counter() - start
    finally:
        libsumo.close()
        shutil.rmtree(tmp, ignore_errors=True)
    return steps / elapsed, vehicles / steps


def world_with_ego(steps: int, seed: int, warmup_s: float, lateral_resolution_m: float = 0.0) -> float:
    """Steps/s of the world: moveToXY from a lane-following pose, subscriptions, ground truth, lanes, outcome."""
    scenario = load_scenario("highway", density_veh_h_lane=DENSITY, warmup_s=warmup_s)
    road = Road(scenario.net_file)
    config = WorldConfig(lateral_resolution_m=lateral_resolution_m)
    with SumoWorld(scenario, plan_ego_route(scenario, road), seed, config=config, road=road) as world:
        speed = world.start().speed_mps
        start = time.perf_counter()
        for _ in range(steps):
            world.step(lane_following_pose(world, speed))
            world.ground_truth()
            world.route_context()
            world.outcome()
        return steps / (time.perf_counter() - start)


def full_stack(steps: int, seed: int, warmup_s: float) -> float:
    """Ticks/s of the whole skeleton stack (keep-lane, oracle perception, pure pursuit), start-up excluded."""
    config = RunConfig(scenario="highway", seed=seed, duration_s=steps * 0.1, density_veh_h_lane=DENSITY)
    result = run_episode(config)
    return len(result.trace.t) / result.loop_wall_s


def main() -> None:
    args = bench_parser(__doc__.splitlines()[0]).parse_args()
    steps, warmup = (50, 10.0) if args.smoke else (1000, 60.0)
    bare, vehicles = bare_sumo(steps, args.seed, warmup)
    world = world_with_ego(steps, args.seed, warmup)
    sublane = world_with_ego(steps, args.seed, warmup, lateral_resolution_m=0.8)
    stack = full_stack(steps, args.seed, warmup)
    write_figures({
        "density_veh_h_lane": DENSITY,
        "steps": steps,
        "mean_vehicles": vehicles,
        "bare_sumo_steps_per_s": bare,
        "world_steps_per_s": world,
        "world_sublane_steps_per_s": sublane,
        "stack_ticks_per_s": stack,
        "world_over_bare": world / bare,
        "stack_over_bare": stack / bare,
        "sublane_over_world": sublane / world,
    }, args.json)


if __name__ == "__main__":
    main()
