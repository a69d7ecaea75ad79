"""Training the DQN tactical policy, split as Stable-Baselines3 splits ``learn``: collect, update, callbacks.

``DQNTrainer.learn`` repeats ``collect`` (one step of every environment, in ``workers``
processes with one SUMO each, or Ray actors with ``backend="ray"``, transitions into the replay buffer) and ``update`` (the
gradient steps due), then hands the trainer to its callbacks. The default callbacks, every
``eval_every`` steps and at the end: ``EvaluationCallback`` saves ``last``, drives it and
the FSM baseline on held-out seeds, keeps ``best`` (the checkpoint that beats the FSM by
the most at its worst evaluation density, with no at-fault collision) and writes a row of
``progress.csv`` and the learning curve; ``StateCallback`` writes ``state.pt`` (every ``checkpoint_every`` steps,
by default after each evaluation; write-then-rename, so a kill mid-write keeps the last one), all that
``resume=True`` needs to continue (weights, optimiser, replay, random states, counters). A SUMO episode in
progress cannot be saved, so at every save the running episodes end as truncations (bootstrapped from
where they stand) and new ones start from seeds of the run seed and the step: a resumed run starts the
very same episodes, and continues bit for bit as the uninterrupted run does.

Collection uses same-step autoreset, so that a transition that ends an episode keeps its
true final observation: a time-limit truncation bootstraps from it, a termination does not.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from contextlib import AbstractContextManager, nullcontext
from dataclasses import asdict, dataclass, field
from functools import partial
from pathlib import Path
from typing import Protocol

import gymnasium as gym
import numpy as np
import torch
from tqdm import tqdm

from hierarchy.rl.env import DriveStackEnv, EnvConfig
from hierarchy.rl.evaluation import TRAINING_SEED_LIMIT, evaluate_policies, evaluation_row
from hierarchy.rl.log import TrainingLog
from hierarchy.rl.ray_envs import RayVectorEnv
from hierarchy.run.backends import BACKENDS, import_ray, ray_session
from hierarchy.seeding import derive_seed
from planners.tactical.dqn.checkpoint import save_checkpoint
from planners.tactical.dqn.learner import DQNConfig, DQNLearner
from planners.tactical.dqn.normalizer import RunningNormalizer
from planners.tactical.dqn.policy import observation_spec
from planners.tactical.dqn.replay import NStepAccumulator, PrioritizedReplayBuffer, ReplayBuffer
from planners.tactical.learned import ACTIONS
from planners.tactical.observation import LIDAR_SECTORS
from scenarios.world import check_seed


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
    checkpoint_every: int | None = None  # steps between saves of state.pt; None: at every evaluation
    backend: str = "process"  # or "ray": environments as Ray actors, evaluations as Ray tasks
    ray_address: str | None = None  # a Ray cluster; None: a local Ray

    def __post_init__(self) -> None:
        if self.backend not in BACKENDS:
            raise ValueError(f"TrainConfig: unknown backend '{self.backend}': available: {', '.join(BACKENDS)}")
        if self.ray_address and self.backend != "ray":
            raise ValueError("TrainConfig: ray_address is for the 'ray' backend")
        if self.steps < 1 or self.workers < 1 or self.eval_every < 1 or self.eval_episodes < 1 \
                or (self.checkpoint_every is not None and self.checkpoint_every < 1):
            raise ValueError("TrainConfig: steps, workers, eval_every, eval_episodes and checkpoint_every must be at "
                             "least 1")
        check_seed(self.seed)
        if not self.eval_densities_veh_h_lane or min(self.eval_densities_veh_h_lane) <= 0:
            raise ValueError(f"TrainConfig: eval_densities_veh_h_lane must be one or more densities > 0, got "
                             f"{self.eval_densities_veh_h_lane}")


class TrainingCallback(Protocol):
    """Called after every collect-and-update step of ``DQNTrainer.learn``."""

    def on_step(self, trainer: DQNTrainer) -> None: ...


def _mean_over(results: dict[float, dict], key: str) -> float:
    return float(np.mean([m[key] for m in results.values()]))


class DQNTrainer:
    """The learner, its replay buffer and normaliser, the parallel environments and the counters of one training run."""

    def __init__(self, config: TrainConfig, out: Path, resume: bool = False, fsm: dict[float, dict] | None = None):
        self.config, self.out = config, out
        out.mkdir(parents=True, exist_ok=True)
        c, observation = config.dqn, config.env.observation
        size = observation.size
        scan = (observation.offset_of("lidar"), LIDAR_SECTORS) if "lidar" in observation.features else None
        self.learner = DQNLearner(size, len(ACTIONS), c, seed=derive_seed(config.seed, "exploration"), scan=scan)
        buffer_cls = PrioritizedReplayBuffer if c.prioritized else ReplayBuffer
        self.buffer = buffer_cls(c.buffer_size, size, len(ACTIONS), **({"alpha": c.priority_alpha} if c.prioritized else {}))
        self.normalizer = RunningNormalizer(size)
        self.step, self.episodes, self.best_score, self.returns = 0, 0, -math.inf, []
        self.losses: list[float] = []  # since the last evaluation
        self.train_wall_s: float | None = None  # collection and updates only; from state.pt on a resume
        if resume:
            self._load_state(out / "state.pt")
        self.log = TrainingLog(out, resume)
        if self.train_wall_s is None:  # a fresh run, or a state written before it kept the training time
            self.train_wall_s = (self.log.rows[-1].get("train_wall_s") or 0.0) if self.log.rows else 0.0
        (out / "config.json").write_text(json.dumps(asdict(config), indent=2, default=str) + "\n")
        self.fsm = self._fsm_reference(resume, fsm)
        self.env_steps_since = self.updates_since = 0
        self._since = time.perf_counter()  # start of the training time not yet added to train_wall_s

    # --- state ---------------------------------------------------------------------------------

    def _load_state(self, path: Path) -> None:
        try:
            state = torch.load(path, weights_only=False)
        except Exception as err:  # noqa: BLE001 - torch raises many kinds for a damaged file
            raise ValueError(f"training state {path} is truncated or corrupt ({err}); remove it to start afresh") from err
        learner = self.learner
        learner.online.load_state_dict(state["online"])
        learner.target.load_state_dict(state["target"])
        learner.optimizer.load_state_dict(state["optimizer"])
        learner.rng, learner.updates = state["rng"], state["updates"]
        self.normalizer = RunningNormalizer.from_state(state["normalizer"])
        self.buffer.load_state(state["buffer"])
        self.step, self.episodes = state["step"], state["episodes"]
        self.best_score, self.returns = state["best_score"], state["returns"]
        self.train_wall_s = state.get("train_wall_s")
        self.losses = state.get("losses", [])

    def save_state(self) -> None:
        """``state.pt``: everything ``resume=True`` continues from, written whole or not at all (a kill while it is
        written leaves the previous one)."""
        learner = self.learner
        path = self.out / "state.pt"
        tmp = path.with_name("state.pt.tmp")
        elapsed = time.perf_counter() - self._since  # training time since the clock last paused
        torch.save({"online": learner.online.state_dict(), "target": learner.target.state_dict(),
                    "optimizer": learner.optimizer.state_dict(), "rng": learner.rng, "updates": learner.updates,
                    "normalizer": self.normalizer.state(), "buffer": self.buffer.state(), "step": self.step,
                    "episodes": self.episodes, "best_score": self.best_score, "returns": self.returns,
                    "losses": self.losses, "train_wall_s": self.train_wall_s + elapsed}, tmp)
        tmp.replace(path)

    def save_checkpoint(self, name: str, extra: dict | None = None) -> Path:
        """The greedy policy as a checkpoint ``out/name`` (``dqn:out/name`` runs it)."""
        return save_checkpoint(self.out / name, self.learner.online, self.normalizer,
                               observation_spec(self.config.env.observation), ACTIONS,
                               {"step": self.step, "seed": self.config.seed, "scenario": self.config.env.scenario,
                                **(extra or {})})

    def _fsm_reference(self, resume: bool, given: dict[float, dict] | None) -> dict[float, dict]:
        """The FSM's metrics on the held-out seeds: measured once per training run (or given, by runs that share the
        evaluation), kept in ``fsm.json``."""
        path = self.out / "fsm.json"
        if given is not None:
            fsm = given
        elif resume and path.exists():
            fsm = {float(d): m for d, m in json.loads(path.read_text()).items()}
        else:
            fsm = evaluate_policies(self.config, ["fsm"])["fsm"]
        path.write_text(json.dumps(fsm, indent=2) + "\n")
        return fsm

    # --- collect and update --------------------------------------------------------------------

    def open_environments(self) -> None:
        """Start the worker processes (or Ray actors) and their first episodes."""
        if self.config.backend == "ray":
            self.envs = RayVectorEnv(self.config.env, self.config.workers, import_ray())
        else:
            self.envs = gym.vector.AsyncVectorEnv([partial(DriveStackEnv, self.config.env)] * self.config.workers,
                                                  context="spawn", autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
        self.start_episodes()

    def start_episodes(self) -> None:
        """New episodes in every environment, their seeds drawn from the run seed and the step reached."""
        config = self.config
        rng = np.random.default_rng(derive_seed(config.seed + self.step, "traffic"))
        first_seeds = [int(s) for s in rng.integers(TRAINING_SEED_LIMIT, size=config.workers)]
        self.obs, infos = self.envs.reset(seed=first_seeds)
        self.masks = infos["action_mask"]
        self.accumulators = [NStepAccumulator(config.dqn.n_step, config.dqn.gamma) for _ in range(config.workers)]
        self.episode_return = np.zeros(config.workers)

    def end_episodes(self) -> None:
        """End the running episodes as truncations: their pending n-step transitions into the buffer."""
        for i, accumulator in enumerate(self.accumulators):
            for t in accumulator.flush(self.normalizer(self.obs[i]), self.masks[i]):
                self.buffer.add(t)

    def collect(self) -> None:
        """One step of every environment with the exploring policy; n-step transitions into the replay buffer."""
        normalizer, workers = self.normalizer, self.config.workers
        normalizer.update(self.obs)
        actions = self.learner.act(normalizer(self.obs), self.masks, self.step)
        next_obs, rewards, terminated, truncated, infos = self.envs.step(actions)
        for i in range(workers):
            done = bool(terminated[i] or truncated[i])
            final_obs = infos["final_obs"][i] if done else next_obs[i]
            final_mask = infos["final_info"]["action_mask"][i] if done else infos["action_mask"][i]
            for t in self.accumulators[i].push(normalizer(self.obs[i]), int(actions[i]), float(rewards[i]),
                                               normalizer(final_obs), final_mask, bool(terminated[i]),
                                               bool(truncated[i])):
                self.buffer.add(t)
            self.episode_return[i] += rewards[i]
            if done:
                self.returns.append(float(self.episode_return[i]))
                self.episode_return[i] = 0.0
                self.episodes += 1
        self.obs, self.masks = next_obs, infos["action_mask"]
        self.step += workers
        self.env_steps_since += workers

    def update(self) -> None:
        """The gradient steps due after a collection step, once the buffer holds ``learning_starts`` transitions."""
        c, buffer = self.config.dqn, self.buffer
        if len(buffer) < c.learning_starts:
            return
        if c.prioritized:
            buffer.beta = c.priority_beta_start + (1 - c.priority_beta_start) * min(self.step / self.config.steps, 1)
        for _ in range(max(1, int(round(c.gradient_steps_per_env_step * self.config.workers)))):
            index, batch, weights = buffer.sample(c.batch_size, self.learner.rng)
            loss, td = self.learner.update(batch, weights, c.exploration.epsilon(self.step))
            buffer.update_priorities(index, td)
            self.losses.append(loss)
            self.updates_since += 1

    # --- evaluation --------------------------------------------------------------------------

    def pause_clock(self) -> float:
        """Add the training time since the last pause to ``train_wall_s``; returns that interval (s)."""
        elapsed = time.perf_counter() - self._since
        self.train_wall_s += elapsed
        return elapsed

    def resume_clock(self, after_evaluation: bool = True) -> None:
        """Restart the training clock and the throughput counters (and the losses, after an evaluation)."""
        if after_evaluation:
            self.losses = []
        self.env_steps_since, self.updates_since = 0, 0
        self._since = time.perf_counter()

    def evaluate(self) -> dict[float, dict]:
        """Save ``last`` and drive it on the held-out seeds at every evaluation density."""
        name = f"dqn:{self.out / 'last'}"
        self.save_checkpoint("last")
        return evaluate_policies(self.config, [name])[name]

    # --- the loop -------------------------------------------------------------------------------

    def learn(self, callbacks: Sequence[TrainingCallback] = (), progress: bool = True) -> dict:
        """Collect, update and call back until ``config.steps``; returns the run's summary."""
        wall_start = time.perf_counter()
        with backend_session(self.config):
            self.open_environments()
            self.resume_clock(after_evaluation=False)
            try:
                with tqdm(total=self.config.steps, initial=self.step, desc="training", disable=not progress) as bar:
                    self.bar = bar
                    while self.step < self.config.steps:
                        self.collect()
                        self.update()
                        bar.update(self.config.workers)
                        for callback in callbacks:
                            callback.on_step(self)
            finally:
                self.envs.close()
        summary = {"steps": self.step, "episodes": self.episodes, "wall_s": time.perf_counter() - wall_start,
                   "best_score_mps": self.best_score, "fsm_mean_speed_mps": _mean_over(self.fsm, "mean_speed_mps"),
                   "last": self.log.rows[-1] if self.log.rows else None}
        (self.out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
        return summary


def due(trainer: DQNTrainer, every: int) -> bool:
    """Whether the step just taken crossed a multiple of ``every``, or ended the run."""
    workers = trainer.config.workers
    return trainer.step // every > (trainer.step - workers) // every or trainer.step >= trainer.config.steps


class EvaluationCallback:
    """Every ``every`` steps: evaluate ``last`` beside the FSM, keep ``best``, log a row and draw the curve."""

    def __init__(self, every: int):
        self.every = every

    def on_step(self, trainer: DQNTrainer) -> None:
        if not due(trainer, self.every):
            return
        elapsed = trainer.pause_clock()
        dqn = trainer.evaluate()
        row = evaluation_row(trainer.step, trainer.train_wall_s, dqn, trainer.fsm)
        score = row["eval_score_mps"]
        if score > trainer.best_score:
            trainer.best_score = score
            trainer.save_checkpoint("best", {"eval": dqn, "fsm": trainer.fsm})
        c, returns, losses = trainer.config.dqn, trainer.returns, trainer.losses
        trainer.log.write({**row,
                           "episodes": trainer.episodes,
                           "return_mean_20": float(np.mean(returns[-20:])) if returns else None,
                           "loss_mean": float(np.mean(losses)) if losses else None,
                           "epsilon": c.exploration.epsilon(trainer.step),
                           "env_steps_per_s": trainer.env_steps_since / elapsed,
                           "updates_per_s": trainer.updates_since / elapsed})
        trainer.log.plot(trainer.out / "learning_curve.png")
        trainer.bar.set_postfix(eval_speed=f"{_mean_over(dqn, 'mean_speed_mps'):.2f}",
                                fsm=f"{_mean_over(trainer.fsm, 'mean_speed_mps'):.2f}")
        trainer.resume_clock()


class StateCallback:
    """Every ``every`` steps: end the episodes, write ``state.pt`` and start new ones (after the evaluation of the
    same step, so the state holds its best score)."""

    def __init__(self, every: int):
        self.every = every

    def on_step(self, trainer: DQNTrainer) -> None:
        if due(trainer, self.every):
            trainer.end_episodes()
            trainer.save_state()
            if trainer.step < trainer.config.steps:
                trainer.start_episodes()


def backend_session(config: TrainConfig) -> AbstractContextManager:
    """The Ray session a training on the 'ray' backend runs in (local: a CPU for each environment actor and each
    evaluation task, which run in turn); nothing for the process backend."""
    if config.backend != "ray":
        return nullcontext()
    return ray_session(num_cpus=2 * config.workers, address=config.ray_address)


def train(config: TrainConfig, out: Path, resume: bool = False, progress: bool = True,
          fsm: dict[float, dict] | None = None) -> dict:
    """Train with the default callbacks; returns a summary (steps, wall time, final and best evaluation). ``fsm``: the
    FSM's metrics on this evaluation, when already measured."""
    with backend_session(config):
        trainer = DQNTrainer(config, out, resume, fsm)
        return trainer.learn([EvaluationCallback(config.eval_every),
                              StateCallback(config.checkpoint_every or config.eval_every)], progress)
