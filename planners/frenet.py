"""Frenet frame along a lane path and quintic lateral profiles.

The frame resamples the lane polyline every metre and smooths it, so heading and
curvature stay continuous across lane ends and through SUMO's internal junction lanes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter1d

from hierarchy.types import LanePath

SAMPLE_SPACING_M = 1.0


class FrenetFrame:
    """Reference line (x(s), y(s)) with heading theta(s) and curvature kappa(s), for arc lengths s in metres."""

    def __init__(self, path: LanePath, smoothing_m: float = 2.0):
        length = path.length_m
        if length < 2 * SAMPLE_SPACING_M:
            raise ValueError(f"lane path {path.lane_id} is too short for a Frenet frame ({length:.2f} m)")
        self.s = np.arange(0.0, length + 1e-9, SAMPLE_SPACING_M)
        x = np.interp(self.s, path.s, path.xy[:, 0])
        y = np.interp(self.s, path.s, path.xy[:, 1])
        sigma = smoothing_m / SAMPLE_SPACING_M
        self.x = gaussian_filter1d(x, sigma, mode="nearest")
        self.y = gaussian_filter1d(y, sigma, mode="nearest")
        self.theta = np.unwrap(np.arctan2(np.gradient(self.y), np.gradient(self.x)))
        self.kappa = np.gradient(self.theta) / SAMPLE_SPACING_M
        self.length_m = float(self.s[-1])

    def to_cartesian(self, s: np.ndarray, d: np.ndarray, d_prime: np.ndarray, d_second: np.ndarray):
        """Position, heading and curvature of the curve offset by d(s) from the reference line."""
        s = np.clip(s, 0.0, self.length_m)
        xr, yr = np.interp(s, self.s, self.x), np.interp(s, self.s, self.y)
        theta, kappa = np.interp(s, self.s, self.theta), np.interp(s, self.s, self.kappa)
        x = xr - d * np.sin(theta)
        y = yr + d * np.cos(theta)
        one_minus = np.maximum(1.0 - kappa * d, 1e-3)
        delta = np.arctan2(d_prime, one_minus)
        cos_delta = np.cos(delta)
        # curvature of the offset curve (the frame's dkappa/ds term neglected)
        curvature = ((d_second + kappa * d_prime * np.tan(delta)) * cos_delta ** 2 / one_minus + kappa) \
            * cos_delta / one_minus
        return x, y, theta + delta, curvature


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
