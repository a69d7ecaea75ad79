"""Linear time-varying MPC on OSQP: the default controller.

The kinematic bicycle at the centre of gravity, with first-order steering and
acceleration actuators, is linearised along the reference (vectorised over the horizon)
and the QP is posed in deviations from the reference:

    min  sum_k e_k' Q_k e_k + du_k' R du_k + rate terms + w_s s_k
    s.t. e_{k+1} = A_k e_k + B_k du_k,  e_0 = z_0 - z_ref,0
         input bounds, steering-rate and jerk bounds on command changes,
         speed >= -(braking left in the actuator) * lag, or lower where even the brake command's
         fastest release at the jerk limit dips lower (the plant's brakes hold at zero, the model's
         do not), |lateral acceleration| <= a_max + s_k, s_k >= 0 (soft).

Q_k weighs the lateral and longitudinal error in the reference's frame. The sparsity
pattern is built once; each step only the values change (``update`` of P, A, q, l, u),
and the previous solution, shifted by one step, warm-starts the next.

Solver settings: eps_abs = eps_rel = 1e-3 (at 1e-4, tight turns at 6-7 m/s hit the
iteration limit on one step in four; at 1e-3 none do, and tracking stays within
4 cm RMS), polish off (it doubled the solve time here without changing the applied
input measurably), max_iter 1000 (at 200, 8 solves in 6 town episodes ran out, slowing hard for a tight
turn or starting from a stop; they converge within 1000, and the usual solve takes under 100),
check_termination 5 (at OSQP's default, 25, a solve converged in 13-20 iterations stops only at the 25th; a check
at every iteration costs more than it saves), scaling 2 Ruiz passes (the default 10 are redone at every update,
since the matrices change: 0.10 instead of 0.16 ms an update, and no more iterations),
time_limit = the controller's time budget when one is set. At a standstill the controller holds the
brakes without a solve (``GuardedMpc``): there the linearised model has no lateral dynamics.
"""

from __future__ import annotations

import numpy as np
import osqp
import scipy.sparse as sp

from controllers.mpc_common import GuardedMpc, MpcConfig, Reference, SolveResult, lag_factors
from controllers.vehicle import VehicleParams

NX, NU = 6, 2
X, Y, YAW, V, STEER, ACC = range(NX)
_ACCEPTED = (1, 2)  # OSQP_SOLVED, OSQP_SOLVED_INACCURATE
OSQP_SETTINGS = dict(eps_abs=1e-3, eps_rel=1e-3, max_iter=1000, polishing=False, warm_starting=True, verbose=False,
                     check_termination=5, scaling=2)


class _Pattern:
    """A sparse matrix assembled from groups of entries whose values may change every step."""

    def __init__(self, shape: tuple[int, int]):
        self.shape = shape
        self._rows: list[np.ndarray] = []
        self._cols: list[np.ndarray] = []
        self._values: list[np.ndarray] = []
        self._size = 0

    def add(self, rows, cols, values) -> slice:
        rows, cols = np.asarray(rows, dtype=int).ravel(), np.asarray(cols, dtype=int).ravel()
        values = np.broadcast_to(np.asarray(values, dtype=float), rows.shape).copy()
        self._rows.append(rows)
        self._cols.append(cols)
        self._values.append(values)
        start, self._size = self._size, self._size + len(rows)
        return slice(start, self._size)

    def build(self) -> sp.csc_matrix:
        rows, cols = np.concatenate(self._rows), np.concatenate(self._cols)
        self.values = np.concatenate(self._values)
        tags = sp.coo_matrix((np.arange(1, len(rows) + 1, dtype=float), (rows, cols)), shape=self.shape).tocsc()
        if tags.nnz != len(rows):
            raise AssertionError("duplicate entries in an MPC sparsity pattern")
        self.order = tags.data.astype(int) - 1
        return sp.csc_matrix((self.values[self.order], tags.indices, tags.indptr), shape=self.shape)

    def data(self) -> np.ndarray:
        """The values in the matrix's CSC order."""
        return self.values[self.order]


class LtvMpcOsqp(GuardedMpc):
    """LTV-MPC on OSQP (see the module docstring)."""

    name = "osqp_ltv"

    def __init__(self, params: VehicleParams = VehicleParams(), config: MpcConfig = MpcConfig(),
                 osqp_settings: dict | None = None):
        """``osqp_settings`` override ``OSQP_SETTINGS``, by OSQP's own names (an unknown name is a ValueError)."""
        super().__init__(params, config)
        N, dt = config.horizon, config.dt_s
        self.e_s, self.g_s, self.e_a, self.g_a = lag_factors(params, dt)
        self.nz, self.nu = NX * (N + 1), NU * N
        self.nvar = self.nz + self.nu + N
        k = np.arange(N)
        self._iz = lambda step, j: NX * step + j
        self._iu = lambda step, j: self.nz + NU * step + j
        self._is = self.nz + self.nu + k
        self._build_cost()
        self._build_constraints()
        settings = {**OSQP_SETTINGS, **(osqp_settings or {})}
        if config.time_budget_ms is not None:
            settings["time_limit"] = config.time_budget_ms / 1e3
        self._solver = osqp.OSQP()
        try:
            self._solver.setup(self._P_pattern.build(), self._q, self._A_pattern.build(), self._l, self._u, **settings)
        except ValueError as err:
            if not osqp_settings:
                raise
            raise ValueError(f"LtvMpcOsqp: osqp_settings {osqp_settings!r}: {err}") from err
        self._x_prev: np.ndarray | None = None
        lim = self.limits
        self._input_low = np.array([-lim.steer_rad, lim.accel_min_mps2])
        self._input_high = np.array([lim.steer_rad, lim.accel_max_mps2])
        self._input_step = np.array([lim.steer_rate_radps, lim.jerk_mps3]) * dt

    # --- structure, built once -------------------------------------------------------------

    def _build_cost(self) -> None:
        c, N, dt = self.config.weights, self.config.horizon, self.config.dt_s
        P = _Pattern((self.nvar, self.nvar))
        steps = np.arange(1, N + 1)
        factor = np.where(steps == N, c.terminal_factor, 1.0)
        self._position_weights = 2 * c.lateral * factor, 2 * c.longitudinal * factor
        iz = self._iz
        self._p_xx = P.add(iz(steps, X), iz(steps, X), 1.0)
        self._p_xy = P.add(iz(steps, X), iz(steps, Y), 0.0)
        self._p_yy = P.add(iz(steps, Y), iz(steps, Y), 1.0)
        P.add(iz(steps, YAW), iz(steps, YAW), 2 * c.heading * factor)
        P.add(iz(steps, V), iz(steps, V), 2 * c.speed * factor)
        P.add(iz(0, np.arange(NX)), iz(0, np.arange(NX)), 1e-6)  # e_0 is fixed; keeps P's diagonal complete
        P.add(iz(steps, np.full(N, STEER)), iz(steps, np.full(N, STEER)), 1e-6)
        P.add(iz(steps, np.full(N, ACC)), iz(steps, np.full(N, ACC)), 1e-6)
        k = np.arange(N)
        rate = np.array([c.steer_rate, c.jerk]) / dt ** 2
        inputs = np.array([c.steer, c.accel])
        last = (k == N - 1)
        for j in range(NU):
            P.add(self._iu(k, j), self._iu(k, j), 2 * (inputs[j] + rate[j] * np.where(last, 1.0, 2.0)))
            P.add(self._iu(k[:-1], j), self._iu(k[1:], j), -2 * rate[j])
        P.add(self._is, self._is, 2e-3)
        self._P_pattern = P
        self._twice_rate_weights = 2 * rate
        self._q = np.zeros(self.nvar)
        self._q[self._is] = c.slack

    def _build_constraints(self) -> None:
        N = self.config.horizon
        k = np.arange(N)
        A = _Pattern((0, 0))
        iz, iu = self._iz, self._iu
        rows = {}
        # e_0 = z_0 - z_ref,0, and the dynamics e_{k+1} - A_k e_k - B_k du_k = 0
        A.add(np.arange(NX * (N + 1)), np.arange(NX * (N + 1)), 1.0)
        dyn = lambda j: NX * (k + 1) + j  # noqa: E731
        self._a = {}
        for j, m in ((X, YAW), (X, V), (X, STEER), (Y, YAW), (Y, V), (Y, STEER), (YAW, V), (YAW, STEER)):
            self._a[(j, m)] = A.add(dyn(j), iz(k, m), 0.0)
        A.add(dyn(V), iz(k, ACC), -self.config.dt_s * self.g_a)
        for j in range(NX):
            diagonal = {STEER: -self.e_s, ACC: -self.e_a}.get(j, -1.0)
            A.add(dyn(j), iz(k, j), diagonal)
        self._b = {}
        for j, m in ((X, 0), (Y, 0), (YAW, 0)):
            self._b[(j, m)] = A.add(dyn(j), iu(k, m), 0.0)
        A.add(dyn(V), iu(k, 1), -(1.0 - self.g_a) * self.config.dt_s)
        A.add(dyn(STEER), iu(k, 0), -(1.0 - self.e_s))
        A.add(dyn(ACC), iu(k, 1), -(1.0 - self.e_a))
        row = NX * (N + 1)
        rows["input"] = row
        A.add(row + np.arange(NU * N), self.nz + np.arange(NU * N), 1.0)
        row += NU * N
        rows["rate"] = row
        A.add(row + np.arange(NU * N), self.nz + np.arange(NU * N), 1.0)
        A.add(row + NU + np.arange(NU * (N - 1)), self.nz + np.arange(NU * (N - 1)), -1.0)
        row += NU * N
        rows["speed"] = row
        A.add(row + k, iz(k + 1, V), 1.0)
        row += N
        rows["lat"] = row
        self._lat_plus = A.add(row + k, iz(k + 1, STEER), 1.0)
        A.add(row + k, self._is, -1.0)
        self._lat_minus = A.add(row + N + k, iz(k + 1, STEER), -1.0)
        A.add(row + N + k, self._is, -1.0)
        row += 2 * N
        rows["slack"] = row
        A.add(row + k, self._is, 1.0)
        row += N
        A.shape = (row, self.nvar)
        self._rows = rows
        self._A_pattern = A
        self._l = np.zeros(row)
        self._u = np.zeros(row)
        self._l[rows["speed"]:rows["speed"] + N] = 0.0
        self._u[rows["speed"]:rows["speed"] + N] = np.inf
        self._l[rows["lat"]:rows["lat"] + 2 * N] = -np.inf
        self._l[rows["slack"]:rows["slack"] + N] = 0.0
        self._u[rows["slack"]:rows["slack"] + N] = np.inf

    def _reset_solver(self) -> None:
        self._x_prev = None

    # --- per step ----------------------------------------------------------------------------

    def _update(self, z0: np.ndarray, ref: Reference, previous_input: np.ndarray) -> np.ndarray:
        """The QP's values for this step; returns the reference inputs (N, 2) the solution's deviations add to."""
        p, N, dt = self.params, self.config.horizon, self.config.dt_s
        L, lr = p.wheelbase_m, p.cg_to_rear_m
        psi, v, steer = ref.yaw[:-1], ref.speed[:-1], ref.steer
        ratio = lr / L
        ratio_tan = ratio * np.tan(steer)
        beta = np.arctan(ratio_tan)
        dbeta = ratio / np.cos(steer) ** 2 / (1.0 + ratio_tan ** 2)
        theta = psi + beta
        sin_t, cos_t = np.sin(theta), np.cos(theta)
        g_s = self.g_s
        # A_k and B_k entries, written as the negated coefficients that stand in the constraint rows
        # (common factors computed once, in the order the full products would take)
        vals = self._A_pattern.values
        a = self._a
        dt_v = dt * v
        x_yaw, y_yaw = dt_v * sin_t, dt_v * cos_t
        x_steer, y_steer = x_yaw * dbeta, y_yaw * dbeta
        yaw_steer = -dt_v * np.cos(beta) * dbeta / lr
        vals[a[(X, YAW)]] = x_yaw
        vals[a[(X, V)]] = -dt * cos_t
        vals[a[(X, STEER)]] = x_steer * g_s
        vals[a[(Y, YAW)]] = -y_yaw
        vals[a[(Y, V)]] = -dt * sin_t
        vals[a[(Y, STEER)]] = -(y_steer * g_s)
        vals[a[(YAW, V)]] = -dt * np.sin(beta) / lr
        vals[a[(YAW, STEER)]] = yaw_steer * g_s
        b = self._b
        vals[b[(X, 0)]] = x_steer * (1 - g_s)
        vals[b[(Y, 0)]] = -(y_steer * (1 - g_s))
        vals[b[(YAW, 0)]] = yaw_steer * (1 - g_s)
        lat_coeff = ref.speed[1:] ** 2 / L
        vals[self._lat_plus] = lat_coeff
        vals[self._lat_minus] = -lat_coeff
        # position weights rotated into the reference's frame
        heading = ref.path_heading[1:]
        sh, ch = np.sin(heading), np.cos(heading)
        w_lat, w_lon = self._position_weights
        pv = self._P_pattern.values
        pv[self._p_xx] = w_lon * ch ** 2 + w_lat * sh ** 2
        pv[self._p_xy] = (w_lon - w_lat) * ch * sh
        pv[self._p_yy] = w_lon * sh ** 2 + w_lat * ch ** 2
        # bounds
        rows = self._rows
        u_ref = np.empty((N, NU))
        u_ref[:, 0], u_ref[:, 1] = ref.steer, ref.accel
        e0 = z0 - np.array([ref.x[0], ref.y[0], ref.yaw[0], ref.speed[0], ref.steer[0], ref.accel[0]])
        lower, upper = self._l, self._u
        lower[:NX], upper[:NX] = e0, e0
        low, high, step = self._input_low, self._input_high, self._input_step
        r = rows["input"]
        lower[r:r + NU * N] = (low - u_ref).ravel()
        upper[r:r + NU * N] = (high - u_ref).ravel()
        change = np.empty((N, NU))  # reference change per step, k = 0..N-1
        change[0] = u_ref[0] - previous_input
        change[1:] = u_ref[1:] - u_ref[:-1]
        r = rows["rate"]
        lower[r:r + NU * N] = (-step - change).ravel()
        upper[r:r + NU * N] = (step - change).ravel()
        r = rows["speed"]
        # the plant's brakes hold it at zero, the linear model's do not: the braking still in the actuator (up to
        # |a| * lag) and the brake command's release at the jerk limit (the fastest the model's speed can rise)
        # take it below zero, which made a hard stop's last centimetres and a start right after one infeasible;
        # 1 cm/s more keeps OSQP off a floor it can only touch (a start from standstill hit its iteration limit)
        held = -ref.speed[1:] - max(0.0, -z0[ACC]) * self.params.accel_lag_s
        lower[r:r + N] = np.minimum(held, self._fastest_speed_error(e0, u_ref[:, 1], float(previous_input[1]))) - 0.01
        a_max = self.config.max_lat_accel_mps2
        steer_state_ref = np.concatenate((ref.steer[1:], ref.steer[-1:]))
        r = rows["lat"]
        upper[r:r + N] = a_max - lat_coeff * steer_state_ref
        upper[r + N:r + 2 * N] = a_max + lat_coeff * steer_state_ref
        # linear cost of the rate terms
        change_step = change.copy()  # this step's change less the next one's (none after the last)
        change_step[:-1] -= change[1:]
        self._q[self.nz:self.nz + NU * N] = (self._twice_rate_weights * change_step).ravel()
        return u_ref

    def _fastest_speed_error(self, e0: np.ndarray, accel_ref: np.ndarray, previous_accel: float) -> np.ndarray:
        """The speed error at steps 1..N with the acceleration command raised as fast as the jerk limit allows
        (the highest speed the model can reach: its speed rows are only bounded below)."""
        dt, step, high = self.config.dt_s, float(self._input_step[1]), float(self._input_high[1])
        from_state, from_input = dt * self.g_a, dt * (1.0 - self.g_a)
        keep, take = self.e_a, 1.0 - self.e_a
        e_v, e_acc, command, reached = float(e0[V]), float(e0[ACC]), previous_accel, []
        for ref_accel in accel_ref.tolist():
            command = min(command + step, high)
            du = command - ref_accel
            e_v, e_acc = e_v + from_state * e_acc + from_input * du, keep * e_acc + take * du
            reached.append(e_v)
        return np.array(reached)

    def _solve(self, z0: np.ndarray, ref: Reference, previous_input: np.ndarray) -> SolveResult:
        u_ref = self._update(z0, ref, previous_input)
        solver = self._solver
        solver.update(Px=self._P_pattern.data(), Ax=self._A_pattern.data(), q=self._q, l=self._l, u=self._u)
        if self._x_prev is not None:
            x = self._x_prev
            shifted = np.concatenate([x[NX:self.nz], x[self.nz - NX:self.nz], x[self.nz + NU:self.nz + self.nu],
                                      x[self.nz + self.nu - NU:self.nz + self.nu], x[self.nz + self.nu:]])
            solver.warm_start(x=shifted)
        result = solver.solve(raise_error=False)
        status = int(result.info.status_val)
        iterations = int(result.info.iter)
        if status not in _ACCEPTED or result.x is None:
            return SolveResult(False, np.zeros((0, NU)), iterations, str(result.info.status))
        self._x_prev = result.x
        du = result.x[self.nz:self.nz + self.nu].reshape(-1, NU)
        inputs = u_ref + du
        return SolveResult(True, inputs, iterations, str(result.info.status))
