"""Where a long vehicle's body lies: along the path its front drove, where SUMO's angle says otherwise.

SUMO reports a vehicle's angle as the chord from its back to its front. While a vehicle changes lanes with its
back still on the lanes behind it (a lane change begun just past a junction), SUMO puts the back at the start of
the vehicle's lane instead (``MSVehicle::getBackPosition``), and the angle turns at once to that lane's direction.
A 12-m truck that began a lane change as it came out of a right turn swung its rear 8 m sideways in one step, into
the ego passing on its left (random town 3,046,015, booked at fault). The front positions each long vehicle drove
through tell where its back really is; SUMO's angle stands wherever it agrees with them, and wherever the front
is a length into its lane. Laid along that chord always, tried, trucks that SUMO moves sideways at walking pace to
pass the ego standing in its lane (a lane change over a few metres) swept their bodies through it: the sensor-fault
regression's highway episodes (seeds 3 and 4) ended hit from behind. Where the chord takes over from an angle SUMO
had turned for a lane change, the box can still jump (random town 3,046,119: 0.3 m, as a truck's front crossed its
line beside the standing ego).
"""

from __future__ import annotations

import math
from bisect import bisect_left
from dataclasses import dataclass

import numpy as np
import traci.constants as tc


@dataclass
class _Trail:
    """The front positions a vehicle drove through, by distance driven (the first entry's is 0)."""

    s: list[float]
    x: list[float]
    y: list[float]
    edge: str
    length_m: float
    edge_entered_s: float = 0.0

    def point_at(self, s: float) -> tuple[float, float]:
        k = max(bisect_left(self.s, s), 1)
        share = (s - self.s[k - 1]) / (self.s[k] - self.s[k - 1])
        return (self.x[k - 1] + share * (self.x[k] - self.x[k - 1]), self.y[k - 1] + share * (self.y[k] - self.y[k - 1]))


class BodyTrails:
    """The trails of the long vehicles around the ego, updated every step from SUMO's context subscription."""

    def __init__(self, min_length_m: float = 7.0, tolerance_rad: float = 0.05, max_step_m: float = 10.0):
        self.min_length_m = min_length_m
        self.tolerance_rad = tolerance_rad  # SUMO's angle within this of the trail's chord is SUMO's, kept
        self.max_step_m = max_step_m  # a front that moves further in one step was teleported: its trail starts again
        self._trails: dict[str, _Trail] = {}

    def update(self, context: dict) -> None:
        """Add each long vehicle's front position; forget the vehicles that left the context."""
        trails = {}
        for vid, values in context.items():
            length = values[tc.VAR_LENGTH]
            if length < self.min_length_m:
                continue
            x, y = values[tc.VAR_POSITION]
            edge = values[tc.VAR_LANE_ID].rsplit("_", 1)[0]
            trail = self._trails.get(vid)
            step = math.inf if trail is None else math.hypot(x - trail.x[-1], y - trail.y[-1])
            if step > self.max_step_m:
                trail = _Trail([0.0], [x], [y], edge, length)
            elif step > 0.0:
                trail.s.append(trail.s[-1] + step)
                trail.x.append(x)
                trail.y.append(y)
                keep = max(bisect_left(trail.s, trail.s[-1] - length) - 1, 0)
                if keep:
                    del trail.s[:keep], trail.x[:keep], trail.y[:keep]
            if edge != trail.edge:
                trail.edge, trail.edge_entered_s = edge, trail.s[-1]
            trails[vid] = trail
        self._trails = trails

    def correct_yaws(self, ids: tuple[str, ...], yaws: np.ndarray) -> None:
        """Replace in place the angle in ``yaws`` (SUMO's, in ``ids`` order) of each vehicle with a trail by its
        ``yaw_rad``; the ground truth's read calls it every step, so the other vehicles cost only a lookup."""
        trails = self._trails
        for k, vid in enumerate(ids):
            if vid in trails:
                yaws[k] = self.yaw_rad(vid, float(yaws[k]))

    def yaw_rad(self, vid: str, sumo_yaw_rad: float) -> float:
        """The vehicle's heading: for a long vehicle, the chord from where its back is to its front while SUMO's back
        is not on the path (its front less than a length into its lane); SUMO's angle otherwise."""
        trail = self._trails.get(vid)
        if trail is None:
            return sumo_yaw_rad
        length_m = trail.length_m
        if trail.s[-1] - trail.edge_entered_s >= length_m or trail.s[-1] - trail.s[0] < length_m:
            return sumo_yaw_rad
        back_x, back_y = trail.point_at(trail.s[-1] - length_m)
        chord = math.atan2(trail.y[-1] - back_y, trail.x[-1] - back_x)
        return sumo_yaw_rad if abs(math.remainder(chord - sumo_yaw_rad, 2.0 * math.pi)) <= self.tolerance_rad else chord
