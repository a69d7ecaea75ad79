"""Observations for learned tactical policies: a fixed-size, normalised feature vector built from the WorldModel.

Only tracks enter it, never ground truth. Feature groups (in this order; each value
roughly in [-1, 1]):

- ``ego`` (2): speed / speed scale, lateral offset in the lane / lane width;
- ``lanes`` (2): whether a lane exists to the left, to the right;
- ``gaps`` (12): for the left, current and right lane, the gap to the nearest vehicle
  ahead and behind (bumper to bumper, clipped at the sensor range, / range) and its
  closing speed (/ speed scale; positive when the gap shrinks);
- ``route`` (2): the lane offset the route requires (/ 2, clipped) and the distance left
  to make it (/ 1000 m, clipped; 1 when none is needed);
- ``uncertainty`` (6): position standard deviation of those six neighbours (/ 2 m, clipped; 0 when absent);
- ``perception`` (1): 1 when perception is degraded;
- ``flow`` (6, not in the default set): for the left, current and right lane, the mean speed of the tracks ahead
  within the sensor range (/ speed scale; 1 when none is ahead) and their number (/ ``FLOW_CARS``, clipped):
  how fast a lane moves beyond its first car, which the gaps alone do not say; a lane that does not exist: 0, 1;
- ``lidar`` (32, not in the default set): a LIDAR-like scan of the tracks in 16 sectors of 22.5 deg around the
  ego (sector 0 straight ahead, counter-clockwise): the nearest track's centre distance (/ range; 1 when none),
  then its closing speed (/ speed scale, positive when nearing; 0 when none), for a 1D-CNN Q-network
  (``DQNConfig.scan_cnn``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hierarchy.types import WorldModel

LIDAR_SECTORS = 16
FLOW_CARS = 8  # the number of cars ahead in a lane at which its ``flow`` count reads 1
FEATURE_SIZES = {"ego": 2, "lanes": 2, "gaps": 12, "route": 2, "uncertainty": 6, "perception": 1, "flow": 6,
                 "lidar": 2 * LIDAR_SECTORS}
DEFAULT_FEATURES = ("ego", "lanes", "gaps", "route", "uncertainty", "perception")
LANE_ORDER = (1, 0, -1)  # left, current, right


@dataclass(frozen=True)
class ObservationConfig:
    features: tuple[str, ...] = DEFAULT_FEATURES
    sensor_range_m: float = 150.0
    speed_scale_mps: float = 33.3

    def __post_init__(self) -> None:
        unknown = [f for f in self.features if f not in FEATURE_SIZES]
        if unknown:
            raise ValueError(f"unknown observation feature(s) {unknown}; known features: {list(FEATURE_SIZES)}")
        if len(set(self.features)) != len(self.features):
            raise ValueError(f"observation features repeat: {list(self.features)}")

    @property
    def size(self) -> int:
        return sum(FEATURE_SIZES[f] for f in self.features)

    def offset_of(self, feature: str) -> int:
        """Where ``feature``'s elements start in the vector; a ValueError when it is not in it."""
        if feature not in self.features:
            raise ValueError(f"the observation has no '{feature}' feature (features: {list(self.features)})")
        return sum(FEATURE_SIZES[f] for f in self.features[:self.features.index(feature)])

    def names(self) -> list[str]:
        """One name per element of the vector, for checkpoints and debugging."""
        return [f"{f}[{i}]" for f in self.features for i in range(FEATURE_SIZES[f])]


def observe(world: WorldModel, config: ObservationConfig = ObservationConfig()) -> np.ndarray:
    """The feature vector of ``world`` (float32, length ``config.size``)."""
    r, v_scale = config.sensor_range_m, config.speed_scale_mps
    parts: list[list[float]] = []
    neighbours = {offset: world.neighbours(offset) if world.lanes.has_lane(offset) else (None, None)
                  for offset in LANE_ORDER}
    for feature in config.features:
        if feature == "ego":
            path = world.lanes.ego_lane
            parts.append([world.ego.speed_mps / v_scale, world.ego.d / path.width_m])
        elif feature == "lanes":
            parts.append([float(world.lanes.has_lane(1)), float(world.lanes.has_lane(-1))])
        elif feature == "gaps":
            values = []
            for offset in LANE_ORDER:
                for n in neighbours[offset]:
                    if n is None:
                        values += [1.0, 0.0]
                    else:
                        values += [min(max(n.gap_m, -r), r) / r, float(np.clip(n.closing_speed_mps / v_scale, -1, 1))]
            parts.append(values)
        elif feature == "route":
            route = world.route
            distance = 1.0 if route.required_lane_offset == 0 else min(route.distance_to_mandatory_change_m, 1000.0) / 1000
            parts.append([float(np.clip(route.required_lane_offset / 2, -1, 1)), distance])
        elif feature == "uncertainty":
            parts.append([0.0 if n is None else min(n.track.position_sigma_m / 2.0, 1.0)
                          for offset in LANE_ORDER for n in neighbours[offset]])
        elif feature == "perception":
            parts.append([float(world.perception_degraded)])
        elif feature == "flow":
            parts.append(lane_flow(world, r, v_scale))
        elif feature == "lidar":
            parts.append(lidar_scan(world, r, v_scale))
    return np.asarray([x for part in parts for x in part], dtype=np.float32)


def lane_flow(world: WorldModel, range_m: float, speed_scale_mps: float) -> list[float]:
    """The ``flow`` feature: per lane (left, current, right) the mean speed of the tracks ahead, then their number."""
    values = []
    for offset in LANE_ORDER:
        if not world.lanes.has_lane(offset):
            values += [0.0, 1.0]
            continue
        lane = world.lanes.lane_index + offset
        speeds = [t.speed_mps for t in world.tracks if t.lane_index == lane and 0.0 <= t.s < range_m]
        values += [min(sum(speeds) / len(speeds) / speed_scale_mps, 1.5) if speeds else 1.0,
                   min(len(speeds) / FLOW_CARS, 1.0)]
    return values


def lidar_scan(world: WorldModel, range_m: float, speed_scale_mps: float) -> list[float]:
    """The ``lidar`` feature: per sector around the ego the nearest track's distance, then its closing speed."""
    ego, width = world.ego, 2.0 * math.pi / LIDAR_SECTORS
    ranges, closing = [1.0] * LIDAR_SECTORS, [0.0] * LIDAR_SECTORS
    ego_vx, ego_vy = ego.speed_mps * math.cos(ego.yaw), ego.speed_mps * math.sin(ego.yaw)
    for track in world.tracks:
        x, y, vx, vy = (float(v) for v in track.mean[:4])
        dx, dy = x - ego.x, y - ego.y
        distance = math.hypot(dx, dy)
        if distance >= range_m or distance < 1e-6:
            continue
        sector = int(((math.atan2(dy, dx) - ego.yaw + width / 2) % (2.0 * math.pi)) // width) % LIDAR_SECTORS
        if distance / range_m < ranges[sector]:
            ranges[sector] = distance / range_m
            nearing = -((vx - ego_vx) * dx + (vy - ego_vy) * dy) / distance
            closing[sector] = min(max(nearing / speed_scale_mps, -1.0), 1.0)
    return ranges + closing
