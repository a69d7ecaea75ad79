"""Tactical policies shipped with the stack and the registry that resolves a policy spec."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from hierarchy.layers import TacticalPolicy
from hierarchy.seeding import derive_seed
from hierarchy.types import Maneuver, WorldModel


class KeepLanePolicy:
    """Never changes lanes: the simplest baseline."""

    name = "keep-lane"

    def act(self, world: WorldModel) -> Maneuver:
        return Maneuver.KEEP_LANE


class CallablePolicy:
    """Adapts a plain function from WorldModel to Maneuver (or its int) into a TacticalPolicy."""

    def __init__(self, fn: Callable[[WorldModel], Maneuver | int], name: str | None = None):
        self._fn = fn
        self.name = name or getattr(fn, "__name__", "callable")

    def act(self, world: WorldModel) -> Maneuver:
        value = self._fn(world)
        valid = not isinstance(value, bool) and isinstance(value, (int, np.integer)) and 0 <= value < len(Maneuver)
        return Maneuver(value) if valid else value  # the Stack names the policy that returned something else


class RandomPolicy:
    """Uniformly random maneuvers, seeded: what a supervisor must keep safe."""

    name = "random"

    def __init__(self, seed: int = 0):
        self._seed = seed
        self.reset()

    def reset(self) -> None:
        self._rng = np.random.default_rng(self._seed)

    def act(self, world: WorldModel) -> Maneuver:
        return Maneuver(int(self._rng.integers(len(Maneuver))))


class SumoReferenceDriver:
    """The yardstick: SUMO's own models (Krauss, LC2013, its junction logic) drive the ego on the same route and
    traffic, with ground truth. Only episodes can run it (``run``, ``eval``); it makes no tactical choices."""

    name = "sumo"

    def act(self, world: WorldModel) -> Maneuver:
        raise TypeError("the 'sumo' reference driver drives inside SUMO; run it through run/eval episodes, "
                        "not as a tactical policy of the Stack or the Gymnasium environment")


POLICY_NAMES = ("keep-lane", "fsm", "random", "dqn", "dqn:PATH", "sumo")


def resolve_policy(spec: str | TacticalPolicy | Callable, seed: int = 0) -> TacticalPolicy:
    """A policy from a registered name, an object with ``act``, or a callable; ``seed`` seeds random ones."""
    if isinstance(spec, str):
        if spec == "keep-lane":
            return KeepLanePolicy()
        if spec == "fsm":
            from planners.tactical.fsm import FsmPolicy

            return FsmPolicy()
        if spec == "random":
            return RandomPolicy(derive_seed(seed, "policy"))
        if spec == "sumo":
            return SumoReferenceDriver()
        if spec == "dqn" or spec.startswith("dqn:"):
            from planners.tactical.dqn.policy import SHIPPED_WEIGHTS, DQNPolicy

            return DQNPolicy(spec[4:] or SHIPPED_WEIGHTS)
        raise ValueError(f"unknown policy '{spec}': registered policies are {', '.join(POLICY_NAMES)}")
    if hasattr(spec, "act"):
        return spec
    if callable(spec):
        return CallablePolicy(spec)
    raise TypeError(f"a policy must be a registered name, an object with act(world), or a callable; got {spec!r}")
