"""A short real training run in SUMO: the greedy policy's return rises clearly above the untrained one's."""

import csv
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.rl.env import EnvConfig
from hierarchy.rl.evaluation import EVAL_SEED_START, greedy_return
from hierarchy.rl.reward import RewardConfig
from hierarchy.rl.training import DQNTrainer, EvaluationCallback, StateCallback, TrainConfig, train
from hierarchy.seeding import derive_seed
from planners.tactical.dqn.checkpoint import load_checkpoint
from planners.tactical.dqn.learner import DQNConfig, DQNLearner, ExplorationSchedule
from planners.tactical.dqn.normalizer import RunningNormalizer

# A small task with a clear answer: lane changes are expensive, so the best policy keeps its lane.
# With seed 17 the untrained network asks for a change to the left in every state (the supervisor's mask then
# turns it into changes to the right from the leftmost lane).
ENV = EnvConfig(episode_s=15.0, warmup_s=15.0, density_range=(300.0, 600.0), controller="pure-pursuit",
                reward=RewardConfig(speed=0.0, progress=0.0, lane_change=-0.3, override=-0.3, oscillation=0.0))
DQN = DQNConfig(hidden=(64, 64), learning_starts=200, buffer_size=5_000, batch_size=64, learning_rate=1e-3,
                exploration=ExplorationSchedule(start=1.0, end=0.05, decay_steps=600))
SEED = 17
HELD_OUT = [EVAL_SEED_START + k for k in range(2)]


def test_short_training_run_learns(tmp_path):
    untrained = DQNLearner(ENV.observation.size, 3, DQN, seed=derive_seed(SEED, "exploration"))  # as train() starts
    before = greedy_return(untrained, RunningNormalizer(ENV.observation.size), ENV, HELD_OUT)
    # 2,400 steps: after 1,200 the greedy policy still changed lanes once in the two held-out episodes on an AMD EPYC
    # (-0.75 -> -0.3, short of the +0.5 asked), where it had learned to keep its lane on the machine before; torch's
    # CPU kernels differ between processors, and so do the trained weights. After 2,400 here: -0.75 -> 0.0.
    config = TrainConfig(steps=2_400, workers=2, seed=SEED, env=ENV, dqn=DQN, eval_every=2_400, eval_episodes=1,
                         eval_duration_s=10.0)
    summary = train(config, tmp_path, progress=False)
    assert summary["steps"] >= 2_400 and (tmp_path / "learning_curve.png").exists()
    trained = load_checkpoint(tmp_path / "last")
    learner = DQNLearner(ENV.observation.size, 3, DQN, seed=0)
    learner.online = trained.network
    after = greedy_return(learner, trained.normalizer, ENV, HELD_OUT)
    # untrained: a lane change every few seconds (-0.3 each; -0.6: four in the two episodes, as many as the supervisor
    # lets start); trained: it learned to keep its lane, changing at most once in the two and half as often or less
    assert before <= -0.5, f"untrained return {before:.2f}: pick a seed whose untrained policy changes lanes"
    assert after >= -0.3 and after >= 0.5 * before, (before, after)


TIMING_COLUMNS = ("train_wall_s", "env_steps_per_s", "updates_per_s")


def test_a_resumed_run_continues_as_the_uninterrupted_one_bit_for_bit(tmp_path):
    import torch

    config = TrainConfig(steps=400, workers=2, seed=1, env=replace(ENV, episode_s=5.0, warmup_s=5.0),
                         dqn=replace(DQN, learning_starts=50), eval_every=200, eval_episodes=1, eval_duration_s=5.0)
    train(config, tmp_path / "whole", progress=False)
    resumed = tmp_path / "resumed"

    class KilledAfterTheFirstState:
        def on_step(self, trainer):
            if trainer.step >= 200:
                raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        DQNTrainer(config, resumed).learn([EvaluationCallback(200), StateCallback(200), KilledAfterTheFirstState()],
                                          progress=False)
    (resumed / "state.pt.tmp").write_bytes(b"half a state")  # what a kill while the next state was written leaves
    summary = train(config, resumed, resume=True, progress=False)
    assert summary["steps"] >= 400
    assert not (resumed / "state.pt.tmp").exists()  # written, then renamed

    def rows(run):
        with (tmp_path / run / "progress.csv").open() as f:
            return list(csv.DictReader(f))

    whole, again = rows("whole"), rows("resumed")
    assert [row["step"] for row in again] == ["200", "400"]  # counts stay integers when the log is rewritten
    assert [{k: v for k, v in row.items() if k not in TIMING_COLUMNS} for row in again] == \
        [{k: v for k, v in row.items() if k not in TIMING_COLUMNS} for row in whole]
    states = [torch.load(tmp_path / run / "state.pt", weights_only=False) for run in ("whole", "resumed")]
    for name, tensor in states[0]["online"].items():
        assert torch.equal(tensor, states[1]["online"][name]), name
    assert np.array_equal(states[0]["buffer"]["observations"], states[1]["buffer"]["observations"])
    assert states[0]["returns"] == states[1]["returns"]
    # the training wall time (no evaluation) carries on across the resume
    assert 0 < float(again[0]["train_wall_s"]) < float(again[1]["train_wall_s"])


def test_callbacks_fire_when_a_step_crosses_their_period_and_at_the_end():
    from types import SimpleNamespace

    from hierarchy.rl.training import due

    def at(step, workers=3, steps=100):
        return due(SimpleNamespace(step=step, config=SimpleNamespace(workers=workers, steps=steps)), every=10)

    assert [s for s in range(3, 100, 3) if at(s)] == [12, 21, 30, 42, 51, 60, 72, 81, 90]
    assert at(102) and not at(9)


def test_a_truncated_training_state_is_named_and_nothing_is_overwritten(tmp_path):
    config = TrainConfig(steps=200, workers=1, seed=1, env=ENV, dqn=DQN)
    (tmp_path / "state.pt").write_bytes(b"PK\x03\x04 truncated")
    with pytest.raises(ValueError, match=rf"training state {tmp_path / 'state.pt'} is truncated or corrupt"):
        DQNTrainer(config, tmp_path, resume=True)
    assert (tmp_path / "state.pt").read_bytes() == b"PK\x03\x04 truncated"
    with pytest.raises(ValueError, match="seed must be an integer"):
        TrainConfig(seed=-1)
