"""Right of way at a junction, on tracked vehicles: whether the ego must wait at the stop line.

The net says which lanes the ego's connection yields to (``JunctionAhead``); the tracks say
who is on them. The ego goes only when every vehicle on a lane it yields to arrives at the
junction at least ``margin_s`` after the ego would have cleared it (from where it is, at
``start_accel_mps2``), no such vehicle is inside the junction on a crossing path, and the
exit lane has room for the ego beyond the junction. Vehicles standing on a foe lane short of
the junction (at a red light) do not count. Wherever its link has priority, only the exit's
room is checked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hierarchy.types import JunctionAhead, LanePath, Track
from hierarchy.validation import require_finite


@dataclass(frozen=True)
class GapAcceptance:
    margin_s: float = 1.0
    start_accel_mps2: float = 1.5
    lane_match_m: float = 2.5
    heading_match_rad: float = 0.8
    lookahead_m: float = 150.0
    moving_mps: float = 0.5
    exit_room_m: float = 2.0

    def __post_init__(self) -> None:
        require_finite(self)


def time_to_cover_s(distance_m: float, speed_mps: float, accel_mps2: float) -> float:
    """Time to drive ``distance_m`` from ``speed_mps`` accelerating at ``accel_mps2``."""
    distance_m = max(distance_m, 0.0)
    return (-speed_mps + math.sqrt(speed_mps ** 2 + 2.0 * accel_mps2 * distance_m)) / accel_mps2


def _on_path(track: Track, path: LanePath, config: GapAcceptance) -> tuple[bool, float]:
    """Whether the track drives along ``path`` (close to its centre line, heading its way), and its arc length."""
    s, _ = path.project(track.mean[None, :2])
    x, y, heading = (float(v[0]) for v in path.pose_at(s))
    if math.hypot(track.mean[0] - x, track.mean[1] - y) > config.lane_match_m:  # beyond either end too
        return False, 0.0
    if track.speed_mps > config.moving_mps:
        off = math.remainder(math.atan2(track.mean[3], track.mean[2]) - heading, math.tau)
        if abs(off) > config.heading_match_rad:
            return False, 0.0
    return True, float(s[0])


def arrival_time_s(track: Track, approach: LanePath, config: GapAcceptance) -> float | None:
    """When a track on a foe's approach reaches the junction (None: not on it, too far, or standing)."""
    if track.speed_mps <= config.moving_mps:
        return None
    on, s = _on_path(track, approach, config)
    to_go = approach.length_m - s
    return to_go / track.speed_mps if on and to_go <= config.lookahead_m else None


def _closing_in(track: Track, ego_xy: np.ndarray) -> bool:
    """Whether the track moves towards the ego (one that has passed the ego's path moves away from it)."""
    return float(np.dot(track.mean[2:4], np.asarray(ego_xy) - track.mean[:2])) > 0.0


def reason_to_wait(junction: JunctionAhead, tracks: tuple[Track, ...], ego_speed_mps: float, ego_length_m: float,
                   config: GapAcceptance = GapAcceptance(), ego_xy: np.ndarray | None = None) -> str | None:
    """Why the ego must wait at the junction's stop line now ('foe_approaching', 'foe_in_junction',
    'exit_blocked'), or None when it may go. With ``ego_xy``, a foe inside the junction that moves away from the
    ego has passed its path and no longer counts."""
    if junction.exit_lane is not None:
        for track in (t for t in tracks if t.speed_mps <= config.moving_mps):
            on, s = _on_path(track, junction.exit_lane, config)
            if on and s < ego_length_m + config.exit_room_m + track.length_m:
                return "exit_blocked"
    if not junction.gives_way:
        return None
    clear_s = time_to_cover_s(junction.distance_m + junction.crossing_m + ego_length_m, ego_speed_mps,
                              config.start_accel_mps2)
    for track in tracks:
        if track.speed_mps > config.moving_mps and (ego_xy is None or _closing_in(track, ego_xy)) \
                and any(_on_path(track, crossing, config)[0] for crossing in junction.foe_crossings):
            return "foe_in_junction"
        arrivals = [a for a in (arrival_time_s(track, p, config) for p in junction.foe_approaches) if a is not None]
        if arrivals and min(arrivals) < clear_s + config.margin_s:
            return "foe_approaching"
    return None

