"""The ``drivestack`` command line."""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from hierarchy.faults import FAULT_KINDS, SENSOR_FAULT_KINDS, Fault
from hierarchy.run.assembly import resolve_scenario
from hierarchy.run.backends import BACKENDS
from hierarchy.run.config import CONTROLLERS, PERCEPTIONS, SUPERVISORS, RunConfig
from hierarchy.run.episode import run_episode
from hierarchy.run.replay import REPLAY_SUFFIXES, ReplayRecorder, check_replay_path, write_replay
from hierarchy.run.report import check_writable, csv_text, format_metrics, write_atomic
from hierarchy.run.workers import exit_on_sigterm
from hierarchy.supervisor import SupervisorConfig
from scenarios.errors import ScenarioError, SumoStartError
from scenarios.random_net import JUNCTION_KINDS
from scenarios.road import Road
from scenarios.scenario import load_scenario
from scenarios.world import WorldConfig


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text}")
    return value


def _fault(text: str) -> Fault:
    try:
        return Fault.parse(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _add_fault_options(command: argparse.ArgumentParser) -> None:
    command.add_argument("--fault", type=_fault, action="append", default=[], metavar="KIND[:START_S:END_S[:MAGNITUDE]]",
                         help="a fault: of the sensor (dropout, noise, frozen), the MPC solver (solver) or the "
                              "actuators (steering_stuck, weak_brakes); times from the episode start; repeatable")
    command.add_argument("--faults", choices=["random", "random-all"], default=None,
                         help="random: one sensor fault per episode drawn from its seed (kind, time, magnitude); "
                              "random-all: one fault of any kind, sensor, solver or actuators")


def _names(text: str) -> tuple[str, ...]:
    """The non-empty, stripped items of a comma-separated option."""
    return tuple(name.strip() for name in text.split(",") if name.strip())


def _numbers(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in _names(text))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got '{text}'") from None


def _weights(option: str, text: str) -> dict[str, float]:
    """TERM=WEIGHT,... as a mapping (the terms are checked by the config they go to)."""
    weights = {}
    for item in _names(text):
        term, _, value = item.partition("=")
        try:
            weights[term.strip()] = float(value)
        except ValueError:
            raise ValueError(f"{option}: expected TERM=WEIGHT,..., got '{item}'") from None
    return weights


def _faults_of(args: argparse.Namespace) -> dict:
    """The fault options as ``RunConfig`` / ``EnvConfig`` fields."""
    return {"faults": tuple(args.fault), "random_faults": args.faults is not None,
            "random_fault_kinds": FAULT_KINDS if args.faults == "random-all" else SENSOR_FAULT_KINDS}


def _add_route_options(command: argparse.ArgumentParser) -> None:
    command.add_argument("--ego-route", default=None, metavar="E1,E2,...",
                         help="the ego's edges (a .sumocfg scenario names none)")
    command.add_argument("--origin", default=None, help="the ego's first edge (the route planner finds the rest)")
    command.add_argument("--destination", default=None, metavar="EDGE|random",
                         help="the ego's last edge; random: an exit of the net reachable from the origin, drawn from "
                              "each episode's seed")


def scenario_of(args: argparse.Namespace):
    """The scenario named on the command line, with the ego's route options applied (a name when there are none)."""
    changes = {}
    if args.ego_route:
        changes["ego_route"] = _names(args.ego_route)
    if args.origin:
        changes["ego_origin"] = args.origin
    if args.destination:
        changes["ego_destination"] = args.destination
    if not changes:
        return args.scenario
    if "ego_route" not in changes:
        changes["ego_route"] = ()  # the planner's route between the given ends
    return load_scenario(args.scenario).with_options(**changes)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="drivestack", description="Hierarchical decision making and control in SUMO.")
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="run one episode and print its metrics")
    run.add_argument("--scenario", default="highway", help="built-in name (highway, highway-exit, intersection, "
                                                           "town) or a .toml / .sumocfg file")
    run.add_argument("--policy", default="keep-lane", help="tactical policy spec (as for eval --policies)")
    _add_keep_right_option(run)
    run.add_argument("--controller", default="osqp",
                     help=f"tracking controller: {', '.join(CONTROLLERS)} (OSQP LTV-MPC, CasADi NMPC, the pure-pursuit "
                          f"baseline), or module:attribute of your own")
    run.add_argument("--perception", default="tracker", choices=PERCEPTIONS,
                     help="sensor model and tracker, or the ground-truth oracle (for ablations)")
    run.add_argument("--duration", type=_positive_float, default=None, help="episode length in seconds")
    run.add_argument("--density", type=float, default=None, help="traffic in vehicles per hour per lane")
    run.add_argument("--seed", type=int, default=0, help="run seed (SUMO, traffic, noise)")
    run.add_argument("--gui", action="store_true", help="watch in sumo-gui (through traci)")
    run.add_argument("--record", type=Path, default=None,
                     help="FILE.csv: the ego trace; FILE.gif or FILE.mp4: a bird's-eye replay (no display needed)")
    run.add_argument("--fcd", type=Path, default=None, help="SUMO's floating-car-data output (XML), for your own tools")
    run.add_argument("--json", type=Path, default=None, help="write the metrics object as JSON")
    _add_fault_options(run)
    _add_route_options(run)
    evaluate = commands.add_parser("eval", help="compare policies over the same seeds")
    evaluate.add_argument("--scenario", default="highway")
    evaluate.add_argument("--policies", default="fsm,random,keep-lane",
                          help="comma-separated policy specs: names (fsm, dqn, random, keep-lane, sumo), dqn:PATH, "
                               "sb3:PATH, module:attribute, or names of installed policy packages")
    _add_batch_options(evaluate, episodes=3)
    evaluate.add_argument("--out", type=Path, default=Path("runs/eval"))
    _add_fault_options(evaluate)
    _add_route_options(evaluate)
    comparing = commands.add_parser("compare", help="a policy against a baseline on the same seeds (paired); "
                                                    "exit code 1 when it is worse beyond the tolerances")
    comparing.add_argument("--scenario", default="highway")
    comparing.add_argument("--policy", required=True, help="the policy spec to judge (as for eval --policies)")
    comparing.add_argument("--baseline", default="fsm", help="the policy spec it must be no worse than")
    _add_batch_options(comparing, episodes=5)
    comparing.add_argument("--tolerances", type=Path, default=None,
                           help="a TOML file whose [tolerances] table sets metric = number or 'N%%'")
    comparing.add_argument("--out", type=Path, default=Path("runs/compare"))
    _add_fault_options(comparing)
    _add_route_options(comparing)
    training = commands.add_parser("train", help="train the DQN tactical policy")
    training.add_argument("--scenario", default="highway")
    training.add_argument("--steps", type=int, default=30_000, help="environment steps (tactical decisions)")
    training.add_argument("--workers", type=int, default=2, help="environment worker processes (one SUMO each)")
    _add_backend_options(training)
    training.add_argument("--seed", type=int, default=0)
    training.add_argument("--eval-every", type=int, default=5_000)
    training.add_argument("--eval-episodes", type=int, default=4)
    training.add_argument("--checkpoint-every", type=int, default=None,
                          help="steps between saves of the training state (default: at every evaluation)")
    training.add_argument("--resume", action="store_true", help="continue from OUT/state.pt")
    training.add_argument("--features", type=_names, default=None, metavar="F1,F2,...",
                          help="the observation's feature groups (default: ego,lanes,gaps,route,uncertainty,perception;"
                               " more: flow, lidar)")
    training.add_argument("--densities", type=_numbers, default=(400.0, 1200.0), metavar="LOW,HIGH",
                          help="training episodes draw their traffic from this range, veh/h/lane")
    training.add_argument("--eval-densities", type=_numbers, default=(600.0, 1000.0), metavar="D1,D2,...",
                          help="the held-out evaluations' densities, veh/h/lane (best: the largest margin over the "
                               "FSM at the worst of them)")
    training.add_argument("--reward", default="", metavar="TERM=WEIGHT,...",
                          help="reward weights other than the defaults (hierarchy.rl.reward.RewardConfig: speed, "
                               "progress, collision, lane_change, oscillation, override, missed_exit)")
    training.add_argument("--out", type=Path, default=Path("runs/train"))
    _add_keep_right_option(training)
    _add_fault_options(training)
    osm = commands.add_parser("import-osm", help="build a scenario (net, random-trip traffic, .toml) from an OSM file")
    osm.add_argument("osm_file", type=Path, help="an OpenStreetMap XML extract (.osm)")
    osm.add_argument("--out", type=Path, required=True, help="directory for the net and the .toml scenario")
    osm.add_argument("--name", default=None, help="scenario name (default: the file's stem)")
    osm.add_argument("--density", type=float, default=100.0, help="traffic per lane entering the net, veh/h")
    osm.add_argument("--urban", action="store_true",
                     help="urban speed limits (50 km/h) on roads without maxspeed below motorways (default: SUMO's "
                          "rural typemap, 100 km/h on a primary road)")
    net = commands.add_parser("generate-net", help="build a random town (net, random-trip traffic, .toml) to test a "
                                                   "policy on a net it never saw")
    net.add_argument("--out", type=Path, required=True, help="directory for the net and the .toml scenario")
    net.add_argument("--seed", type=int, default=0, help="the net's seed (the same seed gives the same net)")
    net.add_argument("--junctions", default="mixed", choices=JUNCTION_KINDS,
                     help="the junctions' kind; mixed: signals where the roads meeting are busiest, priority elsewhere")
    net.add_argument("--size", type=int, default=40, help="netgenerate's growth steps (about one junction each)")
    net.add_argument("--lanes", type=int, default=2, help="each road draws 1 to this many lanes")
    net.add_argument("--density", type=float, default=100.0, help="traffic per lane entering the net, veh/h")
    net.add_argument("--name", default=None, help="scenario name (default: random-JUNCTIONS-SEED)")
    return parser


def _add_batch_options(parser: argparse.ArgumentParser, episodes: int) -> None:
    """The options of a batch of episodes on consecutive seeds (eval, compare)."""
    parser.add_argument("--episodes", type=int, default=episodes)
    parser.add_argument("--duration", type=_positive_float, default=None, help="episode length in seconds")
    parser.add_argument("--density", type=float, default=None, help="traffic in vehicles per hour per lane")
    parser.add_argument("--seed", type=int, default=0, help="first seed; episode i runs seed + i")
    parser.add_argument("--workers", type=int, default=1, help="worker processes (one SUMO each)")
    _add_backend_options(parser)
    parser.add_argument("--supervisor", default="safety", choices=SUPERVISORS)
    _add_keep_right_option(parser)


def _add_keep_right_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--keep-right", action="store_true",
                        help="keep-right rules, enforced by the supervisor: no overtaking on the right, back to the "
                             "right when the lane there is free (default: free lane choice)")


def _batch_config(args: argparse.Namespace) -> RunConfig:
    """The first episode of a batch (eval, compare) from its options, checked."""
    if args.episodes < 1 or args.workers < 1:
        raise ValueError("--episodes and --workers must be at least 1")
    return RunConfig(scenario=scenario_of(args), seed=args.seed, duration_s=args.duration,
                     density_veh_h_lane=args.density, supervisor=args.supervisor,
                     safety=SupervisorConfig(keep_right=args.keep_right), **_faults_of(args))


def _add_backend_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--backend", default="process", choices=BACKENDS,
                        help="where episodes run: worker processes on this machine, or Ray tasks / actors")
    parser.add_argument("--address", default=None,
                        help="the Ray cluster to use (e.g. auto or ray://HEAD:10001); default: a local Ray of --workers "
                             "CPUs")


def cmd_import_osm(args: argparse.Namespace) -> int:
    from scenarios.osm import import_osm

    scenario = import_osm(args.osm_file, args.out, args.name, args.density, urban=args.urban)
    print(f"wrote {scenario} and its net; run it with: drivestack run --scenario {scenario} --policy fsm")
    return 0


def cmd_generate_net(args: argparse.Namespace) -> int:
    from scenarios.random_net import RandomNetConfig, generate_random_net

    config = RandomNetConfig(seed=args.seed, iterations=args.size, max_lanes=args.lanes, junctions=args.junctions)
    scenario = generate_random_net(args.out, config, args.name, args.density)
    print(f"wrote {scenario} and its net; run it with: drivestack run --scenario {scenario} --policy fsm")
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from hierarchy.rl.env import EnvConfig
    from hierarchy.rl.reward import RewardConfig
    from hierarchy.rl.training import TrainConfig, train
    from planners.tactical.observation import ObservationConfig

    if args.resume and not (args.out / "state.pt").exists():
        raise ValueError(f"--resume: no training state in {args.out} (expected {args.out / 'state.pt'})")
    if len(args.densities) != 2:
        raise ValueError(f"--densities: expected LOW,HIGH, got {','.join(map(str, args.densities))}")
    observation = ObservationConfig() if args.features is None else ObservationConfig(features=args.features)
    reward = RewardConfig.from_mapping(_weights("--reward", args.reward))
    env = EnvConfig(scenario=args.scenario, keep_right=args.keep_right, observation=observation,
                    density_range=args.densities, reward=reward, **_faults_of(args))
    config = TrainConfig(steps=args.steps, workers=args.workers, seed=args.seed, env=env,
                         eval_every=args.eval_every, eval_episodes=args.eval_episodes,
                         eval_densities_veh_h_lane=args.eval_densities,
                         checkpoint_every=args.checkpoint_every, backend=args.backend, ray_address=args.address)
    summary = train(config, args.out, resume=args.resume, progress=sys.stderr.isatty())
    print(json.dumps(summary, indent=2))
    print(f"checkpoints {args.out / 'best.pt'} and {args.out / 'last.pt'}; curve {args.out / 'learning_curve.png'}")
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    from hierarchy.run.evaluation import evaluate
    from hierarchy.run.report import check_writable, format_table, write_report

    policies = list(_names(args.policies))
    check_writable(args.out / "metrics.json", "--out")
    base = _batch_config(args)
    report = evaluate(base, policies, args.episodes, args.workers, progress=sys.stderr.isatty(),
                      backend=args.backend, address=args.address)
    print(format_table(report))
    write_report(report, args.out)
    print(f"wrote {args.out / 'report.html'}, metrics.json, metrics.csv, episodes.csv and metrics.png")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    from hierarchy.run.compare import compare, format_comparison, load_tolerances
    from hierarchy.run.report import check_writable, write_report

    tolerances = load_tolerances(args.tolerances) if args.tolerances is not None else None
    check_writable(args.out / "compare.json", "--out")
    base = _batch_config(args)
    result = compare(base, args.policy, args.baseline, args.episodes, tolerances, args.workers,
                     progress=sys.stderr.isatty(), backend=args.backend, address=args.address)
    print(format_comparison(result))
    write_report(dict(result.report), args.out, comparison=result)
    write_atomic(args.out / "compare.json", json.dumps(result.as_dict(), indent=2) + "\n")
    print(f"wrote {args.out / 'report.html'}, compare.json and the metrics of both in {args.out}")
    return 0 if result.passed else 1


def cmd_run(args: argparse.Namespace) -> int:
    world = WorldConfig(gui=args.gui, fcd_output=str(args.fcd.resolve()) if args.fcd else "")
    config = RunConfig(scenario=scenario_of(args), policy=args.policy, controller=args.controller,
                       perception=args.perception, seed=args.seed,
                       duration_s=args.duration,
                       density_veh_h_lane=args.density, world=world,
                       safety=SupervisorConfig(keep_right=args.keep_right), **_faults_of(args))
    for option, path in (("--json", args.json), ("--record", args.record), ("--fcd", args.fcd)):
        if path is not None:
            check_writable(path, option)
    replay = None
    if args.record is not None and args.record.suffix.lower() in REPLAY_SUFFIXES:
        check_replay_path(args.record)
        replay = ReplayRecorder()
    elif args.record is not None and args.record.suffix.lower() != ".csv":
        raise ValueError(f"--record {args.record}: give FILE.csv (the ego trace) or FILE.gif / FILE.mp4 (a replay)")
    result = run_episode(config, progress=sys.stderr.isatty(), replay=replay)
    print(f"scenario {args.scenario}, policy {args.policy}, seed {args.seed}: {result.outcome}")
    for c in result.collisions:
        print(f"  collision at t={c.t:.1f} s with {c.other_id}: {c.kind}{' (ego at fault)' if c.ego_at_fault else ''}")
    print(format_metrics(result.metrics))
    if args.json is not None:
        write_atomic(args.json, json.dumps(result.metrics, indent=2) + "\n")
    if replay is not None:
        write_replay(replay.frames, Road(resolve_scenario(config).net_file), args.record)
        print(f"wrote the replay {args.record} ({len(replay.frames)} frames)")
    elif args.record is not None:
        tr = result.trace
        rows = [("t_s", "x_m", "y_m", "yaw_rad", "speed_mps", "d_m", "lane_id", "maneuver", "giving_way")]
        rows += [(f"{t:.1f}", f"{x:.3f}", f"{y:.3f}", f"{h:.5f}", f"{v:.3f}", f"{d:.3f}", lane, maneuver, why)
                 for t, x, y, h, v, d, lane, maneuver, why in zip(tr.t, tr.x, tr.y, tr.yaw, tr.speed_mps, tr.d_m,
                                                                 tr.lane_ids, tr.maneuvers, tr.giving_way)]
        write_atomic(args.record, csv_text(rows))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if "" not in sys.path and os.getcwd() not in sys.path:  # module:attribute policies from where the command runs
        sys.path.insert(0, os.getcwd())
    exit_on_sigterm()  # a SIGTERM ends the command like Ctrl-C: SUMO closed, workers ended, temp files removed
    try:
        commands = {"run": cmd_run, "eval": cmd_eval, "compare": cmd_compare, "train": cmd_train,
                    "import-osm": cmd_import_osm, "generate-net": cmd_generate_net}
        return commands[args.command](args)
    except (ScenarioError, SumoStartError, ValueError, ImportError) as err:  # ImportError: an optional extra
        print(f"drivestack: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
