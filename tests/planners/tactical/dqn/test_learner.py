"""Learner units against hand-computed values."""

import numpy as np
import pytest
import torch

from planners.tactical.dqn.learner import (
    DQNConfig,
    DQNLearner,
    ExplorationSchedule,
    epsilon_greedy_probabilities,
    td_targets,
)
from planners.tactical.dqn.replay import NStepAccumulator, PrioritizedReplayBuffer, ReplayBuffer, SumTree, Transition

ALL = torch.ones((1, 3), dtype=torch.bool)


def test_double_dqn_target_uses_the_online_argmax_valued_by_the_target_network():
    online = torch.tensor([[1.0, 5.0, 2.0]])
    target = torch.tensor([[10.0, 3.0, 20.0]])
    y = td_targets(torch.tensor([1.0]), torch.tensor([0.9]), online, target, ALL, "double")
    assert y.item() == pytest.approx(1.0 + 0.9 * 3.0)  # online picks action 1; the target says 3
    y = td_targets(torch.tensor([1.0]), torch.tensor([0.9]), online, target, ALL, "q_learning")
    assert y.item() == pytest.approx(1.0 + 0.9 * 20.0)


def test_masked_actions_never_enter_the_target():
    online = torch.tensor([[1.0, 5.0, 2.0]])
    target = torch.tensor([[10.0, 3.0, 20.0]])
    mask = torch.tensor([[True, False, True]])
    assert td_targets(torch.tensor([0.0]), torch.tensor([1.0]), online, target, mask, "double").item() == 20.0
    assert td_targets(torch.tensor([0.0]), torch.tensor([1.0]), online, target, mask, "q_learning").item() == 20.0


def test_expected_sarsa_target_is_the_epsilon_greedy_expectation():
    online = torch.tensor([[1.0, 5.0, 2.0]])
    target = torch.tensor([[10.0, 3.0, 20.0]])
    p = epsilon_greedy_probabilities(online, ALL, 0.3)
    assert p.numpy() == pytest.approx(np.array([[0.1, 0.8, 0.1]]))
    y = td_targets(torch.tensor([0.0]), torch.tensor([1.0]), online, target, ALL, "expected_sarsa", 0.3)
    assert y.item() == pytest.approx(0.1 * 10 + 0.8 * 3 + 0.1 * 20)


def test_terminal_transitions_do_not_bootstrap():
    y = td_targets(torch.tensor([-1.0]), torch.tensor([0.0]), torch.ones((1, 3)), torch.full((1, 3), 50.0), ALL,
                   "double")
    assert y.item() == -1.0


def obs(k):
    return np.full(2, float(k), dtype=np.float32)


def test_n_step_returns_across_an_episode_end_by_termination():
    acc = NStepAccumulator(3, 0.5)
    mask = np.ones(3, dtype=bool)
    out = []
    for k, r in enumerate([1.0, 2.0, 4.0, 8.0]):
        out += acc.push(obs(k), 0, r, obs(k + 1), mask, terminated=(k == 3), truncated=False)
    assert [t.reward for t in out] == [1 + 0.5 * 2 + 0.25 * 4, 2 + 0.5 * 4 + 0.25 * 8, 4 + 0.5 * 8, 8.0]
    assert [t.discount for t in out] == [0.125, 0.0, 0.0, 0.0]
    assert np.array_equal(out[0].next_observation, obs(3)) and np.array_equal(out[1].next_observation, obs(4))
    assert all(t.terminated for t in out[1:]) and not out[0].terminated


def test_truncation_bootstraps_from_the_final_observation():
    acc = NStepAccumulator(3, 0.5)
    mask = np.ones(3, dtype=bool)
    out = acc.push(obs(0), 1, 1.0, obs(1), mask, False, False) + acc.push(obs(1), 2, 2.0, obs(2), mask, False, True)
    assert [t.reward for t in out] == [1 + 0.5 * 2, 2.0]
    assert [t.discount for t in out] == [0.25, 0.5]
    assert not any(t.terminated for t in out) and np.array_equal(out[1].next_observation, obs(2))


def test_sum_tree_samples_in_proportion_to_priority_and_follows_updates():
    tree = SumTree(5)
    tree.update(np.arange(5), np.array([1.0, 2.0, 3.0, 4.0, 0.0]))
    assert tree.total == 10.0
    assert [tree.find(v) for v in (0.5, 1.5, 2.9, 3.0, 5.99, 6.0, 9.99)] == [0, 1, 1, 2, 2, 3, 3]
    rng = np.random.default_rng(0)
    counts = np.bincount([tree.find(v) for v in rng.uniform(0, tree.total, 20_000)], minlength=5)
    assert counts / counts.sum() == pytest.approx([0.1, 0.2, 0.3, 0.4, 0.0], abs=0.015)
    tree.update(np.array([4]), np.array([10.0]))
    assert tree.total == 20.0 and tree.find(15.0) == 4


def transition(k):
    return Transition(obs(k), 0, float(k), obs(k + 1), np.ones(3, dtype=bool), False, 0.9)


def test_prioritized_replay_importance_weights_match_the_formula():
    buffer = PrioritizedReplayBuffer(4, 2, 3, alpha=1.0, epsilon=0.0)
    for k in range(4):
        buffer.add(transition(k))
    buffer.update_priorities(np.arange(4), np.array([1.0, 1.0, 2.0, 4.0]))
    buffer.beta = 0.5
    index, batch, weights = buffer.sample(4, np.random.default_rng(1))
    probability = np.array([1.0, 1.0, 2.0, 4.0])[index] / 8.0
    expected = (4 * probability) ** -0.5
    assert weights == pytest.approx(expected / expected.max())
    assert np.array_equal(batch["rewards"], index.astype(np.float32))


def test_uniform_replay_wraps_around_its_capacity():
    buffer = ReplayBuffer(3, 2, 3)
    for k in range(5):
        buffer.add(transition(k))
    assert len(buffer) == 3 and sorted(buffer.rewards.tolist()) == [2.0, 3.0, 4.0]


def test_action_selection_respects_the_mask_when_exploring_and_when_greedy():
    learner = DQNLearner(2, 3, DQNConfig(hidden=(8,), exploration=ExplorationSchedule(start=1.0, end=1.0)), seed=0)
    masks = np.array([[True, False, False], [False, True, True]] * 50)
    actions = learner.act(np.zeros((100, 2), dtype=np.float32), masks, step=0)
    assert np.all(masks[np.arange(100), actions])
    assert np.all(masks[np.arange(100), learner.act(np.zeros((100, 2), dtype=np.float32), masks, 0, greedy=True)])
    boltzmann = DQNLearner(2, 3, DQNConfig(hidden=(8,), exploration=ExplorationSchedule(kind="boltzmann")), seed=0)
    assert np.all(masks[np.arange(100), boltzmann.act(np.zeros((100, 2), dtype=np.float32), masks, 0)])


def test_epsilon_schedules():
    linear = ExplorationSchedule("linear", 1.0, 0.1, 100)
    assert linear.epsilon(0) == 1.0 and linear.epsilon(50) == pytest.approx(0.55)
    assert linear.epsilon(500) == pytest.approx(0.1)
    exponential = ExplorationSchedule("exponential", 1.0, 0.1, 100)
    assert exponential.epsilon(0) == 1.0 and 0.1 < exponential.epsilon(100) < 0.11


def test_an_update_moves_q_towards_the_target():
    learner = DQNLearner(2, 3, DQNConfig(hidden=(16,), learning_rate=1e-2, prioritized=False), seed=0)
    batch = {"observations": np.ones((8, 2), np.float32), "actions": np.zeros(8, np.int64),
             "rewards": np.full(8, 5.0, np.float32), "next_observations": np.ones((8, 2), np.float32),
             "discounts": np.zeros(8, np.float32), "next_masks": np.ones((8, 3), bool)}
    first, _ = learner.update(batch, np.ones(8, np.float32))
    for _ in range(200):
        loss, td = learner.update(batch, np.ones(8, np.float32))
    assert loss < first * 0.01 and np.all(np.abs(td) < 0.2)


def test_prioritized_replay_state_round_trip_keeps_the_priorities():
    buffer = PrioritizedReplayBuffer(8, 2, 3)
    for k in range(5):
        buffer.add(transition(k))
    buffer.update_priorities(np.arange(5), np.array([0.1, 0.2, 3.0, 0.4, 0.5]))
    restored = PrioritizedReplayBuffer(8, 2, 3)
    restored.load_state(buffer.state())
    assert restored.tree.total == pytest.approx(buffer.tree.total) and len(restored) == 5
    index, _, weights = restored.sample(4, np.random.default_rng(0))
    assert np.all(np.isfinite(weights)) and np.all(index < 5)
