"""Control-side fault injection: failing MPC solves, a stuck steering, weak brakes (kinds in hierarchy.faults)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from hierarchy.faults import CONTROL_FAULT_KINDS, Fault, active_fault
from hierarchy.types import Command, EgoState


class ControlFaults:
    """The run's control faults, with times counted from ``time_origin_s`` (the episode's start)."""

    def __init__(self, faults: tuple[Fault, ...], seed: int):
        self.faults = tuple(f for f in faults if f.kind in CONTROL_FAULT_KINDS)
        self.time_origin_s = 0.0
        self._rng = np.random.default_rng(seed)
        self._held_steer_rad: float | None = None

    def reset(self, time_origin_s: float) -> None:
        self.time_origin_s, self._held_steer_rad = time_origin_s, None

    def _active(self, kind: str, t: float) -> Fault | None:
        return active_fault(self.faults, kind, t - self.time_origin_s)

    def solve_fails(self, t: float) -> bool:
        """Whether the MPC solve at time ``t`` is made to fail (the 'solver' fault)."""
        fault = self._active("solver", t)
        return fault is not None and bool(self._rng.random() < fault.magnitude)

    def actuate(self, command: Command, state: EgoState, t: float) -> Command:
        """What the actuators make of ``command``: the steering held while stuck, part of the braking lost."""
        if self._active("steering_stuck", t) is not None:
            if self._held_steer_rad is None:
                self._held_steer_rad = state.steer_rad
            command = replace(command, steer_rad=self._held_steer_rad)
        else:
            self._held_steer_rad = None
        weak = self._active("weak_brakes", t)
        if weak is not None and command.accel_mps2 < 0.0:
            command = replace(command, accel_mps2=command.accel_mps2 * (1.0 - weak.magnitude))
        return command
