"""Replay: n-step transitions, a uniform buffer and a prioritised one on a sum tree (Schaul et al. 2016)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Transition:
    """An n-step transition: R = sum_k gamma^k r_k, then bootstrap with ``discount`` * Q(next) unless terminated."""

    observation: np.ndarray
    action: int
    reward: float
    next_observation: np.ndarray
    next_mask: np.ndarray
    terminated: bool
    discount: float


class NStepAccumulator:
    """Turns one environment's steps into n-step transitions.

    At an episode's end every pending start is flushed with the rewards it has: after a
    termination without bootstrap, after a truncation (time limit) with bootstrap from
    the final observation, which is not a terminal state.
    """

    def __init__(self, n: int, gamma: float):
        if n < 1:
            raise ValueError(f"n-step must be >= 1, got {n}")
        self.n, self.gamma = n, gamma
        self._pending: deque = deque()

    def push(self, observation, action: int, reward: float, next_observation, next_mask, terminated: bool,
             truncated: bool) -> list[Transition]:
        self._pending.append((observation, action, reward))
        out = []
        if len(self._pending) == self.n and not (terminated or truncated):
            out.append(self._emit(next_observation, next_mask, False))
            self._pending.popleft()
        if terminated or truncated:
            while self._pending:
                out.append(self._emit(next_observation, next_mask, terminated))
                self._pending.popleft()
        return out

    def flush(self, next_observation, next_mask) -> list[Transition]:
        """End the episode here as a truncation: every pending start, bootstrapped from ``next_observation``."""
        out = []
        while self._pending:
            out.append(self._emit(next_observation, next_mask, False))
            self._pending.popleft()
        return out

    def _emit(self, next_observation, next_mask, terminated: bool) -> Transition:
        observation, action, _ = self._pending[0]
        ret = sum(self.gamma ** k * r for k, (_, _, r) in enumerate(self._pending))
        discount = 0.0 if terminated else self.gamma ** len(self._pending)
        return Transition(observation, action, ret, next_observation, np.asarray(next_mask, dtype=bool),
                          terminated, discount)


class ReplayBuffer:
    """A ring buffer of transitions, sampled uniformly."""

    def __init__(self, capacity: int, observation_size: int, action_count: int):
        self.capacity = capacity
        self.observations = np.zeros((capacity, observation_size), dtype=np.float32)
        self.next_observations = np.zeros((capacity, observation_size), dtype=np.float32)
        self.actions = np.zeros(capacity, dtype=np.int64)
        self.rewards = np.zeros(capacity, dtype=np.float32)
        self.discounts = np.zeros(capacity, dtype=np.float32)
        self.next_masks = np.ones((capacity, action_count), dtype=bool)
        self.size = 0
        self._next = 0

    def __len__(self) -> int:
        return self.size

    def add(self, t: Transition) -> int:
        i = self._next
        self.observations[i], self.next_observations[i] = t.observation, t.next_observation
        self.actions[i], self.rewards[i], self.discounts[i] = t.action, t.reward, t.discount
        self.next_masks[i] = t.next_mask
        self._next = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)
        return i

    def batch(self, index: np.ndarray) -> dict[str, np.ndarray]:
        return {"observations": self.observations[index], "actions": self.actions[index],
                "rewards": self.rewards[index], "next_observations": self.next_observations[index],
                "discounts": self.discounts[index], "next_masks": self.next_masks[index]}

    def sample(self, batch_size: int, rng: np.random.Generator) -> tuple[np.ndarray, dict, np.ndarray]:
        """Indices, the batch, and importance weights (all one here)."""
        index = rng.integers(self.size, size=batch_size)
        return index, self.batch(index), np.ones(batch_size, dtype=np.float32)

    def update_priorities(self, index: np.ndarray, td_errors: np.ndarray) -> None:
        """Uniform replay has no priorities."""

    def state(self) -> dict[str, np.ndarray]:
        names = ("observations", "next_observations", "actions", "rewards", "discounts", "next_masks")
        return {**{n: getattr(self, n) for n in names}, "size": np.array(self.size), "next": np.array(self._next)}

    def load_state(self, state: dict[str, np.ndarray]) -> None:
        for name in ("observations", "next_observations", "actions", "rewards", "discounts", "next_masks"):
            getattr(self, name)[...] = state[name]
        self.size, self._next = int(state["size"]), int(state["next"])


class SumTree:
    """A binary tree whose every node holds the sum of its children: sampling proportional to priority in O(log n)."""

    def __init__(self, capacity: int):
        self.capacity = capacity
        self._leaves = 1
        while self._leaves < capacity:
            self._leaves *= 2
        self.nodes = np.zeros(2 * self._leaves)

    @property
    def total(self) -> float:
        return float(self.nodes[1])

    def __getitem__(self, index: int) -> float:
        return float(self.nodes[self._leaves + index])

    def update(self, index: np.ndarray, priority: np.ndarray) -> None:
        for i, p in zip(np.atleast_1d(index), np.atleast_1d(priority)):
            node = self._leaves + int(i)
            change = float(p) - self.nodes[node]
            while node >= 1:
                self.nodes[node] += change
                node //= 2

    def find(self, value: float) -> int:
        """The leaf whose cumulative interval holds ``value`` (0 <= value < total)."""
        node = 1
        while node < self._leaves:
            left = 2 * node
            if value < self.nodes[left]:
                node = left
            else:
                value -= self.nodes[left]
                node = left + 1
        return min(node - self._leaves, self.capacity - 1)


class PrioritizedReplayBuffer(ReplayBuffer):
    """Proportional prioritisation: P(i) = p_i^alpha / sum p^alpha; weights (N P(i))^-beta / max."""

    def __init__(self, capacity: int, observation_size: int, action_count: int, alpha: float = 0.6,
                 epsilon: float = 1e-3):
        super().__init__(capacity, observation_size, action_count)
        self.alpha, self.epsilon = alpha, epsilon
        self.tree = SumTree(capacity)
        self.max_priority = 1.0
        self.beta = 0.4

    def add(self, t: Transition) -> int:
        i = super().add(t)
        self.tree.update(np.array([i]), np.array([self.max_priority ** self.alpha]))
        return i

    def sample(self, batch_size: int, rng: np.random.Generator) -> tuple[np.ndarray, dict, np.ndarray]:
        total = self.tree.total
        # stratified: one sample from each of batch_size equal slices of the total priority
        bounds = (np.arange(batch_size) + rng.random(batch_size)) * (total / batch_size)
        index = np.array([self.tree.find(min(b, total * (1 - 1e-12))) for b in bounds])
        probability = np.array([self.tree[i] for i in index]) / total
        weights = (self.size * probability) ** (-self.beta)
        return index, self.batch(index), (weights / weights.max()).astype(np.float32)

    def state(self) -> dict[str, np.ndarray]:
        return {**super().state(), "tree": self.tree.nodes.copy(), "max_priority": np.array(self.max_priority)}

    def load_state(self, state: dict[str, np.ndarray]) -> None:
        super().load_state(state)
        self.tree.nodes[...] = state["tree"]
        self.max_priority = float(state["max_priority"])

    def update_priorities(self, index: np.ndarray, td_errors: np.ndarray) -> None:
        priority = np.abs(td_errors) + self.epsilon
        self.max_priority = max(self.max_priority, float(priority.max()))
        self.tree.update(index, priority ** self.alpha)
