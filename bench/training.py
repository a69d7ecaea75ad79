"""Training throughput and a side-by-side with Stable-Baselines3's DQN on the same environment and step budget.

    python bench/training.py --json runs/bench/training.json [--budget 20000]

Figures: environment steps (tactical decisions) per second with 1 and 2 worker
processes under random actions; learner updates per second; then our DQN and SB3's DQN
(its defaults) each trained for ``--budget`` steps with 2 environments, and the greedy
return each reaches on held-out seeds, with wall times.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, write_figures  # noqa: E402
from hierarchy.gym_env import DriveStackEnv, EnvConfig  # noqa: E402
from hierarchy.training import EVAL_SEED_START, TrainConfig, greedy_return, train  # noqa: E402
from planners.dqn.checkpoint import load_checkpoint  # noqa: E402
from planners.dqn.learner import DQNConfig, DQNLearner  # noqa: E402

ENV = EnvConfig(episode_s=60.0)


def env_steps_per_s(workers: int, steps: int) -> float:
    import gymnasium as gym

    envs = gym.vector.AsyncVectorEnv([lambda: DriveStackEnv(ENV)] * workers, context="spawn",
                                     autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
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


def sb3_return(budget: int, seeds: list[int]) -> tuple[float, float]:
    from stable_baselines3 import DQN
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    envs = make_vec_env(lambda: DriveStackEnv(ENV), n_envs=2, seed=0, vec_env_cls=SubprocVecEnv,
                        vec_env_kwargs={"start_method": "spawn"})
    start = time.perf_counter()
    model = DQN("MlpPolicy", envs, seed=0, verbose=0)
    model.learn(total_timesteps=budget)
    wall = time.perf_counter() - start
    envs.close()
    env, total = DriveStackEnv(ENV), 0.0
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
    return total / len(seeds), wall


def ours_return(budget: int, seeds: list[int], out: Path) -> tuple[float, float]:
    config = TrainConfig(steps=budget, workers=2, env=ENV, eval_every=budget, eval_episodes=1, eval_duration_s=10.0)
    start = time.perf_counter()
    train(config, out, progress=False)
    wall = time.perf_counter() - start
    checkpoint = load_checkpoint(out / "last")
    learner = DQNLearner(ENV.observation.size, 3, config.dqn)
    learner.online = checkpoint.network
    return greedy_return(learner, checkpoint.normalizer, ENV, seeds), wall


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--budget", type=int, default=20_000, help="training steps for each learner")
    args = parser.parse_args()
    steps, updates, budget, episodes = (20, 50, 300, 1) if args.smoke else (600, 2_000, args.budget, 4)
    seeds = [EVAL_SEED_START + 500 + k for k in range(episodes)]
    figures = {"env_steps_per_s_1_worker": env_steps_per_s(1, steps),
               "env_steps_per_s_2_workers": env_steps_per_s(2, steps),
               "learner_updates_per_s": updates_per_s(updates), "budget_steps": budget}
    figures["ours_return"], figures["ours_wall_s"] = ours_return(budget, seeds, Path("runs/bench/training_ours"))
    figures["sb3_return"], figures["sb3_wall_s"] = sb3_return(budget, seeds)
    write_figures(figures, args.json)


if __name__ == "__main__":
    main()
