"""Pure-pursuit steering and a PI speed controller: the MPC's fallback and its baseline."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from controllers.vehicle import VehicleParams
from hierarchy.types import Command, EgoState, Trajectory


@dataclass(frozen=True)
class PurePursuitConfig:
    lookahead_min_m: float = 3.0
    lookahead_time_s: float = 0.5
    speed_kp: float = 1.0
    speed_ki: float = 0.1
    integral_limit_mps: float = 2.0
    dt_s: float = 0.1


class PurePursuitController:
    """Steers the rear axle towards a point on the reference one lookahead distance ahead."""

    def __init__(self, params: VehicleParams = VehicleParams(), config: PurePursuitConfig = PurePursuitConfig()):
        self.params, self.config = params, config
        self._speed_error_integral = 0.0

    def reset(self) -> None:
        self._speed_error_integral = 0.0

    def control(self, ego: EgoState, trajectory: Trajectory) -> Command:
        """Steering towards the lookahead point; acceleration from reference feed-forward plus PI."""
        p, c = self.params, self.config
        rear_x = ego.x - p.cg_to_rear_m * math.cos(ego.yaw)
        rear_y = ego.y - p.cg_to_rear_m * math.sin(ego.yaw)
        lookahead = c.lookahead_min_m + c.lookahead_time_s * max(ego.speed_mps, 0.0)
        dist = np.hypot(trajectory.x - rear_x, trajectory.y - rear_y)
        beyond = np.flatnonzero(dist >= lookahead)
        i = int(beyond[0]) if len(beyond) else len(dist) - 1
        alpha = math.atan2(trajectory.y[i] - rear_y, trajectory.x[i] - rear_x) - ego.yaw
        steer = math.atan2(2.0 * p.wheelbase_m * math.sin(alpha), max(dist[i], 1e-3))
        speed_ref = float(trajectory.speed_mps[min(1, len(trajectory) - 1)])
        feed_forward = float((trajectory.speed_mps[1] - trajectory.speed_mps[0]) / (trajectory.t[1] - trajectory.t[0])) \
            if len(trajectory) > 1 else 0.0
        error = speed_ref - ego.speed_mps
        self._speed_error_integral = float(np.clip(self._speed_error_integral + error * c.dt_s,
                                                   -c.integral_limit_mps, c.integral_limit_mps))
        accel = feed_forward + c.speed_kp * error + c.speed_ki * self._speed_error_integral
        return Command(accel_mps2=accel, steer_rad=steer)
