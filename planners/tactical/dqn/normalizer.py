"""Running mean and variance of observations (Chan et al.'s parallel update), stored with the model."""

from __future__ import annotations

import numpy as np


class RunningNormalizer:
    def __init__(self, size: int, clip: float = 5.0):
        self.mean = np.zeros(size)
        self.var = np.ones(size)
        self.count = 1e-4
        self.clip = clip

    def update(self, batch: np.ndarray) -> None:
        batch = np.atleast_2d(batch)
        mean, var, n = batch.mean(axis=0), batch.var(axis=0), len(batch)
        delta = mean - self.mean
        total = self.count + n
        self.mean = self.mean + delta * n / total
        self.var = (self.var * self.count + var * n + delta ** 2 * self.count * n / total) / total
        self.count = total

    def __call__(self, observations: np.ndarray) -> np.ndarray:
        z = (np.asarray(observations) - self.mean) / np.sqrt(self.var + 1e-8)
        return np.clip(z, -self.clip, self.clip).astype(np.float32)

    def state(self) -> dict:
        return {"mean": self.mean.tolist(), "var": self.var.tolist(), "count": self.count, "clip": self.clip}

    @classmethod
    def from_state(cls, state: dict) -> RunningNormalizer:
        n = cls(len(state["mean"]), state["clip"])
        n.mean, n.var, n.count = np.array(state["mean"]), np.array(state["var"]), float(state["count"])
        return n
