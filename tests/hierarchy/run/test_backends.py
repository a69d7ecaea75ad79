"""The Ray backend gives what the process pool gives: the same episodes' metrics, the same training transitions."""

import csv
import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import torch

from hierarchy.rl.env import EnvConfig
from hierarchy.rl.reward import RewardConfig
from hierarchy.rl.training import TrainConfig, train
from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import evaluate
from hierarchy.run.metrics import TIMING_KEYS, reproducible_part
from planners.tactical.dqn.learner import DQNConfig, ExplorationSchedule


def test_eval_on_a_local_ray_gives_the_metrics_of_the_process_pool(tmp_path):
    reports = {}
    for backend in ("process", "ray"):
        out = tmp_path / backend
        subprocess.run([sys.executable, "-m", "hierarchy.cli", "eval", "--policies", "fsm,random", "--episodes", "2",
                        "--workers", "2", "--duration", "8", "--density", "900", "--seed", "5", "--backend", backend,
                        "--out", str(out)], check=True, capture_output=True, timeout=240)
        reports[backend] = json.loads((out / "metrics.json").read_text())
    process, ray = reports["process"], reports["ray"]
    assert [e["seed"] for e in ray["episodes"]] == [5, 6, 5, 6]
    for policy in ("fsm", "random"):
        assert reproducible_part(ray["policies"][policy]) == reproducible_part(process["policies"][policy])
    assert [reproducible_part(e) for e in ray["episodes"]] == [reproducible_part(e) for e in process["episodes"]]
    assert ray["policies"]["fsm"]["distance_km"] > 0.05
    assert set(TIMING_KEYS) <= set(ray["policies"]["fsm"])


def test_an_address_without_the_ray_backend_is_refused_before_any_episode():
    with pytest.raises(ValueError, match="address is for the 'ray' backend"):
        evaluate(RunConfig(duration_s=1.0), ["fsm"], 1, address="auto", progress=False)
    with pytest.raises(ValueError, match="unknown backend 'dask'"):
        evaluate(RunConfig(duration_s=1.0), ["fsm"], 1, backend="dask", progress=False)
    with pytest.raises(ValueError, match="ray_address is for the 'ray' backend"):
        TrainConfig(ray_address="auto")


ENV = EnvConfig(episode_s=5.0, warmup_s=5.0, density_range=(300.0, 600.0), controller="pure-pursuit",
                reward=RewardConfig(lane_change=-0.3))
DQN = DQNConfig(hidden=(32, 32), learning_starts=40, buffer_size=1_000, batch_size=16,
                exploration=ExplorationSchedule(start=1.0, end=0.05, decay_steps=100))
TIMING_COLUMNS = ("train_wall_s", "env_steps_per_s", "updates_per_s")


def test_training_with_ray_actors_collects_what_the_worker_processes_collect(tmp_path):
    config = TrainConfig(steps=120, workers=2, seed=3, env=ENV, dqn=DQN, eval_every=120, eval_episodes=1,
                         eval_densities_veh_h_lane=(600.0,), eval_duration_s=4.0)
    for backend in ("process", "ray"):
        train(replace(config, backend=backend), tmp_path / backend, progress=False)

    def progress(run):
        with (tmp_path / run / "progress.csv").open() as f:
            return [{k: v for k, v in row.items() if k not in TIMING_COLUMNS} for row in csv.DictReader(f)]

    assert progress("ray") == progress("process") and len(progress("ray")) == 1
    states = [torch.load(tmp_path / run / "state.pt", weights_only=False) for run in ("process", "ray")]
    assert states[0]["episodes"] == states[1]["episodes"] >= 2  # episodes ended and were reset within a step
    assert np.array_equal(states[0]["buffer"]["observations"], states[1]["buffer"]["observations"])
    for name, tensor in states[0]["online"].items():
        assert torch.equal(tensor, states[1]["online"][name]), name
