"""Training the DQN tactical policy: parallel collection in worker processes, the learner, evaluation.

Collection runs the Gymnasium environment in ``workers`` processes (one SUMO each) with
same-step autoreset, so that a transition that ends an episode keeps its true final
observation: a time-limit truncation bootstraps from it, a termination does not. Every
``eval_every`` steps the greedy policy and the FSM baseline drive the same held-out seeds
(never drawn for training) and the best checkpoint is kept. Logs: ``progress.csv``,
``learning_curve.png``, TensorBoard when it is installed. The best checkpoint is the one
that beats the FSM by the most at its worst evaluation density, with no at-fault collision. ``resume=True`` continues from
``last`` (weights, optimiser, replay, counters).
"""

from __future__ import annotations

import csv
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from tqdm import tqdm

from hierarchy.rl.env import DriveStackEnv, EnvConfig
from hierarchy.run.episode import RunConfig
from hierarchy.run.evaluation import evaluate
from hierarchy.seeding import derive_seed
from planners.tactical.dqn.checkpoint import save_checkpoint
from planners.tactical.dqn.learner import DQNConfig, DQNLearner
from planners.tactical.dqn.normalizer import RunningNormalizer
from planners.tactical.dqn.policy import observation_spec
from planners.tactical.dqn.replay import NStepAccumulator, PrioritizedReplayBuffer, ReplayBuffer
from planners.tactical.learned import ACTIONS

TRAINING_SEED_LIMIT = 10 ** 9  # training episodes draw seeds below this; evaluation uses seeds above it
EVAL_SEED_START = TRAINING_SEED_LIMIT + 1


@dataclass(frozen=True)
class TrainConfig:
    steps: int = 30_000
    workers: int = 2
    seed: int = 0
    env: EnvConfig = field(default_factory=EnvConfig)
    dqn: DQNConfig = field(default_factory=DQNConfig)
    eval_every: int = 5_000
    eval_episodes: int = 4
    eval_densities_veh_h_lane: tuple[float, ...] = (600.0, 1000.0)
    eval_duration_s: float = 90.0

    def __post_init__(self) -> None:
        if self.steps < 1 or self.workers < 1 or self.eval_every < 1 or self.eval_episodes < 1:
            raise ValueError("TrainConfig: steps, workers, eval_every and eval_episodes must be at least 1")


def _make_env(config: EnvConfig):
    def make() -> gym.Env:
        return DriveStackEnv(config)
    return make


class _Log:
    """progress.csv, optional TensorBoard, and the learning-curve figure."""

    columns = ("step", "episodes", "train_wall_s", "return_mean_20", "loss_mean", "epsilon", "env_steps_per_s",
               "updates_per_s", "eval_mean_speed_mps", "eval_collisions_at_fault", "fsm_mean_speed_mps",
               "eval_score_mps")

    def __init__(self, out: Path, resume: bool):
        self.path = out / "progress.csv"
        self.rows: list[dict] = []
        if resume and self.path.exists():
            with self.path.open() as f:
                self.rows = [{k: float(v) if v not in ("", "None") else None for k, v in row.items()}
                             for row in csv.DictReader(f)]
        try:
            from torch.utils.tensorboard import SummaryWriter

            self.tensorboard = SummaryWriter(str(out / "tensorboard"))
        except Exception:  # noqa: BLE001 - TensorBoard is optional
            self.tensorboard = None

    def write(self, row: dict) -> None:
        self.rows.append(row)
        with self.path.open("w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=self.columns)
            writer.writeheader()
            writer.writerows(self.rows)
        if self.tensorboard is not None:
            for key, value in row.items():
                if key != "step" and value is not None:
                    self.tensorboard.add_scalar(key, value, row["step"])

    def plot(self, path: Path) -> None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        steps = [r["step"] for r in self.rows]
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        top.plot(steps, [r["return_mean_20"] for r in self.rows], label="training return (mean of last 20 episodes)")
        top.set_ylabel("return")
        top.grid(alpha=0.3)
        top.legend()
        evals = [r for r in self.rows if r["eval_mean_speed_mps"] is not None]
        bottom.plot([r["step"] for r in evals], [r["eval_mean_speed_mps"] for r in evals], "o-", label="DQN (greedy)")
        bottom.plot([r["step"] for r in evals], [r["fsm_mean_speed_mps"] for r in evals], "k--", label="FSM baseline")
        for r in evals:
            if r["eval_collisions_at_fault"]:
                bottom.annotate("collision", (r["step"], r["eval_mean_speed_mps"]), color="red")
        bottom.set(xlabel="environment steps (tactical decisions)", ylabel="mean speed on held-out seeds [m/s]")
        bottom.grid(alpha=0.3)
        bottom.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)


def _save(out: Path, name: str, learner: DQNLearner, normalizer: RunningNormalizer, config: TrainConfig,
          step: int, extra: dict) -> Path:
    c = config.dqn
    return save_checkpoint(out / name, learner.online, normalizer, observation_spec(config.env.observation), ACTIONS,
                           c.hidden, c.dueling, {"step": step, "seed": config.seed, "scenario": config.env.scenario,
                                                 **extra})


def evaluation_base(config: TrainConfig, density: float) -> RunConfig:
    """The first held-out evaluation episode at ``density``; episode k runs seed ``EVAL_SEED_START + k``."""
    return RunConfig(scenario=config.env.scenario, seed=EVAL_SEED_START, duration_s=config.eval_duration_s,
                     density_veh_h_lane=density)


def evaluate_policies(config: TrainConfig, policies: list[str]) -> dict[str, dict[float, dict]]:
    """Metrics of each policy at each evaluation density, on the held-out seeds."""
    results: dict[str, dict[float, dict]] = {p: {} for p in policies}
    for density in config.eval_densities_veh_h_lane:
        base = evaluation_base(config, density)
        report = evaluate(base, policies, config.eval_episodes, workers=max(1, min(config.workers, 2)), progress=False)
        for p in policies:
            results[p][density] = report["policies"][p]
    return results


def selection_score(dqn: dict[float, dict], fsm: dict[float, dict]) -> float:
    """How far the DQN beats the FSM in mean speed at its worst density; -inf after any at-fault collision."""
    if any(m["collisions_at_fault"] for m in dqn.values()):
        return -math.inf
    return min(dqn[d]["mean_speed_mps"] - fsm[d]["mean_speed_mps"] for d in dqn)


def _mean_over(results: dict[float, dict], key: str) -> float:
    return float(np.mean([m[key] for m in results.values()]))


def train(config: TrainConfig, out: Path, resume: bool = False, progress: bool = True) -> dict:
    """Train; returns a summary (steps, wall time, final and best evaluation). Writes everything into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    c = config.dqn
    size, count = config.env.observation.size, len(ACTIONS)
    learner = DQNLearner(size, count, c, seed=derive_seed(config.seed, "exploration"))
    buffer_cls = PrioritizedReplayBuffer if c.prioritized else ReplayBuffer
    buffer = buffer_cls(c.buffer_size, size, count, **({"alpha": c.priority_alpha} if c.prioritized else {}))
    normalizer = RunningNormalizer(size)
    step, episodes, best_score, returns = 0, 0, -math.inf, []
    if resume:
        state = torch.load(out / "state.pt", weights_only=False)
        learner.online.load_state_dict(state["online"])
        learner.target.load_state_dict(state["target"])
        learner.optimizer.load_state_dict(state["optimizer"])
        learner.rng = state["rng"]
        learner.updates = state["updates"]
        normalizer = RunningNormalizer.from_state(state["normalizer"])
        buffer.load_state(state["buffer"])
        step, episodes, best_score, returns = state["step"], state["episodes"], state["best_score"], state["returns"]
    log = _Log(out, resume)
    train_wall_s = (log.rows[-1].get("train_wall_s") or 0.0) if log.rows else 0.0  # collection and updates only
    (out / "config.json").write_text(json.dumps(asdict(config), indent=2, default=str) + "\n")
    fsm_path = out / "fsm.json"
    fsm = {float(d): m for d, m in json.loads(fsm_path.read_text()).items()} if resume and fsm_path.exists() \
        else evaluate_policies(config, ["fsm"])["fsm"]
    fsm_path.write_text(json.dumps(fsm, indent=2) + "\n")

    envs = gym.vector.AsyncVectorEnv([_make_env(config.env)] * config.workers, context="spawn",
                                     autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    rng = np.random.default_rng(derive_seed(config.seed + step, "traffic"))
    first_seeds = [int(s) for s in rng.integers(TRAINING_SEED_LIMIT, size=config.workers)]
    obs, infos = envs.reset(seed=first_seeds)
    masks = infos["action_mask"]
    accumulators = [NStepAccumulator(c.n_step, c.gamma) for _ in range(config.workers)]
    episode_return = np.zeros(config.workers)
    losses: list[float] = []
    started, env_steps_since, updates_since = time.perf_counter(), 0, 0
    next_eval = (step // config.eval_every + 1) * config.eval_every
    wall_start = time.perf_counter()
    try:
        with tqdm(total=config.steps, initial=step, desc="training", disable=not progress) as bar:
            while step < config.steps:
                normalizer.update(obs)
                actions = learner.act(normalizer(obs), masks, step)
                next_obs, rewards, terminated, truncated, infos = envs.step(actions)
                for i in range(config.workers):
                    done = bool(terminated[i] or truncated[i])
                    final_obs = infos["final_obs"][i] if done else next_obs[i]
                    final_mask = infos["final_info"]["action_mask"][i] if done else infos["action_mask"][i]
                    for t in accumulators[i].push(normalizer(obs[i]), int(actions[i]), float(rewards[i]),
                                                  normalizer(final_obs), final_mask, bool(terminated[i]),
                                                  bool(truncated[i])):
                        buffer.add(t)
                    episode_return[i] += rewards[i]
                    if done:
                        returns.append(float(episode_return[i]))
                        episode_return[i] = 0.0
                        episodes += 1
                obs, masks = next_obs, infos["action_mask"]
                step += config.workers
                env_steps_since += config.workers
                bar.update(config.workers)
                if len(buffer) >= c.learning_starts:
                    if c.prioritized:
                        buffer.beta = c.priority_beta_start + (1 - c.priority_beta_start) * min(step / config.steps, 1)
                    for _ in range(max(1, int(round(c.gradient_steps_per_env_step * config.workers)))):
                        index, batch, weights = buffer.sample(c.batch_size, learner.rng)
                        loss, td = learner.update(batch, weights, c.exploration.epsilon(step))
                        buffer.update_priorities(index, td)
                        losses.append(loss)
                        updates_since += 1
                if step >= next_eval or step >= config.steps:
                    next_eval += config.eval_every
                    elapsed = time.perf_counter() - started
                    train_wall_s += elapsed
                    _save(out, "last", learner, normalizer, config, step, {})
                    name = f"dqn:{out / 'last'}"
                    dqn = evaluate_policies(config, [name])[name]
                    score = selection_score(dqn, fsm)
                    if score > best_score:
                        best_score = score
                        _save(out, "best", learner, normalizer, config, step, {"eval": dqn, "fsm": fsm})
                    log.write({"step": step, "episodes": episodes, "train_wall_s": train_wall_s,
                               "return_mean_20": float(np.mean(returns[-20:])) if returns else None,
                               "loss_mean": float(np.mean(losses)) if losses else None,
                               "epsilon": c.exploration.epsilon(step), "env_steps_per_s": env_steps_since / elapsed,
                               "updates_per_s": updates_since / elapsed,
                               "eval_mean_speed_mps": _mean_over(dqn, "mean_speed_mps"),
                               "eval_collisions_at_fault": _mean_over(dqn, "collisions_at_fault"),
                               "fsm_mean_speed_mps": _mean_over(fsm, "mean_speed_mps"), "eval_score_mps": score})
                    log.plot(out / "learning_curve.png")
                    torch.save({"online": learner.online.state_dict(), "target": learner.target.state_dict(),
                                "optimizer": learner.optimizer.state_dict(), "rng": learner.rng,
                                "updates": learner.updates, "normalizer": normalizer.state(),
                                "buffer": buffer.state(), "step": step, "episodes": episodes,
                                "best_score": best_score, "returns": returns}, out / "state.pt")
                    bar.set_postfix(eval_speed=f"{_mean_over(dqn, 'mean_speed_mps'):.2f}",
                                    fsm=f"{_mean_over(fsm, 'mean_speed_mps'):.2f}")
                    losses, env_steps_since, updates_since, started = [], 0, 0, time.perf_counter()
    finally:
        envs.close()
    summary = {"steps": step, "episodes": episodes, "wall_s": time.perf_counter() - wall_start,
               "best_score_mps": best_score, "fsm_mean_speed_mps": _mean_over(fsm, "mean_speed_mps"),
               "last": log.rows[-1] if log.rows else None}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary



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
