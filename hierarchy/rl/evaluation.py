"""Evaluating learned policies during training: held-out episodes beside the FSM, the selection rule, greedy returns.

Training episodes draw their seeds below ``TRAINING_SEED_LIMIT``; evaluation episode k
runs seed ``EVAL_SEED_START + k``, so no evaluation episode was ever trained on.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from hierarchy.rl.env import DriveStackEnv, EnvConfig
from hierarchy.run.backends import run_episodes
from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import check_policies, episode_job
from hierarchy.run.metrics import summarize
from hierarchy.supervisor import SupervisorConfig

if TYPE_CHECKING:  # the training configuration and the learner, for annotations only
    from hierarchy.rl.training import TrainConfig
    from planners.tactical.dqn.learner import DQNLearner
    from planners.tactical.dqn.normalizer import RunningNormalizer

TRAINING_SEED_LIMIT = 10 ** 9  # training episodes draw seeds below this; evaluation uses seeds above it
EVAL_SEED_START = TRAINING_SEED_LIMIT + 1


def evaluation_base(config: TrainConfig, density: float) -> RunConfig:
    """The first held-out evaluation episode at ``density``; episode k runs seed ``EVAL_SEED_START + k``."""
    return RunConfig(scenario=config.env.scenario, seed=EVAL_SEED_START, duration_s=config.eval_duration_s,
                     density_veh_h_lane=density, safety=SupervisorConfig(keep_right=config.env.keep_right))


def evaluate_policies(config: TrainConfig, policies: list[str]) -> dict[str, dict[float, dict]]:
    """Metrics of each policy at each evaluation density, on the held-out seeds (every episode in one pool)."""
    workers = max(1, min(config.workers, 2))
    check_policies(policies, EVAL_SEED_START, to_workers=workers > 1 or config.backend == "ray")
    cases = [(density, p) for density in config.eval_densities_veh_h_lane for p in policies]
    n = config.eval_episodes
    jobs = [replace(evaluation_base(config, density), policy=p, seed=EVAL_SEED_START + k)
            for density, p in cases for k in range(n)]
    summaries = [summary for _, summary, _ in run_episodes(episode_job, jobs, workers, config.backend,
                                                           config.ray_address)]
    results: dict[str, dict[float, dict]] = {p: {} for p in policies}
    for i, (density, p) in enumerate(cases):
        results[p][density] = summarize(summaries[i * n:(i + 1) * n])
    return results


def selection_score(dqn: dict[float, dict], fsm: dict[float, dict]) -> float:
    """How far the DQN beats the FSM in mean speed at its worst density; -inf after any at-fault collision."""
    if any(m["collisions_at_fault"] for m in dqn.values()):
        return -math.inf
    return min(dqn[d]["mean_speed_mps"] - fsm[d]["mean_speed_mps"] for d in dqn)


def evaluation_row(step: int, train_wall_s: float, results: dict[float, dict], fsm: dict[float, dict]) -> dict:
    """One evaluation as a row of ``progress.csv``: mean speed and at-fault collisions over the densities, the FSM's
    mean speed, the selection score."""
    return {"step": step, "train_wall_s": train_wall_s,
            "eval_mean_speed_mps": float(np.mean([m["mean_speed_mps"] for m in results.values()])),
            "eval_collisions_at_fault": float(np.mean([m["collisions_at_fault"] for m in results.values()])),
            "fsm_mean_speed_mps": float(np.mean([m["mean_speed_mps"] for m in fsm.values()])),
            "eval_score_mps": selection_score(results, fsm)}


def greedy_return(learner: DQNLearner, normalizer: RunningNormalizer, env: EnvConfig, seeds: list[int]) -> float:
    """Mean undiscounted return of the greedy, masked policy over episodes with the given seeds (in this process)."""
    total = 0.0
    environment = DriveStackEnv(env)
    try:
        for seed in seeds:
            obs, info = environment.reset(seed=seed)
            done = False
            while not done:
                action = learner.act(normalizer(obs[None]), info["action_mask"][None], 0, greedy=True)[0]
                obs, reward, terminated, truncated, info = environment.step(int(action))
                total += reward
                done = terminated or truncated
    finally:
        environment.close()
    return total / len(seeds)
