"""Regression: the shipped DQN behind the supervisor against the FSM baseline, on seeds never used in training."""

import pytest

from hierarchy.episode import RunConfig, run_episode

SEEDS = (2_000_000_000, 2_000_000_001, 2_000_000_002)  # training draws seeds below 10^9, its evaluation just above


def compare(density):
    rows = {}
    for policy in ("dqn", "fsm"):
        runs = [run_episode(RunConfig(scenario="highway", policy=policy, duration_s=120.0, density_veh_h_lane=density,
                                      seed=seed)) for seed in SEEDS]
        km = sum(r.metrics["distance_km"] for r in runs)
        rows[policy] = {
            "collisions_at_fault": sum(r.metrics["collisions_at_fault"] for r in runs),
            "mean_speed_mps": sum(r.metrics["distance_km"] for r in runs) * 1000 / sum(r.metrics["duration_s"] for r in runs),
            "lane_changes_per_km": sum(r.metrics["lane_changes_per_km"] * r.metrics["distance_km"] for r in runs) / km,
            "overrides_per_km": sum(r.metrics["overrides_per_km"] * r.metrics["distance_km"] for r in runs) / km,
        }
    print(f"\ndensity {density} veh/h/lane: {rows}")
    return rows


@pytest.mark.parametrize("density", [600.0, 1000.0])
def test_shipped_dqn_is_at_least_as_fast_as_the_fsm_and_never_at_fault(density):
    rows = compare(density)
    assert rows["dqn"]["collisions_at_fault"] == 0
    assert rows["dqn"]["mean_speed_mps"] >= rows["fsm"]["mean_speed_mps"], rows
