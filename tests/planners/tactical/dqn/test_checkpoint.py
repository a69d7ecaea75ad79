"""Checkpoints: round trip, and a clear error for each way a weights file can be wrong."""

import json

import numpy as np
import pytest
import torch

from hierarchy.types import EgoState, Maneuver
from planners.tactical.dqn.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from planners.tactical.dqn.network import QNetwork
from planners.tactical.dqn.normalizer import RunningNormalizer
from planners.tactical.dqn.policy import DQNPolicy, observation_spec
from planners.tactical.learned import ACTIONS
from planners.tactical.observation import ObservationConfig

OBS = ObservationConfig()


def write(path, hidden=(32, 32), size=OBS.size, spec=None):
    torch.manual_seed(0)
    network = QNetwork(size, 3, hidden, True)
    normalizer = RunningNormalizer(size)
    normalizer.update(np.random.default_rng(0).normal(size=(50, size)))
    save_checkpoint(path, network, normalizer, spec or observation_spec(OBS), ACTIONS, {"step": 1})
    return network


def test_round_trip_gives_the_same_q_values(tmp_path):
    network = write(tmp_path / "m")
    loaded = load_checkpoint(tmp_path / "m.pt")
    x = torch.randn(4, OBS.size)
    assert torch.equal(network(x), loaded.network(x))
    assert loaded.meta["observation"]["names"] == OBS.names() and loaded.meta["training"]["step"] == 1


def test_missing_file_is_named(tmp_path):
    with pytest.raises(CheckpointError, match=r"checkpoint file not found: .*nothing\.pt"):
        load_checkpoint(tmp_path / "nothing")


def test_corrupt_weights_and_corrupt_json_are_named(tmp_path):
    write(tmp_path / "m")
    (tmp_path / "m.pt").write_bytes(b"not a torch file")
    with pytest.raises(CheckpointError, match=r"weights file .*m\.pt is corrupt"):
        load_checkpoint(tmp_path / "m")
    write(tmp_path / "n")
    (tmp_path / "n.json").write_text("{broken")
    with pytest.raises(CheckpointError, match=r"checkpoint description .*n\.json is corrupt"):
        load_checkpoint(tmp_path / "n")


def test_weights_of_the_wrong_shape_name_the_layer(tmp_path):
    write(tmp_path / "m", hidden=(32, 32))
    meta = json.loads((tmp_path / "m.json").read_text())
    meta["network"]["hidden"] = [64, 32]
    (tmp_path / "m.json").write_text(json.dumps(meta))
    with pytest.raises(CheckpointError, match=r"layer body\.0\.weight has shape \(32, 25\), .* needs \(64, 25\)"):
        load_checkpoint(tmp_path / "m")


def test_an_observation_spec_that_does_not_fit_is_named(tmp_path):
    spec = observation_spec(OBS)
    spec["names"] = spec["names"][::-1]
    write(tmp_path / "m", spec=spec)
    with pytest.raises(CheckpointError, match="observation names .* differ from this library's"):
        DQNPolicy(tmp_path / "m")
    spec = observation_spec(OBS) | {"features": ["ego", "radar"]}
    write(tmp_path / "n", spec=spec)
    with pytest.raises(CheckpointError, match=r"unknown observation feature\(s\) \['radar'\]"):
        DQNPolicy(tmp_path / "n")


def test_nan_in_the_observation_lets_the_fallback_decide_and_is_counted(tmp_path, straight_world):
    write(tmp_path / "m")
    policy = DQNPolicy(tmp_path / "m")
    world = straight_world(EgoState(100.0, 3.5, 0.0, float("nan")))
    assert policy.act(world) in tuple(Maneuver)
    assert policy.nan_observations == 1
    fine = straight_world(EgoState(100.0, 3.5, 0.0, 25.0))
    assert policy.act(fine) in tuple(Maneuver) and policy.nan_observations == 1


def test_the_shipped_weights_load():
    policy = DQNPolicy()
    assert policy.meta["observation"]["size"] == OBS.size and policy.meta["training"]["scenario"] == "highway"
