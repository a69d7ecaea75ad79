"""The same seed gives the same metrics as recorded: refactors must not change behaviour.

``recorded_metrics.json`` holds the reproducible metrics, collisions and the ego's trace (sampled
once a second, with the exact sequence of its lanes) of a few short episodes (every built-in
scenario, each controller family, both perceptions, with and without the supervisor) and the
rewards of one Gymnasium rollout. On one machine a run repeats bit for bit; across CPUs numpy's and
torch's vector kernels differ in the last bits (AVX-512 against AVX2), so numbers are compared to
1e-6 relative (this AVX2 machine's run and the recording made on another CPU differed by less
than 1e-11 relative in 40 s), and everything discrete (outcome, collisions, lanes, counts)
exactly. A deliberate change of behaviour re-records it
(``python -m tests.regression.test_recorded_metrics``) and says why in its commit.
"""

from __future__ import annotations

import hashlib
import json
import math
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


TRACE_EVERY_TICKS = 10
REL_TOLERANCE, ABS_TOLERANCE = 1e-6, 1e-9


def trace_record(trace: EgoTrace) -> dict:
    """The ego's trace once a second, and a digest of the lanes it drove in at every tick."""
    sampled = {name: [float(v) for v in np.asarray(getattr(trace, name))[::TRACE_EVERY_TICKS]]
               for name in ("t", "x", "y", "yaw", "speed_mps", "d_m")}
    return {**sampled, "lane_ids_sha256": hashlib.sha256("|".join(trace.lane_ids).encode()).hexdigest()}


def assert_close(got, expected, where: str = "") -> None:
    """Equal in structure and in everything but floats, which agree to the tolerances above."""
    if isinstance(expected, float) and isinstance(got, (int, float)) and not isinstance(got, bool):
        assert math.isclose(got, expected, rel_tol=REL_TOLERANCE, abs_tol=ABS_TOLERANCE), f"{where}: {got} != {expected}"
    elif isinstance(expected, dict):
        assert isinstance(got, dict) and got.keys() == expected.keys(), f"{where}: keys {got} != {expected}"
        for key in expected:
            assert_close(got[key], expected[key], f"{where}.{key}")
    elif isinstance(expected, list):
        assert isinstance(got, list) and len(got) == len(expected), f"{where}: {got} != {expected}"
        for i, (g, e) in enumerate(zip(got, expected)):
            assert_close(g, e, f"{where}[{i}]")
    else:
        assert got == expected, f"{where}: {got!r} != {expected!r}"


def episode_record(spec: dict) -> dict:
    result = run_episode(RunConfig(**spec))
    return {"config": spec, "outcome": result.outcome, "metrics": reproducible_part(result.metrics),
            "collisions": [[c.t, c.other_id, c.kind, c.ego_at_fault] for c in result.collisions],
            "trace": trace_record(result.trace)}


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
    assert_close(json.loads(json.dumps(episode_record(EPISODES[index]))), expected, "episode")


def test_environment_rewards_are_as_recorded():
    assert_close(json.loads(json.dumps(env_record())), recorded()["env"], "env")


def test_the_comparison_fails_on_a_change_of_behaviour():
    episode = recorded()["episodes"][0]
    assert_close(json.loads(json.dumps(episode)), episode)
    faster = {**episode["metrics"], "mean_speed_mps": episode["metrics"]["mean_speed_mps"] + 1e-4}
    for changed in ({**episode, "outcome": "collision"}, {**episode, "metrics": faster},
                    {**episode, "trace": {**episode["trace"], "x": episode["trace"]["x"][:-1]}}):
        with pytest.raises(AssertionError):
            assert_close(changed, episode)


if __name__ == "__main__":
    RECORDED.write_text(json.dumps({"episodes": [episode_record(e) for e in EPISODES], "env": env_record()},
                                   indent=1) + "\n")
    print(f"re-recorded {RECORDED}", file=sys.stderr)
