"""The same seed gives the same metrics as recorded, bit for bit: refactors must not change behaviour.

``recorded_metrics.json`` holds the reproducible metrics, collisions and a digest of the ego's
trace of a few short episodes (every built-in scenario, each controller family, both
perceptions, with and without the supervisor) and the rewards of one Gymnasium rollout.
A deliberate change of behaviour re-records it (``python -m tests.regression.test_recorded_metrics``)
and says why in its commit.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import EgoTrace, run_episode
from hierarchy.run.metrics import reproducible_part

RECORDED = Path(__file__).with_name("recorded_metrics.json")
EPISODES = [
    dict(scenario="highway", policy="fsm", seed=7, density_veh_h_lane=1000.0, duration_s=40.0),
    dict(scenario="highway", policy="dqn", seed=11, density_veh_h_lane=1200.0, duration_s=40.0),
    dict(scenario="intersection", policy="fsm", seed=5, duration_s=40.0),
    dict(scenario="intersection", policy="sumo", seed=5, duration_s=40.0),
    dict(scenario="town", policy="fsm", seed=6, duration_s=40.0),
    dict(scenario="highway-exit", policy="random", seed=2, density_veh_h_lane=800.0, duration_s=40.0),
    dict(scenario="highway", policy="random", supervisor="none", seed=3, density_veh_h_lane=1200.0, duration_s=40.0),
    dict(scenario="highway", policy="fsm", controller="casadi-rti", seed=4, density_veh_h_lane=600.0, duration_s=20.0),
    dict(scenario="highway", policy="keep-lane", perception="oracle", controller="pure-pursuit", seed=9,
         duration_s=20.0),
]
ENV_SEED, ENV_ACTIONS = 4, [1, 0, 0, 2, 0, 1, 0, 0, 0, 2] * 5


def trace_digest(trace: EgoTrace) -> str:
    digest = hashlib.sha256()
    for column in (trace.t, trace.x, trace.y, trace.yaw, trace.speed_mps, trace.d_m):
        digest.update(np.ascontiguousarray(column, dtype=float).tobytes())
    digest.update("|".join(trace.lane_ids).encode())
    return digest.hexdigest()


def episode_record(spec: dict) -> dict:
    result = run_episode(RunConfig(**spec))
    return {"config": spec, "outcome": result.outcome, "metrics": reproducible_part(result.metrics),
            "collisions": [[c.t, c.other_id, c.kind, c.ego_at_fault] for c in result.collisions],
            "trace_sha256": trace_digest(result.trace)}


def env_record() -> dict:
    from hierarchy.rl.env import DriveStackEnv

    env = DriveStackEnv(episode_s=20.0, warmup_s=20.0)
    try:
        obs, _ = env.reset(seed=ENV_SEED)
        rewards, terms = [], []
        for action in ENV_ACTIONS:
            obs, reward, terminated, truncated, info = env.step(action)
            rewards.append(reward)
            terms.append(info["reward_terms"])
            if terminated or truncated:
                break
    finally:
        env.close()
    return {"seed": ENV_SEED, "rewards": rewards, "reward_terms": terms, "final_obs": [float(x) for x in obs]}


def recorded() -> dict:
    return json.loads(RECORDED.read_text())


@pytest.mark.parametrize("index", range(len(EPISODES)), ids=[f"{e['scenario']}-{e['policy']}" for e in EPISODES])
def test_episode_metrics_are_as_recorded(index):
    expected = recorded()["episodes"][index]
    assert expected["config"] == EPISODES[index]
    assert json.loads(json.dumps(episode_record(EPISODES[index]))) == expected


def test_environment_rewards_are_as_recorded():
    assert json.loads(json.dumps(env_record())) == recorded()["env"]


if __name__ == "__main__":
    RECORDED.write_text(json.dumps({"episodes": [episode_record(e) for e in EPISODES], "env": env_record()},
                                   indent=1) + "\n")
    print(f"re-recorded {RECORDED}", file=sys.stderr)
