"""The DQN as a tactical policy: the masked greedy action of a checkpoint, by default the shipped one."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from planners.tactical.dqn.checkpoint import CheckpointError, load_checkpoint
from planners.tactical.learned import ACTIONS, ObservationPolicy
from planners.tactical.observation import ObservationConfig

SHIPPED_WEIGHTS = Path(__file__).resolve().parent / "weights" / "highway"


def observation_spec(config: ObservationConfig) -> dict:
    """What a checkpoint stores of the observation, so a policy can check it fits."""
    return {"features": list(config.features), "names": config.names(), "size": config.size,
            "sensor_range_m": config.sensor_range_m, "speed_scale_mps": config.speed_scale_mps}


class DQNPolicy(ObservationPolicy):
    """Greedy, masked action of a DQN checkpoint."""

    def __init__(self, checkpoint: str | Path = SHIPPED_WEIGHTS):
        loaded = load_checkpoint(checkpoint)
        spec = loaded.meta["observation"]
        try:
            observation = ObservationConfig(features=tuple(spec["features"]), sensor_range_m=spec["sensor_range_m"],
                                            speed_scale_mps=spec["speed_scale_mps"])
        except (KeyError, ValueError) as err:
            raise CheckpointError(f"checkpoint {checkpoint}: observation spec does not fit this library: {err}") from err
        if observation.names() != spec.get("names"):
            raise CheckpointError(f"checkpoint {checkpoint}: observation names {spec.get('names')} differ from this "
                                  f"library's {observation.names()}")
        if loaded.meta["actions"] != ACTIONS:
            raise CheckpointError(f"checkpoint {checkpoint}: actions {loaded.meta['actions']} differ from {ACTIONS}")
        self.network, self.normalizer, self.meta = loaded.network, loaded.normalizer, loaded.meta
        super().__init__(None, observation, name="dqn")  # chooses by its own _choose

    def _choose(self, obs: np.ndarray, allowed: np.ndarray) -> int:
        """Masked greedy action: the highest Q-value among the allowed maneuvers."""
        with torch.no_grad():
            q = self.network(torch.as_tensor(self.normalizer(obs[None]))).numpy()[0]
        return int(np.argmax(np.where(allowed, q, -np.inf)))
