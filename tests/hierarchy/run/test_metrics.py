import math
from dataclasses import replace

import numpy as np
import pytest

from hierarchy.run.metrics import METRIC_KEYS, EpisodeSummary, MetricsRecorder, PerceptionStats, summarize
from hierarchy.types import Command, EgoState, GroundTruth


def summary(**changes):
    base = dict(outcome="time_limit", goal_reached=False, distance_m=2000.0, duration_s=100.0, collisions=0,
                collisions_at_fault=0, sumo_lane_contacts=0, lane_changes=4, aborted_lane_changes=1,
                overrides_by_reason={"unsafe_gap": 2},
                aeb_activations=0, degraded_s=0.0, actuator_fault_s=0.0, minimal_risk_maneuvers=0, red_light_violations=0,
                jerk_long_sq_sum=9.0, jerk_lat_sq_sum=4.0, jerk_samples=1,
                peak_lat_accel_mps2=1.5, tracking_sq_sum_m2=0.01, tracking_samples=1, solve_ms=(), controller_fallbacks=0,
                overtaken=3)
    base.update(changes)
    return EpisodeSummary(**base)


def test_every_key_is_present_and_inapplicable_ones_are_null():
    metrics = summarize([summary()])
    assert tuple(metrics) == METRIC_KEYS
    for key in ("mpc_solve_ms_p50", "mpc_solve_ms_p99", "track_rmse_m", "nees_mean", "missed_objects", "false_tracks"):
        assert metrics[key] is None


def test_rates_are_computed_over_all_episodes_together():
    a = summary(collisions=1, collisions_at_fault=1, overtaken=1, solve_ms=(1.0, 3.0))
    b = summary(distance_m=3000.0, duration_s=150.0, goal_reached=True, lane_changes=1, overrides_by_reason={"aeb": 1},
                jerk_long_sq_sum=1.0, jerk_samples=3, peak_lat_accel_mps2=2.5, solve_ms=(2.0,))
    m = summarize([a, b])
    assert m["episodes"] == 2 and m["distance_km"] == pytest.approx(5.0)
    assert m["goal_reached_rate"] == 0.5
    assert m["collisions_per_100km"] == pytest.approx(20.0)
    assert m["mean_speed_mps"] == pytest.approx(20.0)
    assert m["lane_changes_per_km"] == pytest.approx(1.0)
    assert m["overrides_by_reason"] == {"aeb": 1, "unsafe_gap": 2}
    assert m["overrides_per_km"] == pytest.approx(3 / 5)
    assert m["rms_jerk_long_mps3"] == pytest.approx(math.sqrt(10.0 / 4))
    assert m["peak_lat_accel_mps2"] == 2.5
    assert m["mpc_solve_ms_p50"] == pytest.approx(2.0)
    assert m["accuracy"] == pytest.approx(4 / 5)


def test_the_share_of_replaced_choices_is_pooled_over_every_decision():
    a = summary(tactical_decisions=30, choices_replaced={"masked_to_fsm": 9, "supervisor": 1})
    b = summary(tactical_decisions=10, choices_replaced={"nan_guard": 2})
    m = summarize([a, b])
    assert m["tactical_decisions"] == 40 and m["choice_replaced_share"] == pytest.approx(12 / 40)
    assert m["choices_replaced_by_reason"] == {"masked_to_fsm": 9, "nan_guard": 2, "supervisor": 1}
    assert summarize([summary()])["choice_replaced_share"] is None  # no decision taken: does not apply


def test_collisions_are_counted_by_kind_and_fault():
    a = summary(collisions=2, collisions_at_fault=1, collisions_by_kind={"front (at fault)": 1, "hit_from_behind": 1})
    b = summary(collisions=1, collisions_by_kind={"hit_from_behind": 1})
    assert summarize([a, b])["collisions_by_reason"] == {"front (at fault)": 1, "hit_from_behind": 2}


def test_perception_figures_when_a_tracker_reports_them():
    stats = PerceptionStats(squared_error_sum_m2=0.5, error_samples=50, nees_sum=200.0, nees_samples=50,
                            missed_objects=3, false_tracks=1)
    m = summarize([summary(perception=stats)])
    assert m["track_rmse_m"] == pytest.approx(0.1)
    assert m["nees_mean"] == pytest.approx(4.0)
    assert (m["missed_objects"], m["false_tracks"]) == (3, 1)


def test_no_distance_gives_null_rates_not_a_division_error():
    m = summarize([summary(distance_m=0.0, overtaken=0)])
    assert m["lane_changes_per_km"] is None and m["collisions_per_100km"] is None and m["accuracy"] is None


def test_empty_input_is_an_error():
    with pytest.raises(ValueError, match="at least one episode"):
        summarize([])


def test_passing_a_car_in_a_lane_to_the_left_is_an_overtake_on_the_right_and_lane_time_is_shared():
    recorder = MetricsRecorder(dt_s=0.1)
    cars = ("left_of_ego", "right_of_ego", "other_edge")
    for k in range(20):  # the ego at 30 m/s passes three cars at 20 m/s, 10 m ahead of it at first
        ego_x = 30.0 * 0.1 * k
        ego = EgoState(ego_x, -1.6, 0.0, 30.0, lane_id="e_1" if k < 15 else "e_0", lane_index=1 if k < 15 else 0)
        xy = np.array([[10.0 + 2.0 * k, 1.6], [10.0 + 2.0 * k, -4.8], [10.0 + 2.0 * k, 20.0]])
        truth = GroundTruth(0.1 * k, cars, xy, np.zeros(3), np.full(3, 20.0), np.full(3, 4.5), np.full(3, 1.8),
                            ("e_2", "e_0", "f_2"), np.array([ego_x, -1.6]), 0.0)
        recorder.on_tick(ego, None, None, Command(0.0, 0.0), truth)
    episode = recorder.finish("time_limit", (), 0)
    assert episode.overtakes_on_right == 1  # the car in e_2 only: e_0 was on its right, f_2 on another edge
    metrics = summarize([replace(episode, distance_m=1000.0)])
    assert metrics["overtakes_on_right_per_km"] == 1.0
    assert metrics["time_share_by_lane"] == {"0": 0.25, "1": 0.75}

