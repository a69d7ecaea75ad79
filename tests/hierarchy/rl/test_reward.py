"""The reward's named terms as a pure function of one step's events (no SUMO)."""

import pytest

from hierarchy.rl.reward import RewardConfig, StepEvents, reward_terms, total_reward

SCALE = 30.0


def events(**changes) -> StepEvents:
    base = dict(speeds_mps=(30.0,) * 5, travelled_m=15.0, tick_s=0.1, lane_change=False, oscillation=False,
                overridden=False, outcome=None)
    return StepEvents(**(base | changes))


def test_driving_at_the_speed_scale_earns_the_speed_and_progress_weights():
    terms = reward_terms(events(), RewardConfig(), SCALE)
    assert terms == pytest.approx({"speed": 0.6, "progress": 0.2})
    assert total_reward(terms) == pytest.approx(0.8)


def test_progress_counts_distance_along_the_route_not_speed():
    standing_in_a_queue = reward_terms(events(travelled_m=0.0), RewardConfig(), SCALE)
    assert standing_in_a_queue["progress"] == 0.0 and standing_in_a_queue["speed"] == pytest.approx(0.6)


def test_each_event_adds_its_own_term():
    config = RewardConfig()
    terms = reward_terms(events(lane_change=True, oscillation=True, overridden=True, outcome="collision"), config, SCALE)
    assert {k: terms[k] for k in ("lane_change", "oscillation", "override", "collision")} == {
        "lane_change": config.lane_change, "oscillation": config.oscillation, "override": config.override,
        "collision": config.collision}
    assert "missed_exit" in reward_terms(events(outcome="off_road"), config, SCALE)
    assert "oscillation" not in reward_terms(events(oscillation=True), config, SCALE)  # only with a lane change


def test_the_sum_is_clipped_to_minus_one_and_one():
    crash = reward_terms(events(speeds_mps=(0.0,), travelled_m=0.0, lane_change=True, outcome="collision"),
                         RewardConfig(), SCALE)
    assert sum(crash.values()) < -1.0 and total_reward(crash) == -1.0
    assert total_reward(reward_terms(events(), RewardConfig(speed=5.0), SCALE)) == 1.0
