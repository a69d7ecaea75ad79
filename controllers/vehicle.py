"""The ego's simulated vehicle: bicycle models at the centre of gravity with actuator lag and limits.

``DynamicBicycle`` (linear tyres, RK4) is the plant the ego drives with; the MPCs predict
with the kinematic bicycle, so they face a realistic model mismatch. ``KinematicBicycle``
is kept for tests and for comparison. The dynamic plant also takes a yaw moment from the brakes
(``Command.brake_yaw_moment_nm``, within ``brake_yaw_moment_limit_nm``): steering by braking one side
harder, for a stuck steering; the kinematic one ignores it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from hierarchy.types import Command, EgoState
from hierarchy.validation import require_finite


@dataclass(frozen=True)
class VehicleParams:
    """A mid-size car. Limits are physical: the plant clips every request to them."""

    wheelbase_m: float = 2.8
    track_width_m: float = 1.6
    cg_to_rear_m: float = 1.5
    length_m: float = 4.7
    width_m: float = 1.85
    mass_kg: float = 1500.0
    yaw_inertia_kgm2: float = 2500.0
    cornering_stiffness_front_npr: float = 80000.0
    cornering_stiffness_rear_npr: float = 95000.0
    max_steer_rad: float = 0.55
    max_steer_rate_radps: float = 0.6
    max_accel_mps2: float = 3.0
    min_accel_mps2: float = -8.0
    max_jerk_mps3: float = 10.0
    steer_lag_s: float = 0.1
    accel_lag_s: float = 0.2
    max_speed_mps: float = 50.0
    turn_curvature_share: float = 0.96  # of max_curvature_1pm, the most a junction's turn may ask at its sharpest
    # (as the planner smooths it): 0.2 1/m, where the planner caps its reference; a sharper turn runs wide

    def __post_init__(self) -> None:
        if not 0 < self.cg_to_rear_m < self.wheelbase_m:
            raise ValueError(f"VehicleParams.cg_to_rear_m must lie in (0, wheelbase_m), got {self.cg_to_rear_m}")
        if self.min_accel_mps2 >= self.max_accel_mps2:
            raise ValueError(f"VehicleParams: min_accel_mps2 {self.min_accel_mps2} must be below "
                             f"max_accel_mps2 {self.max_accel_mps2}")
        if not 0.0 < self.turn_curvature_share <= 1.0:
            raise ValueError(f"VehicleParams.turn_curvature_share must lie in (0, 1], got {self.turn_curvature_share}")
        require_finite(self, ("max_steer_rad", "max_steer_rate_radps", "max_jerk_mps3", "steer_lag_s", "accel_lag_s",
                              "mass_kg", "yaw_inertia_kgm2", "cornering_stiffness_front_npr",
                              "cornering_stiffness_rear_npr"))

    @property
    def cg_to_front_m(self) -> float:
        return self.wheelbase_m - self.cg_to_rear_m

    @property
    def max_curvature_1pm(self) -> float:
        """The tightest curvature of the centre of gravity's path, at full lock (kinematic bicycle): 0.21 1/m, a
        radius of 4.8 m."""
        return math.tan(self.max_steer_rad) * math.cos(slip_angle(self.max_steer_rad, self)) / self.wheelbase_m

    @property
    def drivable_turn_curvature_1pm(self) -> float:
        """The sharpest turn through a junction the car takes (``planners.route``): 0.2 1/m, a radius of 5 m."""
        return self.turn_curvature_share * self.max_curvature_1pm


def _clip(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


def slip_angle(steer_rad: float, params: VehicleParams) -> float:
    """Sideslip at the centre of gravity of the kinematic bicycle."""
    return math.atan(params.cg_to_rear_m / params.wheelbase_m * math.tan(steer_rad))


def _check_command(command: Command) -> None:
    if not (math.isfinite(command.accel_mps2) and math.isfinite(command.steer_rad)
            and math.isfinite(command.brake_yaw_moment_nm)):
        raise ValueError(f"non-finite command {command}")


def brake_yaw_moment_limit_nm(accel_mps2: float, params: VehicleParams) -> float:
    """The largest yaw moment the brakes give at the deceleration ``-accel_mps2`` by braking one side harder: the
    two sides' forces add up to that deceleration and neither side brakes more than half the car's limit, so
    there is none without braking and none at full braking."""
    decel = -accel_mps2
    if decel <= 0.0:
        return 0.0
    split_n = params.mass_kg * min(decel, -params.min_accel_mps2 - decel)
    return max(split_n, 0.0) * 0.5 * params.track_width_m


def _actuator_rates(state_steer: float, state_accel: float, command: Command, p: VehicleParams) -> tuple[float, float]:
    """Steering rate and jerk of the first-order actuators, limited."""
    steer_target = _clip(command.steer_rad, -p.max_steer_rad, p.max_steer_rad)
    accel_target = _clip(command.accel_mps2, p.min_accel_mps2, p.max_accel_mps2)
    steer_rate = _clip((steer_target - state_steer) / p.steer_lag_s, -p.max_steer_rate_radps, p.max_steer_rate_radps)
    jerk = _clip((accel_target - state_accel) / p.accel_lag_s, -p.max_jerk_mps3, p.max_jerk_mps3)
    return steer_rate, jerk


def actuator_states_after(steer_rad: float, accel_mps2: float, command: Command, params: VehicleParams, dt: float,
                          substeps: int = 4) -> tuple[float, float]:
    """Steering angle and acceleration of healthy actuators ``dt`` after ``command`` (as the bicycles integrate them)."""
    h = dt / substeps
    for _ in range(substeps):
        steer_rate, jerk = _actuator_rates(steer_rad, accel_mps2, command, params)
        steer_rad = _clip(steer_rad + h * steer_rate, -params.max_steer_rad, params.max_steer_rad)
        accel_mps2 = _clip(accel_mps2 + h * jerk, params.min_accel_mps2, params.max_accel_mps2)
    return steer_rad, accel_mps2


class KinematicBicycle:
    """Kinematic bicycle; the actuators follow the command with a first-order lag, rate- and jerk-limited."""

    def __init__(self, state: EgoState, params: VehicleParams = VehicleParams()):
        self.params = params
        self.state = state

    def step(self, command: Command, dt: float) -> EgoState:
        """Advance by ``dt`` seconds under ``command``; returns the new state."""
        _check_command(command)
        p, s = self.params, self.state
        steer_rate, jerk = _actuator_rates(s.steer_rad, s.accel_mps2, command, p)
        steer = _clip(s.steer_rad + steer_rate * dt, -p.max_steer_rad, p.max_steer_rad)
        accel = _clip(s.accel_mps2 + jerk * dt, p.min_accel_mps2, p.max_accel_mps2)
        speed = _clip(s.speed_mps + accel * dt, 0.0, p.max_speed_mps)
        if speed == 0.0 and accel < 0.0:
            accel = 0.0
        mean_speed = 0.5 * (s.speed_mps + speed)
        mean_steer = 0.5 * (s.steer_rad + steer)
        beta = slip_angle(mean_steer, p)
        yaw_rate = mean_speed * math.cos(beta) * math.tan(mean_steer) / p.wheelbase_m
        yaw_mid = s.yaw + 0.5 * yaw_rate * dt
        x = s.x + mean_speed * math.cos(yaw_mid + beta) * dt
        y = s.y + mean_speed * math.sin(yaw_mid + beta) * dt
        self.state = replace(s, x=x, y=y, yaw=s.yaw + yaw_rate * dt, speed_mps=speed, accel_mps2=accel, steer_rad=steer)
        return self.state


class DynamicBicycle:
    """Dynamic bicycle with linear tyres, integrated by RK4 in sub-steps; kinematic below ``blend_speed_mps``.

    State: position and yaw at the centre of gravity, body-frame velocities (vx, vy),
    yaw rate, and the actuator states (steering angle, acceleration).
    """

    blend_speed_mps = 3.0
    substeps = 4

    def __init__(self, state: EgoState, params: VehicleParams = VehicleParams()):
        self.params = params
        self._z = [state.x, state.y, state.yaw, state.speed_mps, 0.0, 0.0, state.steer_rad, state.accel_mps2]
        self.state = state

    def _derivatives(self, z: list[float], steer_rate: float, jerk: float, brake_moment_nm: float = 0.0) -> list[float]:
        p = self.params
        _, _, yaw, vx, vy, r, steer, accel = z
        c, s = math.cos(yaw), math.sin(yaw)
        lf, lr = p.cg_to_front_m, p.cg_to_rear_m
        if vx < self.blend_speed_mps:
            # kinematic bicycle at low speed, where the tyre model is singular
            beta = slip_angle(steer, p)
            speed = math.hypot(vx, vy)
            r_kin = speed * math.cos(beta) * math.tan(steer) / p.wheelbase_m
            vy_target = speed * math.sin(beta)
            return [vx * c - vy * s, vx * s + vy * c, r, accel, (vy_target - vy) / 0.05, (r_kin - r) / 0.05,
                    steer_rate, jerk]
        alpha_f = steer - math.atan2(vy + lf * r, vx)
        alpha_r = -math.atan2(vy - lr * r, vx)
        force_f = p.cornering_stiffness_front_npr * alpha_f
        force_r = p.cornering_stiffness_rear_npr * alpha_r
        vx_dot = accel - force_f * math.sin(steer) / p.mass_kg + vy * r
        vy_dot = (force_f * math.cos(steer) + force_r) / p.mass_kg - vx * r
        r_dot = (lf * force_f * math.cos(steer) - lr * force_r + brake_moment_nm) / p.yaw_inertia_kgm2
        return [vx * c - vy * s, vx * s + vy * c, r, vx_dot, vy_dot, r_dot, steer_rate, jerk]

    def step(self, command: Command, dt: float) -> EgoState:
        """Advance by ``dt`` seconds under ``command``; returns the new state."""
        _check_command(command)
        p = self.params
        h = dt / self.substeps
        z = self._z
        for _ in range(self.substeps):
            steer_rate, jerk = _actuator_rates(z[6], z[7], command, p)
            limit = brake_yaw_moment_limit_nm(z[7], p) if command.brake_yaw_moment_nm else 0.0
            m = _clip(command.brake_yaw_moment_nm, -limit, limit)
            k1 = self._derivatives(z, steer_rate, jerk, m)
            k2 = self._derivatives([a + 0.5 * h * b for a, b in zip(z, k1)], steer_rate, jerk, m)
            k3 = self._derivatives([a + 0.5 * h * b for a, b in zip(z, k2)], steer_rate, jerk, m)
            k4 = self._derivatives([a + h * b for a, b in zip(z, k3)], steer_rate, jerk, m)
            z = [a + h / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(z, k1, k2, k3, k4)]
            z[6] = _clip(z[6], -p.max_steer_rad, p.max_steer_rad)
            z[7] = _clip(z[7], p.min_accel_mps2, p.max_accel_mps2)
            if z[3] <= 0.0:  # the brakes hold the car at standstill; no reversing
                z[3], z[4], z[5] = 0.0, 0.0, 0.0
                z[7] = max(z[7], 0.0) if command.accel_mps2 <= 0.0 else z[7]
        self._z = z
        speed = math.hypot(z[3], z[4])
        self.state = replace(self.state, x=z[0], y=z[1], yaw=z[2], speed_mps=speed, accel_mps2=z[7], steer_rad=z[6])
        return self.state
