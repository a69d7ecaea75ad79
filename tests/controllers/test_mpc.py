"""Both MPCs in closed loop on the dynamic plant (no SUMO): accuracy, limits, abort, failures, bad input."""

import math

import numpy as np
import pytest

from controllers.mpc_casadi import NonlinearMpcCasadi
from controllers.mpc_common import MpcConfig, MpcWeights, SolveResult
from controllers.mpc_osqp import LtvMpcOsqp
from controllers.vehicle import VehicleParams
from hierarchy.run.closed_loop import (
    LANE_WIDTH_M,
    SyntheticRoad,
    abort_schedule,
    lane_change_schedule,
    run_closed_loop,
)
from hierarchy.types import EgoState, Trajectory

PARAMS = VehicleParams()
CONTROLLERS = {
    "osqp_ltv": lambda: LtvMpcOsqp(PARAMS),
    "casadi_ipopt": lambda: NonlinearMpcCasadi(PARAMS, mode="ipopt"),
    "casadi_rti": lambda: NonlinearMpcCasadi(PARAMS, mode="rti"),
}


@pytest.fixture(scope="module", params=sorted(CONTROLLERS))
def lane_change(request):
    controller = CONTROLLERS[request.param]()
    record = run_closed_loop(SyntheticRoad.straight(), controller, EgoState(0.0, LANE_WIDTH_M, 0.0, 30.0), 10.0,
                             lane_change_schedule(1.0, origin_index=1, offset=1))
    return request.param, controller, record


def test_lane_change_at_30_mps_tracks_within_5_cm_rms_and_12_cm_max(lane_change):
    name, _, record = lane_change
    assert record.rms_m() <= 0.05, name
    assert record.max_m() <= 0.12, name
    assert abs(record.states[-1].y - 2 * LANE_WIDTH_M) < 0.05


def test_lane_change_violates_no_limit(lane_change):
    _, controller, record = lane_change
    steer = np.array([c.steer_rad for c in record.commands])
    accel = np.array([c.accel_mps2 for c in record.commands])
    assert np.all(np.abs(steer) <= PARAMS.max_steer_rad + 1e-6)
    assert np.all((accel >= PARAMS.min_accel_mps2 - 1e-6) & (accel <= PARAMS.max_accel_mps2 + 1e-6))
    assert np.all(np.abs(np.diff(steer)) <= PARAMS.max_steer_rate_radps * 0.1 + 1e-4)
    assert np.all(np.abs(np.diff(accel)) <= PARAMS.max_jerk_mps3 * 0.1 + 1e-4)
    assert not any(c.fallback for c in record.commands)
    assert controller.stats.failures == 0


def test_osqp_stops_a_converged_lane_change_solve_before_its_25th_iteration():
    """OSQP checks termination every 5 iterations: at its default of 25, each of these solves ran to the 25th."""
    record = run_closed_loop(SyntheticRoad.straight(), LtvMpcOsqp(PARAMS), EgoState(0.0, LANE_WIDTH_M, 0.0, 30.0), 4.0,
                             lane_change_schedule(1.0, origin_index=1, offset=1))
    iterations = np.array(record.iterations)
    assert np.median(iterations) <= 20
    assert np.all(iterations % 5 == 0)


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_90_degree_turn_of_radius_12_m_at_6_mps(name):
    record = run_closed_loop(SyntheticRoad.turn(12.0), CONTROLLERS[name](), EgoState(-60.0, 0.0, 0.0, 6.0), 30.0)
    assert record.rms_m() <= 0.06, name
    final = record.states[-1]
    assert final.y > 12.0 + 20.0  # went round the bend and on up the exit
    assert abs(final.d) < 0.05


@pytest.mark.parametrize("name", ["osqp_ltv", "casadi_rti"])
def test_lane_change_aborted_halfway_returns_to_the_origin_without_overshoot(name):
    # a 3.5 m change lasts about 5.9 s at the default comfort limits: abort after 3 s, about halfway
    record = run_closed_loop(SyntheticRoad.straight(), CONTROLLERS[name](), EgoState(0.0, LANE_WIDTH_M, 0.0, 30.0),
                             16.0, abort_schedule(1.0, 4.0, origin_index=1, offset=1))
    y = np.array([s.y for s in record.states])
    k_abort = 40
    assert y[k_abort] - LANE_WIDTH_M > 1.0  # it really was under way
    assert abs(y[-1] - LANE_WIDTH_M) < 0.05
    assert np.min(y[k_abort:]) > LANE_WIDTH_M - 0.10  # no overshoot beyond 10 cm past the origin centre


class FailingEveryThird(LtvMpcOsqp):
    """The real OSQP MPC whose solver fails on every third step (fault injection)."""

    def _solve(self, z0, ref, previous_input):
        if self.stats.solves % 3 == 2:
            return SolveResult(False, np.zeros((0, 2)), 0, "injected failure")
        return super()._solve(z0, ref, previous_input)


class AlwaysFailing(LtvMpcOsqp):
    def _solve(self, z0, ref, previous_input):
        return SolveResult(False, np.zeros((0, 2)), 0, "injected failure")


def test_injected_failures_use_the_shifted_solution_and_are_counted():
    controller = FailingEveryThird(PARAMS)
    record = run_closed_loop(SyntheticRoad.straight(), controller, EgoState(0.0, LANE_WIDTH_M, 0.0, 30.0), 8.0,
                             lane_change_schedule(1.0, origin_index=1, offset=1))
    flagged = sum(c.fallback for c in record.commands)
    assert controller.stats.failures == flagged == len(record.commands) // 3
    assert controller.stats.shifted_used == flagged and controller.stats.pure_pursuit_used == 0
    assert record.max_m() < 0.3


def test_a_solver_that_always_fails_falls_back_to_pure_pursuit_and_stays_on_its_lane():
    controller = AlwaysFailing(PARAMS)
    record = run_closed_loop(SyntheticRoad.straight(), controller, EgoState(0.0, LANE_WIDTH_M + 0.5, 0.0, 25.0), 10.0)
    assert all(c.fallback for c in record.commands)
    assert controller.stats.pure_pursuit_used == len(record.commands)
    assert abs(record.states[-1].d) < 0.05 and max(abs(s.d) for s in record.states) < 0.6


def test_time_budget_overrun_is_a_failure():
    controller = LtvMpcOsqp(PARAMS, MpcConfig(time_budget_ms=1e-6))
    record = run_closed_loop(SyntheticRoad.straight(), controller, EgoState(0.0, LANE_WIDTH_M, 0.0, 20.0), 2.0)
    assert controller.stats.overruns == len(record.commands) and all(c.fallback for c in record.commands)


def straight_reference(samples: int, dt: float = 0.1, speed: float = 20.0, curvature: float = 0.0) -> Trajectory:
    t = np.arange(samples) * dt
    return Trajectory(t=t, x=speed * t, y=np.zeros(samples), yaw=np.zeros(samples), speed_mps=np.full(samples, speed),
                      curvature=np.full(samples, curvature))


def test_reference_shorter_than_the_horizon_is_an_error():
    with pytest.raises(ValueError, match=r"reference covers 1.00 s, shorter than the MPC horizon of 2.50 s"):
        LtvMpcOsqp(PARAMS).control(EgoState(0.0, 0.0, 0.0, 20.0), straight_reference(11))


def test_non_finite_state_is_an_error_naming_the_field():
    with pytest.raises(ValueError, match="non-finite ego state in speed"):
        LtvMpcOsqp(PARAMS).control(EgoState(0.0, 0.0, 0.0, math.nan), straight_reference(31))


def test_bad_weights_and_limits_are_errors():
    with pytest.raises(ValueError, match="MpcWeights.lateral must be a finite number >= 0, got -1"):
        MpcWeights(lateral=-1.0)
    with pytest.raises(ValueError, match=r"state must have shape \(4,\), got \(3,\)"):
        MpcWeights.from_diagonals(np.ones(3), np.ones(2), np.ones(2))
    with pytest.raises(ValueError, match="lower bound above upper"):
        MpcConfig(accel_bounds_mps2=(2.0, -2.0))
    with pytest.raises(ValueError, match=r"LtvMpcOsqp: osqp_settings \{'check_terminaton': 5\}: .*check_terminaton"):
        LtvMpcOsqp(PARAMS, osqp_settings={"check_terminaton": 5})


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_lateral_acceleration_limit_that_a_hard_constraint_could_not_meet_is_absorbed_by_its_slack(name):
    # 0.05 rad of steering at 30 m/s is 16 m/s^2 of lateral acceleration; the steering rate limit cannot bring
    # it under 4 m/s^2 within a step, so a hard constraint would be infeasible
    controller = CONTROLLERS[name]()
    ego = EgoState(0.0, 0.0, 0.0, 30.0, steer_rad=0.05)
    command = controller.control(ego, straight_reference(31, speed=30.0))
    assert not command.fallback, controller.stats.last_status
    assert command.steer_rad < ego.steer_rad  # steering back towards straight


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_a_reference_no_car_can_follow_degrades_to_the_fallback_without_a_crash(name):
    # a 12 m radius at 30 m/s: the solvers give up (or run out of time) and the fallback drives
    controller = CONTROLLERS[name]()
    t = np.arange(31) * 0.1
    phi = 30.0 * t / 12.0
    circle = Trajectory(t=t, x=12 * np.sin(phi), y=12 * (1 - np.cos(phi)), yaw=phi, speed_mps=np.full(31, 30.0),
                        curvature=np.full(31, 1 / 12))
    for _ in range(3):
        command = controller.control(EgoState(0.0, 0.0, 0.0, 30.0), circle)
        assert math.isfinite(command.steer_rad) and abs(command.steer_rad) <= PARAMS.max_steer_rad + 1e-6
    assert controller.stats.solves == 3
    assert sum([controller.stats.shifted_used, controller.stats.pure_pursuit_used]) == controller.stats.failures


def speed_profile_reference(speeds_mps: np.ndarray, dt: float = 0.1) -> Trajectory:
    """A straight reference along x driving the given speed at each sample."""
    n = len(speeds_mps)
    x = np.concatenate([[0.0], np.cumsum((speeds_mps[1:] + speeds_mps[:-1]) / 2 * dt)])
    return Trajectory(t=np.arange(n) * dt, x=x, y=np.zeros(n), yaw=np.zeros(n), speed_mps=speeds_mps,
                      curvature=np.zeros(n))


def test_pulling_away_right_after_a_hard_stop_is_solved_with_the_brake_command_still_to_release():
    # intersection fsm 6114: a stop braked at 4 m/s^2 to its last centimetres, then at once a reference pulling
    # away; the brake command can rise only at the jerk limit, so the model's speed dips below zero first, and
    # a floor at zero (less the braking left in the actuator alone) was infeasible
    controller = LtvMpcOsqp(PARAMS)
    stopping = speed_profile_reference(np.concatenate([[1.28, 0.48], np.zeros(29)]))
    for _ in range(3):  # the brake command builds up at the jerk limit
        braking = controller.control(EgoState(0.0, 0.0, 0.0, 1.28, accel_mps2=-2.1), stopping)
    assert braking.accel_mps2 < -2.0 and not braking.fallback
    pulling_away = speed_profile_reference(np.minimum(np.arange(31) * 0.25, 5.0))
    command = controller.control(EgoState(0.0, 0.0, 0.0, 0.0), pulling_away)
    assert not command.fallback, controller.stats.last_status
    assert braking.accel_mps2 < command.accel_mps2 <= braking.accel_mps2 + PARAMS.max_jerk_mps3 * 0.1 + 1e-2
