"""Keep-right rules in real traffic: the supervisor's switch, measured by the overtakes-on-the-right metric."""

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from hierarchy.supervisor import SupervisorConfig

EPISODE = dict(scenario="highway", policy="fsm", seed=7000, density_veh_h_lane=1200.0, duration_s=40.0)


def test_with_keep_right_rules_the_fsm_no_longer_overtakes_on_the_right():
    free = run_episode(RunConfig(**EPISODE))
    ruled = run_episode(RunConfig(**EPISODE, safety=SupervisorConfig(keep_right=True)))
    assert free.summary.overtakes_on_right >= 1  # 5 on this seed with free lane choice
    assert ruled.summary.overtakes_on_right == 0
    assert ruled.metrics["collisions_at_fault"] == 0 and ruled.metrics["distance_km"] > 0.8
