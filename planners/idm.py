"""The Intelligent Driver Model: acceleration behind a leader (Treiber, Hennecke, Helbing 2000)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class IDMParams:
    """Typical published values for a car on a highway."""

    time_headway_s: float = 1.5
    min_gap_m: float = 2.0
    max_accel_mps2: float = 1.5
    comfort_decel_mps2: float = 2.0
    exponent: float = 4.0


def idm_accel(speed_mps, desired_speed_mps, gap_m, closing_speed_mps, params: IDMParams = IDMParams()):
    """IDM acceleration; ``gap_m`` bumper to bumper (inf for a free road), closing speed = own minus leader's."""
    p = params
    speed = np.maximum(np.asarray(speed_mps, dtype=float), 0.0)
    desired = np.maximum(np.asarray(desired_speed_mps, dtype=float), 0.1)
    free = 1.0 - (speed / desired) ** p.exponent
    desired_gap = p.min_gap_m + np.maximum(
        0.0, speed * p.time_headway_s + speed * closing_speed_mps / (2.0 * np.sqrt(p.max_accel_mps2 * p.comfort_decel_mps2)))
    gap = np.maximum(np.asarray(gap_m, dtype=float), 0.1)
    return p.max_accel_mps2 * (free - (desired_gap / gap) ** 2)
