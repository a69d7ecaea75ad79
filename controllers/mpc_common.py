"""What both MPCs share: configuration, the reference they track, the prediction model's constants,
and the failure handling (shifted previous solution, then pure pursuit), counted."""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import VehicleParams
from hierarchy.types import Command, EgoState, Trajectory
from hierarchy.validation import require_finite

STATE_NAMES = ("x", "y", "yaw", "speed", "steer", "accel")


@dataclass(frozen=True)
class MpcWeights:
    """Cost weights: errors in the reference's frame (m, rad, m/s), inputs against the reference, input rates."""

    lateral: float = 200.0
    longitudinal: float = 2.0
    heading: float = 100.0
    speed: float = 2.0
    steer: float = 1.0
    accel: float = 0.05
    steer_rate: float = 20.0
    jerk: float = 0.05
    terminal_factor: float = 3.0
    slack: float = 1000.0

    def __post_init__(self) -> None:
        require_finite(self, strict=False)

    @classmethod
    def from_diagonals(cls, state: np.ndarray, inputs: np.ndarray, rates: np.ndarray, **rest: float) -> MpcWeights:
        """Weights from diagonals: state (lateral, longitudinal, heading, speed), inputs and rates (steer, accel)."""
        for name, array, size in (("state", state, 4), ("inputs", inputs, 2), ("rates", rates, 2)):
            if np.shape(array) != (size,):
                raise ValueError(f"MpcWeights.from_diagonals: {name} must have shape ({size},), got {np.shape(array)}")
        return cls(*map(float, state), *map(float, inputs), *map(float, rates), **rest)


@dataclass(frozen=True)
class MpcConfig:
    """Horizon, weights, soft limits and solver budget shared by both MPCs.

    ``time_budget_ms`` is a wall-clock deadline: a solve that takes longer is treated as a
    failure. It is off by default, because a deadline makes a simulated run depend on how
    busy the machine is (the same seed would no longer give the same metrics); the solvers'
    iteration limits bound the work instead. Set it when the stack drives in real time.
    """

    horizon: int = 25
    dt_s: float = 0.1
    weights: MpcWeights = field(default_factory=MpcWeights)
    max_lat_accel_mps2: float = 4.0
    accel_bounds_mps2: tuple[float, float] | None = None
    time_budget_ms: float | None = None
    max_shifted_steps: int = 5
    standstill_speed_mps: float = 0.1
    standstill_hold_decel_mps2: float = 0.3
    standstill_lookahead_s: float = 1.0  # held while the reference stays stopped this long; re-checked every tick

    def __post_init__(self) -> None:
        if not (isinstance(self.horizon, int) and self.horizon >= 2):
            raise ValueError(f"MpcConfig.horizon must be an integer >= 2, got {self.horizon!r}")
        require_finite(self, ("dt_s", "max_lat_accel_mps2", "standstill_speed_mps", "standstill_hold_decel_mps2",
                              "standstill_lookahead_s"))
        if self.time_budget_ms is not None and not self.time_budget_ms > 0:
            raise ValueError(f"MpcConfig.time_budget_ms must be > 0 or None, got {self.time_budget_ms}")
        if self.accel_bounds_mps2 is not None and not self.accel_bounds_mps2[0] < self.accel_bounds_mps2[1]:
            raise ValueError(f"MpcConfig.accel_bounds_mps2: lower bound above upper: {self.accel_bounds_mps2}")


@dataclass(frozen=True)
class Limits:
    """Input limits of the controller (the plant's, possibly tightened)."""

    steer_rad: float
    steer_rate_radps: float
    accel_min_mps2: float
    accel_max_mps2: float
    jerk_mps3: float

    @classmethod
    def of(cls, params: VehicleParams, config: MpcConfig) -> Limits:
        low, high = config.accel_bounds_mps2 or (params.min_accel_mps2, params.max_accel_mps2)
        low, high = max(low, params.min_accel_mps2), min(high, params.max_accel_mps2)
        if not low < high:
            raise ValueError(f"acceleration bounds [{low}, {high}] are empty")
        return cls(params.max_steer_rad, params.max_steer_rate_radps, low, high, params.max_jerk_mps3)


@dataclass(frozen=True)
class Reference:
    """The trajectory resampled at the MPC's steps k = 0..N, with feed-forward inputs for k = 0..N-1."""

    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    path_heading: np.ndarray
    steer: np.ndarray
    accel: np.ndarray


def initial_state(ego: EgoState) -> np.ndarray:
    """The MPC state of the ego; a non-finite value is an error naming the field."""
    z = np.array([ego.x, ego.y, ego.yaw, ego.speed_mps, ego.steer_rad, ego.accel_mps2], dtype=float)
    bad = [name for name, value in zip(STATE_NAMES, z) if not math.isfinite(value)]
    if bad:
        raise ValueError(f"MPC got a non-finite ego state in {', '.join(bad)}: {ego}")
    return z


_REFERENCE_FIELDS = ("x", "y", "yaw", "speed_mps", "curvature")


def resample_reference(trajectory: Trajectory, horizon: int, dt_s: float, params: VehicleParams,
                       ego_yaw: float) -> Reference:
    """Interpolate the trajectory at the MPC steps; steering from curvature, acceleration from speed."""
    t = np.asarray(trajectory.t, dtype=float)
    if len(t) < 2:
        raise ValueError(f"reference has {len(t)} samples; the MPC needs at least 2")
    span = t[-1] - t[0]
    if span < horizon * dt_s - 1e-6:
        raise ValueError(f"reference covers {span:.2f} s, shorter than the MPC horizon of {horizon * dt_s:.2f} s "
                         f"({horizon} steps of {dt_s} s)")
    if not np.isfinite(np.concatenate([getattr(trajectory, name) for name in _REFERENCE_FIELDS])).all():
        bad = [n for n in _REFERENCE_FIELDS if not np.isfinite(getattr(trajectory, n)).all()]
        raise ValueError(f"reference {', '.join(bad)} has non-finite values")
    yaw = np.asarray(trajectory.yaw, dtype=float)
    if np.abs(np.diff(yaw)).max() > math.pi:
        yaw = np.unwrap(yaw)
    turns = round((ego_yaw - yaw[0]) / (2 * math.pi))
    if turns:
        yaw = yaw + 2 * math.pi * turns
    steps = np.diff(t[:horizon + 1])
    if len(t) > horizon and abs(steps.max() - dt_s) < 1e-9 and abs(steps.min() - dt_s) < 1e-9:
        n = horizon + 1  # the planner's steps are the MPC's: no interpolation needed
        x, y, yaw_k = trajectory.x[:n], trajectory.y[:n], yaw[:n]
        speed, curvature = trajectory.speed_mps[:n], trajectory.curvature[:n]
    else:
        times = t[0] + np.arange(horizon + 1) * dt_s
        x, y, yaw_k = np.interp(times, t, trajectory.x), np.interp(times, t, trajectory.y), np.interp(times, t, yaw)
        speed, curvature = np.interp(times, t, trajectory.speed_mps), np.interp(times, t, trajectory.curvature)
    sideslip = np.arcsin(np.clip(params.cg_to_rear_m * curvature, -0.9, 0.9))
    steer = np.clip(np.arctan(params.wheelbase_m * curvature / np.cos(sideslip)), -params.max_steer_rad,
                    params.max_steer_rad)
    return Reference(x=np.asarray(x, dtype=float), y=np.asarray(y, dtype=float), yaw=yaw_k,
                     speed=np.asarray(speed, dtype=float), path_heading=yaw_k + sideslip, steer=steer[:-1],
                     accel=np.diff(speed) / dt_s)


def lag_factors(params: VehicleParams, dt_s: float) -> tuple[float, float, float, float]:
    """Exact zero-order-hold discretisation of the first-order actuators.

    Returns (e_steer, g_steer, e_accel, g_accel): the state keeps ``e`` of its value over a
    step, and ``g`` is the share of the step's mean value that is still the old state.
    """
    def pair(tau: float) -> tuple[float, float]:
        e = math.exp(-dt_s / tau)
        return e, tau / dt_s * (1.0 - e)
    e_s, g_s = pair(params.steer_lag_s)
    e_a, g_a = pair(params.accel_lag_s)
    return e_s, g_s, e_a, g_a


# a solved problem meets its bounds only to the solver's tolerance (OSQP: 1e-3 absolute plus 1e-3 relative to the
# constraint values): at 1e-3 a solve of a start from a hard stop, 0.0011 m/s^2 over the limit, was thrown away.
# The plant clips every request to its limits.
LIMIT_TOLERANCE = 1e-2


@dataclass
class ControllerStats:
    """Counts of what the controller did; fallbacks are also flagged on each Command."""

    solves: int = 0
    failures: int = 0
    overruns: int = 0
    shifted_used: int = 0
    pure_pursuit_used: int = 0
    standstill_holds: int = 0
    last_iterations: int = 0
    last_status: str = ""


@dataclass(frozen=True)
class SolveResult:
    ok: bool
    inputs: np.ndarray
    iterations: int
    status: str


class GuardedMpc:
    """Template for an MPC: solve, check, and on failure or overrun degrade safely.

    Subclasses implement ``_solve(z0, reference, previous_input) -> SolveResult`` with
    inputs of shape (N, 2) = (steer, accel). A solution is applied only if the solver
    says it solved, it arrived within the time budget, and it is finite and within limits.
    """

    name = "mpc"

    def __init__(self, params: VehicleParams, config: MpcConfig):
        self.params, self.config = params, config
        self.limits = Limits.of(params, config)
        self.stats = ControllerStats()
        self._fallback_controller = PurePursuitController(params)
        self._previous_inputs: np.ndarray | None = None
        self._previous_age = 0
        self._last_command = np.zeros(2)
        self.fail_solve: Callable[[float], bool] | None = None  # fault injection: whether the solve at time t fails

    def reset(self) -> None:
        self._previous_inputs, self._previous_age = None, 0
        self._last_command = np.zeros(2)
        self._fallback_controller.reset()
        self._reset_solver()

    def _reset_solver(self) -> None:
        """Forget warm-start data (subclasses)."""

    def _solve(self, z0: np.ndarray, ref: Reference, previous_input: np.ndarray) -> SolveResult:
        raise NotImplementedError

    def _acceptable(self, result: SolveResult) -> bool:
        u = result.inputs
        if not (result.ok and u.shape == (self.config.horizon, 2)):
            return False
        lim, accel = self.limits, u[:, 1]
        # a NaN fails every comparison and an infinity the bounds: no separate finiteness test
        return bool(np.abs(u[:, 0]).max() <= lim.steer_rad + LIMIT_TOLERANCE
                    and accel.min() >= lim.accel_min_mps2 - LIMIT_TOLERANCE
                    and accel.max() <= lim.accel_max_mps2 + LIMIT_TOLERANCE)

    def control(self, ego: EgoState, trajectory: Trajectory) -> Command:
        z0 = initial_state(ego)
        ref = resample_reference(trajectory, self.config.horizon, self.config.dt_s, self.params, ego.yaw)
        lim, (steer, accel) = self.limits, self._last_command.tolist()
        previous = np.array([min(max(steer, -lim.steer_rad), lim.steer_rad),
                             min(max(accel, lim.accel_min_mps2), lim.accel_max_mps2)])
        if self._standing_still(z0, ref):
            return self._hold(previous)
        start = time.perf_counter()
        try:
            injected = self.fail_solve is not None and self.fail_solve(float(trajectory.t[0]))
            result = SolveResult(False, np.zeros((0, 2)), 0, "injected failure") if injected \
                else self._solve(z0, ref, previous)
        except (RuntimeError, ArithmeticError) as err:  # a solver that raised instead of reporting
            result = SolveResult(False, np.zeros((0, 2)), 0, f"exception: {err}")
        solve_ms = (time.perf_counter() - start) * 1e3
        self.stats.solves += 1
        self.stats.last_iterations, self.stats.last_status = result.iterations, result.status
        budget = self.config.time_budget_ms
        overrun = budget is not None and solve_ms > budget
        if not overrun and self._acceptable(result):
            self._previous_inputs, self._previous_age = result.inputs, 0
            return self._apply(result.inputs[0], False, solve_ms)
        self.stats.failures += 1
        self.stats.overruns += int(overrun)
        self._reset_solver()
        if self._previous_inputs is not None and self._previous_age + 1 < min(self.config.max_shifted_steps + 1,
                                                                               self.config.horizon):
            self._previous_age += 1
            self.stats.shifted_used += 1
            return self._apply(self._previous_inputs[self._previous_age], True, solve_ms)
        self._previous_inputs = None
        self.stats.pure_pursuit_used += 1
        command = self._fallback_controller.control(ego, trajectory)
        return self._apply(np.array([command.steer_rad, command.accel_mps2]), True, solve_ms)

    def _standing_still(self, z0: np.ndarray, ref: Reference) -> bool:
        """Stopped, and the reference stays stopped for ``standstill_lookahead_s``.

        At standstill the linearised bicycle has no lateral dynamics and no brake hold, so the QP
        is degenerate there: OSQP then ran into its iteration limit on most such steps, and on one
        whose reference crept off only at the horizon's end (0.14 m/s after 2.5 s)."""
        limit = self.config.standstill_speed_mps
        ahead = ref.speed[:int(round(self.config.standstill_lookahead_s / self.config.dt_s)) + 1]
        return bool(z0[3] < limit and np.max(ahead) < limit)

    def _hold(self, previous: np.ndarray) -> Command:
        """Hold the brakes and the wheel where it is until the reference moves again; no solve, not a fallback."""
        self.stats.standstill_holds += 1
        self._previous_inputs = None
        self._reset_solver()
        command = self._apply(np.array([previous[0], -self.config.standstill_hold_decel_mps2]), False, None)
        self._last_command[1] = 0.0  # held brakes leave the actuator at zero: the next solve's jerk starts there
        return command

    def _apply(self, u: np.ndarray, fallback: bool, solve_ms: float | None) -> Command:
        self._last_command = np.array(u, dtype=float)
        return Command(accel_mps2=float(u[1]), steer_rad=float(u[0]), fallback=fallback, solve_ms=solve_ms)
