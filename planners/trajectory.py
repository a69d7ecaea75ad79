"""Lane-following reference: the target lane's centre line at an IDM speed behind its leader, slowed for curves."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hierarchy.types import LanePath, Maneuver, Trajectory, WorldModel
from planners.idm import IDMParams, idm_accel


@dataclass(frozen=True)
class LaneFollowConfig:
    horizon_s: float = 3.0
    dt_s: float = 0.1
    ego_length_m: float = 4.7
    max_speed_mps: float = 33.4
    max_lat_accel_mps2: float = 2.0
    curve_preview_m: float = 150.0
    idm: IDMParams = field(default_factory=IDMParams)

    def __post_init__(self) -> None:
        if not (self.dt_s > 0 and self.horizon_s >= 2 * self.dt_s):
            raise ValueError(f"LaneFollowConfig: need dt_s > 0 and horizon_s >= 2 dt_s, got {self.dt_s}, {self.horizon_s}")


def leader_in_lane(world: WorldModel, lane_index: int, ego_length_m: float) -> tuple[float, float]:
    """Bumper-to-bumper gap and speed of the nearest track ahead in a lane (inf, 0 if none)."""
    best_gap, best_speed = np.inf, 0.0
    for track in world.tracks:
        if track.lane_index == lane_index and track.s > 0:
            gap = track.s - 0.5 * (track.length_m + ego_length_m)
            if gap < best_gap:
                best_gap, best_speed = gap, track.speed_mps
    return best_gap, best_speed


def curve_speed_limit(path: LanePath, preview_m: float, max_lat_accel_mps2: float, decel_mps2: float) -> float:
    """Highest speed now from which every curve within ``preview_m`` ahead can be met at comfortable braking."""
    ahead = (path.s > path.ego_s) & (path.s < path.ego_s + preview_m)
    vertices = np.flatnonzero(ahead[1:-1]) + 1
    if not len(vertices):
        return np.inf
    headings = path.segment_headings()
    turn = np.abs(np.angle(np.exp(1j * (headings[vertices] - headings[vertices - 1]))))
    span = 0.5 * (path.s[vertices + 1] - path.s[vertices - 1])
    curvature = turn / np.maximum(span, 1e-3)
    v_curve_sq = max_lat_accel_mps2 / np.maximum(curvature, 1e-9)
    return float(np.sqrt(np.min(v_curve_sq + 2.0 * decel_mps2 * (path.s[vertices] - path.ego_s))))


class LaneFollowPlanner:
    """Follows the target lane's centre; the speed profile integrates IDM behind the leader there."""

    def __init__(self, config: LaneFollowConfig = LaneFollowConfig()):
        self.config = config

    def plan(self, world: WorldModel, maneuver: Maneuver) -> Trajectory:
        c = self.config
        lanes = world.lanes
        offset = maneuver.lane_offset if lanes.has_lane(maneuver.lane_offset) else 0
        path = lanes.paths[offset]
        gap, leader_speed = leader_in_lane(world, lanes.lane_index + offset, c.ego_length_m)
        # the end of a lane that is not the goal acts as a stopped obstacle
        to_path_end = path.length_m - path.ego_s
        if to_path_end + 1.0 < world.route.distance_to_goal_m and to_path_end < gap:
            gap, leader_speed = to_path_end, 0.0
        desired = min(path.speed_limit_mps, c.max_speed_mps,
                      curve_speed_limit(path, c.curve_preview_m, c.max_lat_accel_mps2, c.idm.comfort_decel_mps2))
        n = int(round(c.horizon_s / c.dt_s)) + 1
        speed = np.empty(n)
        travelled = np.empty(n)
        speed[0], travelled[0] = world.ego.speed_mps, 0.0
        for k in range(1, n):
            v = float(speed[k - 1])
            accel = idm_accel(v, desired, gap, v - leader_speed, c.idm)
            speed[k] = max(speed[k - 1] + accel * c.dt_s, 0.0)
            step = 0.5 * (speed[k - 1] + speed[k]) * c.dt_s
            travelled[k] = travelled[k - 1] + step
            gap += (leader_speed * c.dt_s) - step
        # sample the path by arc length; keep a minimum spacing so headings stay defined at standstill
        s = path.ego_s + np.maximum(travelled, np.arange(n) * 0.05)
        x, y, yaw = path.pose_at(s)
        yaw = np.unwrap(yaw)
        ds = np.maximum(np.gradient(s), 1e-6)
        curvature = np.gradient(yaw) / ds
        return Trajectory(t=world.t + np.arange(n) * c.dt_s, x=x, y=y, yaw=yaw, speed_mps=speed,
                          curvature=curvature, maneuver=maneuver)
