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
    rule: str = ""  # the rule that decided the kind and the fault


COLLISION_RULES = {
    "front": "the other vehicle was in the ego's front quadrant",
    "cut_in": "the ego moved sideways into it, its body past its lane's edge or the other inside the lane",
    "hit_from_behind": "hit from behind",
    "hit_from_side": "hit from the side (the other came into the ego's lane, or the ego kept still sideways)",
    "hit_while_standing": "the ego stood still (and inside its lane, unless the other drove across or towards it)",
    "into_standing": "the ego drove into a vehicle that stood still beside or ahead of its centre",
}


@dataclass(frozen=True)
class EgoInLane:
    """Where the ego's box lies in its lane when it collides: for who cut in on whom."""

    d_m: float
    lane_heading_rad: float
    lane_width_m: float
    length_m: float
    width_m: float

    def clearance_m(self, yaw: float) -> tuple[float, float]:
        """Room (left, right) between the box and the lane's edges; negative where it sticks out."""
        turned = math.remainder(yaw - self.lane_heading_rad, math.tau)
        half_extent = 0.5 * self.width_m * abs(math.cos(turned)) + 0.5 * self.length_m * abs(math.sin(turned))
        half_lane = 0.5 * self.lane_width_m
        return half_lane - (self.d_m + half_extent), half_lane + (self.d_m - half_extent)

    def d_of(self, rel_xy: np.ndarray) -> float:
        """Lateral offset from the lane's centre of a point at ``rel_xy`` from the ego."""
        h = self.lane_heading_rad
        return self.d_m - float(rel_xy[0]) * math.sin(h) + float(rel_xy[1]) * math.cos(h)


STANDING_MPS = 0.3


def classify_collision(ego_xy: np.ndarray, ego_yaw: float, ego_lateral_speed_mps: float,
                       other_xy: np.ndarray, ego_in_lane: EgoInLane | None = None, ego_speed_mps: float = math.inf,
                       other_velocity: np.ndarray | None = None) -> tuple[str, bool]:
    """Kind of a collision and whether the ego is at fault.

    The ego is at fault when it hit something in its front quadrant (``front``) - unless it
    stood still (below 0.3 m/s) and the other drove across or towards it (``hit_while_standing``:
    moving faster than 1 m/s, more than 45 degrees off the ego's heading, or closing on the ego's
    centre faster than 1 m/s, as a car turning past a car at its stop line), or moved faster than 1 m/s
    while the standing ego's body kept inside its lane (a truck's tail swinging into it as the truck turned
    past: the ego, still and in its lane, touched nothing; one that sticks into another lane is at fault
    there) - or when it moved
    sideways into the other vehicle (``cut_in``, lateral speed towards it above 0.3 m/s) -
    unless the other was the one coming into the ego's lane: the ego's body kept inside the lane's edge
    on its side and the other's centre lies beyond that edge (a car merging in) or, while the ego keeps to
    its lane (its centre in the lane's middle half), farther out that way than the ego's body (a 12-m truck
    whose box cut across the ego's lane in a turn beside it, random town 114, fsm 3,042,129). A moving ego
    that touches a vehicle standing still (both thresholds 0.3 m/s) ahead of the ego's centre drove into it
    (``into_standing``, at fault: inside a junction a car standing across the ego's path is
    beside it, not in its front quadrant). Otherwise the ego was hit (``hit_from_behind`` or
    ``hit_from_side``).
    """
    rel = np.asarray(other_xy, dtype=float) - np.asarray(ego_xy, dtype=float)
    forward = rel[0] * math.cos(ego_yaw) + rel[1] * math.sin(ego_yaw)
    left = -rel[0] * math.sin(ego_yaw) + rel[1] * math.cos(ego_yaw)
    if forward > abs(left):
        if ego_speed_mps < STANDING_MPS and other_velocity is not None and np.hypot(*other_velocity) > 1.0:
            across = abs(math.remainder(math.atan2(other_velocity[1], other_velocity[0]) - ego_yaw, math.tau))
            towards_ego_mps = -float(np.dot(other_velocity, rel)) / max(float(np.hypot(*rel)), 1e-6)
            inside_its_lane = ego_in_lane is not None and min(ego_in_lane.clearance_m(ego_yaw)) >= 0.0
            if math.pi / 4 < across < 3 * math.pi / 4 or towards_ego_mps > 1.0 or inside_its_lane:
                return "hit_while_standing", False
        return "front", True
    other_stands = other_velocity is not None and np.hypot(*other_velocity) < STANDING_MPS
    if forward > 0.0 and other_stands and ego_speed_mps >= STANDING_MPS:
        return "into_standing", True
    towards = ego_lateral_speed_mps * math.copysign(1.0, left) > 0.3
    if towards and not (ego_in_lane is not None and _other_came_into_the_lane(ego_in_lane, ego_yaw, rel, left > 0)):
        return "cut_in", True
    return ("hit_from_behind", False) if forward < -abs(left) else ("hit_from_side", False)


def _other_came_into_the_lane(ego: EgoInLane, ego_yaw: float, rel: np.ndarray, on_left: bool) -> bool:
    clearance = ego.clearance_m(ego_yaw)[0 if on_left else 1]
    half_lane = 0.5 * ego.lane_width_m
    # keeping to its lane (its centre in the lane's middle half), the ego's body is the line; changing lanes, the edge
    edge = half_lane - clearance if abs(ego.d_m) <= 0.5 * half_lane else half_lane
    other_d = ego.d_of(rel) if on_left else -ego.d_of(rel)
    return clearance >= 0.0 and other_d > edge
