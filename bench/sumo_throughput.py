"""Steps per second: bare SUMO, the world with an externally driven ego, the full stack; and how they grow with traffic.

    python bench/sumo_throughput.py --json runs/bench/sumo_throughput.json --out docs

Bare SUMO runs with the world's own simulation options (``scenarios.world.simulation_options``:
step length, continuous lane changes, collision checks), so the ratios measure only what we add.
The world moves the ego with moveToXY from a lane-following pose and reads its subscriptions,
ground truth, lanes, route and outcome; SUMO alone replaying those poses (moveToXY and the ego's
subscriptions, nothing read in Python) is the ceiling the world can reach; the world once more
with SUMO's sublane model shows what that costs. The full stack is what users run: fsm policy,
sensor model and IMM tracker, supervisor, trajectory planner, OSQP LTV-MPC and the vehicle plant.
All run ``highway`` after the same warm-up, one after another in this process (libsumo runs one
simulation per process), at 1,200 veh/h/lane (60 s of warm-up, 1,000 steps) and, for the scaling
plot (``throughput_scaling.png`` in ``--out``), at densities that put about 40 to 250 vehicles in
the net once it has filled (it holds no more; 150 s, 500 steps each). Each figure is the median of
three rounds run in turn.
Absolute speeds vary about 2x between sessions here: read the ratios.
"""

from __future__ import annotations

import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from tqdm import tqdm  # noqa: E402

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from hierarchy.run.assembly import plan_ego_route  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.episode import run_episode  # noqa: E402
from scenarios.demand import write_demand  # noqa: E402
from scenarios.road import Road  # noqa: E402
from scenarios.scenario import load_scenario  # noqa: E402
from scenarios.world import (  # noqa: E402
    EGO_ID,
    EgoPose,
    SumoWorld,
    WorldConfig,
    along_heading,
    lane_following_pose,
    simulation_options,
    sumo_angle_from_yaw,
)

DENSITY = 1200.0
SCALING_DENSITIES = (300.0, 600.0, 900.0, 1200.0, 1500.0)
SCALING_WARMUP_S = 150.0  # the net filled: about 40 to 250 vehicles over these densities (it holds no more)


def bare_sumo(density: float, steps: int, seed: int, warmup_s: float,
              config: WorldConfig = WorldConfig()) -> tuple[float, float]:
    """Steps/s of libsumo alone with the world's options; returns (steps/s, mean vehicles in the net)."""
    import libsumo

    scenario = load_scenario("highway", density_veh_h_lane=density)
    road = Road(scenario.net_file)
    tmp = Path(tempfile.mkdtemp(prefix="drivestack-bench-"))
    try:
        demand = write_demand(scenario, road, seed, warmup_s + steps * 0.1 + 10, tmp / "d.rou.xml",
                              config.ego_length_m, config.ego_width_m, sublane=config.lateral_resolution_m > 0)
        libsumo.start(["sumo", "-n", str(scenario.net_file), "-r", str(demand), *simulation_options(config, seed)])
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


def world_with_ego(density: float, steps: int, seed: int, warmup_s: float,
                   config: WorldConfig = WorldConfig(), poses: list[EgoPose] | None = None) -> float:
    """Steps/s of the world: moveToXY from a lane-following pose, subscriptions, ground truth, lanes, outcome.

    ``poses``, if given, collects the poses driven."""
    scenario = load_scenario("highway", density_veh_h_lane=density, warmup_s=warmup_s)
    road = Road(scenario.net_file)
    with SumoWorld(scenario, plan_ego_route(scenario, road), seed, config=config, road=road) as world:
        speed = world.start().speed_mps
        start = time.perf_counter()
        for _ in range(steps):
            pose = lane_following_pose(world, speed)
            world.step(pose)
            world.ground_truth()
            world.route_context()
            world.outcome()
            if poses is not None:
                poses.append(pose)
        return steps / (time.perf_counter() - start)


def sumo_with_moved_ego(density: float, seed: int, warmup_s: float, poses: list[EgoPose]) -> float:
    """Steps/s of SUMO alone with the ego moved along recorded poses (moveToXY, its subscriptions), no reads in
    Python: the ceiling of what the world can reach against bare SUMO."""
    scenario = load_scenario("highway", density_veh_h_lane=density, warmup_s=warmup_s)
    road = Road(scenario.net_file)
    with SumoWorld(scenario, plan_ego_route(scenario, road), seed, road=road) as world:
        world.start()
        sumo, half_length = world.sumo, world.config.ego_length_m / 2
        commands = [(*along_heading(p.x, p.y, p.yaw, half_length), sumo_angle_from_yaw(p.yaw), p.speed_mps)
                    for p in poses]
        start = time.perf_counter()
        for x, y, angle, speed in commands:
            sumo.vehicle.moveToXY(EGO_ID, "", -1, x, y, angle, keepRoute=1)
            sumo.vehicle.setSpeed(EGO_ID, speed)
            sumo.simulationStep()
        return len(commands) / (time.perf_counter() - start)


def full_stack(density: float, steps: int, seed: int, warmup_s: float) -> float:
    """Ticks/s of the full stack (fsm, sensor and IMM tracker, supervisor, planner, OSQP), start-up excluded."""
    config = RunConfig(scenario="highway", policy="fsm", seed=seed, duration_s=steps * 0.1,
                       density_veh_h_lane=density, warmup_s=warmup_s)
    result = run_episode(config)
    return len(result.trace.t) / result.loop_wall_s


def at_density(density: float, steps: int, seed: int, warmup_s: float, repeats: int) -> dict:
    """Bare SUMO, the world and the full stack at one density, each the median of ``repeats`` rounds run in turn
    (this machine's speed drifts within minutes), and their ratios."""
    bare, moved, world, stack, vehicles = [], [], [], [], 0.0
    for _ in range(repeats):
        steps_per_s, vehicles = bare_sumo(density, steps, seed, warmup_s)
        bare.append(steps_per_s)
        poses: list[EgoPose] = []
        world.append(world_with_ego(density, steps, seed, warmup_s, poses=poses))
        moved.append(sumo_with_moved_ego(density, seed, warmup_s, poses))
        stack.append(full_stack(density, steps, seed, warmup_s))
    bare_m, moved_m, world_m, stack_m = (statistics.median(x) for x in (bare, moved, world, stack))
    return {"density_veh_h_lane": density, "mean_vehicles": vehicles, "bare_sumo_steps_per_s": bare_m,
            "sumo_with_moved_ego_steps_per_s": moved_m, "world_steps_per_s": world_m, "stack_ticks_per_s": stack_m,
            "moved_ego_over_bare": moved_m / bare_m, "world_over_bare": world_m / bare_m,
            "stack_over_bare": stack_m / bare_m}


def plot(scaling: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    vehicles = [row["mean_vehicles"] for row in scaling]
    fig, (speed, ratio) = plt.subplots(1, 2, figsize=(11, 4))
    for key, label in (("bare_sumo_steps_per_s", "bare SUMO (the world's options)"),
                       ("sumo_with_moved_ego_steps_per_s", "SUMO with the ego moved, no reads"),
                       ("world_steps_per_s", "world with the ego"), ("stack_ticks_per_s", "full stack (fsm)")):
        speed.plot(vehicles, [row[key] for row in scaling], "o-", label=label)
    speed.set_xlabel("vehicles in the net")
    speed.set_ylabel("steps (ticks) per second, higher is better")
    speed.set_yscale("log")
    speed.legend(fontsize=8)
    for key, label, goal in (("moved_ego_over_bare", "SUMO with the ego moved / bare", None),
                             ("world_over_bare", "world / bare", 0.75), ("stack_over_bare", "full stack / bare", 0.4)):
        line, = ratio.plot(vehicles, [row[key] for row in scaling], "o-", label=label)
        if goal is not None:
            ratio.axhline(goal, color=line.get_color(), linestyle=":", linewidth=1, label=f"goal {goal}")
    ratio.set_xlabel("vehicles in the net")
    ratio.set_ylabel("ratio to bare SUMO in the same run")
    ratio.set_ylim(0, 1.05)
    ratio.legend(fontsize=8)
    fig.suptitle("highway, throughput against traffic (one process, one core)", fontsize=10)
    save_figure(fig, path, dpi=120)


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="folder for throughput_scaling.png")
    args = parser.parse_args()
    if args.smoke:
        steps, warmup, scaling_steps, scaling_warmup, densities, repeats = 30, 10.0, 30, 10.0, (400.0, DENSITY), 1
    else:
        steps, warmup, scaling_steps, scaling_warmup, densities, repeats = (1000, 60.0, 500, SCALING_WARMUP_S,
                                                                            SCALING_DENSITIES, 3)
    reference = at_density(DENSITY, steps, args.seed, warmup, repeats)
    scaling = [at_density(d, scaling_steps, args.seed, scaling_warmup, repeats)
               for d in tqdm(densities, desc="densities")]
    sublane_config = WorldConfig(lateral_resolution_m=0.8)
    sublane = world_with_ego(DENSITY, steps, args.seed, warmup, sublane_config)
    sublane_bare, _ = bare_sumo(DENSITY, steps, args.seed, warmup, sublane_config)
    plot(scaling, args.out / "throughput_scaling.png")
    write_figures({
        **reference, "steps": steps,
        "world_sublane_steps_per_s": sublane, "sublane_over_world": sublane / reference["world_steps_per_s"],
        "world_sublane_over_bare_sublane": sublane / sublane_bare,
        "scaling": scaling,
    }, args.json)


if __name__ == "__main__":
    main()
