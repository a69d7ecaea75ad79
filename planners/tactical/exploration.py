"""Exploration schedules of the tactical learners (DQN and the Q-table): epsilon over steps, or Boltzmann."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ExplorationSchedule:
    """Epsilon over environment steps: linear or exponential decay; or Boltzmann with a temperature."""

    kind: str = "linear"
    start: float = 1.0
    end: float = 0.05
    decay_steps: int = 10_000
    temperature: float = 0.1

    def __post_init__(self) -> None:
        if self.kind not in ("linear", "exponential", "boltzmann"):
            raise ValueError(f"exploration kind must be linear, exponential or boltzmann, got {self.kind!r}")
        if not (0 <= self.end <= self.start <= 1 and self.decay_steps > 0 and self.temperature > 0):
            raise ValueError(f"bad exploration schedule {self}")

    def epsilon(self, step: int) -> float:
        if self.kind == "exponential":
            return self.end + (self.start - self.end) * math.exp(-5.0 * step / self.decay_steps)
        return self.start + (self.end - self.start) * min(step / self.decay_steps, 1.0)


def choose_actions(q: np.ndarray, masks: np.ndarray, schedule: ExplorationSchedule, step: int,
                   rng: np.random.Generator, greedy: bool = False) -> np.ndarray:
    """An action per row of the masked values ``q`` (-inf where not allowed): the best, or exploration by
    ``schedule`` among the allowed actions."""
    best = q.argmax(axis=1)
    if greedy:
        return best
    if schedule.kind == "boltzmann":
        logits = (q - q.max(axis=1, keepdims=True)) / schedule.temperature
        p = np.where(masks, np.exp(logits), 0.0)
        p /= p.sum(axis=1, keepdims=True)
        return np.array([rng.choice(q.shape[1], p=row) for row in p])
    explore = rng.random(len(best)) < schedule.epsilon(step)
    random = np.array([rng.choice(np.flatnonzero(m)) for m in masks])
    return np.where(explore, random, best)
