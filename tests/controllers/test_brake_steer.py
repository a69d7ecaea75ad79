import math
from dataclasses import replace

import numpy as np
import pytest

from controllers.brake_steer import BrakeSteerConfig, BrakeSteering, stop_with_steering_stuck
from controllers.vehicle import DynamicBicycle, VehicleParams, brake_yaw_moment_limit_nm
from hierarchy.types import Command, EgoState, LanePath

PARAMS = VehicleParams()
DT = 0.1
LANE = LanePath.of_polyline("lane_0", np.array([[-50.0, 0.0], [500.0, 0.0]]), 3.5, 30.0)


def widest_offset_m(steer_deg: float, brakes_steer: bool = True, offset_m: float = 0.0) -> tuple[float, list]:
    """The widest the ego strays from its lane's centre while it stops from 24.5 m/s with the front wheels stuck."""
    steering = BrakeSteering(PARAMS, DT) if brakes_steer else None
    commands, states = stop_with_steering_stuck(24.5, math.radians(steer_deg), steering, PARAMS, offset_m)
    return max(abs(offset_m), *(abs(s.y) for s in states)), commands


def test_the_brakes_turn_the_car_only_while_braking_and_most_at_half_their_limit():
    limit = [brake_yaw_moment_limit_nm(a, PARAMS) for a in (0.0, 1.0, -2.0, -4.0, -6.0, -8.0)]
    assert limit[0] == limit[1] == limit[-1] == 0.0
    assert limit[2] == pytest.approx(limit[4]) and limit[3] == max(limit) > limit[2] > 0.0
    yaws = {}
    for accel, moment in ((-4.0, 2000.0), (-4.0, -2000.0), (0.0, 2000.0), (-4.0, 0.0)):
        plant = DynamicBicycle(EgoState(0.0, 0.0, 0.0, 20.0), PARAMS)
        for _ in range(10):
            plant.step(Command(accel, 0.0, brake_yaw_moment_nm=moment), DT)
        yaws[accel, moment] = plant.state.yaw
    assert yaws[-4.0, 2000.0] > 0.01 and yaws[-4.0, -2000.0] == pytest.approx(-yaws[-4.0, 2000.0])
    assert yaws[0.0, 2000.0] == yaws[-4.0, 0.0] == 0.0  # no braking: the moment asked for is not there


@pytest.mark.parametrize("steer_deg,kept_m,braking_only_m", [(0.27, 0.3, 1.2), (-1.0, 0.8, 4.0)])
def test_with_the_steering_stuck_the_brakes_hold_the_ego_in_its_lane(steer_deg, kept_m, braking_only_m):
    widest, commands = widest_offset_m(steer_deg)
    assert widest < kept_m < braking_only_m < widest_offset_m(steer_deg, brakes_steer=False)[0]
    for c in commands:  # braking is given up for the moment, never below its floor, and the moment is there to be had
        assert -8.0 <= c.accel_mps2 <= -BrakeSteerConfig().min_decel_mps2
        assert abs(c.brake_yaw_moment_nm) <= brake_yaw_moment_limit_nm(c.accel_mps2, PARAMS) + 1e-9


def test_off_the_centre_when_it_sticks_the_ego_is_steered_back_towards_it():
    widest, _ = widest_offset_m(0.27, offset_m=1.0)
    assert widest == pytest.approx(1.0, abs=0.1)  # it does not swing out further


def test_a_stuck_angle_the_brakes_cannot_hold_is_met_by_full_braking():
    steering = BrakeSteering(PARAMS, DT)
    assert steering.holdable(math.radians(1.0)) and not steering.holdable(math.radians(3.0))
    ego = EgoState(0.0, 0.5, 0.02, 24.0, -8.0, math.radians(3.0))
    command = Command(-8.0, math.radians(3.0))
    assert steering.command(command, ego, LANE.with_ego(0.0, 0.5)) == command
    accelerating = Command(1.0, math.radians(1.0))  # not a stop: nothing to trade
    assert steering.command(accelerating, ego, LANE.with_ego(0.0, 0.5)) == accelerating


def test_in_a_junction_or_where_the_lane_turns_more_than_the_brakes_can_follow_the_stop_is_the_shortest():
    # fault soak fsm 3,037,022: stuck at -0.6 degrees entering a right curve of radius 50 m at 11.4 m/s; traded for a
    # yaw moment, the braking halved and the ego still drifted 1.7 m across, into a car coming the other way
    steer = -0.011
    bend = np.linspace(0.0, 0.6, 31)  # 30 m of a right curve, radius 50 m, from the origin heading along x
    curve = LanePath.of_polyline("curve", np.column_stack([50.0 * np.sin(bend), -50.0 * (1.0 - np.cos(bend))]), 3.5, 14.0)
    ego = EgoState(0.0, 0.3, 0.02, 11.4, -8.0, steer)  # a little off the centre line and across it
    stop = Command(-8.0, steer)
    steering = BrakeSteering(PARAMS, DT)
    assert steering.holdable(steer)  # on a straight lane it would be held against
    assert steering.command(stop, ego, curve.with_ego(0.0, 0.3)) == stop
    assert steering.command(stop, ego, LANE.with_ego(0.0, 0.3)) == stop  # and so to the end of this stop
    steering.reset()
    traded = steering.command(stop, ego, LANE.with_ego(0.0, 0.3))
    assert traded.accel_mps2 > stop.accel_mps2 and traded.brake_yaw_moment_nm < 0.0
    # inside a junction (fault soak dqn 3,038,116) the stop is the shortest even where the lane runs straight
    steering.reset()
    assert steering.command(stop, replace(ego, lane_id=":201_12_0"), LANE.with_ego(0.0, 0.3)) == stop


def test_bad_brake_steer_settings_are_named():
    with pytest.raises(ValueError, match="holdable_share"):
        BrakeSteerConfig(holdable_share=1.5)
    with pytest.raises(ValueError, match="offset_gain_nm_per_m"):
        BrakeSteerConfig(offset_gain_nm_per_m=float("nan"))
