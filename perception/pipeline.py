"""The default perception: the object sensor feeding the multi-object tracker."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hierarchy.types import GroundTruth, SensorCoverage, Track
from perception.sensor import DetectionFrame, ObjectSensor, SensorConfig, in_view
from perception.tracker import MultiObjectTracker, TrackerConfig

VANISHED_RADIUS_M = 30.0  # as far as a car's track drives on in the ground truth's memory of where it vanished


@dataclass(frozen=True)
class PerceptionConfig:
    sensor: SensorConfig = field(default_factory=SensorConfig)
    tracker: TrackerConfig = field(default_factory=TrackerConfig)


class SensorTracker:
    """``update(ground_truth, t)``: measure with the sensor model, track, return confirmed tracks at ``t``."""

    name = "tracker"

    def __init__(self, config: PerceptionConfig = PerceptionConfig(), seed: int = 0):
        self.config = config
        self.sensor = ObjectSensor(config.sensor, seed)
        self.tracker = MultiObjectTracker(config.tracker)
        self.last_frame: DetectionFrame | None = None

    def reset(self) -> None:
        self.sensor.reset()
        self.tracker.reset()
        self.last_frame = None

    def set_time_origin(self, t_s: float) -> None:
        """Count the sensor faults' times from ``t_s`` (the episode's start)."""
        self.sensor.time_origin_s = t_s

    @property
    def coverage(self) -> SensorCoverage:
        """Where the sensor can see (the decision layers treat what lies outside as unknown)."""
        return self.config.sensor.coverage

    @property
    def degraded(self) -> bool:
        return self.tracker.degraded

    @property
    def established(self) -> bool:
        return self.tracker.established

    def update(self, ground_truth: GroundTruth, t: float) -> list[Track]:
        ego_xy, ego_yaw = ground_truth.ego_xy, ground_truth.ego_yaw
        frame = self.sensor.frame(ground_truth, ego_xy, ego_yaw, t)
        self.last_frame = frame
        vanished = ground_truth.vanished_xy

        def expected(xy: np.ndarray, width: np.ndarray) -> np.ndarray:
            seen = in_view(xy, width, ego_xy, ego_yaw, self.config.sensor, range_factor=0.9, angle_margin_rad=0.1)
            if len(vanished):  # a track predicted near where a vehicle left the simulation may be that vehicle's
                gone = np.hypot(xy[:, None, 0] - vanished[None, :, 0], xy[:, None, 1] - vanished[None, :, 1])
                seen &= gone.min(axis=1) > VANISHED_RADIUS_M
            return seen

        self.tracker.step(frame, expected)
        return self.tracker.confirmed_tracks(t)
