"""Collision geometry: oriented-box overlap on ground truth and who was at fault."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CollisionEvent:
    """One collision of the ego with another vehicle."""

    t: float
    other_id: str
    kind: str
    ego_at_fault: bool
    source: str


def box_corners(x: float, y: float, yaw: float, length_m: float, width_m: float) -> np.ndarray:
    """Corners (4, 2) of a vehicle box centred at (x, y)."""
    c, s = math.cos(yaw), math.sin(yaw)
    half = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * [length_m / 2, width_m / 2]
    return np.array([x, y]) + half @ np.array([[c, s], [-s, c]])


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test of two convex quadrilaterals given by their corners."""
    for box in (a, b):
        edges = np.roll(box, -1, axis=0) - box
        axes = np.stack([-edges[:, 1], edges[:, 0]], axis=1)
        pa, pb = a @ axes.T, b @ axes.T
        if np.any((pa.max(axis=0) < pb.min(axis=0)) | (pb.max(axis=0) < pa.min(axis=0))):
            return False
    return True


def classify_collision(ego_xy: np.ndarray, ego_yaw: float, ego_lateral_speed_mps: float,
                       other_xy: np.ndarray) -> tuple[str, bool]:
    """Kind of a collision and whether the ego is at fault.

    The ego is at fault when it hit something in its front quadrant (``front``), or
    when it moved sideways into the other vehicle (``cut_in``, lateral speed towards
    it above 0.3 m/s). Otherwise it was hit (``hit_from_behind`` or ``hit_from_side``).
    """
    rel = np.asarray(other_xy, dtype=float) - np.asarray(ego_xy, dtype=float)
    forward = rel[0] * math.cos(ego_yaw) + rel[1] * math.sin(ego_yaw)
    left = -rel[0] * math.sin(ego_yaw) + rel[1] * math.cos(ego_yaw)
    if forward > abs(left):
        return "front", True
    if ego_lateral_speed_mps * math.copysign(1.0, left) > 0.3:
        return "cut_in", True
    return ("hit_from_behind", False) if forward < -abs(left) else ("hit_from_side", False)
