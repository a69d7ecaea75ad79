"""Learned tactical policies in the Stack: the DQN from a checkpoint, and adapters for any observation-to-action
callable (a Stable-Baselines3 model, a torch module, a plain function)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from hierarchy.observation import ObservationConfig, observe
from hierarchy.supervisor import SafetySupervisor
from hierarchy.types import Maneuver, WorldModel
from planners.dqn.checkpoint import CheckpointError, load_checkpoint
from planners.fsm import FsmPolicy

SHIPPED_WEIGHTS = Path(__file__).resolve().parents[1] / "planners" / "dqn" / "weights" / "highway"
ACTIONS = [m.name for m in Maneuver]


class ObservationPolicy:
    """Any callable from the observation vector to an action index, as a TacticalPolicy.

    The action is taken among those the safety supervisor allows (an illegal or unsafe
    index becomes the fallback FSM's choice); a non-finite observation is never passed
    on: the FSM decides and the event is counted in ``nan_observations``.
    """

    def __init__(self, fn: Callable[[np.ndarray], int | np.ndarray] | None,
                 observation: ObservationConfig = ObservationConfig(), name: str = "observation-policy"):
        self._fn, self.observation, self.name = fn, observation, name
        self._mask = SafetySupervisor()
        self._fallback = FsmPolicy()
        self.nan_observations = 0
        self.masked_actions = 0

    def reset(self) -> None:
        self._fallback.reset()

    def act(self, world: WorldModel) -> Maneuver:
        obs = observe(world, self.observation)
        if not np.all(np.isfinite(obs)):
            self.nan_observations += 1
            return self._fallback.act(world)
        allowed = self._mask.allowed(world)
        action = self._choose(np.clip(obs, -1.0, 1.0), allowed)
        if not (0 <= action < len(Maneuver)) or not allowed[action]:
            self.masked_actions += 1
            return self._fallback.act(world)
        return Maneuver(action)

    def _choose(self, obs: np.ndarray, allowed: np.ndarray) -> int:
        """The wrapped callable's action (the mask is applied by ``act``)."""
        return int(np.asarray(self._fn(obs)).ravel()[0])


class DQNPolicy(ObservationPolicy):
    """Greedy, masked action of a DQN checkpoint (``planners/dqn``)."""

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


def sb3_policy(model, observation: ObservationConfig = ObservationConfig()) -> ObservationPolicy:
    """A Stable-Baselines3 model (anything with ``predict(obs, deterministic=True)``) as a TacticalPolicy."""
    return ObservationPolicy(lambda obs: model.predict(obs, deterministic=True)[0], observation, name="sb3")


def observation_spec(config: ObservationConfig) -> dict:
    """What a checkpoint stores of the observation, so a policy can check it fits."""
    return {"features": list(config.features), "names": config.names(), "size": config.size,
            "sensor_range_m": config.sensor_range_m, "speed_scale_mps": config.speed_scale_mps}
