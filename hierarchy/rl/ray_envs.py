"""The training's environments as Ray actors, one ``DriveStackEnv`` (one SUMO) each.

``RayVectorEnv`` resets and steps like gymnasium's ``AsyncVectorEnv`` with same-step autoreset
(an episode that ends is reset within the same step, its last observation and action mask in
``final_obs`` and ``final_info``), for what the trainer reads: the same seeds give the same
transitions as the process backend.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hierarchy.rl.env import DriveStackEnv, EnvConfig


class _EnvironmentActor:
    """One environment in a Ray worker process."""

    def __init__(self, config: EnvConfig):
        self.env = DriveStackEnv(config)

    def reset(self, seed: int | None) -> tuple[np.ndarray, np.ndarray]:
        obs, info = self.env.reset(seed=seed)
        return obs, info["action_mask"]

    def step(self, action: int) -> tuple:
        obs, reward, terminated, truncated, info = self.env.step(action)
        final = None
        if terminated or truncated:
            final = obs, info["action_mask"]
            obs, info = self.env.reset()
        return obs, info["action_mask"], reward, terminated, truncated, final

    def close(self) -> None:
        self.env.close()


class RayVectorEnv:
    """``workers`` environments as Ray actors (Ray must be initialised)."""

    def __init__(self, config: EnvConfig, workers: int, ray: Any):
        self._ray = ray
        actor = ray.remote(num_cpus=1)(_EnvironmentActor)
        self._actors = [actor.remote(config) for _ in range(workers)]

    def reset(self, seed: list[int]) -> tuple[np.ndarray, dict]:
        results = self._ray.get([a.reset.remote(s) for a, s in zip(self._actors, seed)])
        return np.stack([obs for obs, _ in results]), {"action_mask": np.stack([mask for _, mask in results])}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        results = self._ray.get([a.step.remote(int(x)) for a, x in zip(self._actors, actions)])
        obs, masks, rewards, terminated, truncated, finals = zip(*results)
        infos = {"action_mask": np.stack(masks),
                 "final_obs": [final[0] if final else None for final in finals],
                 "final_info": {"action_mask": [final[1] if final else None for final in finals]}}
        return (np.stack(obs), np.array(rewards, dtype=float), np.array(terminated), np.array(truncated), infos)

    def close(self) -> None:
        """Close every environment (SUMO and its files), then end the actors."""
        try:
            self._ray.get([a.close.remote() for a in self._actors])
        finally:
            for a in self._actors:
                self._ray.kill(a)
