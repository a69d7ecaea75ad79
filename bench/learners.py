"""Stable-Baselines3's learners on our environment, evaluated as the training command evaluates our DQN.

Shared by ``bench/training.py`` and ``bench/ablation.py``: the model is saved and driven as ``sb3:PATH`` on the
held-out seeds in worker processes (``hierarchy.rl.evaluation.evaluate_policies``), beside the FSM's metrics on the
same episodes, every ``eval_every`` steps; the rows have the columns of our training's ``progress.csv`` that the
benchmarks read.
"""

from __future__ import annotations

import time
from pathlib import Path

from hierarchy.rl.env import DriveStackEnv
from hierarchy.rl.evaluation import evaluate_policies, evaluation_row
from hierarchy.rl.training import TrainConfig

SB3_ALGORITHMS = ("dqn", "ppo")


class Sb3Evaluation:
    """An SB3 callback's work: every ``config.eval_every`` steps, save the model and evaluate it against the FSM;
    the training clock excludes the evaluations."""

    def __init__(self, config: TrainConfig, fsm: dict[float, dict], out: Path):
        self.config, self.fsm, self.out, self.rows = config, fsm, out, []
        self.eval_wall_s, self.started = 0.0, time.perf_counter()

    def callback(self):
        from stable_baselines3.common.callbacks import BaseCallback

        outer = self

        class Callback(BaseCallback):
            def _on_step(self) -> bool:
                due = min(self.num_timesteps, outer.config.steps) // outer.config.eval_every
                if due > len(outer.rows):  # PPO's last rollout may run past the budget: no evaluation there
                    outer.evaluate(self.model, self.num_timesteps)
                return True

        return Callback()

    def train_wall_s(self) -> float:
        return time.perf_counter() - self.started - self.eval_wall_s

    def evaluate(self, model, step: int) -> None:
        began = time.perf_counter()
        train_s = self.train_wall_s()
        path = self.out / "last.zip"
        model.save(path)
        spec = f"sb3:{path}"
        self.rows.append(evaluation_row(step, train_s, evaluate_policies(self.config, [spec])[spec], self.fsm))
        self.eval_wall_s += time.perf_counter() - began


def sb3_learn(algorithm: str, config: TrainConfig, fsm: dict[float, dict], out: Path, **options):
    """SB3's ``algorithm`` (``dqn`` or ``ppo``; its defaults unless ``options`` say otherwise) trained for
    ``config.steps`` in ``config.workers`` worker processes: the model, its evaluation rows, the training seconds."""
    from stable_baselines3 import DQN, PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    if algorithm not in SB3_ALGORITHMS:
        raise ValueError(f"unknown SB3 algorithm {algorithm!r}: available: {', '.join(SB3_ALGORITHMS)}")
    out.mkdir(parents=True, exist_ok=True)
    envs = make_vec_env(lambda: DriveStackEnv(config.env), n_envs=config.workers, seed=config.seed,
                        vec_env_cls=SubprocVecEnv, vec_env_kwargs={"start_method": "spawn"})
    evaluation = Sb3Evaluation(config, fsm, out)
    try:
        model = {"dqn": DQN, "ppo": PPO}[algorithm]("MlpPolicy", envs, seed=config.seed, verbose=0, **options)
        model.learn(total_timesteps=config.steps, callback=evaluation.callback())
    finally:
        envs.close()
    return model, evaluation.rows, evaluation.train_wall_s()
