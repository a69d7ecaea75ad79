"""The environment's reward as named terms (as HighwayEnv's ``_rewards``): a pure function of one step's events."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from hierarchy.validation import reject_unknown_keys


@dataclass(frozen=True)
class RewardConfig:
    """Weights of the named reward terms; the sum is clipped to [-1, 1]."""

    speed: float = 0.6
    progress: float = 0.2
    collision: float = -1.0
    lane_change: float = -0.15
    oscillation: float = -0.2
    override: float = -0.05
    missed_exit: float = -1.0
    oscillation_window_s: float = 10.0

    @classmethod
    def from_mapping(cls, values: Mapping[str, float]) -> RewardConfig:
        """Weights from a mapping; a key that names no term is an error (a typo must not become zero)."""
        reject_unknown_keys(values, cls, noun="reward term")
        return cls(**values)


@dataclass(frozen=True)
class StepEvents:
    """What happened during one environment step (one tactical period): all the reward depends on."""

    speeds_mps: tuple[float, ...]  # the ego's speed at each tick of the step
    travelled_m: float  # progress along the route during the step
    tick_s: float  # one tick of the simulation
    lane_change: bool  # a lane change was approved at this step
    oscillation: bool  # ... back to the side the last one came from, within the oscillation window
    overridden: bool  # the supervisor replaced the agent's choice
    outcome: str | None  # how the episode ended during the step, if it did


def reward_terms(events: StepEvents, config: RewardConfig, speed_scale_mps: float) -> dict[str, float]:
    """The weighted reward terms of one step; a term that does not apply is absent."""
    c, ticks = config, len(events.speeds_mps)
    terms = {"speed": c.speed * float(np.mean(events.speeds_mps)) / speed_scale_mps,
             "progress": c.progress * events.travelled_m / (speed_scale_mps * events.tick_s * ticks)}
    if events.lane_change:
        terms["lane_change"] = c.lane_change
        if events.oscillation:
            terms["oscillation"] = c.oscillation
    if events.overridden:
        terms["override"] = c.override
    if events.outcome == "collision":
        terms["collision"] = c.collision
    if events.outcome == "off_road":
        terms["missed_exit"] = c.missed_exit
    return terms


def total_reward(terms: Mapping[str, float]) -> float:
    """The reward of a step: the sum of its terms, clipped to [-1, 1]."""
    return float(np.clip(sum(terms.values()), -1.0, 1.0))
