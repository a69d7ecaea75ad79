"""The FSM baseline and a random policy behind the supervisor, on the highway at medium density (real SUMO)."""

import numpy as np
import pytest

from hierarchy.run.episode import RunConfig, run_episode

SEEDS = (0, 1, 2)
DENSITY = 800.0


def episodes(policy, supervisor="safety", scenario="highway", duration_s=120.0, seeds=SEEDS):
    return [run_episode(RunConfig(scenario=scenario, policy=policy, supervisor=supervisor, duration_s=duration_s,
                                  density_veh_h_lane=DENSITY, seed=seed)) for seed in seeds]


@pytest.fixture(scope="module")
def fsm_runs():
    return episodes("fsm")


def test_fsm_has_no_ego_at_fault_collision(fsm_runs):
    assert sum(r.metrics["collisions_at_fault"] for r in fsm_runs) == 0


def test_fsm_overtakes_slower_traffic(fsm_runs):
    ego = np.mean([r.metrics["mean_speed_mps"] for r in fsm_runs])
    traffic = np.mean([r.traffic_mean_speed_mps for r in fsm_runs])
    assert ego > traffic + 1.0, (ego, traffic)
    assert all(r.metrics["lane_changes_per_km"] > 0 for r in fsm_runs)


def test_fsm_takes_the_off_ramp_when_its_route_says_so():
    (result,) = episodes("fsm", scenario="highway-exit", duration_s=150.0, seeds=(0,))
    assert result.outcome == "goal" and result.trace.lane_ids[-1].startswith("offramp")


def test_random_policy_behind_the_supervisor_causes_no_collision():
    runs = episodes("random")
    assert sum(r.metrics["collisions_at_fault"] for r in runs) == 0
    assert sum(r.metrics["overrides_per_km"] for r in runs) > 0  # the supervisor had work to do


def test_random_policy_without_the_supervisor_collides():
    runs = episodes("random", supervisor="none")
    assert sum(r.metrics["collisions_at_fault"] for r in runs) >= 2
