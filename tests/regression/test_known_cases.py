"""Episodes that once ended in an ego-at-fault collision: each must end without one, for every policy.

highway, seed 88000, 1,600 veh/h/lane, 120 s (stop-and-go at the on-ramp merge): the shipped DQN
changed left at 2.6 m/s, aborted before it was across, aborted the return too, and then the
re-planned reference swung right (from the old plan's lateral velocity, not the ego's) into
v85 at t = 115.3 s: a cut-in at fault. The unit tests of the two fixes are in
tests/planners/trajectory/test_planner.py (re-planning from the ego's own lateral motion) and
tests/hierarchy/test_supervisor.py (no discretionary lane change in a queue).
"""

import pytest

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode

MERGE_QUEUE = dict(scenario="highway", seed=88000, density_veh_h_lane=1600.0, duration_s=120.0)


@pytest.mark.parametrize("policy", ["dqn", "fsm", "random"])
def test_stop_and_go_at_the_merge_ends_without_an_at_fault_collision(policy):
    result = run_episode(RunConfig(policy=policy, **MERGE_QUEUE))
    assert [c for c in result.collisions if c.ego_at_fault] == []
    assert result.metrics["distance_km"] > 0.8  # it drove on through the queue
