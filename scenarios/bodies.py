"""Where a long vehicle's body lies: along the path its front drove.

SUMO reports a vehicle's angle as the chord from its back to its front, but while a vehicle changes lanes with its
back still on the lanes behind it (a lane change begun just past a junction), SUMO puts the back at the start of the
vehicle's lane (``MSVehicle::getBackPosition``), and the angle turns at once to that lane's direction. A 12-m truck
that began a lane change as it came out of a right turn swung its rear 8 m sideways in one step, into the ego
passing on its left (random town 3,046,015, booked at fault). A long vehicle's body is laid instead along the chord
of the path its front drove, from where the front was one length ago: where SUMO's back is on that path (any turn,
any straight lane) the two agree; in a lane change the chord turns with the front's sideways drift, as a real
trailer's does. Laid along the chord only where SUMO's angle departed from it, a truck's box jumped when the chord
took over (random town 3,046,119: 0.3 m sideways into the ego beside it as the truck's front crossed its line).
"""

from __future__ import annotations

import math
from bisect import bisect_left
from dataclasses import dataclass

import traci.constants as tc


@dataclass
class _Trail:
    """The front positions a vehicle drove through, by distance driven."""

    s: list[float]
    x: list[float]
    y: list[float]

    def point_at(self, s: float) -> tuple[float, float]:
        k = max(bisect_left(self.s, s), 1)
        share = (s - self.s[k - 1]) / (self.s[k] - self.s[k - 1])
        return (self.x[k - 1] + share * (self.x[k] - self.x[k - 1]), self.y[k - 1] + share * (self.y[k] - self.y[k - 1]))


class BodyTrails:
    """The trails of the long vehicles around the ego, updated every step from SUMO's context subscription."""

    def __init__(self, min_length_m: float = 7.0, max_step_m: float = 10.0):
        self.min_length_m = min_length_m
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
            trail = self._trails.get(vid)
            step = math.inf if trail is None else math.hypot(x - trail.x[-1], y - trail.y[-1])
            if step > self.max_step_m:
                trail = _Trail([0.0], [x], [y])
            elif step > 0.0:
                trail.s.append(trail.s[-1] + step)
                trail.x.append(x)
                trail.y.append(y)
                keep = max(bisect_left(trail.s, trail.s[-1] - length) - 1, 0)
                if keep:
                    del trail.s[:keep], trail.x[:keep], trail.y[:keep]
            trails[vid] = trail
        self._trails = trails

    def yaw_rad(self, vid: str, length_m: float, sumo_yaw_rad: float) -> float:
        """The vehicle's heading: the chord from where its front was one length ago to where it is; SUMO's angle
        until its front has driven a length in the ego's view."""
        trail = self._trails.get(vid)
        if trail is None or trail.s[-1] - trail.s[0] < length_m:
            return sumo_yaw_rad
        back_x, back_y = trail.point_at(trail.s[-1] - length_m)
        return math.atan2(trail.y[-1] - back_y, trail.x[-1] - back_x)
