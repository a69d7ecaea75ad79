"""Steering by the brakes while the steering is stuck: braking one side harder keeps the ego in its lane as it stops.

With the front wheels stuck at an angle the ego curves off its lane for as long as it rolls; by braking alone
(as hard as the brakes go) a stuck angle of 0.27 degrees at 24 m/s still carried it 1.5 m sideways, its front
corner into the next lane (highway soak, random 3,005,429). The brakes can turn the car as well as slow it:
the two sides' forces add up to the deceleration asked for, and their difference is a yaw moment
(``controllers.vehicle.brake_yaw_moment_limit_nm``). Most is to be had at half the brakes' limit, none at full
braking, so this trades deceleration for the moment it needs, down to ``min_decel_mps2``, where the stuck angle
can be held against; where it cannot (its steady moment is more than ``holdable_share`` of the most the brakes
give), the ego brakes fully, as that stops it in the shortest distance, which drifts it least. Where the lane
turns over the stop, the brakes must hold the difference between the stuck angle and the angle that follows the
lane's turn: a curve through a junction asks more of them than a straight road (fault soak fsm 3,037,022,
``docs/reliability.md``). Inside a junction, where other connections cross the ego's, the stop is the shortest
whatever the brakes could hold: a stop at half the braking stood the ego twice as far in (dqn 3,038,116).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from controllers.vehicle import DynamicBicycle, VehicleParams, brake_yaw_moment_limit_nm
from hierarchy.types import Command, EgoState, LanePath
from hierarchy.validation import require_finite


@dataclass(frozen=True)
class BrakeSteerConfig:
    offset_gain_nm_per_m: float = 8000.0
    heading_gain_nm_per_rad: float = 100000.0
    turn_rate_gain_nms_per_rad: float = 15000.0
    min_decel_mps2: float = 4.0  # at most this much of the stop's braking is given up for a yaw moment
    holdable_share: float = 1.0  # held against when its steady moment needs at most this share of the most there is

    def __post_init__(self) -> None:
        require_finite(self, ("offset_gain_nm_per_m", "heading_gain_nm_per_rad", "turn_rate_gain_nms_per_rad"))
        if self.min_decel_mps2 <= 0.0 or not 0.0 < self.holdable_share <= 1.0:
            raise ValueError(f"BrakeSteerConfig: min_decel_mps2 must be > 0 and holdable_share in (0, 1], got {self}")


def stuck_steering_moment_nm(steer_rad: float, params: VehicleParams) -> float:
    """The yaw moment that holds a car with its front wheels at ``steer_rad`` on a straight line (the linear tyres'
    steady state: the front and rear lateral forces cancel, and so must their moments with this one)."""
    cf, cr = params.cornering_stiffness_front_npr, params.cornering_stiffness_rear_npr
    return -steer_rad * cf * cr / (cf + cr) * params.wheelbase_m


class BrakeSteering:
    """Adds a braking yaw moment to the stop's command that steers the ego back to its lane's centre line."""

    def __init__(self, params: VehicleParams, dt_s: float, config: BrakeSteerConfig = BrakeSteerConfig()):
        self.params, self.dt_s, self.config = params, dt_s, config
        self._moment_per_decel = params.mass_kg * 0.5 * params.track_width_m  # the limit's slope in the deceleration
        self._most_moment_nm = brake_yaw_moment_limit_nm(0.5 * params.min_accel_mps2, params)
        self.reset()

    def reset(self) -> None:
        self._last_heading_error: float | None = None
        self._full_braking = False

    def holdable(self, steer_rad: float) -> bool:
        """Whether the brakes can hold the car straight against front wheels stuck at ``steer_rad``."""
        return abs(stuck_steering_moment_nm(steer_rad, self.params)) <= self.config.holdable_share * self._most_moment_nm

    def lane_steer_rad(self, speed_mps: float, lane: LanePath) -> float:
        """The steering angle that follows ``lane``'s turn over a stop at ``min_decel_mps2`` (kinematic, at its mean
        curvature there)."""
        stop_m = max(speed_mps ** 2 / (2.0 * self.config.min_decel_mps2), 1.0)
        headings = lane.pose_at(np.array([lane.ego_s, lane.ego_s + stop_m]))[2]
        return math.atan(self.params.wheelbase_m * math.remainder(headings[1] - headings[0], math.tau) / stop_m)

    def command(self, command: Command, ego: EgoState, lane: LanePath) -> Command:
        """``command`` (a braking stop) with the yaw moment towards ``lane``'s centre, and the braking it leaves."""
        heading_error = math.remainder(ego.yaw - float(lane.pose_at(lane.ego_s)[2]), math.tau)
        last, self._last_heading_error = self._last_heading_error, heading_error
        if command.accel_mps2 >= 0.0:
            return command
        # inside a junction, or once the lane turns more than the brakes can follow, the stop stays the shortest
        self._full_braking = self._full_braking or ego.lane_id.startswith(":") or not self.holdable(
            ego.steer_rad - self.lane_steer_rad(ego.speed_mps, lane))
        if self._full_braking:
            return command
        c = self.config
        turn_rate = 0.0 if last is None else math.remainder(heading_error - last, math.tau) / self.dt_s
        moment = -(c.offset_gain_nm_per_m * lane.ego_d + c.heading_gain_nm_per_rad * heading_error
                   + c.turn_rate_gain_nms_per_rad * turn_rate)
        full_decel = -self.params.min_accel_mps2
        decel = min(-command.accel_mps2, max(c.min_decel_mps2, full_decel - abs(moment) / self._moment_per_decel))
        limit = brake_yaw_moment_limit_nm(-decel, self.params)
        return replace(command, accel_mps2=-decel, brake_yaw_moment_nm=min(max(moment, -limit), limit))


def stop_with_steering_stuck(speed_mps: float, steer_rad: float, steering: BrakeSteering | None,
                             params: VehicleParams = VehicleParams(), offset_m: float = 0.0, heading_rad: float = 0.006,
                             dt_s: float = 0.1) -> tuple[list[Command], list[EgoState]]:
    """A stop at full braking on a straight lane along x, on the dynamic plant with the front wheels stuck at
    ``steer_rad``, steered by ``steering`` (None: braking alone): the commands and the states after each."""
    lane = LanePath.of_polyline("lane", np.array([[-10.0, 0.0], [50.0 + speed_mps ** 2, 0.0]]), 3.5, speed_mps)
    plant = DynamicBicycle(EgoState(0.0, offset_m, heading_rad, speed_mps, 0.0, steer_rad), params)
    commands, states = [], []
    while plant.state.speed_mps > 0.0 and len(states) < 10_000:
        state = plant.state
        command = Command(params.min_accel_mps2, steer_rad)
        if steering is not None:
            command = steering.command(command, state, lane.with_ego(*lane.project_point(state.x, state.y)))
        commands.append(command)
        states.append(plant.step(command, dt_s))
    return commands, states
