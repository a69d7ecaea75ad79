"""A stop with the steering stuck: how far the ego strays from its lane, braking alone and steered by the brakes.

    python bench/brake_steer.py --json runs/bench/brake_steer.json

On the dynamic bicycle plant, on a straight lane, from 15, 24.5 and 30 m/s with the front wheels stuck at 0.1-3
degrees (heading 0.35 degrees off the lane, as when a stuck wheel is declared): the widest lateral offset from the
lane's centre and the stopping distance, for full braking alone and for ``controllers.brake_steer.BrakeSteering``;
the paths and the offsets against the stuck angle in ``docs/brake_steer.png``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, save_figure, write_figures  # noqa: E402
from controllers.brake_steer import BrakeSteering, stop_with_steering_stuck  # noqa: E402
from controllers.vehicle import VehicleParams  # noqa: E402

DOCS = Path(__file__).resolve().parents[1] / "docs"
SPEEDS_MPS = (15.0, 24.5, 30.0)
STUCK_DEG = (0.1, 0.27, 0.5, 1.0, 1.5, 2.0, 3.0)
SHOWN = ((24.5, 0.27), (24.5, 1.0), (30.0, 1.5))


def key(speed_mps: float, stuck_deg: float, brakes_steer: bool) -> str:
    """A stop's name in the figures: SPEED/ANGLE/brake_steer or braking_only."""
    return f"{speed_mps}/{stuck_deg}/{'brake_steer' if brakes_steer else 'braking_only'}"


def stop(speed_mps: float, stuck_deg: float, brakes_steer: bool, params: VehicleParams) -> dict:
    """One stop's path and figures."""
    steering = BrakeSteering(params, 0.1) if brakes_steer else None
    commands, states = stop_with_steering_stuck(speed_mps, math.radians(stuck_deg), steering, params)
    return {"widest_offset_m": max(abs(s.y) for s in states), "stop_distance_m": states[-1].x,
            "stop_s": 0.1 * len(states), "mean_decel_mps2": -sum(c.accel_mps2 for c in commands) / len(commands),
            "path": [(s.x, s.y) for s in states]}


def plot(results: dict, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig, (paths, widest) = plt.subplots(1, 2, figsize=(11, 4))
    for (speed, stuck), colour in zip(SHOWN, ("C0", "C1", "C2")):
        for brakes_steer, style in ((False, "--"), (True, "-")):
            x, y = zip(*results[key(speed, stuck, brakes_steer)]["path"])
            label = f"{speed:g} m/s, stuck {stuck:g} deg, {'brakes steer' if brakes_steer else 'braking alone'}"
            paths.plot(x, y, style, color=colour, label=label)
    for edge in (-1.75, 1.75):
        paths.axhline(edge, color="0.5", lw=0.8)
    paths.set(xlabel="distance along the lane (m)", ylabel="offset from the lane's centre (m)",
              title="the stop's path (lane edges grey)", ylim=(-2, 6))
    paths.legend(fontsize=7)
    for speed, colour in zip(SPEEDS_MPS, ("C0", "C1", "C2")):
        for brakes_steer, style in ((False, "--"), (True, "-")):
            widest.plot(STUCK_DEG, [results[key(speed, a, brakes_steer)]["widest_offset_m"] for a in STUCK_DEG], style + "o",
                        color=colour, ms=3, label=f"{speed:g} m/s, {'brakes steer' if brakes_steer else 'braking alone'}")
    widest.axhline(1.75 - 0.925, color="0.5", lw=0.8)  # the body touches the line
    widest.set(xlabel="stuck steering angle (deg)", ylabel="widest offset (m)", yscale="log",
               title="widest offset (grey: the body reaches the line)")
    widest.legend(fontsize=7)
    save_figure(fig, path)


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DOCS, help="folder for brake_steer.png")
    args = parser.parse_args()
    params = VehicleParams()
    results = {key(v, a, b): stop(v, a, b, params)  # a second in all: the smoke run runs every stop
               for v in SPEEDS_MPS for a in STUCK_DEG for b in (False, True)}
    plot(results, args.out / "brake_steer.png")
    figures = {key: {k: round(v, 3) for k, v in r.items() if k != "path"} for key, r in results.items()}
    write_figures({"stops": figures,
                   "widest_offset_m": {k: r["widest_offset_m"] for k, r in figures.items()}}, args.json)


if __name__ == "__main__":
    main()
