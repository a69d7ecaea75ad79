"""Regression: the shipped DQN behind the supervisor against the FSM baseline, on seeds never used in training."""

from functools import cache

import pytest

from hierarchy.episode import RunConfig, run_episode
from hierarchy.metrics import summarize

SEEDS = (2_000_000_000, 2_000_000_001, 2_000_000_002)  # training draws seeds below 10^9, its evaluation just above


@cache
def compare(density):
    """The metrics of each policy over all seeds together (one definition: hierarchy.metrics.summarize)."""
    rows = {}
    for policy in ("dqn", "fsm"):
        runs = [run_episode(RunConfig(scenario="highway", policy=policy, duration_s=120.0, density_veh_h_lane=density,
                                      seed=seed)) for seed in SEEDS]
        rows[policy] = summarize([r.summary for r in runs])
    keys = ("collisions_at_fault", "mean_speed_mps", "lane_changes_per_km", "overrides_per_km")
    print(f"\ndensity {density} veh/h/lane: " + "; ".join(f"{p}: " + ", ".join(f"{k} {m[k]:.3g}" for k in keys)
                                                      for p, m in rows.items()))
    return rows


@pytest.mark.parametrize("density", [600.0, 1000.0])
def test_shipped_dqn_is_never_at_fault(density):
    assert compare(density)["dqn"]["collisions_at_fault"] == 0


@pytest.mark.parametrize("density", [
    pytest.param(600.0, marks=pytest.mark.xfail(
        reason="open in issue 6: at 600 veh/h/lane the shipped DQN is 0.7 % slower than the FSM (28.21 vs 28.42 m/s)",
        strict=False)),
    1000.0,
])
def test_shipped_dqn_is_at_least_as_fast_as_the_fsm(density):
    rows = compare(density)
    assert rows["dqn"]["mean_speed_mps"] >= rows["fsm"]["mean_speed_mps"], rows
