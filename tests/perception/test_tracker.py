import math

import numpy as np
from scipy.stats import chi2

from hierarchy.types import LEFT, RIGHT, GroundTruth, Track
from perception.health import HealthConfig
from perception.pipeline import PerceptionConfig, SensorTracker
from perception.sensor import DetectionFrame
from perception.tracker import MultiObjectTracker, TrackerConfig

R = np.diag([0.09, 0.09, 0.09, 0.09])


def frame(t, positions, velocity=(20.0, 0.0), indicators=None):
    positions = np.atleast_2d(np.asarray(positions, dtype=float))
    z = np.hstack([positions, np.tile(velocity, (len(positions), 1))])
    readings = None if indicators is None else np.asarray(indicators, dtype=int)
    return DetectionFrame(t, z, np.tile([4.5, 1.8], (len(z), 1)), R, readings)


def drive(tracker, frames):
    out = []
    for f in frames:
        tracker.step(f)
        out.append(tracker.confirmed_tracks(f.t))
    return out


def test_a_track_is_confirmed_after_3_of_4_frames_and_follows_its_target():
    tracker = MultiObjectTracker()
    out = drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0], [40.0 + 2.0 * k, 3.5]]) for k in range(10)])
    assert [len(t) for t in out[:3]] == [0, 0, 2]
    assert sorted(round(t.position[0], 1) for t in out[-1]) == [38.0, 58.0]


def test_tracks_coast_through_misses_and_are_deleted_after_the_coast_limit():
    tracker = MultiObjectTracker(TrackerConfig(coast_s=1.0))
    frames = [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(5)]
    frames += [frame(0.1 * k, np.zeros((0, 2))) for k in range(5, 14)]
    frames += [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(14, 16)]
    out = drive(tracker, frames)
    assert len(out[12]) == 1 and abs(out[12][0].position[0] - (20.0 + 2.0 * 12)) < 0.5  # coasting on prediction
    assert out[15][0].track_id == out[4][0].track_id  # recovered, same identity
    tracker = MultiObjectTracker(TrackerConfig(coast_s=1.0))
    out = drive(tracker, frames[:5] + [frame(0.1 * k, np.zeros((0, 2))) for k in range(5, 20)])
    assert out[-1] == []


def test_clutter_does_not_become_tracks():
    rng = np.random.default_rng(0)
    tracker = MultiObjectTracker()
    out = drive(tracker, [frame(0.1 * k, rng.uniform(-50, 50, size=(2, 2)), velocity=(0.0, 0.0)) for k in range(50)])
    assert all(len(t) == 0 for t in out)


def test_non_finite_measurements_are_rejected_and_counted():
    tracker = MultiObjectTracker()
    frames = [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0], [np.nan, 1.0]]) for k in range(6)]
    out = drive(tracker, frames)
    assert tracker.rejected_measurements == 6
    assert len(out[-1]) == 1 and np.all(np.isfinite(out[-1][0].mean))


def test_stale_frames_mark_perception_degraded_until_fresh_ones_flowed_for_a_second():
    tracker = MultiObjectTracker()
    frozen = frame(0.0, [[20.0, 0.0]])
    drive(tracker, [frozen] * 4)
    assert tracker.degraded and tracker.health.fault == "frozen"
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(1, 10)])
    assert tracker.degraded  # 0.8 s of fresh frames: not yet trusted again
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(10, 13)])
    assert not tracker.degraded and tracker.health.detected["frozen"] == 1


def test_a_blind_sensor_is_a_dropout_and_stays_one_while_nothing_is_seen():
    tracker = MultiObjectTracker()
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0], [40.0 + 2.0 * k, 3.5]]) for k in range(10)])
    assert not tracker.degraded
    blind = [frame(0.1 * k, np.zeros((0, 2))) for k in range(10, 60)]  # 5 s: the tracks coast, then go
    drive(tracker, blind[:2])
    assert not tracker.degraded  # two missed frames are a glitch
    drive(tracker, blind[2:])
    assert tracker.health.fault == "dropout" and not tracker.confirmed_tracks(6.0)
    # seeing again: trusted once detections have flowed for a second
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(60, 80)])
    assert not tracker.degraded


def test_a_car_seen_outside_its_tracks_gate_is_no_dropout_but_the_same_car_unseen_is():
    # town 115, dqn 3,042,082: a car braking at 4.5 m/s^2 outran its filter, one missed frame put its next
    # detections just outside the gate, and ten frames "missed" declared a blind sensor; its detections kept coming
    def seen(tracker_frames):
        tracker = MultiObjectTracker(TrackerConfig(gate_chi2=4.0))  # a narrow gate, which its coasting cannot widen
        drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(5)])
        drive(tracker, tracker_frames)
        return tracker
    # its detections 1.9 m to the side of its prediction: outside the gate, inside the 2 m where no new track starts
    beside = [frame(0.1 * k, [[20.0 + 2.0 * k, 1.9]]) for k in range(5, 17)]
    tracker = seen(beside)
    assert tracker.health.detected["dropout"] == 0
    assert seen([frame(0.1 * k, np.zeros((0, 2))) for k in range(5, 17)]).health.fault == "dropout"


def test_a_sensor_noisier_than_it_says_is_flagged_by_its_innovations():
    rng = np.random.default_rng(1)
    tracker = MultiObjectTracker()
    truth = [[20.0 + 2.0 * k, 3.5 * i] for k in range(80) for i in range(8)]
    positions = np.array(truth).reshape(80, 8, 2)
    drive(tracker, [frame(0.1 * k, positions[k] + rng.normal(0.0, 0.3, (8, 2))) for k in range(40)])
    assert not tracker.degraded
    drive(tracker, [frame(0.1 * k, positions[k] + rng.normal(0.0, 3.0, (8, 2))) for k in range(40, 80)])
    assert tracker.health.fault == "noise"


def test_tracks_are_predicted_to_the_asked_time():
    tracker = MultiObjectTracker()
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(5)])
    (now,) = tracker.confirmed_tracks(0.4 + 0.1)
    assert abs(now.position[0] - (28.0 + 2.0)) < 0.2
    assert now.covariance[0, 0] > tracker.P[0, 0, 0]


def nees_at_the_end(targets: int, steps: int, covariance_scale: float = 1.0, seed: int = 5) -> float:
    """Mean NEES over independent targets whose motion is the tracker's own model (CV, white acceleration)."""
    config = TrackerConfig()
    rng = np.random.default_rng(seed)
    dt, accel_sigma = 0.1, np.sqrt(config.accel_variance_m2ps4)
    truth = np.zeros((targets, 4))
    truth[:, 1] = 50.0 * np.arange(targets)  # far apart: association is never in doubt
    truth[:, 2] = 20.0
    tracker = MultiObjectTracker(config)
    for k in range(steps):
        if k:
            accel = rng.normal(0.0, accel_sigma, (targets, 2))  # held over the step, as the filter's Q assumes
            truth[:, :2] += truth[:, 2:] * dt + 0.5 * accel * dt ** 2
            truth[:, 2:] += accel * dt
        z = truth + rng.multivariate_normal(np.zeros(4), R, size=targets)
        tracker.step(DetectionFrame(k * dt, z, np.tile([4.5, 1.8], (targets, 1)), R))
    tracks = tracker.confirmed_tracks((steps - 1) * dt)
    assert len(tracks) == targets
    nees = []
    for track in tracks:
        error = track.mean - truth[int(round(track.mean[1] / 50.0))]
        nees.append(error @ np.linalg.solve(track.covariance * covariance_scale, error))
    return float(np.mean(nees))


def test_the_filter_is_consistent_where_its_model_is_true():
    # the mean of N independent NEES draws, times N, is chi-square with 4 N degrees of freedom
    targets = 400
    low, high = chi2.ppf([0.025, 0.975], 4 * targets) / targets
    assert low <= nees_at_the_end(targets, steps=60) <= high
    # the test has power: the same filter 2.5 times over-confident is far outside the interval
    assert nees_at_the_end(targets, steps=60, covariance_scale=1 / 2.5) > 2 * high


def test_a_track_that_stops_keeps_the_heading_it_moved_in_and_one_never_seen_moving_has_none():
    tracker = MultiObjectTracker()
    speeds = np.concatenate([np.full(10, 8.0), np.linspace(8.0, 0.0, 21), np.zeros(20)])  # north, braking, standing
    northings = 10.0 + np.concatenate([[0.0], np.cumsum(0.05 * (speeds[1:] + speeds[:-1]))])
    frames = [frame(0.1 * k, [[0.0, y]], velocity=(0.0, v)) for k, (y, v) in enumerate(zip(northings, speeds))]
    (track,) = drive(tracker, frames)[-1]
    assert track.speed_mps < 0.5 and abs(track.heading_rad - np.pi / 2) < 0.1
    (parked,) = drive(MultiObjectTracker(), [frame(0.1 * k, [[30.0, 0.0]], velocity=(0.0, 0.0)) for k in range(10)])[-1]
    assert np.isnan(parked.heading_rad)


def test_a_turn_signal_s_run_lasts_through_misses_and_short_dark_readings_and_ends_when_read_dark_longer():
    def at(k, reading):  # one car at 10 m/s; reading None: the frame misses it (occluded)
        x = [[20.0 + 1.0 * k, 0.0]]
        return frame(0.1 * k, x if reading is not None else np.zeros((0, 2)), (10.0, 0.0),
                     [reading] if reading is not None else [])
    readings = [LEFT] * 20 + [None] * 8 + [LEFT] * 2 + [0] * 3 + [LEFT] * 7  # 2 s lit, 0.8 s unseen, ...
    out = drive(MultiObjectTracker(), [at(k, r) for k, r in enumerate(readings)])
    shown = [(t[0].indicator, round(t[0].indicator_on_s, 1)) if t else None for t in out]
    assert shown[19] == (LEFT, 1.9)  # since the first frame that read it
    assert shown[27] == (0, 0.0)  # unseen for longer than the hold: it shows none ...
    assert shown[29] == (LEFT, 2.9)  # ... but the run goes on once it is read lit again
    assert shown[-1] == (LEFT, 3.9)  # three dark readings (0.3 s) are a blinker's dark half, not the end
    readings = [LEFT] * 10 + [0] * 7 + [LEFT] * 3 + [RIGHT] * 3
    out = drive(MultiObjectTracker(), [at(k, r) for k, r in enumerate(readings)])
    shown = [(t[0].indicator, round(t[0].indicator_on_s, 1)) if t else None for t in out]
    assert shown[16] == (0, 0.0) and shown[19] == (LEFT, 0.2)  # read dark 0.6 s: a new run
    assert shown[-1] == (RIGHT, 0.2)  # the other side: a new run


def test_a_sensor_blind_from_the_start_is_a_dropout_though_it_never_had_a_track_to_expect():
    rng = np.random.default_rng(5)
    tracker = MultiObjectTracker()
    cars = [[20.0 + 8.0 * i, 3.5 * (i % 3)] for i in range(13)]
    for k in range(30):  # each car seen one frame in fifteen: too seldom to confirm any
        seen = [[x + 2.0 * k, y] for x, y in cars if rng.random() < 0.07]
        tracker.step(frame(0.1 * k, seen if seen else np.zeros((0, 2))))
        if k < 19:
            assert not tracker.established and not tracker.degraded
    assert tracker.health.fault == "dropout" and not tracker.confirmed_tracks(3.0)


def test_an_empty_road_with_the_sensors_clutter_is_established_after_the_window_and_trusted():
    rng = np.random.default_rng(6)
    tracker = MultiObjectTracker()
    for k in range(100):  # the sensor model's 0.3 ghosts per frame, nothing else
        ghosts = rng.uniform(-100.0, 100.0, (rng.poisson(0.3), 2))
        tracker.step(frame(0.1 * k, ghosts, velocity=(0.0, 0.0)))
        assert tracker.established == (k >= 19) and not tracker.degraded


def test_perception_is_established_as_soon_as_a_track_is_confirmed():
    tracker = MultiObjectTracker()
    drive(tracker, [frame(0.1 * k, [[20.0 + 2.0 * k, 0.0]]) for k in range(2)])
    assert not tracker.established
    drive(tracker, [frame(0.2, [[24.0, 0.0]])])
    assert tracker.established and len(tracker.confirmed_tracks(0.2)) == 1


def test_a_car_turning_left_is_tracked_turning_left_one_driving_straight_is_not():
    """The filter's turn rate (its modes' rates by their probabilities), which the crossing check predicts along."""
    def on_circle(t, rate):  # 6 m/s on a circle turning at ``rate`` (left positive), from heading east
        heading = rate * t
        return frame(t, [[10.0 * np.sin(heading), 10.0 * (1.0 - np.cos(heading))]] if rate else [[6.0 * t, 0.0]],
                     velocity=(6.0 * np.cos(heading), 6.0 * np.sin(heading)))

    turning = drive(MultiObjectTracker(), [on_circle(0.1 * k, 0.6) for k in range(25)])[-1]
    straight = drive(MultiObjectTracker(), [on_circle(0.1 * k, 0.0) for k in range(25)])[-1]
    assert turning[0].turn_rate_radps > 0.3 and abs(straight[0].turn_rate_radps) < 0.1
    cv = drive(MultiObjectTracker(TrackerConfig(motion_model="cv")), [on_circle(0.1 * k, 0.6) for k in range(25)])[-1]
    assert cv[0].turn_rate_radps == 0.0  # a constant-velocity filter sees no turn


def health_after(scene, seed, healthy, faulty):
    """Frames ``scene(k, noise, rng)`` for (frames, noise) ``healthy`` then ``faulty``: whether the tracker was
    degraded after the healthy ones, and its fault after the faulty ones."""
    rng = np.random.default_rng(seed)
    tracker = MultiObjectTracker()
    (healthy_frames, nominal), (faulty_frames, noisy) = healthy, faulty
    for k in range(healthy_frames):
        tracker.step(scene(k, nominal, rng))
    degraded = tracker.degraded
    for k in range(healthy_frames, healthy_frames + faulty_frames):
        tracker.step(scene(k, noisy, rng))
    return degraded, tracker.health.fault


def test_clutter_and_a_queue_coming_into_view_are_no_noise_but_a_noisy_sensor_is_in_the_same_sparse_scene():
    """Scatter counts near the tracks only: two cars, a ghost a frame and six standing cars seen at once once were
    a third of the detections fitting no track (random town 43, seed 3,025,014: 1.5 s degraded, a stop)."""
    def scene(k, sigma_m, rng):
        cars = [[20.0 + 2.0 * k, 0.0, 20.0, 0.0], [60.0 - 1.5 * k, 3.5, -15.0, 0.0]]
        cars += [[150.0 + 7.0 * i, -20.0, 0.0, 0.0] for i in range(6)] if k >= 15 else []
        z = np.array(cars)
        z[:, :2] += rng.normal(0.0, sigma_m, (len(z), 2))
        ghost = [rng.uniform(-150.0, 150.0), rng.choice([-60.0, 60.0]), 0.0, 0.0]
        z = np.vstack([z, ghost])
        return DetectionFrame(0.1 * k, z, np.tile([4.5, 1.8], (len(z), 1)), R)
    for sigma_m, fault in ((0.3, None), (3.0, "noise")):
        assert health_after(scene, 7, (10, 0.3), (20, sigma_m)) == (False, fault), sigma_m


def test_a_standing_car_lies_as_its_boxes_do_a_moving_one_as_it_moves():
    """Creeping in a queue, a car's velocity says little of how it lies: its boxes' orientation does (either way)."""
    tracker = MultiObjectTracker()
    rng = np.random.default_rng(3)
    for k in range(30):  # standing, lying 32 degrees to the x axis; boxes read with 5 degrees of noise, now and then
        # the other way along it
        yaw = math.radians(32.0) + rng.normal(0.0, math.radians(5.0)) + (math.pi if k % 3 == 0 else 0.0)
        z = np.array([[20.0, 3.0, 0.0, 0.0]]) + rng.normal(0.0, 0.3, (1, 4))
        tracker.step(DetectionFrame(0.1 * k, z, np.array([[4.5, 1.8]]), R, box_yaw=np.array([yaw])))
    lying = tracker.confirmed_tracks(2.9)[0].heading_rad
    assert abs(math.remainder(lying - math.radians(32.0), math.pi)) < math.radians(5.0)
    moving = MultiObjectTracker()
    for k in range(30):  # driving along x at 10 m/s, its boxes read 20 degrees off: the velocity decides
        z = np.array([[20.0 + k, 3.0, 10.0, 0.0]])
        moving.step(DetectionFrame(0.1 * k, z, np.array([[4.5, 1.8]]), R, box_yaw=np.array([math.radians(20.0)])))
    assert abs(moving.confirmed_tracks(2.9)[0].heading_rad) < math.radians(2.0)


def test_a_sensor_blind_from_the_start_is_noticed_but_a_burst_of_clutter_on_an_empty_road_is_not():
    """Random town 63, dqn 3,026,026: no car in view and 18 ghosts in 27 frames (clutter comes at 0.3 a frame) were
    tentative tracks lost as fast as a blind sensor's; a car seen too seldom to confirm is seen again further on."""
    rng = np.random.default_rng(11)

    def ghosts(n):
        return np.column_stack([rng.uniform(-200.0, 200.0, (n, 2)), rng.normal(0.0, 1.0, (n, 2))])

    def run(frame_at):
        tracker = MultiObjectTracker()
        for k in range(40):
            z = frame_at(0.1 * k)
            tracker.step(DetectionFrame(0.1 * k, z, np.tile([4.5, 1.8], (len(z), 1)), R))
        return tracker.health.fault

    cars = np.array([[10.0 * i - 50.0, 3.5 * (i % 3), 20.0, 0.0] for i in range(12)])

    def rarely_seen(t):
        seen = cars[rng.random(len(cars)) < 0.07] + [20.0 * t, 0.0, 0.0, 0.0]
        return np.vstack([seen + rng.normal(0.0, 0.3, seen.shape), ghosts(rng.poisson(0.3))])
    assert run(lambda t: ghosts(rng.poisson(0.7))) is None
    assert run(rarely_seen) == "dropout"


def test_the_real_sensors_clutter_round_a_standing_ego_on_an_empty_road_is_no_dropout():
    """Random town 256, fsm 3,070,023: on an empty road the ghosts of the short-range fields of view fell near one
    another often enough to pass for cars seen again; a car seen again moves as it did, a ghost has any velocity."""
    def first_dropout_s(health):
        perception = SensorTracker(PerceptionConfig(tracker=TrackerConfig(health=health)), seed=38)
        empty = np.zeros(0)
        for k in range(600):
            t = 0.1 * k
            perception.update(GroundTruth(t, (), np.zeros((0, 2)), empty, empty, empty, empty, ()), t)
            if perception.degraded:
                return t
        return None
    assert first_dropout_s(HealthConfig(window_min_reborn=2, rebirth_max_velocity_change_mps=1e9)) is not None
    assert first_dropout_s(HealthConfig()) is None


def test_the_tracks_handed_on_ahead_of_the_last_frame_leave_the_filters_as_they_would_be():
    """``confirmed_tracks`` predicts every filter to the asked time and the next frame's step starts from that when
    the frame is of that time; asked for another time, or not at all, the filters end bit for bit the same."""
    rng = np.random.default_rng(3)
    frames = [frame(0.1 * k, [[20.0 + 2.0 * k + rng.normal(0, 0.3), 0.0], [45.0 + 1.9 * k, 3.5 + rng.normal(0, 0.3)]])
              for k in range(30)]
    for motion_model in ("cv", "imm"):
        asked_ahead, asked_elsewhere, never_asked = (MultiObjectTracker(TrackerConfig(motion_model=motion_model))
                                                     for _ in range(3))
        for k, f in enumerate(frames):
            for tracker in (asked_ahead, asked_elsewhere, never_asked):
                tracker.step(f)
            ahead = asked_ahead.confirmed_tracks(0.1 * (k + 1))
            asked_elsewhere.confirmed_tracks(0.1 * (k + 1) + 0.05)
        assert len(ahead) == 2 and ahead[0].position[0] > 20.0 + 2.0 * 29 + 1.0  # predicted on, past the last frame
        for name in ("x", "P", "xm", "Pm", "mu"):
            assert np.array_equal(getattr(asked_ahead, name), getattr(never_asked, name)), (motion_model, name)
            assert np.array_equal(getattr(asked_elsewhere, name), getattr(never_asked, name)), (motion_model, name)


def test_a_track_made_without_the_dataclass_init_equals_one_made_with_it():
    fields = dict(track_id=4, mean=np.arange(4.0), covariance=np.eye(4), length_m=12.0, heading_rad=0.3, indicator=LEFT)
    fast, made = Track.of_fields(**fields), Track(**fields)
    assert fast.lane_index is None and fast.width_m == 1.8 and fast.turn_rate_radps == 0.0
    assert vars(fast).keys() == vars(made).keys()
    assert all(np.array_equal(getattr(fast, name), getattr(made, name)) for name in vars(made))


def test_a_noisy_sensor_is_noticed_within_a_second_with_two_cars_in_view():
    """Round 23's fault soak, dqn 3,064,099 on town 234: standing 1.9 m behind the car ahead at a red light, two cars
    in view, a noise fault of 7 times the sigmas. The detections scattered out of the gates (the frames say the noise
    is nominal), and one that fitted turned the car ahead into one moving across the lane at 0.95 m/s, which no
    lane took: the ego set off into it. Two cars, each seen 19 frames in 20, give fewer than the two detections near
    the tracks a frame the scatter rate once waited for, so the fault went unnoticed. A healthy sensor in the same
    scene, a ghost now and then, is no noise."""
    def scene(k, factor, rng):
        cars = np.array([[10.0, 0.0, 0.0, 0.0], [17.5, 0.0, 0.0, 0.0]])
        z = cars[rng.random(2) < 0.95]
        z = z + rng.normal(0.0, 0.3 * factor, z.shape)
        if rng.random() < 0.3:
            z = np.vstack([z, [rng.uniform(-150.0, 150.0), rng.choice([-60.0, 60.0]), 0.0, 0.0]])
        return DetectionFrame(0.1 * k, z, np.tile([4.5, 1.8], (len(z), 1)), R)
    for factor, fault in ((1.0, None), (7.0, "noise")):
        assert health_after(scene, 5, (100, 1.0), (10, factor)) == (False, fault), factor
