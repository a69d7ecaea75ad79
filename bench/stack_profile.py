"""Where a tick's time goes: the full stack's time per tick by layer, on a highway and in the town.

    python bench/stack_profile.py --json runs/bench/stack_profile.json --out docs

One fsm episode per scenario (highway at 1,200 veh/h/lane, 60 s; town, 60 s) with every layer's entry
points wrapped in timers that count each call's own time (a nested call's time goes to its own layer):
SUMO's step, the world's reads (lanes, ground truth, route), perception (sensor and tracker), lane
assignment, tactical policy, supervisor, trajectory planner, controller, plant, metrics and the
perception evaluation, and the rest of the loop. Milliseconds per tick and shares, as a table and a
stacked bar (``stack_profile.png`` in ``--out``). Absolute times vary about 2x between sessions on this
machine; compare the shares, or times measured in the same run.
"""

from __future__ import annotations

import sys
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path

sys.path[0] = str(Path(__file__).resolve().parents[1])

import hierarchy.stack  # noqa: E402
from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.episode import EpisodeRunner  # noqa: E402

LAYERS = ("sumo_step", "world_reads", "perception", "lane_assignment", "tactical", "supervisor", "planner",
          "controller", "plant", "metrics", "loop_rest")
SCENARIOS = {"highway": dict(scenario="highway", density_veh_h_lane=1200.0), "town": dict(scenario="town")}


class LayerTimer:
    """Wraps callables so that each call's own time (its nested wrapped calls' excluded) counts to a layer."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)
        self._active: list[list] = []  # [layer, time spent in nested wrapped calls]
        self._originals: list[tuple[object, str, Callable]] = []

    def wrap(self, owner: object, name: str, layer: str) -> None:
        original: Callable = getattr(owner, name)
        self._originals.append((owner, name, original))

        def timed(*args, **kwargs):
            self._active.append([layer, 0.0])
            start = time.perf_counter()
            try:
                return original(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - start
                _, nested = self._active.pop()
                self.seconds[layer] += elapsed - nested
                if self._active:
                    self._active[-1][1] += elapsed

        setattr(owner, name, timed)

    def restore(self) -> None:
        """Put the wrapped callables back (the module-level one matters: it outlives the episode)."""
        for owner, name, original in reversed(self._originals):
            setattr(owner, name, original)
        self._originals.clear()


def profile(scenario: str, duration_s: float, seed: int) -> dict:
    """Milliseconds per tick by layer for one fsm episode of ``scenario``."""
    timer = LayerTimer()
    runner = EpisodeRunner(RunConfig(policy="fsm", seed=seed, duration_s=duration_s, **SCENARIOS[scenario]))
    try:
        runner.start()
        world, stack = runner.world, runner.stack
        timer.wrap(world, "step", "sumo_step")
        for name in ("lane_geometry", "ground_truth", "route_context", "missed_turn", "outcome"):
            timer.wrap(world, name, "world_reads")
        timer.wrap(stack.perception, "update", "perception")
        timer.wrap(hierarchy.stack, "assign_lanes", "lane_assignment")
        timer.wrap(stack.policy, "act", "tactical")
        for name in ("review", "should_abort", "give_way", "minimal_risk_decel_mps2", "emergency_brake"):
            timer.wrap(stack.supervisor, name, "supervisor")
        timer.wrap(stack.planner, "plan", "planner")
        timer.wrap(stack.controller, "control", "controller")
        timer.wrap(runner.plant, "step", "plant")
        timer.wrap(runner.recorder, "on_tick", "metrics")
        if runner.evaluator is not None:
            timer.wrap(runner.evaluator, "on_tick", "metrics")
        ticks, loop_s = 0, 0.0
        while not runner.done:
            start = time.perf_counter()
            runner.tick()
            loop_s += time.perf_counter() - start
            ticks += 1
    finally:
        timer.restore()
        runner.close()
    timer.seconds["loop_rest"] = loop_s - sum(timer.seconds.values())
    per_tick_ms = {layer: 1e3 * timer.seconds[layer] / ticks for layer in LAYERS}
    return {"ticks": ticks, "ticks_per_s": ticks / loop_s, "per_tick_ms": per_tick_ms,
            "share": {layer: timer.seconds[layer] / loop_s for layer in LAYERS}}


def plot(figures: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(figures)
    fig, ax = plt.subplots(figsize=(9, 1.2 + 0.8 * len(names)))
    colours = plt.get_cmap("tab20").colors
    left = [0.0] * len(names)
    for k, layer in enumerate(LAYERS):
        widths = [figures[n]["per_tick_ms"][layer] for n in names]
        ax.barh(names, widths, left=left, color=colours[k % len(colours)], label=layer)
        left = [a + b for a, b in zip(left, widths)]
    ax.set_xlabel("ms per tick (lower is better; shares are what carries over between machines)")
    ax.legend(ncol=4, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.35 if len(names) < 3 else -0.2))
    ax.set_title("full stack, time per tick by layer (fsm)", fontsize=10)
    save_figure(fig, path, dpi=120, bbox_inches="tight")


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="folder for stack_profile.png")
    args = parser.parse_args()
    duration_s = 3.0 if args.smoke else 60.0
    figures = {name: profile(name, duration_s, args.seed) for name in SCENARIOS}
    for name, f in figures.items():
        print(f"{name}: {f['ticks_per_s']:.0f} ticks/s; " + ", ".join(
            f"{layer} {f['per_tick_ms'][layer]:.2f} ms ({100 * f['share'][layer]:.0f} %)" for layer in LAYERS),
            file=sys.stderr)
    plot(figures, args.out / "stack_profile.png")
    write_figures({"by_scenario": figures, "ticks_per_s": {n: f["ticks_per_s"] for n, f in figures.items()}},
                  args.json)


if __name__ == "__main__":
    main()
