"""Injectable faults: of the sensor (perception) and of the control side (solver, steering, brakes).

A fault acts from ``start_s`` to ``end_s`` after the episode's start (after the warm-up). Its
magnitude, by kind:

| kind | layer | magnitude |
|---|---|---|
| dropout | sensor | extra miss probability, in (0, 1] |
| noise | sensor | factor on the noise sigmas, in (1, 100] |
| frozen | sensor | none (1): the last frame again and again |
| solver | controller | probability that an MPC solve fails, in (0, 1] |
| steering_stuck | actuators | none (1): the steering angle stays where it was |
| weak_brakes | actuators | share of the commanded braking lost, in (0, 1] |
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SENSOR_FAULT_KINDS = ("dropout", "noise", "frozen")
CONTROL_FAULT_KINDS = ("solver", "steering_stuck", "weak_brakes")
FAULT_KINDS = SENSOR_FAULT_KINDS + CONTROL_FAULT_KINDS
_MAGNITUDES = {"dropout": (0.0, 1.0), "noise": (1.0, 100.0), "frozen": (1.0, 1.0),
               "solver": (0.0, 1.0), "steering_stuck": (1.0, 1.0), "weak_brakes": (0.0, 1.0)}


@dataclass(frozen=True)
class Fault:
    """One fault of ``kind`` from ``start_s`` to ``end_s`` (seconds after the episode's start) at ``magnitude``."""

    kind: str
    start_s: float
    end_s: float = math.inf
    magnitude: float = 1.0

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault '{self.kind}': use {', '.join(FAULT_KINDS)}")
        if not (math.isfinite(self.start_s) and self.start_s >= 0 and self.start_s < self.end_s):
            raise ValueError(f"fault '{self.kind}' must start at a finite time >= 0 s and end after it, "
                             f"got {self.start_s} to {self.end_s}")
        low, high = _MAGNITUDES[self.kind]
        if not (math.isfinite(self.magnitude) and (low < self.magnitude <= high or self.magnitude == low == high)):
            raise ValueError(f"fault '{self.kind}': magnitude must lie in ({low:g}, {high:g}], got {self.magnitude}"
                             if low < high else f"fault '{self.kind}' takes no magnitude, got {self.magnitude}")

    def active(self, t: float) -> bool:
        return self.start_s <= t < self.end_s

    @classmethod
    def parse(cls, spec: str) -> Fault:
        """``KIND[:START_S:END_S[:MAGNITUDE]]`` (the command line's ``--fault``); KIND alone lasts the whole episode."""
        parts = spec.split(":")
        if len(parts) not in (1, 3, 4):
            raise ValueError(f"fault '{spec}': expected KIND[:START_S:END_S[:MAGNITUDE]], e.g. dropout:20:50:1")
        try:
            numbers = [float(p) for p in parts[1:]]
        except ValueError:
            raise ValueError(f"fault '{spec}': START_S, END_S and MAGNITUDE must be numbers") from None
        return cls(parts[0], *numbers) if numbers else cls(parts[0], 0.0)


RANDOM_MAGNITUDES = {"dropout": (0.5, 1.0), "noise": (3.0, 10.0), "solver": (0.3, 1.0), "weak_brakes": (0.3, 0.8)}


def random_faults(seed: int, duration_s: float, kinds: tuple[str, ...] = SENSOR_FAULT_KINDS) -> tuple[Fault, ...]:
    """One fault of ``kinds`` drawn from ``seed``: its kind, a start in the first half of the episode, 5-30 s long,
    a magnitude from ``RANDOM_MAGNITUDES`` (frozen and steering_stuck have none)."""
    unknown = set(kinds) - set(FAULT_KINDS)
    if not kinds or unknown:
        raise ValueError(f"random faults: kinds must be some of {', '.join(FAULT_KINDS)}, got {kinds!r}")
    rng = np.random.default_rng(seed)
    kind = kinds[int(rng.integers(len(kinds)))]
    start = float(rng.uniform(0.0, 0.5 * duration_s))
    length = float(rng.uniform(5.0, 30.0))
    magnitudes = {k: float(rng.uniform(*span)) for k, span in RANDOM_MAGNITUDES.items()}  # all drawn, in this order
    return (Fault(kind, start, start + length, magnitudes.get(kind, 1.0)),)


def active_fault(faults: tuple[Fault, ...], kind: str, t_s: float) -> Fault | None:
    """The first fault of ``kind`` active at ``t_s`` seconds after the episode's start, or None."""
    return next((f for f in faults if f.kind == kind and f.active(t_s)), None)
