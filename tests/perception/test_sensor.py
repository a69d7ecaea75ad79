import math
from dataclasses import fields, replace

import numpy as np
import pytest

from hierarchy.types import LEFT, RIGHT, GroundTruth
from perception.sensor import Fault, ObjectSensor, SensorConfig, dropout_bursts, visible


def truth(xy, speed=20.0, length=4.5, width=1.8, t=0.0):
    xy = np.atleast_2d(np.asarray(xy, dtype=float))
    n = len(xy)
    return GroundTruth(t, tuple(f"veh{i}" for i in range(n)), xy, np.zeros(n), np.full(n, speed), np.full(n, length),
                       np.full(n, width), tuple("lane_0" for _ in range(n)), np.zeros(2), 0.0)


def test_fields_of_view_limit_range_and_angle():
    gt = truth([[240.0, 0.0], [260.0, 0.0], [-90.0, 0.0], [-120.0, 0.0], [0.0, 20.0], [-40.0, 30.0], [10.0, 150.0],
                [10.0, -150.0], [10.0, 170.0]])
    # the last three: cross traffic 150 m off to either side is the front corner radars' (160 m), 170 m is beyond them
    assert visible(gt, np.zeros(2), 0.0, SensorConfig()).tolist() == \
        [True, False, True, False, True, False, True, True, False]


def test_the_coverage_hides_what_lies_wholly_behind_a_nearer_object():
    coverage = SensorConfig().coverage
    points = np.array([[40.0, 0.0], [40.0, 6.0], [5.0, 0.0]])
    hidden = coverage.hidden(points, np.full(3, 1.8), np.zeros(2), 0.0, np.array([[10.0, 0.0]]), np.array([2.5]))
    assert hidden.tolist() == [True, False, False]  # behind the truck; beside its shadow; in front of it
    assert not coverage.hidden(points, np.full(3, 1.8), np.zeros(2), 0.0, np.zeros((0, 2)), np.zeros(0)).any()


def test_a_car_wholly_behind_a_truck_is_occluded_but_one_beside_it_is_not():
    gt = truth([[20.0, 0.0], [50.0, 0.0], [50.0, 3.5]], width=2.5)
    assert visible(gt, np.zeros(2), 0.0, SensorConfig()).tolist() == [True, False, True]
    assert visible(gt, np.zeros(2), 0.0, SensorConfig(occlusion=False)).all()


def test_noise_has_the_configured_sigmas_and_detections_carry_no_identity():
    config = SensorConfig(clutter_per_frame=0.0, detection_probability=1.0, latency_s=0.0, occlusion=False)
    sensor = ObjectSensor(config, seed=3)
    gt = truth([[30.0 + 10 * i, 3.5 * (i % 3)] for i in range(8)])
    errors, yaw_errors = [], []
    for k in range(400):
        frame = sensor.frame(gt, np.zeros(2), 0.0, 0.1 * k)
        errors.append(frame.z - np.hstack([gt.xy, np.tile([20.0, 0.0], (8, 1))]))
        yaw_errors.append(frame.box_yaw - gt.yaw)
    errors = np.concatenate(errors)
    assert np.std(errors[:, :2]) == pytest.approx(0.3, rel=0.05)
    assert np.std(errors[:, 2:]) == pytest.approx(0.3, rel=0.05)
    assert np.std(np.concatenate(yaw_errors)) == pytest.approx(config.box_yaw_sigma_rad, rel=0.05)
    # a frame holds numbers only: no SUMO id reaches the tracker
    assert [f.name for f in fields(frame)] == ["t", "z", "size", "covariance", "indicators", "box_yaw"]
    assert all(np.issubdtype(np.asarray(getattr(frame, f.name)).dtype, np.number) for f in fields(frame))


def test_turn_signals_are_read_missing_some_inventing_none_and_leave_every_other_draw_as_it_was():
    config = SensorConfig(clutter_per_frame=0.3, latency_s=0.0, occlusion=False)
    plain = truth([[30.0, 0.0], [40.0, 3.5], [50.0, -3.5]])
    signalling = replace(plain, indicators=np.array([LEFT, 0, RIGHT]))
    with_signals, without = ObjectSensor(config, seed=5), ObjectSensor(config, seed=5)
    read = []
    for k in range(500):
        a, b = with_signals.frame(signalling, np.zeros(2), 0.0, 0.1 * k), without.frame(plain, np.zeros(2), 0.0, 0.1 * k)
        assert np.array_equal(a.z, b.z) and not b.indicators.any()
        distance = np.hypot(*(a.z[:, None, :2] - plain.xy[None]).transpose(2, 0, 1))
        read += [(int(np.argmin(d)) if d.min() < 1.5 else None, int(i)) for d, i in zip(distance, a.indicators)]
    by_car = [np.array([i for car, i in read if car == n]) for n in range(3)]
    assert set(by_car[0]) == {LEFT, 0} and np.mean(by_car[0] == LEFT) == pytest.approx(0.9, abs=0.04)
    assert set(by_car[1]) == {0} and set(by_car[2]) == {RIGHT, 0}
    assert {i for car, i in read if car is None} == {0}  # clutter signals nothing


def test_detection_probability_and_clutter_rates():
    config = SensorConfig(detection_probability=0.8, clutter_per_frame=0.5, latency_s=0.0)
    sensor = ObjectSensor(config, seed=4)
    gt = truth([[40.0, 0.0]])
    counts = [len(sensor.frame(gt, np.zeros(2), 0.0, 0.1 * k)) for k in range(2000)]
    assert np.mean(counts) == pytest.approx(0.8 + 0.5, abs=0.06)


def test_frames_arrive_after_the_latency_with_their_measurement_time():
    sensor = ObjectSensor(SensorConfig(latency_s=0.2), seed=0)
    gt = truth([[40.0, 0.0]])
    assert sensor.frame(gt, np.zeros(2), 0.0, 0.0) is None
    assert sensor.frame(gt, np.zeros(2), 0.0, 0.1) is None
    assert sensor.frame(gt, np.zeros(2), 0.0, 0.2).t == 0.0


def test_frozen_sensor_repeats_its_last_frame_and_dropout_silences_it():
    config = SensorConfig(latency_s=0.0, clutter_per_frame=0.0, detection_probability=1.0,
                          faults=(Fault("frozen", 1.0, 2.0), Fault("dropout", 3.0, 4.0)))
    sensor = ObjectSensor(config, seed=0)
    gt = truth([[40.0, 0.0]])
    frames = {round(0.1 * k, 1): sensor.frame(gt, np.zeros(2), 0.0, 0.1 * k) for k in range(45)}
    assert frames[1.5] is frames[1.0] is frames[0.9] and frames[2.0].t == 2.0
    assert len(frames[3.5]) == 0 and len(frames[4.0]) == 1


def test_dropout_bursts_cover_the_asked_fraction():
    bursts = dropout_bursts(0.0, 100.0, 0.3, burst_s=0.5)
    assert sum(b.end_s - b.start_s for b in bursts) == pytest.approx(30.0, abs=0.6)


@pytest.mark.parametrize("kwargs, message", [
    ({"position_sigma_m": 0.0}, "SensorConfig.position_sigma_m must be a finite number > 0, got 0.0"),
    ({"velocity_sigma_mps": -1.0}, "SensorConfig.velocity_sigma_mps must be a finite number > 0, got -1.0"),
    ({"detection_probability": 0.0}, r"detection_probability must lie in \(0, 1\]"),
    ({"detection_probability": 1.2}, r"detection_probability must lie in \(0, 1\]"),
])
def test_bad_sensor_config_is_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SensorConfig(**kwargs)


def test_bad_fault_is_named():
    with pytest.raises(ValueError, match="unknown fault 'blind'"):
        Fault("blind", 0.0, 1.0)
    with pytest.raises(ValueError, match="must start at a finite time >= 0 s and end after it"):
        Fault("dropout", 2.0, 1.0)
    assert math.isfinite(SensorConfig().max_range_m)
