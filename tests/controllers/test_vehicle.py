import math

import pytest

from controllers.vehicle import DynamicBicycle, KinematicBicycle, VehicleParams, slip_angle
from hierarchy.types import Command, EgoState


def drive(commands, state=EgoState(0.0, 0.0, 0.0, 10.0), params=VehicleParams(), dt=0.1):
    plant = KinematicBicycle(state, params)
    return [plant.step(c, dt) for c in commands]


def test_straight_at_constant_speed_moves_speed_times_time():
    states = drive([Command(0.0, 0.0)] * 50)
    assert states[-1].x == pytest.approx(50.0, abs=1e-9)
    assert states[-1].y == pytest.approx(0.0, abs=1e-12)


def test_actuator_limits_are_never_exceeded():
    p = VehicleParams()
    commands = [Command(100.0 * (-1) ** (k // 7), 5.0 * (-1) ** (k // 5)) for k in range(200)]
    states = drive(commands, params=p)
    prev = EgoState(0.0, 0.0, 0.0, 10.0)
    for s in states:
        assert abs(s.steer_rad) <= p.max_steer_rad + 1e-12
        assert abs(s.steer_rad - prev.steer_rad) <= p.max_steer_rate_radps * 0.1 + 1e-12
        assert p.min_accel_mps2 - 1e-12 <= s.accel_mps2 <= p.max_accel_mps2 + 1e-12
        if s.speed_mps > 0.0:  # at standstill the brakes hold the car: acceleration drops to zero at once
            assert abs(s.accel_mps2 - prev.accel_mps2) <= p.max_jerk_mps3 * 0.1 + 1e-12
        assert s.speed_mps >= 0.0
        prev = s


def test_steady_turn_has_the_kinematic_yaw_rate():
    p = VehicleParams(max_steer_rate_radps=10.0)
    steer = 0.1
    states = drive([Command(0.0, steer)] * 100, params=p)
    expected = 10.0 * math.cos(slip_angle(steer, p)) * math.tan(steer) / p.wheelbase_m
    yaw_rate = (states[-1].yaw - states[-2].yaw) / 0.1
    assert yaw_rate == pytest.approx(expected, rel=1e-6)


def test_braking_stops_and_does_not_reverse():
    states = drive([Command(-8.0, 0.0)] * 60)
    assert states[-1].speed_mps == 0.0
    assert min(s.x for s in states[20:]) >= states[19].x - 1e-9


def test_non_finite_command_is_rejected():
    plant = KinematicBicycle(EgoState(0, 0, 0, 10.0))
    with pytest.raises(ValueError, match="non-finite"):
        plant.step(Command(float("nan"), 0.0), 0.1)
    with pytest.raises(ValueError, match="non-finite"):
        DynamicBicycle(EgoState(0, 0, 0, 10.0)).step(Command(-4.0, 0.0, brake_yaw_moment_nm=float("inf")), 0.1)


def test_bad_params_are_rejected():
    with pytest.raises(ValueError, match="min_accel_mps2"):
        VehicleParams(min_accel_mps2=5.0, max_accel_mps2=3.0)
    with pytest.raises(ValueError, match="cg_to_rear_m"):
        VehicleParams(cg_to_rear_m=3.0)
