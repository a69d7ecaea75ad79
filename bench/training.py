"""Training throughput and a side-by-side with Stable-Baselines3's DQN on the same environment and step budget.

    python bench/training.py --json runs/bench/training.json [--budget 20000] [--eval-every 2500]

Figures: environment steps (tactical decisions) per second with 1 and 2 worker
processes, and with 2 Ray actors, under random actions; learner updates per second; then our DQN and SB3's DQN
(its defaults) each trained for ``--budget`` steps with 2 environments: the greedy return
each reaches on held-out seeds, the training wall time (evaluation excluded), and every
``--eval-every`` steps how far each beats the FSM in mean speed at the worse of two densities
on the training command's held-out evaluation (the rule that picks the shipped checkpoint).
``*_at_fsm_level`` is the first evaluation at which a learner reached the FSM (steps and
training seconds), ``*_late_margin_mps`` its mean margin over the FSM in the second half
of training, ``keep_lane_margin_mps`` that of keeping the lane (so that the bar is seen to need
learning). Evaluation episodes last 120 s, as in the regression test: in 60 s ones the
FSM's early lane changes have not paid off yet, and keeping the lane beat it. The curves go to ``--out``/training_vs_sb3.png.
"""

from __future__ import annotations

import csv
import json
import sys
import time
from contextlib import nullcontext
from pathlib import Path

import numpy as np

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from bench.learners import sb3_learn  # noqa: E402
from hierarchy.rl.env import DriveStackEnv, EnvConfig  # noqa: E402
from hierarchy.rl.evaluation import (  # noqa: E402
    EVAL_SEED_START,
    evaluate_policies,
    greedy_return,
    selection_score,
)
from hierarchy.rl.training import TrainConfig, train  # noqa: E402
from planners.tactical.dqn.checkpoint import load_checkpoint  # noqa: E402
from planners.tactical.dqn.learner import DQNConfig, DQNLearner  # noqa: E402

ENV = EnvConfig(episode_s=60.0)


def env_steps_per_s(workers: int, steps: int, backend: str = "process") -> float:
    """Random actions in ``workers`` environments: worker processes (AsyncVectorEnv) or Ray actors, as training
    collects."""
    import gymnasium as gym

    from hierarchy.rl.ray_envs import RayVectorEnv
    from hierarchy.run.backends import ray_session

    with ray_session(num_cpus=workers) if backend == "ray" else nullcontext() as ray:
        envs = RayVectorEnv(ENV, workers, ray) if backend == "ray" else gym.vector.AsyncVectorEnv(
            [lambda: DriveStackEnv(ENV)] * workers, context="spawn", autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
        try:
            envs.reset(seed=list(range(workers)))
            rng = np.random.default_rng(0)
            start = time.perf_counter()
            for _ in range(steps // workers):
                envs.step(rng.integers(3, size=workers))
            return (steps // workers) * workers / (time.perf_counter() - start)
        finally:
            envs.close()


def updates_per_s(count: int) -> float:
    config = DQNConfig()
    learner = DQNLearner(ENV.observation.size, 3, config)
    rng = np.random.default_rng(0)
    b = config.batch_size
    batch = {"observations": rng.normal(size=(b, ENV.observation.size)).astype(np.float32),
             "actions": rng.integers(3, size=b), "rewards": rng.normal(size=b).astype(np.float32),
             "next_observations": rng.normal(size=(b, ENV.observation.size)).astype(np.float32),
             "discounts": np.full(b, 0.9, np.float32), "next_masks": np.ones((b, 3), bool)}
    start = time.perf_counter()
    for _ in range(count):
        learner.update(batch, np.ones(b, np.float32))
    return count / (time.perf_counter() - start)


def sb3_run(config: TrainConfig, fsm: dict, seeds: list[int], out: Path) -> tuple[float, float, list[dict]]:
    """SB3's DQN with its defaults on the same environment, step budget and evaluation: return, wall time, curve."""
    model, rows, wall = sb3_learn("dqn", config, fsm, out)
    env, total = DriveStackEnv(config.env), 0.0
    try:
        for seed in seeds:
            obs, _ = env.reset(seed=seed)
            done = False
            while not done:
                obs, reward, terminated, truncated, _ = env.step(int(model.predict(obs, deterministic=True)[0]))
                total += reward
                done = terminated or truncated
    finally:
        env.close()
    return total / len(seeds), wall, rows


def ours_run(config: TrainConfig, seeds: list[int], out: Path) -> tuple[float, float, list[dict]]:
    """Our learner (DQNConfig defaults) on the same budget: return, training wall time (no evaluation), curve."""
    train(config, out, progress=False)
    with (out / "progress.csv").open() as f:
        rows = [{k: float(row[k]) for k in ("step", "train_wall_s", "eval_score_mps")} for row in csv.DictReader(f)]
    checkpoint = load_checkpoint(out / "last")
    learner = DQNLearner(config.env.observation.size, 3, config.dqn)
    learner.online = checkpoint.network
    return greedy_return(learner, checkpoint.normalizer, config.env, seeds), rows[-1]["train_wall_s"], rows


def first_at_fsm_level(rows: list[dict]) -> dict:
    """The first evaluation at which the learner is at least as fast as the FSM at every density, never at fault."""
    for row in rows:
        if row["eval_score_mps"] >= 0:
            return {"steps": row["step"], "train_wall_s": row["train_wall_s"]}
    return {"steps": None, "train_wall_s": None}


def mean_score_late(rows: list[dict]) -> float:
    """The mean margin over the FSM in the second half of training: whether a learner stays above it."""
    late = [r["eval_score_mps"] for r in rows if r["step"] > rows[-1]["step"] / 2] or [rows[-1]["eval_score_mps"]]
    return float(np.mean(late))


def plot_curves(curves: dict[str, list[dict]], keep_lane_margin_mps: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for name, rows in curves.items():
        ax.plot([r["step"] for r in rows], [max(r["eval_score_mps"], -5.0) for r in rows], "o-", label=name)
    ax.axhline(0.0, color="k", lw=1, ls="--", label="FSM level")
    ax.axhline(max(keep_lane_margin_mps, -5.0), color="grey", lw=1, ls=":", label="keep lane (reference)")
    ax.set_xlabel("environment steps (0.5 s tactical decisions)")
    ax.set_ylabel("speed over the FSM at the worse density [m/s]\n(-5: an at-fault collision)")
    ax.set_title("DQN learners against the FSM on held-out seeds")
    ax.legend()
    save_figure(fig, path, dpi=110)


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=20_000, help="training steps for each learner")
    parser.add_argument("--eval-every", type=int, default=2_500, help="steps between evaluations against the FSM")
    parser.add_argument("--out", type=Path, default=Path("runs/bench"), help="our run and the curves' PNG go here")
    args = parser.parse_args()
    steps, updates = (20, 50) if args.smoke else (600, 2_000)
    budget, every, episodes = (300, 300, 1) if args.smoke else (args.budget, args.eval_every, 4)
    config = TrainConfig(steps=budget, workers=2, seed=args.seed, env=ENV, eval_every=every, eval_episodes=episodes,
                         eval_duration_s=20.0 if args.smoke else 120.0)
    seeds = [EVAL_SEED_START + 500 + k for k in range(episodes)]
    figures = {"env_steps_per_s_1_worker": env_steps_per_s(1, steps),
               "env_steps_per_s_2_workers": env_steps_per_s(2, steps),
               "env_steps_per_s_2_ray_actors": env_steps_per_s(2, steps, backend="ray"),
               "learner_updates_per_s": updates_per_s(updates), "budget_steps": budget}
    figures["ours_return"], figures["ours_train_s"], ours = ours_run(config, seeds, args.out / "training_ours")
    fsm = {float(d): m for d, m in json.loads((args.out / "training_ours" / "fsm.json").read_text()).items()}
    figures["sb3_return"], figures["sb3_train_s"], sb3 = sb3_run(config, fsm, seeds, args.out / "training_sb3")
    for name, rows in (("ours", ours), ("sb3", sb3)):
        figures[f"{name}_at_fsm_level"] = first_at_fsm_level(rows)
        figures[f"{name}_late_margin_mps"] = mean_score_late(rows)
    # the bar must not be reachable without learning: keeping the lane, on the same evaluation
    figures["keep_lane_margin_mps"] = selection_score(evaluate_policies(config, ["keep-lane"])["keep-lane"], fsm)
    figures["curves"] = {"ours": ours, "sb3": sb3}
    plot_curves(figures["curves"], figures["keep_lane_margin_mps"], args.out / "training_vs_sb3.png")
    write_figures(figures, args.json)


if __name__ == "__main__":
    main()
