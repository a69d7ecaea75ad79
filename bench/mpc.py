"""Controllers per control step: CPU time, iterations, tracking error, fallbacks; plots to docs/.

    python bench/mpc.py --json runs/bench/mpc.json

A 3.5 m lane change at 30 m/s and a 90 degree turn of radius 12 m at 6 m/s, in closed
loop on the dynamic bicycle plant, for the OSQP LTV-MPC, the CasADi NMPC (ipopt and
real-time iteration) and the pure-pursuit baseline; then each MPC at N = 15, 25, 50
(``docs/mpc_horizon.png``). Beside the OSQP controller's step, OSQP's own update and solve time; the
ratios to the ipopt NMPC's step are measured in the same run.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

# the repository root instead of bench/, where perception.py would shadow the perception package
sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from controllers.mpc_casadi import NonlinearMpcCasadi  # noqa: E402
from controllers.mpc_common import MpcConfig  # noqa: E402
from controllers.mpc_osqp import LtvMpcOsqp  # noqa: E402
from controllers.pure_pursuit import PurePursuitController  # noqa: E402
from hierarchy.run.closed_loop import LANE_WIDTH_M, SyntheticRoad, lane_change_schedule, run_closed_loop  # noqa: E402
from hierarchy.types import EgoState  # noqa: E402
from planners.trajectory.planner import FrenetPlanner, TrajectoryConfig  # noqa: E402

DOCS = Path(__file__).resolve().parents[1] / "docs"
CONTROLLERS = {
    "osqp_ltv": lambda n: LtvMpcOsqp(config=MpcConfig(horizon=n)),
    "casadi_ipopt": lambda n: NonlinearMpcCasadi(config=MpcConfig(horizon=n), mode="ipopt"),
    "casadi_rti": lambda n: NonlinearMpcCasadi(config=MpcConfig(horizon=n), mode="rti"),
    "pure_pursuit": lambda n: PurePursuitController(),
}


def lane_change(controller, seconds: float, horizon_s: float = 3.0):
    planner = FrenetPlanner(TrajectoryConfig(horizon_s=horizon_s))
    return run_closed_loop(SyntheticRoad.straight(), controller, EgoState(0.0, LANE_WIDTH_M, 0.0, 30.0), seconds,
                           lane_change_schedule(1.0, origin_index=1, offset=1), planner=planner, clock=time.thread_time)


def turn(controller, seconds: float):
    return run_closed_loop(SyntheticRoad.turn(12.0), controller, EgoState(-60.0, 0.0, 0.0, 6.0), seconds,
                           clock=time.thread_time)


class OsqpClock:
    """Times the OSQP solver's own calls (update and solve) inside each control step of an LTV-MPC."""

    def __init__(self, controller: LtvMpcOsqp):
        self.step_ms: list[float] = []
        self._pending = 0.0
        solver = controller._solver
        update, solve = solver.update, solver.solve

        def timed_update(**kwargs):
            start = time.thread_time()
            update(**kwargs)
            self._pending += time.thread_time() - start

        def timed_solve(**kwargs):
            start = time.thread_time()
            result = solve(**kwargs)
            self.step_ms.append(1e3 * (self._pending + time.thread_time() - start))
            self._pending = 0.0
            return result

        solver.update, solver.solve = timed_update, timed_solve


def plot_horizon(scaling: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for name, by_n in scaling.items():
        horizons = [int(n) for n in by_n]
        ax.plot(horizons, [by_n[str(n)]["step_ms_p50"] for n in horizons], "o-", label=f"{name} (median)")
        ax.fill_between(horizons, [by_n[str(n)]["step_ms_p50"] for n in horizons],
                        [by_n[str(n)]["step_ms_p99"] for n in horizons], alpha=0.15)
    ax.set(xlabel="horizon N (steps of 0.1 s)", ylabel="CPU ms per control step (lower is better)", yscale="log",
           title="MPC step against the horizon; band up to the 99th percentile")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, path, dpi=110)


def figures_of(records) -> dict:
    steps = np.concatenate([r.step_ms for r in records])
    iterations = np.concatenate([r.iterations for r in records])
    change, bend = records
    return {
        "step_ms_p50": float(np.percentile(steps, 50)),
        "step_ms_p99": float(np.percentile(steps, 99)),
        "iterations_p50": float(np.percentile(iterations, 50)),
        "lane_change_rms_m": change.rms_m(),
        "lane_change_max_m": change.max_m(),
        "turn_rms_m": bend.rms_m(),
        "turn_max_m": bend.max_m(),
        "fallbacks": int(sum(c.fallback for r in records for c in r.commands)),
    }


def plot(runs: dict, title: str, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_path, ax_err, ax_steer, ax_acc) = plt.subplots(4, 1, figsize=(8, 11))
    first = next(iter(runs.values()))
    ax_path.plot([r.x[0] for r in first.references], [r.y[0] for r in first.references], "k--", lw=2,
                 label="reference")
    for name, record in runs.items():
        t = np.array(record.t)
        ax_path.plot([s.x for s in record.states], [s.y for s in record.states], label=name)
        ax_err.plot(t, 100 * np.array(record.lateral_error_m), label=name)
        ax_steer.plot(t, np.degrees([c.steer_rad for c in record.commands]), label=name)
        ax_acc.plot(t, [c.accel_mps2 for c in record.commands], label=name)
    ax_path.set(xlabel="x [m]", ylabel="y [m]", title=f"{title}: reference and driven path (centre of gravity)")
    ax_err.set(xlabel="t [s]", ylabel="lateral error [cm]")
    ax_steer.set(xlabel="t [s]", ylabel="steering command [deg]")
    ax_acc.set(xlabel="t [s]", ylabel="acceleration command [m/s²]")
    for ax in (ax_path, ax_err, ax_steer, ax_acc):
        ax.grid(alpha=0.3)
    ax_path.legend(fontsize=8)
    save_figure(fig, path, dpi=110)


def main() -> None:
    args = bench_parser(__doc__.splitlines()[0]).parse_args()
    change_s, turn_s = (3.0, 4.0) if args.smoke else (10.0, 30.0)
    results, change_runs, turn_runs, osqp_own_ms = {}, {}, {}, []
    for name, make in CONTROLLERS.items():
        controllers = make(25), make(25)
        clocks = [OsqpClock(c) for c in controllers] if name == "osqp_ltv" else []
        change_runs[name] = lane_change(controllers[0], change_s)
        turn_runs[name] = turn(controllers[1], turn_s)
        results[name] = figures_of([change_runs[name], turn_runs[name]])
        osqp_own_ms += [ms for clock in clocks for ms in clock.step_ms]
    results["osqp_ltv"]["osqp_update_solve_ms_p50"] = float(np.median(osqp_own_ms))
    scaling = {}
    for n in ((15,) if args.smoke else (15, 25, 50)):
        for name in ("osqp_ltv", "casadi_rti", "casadi_ipopt"):
            record = lane_change(CONTROLLERS[name](n), change_s, horizon_s=max(3.0, n * 0.1 + 0.1))
            scaling.setdefault(name, {})[str(n)] = {"step_ms_p50": float(np.median(record.step_ms)),
                                                    "step_ms_p99": float(np.percentile(record.step_ms, 99)),
                                                    "lane_change_rms_m": record.rms_m()}
    results["horizon_scaling"] = scaling
    # ratios measured in this run (absolute times vary about 2x between sessions on this machine)
    osqp, ipopt = results["osqp_ltv"], results["casadi_ipopt"]
    results["ratios"] = {
        "osqp_over_ipopt_step_p50": osqp["step_ms_p50"] / ipopt["step_ms_p50"],
        "rti_over_ipopt_step_p50": results["casadi_rti"]["step_ms_p50"] / ipopt["step_ms_p50"],
        "osqp_own_share_of_step": osqp["osqp_update_solve_ms_p50"] / osqp["step_ms_p50"],
    }
    if not args.smoke:
        plot(change_runs, "3.5 m lane change at 30 m/s", DOCS / "mpc_lane_change.png")
        plot(turn_runs, "90° turn, radius 12 m, 6 m/s", DOCS / "mpc_turn.png")
        plot_horizon(scaling, DOCS / "mpc_horizon.png")
    write_figures(results, args.json)


if __name__ == "__main__":
    main()
