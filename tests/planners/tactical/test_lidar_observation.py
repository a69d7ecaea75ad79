"""The LIDAR-like scan feature of the observation and the 1D-CNN Q-network that reads it."""

import math

import numpy as np
import pytest
import torch

from hierarchy.types import EgoState, Track
from planners.tactical.dqn.checkpoint import load_checkpoint, save_checkpoint
from planners.tactical.dqn.learner import DQNConfig, DQNLearner
from planners.tactical.dqn.network import QNetwork
from planners.tactical.dqn.normalizer import RunningNormalizer
from planners.tactical.dqn.policy import observation_spec
from planners.tactical.learned import ACTIONS
from planners.tactical.observation import LIDAR_SECTORS, ObservationConfig, observe

SCAN = ObservationConfig(features=("ego", "lanes", "lidar", "route"))


def track(track_id, x, y, vx, vy=0.0):
    return Track(track_id, np.array([x, y, vx, vy], float), np.eye(4) * 0.1)


def scan_of(world):
    obs = observe(world, SCAN)
    start = SCAN.offset_of("lidar")
    return obs[start:start + LIDAR_SECTORS], obs[start + LIDAR_SECTORS:start + 2 * LIDAR_SECTORS]


def test_scan_puts_each_track_in_its_sector_with_its_distance_and_closing_speed(straight_world):
    ego = EgoState(100.0, 0.0, 0.0, 30.0)  # heading +x
    tracks = (track(1, 130.0, 0.0, 20.0),   # ahead, 30 m, slower: closing at 10 m/s
              track(2, 160.0, 0.0, 40.0),   # ahead too, farther: the sector keeps the nearer one
              track(3, 100.0, 3.5, 30.0),   # beside on the left (90 deg: sector 4)
              track(4, 60.0, 0.0, 35.0))    # behind, 40 m, faster: closing at 5 m/s
    ranges, closing = scan_of(straight_world(ego, tracks))
    assert ranges[0] == pytest.approx(30.0 / SCAN.sensor_range_m)
    assert closing[0] == pytest.approx(10.0 / SCAN.speed_scale_mps)
    assert ranges[4] == pytest.approx(3.5 / SCAN.sensor_range_m) and closing[4] == pytest.approx(0.0, abs=1e-6)
    assert ranges[8] == pytest.approx(40.0 / SCAN.sensor_range_m)
    assert closing[8] == pytest.approx(5.0 / SCAN.speed_scale_mps)
    empty = [k for k in range(LIDAR_SECTORS) if k not in (0, 4, 8)]
    assert np.all(ranges[empty] == 1.0) and np.all(closing[empty] == 0.0)


def test_scan_turns_with_the_ego(straight_world):
    ego = EgoState(100.0, 0.0, math.pi / 2, 10.0)  # heading +y: a car at +x is to its right (sector 12)
    ranges, _ = scan_of(straight_world(ego, (track(1, 110.0, 0.0, 0.0),)))
    assert ranges[12] == pytest.approx(10.0 / SCAN.sensor_range_m) and ranges.min() == ranges[12]


def test_the_default_observation_has_no_scan():
    assert "lidar" not in ObservationConfig().features
    with pytest.raises(ValueError, match="no 'lidar' feature"):
        ObservationConfig().offset_of("lidar")


def test_scan_network_is_circular_and_survives_a_checkpoint(tmp_path):
    start = SCAN.offset_of("lidar")
    torch.manual_seed(0)
    network = QNetwork(SCAN.size, 3, (32,), True, scan=(start, LIDAR_SECTORS))
    x = torch.rand(5, SCAN.size)
    rolled = x.clone()  # the scan turned by one sector: a circular convolution sees the same pattern shifted
    for block in (start, start + LIDAR_SECTORS):
        rolled[:, block:block + LIDAR_SECTORS] = torch.roll(x[:, block:block + LIDAR_SECTORS], 2, dims=1)
    features = network.scan_net(x[:, start:start + 2 * LIDAR_SECTORS].reshape(-1, 2, LIDAR_SECTORS))
    shifted = network.scan_net(rolled[:, start:start + 2 * LIDAR_SECTORS].reshape(-1, 2, LIDAR_SECTORS))
    assert torch.allclose(torch.roll(features, 1, dims=2), shifted, atol=1e-6)
    save_checkpoint(tmp_path / "scan", network, RunningNormalizer(SCAN.size), observation_spec(SCAN), ACTIONS, {})
    loaded = load_checkpoint(tmp_path / "scan")
    assert loaded.network.scan == (start, LIDAR_SECTORS) and torch.equal(loaded.network(x), network(x))


def test_the_learner_needs_a_scan_for_the_scan_network():
    with pytest.raises(ValueError, match="'lidar' feature"):
        DQNLearner(SCAN.size, 3, DQNConfig(scan_cnn=True))
    learner = DQNLearner(SCAN.size, 3, DQNConfig(scan_cnn=True, hidden=(16,)), scan=(SCAN.offset_of("lidar"), 16))
    assert learner.online.scan is not None and learner.target.scan is not None
