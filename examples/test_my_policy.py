"""A user's regression test: my policy is no worse than the FSM baseline on the same seeds.

    .venv/bin/python -m pytest examples/test_my_policy.py
"""

from my_policy import overtake_when_slow

from hierarchy.run.compare import assert_no_worse_than


def test_my_policy_is_no_worse_than_the_fsm():
    result = assert_no_worse_than(overtake_when_slow, "fsm", scenario="highway", episodes=3, seed=0,
                                  density_veh_h_lane=1000.0, duration_s=40.0, workers=2,
                                  tolerances={"rms_jerk_lat_mps3": "50%"})  # 40-s episodes: lateral jerk is noisy
    assert result.seeds == (0, 1, 2)
