"""Training the Q-table (``planners.tactical.tabular``) on the Gymnasium environment, evaluated as the DQN's training.

Every environment step of the ``config.workers`` environments (worker processes, same-step autoreset, episodes
seeded from the run seed) updates the table once per transition; every ``config.eval_every`` steps and at the end
the table is saved as ``out/last.npz`` and driven as ``tabular:PATH`` on the held-out evaluation beside the FSM.
"""

from __future__ import annotations

import json
import time
from functools import partial
from pathlib import Path

import gymnasium as gym
import numpy as np
from tqdm import tqdm

from hierarchy.rl.env import DriveStackEnv
from hierarchy.rl.evaluation import TRAINING_SEED_LIMIT, evaluate_policies, evaluation_row
from hierarchy.rl.training import TrainConfig
from hierarchy.seeding import derive_seed
from planners.tactical.tabular import TabularQConfig, TabularQLearner


def train_tabular(config: TrainConfig, tabular: TabularQConfig, out: Path, fsm: dict[float, dict] | None = None,
                  progress: bool = True) -> list[dict]:
    """Q-learning for ``config.steps`` environment steps; the evaluation rows (``progress.json`` in ``out``)."""
    out.mkdir(parents=True, exist_ok=True)
    learner = TabularQLearner(tabular, config.env.observation, seed=derive_seed(config.seed, "exploration"))
    fsm = fsm if fsm is not None else evaluate_policies(config, ["fsm"])["fsm"]
    workers = config.workers
    envs = gym.vector.AsyncVectorEnv([partial(DriveStackEnv, config.env)] * workers, context="spawn",
                                     autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    rows: list[dict] = []
    step, train_s, since = 0, 0.0, time.perf_counter()
    try:
        seeds = np.random.default_rng(derive_seed(config.seed, "traffic")).integers(TRAINING_SEED_LIMIT, size=workers)
        obs, infos = envs.reset(seed=[int(s) for s in seeds])
        masks = infos["action_mask"]
        with tqdm(total=config.steps, desc="training (Q-table)", disable=not progress) as bar:
            while step < config.steps:
                actions = learner.act(obs, masks, step)
                next_obs, rewards, terminated, truncated, infos = envs.step(actions)
                for i in range(workers):
                    done = bool(terminated[i] or truncated[i])
                    final_obs = infos["final_obs"][i] if done else next_obs[i]
                    final_mask = infos["final_info"]["action_mask"][i] if done else infos["action_mask"][i]
                    learner.update(obs[i], int(actions[i]), float(rewards[i]), final_obs, final_mask,
                                   bool(terminated[i]))
                obs, masks = next_obs, infos["action_mask"]
                step += workers
                bar.update(workers)
                if step // config.eval_every > (step - workers) // config.eval_every or step >= config.steps:
                    train_s += time.perf_counter() - since
                    spec = f"tabular:{learner.save(out / 'last')}"
                    rows.append(evaluation_row(step, train_s, evaluate_policies(config, [spec])[spec], fsm))
                    (out / "progress.json").write_text(json.dumps(rows, indent=1) + "\n")
                    since = time.perf_counter()
    finally:
        envs.close()
    return rows
