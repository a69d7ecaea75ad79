"""Control-side faults on the real vehicle model: injected as specified, seen by the actuator monitor, compensated."""

import math
from dataclasses import replace

import numpy as np
import pytest

from controllers.faults import ControlFaults
from controllers.health import ActuatorMonitor
from controllers.vehicle import DynamicBicycle, VehicleParams
from hierarchy.faults import Fault
from hierarchy.types import Command, EgoState

DT = 0.1
PARAMS = VehicleParams()


def demanding_commands(t: float) -> Command:
    """Cruising with a lane-change-like steering wave every 4 s and a braking pulse every 5 s."""
    steer = 0.01 * math.sin(2 * math.pi * t / 4.0) if (t % 8.0) < 4.0 else 0.0
    accel = -3.0 if (t % 5.0) < 1.5 else 1.3  # about as much speed gained as lost
    return Command(accel_mps2=accel, steer_rad=steer)


def drive(faults=(), seconds=30.0, compensate=False):
    """The bicycle under ``demanding_commands`` through the injected faults; the monitor's verdict per tick."""
    plant = DynamicBicycle(EgoState(0.0, 0.0, 0.0, 25.0), PARAMS)
    injected, monitor = ControlFaults(tuple(faults), seed=0), ActuatorMonitor(PARAMS, DT)
    last, verdicts, speeds = None, [], []
    for k in range(int(seconds / DT)):
        t = k * DT
        verdicts.append(monitor.update(plant.state, last))
        command = demanding_commands(t)
        if compensate:
            command = monitor.compensate(command)
        last = command
        plant.step(injected.actuate(command, plant.state, t), DT)
        speeds.append(plant.state.speed_mps)
    return verdicts, monitor, speeds


def first(verdicts, kind):
    return next((k * DT for k, v in enumerate(verdicts) if v == kind), None)


def test_healthy_actuators_raise_no_fault():
    verdicts, monitor, speeds = drive()
    assert min(speeds) > 15.0  # rolling all along: the monitor watches only a moving car
    assert set(verdicts) == {None} and monitor.braking_effectiveness == 1.0


def test_a_stuck_steering_is_declared_soon_after_the_first_steering_demand():
    verdicts, _, _ = drive([Fault("steering_stuck", 10.0, 30.0)])
    assert first(verdicts, "steering") is not None and 10.0 <= first(verdicts, "steering") <= 10.8
    assert verdicts[-1] == "steering"  # once declared it stays


def test_weak_brakes_are_declared_measured_and_compensated():
    verdicts, monitor, _ = drive([Fault("weak_brakes", 10.0, 30.0, 0.6)])
    assert 10.0 <= first(verdicts, "braking") <= 10.6  # the braking pulse at 10 s
    assert monitor.braking_effectiveness == pytest.approx(0.4, abs=0.05)
    assert monitor.compensate(Command(-1.0, 0.0)).accel_mps2 == pytest.approx(-1.0 / monitor.braking_effectiveness)
    assert monitor.compensate(Command(-6.0, 0.0)).accel_mps2 == PARAMS.min_accel_mps2  # within the brakes' limit
    assert monitor.compensate(Command(1.0, 0.0)).accel_mps2 == 1.0


def test_the_share_weak_brakes_give_is_measured_in_a_hard_stop_too():
    # fault soak dqn 3,037,096: 80 % of the braking lost, a hard stop asked; the healthy brakes' response to it is
    # jerk-limited, and measured against it the weak brakes seemed to give 0.45 of what was asked, not 0.20, so
    # a stop at 2 m/s^2 was asked at 4.4 and given at 0.9
    plant = DynamicBicycle(EgoState(0.0, 0.0, 0.0, 15.0), PARAMS)
    injected, monitor = ControlFaults((Fault("weak_brakes", 0.0, 10.0, 0.8),), seed=0), ActuatorMonitor(PARAMS, DT)
    last = None
    for k in range(12):
        monitor.update(plant.state, last)
        last = Command(-8.0, 0.0)
        plant.step(injected.actuate(last, plant.state, k * DT), DT)
    monitor.update(plant.state, last)
    assert monitor.fault == "braking" and monitor.braking_effectiveness == pytest.approx(0.2, abs=0.01)


def test_injected_faults_act_only_in_their_interval():
    injected = ControlFaults((Fault("weak_brakes", 5.0, 6.0, 0.5), Fault("steering_stuck", 5.0, 6.0)), seed=0)
    injected.reset(time_origin_s=100.0)
    state = EgoState(0.0, 0.0, 0.0, 20.0, steer_rad=0.02)
    assert injected.actuate(Command(-2.0, 0.1), state, 104.9) == Command(-2.0, 0.1)
    assert injected.actuate(Command(-2.0, 0.1), state, 105.0) == Command(-1.0, 0.02)
    assert injected.actuate(Command(-2.0, 0.1), replace(state, steer_rad=0.05), 105.5) == Command(-1.0, 0.02)  # held
    solver = ControlFaults((Fault("solver", 0.0, 1.0, 0.5),), seed=3)
    fails = [solver.solve_fails(t) for t in np.arange(0.0, 1.0, 0.001)]
    assert 0.4 < np.mean(fails) < 0.6 and not solver.solve_fails(1.0)


@pytest.mark.parametrize("spec, message", [
    (("weak_brakes", 0.0, 1.0, 1.5), r"magnitude must lie in \(0, 1\]"),
    (("solver", 0.0, 1.0, 0.0), r"magnitude must lie in \(0, 1\]"),
    (("steering_stuck", 0.0, 1.0, 0.5), "takes no magnitude"),
    (("weak_brakes", 0.0, 1.0, float("nan")), "magnitude must lie"),
])
def test_bad_control_fault_magnitudes_are_named(spec, message):
    with pytest.raises(ValueError, match=message):
        Fault(*spec)


def test_a_solver_fault_needs_an_mpc():
    from hierarchy.run.config import RunConfig

    with pytest.raises(ValueError, match="'solver' fault needs an MPC controller"):
        RunConfig(controller="pure-pursuit", faults=(Fault("solver", 0.0, 10.0),))
