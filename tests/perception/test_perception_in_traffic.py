"""The sensor model and tracker in real SUMO highway traffic (medium density)."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.stats import chi2

from hierarchy.run.episode import RunConfig, ground_truth_range_m, run_episode
from perception.metrics import PerceptionEvaluator
from perception.pipeline import PerceptionConfig, SensorTracker
from perception.sensor import Fault, SensorConfig, dropout_bursts
from scenarios.scenario import load_scenario
from scenarios.world import SumoWorld, lane_following_pose

THROUGH = ("main_in", "merge", "main_mid", "diverge", "main_out")
SIGMA_M = SensorConfig().position_sigma_m
DURATION_S = 60.0


def drive(perception: SensorTracker, seed: int = 2, scramble_ids: bool = False):
    """Drive the ego along its lane at 22 m/s through medium traffic; perception and its evaluation each tick."""
    scenario = load_scenario("highway", density_veh_h_lane=1200.0, warmup_s=60.0)
    evaluator = PerceptionEvaluator(range_m=perception.config.sensor.max_range_m)
    rng = np.random.default_rng(99)
    history, degraded = [], []
    with SumoWorld(scenario, THROUGH, seed=seed) as world:
        world.start()
        for _ in range(int(DURATION_S / 0.1)):
            world.step(lane_following_pose(world, 22.0))
            truth = world.ground_truth()
            seen = replace(truth, ids=tuple(f"x{rng.integers(1e9)}" for _ in truth.ids)) if scramble_ids else truth
            tracks = perception.update(seen, world.t)
            evaluator.on_tick(truth, tracks)
            evaluator.on_raw(truth, perception.sensor.latest_measurement.z)
            history.append([(t.track_id, *t.mean) for t in tracks])
            degraded.append((world.t, perception.degraded))
    return evaluator, history, degraded


@pytest.fixture(scope="module")
def nominal():
    return drive(SensorTracker(seed=7))


def test_confirmed_tracks_are_clearly_more_accurate_than_raw_detections(nominal):
    evaluator, _, _ = nominal
    assert evaluator.error_samples > 2000
    # raw 2-D error of the detections is sigma * sqrt(2); the tracks must reach 0.6 of it or better
    assert evaluator.raw_rmse_m == pytest.approx(SIGMA_M * np.sqrt(2), rel=0.1)
    ratio = evaluator.track_rmse_m / evaluator.raw_rmse_m
    assert ratio <= 0.6, f"track/raw RMSE ratio {ratio:.2f}"


def test_the_filter_is_never_over_confident_and_at_most_1_5_times_conservative_in_traffic(nominal):
    # The time average of N NEES draws, times N, is chi-square with 4 N degrees of freedom when the
    # draws are independent; one vehicle's NEES stays correlated over about a second, so N counts
    # one draw per track-second. Traffic does not follow the filter's white-acceleration model (the
    # model's 4 m^2/s^4 is more than highway traffic needs): the filter may be conservative, by at
    # most 1.5 times in covariance, but never over-confident (the supervisor's gaps rely on it).
    evaluator, _, _ = nominal
    nees = evaluator.nees_sum / evaluator.nees_samples
    draws = evaluator.nees_samples * 0.1  # ticks of 0.1 s
    low, high = chi2.ppf([0.025, 0.975], 4 * draws) / draws
    assert low / 1.5 <= nees <= high, (nees, low, high)


def test_no_false_tracks_and_few_identity_switches(nominal):
    evaluator, _, _ = nominal
    stats = evaluator.stats(DURATION_S)
    assert stats.false_tracks <= 2
    assert evaluator.tracked_vehicles > 15
    assert evaluator.share_without_switches() >= 0.75


def test_tracks_coast_through_30_percent_dropout_bursts_without_identity_switches_for_most_vehicles():
    faults = dropout_bursts(60.0, 60.0 + DURATION_S + 1.0, fraction=0.3, burst_s=0.5)
    evaluator, _, _ = drive(SensorTracker(PerceptionConfig(sensor=SensorConfig(faults=faults)), seed=7))
    assert evaluator.tracked_vehicles > 15
    assert evaluator.share_without_switches() >= 0.75
    assert evaluator.track_rmse_m < SIGMA_M * np.sqrt(2)


def test_a_frozen_sensor_is_reported_as_degraded_perception():
    faults = (Fault("frozen", 80.0, 85.0),)  # simulation time; the drive runs from about 62 s to 122 s
    _, _, degraded = drive(SensorTracker(PerceptionConfig(sensor=SensorConfig(faults=faults)), seed=7))
    flags = {round(t, 1): flag for t, flag in degraded}
    assert not any(flag for t, flag in flags.items() if t < 80.0)
    assert all(flag for t, flag in flags.items() if 80.5 <= t < 85.0)
    assert not any(flag for t, flag in flags.items() if t >= 86.5)  # trusted again after a second of fresh frames


def test_perception_never_reads_sumo_ids(nominal):
    _, plain, _ = nominal
    _, scrambled, _ = drive(SensorTracker(seed=7), scramble_ids=True)
    assert plain == scrambled


def test_decisions_do_not_change_when_sumo_ids_are_scrambled(monkeypatch):
    config = RunConfig(scenario="highway", duration_s=15.0, density_veh_h_lane=900.0, seed=3)
    plain = run_episode(config)
    original = SumoWorld.ground_truth
    rng = np.random.default_rng(5)

    def scrambled(self):
        truth = original(self)
        return replace(truth, ids=tuple(f"id{rng.integers(1e9)}" for _ in truth.ids))

    monkeypatch.setattr(SumoWorld, "ground_truth", scrambled)
    other = run_episode(config)
    assert np.array_equal(plain.trace.x, other.trace.x) and np.array_equal(plain.trace.y, other.trace.y)


def test_on_a_free_highway_a_car_pulling_away_beyond_the_old_world_range_is_no_blind_sensor():
    # 400 veh/h/lane, seed 1,000,000,001: one car 150 m ahead pulled away; the world read SUMO's vehicles within
    # 150 m only, the front radar reaches 250 m: the car vanished from the sensor's view where the tracker still
    # expected it, the health monitor called the sensor blind (one track expected, missed 10 frames) and the stack
    # made a minimal-risk stop on a free road. The world now reads as far as the sensors reach.
    config = RunConfig(scenario="highway", policy="fsm", seed=1_000_000_001, density_veh_h_lane=400.0,
                       duration_s=90.0)
    assert ground_truth_range_m(config.world, SensorTracker()) >= SensorConfig().max_range_m
    result = run_episode(config)
    assert result.metrics["degraded_s"] == 0.0 and result.metrics["minimal_risk_maneuvers"] == 0
    as_before = run_episode(replace(config, world=replace(config.world, context_range_m=150.0)))
    assert as_before.metrics["degraded_s"] > 1.0 and as_before.metrics["minimal_risk_maneuvers"] == 1
