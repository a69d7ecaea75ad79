"""Frenet frame along a lane path.

The frame resamples the lane polyline every metre and smooths it, so heading and
curvature stay continuous across lane ends and through SUMO's internal junction lanes.
"""

from __future__ import annotations

import numpy as np

from hierarchy.geometry import smoothed_centre_line
from hierarchy.types import LanePath

SAMPLE_SPACING_M = 1.0


class FrenetFrame:
    """Reference line (x(s), y(s)) with heading theta(s) and curvature kappa(s), for arc lengths s in metres."""

    def __init__(self, path: LanePath, smoothing_m: float = 2.0):
        length = path.length_m
        if length < 2 * SAMPLE_SPACING_M:
            raise ValueError(f"lane path {path.lane_id} is too short for a Frenet frame ({length:.2f} m)")
        self.s, self.x, self.y, self.theta, self.kappa = smoothed_centre_line(path.xy, SAMPLE_SPACING_M, smoothing_m,
                                                                              vertex_s=path.s)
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
