"""Stable-Baselines3 models as tactical policies in the Stack."""

from __future__ import annotations

from planners.tactical.learned import ObservationPolicy
from planners.tactical.observation import ObservationConfig


def sb3_policy(model, observation: ObservationConfig = ObservationConfig()) -> ObservationPolicy:
    """A Stable-Baselines3 model (anything with ``predict(obs, deterministic=True)``) as a TacticalPolicy."""
    return ObservationPolicy(lambda obs: model.predict(obs, deterministic=True)[0], observation, name="sb3")
