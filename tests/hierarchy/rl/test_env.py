"""The Gymnasium environment on real SUMO: API conformance, determinism, bad input."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import hierarchy.rl  # noqa: F401  (registers the environments)
from hierarchy.rl.env import DriveStackEnv
from hierarchy.rl.reward import RewardConfig

IDS = ("drivestack/Highway-v0", "drivestack/Intersection-v0")


@pytest.mark.parametrize("env_id", IDS)
def test_registered_environment_passes_gymnasium_and_sb3_checks(env_id):
    env = gym.make(env_id, episode_s=10.0, warmup_s=10.0)
    try:
        check_env(env.unwrapped, skip_render_check=True)
        sb3_check_env(env.unwrapped, warn=False)
    finally:
        env.close()


def rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    observations, rewards, masks = [obs], [], [info["action_mask"]]
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        observations.append(obs)
        rewards.append(reward)
        masks.append(info["action_mask"])
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards), masks, info


def test_same_seed_same_episode_other_seed_differs():
    env = DriveStackEnv(episode_s=20.0, warmup_s=20.0)
    actions = [1, 0, 0, 2, 0, 1, 0, 0, 0, 2] * 5
    try:
        a, b, c = rollout(env, 4, actions), rollout(env, 4, actions), rollout(env, 5, actions)
    finally:
        env.close()
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not (len(a[0]) == len(c[0]) and np.array_equal(a[0], c[0]))


def test_episode_ends_by_truncation_with_metrics_and_a_mask_of_allowed_maneuvers():
    env = DriveStackEnv(episode_s=15.0, warmup_s=20.0)
    try:
        observations, rewards, masks, info = rollout(env, 1, [0] * 200)
    finally:
        env.close()
    assert info["outcome"] == "time_limit" and "metrics" in info
    assert np.all((rewards >= -1) & (rewards <= 1)) and rewards.mean() > 0.3  # keeping a free lane pays
    assert all(m.dtype == bool and m.shape == (3,) and m[0] for m in masks)
    assert observations.shape[1] == env.observation_space.shape[0]
    assert info["metrics"]["nees_mean"] is None  # no diagnostics against ground truth while training


def test_perception_diagnostics_on_request_leave_the_episode_as_it_was():
    runs = []
    for diagnostics in (False, True):
        env = DriveStackEnv(episode_s=5.0, warmup_s=10.0, perception_diagnostics=diagnostics)
        try:
            runs.append(rollout(env, 3, [0, 1, 2, 0] * 5))
        finally:
            env.close()
    (obs_off, rewards_off, _, info_off), (obs_on, rewards_on, _, info_on) = runs
    assert np.array_equal(obs_off, obs_on) and np.array_equal(rewards_off, rewards_on)
    assert info_off["metrics"]["nees_mean"] is None and info_on["metrics"]["nees_mean"] > 0.0


def test_unknown_reward_term_and_action_outside_the_space_are_errors():
    with pytest.raises(ValueError, match=r"unknown reward term\(s\) \['speeed'\]"):
        RewardConfig.from_mapping({"speeed": 1.0})
    with pytest.raises(ValueError, match=r"unknown reward term\(s\) \['colision'\]"):
        DriveStackEnv(reward={"colision": -1.0})
    env = DriveStackEnv(episode_s=5.0, warmup_s=5.0)
    try:
        env.reset(seed=0)
        with pytest.raises(ValueError, match="action 3 is outside the action space Discrete"):
            env.step(3)
    finally:
        env.close()


def test_unknown_observation_feature_is_an_error():
    from planners.tactical.observation import ObservationConfig

    with pytest.raises(ValueError, match=r"unknown observation feature\(s\) \['gap'\]"):
        ObservationConfig(features=("ego", "gap"))


def test_parallel_copies_run_in_worker_processes():
    envs = gym.make_vec("drivestack/Highway-v0", num_envs=2, vectorization_mode="async",
                        episode_s=5.0, warmup_s=5.0)
    try:
        observations, _ = envs.reset(seed=[10, 11])
        for _ in range(3):
            observations, rewards, _, _, _ = envs.step(np.array([0, 0]))
        assert observations.shape == (2, 25) and not np.array_equal(observations[0], observations[1])
    finally:
        envs.close()


def test_stepping_past_the_end_and_unknown_reset_options_are_errors():
    env = DriveStackEnv(episode_s=1.0, warmup_s=5.0)
    try:
        with pytest.raises(ValueError, match=r"unknown reset option\(s\) \['densty'\]"):
            env.reset(seed=0, options={"densty": 500.0})
        env.reset(seed=0)
        truncated = False
        while not truncated:
            _, _, _, truncated, _ = env.step(0)
        with pytest.raises(RuntimeError, match=r"the episode ended \(time_limit\): call reset\(\) before step\(\)"):
            env.step(0)
    finally:
        env.close()
