"""Junctions: fsm, dqn and the `sumo` reference driver on `town` (random destinations) and `intersection`.

    python bench/junctions.py --episodes 12 --workers 2 --json runs/bench/junctions.json --out docs
    python bench/junctions.py --scenarios runs/nets/random-mixed-3.toml,... --json runs/bench/unseen.json --out X

``--scenarios`` takes built-in names and ``.toml`` files (a random town of ``drivestack generate-net``:
a net no policy was trained or tuned on).
Every policy drives the same seeds (``--seed`` + i). Figures per scenario and policy: destinations
reached, time to destination (mean over arrivals, and as a ratio to the `sumo` driver's on the seeds
both reached), collisions by the rule that decided them, at-fault collisions, red-light violations,
re-routes, NEES, controller fallbacks, lateral jerk; every episode with a collision is listed with the rule that
booked each and a one-line command that reproduces it. ``junctions.png`` (in ``--out``) shows the
destinations reached and the times side by side.
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, run_command, save_figure, write_figures  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.episode import run_episode  # noqa: E402
from hierarchy.run.metrics import summarize  # noqa: E402
from hierarchy.run.workers import run_in_workers  # noqa: E402

SCENARIOS = ("town", "intersection")
POLICIES = ("sumo", "fsm", "dqn")
KEYS = ("goal_reached_rate", "time_to_goal_s", "collisions", "collisions_at_fault", "red_light_violations", "reroutes",
        "nees_mean", "controller_fallbacks", "rms_jerk_lat_mps3", "mean_speed_mps")


def _episode(job: tuple[str, str, int, float | None]) -> tuple[str, str, int, object, tuple]:
    scenario, policy, seed, duration_s = job
    result = run_episode(RunConfig(scenario=scenario, policy=policy, seed=seed, duration_s=duration_s))
    name = Path(scenario).stem if scenario.endswith(".toml") else scenario
    return name, policy, seed, result.summary, tuple((c.kind, c.ego_at_fault) for c in result.collisions)


def figures_of(results: list) -> dict:
    """Per scenario and policy: the metrics above, collisions by kind, and time to destination against sumo's."""
    out: dict = {}
    for scenario in dict.fromkeys(r[0] for r in results):
        rows = [r for r in results if r[0] == scenario]
        reference = {seed: s.duration_s for _, p, seed, s, _ in rows if p == "sumo" and s.goal_reached}
        for policy in dict.fromkeys(r[1] for r in rows):
            mine = [r for r in rows if r[1] == policy]
            metrics = summarize([r[3] for r in mine])
            both = [(s.duration_s, reference[seed]) for _, _, seed, s, _ in mine if s.goal_reached and seed in reference]
            out[f"{scenario}/{policy}"] = {
                **{k: metrics[k] for k in KEYS},
                "episodes": len(mine),
                "collisions_by_kind": dict(Counter(kind for r in mine for kind, _ in r[4])),
                "time_to_goal_over_sumo": sum(a for a, _ in both) / sum(b for _, b in both) if both else None,
            }
    return out


def collision_episodes(jobs: list, results: list) -> list[dict]:
    """Every episode with a collision: the command that reproduces it and each collision's kind and fault."""
    return [{"command": run_command(scenario, policy, seed, f"--duration {duration:g}" if duration is not None else ""),
             "collisions": [{"kind": kind, "ego_at_fault": at_fault} for kind, at_fault in result[4]]}
            for (scenario, policy, seed, duration), result in zip(jobs, results) if result[4]]


def plot(figures: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(figures)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    colours = ["tab:gray" if n.endswith("/sumo") else "tab:blue" if n.endswith("/fsm") else "tab:orange" for n in names]
    for ax, key, label in ((axes[0], "goal_reached_rate", "destinations reached (higher is better)"),
                           (axes[1], "time_to_goal_s", "time to destination, s (lower is better)")):
        values = [figures[n][key] or 0.0 for n in names]
        bars = ax.bar(range(len(names)), values, color=colours)
        ax.bar_label(bars, fmt="%.2f" if key == "goal_reached_rate" else "%.0f")
        ax.set_xticks(range(len(names)), names, rotation=30, ha="right")
        ax.set_ylim(0, max(values + [1.0]) * 1.15)
        ax.set_title(label, fontsize=10)
    at_fault = sum(figures[n]["collisions_at_fault"] for n in names)
    fig.suptitle(f"junctions: {figures[names[0]]['episodes']} seeds per bar, {at_fault} at-fault collisions "
                 "(grey: SUMO's own driver)", fontsize=10)
    save_figure(fig, path, dpi=120)


def main() -> None:
    parser = bench_parser(__doc__)
    parser.add_argument("--episodes", type=int, default=12)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="folder for junctions.png")
    parser.add_argument("--scenarios", default=",".join(SCENARIOS), metavar="NAME_OR_TOML,...",
                        help="built-in scenarios and .toml files (default: %(default)s)")
    args = parser.parse_args()
    episodes, duration = (1, 30.0) if args.smoke else (args.episodes, None)
    jobs = [(scenario, policy, args.seed + 6100 + i, duration) for scenario in args.scenarios.split(",")
            for policy in POLICIES for i in range(episodes)]
    results = list(run_in_workers(_episode, jobs, args.workers)) if args.workers > 1 else [_episode(j) for j in jobs]
    figures = figures_of(results)
    plot(figures, args.out / "junctions.png")
    write_figures({"episodes_per_policy": episodes, "seeds": [args.seed + 6100 + i for i in range(episodes)],
                   "collisions_at_fault": sum(f["collisions_at_fault"] for f in figures.values()),
                   "goal_reached_rate": {name: f["goal_reached_rate"] for name, f in figures.items()},
                   "by_scenario_and_policy": figures, "collision_episodes": collision_episodes(jobs, results)},
                  args.json)


if __name__ == "__main__":
    main()
