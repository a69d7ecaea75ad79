"""The Intelligent Driver Model: acceleration behind a leader (Treiber, Hennecke, Helbing 2000)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class IDMParams:
    """Typical published values for a car on a highway."""

    time_headway_s: float = 1.5
    min_gap_m: float = 2.0
    max_accel_mps2: float = 1.5
    comfort_decel_mps2: float = 2.0
    exponent: float = 4.0


def idm_accel(speed_mps: float, desired_speed_mps: float, gap_m: float, closing_speed_mps: float,
              params: IDMParams = IDMParams()) -> float:
    """IDM acceleration; ``gap_m`` bumper to bumper (inf for a free road), closing speed = own minus leader's."""
    p = params
    speed = max(speed_mps, 0.0)
    free = 1.0 - (speed / max(desired_speed_mps, 0.1)) ** p.exponent
    braking_term = speed * closing_speed_mps / (2.0 * math.sqrt(p.max_accel_mps2 * p.comfort_decel_mps2))
    desired_gap = p.min_gap_m + max(0.0, speed * p.time_headway_s + braking_term)
    return p.max_accel_mps2 * (free - (desired_gap / max(gap_m, 0.1)) ** 2)
