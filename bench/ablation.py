"""The seeds' comparison of DQN variants: each trained on the same budget and environment with several training seeds.

    python bench/ablation.py --json runs/bench/ablation.json --out docs [--budget 6000] [--training-seeds 3]

Variants of our learner (``DQNConfig``), each one part added to plain DQN (Mnih et al. 2015: Q-learning targets from
the target network, an MLP head, uniform replay, 1-step returns, epsilon-greedy): Double targets, the dueling head,
prioritised replay, 3-step returns, SARSA and expected-SARSA targets, Boltzmann exploration; then all four of
Double, dueling, prioritised and 3-step together (``ours``, the shipped learner's configuration); the same on a
LIDAR-like observation (``lidar-cnn``: range and closing speed in 16 sectors around the ego, built from the tracks,
read by a 1D CNN, in place of the per-lane gaps); tabular Q-learning on a discretised observation
(``planners.tactical.tabular``); and as external references Stable-Baselines3's DQN and PPO on the same environment.
The exploration's epsilon falls over the first half of the budget, in every variant alike.

Every run is evaluated as the training command evaluates (``hierarchy.rl.evaluation``): the greedy policy on the
held-out seeds at 600 and 1,000 veh/h/lane beside the FSM on the same episodes, every ``budget / 4`` steps. The
margin is the policy's mean speed over the FSM's (mean of the densities); an evaluation with an at-fault collision is
marked. Figures per variant: the margin's mean and spread over the training seeds at each evaluation (the curves,
``--out``/ablation.png), the final margin with a 95 % t-interval over the seeds, at-fault collisions, and the steps
at which each seed first reached the FSM at both densities without a collision at fault. Each run's rows are kept
under ``--runs``, so an interrupted benchmark continues where it stopped.
"""

from __future__ import annotations

import csv
import json
import math
import sys
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from bench.learners import sb3_learn  # noqa: E402
from hierarchy.rl.env import EnvConfig  # noqa: E402
from hierarchy.rl.evaluation import evaluate_policies, evaluation_row  # noqa: E402
from hierarchy.rl.tabular import train_tabular  # noqa: E402
from hierarchy.rl.training import TrainConfig, train  # noqa: E402
from planners.tactical.dqn.learner import DQNConfig  # noqa: E402
from planners.tactical.exploration import ExplorationSchedule  # noqa: E402
from planners.tactical.observation import ObservationConfig  # noqa: E402
from planners.tactical.tabular import TabularQConfig  # noqa: E402

PLAIN_DQN = {"target": "q_learning", "dueling": False, "prioritized": False, "n_step": 1}
OURS = {"target": "double", "dueling": True, "prioritized": True, "n_step": 3}
# name: the parts that differ from plain DQN ("exploration" names the schedule's kind)
VARIANTS: dict[str, dict] = {
    "dqn": {},
    "double": {"target": "double"},
    "dueling": {"dueling": True},
    "prioritized": {"prioritized": True},
    "3-step": {"n_step": 3},
    "sarsa": {"target": "sarsa"},
    "expected-sarsa": {"target": "expected_sarsa"},
    "boltzmann": {"exploration": "boltzmann"},
    "ours": OURS,
    "lidar-cnn": {**OURS, "scan_cnn": True},
    "tabular-q": {},
    "sb3-dqn": {},
    "sb3-ppo": {},
}
PANELS = {"parts added to plain DQN": ("dqn", "double", "dueling", "prioritized", "3-step", "ours"),
          "targets, exploration, other learners": ("dqn", "sarsa", "expected-sarsa", "boltzmann", "ours", "lidar-cnn",
                                                   "tabular-q", "sb3-dqn", "sb3-ppo")}
# the LIDAR-like observation: the scan of the tracks around the ego in place of the per-lane gaps and uncertainties
SCAN_OBSERVATION = ObservationConfig(features=("ego", "lanes", "lidar", "route", "perception"))
ROW_COLUMNS = ("step", "train_wall_s", "eval_mean_speed_mps", "eval_collisions_at_fault", "fsm_mean_speed_mps",
               "eval_score_mps")
T_95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def dqn_config(variant: str, budget: int, smoke: bool = False) -> DQNConfig:
    """Our learner for ``variant``: plain DQN with the variant's parts, exploration over the first half of the
    budget."""
    parts = {**PLAIN_DQN, **VARIANTS[variant]}
    kind = parts.pop("exploration", "linear")
    small = {"batch_size": 16, "learning_starts": 10} if smoke else {"learning_starts": min(1_000, budget // 6)}
    return replace(DQNConfig(), **parts, **small,
                   exploration=ExplorationSchedule(kind=kind, decay_steps=max(1, budget // 2)))


def tabular_config(budget: int) -> TabularQConfig:
    """The Q-table with the same exploration schedule as the DQN variants."""
    return TabularQConfig(exploration=ExplorationSchedule(decay_steps=max(1, budget // 2)))


def sb3_options(variant: str, budget: int, workers: int, smoke: bool) -> dict:
    """SB3's defaults, but for what this budget needs: PPO's rollout (its 2,048 steps per environment would give one
    update in a small budget); DQN's exploration and start over the same share of the budget as ours, and its
    target network updated every 1,000 steps (its 10,000 would never update it)."""
    if variant == "sb3-ppo":
        n_steps = max(8, budget // (16 * workers))
        return {"n_steps": n_steps, "batch_size": min(64, n_steps * workers)}
    return {"learning_starts": 10 if smoke else min(1_000, budget // 6), "exploration_fraction": 0.5,
            "target_update_interval": min(1_000, budget)}


def kept(path: Path, key: dict):
    """What ``path`` holds for ``key`` (written by ``keep``), or None."""
    if path.exists():
        stored = json.loads(path.read_text())
        if stored["key"] == json.loads(json.dumps(key, default=str)):
            return stored["value"]
    return None


def keep(path: Path, key: dict, value) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"key": json.loads(json.dumps(key, default=str)), "value": value}, indent=1) + "\n")


def run_variant(variant: str, config: TrainConfig, fsm: dict[float, dict], out: Path, smoke: bool,
                train_missing: bool = True) -> list[dict] | None:
    """Train ``variant`` once (or read the rows a previous run with the same configuration left in ``out``; None when
    there are none and ``train_missing`` is off)."""
    done, key = out / "rows.json", {"variant": variant, "config": asdict(config)}
    rows = kept(done, key)
    if rows is not None or not train_missing:
        return rows
    if variant == "tabular-q":
        rows = train_tabular(config, tabular_config(config.steps), out, fsm, progress=False)
    elif variant.startswith("sb3-"):
        options = sb3_options(variant, config.steps, config.workers, smoke)
        _, rows, _ = sb3_learn(variant.removeprefix("sb3-"), config, fsm, out, **options)
    else:
        train(config, out, progress=False, fsm=fsm)
        with (out / "progress.csv").open() as f:
            rows = [{k: float(row[k]) for k in ROW_COLUMNS} for row in csv.DictReader(f)]
    keep(done, key, rows)
    return rows


def margin(row: dict) -> float:
    return row["eval_mean_speed_mps"] - row["fsm_mean_speed_mps"]


def interval_95(values: list[float]) -> tuple[float, float]:
    """The mean and the half-width of its 95 % t-interval (0 for one value)."""
    mean = float(np.mean(values))
    if len(values) < 2:
        return mean, 0.0
    return mean, T_95.get(len(values) - 1, 1.96) * float(np.std(values, ddof=1)) / math.sqrt(len(values))


def summarize_variant(runs: list[list[dict]]) -> dict:
    """A variant over its training seeds: the curve (mean, min, max of the margin per evaluation), the final margin
    with its interval, at-fault collisions, and when each seed first reached the FSM."""
    steps = [row["step"] for row in runs[0]]
    margins = np.array([[margin(row) for row in rows] for rows in runs])
    fsm = float(np.mean([rows[-1]["fsm_mean_speed_mps"] for rows in runs]))
    final, half = interval_95(list(margins[:, -1]))
    reached = [next((row["step"] for row in rows if row["eval_score_mps"] >= 0), None) for rows in runs]
    return {"steps": steps, "margin_mean_mps": list(margins.mean(axis=0)), "margin_min_mps": list(margins.min(axis=0)),
            "margin_max_mps": list(margins.max(axis=0)),
            "at_fault_evaluations": [sum(row["eval_collisions_at_fault"] > 0 for row in rows) for rows in runs],
            "final_margin_mps": final, "final_margin_ci95_mps": half, "final_margin_percent": 100 * final / fsm,
            "final_at_fault": sum(rows[-1]["eval_collisions_at_fault"] > 0 for rows in runs),
            "steps_to_fsm": reached, "train_wall_s": [rows[-1]["train_wall_s"] for rows in runs],
            "training_seeds_done": len(runs)}


def plot(summary: dict[str, dict], keep_lane_margin_mps: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(17, 5), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    others = iter(plt.cm.tab20.colors[::2] + plt.cm.tab20.colors[1::2])  # the dark ten first
    colours = {name: "k" if name == "ours" else next(others) for name in VARIANTS}
    for ax, (title, names) in zip(axes, PANELS.items()):
        for name in (n for n in names if n in summary):
            s = summary[name]
            ax.plot(s["steps"], s["margin_mean_mps"], "o-", color=colours[name], label=name)
            ax.fill_between(s["steps"], s["margin_min_mps"], s["margin_max_mps"], color=colours[name], alpha=0.15)
        ax.axhline(0.0, color="grey", lw=1, ls="--", label="FSM level")
        ax.axhline(keep_lane_margin_mps, color="grey", lw=1, ls=":", label="keep lane")
        ax.set(title=title, xlabel="environment steps (0.5 s tactical decisions)",
               ylabel="mean speed over the FSM [m/s]\n(mean over seeds; band: min to max)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    names = list(summary)
    y = np.arange(len(names))
    bars = axes[2]
    bars.barh(y, [summary[n]["final_margin_mps"] for n in names], xerr=[summary[n]["final_margin_ci95_mps"] for n in names],
              color=[colours[n] for n in names], capsize=3)
    for k, n in enumerate(names):
        if summary[n]["final_at_fault"]:
            bars.annotate(f"{summary[n]['final_at_fault']} at fault", (0, k), color="red", fontsize=8, va="center")
    bars.axvline(0.0, color="k", lw=1, ls="--")
    bars.set_yticks(y, names)
    bars.invert_yaxis()
    bars.set(title="final margin, 95 % interval over training seeds", xlabel="m/s over the FSM")
    bars.grid(alpha=0.3, axis="x")
    save_figure(fig, path)


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=6_000, help="training steps for every run")
    parser.add_argument("--training-seeds", type=int, default=3, help="training seeds per variant (0, 1, ...)")
    parser.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(VARIANTS))
    parser.add_argument("--runs", type=Path, default=Path("runs/ablation"), help="each run's rows and checkpoints")
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="ablation.png goes here")
    parser.add_argument("--report-only", action="store_true", help="report the runs done so far, train none")
    args = parser.parse_args()
    smoke = args.smoke
    budget, seeds = (20, 1) if smoke else (args.budget, args.training_seeds)
    base = TrainConfig(steps=budget, workers=1 if smoke else 2, env=EnvConfig(episode_s=60.0),
                       eval_every=budget // (2 if smoke else 4),
                       eval_episodes=1 if smoke else 4, eval_duration_s=10.0 if smoke else 90.0,
                       eval_densities_veh_h_lane=(600.0,) if smoke else (600.0, 1000.0))
    runs_dir = args.runs / ("smoke" if smoke else f"budget{budget}")
    references = kept(runs_dir / "references.json", asdict(base))
    if references is None:
        references = evaluate_policies(base, ["fsm", "keep-lane"])
        keep(runs_dir / "references.json", asdict(base), references)
    references = {p: {float(d): m for d, m in by_density.items()} for p, by_density in references.items()}
    fsm = references["fsm"]
    keep_lane = evaluation_row(0, 0.0, references["keep-lane"], fsm)
    summary = {}
    # every variant's first seed before any second one: a benchmark stopped early still compares them all
    jobs = [(variant, seed) for seed in range(args.seed, args.seed + seeds) for variant in args.variants]
    by_variant: dict[str, list[list[dict]]] = {v: [] for v in args.variants}
    for variant, seed in tqdm(jobs, desc="ablation runs"):
        config = replace(base, seed=seed, dqn=dqn_config(variant, budget, smoke))
        if variant == "lidar-cnn":
            config = replace(config, env=replace(base.env, observation=SCAN_OBSERVATION))
        rows = run_variant(variant, config, fsm, runs_dir / variant / f"seed{seed}", smoke, not args.report_only)
        if rows is not None:
            by_variant[variant].append(rows)
    for variant, runs in by_variant.items():
        if runs:
            summary[variant] = summarize_variant(runs)
    keep_lane_margin = margin(keep_lane)
    plot(summary, keep_lane_margin, args.out / "ablation.png")
    write_figures({"budget_steps": budget, "training_seeds": seeds, "evaluation": {
        "densities_veh_h_lane": list(base.eval_densities_veh_h_lane), "episodes": base.eval_episodes,
        "duration_s": base.eval_duration_s, "every_steps": base.eval_every},
        "fsm_mean_speed_mps": keep_lane["fsm_mean_speed_mps"], "keep_lane_margin_mps": keep_lane_margin,
        "variants": summary}, args.json)


if __name__ == "__main__":
    main()
