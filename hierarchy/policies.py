"""Tactical policies shipped with the stack and the registry that resolves a policy spec."""

from __future__ import annotations

from collections.abc import Callable

from hierarchy.layers import TacticalPolicy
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
        return Maneuver(self._fn(world))


POLICY_NAMES = ("keep-lane",)


def resolve_policy(spec: str | TacticalPolicy | Callable) -> TacticalPolicy:
    """A policy from a registered name, an object with ``act``, or a callable."""
    if isinstance(spec, str):
        if spec == "keep-lane":
            return KeepLanePolicy()
        raise ValueError(f"unknown policy '{spec}': registered policies are {', '.join(POLICY_NAMES)}")
    if hasattr(spec, "act"):
        return spec
    if callable(spec):
        return CallablePolicy(spec)
    raise TypeError(f"a policy must be a registered name, an object with act(world), or a callable; got {spec!r}")
