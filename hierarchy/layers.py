"""Protocols of the pluggable layers: any object with the right method plugs in."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from hierarchy.types import (
    Command,
    Decision,
    EgoState,
    GroundTruth,
    Maneuver,
    Route,
    Track,
    Trajectory,
    WorldModel,
)


@runtime_checkable
class TacticalPolicy(Protocol):
    """Chooses a maneuver from what the ego perceives."""

    def act(self, world: WorldModel) -> Maneuver: ...


@runtime_checkable
class Supervisor(Protocol):
    """Reviews a proposed maneuver and approves it or replaces it with a safe one."""

    def review(self, world: WorldModel, proposed: Maneuver) -> Decision: ...


@runtime_checkable
class TrajectoryPlanner(Protocol):
    """Turns an approved maneuver into a time-stamped reference."""

    def plan(self, world: WorldModel, maneuver: Maneuver) -> Trajectory: ...


@runtime_checkable
class Controller(Protocol):
    """Tracks a reference: returns acceleration and steering for the vehicle plant."""

    def control(self, ego: EgoState, trajectory: Trajectory) -> Command: ...


@runtime_checkable
class Perception(Protocol):
    """Turns ground truth into tracks (a real perception adds noise, misses and ghosts)."""

    def update(self, ground_truth: GroundTruth, t: float) -> list[Track]: ...


@runtime_checkable
class RoutePlanner(Protocol):
    """Plans the edge sequence from a start edge to a goal edge."""

    def route(self, net: object, start: str, goal: str) -> Route: ...


def reset_if_supported(layer: object) -> None:
    """Call ``layer.reset()`` when the layer has one (the optional part of the protocols)."""
    reset = getattr(layer, "reset", None)
    if callable(reset):
        reset()
