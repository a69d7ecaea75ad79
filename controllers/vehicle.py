"""The ego's simulated vehicle: a kinematic bicycle at the centre of gravity with actuator lag and limits."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from hierarchy.types import Command, EgoState


@dataclass(frozen=True)
class VehicleParams:
    """A mid-size car. Limits are physical: the plant clips every request to them."""

    wheelbase_m: float = 2.8
    cg_to_rear_m: float = 1.4
    length_m: float = 4.7
    width_m: float = 1.85
    max_steer_rad: float = 0.55
    max_steer_rate_radps: float = 0.6
    max_accel_mps2: float = 3.0
    min_accel_mps2: float = -8.0
    max_jerk_mps3: float = 10.0
    steer_lag_s: float = 0.1
    accel_lag_s: float = 0.2
    max_speed_mps: float = 50.0

    def __post_init__(self) -> None:
        if not 0 < self.cg_to_rear_m < self.wheelbase_m:
            raise ValueError(f"VehicleParams.cg_to_rear_m must lie in (0, wheelbase_m), got {self.cg_to_rear_m}")
        if self.min_accel_mps2 >= self.max_accel_mps2:
            raise ValueError(f"VehicleParams: min_accel_mps2 {self.min_accel_mps2} must be below "
                             f"max_accel_mps2 {self.max_accel_mps2}")
        for name in ("max_steer_rad", "max_steer_rate_radps", "max_jerk_mps3", "steer_lag_s", "accel_lag_s"):
            if not getattr(self, name) > 0:
                raise ValueError(f"VehicleParams.{name} must be > 0, got {getattr(self, name)}")


def _clip(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


def slip_angle(steer_rad: float, params: VehicleParams) -> float:
    """Sideslip at the centre of gravity of the kinematic bicycle."""
    return math.atan(params.cg_to_rear_m / params.wheelbase_m * math.tan(steer_rad))


class KinematicBicycle:
    """Integrates the ego's motion: first-order lag towards the (rate- and jerk-limited) command."""

    def __init__(self, state: EgoState, params: VehicleParams = VehicleParams()):
        self.params = params
        self.state = state

    def step(self, command: Command, dt: float) -> EgoState:
        """Advance by ``dt`` seconds under ``command``; returns the new state."""
        p, s = self.params, self.state
        if not (math.isfinite(command.accel_mps2) and math.isfinite(command.steer_rad)):
            raise ValueError(f"non-finite command {command}")
        steer_target = _clip(command.steer_rad, -p.max_steer_rad, p.max_steer_rad)
        steer_rate = _clip((steer_target - s.steer_rad) / p.steer_lag_s, -p.max_steer_rate_radps, p.max_steer_rate_radps)
        steer = _clip(s.steer_rad + steer_rate * dt, -p.max_steer_rad, p.max_steer_rad)
        accel_target = _clip(command.accel_mps2, p.min_accel_mps2, p.max_accel_mps2)
        jerk = _clip((accel_target - s.accel_mps2) / p.accel_lag_s, -p.max_jerk_mps3, p.max_jerk_mps3)
        accel = _clip(s.accel_mps2 + jerk * dt, p.min_accel_mps2, p.max_accel_mps2)
        speed = _clip(s.speed_mps + accel * dt, 0.0, p.max_speed_mps)
        if speed == 0.0 and accel < 0.0:
            accel = 0.0
        mean_speed = 0.5 * (s.speed_mps + speed)
        beta = slip_angle(0.5 * (s.steer_rad + steer), p)
        yaw_rate = mean_speed * math.cos(beta) * math.tan(0.5 * (s.steer_rad + steer)) / p.wheelbase_m
        yaw_mid = s.yaw + 0.5 * yaw_rate * dt
        x = s.x + mean_speed * math.cos(yaw_mid + beta) * dt
        y = s.y + mean_speed * math.sin(yaw_mid + beta) * dt
        self.state = replace(s, x=x, y=y, yaw=s.yaw + yaw_rate * dt, speed_mps=speed, accel_mps2=accel, steer_rad=steer)
        return self.state
