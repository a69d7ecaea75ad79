"""Regression: the shipped DQN behind the supervisor against the FSM baseline, on seeds never used in training."""

import pytest

from hierarchy.run.episode import RunConfig
from hierarchy.run.evaluation import evaluate

# training draws seeds below 10^9, its evaluation just above; 12 episodes because single
# episodes differ by up to 4 m/s between the two policies either way (3 were too few to tell)
SEEDS = tuple(2_000_000_000 + k for k in range(12))
DENSITIES = (600.0, 1000.0)


def compare(density):
    """The metrics of each policy over all seeds together, episodes in 2 worker processes (one SUMO each)."""
    base = RunConfig(scenario="highway", duration_s=120.0, density_veh_h_lane=density, seed=SEEDS[0])
    rows = evaluate(base, ["dqn", "fsm"], len(SEEDS), workers=2, progress=False)["policies"]
    keys = ("collisions_at_fault", "mean_speed_mps", "lane_changes_per_km", "overrides_per_km")
    print(f"\ndensity {density} veh/h/lane: " + "; ".join(f"{p}: " + ", ".join(f"{k} {m[k]:.4g}" for k in keys)
                                                      for p, m in rows.items()))
    return rows


# one test per density, each episode once; the worker pool keeps both cores busy when one test runs alone
@pytest.mark.parametrize("density", DENSITIES)
def test_shipped_dqn_is_never_at_fault_and_at_least_as_fast_as_the_fsm(density):
    rows = compare(density)
    assert {p: m["collisions_at_fault"] for p, m in rows.items()} == {"dqn": 0, "fsm": 0}, rows
    assert rows["dqn"]["mean_speed_mps"] >= rows["fsm"]["mean_speed_mps"], rows
