"""An Optuna search over the DQN's main hyperparameters on a small budget, its best configuration beside the defaults.

    python bench/hyperparameters.py --trials 12 --budget 3000 --json runs/bench/hyperparameters.json --out runs/bench

The seed documents tuned by grid search. Here Optuna's TPE sampler (seeded by ``--seed``) proposes the learning rate,
discount, n-step length, target-update rate, batch size, network width and the share of the budget over which
epsilon falls; each trial trains the shipped configuration (``DQNConfig`` defaults: Double, dueling, prioritised,
n-step) with those values for ``--budget`` steps on training seed ``--seed`` and scores it as ``bench/ablation.py``
scores its runs: the margin of its mean speed over the FSM's on the held-out evaluation (the mean of 600 and
1,000 veh/h/lane), -5 m/s after an at-fault collision. The best of many noisy trials flatters itself, so the best
configuration and the defaults are then both trained again on ``--confirm-seeds`` other training seeds on the same
budget and reported side by side. ``--out``/hyperparameters.png shows each trial's score, the best so far, and the
confirmation.
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from hierarchy.rl.env import EnvConfig  # noqa: E402
from hierarchy.rl.evaluation import evaluate_policies  # noqa: E402
from hierarchy.rl.training import TrainConfig, train  # noqa: E402
from planners.tactical.dqn.learner import DQNConfig  # noqa: E402
from planners.tactical.exploration import ExplorationSchedule  # noqa: E402

AT_FAULT_SCORE_MPS = -5.0
WIDTHS = {"128-128": (128, 128), "256-256": (256, 256), "256-256-256": (256, 256, 256)}


def learner_config(params: dict, budget: int, smoke: bool) -> DQNConfig:
    """``DQNConfig`` with a trial's values (the defaults where ``params`` is empty)."""
    defaults = DQNConfig()
    share = params.get("exploration_share", 0.5)
    small = {"batch_size": 16, "learning_starts": 10} if smoke else {
        "batch_size": params.get("batch_size", defaults.batch_size), "learning_starts": min(1_000, budget // 6)}
    return replace(defaults, learning_rate=params.get("learning_rate", defaults.learning_rate),
                   gamma=params.get("gamma", defaults.gamma), n_step=params.get("n_step", defaults.n_step),
                   tau=params.get("tau", defaults.tau), hidden=WIDTHS[params.get("hidden", "256-256")],
                   exploration=ExplorationSchedule(decay_steps=max(1, int(share * budget))), **small)


def suggest(trial) -> dict:
    """A trial's values: the search space."""
    return {"learning_rate": trial.suggest_float("learning_rate", 1e-4, 3e-3, log=True),
            "gamma": trial.suggest_float("gamma", 0.95, 0.995),
            "n_step": trial.suggest_int("n_step", 1, 5),
            "tau": trial.suggest_float("tau", 0.002, 0.05, log=True),
            "batch_size": trial.suggest_categorical("batch_size", [64, 128, 256]),
            "hidden": trial.suggest_categorical("hidden", list(WIDTHS)),
            "exploration_share": trial.suggest_float("exploration_share", 0.2, 0.8)}


def score_run(base: TrainConfig, dqn: DQNConfig, seed: int, fsm: dict, out: Path) -> float:
    """Train once and score the evaluation at its end: mean speed over the FSM's, or the at-fault penalty."""
    last = train(replace(base, seed=seed, dqn=dqn), out, progress=False, fsm=fsm)["last"]
    if last["eval_collisions_at_fault"] > 0:
        return AT_FAULT_SCORE_MPS
    return last["eval_mean_speed_mps"] - last["fsm_mean_speed_mps"]


def plot(trials: list[float], confirm: dict[str, list[float]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
    k = np.arange(1, len(trials) + 1)
    left.plot(k, trials, "o", label="trial")
    left.plot(k, np.maximum.accumulate(trials), "-", label="best so far")
    left.axhline(0.0, color="grey", ls="--", lw=1, label="FSM level")
    left.set(xlabel="trial", ylabel="mean speed over the FSM [m/s]", title="TPE search (training seed of the search)")
    left.legend()
    left.grid(alpha=0.3)
    for x, scores in enumerate(confirm.values()):
        right.plot([x] * len(scores), scores, "o", alpha=0.6)
        right.plot([x - 0.2, x + 0.2], [np.mean(scores)] * 2, "k-")
    right.axhline(0.0, color="grey", ls="--", lw=1)
    right.set_xticks(range(len(confirm)), list(confirm))
    right.set(title="other training seeds", ylabel="m/s over the FSM")
    right.grid(alpha=0.3)
    save_figure(fig, path)


def main() -> None:
    import optuna

    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=12)
    parser.add_argument("--budget", type=int, default=3_000, help="training steps of every trial")
    parser.add_argument("--confirm-seeds", type=int, default=3, help="training seeds for the best and the defaults")
    parser.add_argument("--runs", type=Path, default=Path("runs/hyperparameters"), help="each trial's training")
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="hyperparameters.png goes here")
    args = parser.parse_args()
    smoke = args.smoke
    trials, budget, confirm_seeds = (2, 20, 1) if smoke else (args.trials, args.budget, args.confirm_seeds)
    base = TrainConfig(steps=budget, workers=1 if smoke else 2, env=EnvConfig(episode_s=60.0), eval_every=budget,
                       eval_episodes=1 if smoke else 4, eval_duration_s=10.0 if smoke else 90.0,
                       eval_densities_veh_h_lane=(600.0,) if smoke else (600.0, 1000.0))
    fsm = evaluate_policies(base, ["fsm"])["fsm"]
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="maximize", sampler=optuna.samplers.TPESampler(seed=args.seed))
    study.optimize(lambda trial: score_run(base, learner_config(suggest(trial), budget, smoke), args.seed, fsm,
                                           args.runs / f"trial{trial.number}"),
                   n_trials=trials, show_progress_bar=True)
    best = study.best_params
    seeds = [args.seed + 1 + k for k in range(confirm_seeds)]
    confirm = {name: [score_run(base, learner_config(params, budget, smoke), seed, fsm,
                                args.runs / f"confirm_{name}_seed{seed}") for seed in seeds]
               for name, params in (("best", best), ("defaults", {}))}
    scores = [t.value for t in study.trials]
    plot(scores, confirm, args.out / "hyperparameters.png")
    write_figures({"budget_steps": budget, "trials": [{"params": t.params, "score_mps": t.value} for t in study.trials],
                   "best_params": best, "best_trial_score_mps": study.best_value, "confirm_seeds": seeds,
                   "confirm_mps": confirm, "confirm_mean_mps": {k: float(np.mean(v)) for k, v in confirm.items()}},
                  args.json)


if __name__ == "__main__":
    main()
