"""Train Stable-Baselines3's PPO (or sb3-contrib's MaskablePPO) on the drivestack environment, save it, and
evaluate it beside the FSM by its spec.

    .venv/bin/python examples/sb3_ppo.py --steps 20000 --out runs/ppo_highway [--maskable]

MaskablePPO learns and acts among the maneuvers the supervisor allows (the environment's ``action_masks()``);
plain PPO's disallowed choices are replaced by the FSM's, and counted.
"""

import argparse
from pathlib import Path

import gymnasium as gym
from stable_baselines3 import PPO

import hierarchy.rl  # noqa: F401 - registers drivestack/Highway-v0
from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import evaluate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--out", type=Path, default=Path("runs/ppo_highway"))
    parser.add_argument("--maskable", action="store_true", help="sb3-contrib's MaskablePPO instead of PPO")
    args = parser.parse_args()
    algorithm = PPO
    if args.maskable:
        from sb3_contrib import MaskablePPO as algorithm
    env = gym.make("drivestack/Highway-v0", episode_s=30.0, warmup_s=20.0)
    try:
        model = algorithm("MlpPolicy", env, n_steps=128, batch_size=64, seed=0, verbose=0)
        model.learn(total_timesteps=args.steps)
    finally:
        env.close()
    model.save(args.out)  # Stable-Baselines3 adds .zip
    spec = f"sb3:{args.out}.zip"
    report = evaluate(RunConfig(scenario="highway", duration_s=30.0, seed=0), ["fsm", spec], args.episodes,
                      workers=2, progress=False)
    for name, metrics in report["policies"].items():
        print(f"{name}: {metrics['mean_speed_mps']:.2f} m/s, {metrics['collisions_at_fault']} at fault, "
              f"{metrics['choice_replaced_share']:.0%} of its choices replaced {metrics['choices_replaced_by_reason']}")


if __name__ == "__main__":
    main()
