"""Nonlinear MPC in CasADi: multiple shooting on the same model, cost and constraints as the LTV-MPC.

The NLP is built once as an ``nlpsol`` function whose parameters are the initial state,
the reference and the previous input; every step calls it, warm-started from the
previous solution shifted by one step (primal and dual). Two modes:

- ``ipopt``: solved to convergence by ipopt with MUMPS;
- ``rti``: the real-time iteration, one SQP iteration (``sqpmethod`` with ``qrqp``) per step.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from controllers.mpc_common import GuardedMpc, MpcConfig, Reference, SolveResult
from controllers.vehicle import VehicleParams

NX, NU = 6, 2


def _model(params: VehicleParams, dt: float):
    """One step of the kinematic bicycle at the centre of gravity with first-order actuators (RK4, ZOH input)."""
    z, u = ca.SX.sym("z", NX), ca.SX.sym("u", NU)
    L, lr = params.wheelbase_m, params.cg_to_rear_m

    def f(z, u):
        beta = ca.atan(lr / L * ca.tan(z[4]))
        return ca.vertcat(z[3] * ca.cos(z[2] + beta), z[3] * ca.sin(z[2] + beta), z[3] * ca.sin(beta) / lr, z[5],
                          (u[0] - z[4]) / params.steer_lag_s, (u[1] - z[5]) / params.accel_lag_s)

    k1 = f(z, u)
    k2 = f(z + dt / 2 * k1, u)
    k3 = f(z + dt / 2 * k2, u)
    k4 = f(z + dt * k3, u)
    return ca.Function("step", [z, u], [z + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])


class NonlinearMpcCasadi(GuardedMpc):
    """Multiple-shooting NMPC (see the module docstring)."""

    def __init__(self, params: VehicleParams = VehicleParams(), config: MpcConfig = MpcConfig(), mode: str = "ipopt"):
        if mode not in ("ipopt", "rti"):
            raise ValueError(f"NonlinearMpcCasadi mode must be 'ipopt' or 'rti', got {mode!r}")
        super().__init__(params, config)
        self.mode = mode
        self.name = f"casadi_{mode}"
        self._build()
        self._warm: dict | None = None
        self._solve_once_to_load()

    def _solve_once_to_load(self) -> None:
        """The first call of a CasADi solver loads and allocates (tens of ms): pay that here, not mid-drive."""
        N = self.config.horizon
        still = Reference(np.zeros(N + 1), np.zeros(N + 1), np.zeros(N + 1), np.full(N + 1, 10.0), np.zeros(N + 1),
                          np.zeros(N), np.zeros(N))
        self._solve(np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0]), still, np.zeros(2))
        self._warm = None

    def _build(self) -> None:
        p, cfg, w = self.params, self.config, self.config.weights
        N, dt = cfg.horizon, cfg.dt_s
        step = _model(p, dt)
        Z, U, S = ca.SX.sym("Z", NX, N + 1), ca.SX.sym("U", NU, N), ca.SX.sym("S", N)
        z0, u_prev = ca.SX.sym("z0", NX), ca.SX.sym("u_prev", NU)
        ref = ca.SX.sym("ref", 5, N + 1)  # x, y, yaw, speed, path heading
        u_ref = ca.SX.sym("u_ref", NU, N)
        cost, g = 0, [Z[:, 0] - z0]
        rate_w = [w.steer_rate / dt ** 2, w.jerk / dt ** 2]
        for k in range(N):
            g.append(Z[:, k + 1] - step(Z[:, k], U[:, k]))
            e = Z[:, k + 1]
            factor = w.terminal_factor if k == N - 1 else 1.0
            dx, dy = e[0] - ref[0, k + 1], e[1] - ref[1, k + 1]
            heading = ref[4, k + 1]
            lon = ca.cos(heading) * dx + ca.sin(heading) * dy
            lat = -ca.sin(heading) * dx + ca.cos(heading) * dy
            cost += factor * (w.lateral * lat ** 2 + w.longitudinal * lon ** 2 + w.heading * (e[2] - ref[2, k + 1]) ** 2
                              + w.speed * (e[3] - ref[3, k + 1]) ** 2)
            cost += w.steer * (U[0, k] - u_ref[0, k]) ** 2 + w.accel * (U[1, k] - u_ref[1, k]) ** 2
            change = U[:, k] - (u_prev if k == 0 else U[:, k - 1])
            g.append(change)
            cost += rate_w[0] * change[0] ** 2 + rate_w[1] * change[1] ** 2
            g.append(e[3] ** 2 * ca.tan(e[4]) / p.wheelbase_m - S[k])
            g.append(e[3] ** 2 * ca.tan(e[4]) / p.wheelbase_m + S[k])
            cost += w.slack * S[k] + 1e-3 * S[k] ** 2
        variables = ca.vertcat(ca.vec(Z), ca.vec(U), S)
        parameters = ca.vertcat(z0, u_prev, ca.vec(ref), ca.vec(u_ref))
        nlp = {"x": variables, "p": parameters, "f": cost, "g": ca.vertcat(*g)}
        if self.mode == "ipopt":
            options = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False, "ipopt.linear_solver": "mumps",
                       "ipopt.tol": 1e-6, "ipopt.max_iter": 100, "ipopt.warm_start_init_point": "yes",
                       "ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6,
                       "ipopt.mu_init": 1e-4, "expand": True}
            self._solver = ca.nlpsol("nmpc", "ipopt", nlp, options)
        else:
            options = {"qpsol": "qrqp", "max_iter": 1, "print_header": False, "print_iteration": False,
                       "print_time": False, "print_status": False, "error_on_fail": False, "expand": True,
                       "qpsol_options": {"print_iter": False, "print_header": False, "print_info": False,
                                         "error_on_fail": False}}
            self._solver = ca.nlpsol("nmpc_rti", "sqpmethod", nlp, options)
        lim = self.limits
        inf = np.inf
        lbx = np.full(variables.shape[0], -inf)
        ubx = np.full(variables.shape[0], inf)
        nz = NX * (N + 1)
        speed_index = np.arange(N + 1) * NX + 3
        lbx[speed_index] = 0.0
        lbx[nz:nz + NU * N:2], ubx[nz:nz + NU * N:2] = -lim.steer_rad, lim.steer_rad
        lbx[nz + 1:nz + NU * N:2], ubx[nz + 1:nz + NU * N:2] = lim.accel_min_mps2, lim.accel_max_mps2
        lbx[nz + NU * N:] = 0.0
        a_max = cfg.max_lat_accel_mps2
        per_step = [np.zeros(NX), np.array([-lim.steer_rate_radps * dt, -lim.jerk_mps3 * dt]),
                    np.array([-inf]), np.array([-a_max])]
        per_step_u = [np.zeros(NX), np.array([lim.steer_rate_radps * dt, lim.jerk_mps3 * dt]),
                      np.array([a_max]), np.array([inf])]
        self._lbg = np.concatenate([np.zeros(NX)] + per_step * N)
        self._ubg = np.concatenate([np.zeros(NX)] + per_step_u * N)
        self._lbx, self._ubx = lbx, ubx
        self._nz = nz

    def _reset_solver(self) -> None:
        self._warm = None

    def _initial_guess(self, z0: np.ndarray, ref: Reference) -> np.ndarray:
        N = self.config.horizon
        Z = np.stack([ref.x, ref.y, ref.yaw, ref.speed, np.append(ref.steer, ref.steer[-1]),
                      np.append(ref.accel, ref.accel[-1])])
        Z[:, 0] = z0
        U = np.stack([ref.steer, ref.accel])
        return np.concatenate([Z.T.ravel(), U.T.ravel(), np.zeros(N)])

    def _solve(self, z0: np.ndarray, ref: Reference, previous_input: np.ndarray) -> SolveResult:
        N, nz = self.config.horizon, self._nz
        refs = np.stack([ref.x, ref.y, ref.yaw, ref.speed, ref.path_heading])
        u_ref = np.stack([ref.steer, ref.accel])
        parameters = np.concatenate([z0, previous_input, refs.T.ravel(), u_ref.T.ravel()])
        if self._warm is None:
            args = {"x0": self._initial_guess(z0, ref)}
        else:
            x, lam_x, lam_g = self._warm["x"], self._warm["lam_x"], self._warm["lam_g"]
            nu = NU * N
            shift = lambda v, n, size: np.concatenate([v[n:size], v[size - n:size]])  # noqa: E731
            x0 = np.concatenate([shift(x[:nz], NX, nz), shift(x[nz:nz + nu], NU, nu), x[nz + nu:]])
            x0[:NX] = z0
            args = {"x0": x0, "lam_x0": lam_x, "lam_g0": lam_g}
        solution = self._solver(p=parameters, lbx=self._lbx, ubx=self._ubx, lbg=self._lbg, ubg=self._ubg, **args)
        stats = self._solver.stats()
        status = str(stats.get("return_status", ""))
        iterations = int(stats.get("iter_count", 0))
        if self.mode == "ipopt":
            ok = bool(stats.get("success", False))
        else:  # one SQP iteration by design: accept it when its QP was solved
            ok = status in ("Solve_Succeeded", "Maximum_Iterations_Exceeded", "Maximum_iterations_exceeded") \
                and np.all(np.isfinite(np.asarray(solution["x"])))
        x = np.asarray(solution["x"]).ravel()
        if not ok:
            return SolveResult(False, np.zeros((0, NU)), iterations, status)
        self._warm = {"x": x, "lam_x": np.asarray(solution["lam_x"]).ravel(),
                      "lam_g": np.asarray(solution["lam_g"]).ravel()}
        inputs = x[nz:nz + NU * N].reshape(N, NU)
        return SolveResult(True, inputs, iterations, status)
