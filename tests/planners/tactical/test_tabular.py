"""The Q-table learner: its states, its update, its file and its policy spec."""

import numpy as np
import pytest

from hierarchy.policies import resolve_policy
from planners.tactical.exploration import ExplorationSchedule
from planners.tactical.observation import ObservationConfig
from planners.tactical.tabular import (
    DEFAULT_BINS,
    Discretiser,
    TabularError,
    TabularPolicy,
    TabularQConfig,
    TabularQLearner,
    load_table,
)

OBSERVATION = ObservationConfig()
NAMES = OBSERVATION.names()


def observation(**values: float) -> np.ndarray:
    obs = np.zeros(OBSERVATION.size, dtype=np.float32)
    for name, value in values.items():
        obs[NAMES.index(name.replace("_", "[", 1) + "]")] = value
    return obs


def test_states_follow_the_binned_elements_only():
    discretiser = Discretiser(DEFAULT_BINS, OBSERVATION)
    assert discretiser.n_states == int(np.prod([len(edges) + 1 for _, edges in DEFAULT_BINS]))
    slow, fast = observation(ego_0=0.3), observation(ego_0=0.95)
    assert discretiser.states(slow)[0] != discretiser.states(fast)[0]
    other_unbinned = observation(ego_0=0.3, uncertainty_2=0.7)  # not among the bins
    assert discretiser.states(other_unbinned)[0] == discretiser.states(slow)[0]
    every = np.stack([observation(ego_0=v, gaps_4=g) for v in (0.1, 0.6, 0.8, 1.0) for g in (0.1, 0.3, 0.9)])
    assert len(set(discretiser.states(every))) == 12 and discretiser.states(every).max() < discretiser.n_states


def test_q_learning_prefers_the_rewarded_allowed_action():
    learner = TabularQLearner(TabularQConfig(learning_rate=0.5), OBSERVATION, seed=0)
    obs, mask = observation(ego_0=0.6), np.array([True, True, True])
    for _ in range(20):
        learner.update(obs, 0, 1.0, obs, mask, terminated=True)
        learner.update(obs, 2, 0.2, obs, mask, terminated=True)
    assert learner.act(obs[None], mask[None], 0, greedy=True)[0] == 0
    assert learner.act(obs[None], np.array([[False, True, True]]), 0, greedy=True)[0] == 2
    # a truncation bootstraps from the next state's best allowed value, a termination does not
    td_truncated = learner.update(observation(ego_0=0.95), 1, 0.0, obs, mask, terminated=False)
    assert td_truncated == pytest.approx(learner.config.gamma * learner.q[learner.discretiser.states(obs)[0]].max())


def test_exploration_stays_among_allowed_actions():
    learner = TabularQLearner(TabularQConfig(exploration=ExplorationSchedule(decay_steps=10)), OBSERVATION, seed=3)
    masks = np.tile([True, False, True], (200, 1))
    actions = learner.act(np.zeros((200, OBSERVATION.size)), masks, step=0)
    assert set(actions) == {0, 2}


def test_saved_table_drives_as_a_policy_and_bad_files_are_named(tmp_path):
    learner = TabularQLearner(TabularQConfig(), OBSERVATION)
    obs = observation(ego_0=0.6)
    learner.update(obs, 2, 1.0, obs, np.ones(3, bool), terminated=True)
    path = learner.save(tmp_path / "table")
    loaded = load_table(path)
    assert np.array_equal(loaded.q, learner.q) and loaded.config.bins == learner.config.bins
    policy = resolve_policy(f"tabular:{tmp_path / 'table'}")
    assert isinstance(policy, TabularPolicy) and policy._choose(obs, np.ones(3, bool)) == 2
    with pytest.raises(TabularError, match="not found"):
        load_table(tmp_path / "missing.npz")
    (tmp_path / "junk.npz").write_text("not a table")
    with pytest.raises(TabularError, match="junk.npz"):
        load_table(tmp_path / "junk.npz")
    with pytest.raises(TabularError, match="made for observation"):
        load_table(path, ObservationConfig(features=("ego", "lanes", "gaps")))


def test_bad_bins_are_rejected():
    with pytest.raises(ValueError, match="increasing"):
        TabularQConfig(bins=(("ego[0]", (0.5, 0.2)),))
    with pytest.raises(TabularError, match="speed"):
        Discretiser((("speed", (0.5,)),), OBSERVATION)
