"""Protocols of the pluggable layers: any object with the right methods plugs in.

These are all the calls the Stack makes into its layers. The optional ones are separate
protocols: a layer that has ``reset()`` is reset at the start of every episode, and a
tactical policy that has ``attach_supervisor()`` is handed the run's supervisor (a
learned policy masks its actions with it).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

from hierarchy.types import (
    Command,
    Decision,
    EgoState,
    GiveWay,
    GroundTruth,
    LanePath,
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
    """Reviews proposed maneuvers, watches running lane changes and may brake in an emergency."""

    def review(self, world: WorldModel, proposed: Maneuver) -> Decision:
        """The proposal approved, or replaced by a safe maneuver (with the reason)."""
        ...

    def allowed(self, world: WorldModel) -> np.ndarray:
        """Mask of the maneuvers ``review`` would approve now, in ``Maneuver`` order."""
        ...

    def should_abort(self, world: WorldModel, target_offset: int, returning: bool = False) -> bool:
        """Asked every tick of a running lane change (``target_offset`` 0 once across; ``returning`` on the way
        back from an aborted one): True aborts it."""
        ...

    def emergency_brake(self, world: WorldModel) -> bool:
        """Asked every tick: True overrides the controller with full braking."""
        ...

    def minimal_risk_decel_mps2(self, world: WorldModel) -> float | None:
        """Asked every tick: a deceleration (m/s^2, > 0) the ego must brake with at least, while perception
        cannot be trusted (the minimal-risk maneuver), or None."""
        ...

    def give_way(self, world: WorldModel) -> GiveWay | None:
        """Asked every tick: whether, why and where the ego must wait at the junction ahead (right of way)."""
        ...


@runtime_checkable
class TrajectoryPlanner(Protocol):
    """Turns an approved maneuver into a time-stamped reference."""

    def plan(self, world: WorldModel, maneuver: Maneuver) -> Trajectory: ...


@runtime_checkable
class Controller(Protocol):
    """Tracks a reference: returns acceleration and steering for the vehicle plant."""

    def control(self, ego: EgoState, trajectory: Trajectory) -> Command: ...


@runtime_checkable
class ActuatorHealth(Protocol):
    """Watches the actuators' measured response to the commands sent; names a fault once it sees one."""

    def update(self, ego: EgoState, last_command: Command | None) -> str | None: ...

    def compensate(self, command: Command) -> Command:
        """The command to send for ``command``'s effect on the actuators as they are now (weak brakes: more)."""
        ...


@runtime_checkable
class SteeringFallback(Protocol):
    """Steers the ego some other way while its steering is stuck (by the brakes: ``controllers.brake_steer``)."""

    def command(self, command: Command, ego: EgoState, lane: LanePath) -> Command:
        """``command`` with what it takes to keep the ego on ``lane`` without the steering."""
        ...


@runtime_checkable
class Perception(Protocol):
    """Turns ground truth into tracks (a real perception adds noise, misses and ghosts)."""

    @property
    def degraded(self) -> bool:
        """Whether perception knows itself unfit to rely on (the supervisor then forbids lane changes)."""
        ...

    def update(self, ground_truth: GroundTruth, t: float) -> list[Track]: ...

    # optional: ``coverage`` (a SensorCoverage), where it can see; without it the supervisor assumes it sees everything;
    # ``established`` (bool), False while its tracks cannot yet tell an empty road from an unseen one (no lane change)


@runtime_checkable
class RoutePlanner(Protocol):
    """Plans the edge sequence from a start edge to a goal edge."""

    def route(self, net: object, start: str, goal: str) -> Route: ...


@runtime_checkable
class Resettable(Protocol):
    """A layer with state of its own, reset at the start of every episode."""

    def reset(self) -> None: ...


@runtime_checkable
class SupervisedPolicy(Protocol):
    """A tactical policy that wants the run's supervisor (to mask its choices with ``allowed``)."""

    def attach_supervisor(self, supervisor: Supervisor) -> None: ...


def reset_if_supported(layer: object) -> None:
    """Call ``layer.reset()`` when the layer has one."""
    if isinstance(layer, Resettable):
        layer.reset()


def require_layer(layer: object, protocol: type, role: str) -> None:
    """Raise TypeError naming the methods ``layer`` lacks to serve as ``role``."""
    if not isinstance(layer, protocol):
        members = [m for m in vars(protocol) if not m.startswith("_") and not hasattr(layer, m)]
        raise TypeError(f"{role} {layer!r} lacks {', '.join(members)} (see hierarchy.layers.{protocol.__name__})")
