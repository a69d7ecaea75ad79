"""Oriented vehicle boxes, shared by the collision check on ground truth and the planners' swept-body check; how
sharp a turn through a junction is."""

from __future__ import annotations

import math

import numpy as np


def box_corners(x: float, y: float, yaw: float, length_m: float, width_m: float) -> np.ndarray:
    """Corners (4, 2) of a vehicle box centred at (x, y), for drawing."""
    c, s = math.cos(yaw), math.sin(yaw)
    half = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * [length_m / 2, width_m / 2]
    return np.array([x, y]) + half @ np.array([[c, s], [-s, c]])


def box_overlaps(x: float, y: float, heading: float, half_length_m: float, half_width_m: float, other_x: float,
                 other_y: float, other_heading: float, other_half_length_m: float, other_half_width_m: float) -> bool:
    """Whether two boxes overlap (touching counts): ``boxes_overlap`` for one pair, in plain floats (the world checks
    the few cars near the ego every step, where numpy's calls cost more than the arithmetic)."""
    ux, uy = math.cos(heading), math.sin(heading)
    ox, oy = math.cos(other_heading), math.sin(other_heading)
    dx, dy = other_x - x, other_y - y
    for ax, ay in ((ux, uy), (-uy, ux), (ox, oy), (-oy, ox)):
        reach = half_length_m * abs(ux * ax + uy * ay) + half_width_m * abs(-uy * ax + ux * ay) \
            + other_half_length_m * abs(ox * ax + oy * ay) + other_half_width_m * abs(-oy * ax + ox * ay)
        if abs(dx * ax + dy * ay) > reach:
            return False
    return True


def boxes_overlap(centres: np.ndarray, headings: np.ndarray, half_sizes: np.ndarray | tuple[float, float],
                  centre: np.ndarray, heading: float, other_half_size: tuple[float, float]) -> np.ndarray:
    """Which of the (n,) boxes at ``centres`` (n, 2) turned to ``headings`` (half length and half width
    ``half_sizes``: one pair for all, or (n, 2)) overlap the box at ``centre`` turned to ``heading``; boxes that
    only touch overlap (separating-axis test)."""
    centres = np.asarray(centres, dtype=float).reshape(-1, 2)
    half_length, half_width = np.broadcast_to(np.asarray(half_sizes, dtype=float), (len(centres), 2)).T
    u = np.stack([np.cos(headings), np.sin(headings)], axis=1)
    v = np.stack([-u[:, 1], u[:, 0]], axis=1)
    u2 = np.array([math.cos(heading), math.sin(heading)])
    v2 = np.array([-u2[1], u2[0]])
    offset = np.asarray(centre, dtype=float)[None, :] - centres
    separated = np.zeros(len(centres), dtype=bool)
    for axis in (u, v, np.broadcast_to(u2, u.shape), np.broadcast_to(v2, u.shape)):
        reach = half_length * np.abs(np.sum(u * axis, axis=1)) + half_width * np.abs(np.sum(v * axis, axis=1)) \
            + other_half_size[0] * np.abs(axis @ u2) + other_half_size[1] * np.abs(axis @ v2)
        separated |= np.abs(np.sum(offset * axis, axis=1)) > reach
    return ~separated


def turn_curvature_1pm(approach_xy: np.ndarray, through_xy: np.ndarray, exit_xy: np.ndarray) -> float:
    """The mean curvature (1/m) of a turn through a junction: the heading change from the approach lane's last
    segment to the exit lane's first, over the length of the junction's lanes between them (``through_xy``); the
    least curvature any path along those lanes must reach somewhere (0 for a connection without junction lanes)."""
    length = float(np.sum(np.linalg.norm(np.diff(np.asarray(through_xy, dtype=float), axis=0), axis=1)))
    if length < 0.5:
        return 0.0
    (ax, ay), (bx, by) = np.asarray(approach_xy[-2:], dtype=float)
    (cx, cy), (dx, dy) = np.asarray(exit_xy[:2], dtype=float)
    change = math.remainder(math.atan2(dy - cy, dx - cx) - math.atan2(by - ay, bx - ax), 2.0 * math.pi)
    return abs(change) / length
