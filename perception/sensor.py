"""Object-level sensor model (fused radar and camera) over SUMO ground truth.

Each field of view sees vehicles within its range and angle; a vehicle whose angular
extent lies wholly behind a nearer vehicle's is occluded. Seen vehicles are detected
with a probability below one, with Gaussian noise on position, velocity and box size;
clutter adds false detections; every frame reaches the tracker after a latency.
Detections carry no identity; each carries the turn signal the camera reads (a lit one is
missed with ``indicator_miss_probability``, none is invented) and the orientation of its box (which
way along it the front is the box does not say), each from a random stream of its own so that the
readings leave every other draw as it was. Faults can be switched on for an interval: dropout
(extra miss probability), noise (sigmas multiplied, while the frames still report the nominal
covariance) and a frozen sensor (the last frame again and again, timestamp included).
"""

from __future__ import annotations

import functools
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from hierarchy.faults import Fault, active_fault
from hierarchy.types import FieldOfView, GroundTruth, SensorCoverage
from hierarchy.validation import require_finite

DEFAULT_FIELDS_OF_VIEW = (
    FieldOfView("front_long", 0.0, math.radians(20), 250.0),
    FieldOfView("front_wide", 0.0, math.radians(75), 60.0),
    FieldOfView("rear", math.pi, math.radians(20), 100.0),
    FieldOfView("rear_wide", math.pi, math.radians(75), 40.0),
    FieldOfView("left", math.pi / 2, math.radians(60), 25.0),
    FieldOfView("right", -math.pi / 2, math.radians(60), 25.0),
    FieldOfView("front_left_corner", math.radians(50), math.radians(60), 160.0),  # cross traffic at junctions
    FieldOfView("front_right_corner", math.radians(-50), math.radians(60), 160.0),
)


def dropout_bursts(start_s: float, end_s: float, fraction: float, burst_s: float = 0.5) -> tuple[Fault, ...]:
    """Total dropouts of ``burst_s`` seconds, evenly spaced so that they cover ``fraction`` of the time."""
    period = burst_s / fraction
    starts = np.arange(start_s + period - burst_s, end_s, period)
    return tuple(Fault("dropout", float(s), float(min(s + burst_s, end_s)), 1.0) for s in starts)


@dataclass(frozen=True)
class SensorConfig:
    """Automotive-radar-like defaults: tenths of a metre in position, a few tenths of m/s in speed."""

    position_sigma_m: float = 0.3
    velocity_sigma_mps: float = 0.3
    size_sigma_m: float = 0.3
    detection_probability: float = 0.95
    clutter_per_frame: float = 0.3
    latency_s: float = 0.1
    fields_of_view: tuple[FieldOfView, ...] = DEFAULT_FIELDS_OF_VIEW
    occlusion: bool = True
    indicator_miss_probability: float = 0.1
    box_yaw_sigma_rad: float = math.radians(5.0)  # a camera's box orientation
    faults: tuple[Fault, ...] = ()

    def __post_init__(self) -> None:
        require_finite(self, ("position_sigma_m", "velocity_sigma_mps", "size_sigma_m", "box_yaw_sigma_rad"))
        if not 0 < self.detection_probability <= 1:
            raise ValueError(f"SensorConfig.detection_probability must lie in (0, 1], got {self.detection_probability}")
        if not 0 <= self.indicator_miss_probability <= 1:
            raise ValueError(f"SensorConfig.indicator_miss_probability must lie in [0, 1], got "
                             f"{self.indicator_miss_probability}")
        if self.clutter_per_frame < 0 or self.latency_s < 0:
            raise ValueError("SensorConfig: clutter_per_frame and latency_s must be >= 0")

    @functools.cached_property
    def coverage(self) -> SensorCoverage:
        return SensorCoverage(self.fields_of_view, self.occlusion)

    @property
    def max_range_m(self) -> float:
        return max(f.range_m for f in self.fields_of_view)

    def measurement_covariance(self, sigma_factor: float = 1.0) -> np.ndarray:
        p, v = (self.position_sigma_m * sigma_factor) ** 2, (self.velocity_sigma_mps * sigma_factor) ** 2
        return np.diag([p, p, v, v])


@dataclass(frozen=True)
class DetectionFrame:
    """All detections of one measurement instant: z = [x, y, vx, vy] per row, one covariance for all, the turn
    signal read on each (LEFT, RIGHT, 0; None: no readings) and the orientation of each box (radians, either way
    along it; None: not measured)."""

    t: float
    z: np.ndarray
    size: np.ndarray
    covariance: np.ndarray
    indicators: np.ndarray | None = None
    box_yaw: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.z)


def visible(gt: GroundTruth, ego_xy: np.ndarray, ego_yaw: float, config: SensorConfig) -> np.ndarray:
    """Mask of the vehicles inside some field of view and, with occlusion on, not hidden behind a nearer one."""
    return in_view(gt.xy, gt.width_m, ego_xy, ego_yaw, config)


def in_view(xy: np.ndarray, width_m: np.ndarray, ego_xy: np.ndarray, ego_yaw: float, config: SensorConfig,
            range_factor: float = 1.0, angle_margin_rad: float = 0.0) -> np.ndarray:
    """``visible`` for objects at ``xy`` of widths ``width_m``; fields of view shrunk by a range factor and an angle
    margin (what a healthy sensor must see for sure, for the health monitors)."""
    if not len(xy):
        return np.zeros(0, dtype=bool)
    coverage = config.coverage
    inside = coverage.in_cones(xy, ego_xy, ego_yaw, range_factor, angle_margin_rad)
    if np.count_nonzero(inside) < 2:
        return inside
    index = np.flatnonzero(inside)  # only objects inside a field of view can hide one another
    inside[index[coverage.hidden(xy[index], width_m[index], ego_xy, ego_yaw, xy[index], width_m[index])]] = False
    return inside


class ObjectSensor:
    """Turns ground truth into delayed, noisy, incomplete detection frames; seeded."""

    def __init__(self, config: SensorConfig = SensorConfig(), seed: int = 0):
        self.config = config
        self._seed = seed
        self.time_origin_s = 0.0
        self._covariance = config.measurement_covariance()  # what every frame reports, a noise fault or not
        self._covariance.setflags(write=False)
        self._sigmas = np.sqrt(np.diag(self._covariance))
        self.reset()

    def reset(self) -> None:
        self._rng = np.random.default_rng(self._seed)
        self._indicator_rng = np.random.default_rng((self._seed, 1))
        self._box_yaw_rng = np.random.default_rng((self._seed, 2))
        self._pipeline: deque[DetectionFrame] = deque()
        self.latest_measurement: DetectionFrame | None = None
        self._last_delivered: DetectionFrame | None = None

    def _fault(self, kind: str, t: float) -> Fault | None:
        return active_fault(self.config.faults, kind, t - self.time_origin_s)

    def measure(self, gt: GroundTruth, ego_xy: np.ndarray, ego_yaw: float, t: float) -> DetectionFrame:
        """The frame measured now (before latency)."""
        c, rng = self.config, self._rng
        seen = visible(gt, ego_xy, ego_yaw, c)
        dropout = self._fault("dropout", t)
        p_detect = c.detection_probability * (1.0 - (dropout.magnitude if dropout else 0.0))
        detected = seen & (rng.random(len(gt)) < p_detect)
        noise = self._fault("noise", t)
        factor = noise.magnitude if noise else 1.0
        sigmas = self._sigmas if factor == 1.0 else np.sqrt(np.diag(c.measurement_covariance(factor)))
        idx = np.flatnonzero(detected)
        velocity = gt.speed_mps[idx, None] * np.stack([np.cos(gt.yaw[idx]), np.sin(gt.yaw[idx])], axis=1)
        truth = np.hstack([gt.xy[idx], velocity])
        z = truth + rng.standard_normal(truth.shape) * sigmas
        size = np.stack([gt.length_m[idx], gt.width_m[idx]], axis=1) + rng.standard_normal((len(idx), 2)) * c.size_sigma_m
        indicators = np.where(self._indicator_rng.random(len(idx)) < c.indicator_miss_probability, 0,
                              gt.turn_signals[idx])
        box_yaw = gt.yaw[idx] + self._box_yaw_rng.standard_normal(len(idx)) * (c.box_yaw_sigma_rad * factor)
        clutter = rng.poisson(c.clutter_per_frame * (0.0 if dropout and dropout.magnitude >= 1.0 else 1.0))
        if clutter:
            fov = c.fields_of_view[rng.integers(len(c.fields_of_view))]
            rho = fov.range_m * np.sqrt(rng.random(clutter))
            phi = ego_yaw + fov.mount_yaw_rad + rng.uniform(-fov.half_angle_rad, fov.half_angle_rad, clutter)
            ghosts = np.stack([ego_xy[0] + rho * np.cos(phi), ego_xy[1] + rho * np.sin(phi),
                               rng.normal(0.0, 1.0, clutter), rng.normal(0.0, 1.0, clutter)], axis=1)
            z = np.vstack([z, ghosts])
            size = np.vstack([size, np.full((clutter, 2), [1.0, 1.0])])
            indicators = np.concatenate([indicators, np.zeros(clutter, dtype=int)])
            box_yaw = np.concatenate([box_yaw, self._box_yaw_rng.uniform(0.0, math.pi, clutter)])
        return DetectionFrame(t, z, np.maximum(size, 0.5), self._covariance, indicators, box_yaw)

    def frame(self, gt: GroundTruth, ego_xy: np.ndarray, ego_yaw: float, t: float) -> DetectionFrame | None:
        """The frame that reaches the tracker at time ``t`` (measured ``latency_s`` earlier), or None yet."""
        self.latest_measurement = self.measure(gt, ego_xy, ego_yaw, t)
        self._pipeline.append(self.latest_measurement)
        delivered = None
        while self._pipeline and self._pipeline[0].t <= t - self.config.latency_s + 1e-9:
            delivered = self._pipeline.popleft()
        if self._fault("frozen", t) and self._last_delivered is not None:
            return self._last_delivered
        if delivered is not None:
            self._last_delivered = delivered
        return delivered
