"""The DQN against the FSM with free lane choice and under keep-right rules, on the same highway seeds.

    python bench/lane_rules.py --episodes 12 --workers 2 --json runs/bench/lane_rules.json --out docs

Every policy drives the same seeds (7000 + ``--seed`` + i, 90 s) at each density, once with free lane
choice and once with the supervisor's keep-right rules (no overtaking on the right, back to the right
when free). Figures per setting, density and policy: mean speed, overtakes on the right per km, lane
changes and overrides per km, at-fault collisions, the share of time per lane; and the DQN's margin
over the FSM in mean speed. ``lane_rules.png`` (in ``--out``) shows speeds and overtakes on the right
side by side.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.evaluation import evaluate  # noqa: E402
from hierarchy.supervisor import SupervisorConfig  # noqa: E402

DENSITIES = (400.0, 800.0, 1200.0)
POLICIES = ("fsm", "dqn")
SETTINGS = {"free": False, "keep_right": True}
KEYS = ("mean_speed_mps", "overtakes_on_right_per_km", "lane_changes_per_km", "overrides_per_km",
        "collisions_at_fault", "time_share_by_lane")


def figures_of(episodes: int, workers: int, seed: int, duration_s: float, densities: tuple[float, ...]) -> dict:
    """Per setting and density: the metrics of each policy and the DQN's speed margin over the FSM."""
    out: dict = {}
    for setting, keep_right in SETTINGS.items():
        for density in densities:
            base = RunConfig(scenario="highway", seed=7000 + seed, density_veh_h_lane=density, duration_s=duration_s,
                             safety=SupervisorConfig(keep_right=keep_right))
            report = evaluate(base, list(POLICIES), episodes, workers=workers, progress=False)
            metrics = {name: {k: report["policies"][name][k] for k in KEYS} for name in POLICIES}
            margin = metrics["dqn"]["mean_speed_mps"] / metrics["fsm"]["mean_speed_mps"] - 1.0
            out[f"{setting}/{density:.0f}"] = {**metrics, "dqn_speed_margin": margin}
    return out


def plot(figures: dict, densities: tuple[float, ...], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    for ax, key, label in ((axes[0], "mean_speed_mps", "mean speed, m/s"),
                           (axes[1], "overtakes_on_right_per_km", "overtakes on the right per km")):
        for setting, policy in ((s, p) for s in SETTINGS for p in POLICIES):
            values = [figures[f"{setting}/{d:.0f}"][policy][key] or 0.0 for d in densities]
            ax.plot(densities, values, marker="o", linestyle="-" if setting == "free" else "--",
                    color="tab:blue" if policy == "fsm" else "tab:orange", label=f"{policy}, {setting}")
        ax.set_xlabel("density, veh/h/lane")
        ax.set_title(label, fontsize=10)
        ax.legend(fontsize=8)
    fig.suptitle("highway: free lane choice (solid) against keep-right rules (dashed), the same seeds", fontsize=10)
    save_figure(fig, path, dpi=120)


def main() -> None:
    parser = bench_parser(__doc__)
    parser.add_argument("--episodes", type=int, default=12)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="folder for lane_rules.png")
    args = parser.parse_args()
    episodes, duration_s, densities = (1, 20.0, (800.0,)) if args.smoke else (args.episodes, 90.0, DENSITIES)
    figures = figures_of(episodes, args.workers, args.seed, duration_s, densities)
    plot(figures, densities, args.out / "lane_rules.png")
    write_figures({"episodes_per_policy": episodes, "seeds": [7000 + args.seed + i for i in range(episodes)],
                   "duration_s": duration_s, "by_setting_and_density": figures}, args.json)


if __name__ == "__main__":
    main()
