"""Perception cost per tick against the number of objects in range, and tracking accuracy in SUMO traffic.

    python bench/perception.py --json runs/bench/perception.json

Cost: the sensor model and tracker on synthetic traffic of 10, 20, 50 and 100 vehicles
around the ego (CPU time per tick once the tracks are established), beside filterpy's
one-object-per-track filters doing the predict and update alone for 20 tracks, with the same
motion model: an ``IMMEstimator`` of the three modes for the IMM tracker (the default), a
``KalmanFilter`` for the constant-velocity one.
Accuracy: confirmed-track and raw-detection position RMSE and the NEES on the highway at
1,200 veh/h/lane, the ego riding its lane at 22 m/s.
"""

from __future__ import annotations

import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from filterpy.kalman import IMMEstimator, KalmanFilter

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, write_figures  # noqa: E402
from hierarchy.types import GroundTruth  # noqa: E402
from perception import imm, kalman  # noqa: E402
from perception.imm import ImmConfig  # noqa: E402
from perception.metrics import PerceptionEvaluator  # noqa: E402
from perception.pipeline import PerceptionConfig, SensorTracker  # noqa: E402
from perception.sensor import SensorConfig  # noqa: E402
from perception.tracker import TrackerConfig  # noqa: E402
from scenarios.scenario import load_scenario  # noqa: E402
from scenarios.world import SumoWorld, lane_following_pose  # noqa: E402

THROUGH = ("main_in", "merge", "main_mid", "diverge", "main_out")


def synthetic_traffic(n: int, t: float, rng_seed: int = 0, speed_mps: float = 22.0) -> GroundTruth:
    """n vehicles on 3 lanes within 60 m ahead and behind, spaced so that none hides another, all of them and the
    ego driving at ``speed_mps`` (what the sensor measures is how they move: the tracks confirm and stay)."""
    rng = np.random.default_rng(rng_seed)
    lanes = np.arange(n) % 3
    x = np.linspace(-55.0, 55.0, n) + rng.uniform(-0.5, 0.5, n) + speed_mps * t
    xy = np.stack([x, 3.5 * (lanes - 1)], axis=1)
    return GroundTruth(t, tuple(f"v{i}" for i in range(n)), xy, np.zeros(n), np.full(n, speed_mps), np.full(n, 4.5),
                       np.full(n, 1.8), tuple("lane" for _ in range(n)), np.array([speed_mps * t, 0.0]), 0.0)


def per_tick_ms(n: int, ticks: int, motion_model: str = "imm") -> float:
    perception = SensorTracker(PerceptionConfig(sensor=replace(SensorConfig(), occlusion=False),
                                                tracker=TrackerConfig(motion_model=motion_model)), seed=0)
    times = []
    for k in range(ticks):
        truth = synthetic_traffic(n, 0.1 * k)
        start = time.thread_time()
        perception.update(truth, 0.1 * k)
        times.append(time.thread_time() - start)
    return float(np.median(times[10:]) * 1e3)


def _filterpy_filter(F: np.ndarray, Q: np.ndarray) -> KalmanFilter:
    kf = KalmanFilter(dim_x=4, dim_z=4)
    kf.F, kf.Q, kf.H, kf.R = F, Q, np.eye(4), np.eye(4) * 0.09
    return kf


def filterpy_per_tick_ms(tracks: int, ticks: int, motion_model: str = "cv") -> float:
    """Predict and update of ``tracks`` separate filterpy filters, no association (the reference's floor): a
    ``KalmanFilter`` each for "cv", an ``IMMEstimator`` of the tracker's three modes each for "imm"."""
    Q = kalman.process_noise(0.1, 4.0)
    if motion_model == "cv":
        filters = [_filterpy_filter(kalman.transition(0.1), Q) for _ in range(tracks)]
    else:
        config = ImmConfig()
        modes = ((0.0, 1.0), (config.turn_rate_radps, config.turn_noise_factor),
                 (-config.turn_rate_radps, config.turn_noise_factor))
        filters = [IMMEstimator([_filterpy_filter(imm.turn_transition(0.1, w), Q * noise) for w, noise in modes],
                                config.initial_probabilities(), config.switching()) for _ in range(tracks)]
    z = np.zeros(4)
    start = time.thread_time()
    for _ in range(ticks):
        for kf in filters:
            kf.predict()
            kf.update(z)
    return (time.thread_time() - start) / ticks * 1e3


def tracking_in_traffic(seconds: float, seed: int) -> dict:
    perception = SensorTracker(seed=7)
    evaluator = PerceptionEvaluator(range_m=perception.config.sensor.max_range_m)
    scenario = load_scenario("highway", density_veh_h_lane=1200.0, warmup_s=60.0)
    with SumoWorld(scenario, THROUGH, seed=seed) as world:
        world.start()
        for _ in range(int(seconds / 0.1)):
            world.step(lane_following_pose(world, 22.0))
            truth = world.ground_truth()
            evaluator.on_tick(truth, perception.update(truth, world.t))
            evaluator.on_raw(truth, perception.sensor.latest_measurement.z)
    return {"track_rmse_m": evaluator.track_rmse_m, "raw_rmse_m": evaluator.raw_rmse_m,
            "track_over_raw": evaluator.track_rmse_m / evaluator.raw_rmse_m,
            "nees_mean": evaluator.nees_sum / evaluator.nees_samples,
            "identity_switches": evaluator.identity_switches, "tracked_vehicles": evaluator.tracked_vehicles}


def main() -> None:
    args = bench_parser(__doc__.splitlines()[0]).parse_args()
    ticks, seconds = (30, 5.0) if args.smoke else (300, 60.0)
    figures = {"per_tick_ms": {str(n): per_tick_ms(n, ticks) for n in (10, 20, 50, 100)},
               "cv_per_tick_ms_20": per_tick_ms(20, ticks, "cv"),
               "filterpy_20_tracks_ms": filterpy_per_tick_ms(20, ticks),
               "filterpy_imm_20_tracks_ms": filterpy_per_tick_ms(20, ticks, "imm")}
    # the whole tick (sensor, association, filters) against filterpy's filters alone, the same motion model
    figures["imm_over_filterpy_imm"] = figures["per_tick_ms"]["20"] / figures["filterpy_imm_20_tracks_ms"]
    figures["cv_over_filterpy_cv"] = figures["cv_per_tick_ms_20"] / figures["filterpy_20_tracks_ms"]
    figures.update(tracking_in_traffic(seconds, args.seed + 2))
    write_figures(figures, args.json)


if __name__ == "__main__":
    main()
