"""Actuator health: the measured steering angle and acceleration against what the last command should have produced."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, replace

import numpy as np

from controllers.vehicle import VehicleParams, actuator_states_after
from hierarchy.types import Command, EgoState


@dataclass(frozen=True)
class ActuatorMonitorConfig:
    steer_mismatch_rad: float = 0.003  # per tick, beyond the healthy actuator's response
    braking_shortfall_mps2: float = 0.3  # per tick, less deceleration than the healthy brakes give
    min_braking_command_mps2: float = 0.5
    declare_after_ticks: int = 3
    min_speed_mps: float = 1.0  # below it the brakes hold the car and the steering barely moves it

    def __post_init__(self) -> None:
        if self.declare_after_ticks < 1 or min(self.steer_mismatch_rad, self.braking_shortfall_mps2) <= 0:
            raise ValueError(f"ActuatorMonitorConfig: thresholds must be > 0 and declare_after_ticks >= 1, got {self}")


class ActuatorMonitor:
    """Declares 'steering' or 'braking' after ``declare_after_ticks`` ticks in a row that miss the healthy response.

    Once declared the fault stays for the episode: an actuator that failed once is not trusted again while driving.
    Weak brakes are compensated: the share of braking they still give is estimated from every braking tick (the
    median of the last few), and ``compensate`` asks for that much more.
    """

    def __init__(self, params: VehicleParams, dt_s: float, config: ActuatorMonitorConfig = ActuatorMonitorConfig()):
        self.params, self.dt_s, self.config = params, dt_s, config
        self.reset()

    def reset(self) -> None:
        self.fault: str | None = None
        self._previous: EgoState | None = None
        self._misses = {"steering": 0, "braking": 0}
        self._effectiveness: deque[float] = deque(maxlen=5)  # the last braking ticks

    @property
    def braking_effectiveness(self) -> float:
        """The share of the commanded braking the brakes give (1 while no braking fault is seen)."""
        return float(np.median(self._effectiveness)) if self.fault == "braking" and self._effectiveness else 1.0

    def compensate(self, command: Command) -> Command:
        """``command`` with its braking scaled up for weak brakes (the limit of the brakes still applies)."""
        if command.accel_mps2 >= 0.0 or self.braking_effectiveness >= 1.0:
            return command
        return replace(command, accel_mps2=max(command.accel_mps2 / self.braking_effectiveness,
                                               self.params.min_accel_mps2))

    def update(self, ego: EgoState, last_command: Command | None) -> str | None:
        """The fault declared so far, after comparing ``ego``'s actuator states with ``last_command``'s effect."""
        c, previous = self.config, self._previous
        self._previous = ego
        if previous is None or last_command is None or min(ego.speed_mps, previous.speed_mps) < c.min_speed_mps:
            return self.fault
        steer, accel = actuator_states_after(previous.steer_rad, previous.accel_mps2, last_command, self.params, self.dt_s)
        braking = last_command.accel_mps2 < -c.min_braking_command_mps2
        if braking:
            self._effectiveness.append(self._effectiveness_of(previous, ego, last_command))
        if self.fault is not None:
            return self.fault
        missed = {"steering": abs(ego.steer_rad - steer) > c.steer_mismatch_rad,
                  "braking": braking and ego.accel_mps2 - accel > c.braking_shortfall_mps2}
        for kind, miss in missed.items():
            self._misses[kind] = self._misses[kind] + 1 if miss else 0
            if self._misses[kind] >= c.declare_after_ticks:
                self.fault = kind
        return self.fault

    def _effectiveness_of(self, previous: EgoState, ego: EgoState, command: Command) -> float:
        """The share of ``command``'s braking that produced ``ego``'s measured acceleration: the braking target that
        gives it through the actuator's lag, over the target asked. The response is linear in its target where the
        jerk limit does not bind, so it is probed near what the brakes gave, not at the target asked: weak brakes
        asked for a hard stop sit far short of it, where the healthy response is jerk-limited and said they gave
        twice their share (fault soak dqn 3,037,096: 0.45 for 0.20)."""
        def accel_after(target_mps2: float) -> float:
            return actuator_states_after(previous.steer_rad, previous.accel_mps2,
                                         replace(command, accel_mps2=target_mps2), self.params, self.dt_s)[1]

        free = accel_after(0.0)
        probe = min(ego.accel_mps2, 0.05 * command.accel_mps2)
        response = accel_after(probe)
        if abs(response - free) < 1e-6:
            return 1.0
        return float(np.clip(probe * (ego.accel_mps2 - free) / (response - free) / command.accel_mps2, 0.05, 1.0))
