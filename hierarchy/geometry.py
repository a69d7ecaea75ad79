"""Oriented vehicle boxes, shared by the collision check on ground truth and the planners' swept-body check; where
two vehicles' bodies may touch as they follow two paths through a junction; how sharp a turn through a junction is."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hierarchy.types import LanePath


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


def boxes_overlap_pairwise(centres: np.ndarray, headings: np.ndarray, half_size: tuple[float, float],
                           other_centres: np.ndarray, other_headings: np.ndarray,
                           other_half_size: tuple[float, float]) -> np.ndarray:
    """Which of the (n, m) pairs of the n boxes at ``centres`` and the m at ``other_centres`` overlap (the
    separating-axis test of ``boxes_overlap``, on the pairs whose centres are near enough for their boxes to meet)."""
    reach = math.hypot(*half_size) + math.hypot(*other_half_size)
    meets = (other_centres[None, :, 0] - centres[:, None, 0]) ** 2 + (other_centres[None, :, 1] - centres[:, None, 1]) ** 2 \
        <= reach ** 2
    i, j = np.nonzero(meets)
    # in components: numpy's reductions over pairs of coordinates cost more than the arithmetic
    ux, uy = np.cos(headings[i]), np.sin(headings[i])
    ox, oy = np.cos(other_headings[j]), np.sin(other_headings[j])
    dx, dy = other_centres[j, 0] - centres[i, 0], other_centres[j, 1] - centres[i, 1]
    separated = np.zeros(len(i), dtype=bool)
    for ax, ay in ((ux, uy), (-uy, ux), (ox, oy), (-oy, ox)):
        extent = half_size[0] * np.abs(ux * ax + uy * ay) + half_size[1] * np.abs(-uy * ax + ux * ay) \
            + other_half_size[0] * np.abs(ox * ax + oy * ay) + other_half_size[1] * np.abs(-oy * ax + ox * ay)
        separated |= np.abs(dx * ax + dy * ay) > extent
    meets[i[separated], j[separated]] = False
    return meets


def _points_along(path: LanePath, s: np.ndarray) -> np.ndarray:
    """Points (n, 2) at arc lengths ``s`` of ``path``, continued straight beyond either end."""
    x, y, heading = path.pose_at(s)
    beyond = np.minimum(s, 0.0) + np.maximum(s - path.length_m, 0.0)
    return np.stack([x + beyond * np.cos(heading), y + beyond * np.sin(heading)], axis=1)


def bodies_along(path: LanePath, front_s: np.ndarray, length_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Centres and headings of bodies ``length_m`` long with their fronts at ``front_s`` on ``path``, laid as SUMO
    lays a vehicle: along the chord from its rear's place on the path to its front's."""
    front, rear = _points_along(path, front_s), _points_along(path, front_s - length_m)
    chord = front - rear
    return (front + rear) / 2, np.arctan2(chord[:, 1], chord[:, 0])


def where_bodies_meet(ours: LanePath, foe: LanePath, foe_entry_s: float, ego_size_m: tuple[float, float],
                      foe_sizes_m: Sequence[tuple[float, float]], margin_m: float,
                      step_m: float = 0.5) -> tuple[float, float, float, float] | None:
    """Where the ego's body (``ego_size_m``: length, width), following ``ours`` from its start (the stop line), and
    that of a vehicle of any of ``foe_sizes_m`` following ``foe`` into the junction beyond ``foe_entry_s`` may touch,
    with ``margin_m`` around the ego's: the ego's front's first and its rear's last place on ``ours`` while they
    may, and the same of the other vehicle on ``foe``; None when the two stay apart."""
    ego_length, ego_width = ego_size_m
    fronts = np.arange(0.0, ours.length_m + ego_length + 1e-9, step_m)
    centres, headings = bodies_along(ours, fronts, ego_length)
    half = (ego_length / 2 + margin_m, ego_width / 2 + margin_m)
    spans = []
    for length, width in foe_sizes_m:
        foe_fronts = np.arange(foe_entry_s, foe.length_m + length + 1e-9, step_m)
        foe_centres, foe_headings = bodies_along(foe, foe_fronts, length)
        meets = boxes_overlap_pairwise(centres, headings, half, foe_centres, foe_headings, (length / 2, width / 2))
        ego_at, foe_at = np.nonzero(meets)
        if len(ego_at):
            spans.append((fronts[ego_at].min(), fronts[ego_at].max() - ego_length,
                          foe_fronts[foe_at].min(), foe_fronts[foe_at].max() - length))
    if not spans:
        return None
    ego_first, ego_last, foe_first, foe_last = zip(*spans)
    return float(min(ego_first)), float(max(ego_last)), float(min(foe_first)), float(max(foe_last))


def smoothed_centre_line(xy: np.ndarray, spacing_m: float = 1.0, smoothing_m: float = 2.0,
                         vertex_s: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """A polyline (its vertices' arc lengths ``vertex_s`` when known) resampled every ``spacing_m`` and smoothed
    (Gaussian, ``smoothing_m``): arc length, x, y, heading and curvature (1/m); the reference line the trajectory
    planner drives along (``planners.trajectory.frenet``)."""
    from scipy.ndimage import gaussian_filter1d

    xy = np.asarray(xy, dtype=float)
    steps = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))]) if vertex_s is None \
        else vertex_s
    s = np.arange(0.0, float(steps[-1]) + 1e-9, spacing_m)
    sigma = smoothing_m / spacing_m
    x = gaussian_filter1d(np.interp(s, steps, xy[:, 0]), sigma, mode="nearest")
    y = gaussian_filter1d(np.interp(s, steps, xy[:, 1]), sigma, mode="nearest")
    theta = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    return s, x, y, theta, np.gradient(theta) / spacing_m


def turn_curvature_1pm(approach_xy: np.ndarray, through_xy: np.ndarray, exit_xy: np.ndarray,
                       context_m: float = 6.0) -> float:
    """The sharpest curvature (1/m) of a turn through a junction as the trajectory planner smooths it: the most of
    the smoothed centre line (``smoothed_centre_line``) along the junction's lanes (``through_xy``) and the last and
    first ``context_m`` of the lanes before and after; 0 for a connection without junction lanes."""
    through = np.asarray(through_xy, dtype=float)
    if len(through) < 2 or float(np.sum(np.linalg.norm(np.diff(through, axis=0), axis=1))) < 0.5:
        return 0.0
    line = np.concatenate([_end_m(np.asarray(approach_xy, dtype=float)[::-1], context_m)[::-1], through,
                           _end_m(np.asarray(exit_xy, dtype=float), context_m)])
    keep = np.concatenate([[True], np.linalg.norm(np.diff(line, axis=0), axis=1) > 0.05])
    kappa = smoothed_centre_line(line[keep])[4]
    return float(np.max(np.abs(kappa)))


def _end_m(xy: np.ndarray, length_m: float) -> np.ndarray:
    """The first ``length_m`` of a polyline."""
    steps = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    inside = steps < length_m
    last = int(np.count_nonzero(inside))
    if last >= len(xy):
        return xy
    u = (length_m - steps[last - 1]) / max(steps[last] - steps[last - 1], 1e-9)
    return np.vstack([xy[:last], xy[last - 1] + u * (xy[last] - xy[last - 1])])
