"""Quintic lateral profiles: rest-to-rest lane changes within lateral acceleration and jerk limits."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Quintic:
    """d(t) = sum c_i t^i on [0, duration_s], constant beyond."""

    coefficients: tuple[float, ...]
    duration_s: float

    @staticmethod
    def between(d0: float, v0: float, a0: float, d1: float, duration_s: float) -> Quintic:
        """The quintic from (d0, v0, a0) to (d1, 0, 0) in ``duration_s`` seconds."""
        T = duration_s
        c0, c1, c2 = d0, v0, a0 / 2.0
        m = np.array([[T ** 3, T ** 4, T ** 5], [3 * T ** 2, 4 * T ** 3, 5 * T ** 4], [6 * T, 12 * T ** 2, 20 * T ** 3]])
        rhs = np.array([d1 - (c0 + c1 * T + c2 * T ** 2), -(c1 + 2 * c2 * T), -2 * c2])
        c3, c4, c5 = np.linalg.solve(m, rhs)
        return Quintic((c0, c1, c2, float(c3), float(c4), float(c5)), T)

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """d, d-dot and d-double-dot at times t (seconds from the start)."""
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration_s)
        c = self.coefficients
        d = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))))
        v = c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])))
        a = 2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]))
        return d, v, a


def lane_change_duration_s(offset_m: float, max_lat_accel_mps2: float, max_lat_jerk_mps3: float,
                           min_duration_s: float) -> float:
    """Shortest rest-to-rest quintic over ``offset_m`` within the lateral acceleration and jerk limits.

    A rest-to-rest quintic over D in T seconds peaks at 10 D / (sqrt(3) T^2) in acceleration
    and 60 D / T^3 in jerk.
    """
    distance = abs(offset_m)
    by_accel = math.sqrt(10.0 * distance / (math.sqrt(3.0) * max_lat_accel_mps2))
    by_jerk = (60.0 * distance / max_lat_jerk_mps3) ** (1.0 / 3.0)
    return max(by_accel, by_jerk, min_duration_s)
