"""The MPCs at and near a standstill: brakes held without a solve, the last metre of a hard stop solved, moving off."""

import numpy as np
import pytest

from controllers.mpc_casadi import NonlinearMpcCasadi
from controllers.mpc_osqp import LtvMpcOsqp
from controllers.vehicle import DynamicBicycle, VehicleParams
from hierarchy.types import EgoState, Trajectory

PARAMS = VehicleParams()
CONTROLLERS = {"osqp_ltv": lambda: LtvMpcOsqp(PARAMS), "casadi_ipopt": lambda: NonlinearMpcCasadi(PARAMS, mode="ipopt")}


def straight_reference(t0_s: float, speed_mps: np.ndarray, x0_m: float = 0.0) -> Trajectory:
    """A straight reference along +x sampled every 0.1 s from ``t0_s`` with the given speeds."""
    dt = 0.1
    x = x0_m + np.concatenate([[0.0], np.cumsum(0.5 * (speed_mps[1:] + speed_mps[:-1]) * dt)])
    n = len(speed_mps)
    return Trajectory(t0_s + dt * np.arange(n), x, np.zeros(n), np.zeros(n), speed_mps, np.zeros(n))


def braking_profile(v0_mps: float, decel_mps2: float) -> np.ndarray:
    """40 speeds every 0.1 s of a stop at ``decel_mps2``, then at rest."""
    return np.maximum(0.0, v0_mps - decel_mps2 * 0.1 * np.arange(40))


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_a_stopped_car_with_a_stopped_reference_holds_its_brakes_without_a_solve(name):
    controller = CONTROLLERS[name]()
    command = controller.control(EgoState(0.0, 0.0, 0.0, 0.0, steer_rad=0.05), straight_reference(0.0, np.zeros(40)))
    assert not command.fallback and command.solve_ms is None
    assert command.accel_mps2 < 0.0 and command.steer_rad == pytest.approx(0.0)  # the wheel is not turned at rest
    assert controller.stats.standstill_holds == 1 and controller.stats.solves == 0


def test_a_reference_that_creeps_off_only_beyond_the_lookahead_is_held_not_solved():
    # intersection fsm 6115: queued 1.8 m behind a standing car, the reference crept off 1.1 s ahead to 0.14 m/s at
    # the horizon's end, and OSQP, posed at v = 0, ran into its iteration limit: a fallback
    controller = LtvMpcOsqp(PARAMS)
    creeping = np.clip(0.13 * (0.1 * np.arange(40) - 1.1), 0.0, 0.14)
    assert controller.config.standstill_lookahead_s < 2.5 and creeping[:26].max() > controller.config.standstill_speed_mps
    command = controller.control(EgoState(0.0, 0.0, 0.0, 0.0), straight_reference(0.0, creeping))
    assert not command.fallback and controller.stats.solves == 0 and controller.stats.standstill_holds == 1


def test_a_hard_stop_is_solved_to_the_end_not_a_fallback():
    # braking at 4 m/s^2 to the end, re-planned from the current speed every step as the planner does: near
    # the stop the linear model's speed dips below zero under the braking left in the actuator's lag
    controller = LtvMpcOsqp(PARAMS)
    plant = DynamicBicycle(EgoState(0.0, 0.0, 0.0, 4.0), PARAMS)
    for step in range(30):
        state = plant.state
        command = controller.control(state, straight_reference(0.1 * step, braking_profile(state.speed_mps, 4.0), state.x))
        assert not command.fallback, (step, state.speed_mps, controller.stats.last_status)
        plant.step(command, 0.1)
    assert plant.state.speed_mps == 0.0 and controller.stats.standstill_holds >= 1


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_held_then_moving_off_follows_the_reference_without_a_fallback(name):
    controller = CONTROLLERS[name]()
    plant = DynamicBicycle(EgoState(0.0, 0.0, 0.0, 0.0), PARAMS)
    for step in range(80):
        t = 0.1 * step
        go_at_s = 4.0  # the reference moves off at 1.5 m/s^2 four seconds in
        speeds = np.clip(1.5 * (t + 0.1 * np.arange(40) - go_at_s), 0.0, None)
        state = plant.state
        command = controller.control(state, straight_reference(t, speeds, state.x))
        assert not command.fallback, (t, controller.stats.last_status)
        plant.step(command, 0.1)
    assert controller.stats.standstill_holds >= 30  # held until the reference moves within standstill_lookahead_s
    assert plant.state.speed_mps > 3.0 and plant.state.x > 4.0
    assert abs(plant.state.y) < 0.05
