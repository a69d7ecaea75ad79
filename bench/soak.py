"""Fault soak: many episodes over scenarios x densities x random faults x policies; at-fault collisions.

    python bench/soak.py --episodes 1000 --workers 2 --json runs/bench/soak.json [--out runs/bench/soak]
                         [--faults random-all] [--scenarios town:100,intersection:300]

Episode i runs seed ``--seed + i`` with one random fault drawn from that seed (kind, start, length,
magnitude: ``hierarchy.faults.random_faults``; of the sensor, or with ``--faults random-all`` also of
the MPC solver and the actuators, or with ``--faults KIND`` of that kind alone; ``--faults none``: none), on a
scenario, density and policy taken in turn from the grids below, in worker processes (one SUMO each). Figures:
at-fault collisions per 1,000 episodes and per 100,000 km, all collisions, time with
perception degraded, with an actuator fault declared, minimal-risk maneuvers, by policy; every episode with an at-fault
collision is listed with a one-line command that reproduces it (and every collision at all, with the rule
that booked it, so the classifier's calls can be checked, beside the faults drawn; every episode that ended with the
ego off the road; with ``--faults none``, every episode whose perception was degraded at all: a false alarm), and
so is every episode whose ego SUMO could not insert (traffic too dense at its departure), which is not counted.
``per_episode`` holds each episode's outcome, distance and mean speed, so that two runs of the same seeds can be
compared episode by episode. ``soak_by_policy.png`` (in ``--out``) shows the per-policy figures.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

from tqdm import tqdm

sys.path[0] = str(Path(__file__).resolve().parents[1])

from bench.common import bench_parser, run_command, save_figure, write_figures  # noqa: E402
from hierarchy.faults import FAULT_KINDS, SENSOR_FAULT_KINDS  # noqa: E402
from hierarchy.run.assembly import run_faults  # noqa: E402
from hierarchy.run.config import RunConfig  # noqa: E402
from hierarchy.run.episode import run_episode  # noqa: E402
from hierarchy.run.metrics import summarize  # noqa: E402
from hierarchy.run.workers import run_in_workers  # noqa: E402
from scenarios.errors import ScenarioError  # noqa: E402

SCENARIOS = (("highway", 600.0), ("highway", 1200.0), ("highway", 1600.0), ("highway-exit", 1000.0),
             ("intersection", 300.0))
POLICIES = ("fsm", "dqn", "random")


@dataclass(frozen=True)
class SoakEpisode:
    scenario: str
    density: float
    policy: str
    seed: int
    duration_s: float
    faults: str = "random"

    @property
    def fault_kinds(self) -> tuple[str, ...]:
        return {"random": SENSOR_FAULT_KINDS, "random-all": FAULT_KINDS, "none": ()}.get(self.faults, (self.faults,))

    def config(self) -> RunConfig:
        drawn = {"random_faults": True, "random_fault_kinds": self.fault_kinds} if self.fault_kinds else {}
        return RunConfig(scenario=self.scenario, policy=self.policy, seed=self.seed, duration_s=self.duration_s,
                         density_veh_h_lane=self.density, **drawn)

    def drawn_faults(self) -> list[dict]:
        """The episode's faults as drawn from its seed (seconds after its start), to read beside a collision."""
        config = self.config()
        return [asdict(f) for f in run_faults(config, config.duration_s)]

    def command(self) -> str:
        """The ``drivestack run`` command of this episode (one fault kind alone: the drawn fault, spelled out)."""
        if self.faults == "none":
            faults = ""
        elif self.faults in ("random", "random-all"):
            faults = f"--faults {self.faults}"
        else:
            config = self.config()
            faults = " ".join(f"--fault {f.kind}:{f.start_s!r}:{f.end_s!r}:{f.magnitude!r}"
                              for f in run_faults(config, config.duration_s))
        return run_command(self.scenario, self.policy, self.seed, f"--density {self.density:g}",
                           f"--duration {self.duration_s:g}", faults)


def plan(episodes: int, first_seed: int, duration_s: float, faults: str = "random",
         scenarios: tuple[tuple[str, float], ...] = SCENARIOS) -> list[SoakEpisode]:
    """Episode i: seed first_seed + i, the i-th scenario and density and policy of the grids in turn."""
    return [SoakEpisode(*scenarios[i % len(scenarios)], POLICIES[(i // len(scenarios)) % len(POLICIES)],
                        first_seed + i, duration_s, faults) for i in range(episodes)]


def scenario_grid(text: str) -> tuple[tuple[str, float], ...]:
    """``town:100,intersection:300`` as (scenario, veh/h/lane) pairs."""
    try:
        return tuple((name, float(density)) for name, density in (item.split(":") for item in text.split(",")))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME:DENSITY[,NAME:DENSITY...], got {text!r}") from None


def run(episode: SoakEpisode):
    """The episode's summary and its collisions; no summary when the ego could not even be inserted."""
    try:
        result = run_episode(episode.config())
    except ScenarioError as err:  # traffic too dense at the ego's departure: no episode, counted apart
        return episode, None, str(err)
    return episode, result.summary, [{"t": c.t, "other": c.other_id, "kind": c.kind, "ego_at_fault": c.ego_at_fault,
                                      "rule": c.rule} for c in result.collisions]


def plot(by_policy: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(by_policy)
    keys = ("at_fault_per_1000_episodes", "collisions_per_1000_episodes", "degraded_share", "minimal_risk_per_episode")
    fig, axes = plt.subplots(1, len(keys), figsize=(13, 3.6))
    for ax, key in zip(axes, keys):
        values = [by_policy[n][key] for n in names]
        bars = ax.bar(names, values, color=plt.cm.tab10.colors[:len(names)])
        ax.bar_label(bars, fmt="%.3g")
        ax.set_ylim(0.0, 1.25 * max(values) if max(values) > 0 else 1.0)
        ax.set_title(key.replace("_", " "), fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle("fault soak: one random sensor fault per episode (lower is better in the first two panels)")
    save_figure(fig, path, dpi=100)


def main() -> None:
    parser = bench_parser(__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--duration", type=float, default=60.0, help="episode length in seconds")
    parser.add_argument("--out", type=Path, default=Path("runs/bench/soak"))
    parser.add_argument("--faults", choices=["random", "random-all", "none", *FAULT_KINDS], default="random",
                        help="random: sensor faults; random-all: sensor, solver and actuator faults; none: no fault "
                             "(nominal driving); a fault kind: that kind alone")
    parser.add_argument("--scenarios", type=scenario_grid, default=SCENARIOS, metavar="NAME:DENSITY,...",
                        help="the scenario grid (default: "
                             + ",".join(f"{name}:{density:g}" for name, density in SCENARIOS) + ")")
    args = parser.parse_args()
    episodes = plan(3 if args.smoke else args.episodes, 3_000_000 + args.seed, 15.0 if args.smoke else args.duration,
                    args.faults, args.scenarios)
    results = []
    with tqdm(total=len(episodes), desc="soak", disable=not sys.stderr.isatty()) as bar:
        for done in run_in_workers(run, episodes, args.workers):
            results.append(done)
            bar.update()
    by_policy = {}
    not_started = [{"command": e.command(), "error": why} for e, s, why in results if s is None]
    results = [r for r in results if r[1] is not None]
    for policy in dict.fromkeys(e.policy for e in episodes):
        runs = [(e, s) for e, s, _ in results if e.policy == policy]
        m = summarize([s for _, s in runs])
        n, km = len(runs), m["distance_km"]
        by_policy[policy] = {
            "episodes": n, "distance_km": km, "collisions": m["collisions"],
            "collisions_at_fault": m["collisions_at_fault"], "sumo_lane_contacts": m["sumo_lane_contacts"],
            "off_road": sum(s.outcome == "off_road" for _, s in runs),
            "at_fault_per_1000_episodes": 1000.0 * m["collisions_at_fault"] / n,
            "at_fault_per_100000_km": 1e5 * m["collisions_at_fault"] / km if km else None,
            "collisions_per_1000_episodes": 1000.0 * m["collisions"] / n,
            "degraded_share": m["degraded_s"] / m["duration_s"],
            "actuator_fault_share": m["actuator_fault_s"] / m["duration_s"],
            "minimal_risk_per_episode": m["minimal_risk_maneuvers"] / n,
            "mean_speed_mps": m["mean_speed_mps"]}
    collided = [{"command": e.command(), "faults": e.drawn_faults(), "collisions": hits} for e, _, hits in results
                if hits]
    at_fault = [{**c, "collisions": [h for h in c["collisions"] if h["ego_at_fault"]]}
                for c in collided if any(h["ego_at_fault"] for h in c["collisions"])]
    off_road = [{"command": e.command(), "faults": e.drawn_faults()} for e, s, _ in results if s.outcome == "off_road"]
    per_episode = [{"seed": e.seed, "scenario": e.scenario, "policy": e.policy, "outcome": s.outcome,
                    "distance_m": s.distance_m, "mean_speed_mps": s.distance_m / s.duration_s if s.duration_s else 0.0,
                    "collisions": s.collisions, "collisions_at_fault": s.collisions_at_fault}
                   for e, s, _ in results]  # in the episodes' order (the workers keep it): by seed
    # with no fault injected, every second of degraded perception is a false alarm
    false_alarms = [{"command": e.command(), "degraded_s": s.degraded_s, "minimal_risk_maneuvers": s.minimal_risk_maneuvers}
                    for e, s, _ in results if e.faults == "none" and s.degraded_s > 0.0]
    args.out.mkdir(parents=True, exist_ok=True)
    plot(by_policy, args.out / "soak_by_policy.png")
    total = sum(p["collisions_at_fault"] for p in by_policy.values())
    write_figures({"episodes": len(results), "collisions_at_fault": total,
                   "at_fault_per_1000_episodes": 1000.0 * total / len(results), "by_policy": by_policy,
                   "at_fault_episodes": at_fault, "collision_episodes": collided, "off_road_episodes": off_road,
                   "not_started": not_started, "per_episode": per_episode,
                   **({"false_alarms": false_alarms} if args.faults == "none" else {})}, args.json)


if __name__ == "__main__":
    main()
