"""A controller of one's own: steer at the reference 1 s ahead (pure pursuit), track its speed with a P gain."""

import math

from controllers.vehicle import VehicleParams
from hierarchy.types import Command, EgoState, Trajectory


class LookAheadController:
    """Pure pursuit on the reference point one second ahead, proportional speed control; within the plant's limits."""

    def __init__(self, params: VehicleParams = VehicleParams(), speed_gain_per_s: float = 1.0):
        self.params, self.speed_gain_per_s = params, speed_gain_per_s

    def control(self, ego: EgoState, trajectory: Trajectory) -> Command:
        k = min(len(trajectory.t) - 1, 10)  # the planner samples every 0.1 s
        dx, dy = trajectory.x[k] - ego.x, trajectory.y[k] - ego.y
        heading_error = math.atan2(dy, dx) - ego.yaw
        steer = math.atan2(2.0 * self.params.wheelbase_m * math.sin(heading_error), max(math.hypot(dx, dy), 1.0))
        accel = self.speed_gain_per_s * (float(trajectory.speed_mps[min(5, len(trajectory.t) - 1)]) - ego.speed_mps)
        p = self.params
        return Command(accel_mps2=min(max(accel, p.min_accel_mps2), p.max_accel_mps2),
                       steer_rad=min(max(steer, -p.max_steer_rad), p.max_steer_rad))
