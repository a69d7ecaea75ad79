"""Shared data types of the stack: frozen dataclasses in SI units (m, s, rad, m/s).

Every layer speaks in these types; none of them carries a SUMO id except
``GroundTruth``, which only the world, the perception layer's sensor model and the
metrics may read.
"""

from __future__ import annotations

import bisect
import enum
import functools
import math
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, field, fields

import numpy as np


class Maneuver(enum.IntEnum):
    """A tactical decision; the value is the Discrete action index."""

    KEEP_LANE = 0
    CHANGE_LEFT = 1
    CHANGE_RIGHT = 2

    @property
    def lane_offset(self) -> int:
        """Target lane relative to the current one (SUMO counts lanes from the right)."""
        return _LANE_OFFSET[self]

    @classmethod
    def toward(cls, lane_offset: int) -> Maneuver:
        """The maneuver that moves towards a lane ``lane_offset`` lanes to the left (negative: right; 0: keep)."""
        if lane_offset == 0:
            return cls.KEEP_LANE
        return cls.CHANGE_LEFT if lane_offset > 0 else cls.CHANGE_RIGHT


_LANE_OFFSET = {Maneuver.KEEP_LANE: 0, Maneuver.CHANGE_LEFT: 1, Maneuver.CHANGE_RIGHT: -1}


@dataclass(frozen=True)
class EgoState:
    """The ego's pose and motion at its centre of gravity; lane and Frenet from its lane path."""

    x: float
    y: float
    yaw: float
    speed_mps: float
    accel_mps2: float = 0.0
    steer_rad: float = 0.0
    lane_id: str = ""
    lane_index: int = 0
    s: float = 0.0
    d: float = 0.0


@dataclass(frozen=True)
class GroundTruth:
    """SUMO's exact state of the vehicles around the ego (not the ego); arrays of equal length.

    ``xy`` is the centre of each vehicle's box (SUMO reports the front bumper); the ego's
    pose is where the sensors are mounted.
    """

    t: float
    ids: tuple[str, ...]
    xy: np.ndarray
    yaw: np.ndarray
    speed_mps: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    lane_ids: tuple[str, ...]
    ego_xy: np.ndarray = field(default_factory=lambda: np.zeros(2))
    ego_yaw: float = 0.0
    indicators: np.ndarray | None = None  # each vehicle's turn signal: LEFT, RIGHT or 0 (None: all 0)
    # where vehicles left the simulation (arrived, or teleported) lately: a real car does not vanish there, so the
    # sensor model must not expect to see it again (``perception.pipeline``)
    vanished_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def turn_signals(self) -> np.ndarray:
        """Each vehicle's turn signal (LEFT, RIGHT, 0), all 0 where the source gives none."""
        return np.zeros(len(self.ids), dtype=int) if self.indicators is None else self.indicators


LEFT, RIGHT = 1, -1  # a turn signal's side (0: none)


@dataclass(frozen=True)
class Track:
    """A tracked object: state mean [x, y, vx, vy] and covariance, lane and Frenet in the ego's lane frame.

    ``lane_index`` is the SUMO lane index on the ego's edge the track is assigned to;
    ``s`` and ``d`` are measured along the ego's current lane path (``s`` relative to
    the ego, positive ahead; ``d`` positive to the left of the ego's lane centre).
    """

    track_id: int
    mean: np.ndarray
    covariance: np.ndarray
    length_m: float = 4.5
    width_m: float = 1.8
    lane_index: int | None = None
    s: float = 0.0
    d: float = 0.0
    age_s: float = 0.0
    last_update_s: float = 0.0
    heading_rad: float = math.nan  # the way it last moved (faster than a walk); nan: never seen moving
    indicator: int = 0  # the turn signal it shows (LEFT, RIGHT, 0: none) ...
    indicator_on_s: float = 0.0  # ... and for how long without a break
    turn_rate_radps: float = 0.0  # how fast it turns, left positive, as its filter sees it (0: a constant-velocity one)

    @property
    def position(self) -> np.ndarray:
        return self.mean[:2]

    @property
    def velocity(self) -> np.ndarray:
        return self.mean[2:4]

    @property
    def speed_mps(self) -> float:
        return float(np.hypot(self.mean[2], self.mean[3]))

    @classmethod
    def of_fields(cls, **values: object) -> Track:
        """A track of these fields and the defaults for the rest, without the frozen ``__init__``'s per-field work
        (the tracker hands on every confirmed track every tick); the caller gives each field its declared type."""
        track = object.__new__(cls)
        track.__dict__.update(_TRACK_DEFAULTS, **values)
        return track

    def placed(self, lane_index: int | None, s: float, d: float) -> Track:
        """This track with its lane and Frenet coordinates in the ego's lane frame (``dataclasses.replace``'s
        result without its per-field work: every track is placed every tick)."""
        track = object.__new__(Track)
        track.__dict__.update(self.__dict__, lane_index=lane_index, s=s, d=d)
        return track

    @property
    def position_sigma_m(self) -> float:
        """Standard deviation of the position along its most uncertain axis (m)."""
        return float(math.sqrt(max(np.linalg.eigvalsh(self.covariance[:2, :2])[-1], 0.0)))


_TRACK_DEFAULTS = {f.name: f.default for f in fields(Track) if f.default is not MISSING}


def wrap_angle(angle_rad: np.ndarray) -> np.ndarray:
    """Angles wrapped into [-pi, pi)."""
    return np.remainder(angle_rad + np.pi, 2.0 * np.pi) - np.pi


@dataclass(frozen=True)
class FieldOfView:
    """A sensor cone relative to the ego's heading."""

    name: str
    mount_yaw_rad: float
    half_angle_rad: float
    range_m: float


@dataclass(frozen=True)
class SensorCoverage:
    """Where the ego's sensors can see: their cones, and whether a nearer object hides what lies wholly behind it.

    The sensor model detects by it; the decision layers use it to tell a stretch of road seen empty from one
    they cannot see (positions in the net's frame, the sensors at the ego's pose)."""

    fields_of_view: tuple[FieldOfView, ...]
    occlusion: bool = True

    def in_cones(self, xy: np.ndarray, ego_xy: np.ndarray, ego_yaw: float, range_factor: float = 1.0,
                 angle_margin_rad: float = 0.0) -> np.ndarray:
        """Mask of the (n, 2) points inside some cone, the cones shrunk by a range factor and an angle margin."""
        mount, half_angle, range_m = self._cones
        rel = xy - ego_xy
        distance = np.hypot(rel[:, 0], rel[:, 1])
        bearing = np.arctan2(rel[:, 1], rel[:, 0]) - ego_yaw
        off_axis = np.abs(wrap_angle(bearing[:, None] - mount))
        return np.any((distance[:, None] <= range_factor * range_m) & (off_axis <= half_angle - angle_margin_rad), axis=1)

    @functools.cached_property
    def _cones(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The cones' mounting yaws, half angles and ranges, as arrays (one row of tests per cone)."""
        return tuple(np.array([getattr(f, name) for f in self.fields_of_view])
                     for name in ("mount_yaw_rad", "half_angle_rad", "range_m"))

    def hidden(self, xy: np.ndarray, width_m: np.ndarray, ego_xy: np.ndarray, ego_yaw: float, occluder_xy: np.ndarray,
               occluder_width_m: np.ndarray) -> np.ndarray:
        """Mask of the objects at ``xy`` whose whole angular extent a nearer occluder covers (none without
        occlusion). An object does not hide itself."""
        if not self.occlusion or not len(xy) or not len(occluder_xy):
            return np.zeros(len(xy), dtype=bool)
        bearing, distance, half_width = _angular_extent(xy - ego_xy, width_m, ego_yaw)
        o_bearing, o_distance, o_half_width = _angular_extent(occluder_xy - ego_xy, occluder_width_m, ego_yaw)
        # bearings taken relative to each object's own
        centred = wrap_angle(o_bearing[None, :] - bearing[:, None])
        covers = (centred - o_half_width[None, :] <= -half_width[:, None]) & \
                 (centred + o_half_width[None, :] >= half_width[:, None]) & (o_distance[None, :] < distance[:, None])
        return np.any(covers, axis=1)


def _angular_extent(rel: np.ndarray, width_m: np.ndarray, ego_yaw: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Bearing off the ego's heading, distance and angular half-width (widths and distances below 1 m count as 1 m)."""
    distance = np.hypot(rel[:, 0], rel[:, 1])
    half_width = np.arctan2(0.5 * np.maximum(width_m, 1.0), np.maximum(distance, 1.0))
    return np.arctan2(rel[:, 1], rel[:, 0]) - ego_yaw, distance, half_width


SCALAR_PROJECTION_SEGMENTS = 40  # up to this many segments, one point is projected in plain floats


@dataclass(frozen=True)
class _Segments:
    """A polyline's segments, computed once per path: start points, vectors, squared lengths, lengths, headings."""

    start: np.ndarray
    vector: np.ndarray
    length2: np.ndarray
    length: np.ndarray
    heading: np.ndarray
    x: np.ndarray  # the vertices' coordinates, each contiguous (for np.interp)
    y: np.ndarray
    rows: tuple[tuple[float, float, float, float, float], ...]  # (start x, y, vector x, y, squared length) as floats
    # as plain floats, for one point at a time: the vertices' arc lengths, coordinates, the segments' lengths, headings
    s_list: list[float]
    x_list: list[float]
    y_list: list[float]
    length_list: list[float]
    heading_list: list[float]

    @classmethod
    def of(cls, xy: np.ndarray, s: np.ndarray) -> _Segments:
        start, vector = xy[:-1], xy[1:] - xy[:-1]
        length2 = np.maximum(np.einsum("ij,ij->i", vector, vector), 1e-12)
        rows = tuple(zip(*start.T.tolist(), *vector.T.tolist(), length2.tolist()))
        length, heading = np.sqrt(length2), np.arctan2(vector[:, 1], vector[:, 0])
        return cls(start, vector, length2, length, heading, np.ascontiguousarray(xy[:, 0]),
                   np.ascontiguousarray(xy[:, 1]), rows, s.tolist(), xy[:, 0].tolist(), xy[:, 1].tolist(),
                   length.tolist(), heading.tolist())

    def project_point(self, px: float, py: float) -> tuple[int, float, float, float]:
        """The nearest segment to one point, the point's fraction along it, its squared distance and the cross
        product that gives its side: ``LanePath.project``'s arithmetic in plain floats (numpy's calls cost more
        than the few segments' sums)."""
        best, best_u, best_dist2, best_cross = 0, 0.0, math.inf, 0.0
        for k, (sx, sy, vx, vy, length2) in enumerate(self.rows):
            rx, ry = px - sx, py - sy
            u = min(max((rx * vx + ry * vy) / length2, 0.0), 1.0)
            ex, ey = px - (sx + u * vx), py - (sy + u * vy)
            dist2 = ex * ex + ey * ey
            if dist2 < best_dist2:
                best, best_u, best_dist2, best_cross = k, u, dist2, vx * ry - vy * rx
        return best, best_u, best_dist2, best_cross


@dataclass(frozen=True)
class LanePath:
    """Centre line of one lane followed along the route (through junctions), as a polyline.

    ``lane_id`` is the lane the path was built for, ``lane_ids`` every lane it runs
    through; ``s`` is the arc length of each vertex; ``ego_s`` and ``ego_d`` are the ego's
    Frenet coordinates on it.
    """

    lane_id: str
    lane_ids: tuple[str, ...]
    xy: np.ndarray
    s: np.ndarray
    width_m: float
    speed_limit_mps: float
    lane_index: int
    ego_s: float = 0.0
    ego_d: float = 0.0
    dead_end: bool = False  # the lane stops where the path does, with no way on (an acceleration lane, a lane drop)
    segments: _Segments | None = field(default=None, repr=False, compare=False)  # filled on first use; copies made
    # with ``dataclasses.replace`` afterwards share it

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    def _segment_geometry(self) -> _Segments:
        if self.segments is None:
            object.__setattr__(self, "segments", _Segments.of(self.xy, self.s))
        return self.segments

    @classmethod
    def of_polyline(cls, lane_id: str, xy: np.ndarray, width_m: float, speed_limit_mps: float,
                    lane_index: int = 0) -> LanePath:
        """The path along one lane's centre line."""
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
        return cls(lane_id, (lane_id,), xy, s, width_m, speed_limit_mps, lane_index)

    def segment_headings(self) -> np.ndarray:
        """Heading of each polyline segment (rad)."""
        return self._segment_geometry().heading

    def with_ego(self, ego_s: float, ego_d: float) -> LanePath:
        """This path with the ego at (``ego_s``, ``ego_d``): ``dataclasses.replace`` without its checks, sharing
        the arrays and the segment geometry (the world builds three of these every step)."""
        copy = object.__new__(LanePath)
        copy.__dict__.update(self.__dict__, ego_s=ego_s, ego_d=ego_d)
        return copy

    def project_point(self, x: float, y: float) -> tuple[float, float]:
        """Frenet (s, d) of one point, as floats."""
        segments = self._segment_geometry()
        if len(segments.rows) > SCALAR_PROJECTION_SEGMENTS:
            s, d = self.project(np.array([[x, y]]))
            return float(s[0]), float(d[0])
        best, u, dist2, cross = segments.project_point(x, y)
        sign = 1.0 if cross > 0 else -1.0 if cross < 0 else 0.0
        return segments.s_list[best] + u * segments.length_list[best], sign * math.sqrt(dist2)

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Frenet (s, d) of points of shape (n, 2); d is positive to the left of the path."""
        points = np.atleast_2d(points)
        segments = self._segment_geometry()
        if len(points) == 1 and len(segments.rows) <= SCALAR_PROJECTION_SEGMENTS:
            s, d = self.project_point(float(points[0, 0]), float(points[0, 1]))
            return np.array([s]), np.array([d])
        start, seg = segments.start, segments.vector
        rel = points[:, None, :] - start[None, :, :]
        u = np.minimum(np.maximum(np.einsum("nij,ij->ni", rel, seg) / segments.length2, 0.0), 1.0)
        foot = start[None] + u[..., None] * seg[None]
        dist2 = np.sum((points[:, None, :] - foot) ** 2, axis=2)
        best = np.argmin(dist2, axis=1)
        rows = np.arange(len(points))
        seg_best = seg[best]
        rel_best = rel[rows, best]
        s = self.s[best] + u[rows, best] * segments.length[best]
        cross = seg_best[:, 0] * rel_best[:, 1] - seg_best[:, 1] * rel_best[:, 0]
        d = np.sign(cross) * np.sqrt(dist2[rows, best])
        return s, d

    def first_crossing(self, other: LanePath) -> tuple[float, float, float] | None:
        """Where this path first crosses ``other``: arc length on each and the angle between them (rad), or None."""
        a0, a1 = self.xy[:-1], self.xy[1:]
        b0, b1 = other.xy[:-1], other.xy[1:]
        da, db = a1 - a0, b1 - b0
        denom = da[:, None, 0] * db[None, :, 1] - da[:, None, 1] * db[None, :, 0]
        rel = b0[None, :, :] - a0[:, None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = (rel[..., 0] * db[None, :, 1] - rel[..., 1] * db[None, :, 0]) / denom
            v = (rel[..., 0] * da[:, None, 1] - rel[..., 1] * da[:, None, 0]) / denom
        hits = np.argwhere((np.abs(denom) > 1e-12) & (u >= 0) & (u <= 1) & (v >= 0) & (v <= 1))
        if not len(hits):
            return None
        i, j = min(hits, key=lambda h: self.s[h[0]] + u[h[0], h[1]])
        sa = float(self.s[i] + u[i, j] * (self.s[i + 1] - self.s[i]))
        sb = float(other.s[j] + v[i, j] * (other.s[j + 1] - other.s[j]))
        angle = abs(math.remainder(math.atan2(da[i, 1], da[i, 0]) - math.atan2(db[j, 1], db[j, 0]), math.tau))
        return sa, sb, min(angle, math.pi - angle)

    def pose_at(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position (x, y) and heading of the path at arc lengths ``s`` (clamped to the path)."""
        segments = self._segment_geometry()
        if isinstance(s, (float, int)) and math.isfinite(s):
            return self._pose_at_scalar(segments, float(s))
        s = np.minimum(np.maximum(np.asarray(s, dtype=float), 0.0), self.s[-1])
        x = np.interp(s, self.s, segments.x)
        y = np.interp(s, self.s, segments.y)
        seg = np.minimum(np.maximum(np.searchsorted(self.s, s, side="right") - 1, 0), len(self.s) - 2)
        return x, y, segments.heading[seg]

    @staticmethod
    def _pose_at_scalar(segments: _Segments, s: float) -> tuple[float, float, float]:
        """``pose_at`` of one arc length in plain floats, bit for bit ``np.interp``'s arithmetic."""
        arc, xs, ys = segments.s_list, segments.x_list, segments.y_list
        s = min(max(s, 0.0), arc[-1])
        j = bisect.bisect_right(arc, s) - 1
        heading = segments.heading_list[min(max(j, 0), len(arc) - 2)]
        if j >= len(arc) - 1 or arc[j] == s:
            return xs[j], ys[j], heading
        slope_x = (xs[j + 1] - xs[j]) / (arc[j + 1] - arc[j])
        slope_y = (ys[j + 1] - ys[j]) / (arc[j + 1] - arc[j])
        return slope_x * (s - arc[j]) + xs[j], slope_y * (s - arc[j]) + ys[j], heading


@dataclass(frozen=True)
class LaneGeometry:
    """The lanes around the ego: its own lane path and those of its neighbours, keyed by offset."""

    lane_index: int
    lane_count: int
    paths: Mapping[int, LanePath]

    @property
    def ego_lane(self) -> LanePath:
        return self.paths[0]

    def has_lane(self, offset: int) -> bool:
        return offset in self.paths


YIELD_LINK_STATES = "gmo=swZ"  # SUMO link states that give way: green without priority, minor road, blinking
# off, right before left (=), stop sign, all-way stop (w), zipper
ALL_WAY_STOP = "w"  # every car stops at its line, then they go by order of arrival


@dataclass(frozen=True, eq=False)
class FoePath:
    """A way other traffic takes into and through the junction that meets the ego's connection.

    ``path`` runs along the foe's approach lane (``entry_s`` long) and on through the junction;
    the two centre lines meet at ``conflict_s`` on it and ``ego_conflict_s`` beyond the ego's stop line, at
    ``angle_rad`` (pi/2 square across; a merge where the paths join without crossing has 0; nan where the centre
    lines stay apart and only the bodies may touch, the two then where they first may).
    ``contact``: where the bodies may touch, the ego's and that of any vehicle type of the traffic, each laid along
    its path as SUMO lays it (``hierarchy.geometry.where_bodies_meet``): the ego's front's first and rear's last
    place past its line, and the other's front's first and rear's last on ``path``; None where not known.
    ``yields_to_it``: the ego's connection gives way to this one, or only the bodies may touch (the net has no
    rule between the two: the ego yields wherever its link gives way); else only a foe already inside the junction
    counts. ``indicators_away``: the turn signals with which a car on the
    foe's approach lane takes another of its connections, one that does not meet the ego's, and
    cannot mean a lane change (no lane for cars lies on that side).
    """

    path: LanePath
    entry_s: float
    conflict_s: float
    ego_conflict_s: float
    angle_rad: float
    yields_to_it: bool = True
    link: tuple[str, str] = ("", "")  # (approach lane, first internal lane): the key of its signal state
    indicators_away: frozenset[int] = frozenset()
    contact: tuple[float, float, float, float] | None = None


@dataclass(frozen=True)
class JunctionAhead:
    """The junction at the end of the ego's lane, from the net and its signal (map and V2I data, not sensed).

    ``crossing_m`` is the length of the ego's connection through it (turning by ``turn_rad``), ``foes`` the other
    connections that meet it (``foe_link_states``: their signal states, SUMO's link letters),
    ``exit_lane`` the lane the ego leaves it by, ``foe_lane_ids`` every lane (approach or
    internal) of a connection the ego's gives way to. A turn that crosses oncoming traffic may
    wait inside the junction, ``wait_at_m`` past the stop line at the end of internal lane
    ``wait_lane`` (SUMO's internal junction); there ``distance_m`` is negative. ``ways_apart``: the other
    connections through it that meet the ego's nowhere, each from its approach lane on along its exit lane, so a
    car on one can be predicted along it rather than straight on.
    """

    distance_m: float
    link_state: str
    crossing_m: float
    foes: tuple[FoePath, ...] = ()
    exit_lane: LanePath | None = None
    foe_lane_ids: frozenset[str] = frozenset()
    turn_rad: float = 0.0
    wait_at_m: float = 0.0
    wait_lane: str = ""
    foe_link_states: tuple[str, ...] = ()
    area_xy: np.ndarray | None = None  # the junction's outline, (n, 2)
    phase_over: bool = False  # inside, waiting: the ego's own green has ended; it clears the junction first
    ways_apart: tuple[LanePath, ...] = ()

    @property
    def gives_way(self) -> bool:
        return self.link_state in YIELD_LINK_STATES


@dataclass(frozen=True)
class GiveWay:
    """The ego waits at a junction: why, and where it stops (m ahead of its front); ``in_the_way``: for something in
    its path, which it stops short of however hard it must brake (not a line it may pass when it cannot stop)."""

    reason: str
    stop_m: float
    in_the_way: bool = False


@dataclass(frozen=True)
class RouteContext:
    """What the route asks of the ego: lane choice, the goal, a stop line at a red or amber signal ahead, and the
    junction at the end of its lane. ``distance_to_stop_m`` is a line the ego stops at when it can; where it cannot
    (an amber light too close) it drives on. ``distance_to_obstacle_m`` is something in its way inside the junction,
    which it stops short of however hard it must brake (the supervisor sets both, from its give-way)."""

    edges: tuple[str, ...]
    required_lane_offset: int = 0
    distance_to_mandatory_change_m: float = float("inf")
    distance_to_goal_m: float = float("inf")
    distance_to_stop_m: float = float("inf")
    junction: JunctionAhead | None = None
    distance_to_obstacle_m: float = float("inf")


@dataclass(frozen=True)
class Route:
    """A route through the net: edge ids and total length."""

    edges: tuple[str, ...]
    length_m: float


@dataclass(frozen=True)
class Neighbour:
    """A track ahead of or behind the ego in some lane: bumper-to-bumper gap and how fast it shrinks."""

    track: Track
    gap_m: float
    closing_speed_mps: float


@dataclass(frozen=True)
class WorldModel:
    """Everything a decision layer may see at one tick: the ego, tracks, lanes, route."""

    t: float
    ego: EgoState
    tracks: tuple[Track, ...]
    lanes: LaneGeometry
    route: RouteContext
    perception_degraded: bool = False
    ego_length_m: float = 4.7
    actuator_fault: str | None = None  # 'steering' or 'braking' once the actuator monitor has declared one
    ego_width_m: float = 1.85
    sensor_coverage: SensorCoverage | None = None  # where the sensors can see (None: a perception that sees all)
    perception_established: bool = True  # False until the tracks can tell an empty road from an unseen one
    _neighbours: dict = field(default_factory=dict, init=False, repr=False, compare=False)  # by the call's arguments;
    # a copy made with ``dataclasses.replace`` starts with an empty one

    def lane_left_m(self, offset: int = 0) -> float:
        """How far the lane ``offset`` lanes to the left runs on ahead of the ego along the route (m)."""
        path = self.lanes.paths[offset]
        return path.length_m - path.ego_s

    def lane_ends_before_goal(self, offset: int = 0) -> bool:
        """Whether the lane ``offset`` ends before the route's goal (an acceleration lane, a lane drop, or a lane
        that turns off the route)."""
        return self.lane_left_m(offset) + 1.0 < self.route.distance_to_goal_m

    def lane_is_dropped(self, offset: int = 0) -> bool:
        """Whether the lane ``offset`` stops ahead with no way on, so that cars in it must change out of it
        (an acceleration lane, a lane drop; not a lane that turns off the route)."""
        return self.lanes.paths[offset].dead_end and self.lane_ends_before_goal(offset)

    def ego_lateral_speed_mps(self) -> float:
        """How fast the ego moves across its lane (positive to the left), by its heading against the lane's."""
        lane = self.lanes.ego_lane
        return self.ego.speed_mps * math.sin(self.ego.yaw - float(lane.pose_at(lane.ego_s)[2]))

    def leader_in_path(self, margin_m: float = 0.3, toward_d: float | None = None) -> Neighbour | None:
        """The nearest track ahead on the ego's road whose body, with ``margin_m`` beside each, overlaps the ego's
        width, whatever lane either is assigned to: straddling a lane line (a change begun or given up) the ego's
        body is in both lanes, and a car lying at an angle to the lane (stopped halfway through a change) reaches
        across it with an end. With ``toward_d`` (the lateral offset in the ego's lane the ego is steering to), the
        width it sweeps on its way there: a car centred in the lane beyond the target reaches into it with its body
        (random town 3,054,105: a truck stopping halfway through a change away from the ego's target lane, its centre
        in the lane beyond, its rear in the target, was no leader until the ego's own body reached it)."""
        in_path = self.leaders_in_path(margin_m, toward_d)
        return in_path[0] if in_path else None

    def leaders_in_path(self, margin_m: float = 0.3, toward_d: float | None = None, lane_offset: int = 0,
                        beyond_slower_than_mps: float = 2.0) -> tuple[Neighbour, ...]:
        """``leader_in_path`` and, beyond it, nearest first, every other track in the ego's way so found that stands
        or creeps (slower than ``beyond_slower_than_mps``) and is assigned to a lane other than the lane
        ``lane_offset``: a body reaching in from beside, which the leader may slip past on its own way while the ego
        cannot (round 21's fault soak, dqn 3,061,060 on town 211: a 12-m truck standing across the ego's connection
        inside a junction, its centre in the lane beside, hid behind a car that turned off past it, and was braked
        for 9.4 m short). One in that lane beyond the leader, or one moving, is the leader's to stop for; beyond the
        leader the ego's body is taken where it steers to (``toward_d``), not where it is."""
        key = ("in_path", margin_m, toward_d, lane_offset, beyond_slower_than_mps)
        if key not in self._neighbours:
            ego_d = self.ego.d
            target_d = ego_d if toward_d is None else toward_d
            low, high = min(ego_d, target_d), max(ego_d, target_d)
            half_ego = 0.5 * self.ego_width_m + margin_m
            in_path = sorted((track for track in self.tracks if track.lane_index is not None and track.s >= 0.0
                              and self._overlaps_way(track, low, high, half_ego)), key=lambda track: track.s)
            lane = self.lanes.lane_index + lane_offset
            # beyond the leader the ego will be where it steers to: a car creeping to an all-way stop's line 72 m
            # ahead, 3 m beside the ego's lane centre, reached the 0.7 m the ego was off it, centring
            self._neighbours[key] = tuple(self._ahead(track) for k, track in enumerate(in_path)
                                          if k == 0 or (track.lane_index != lane
                                                        and track.speed_mps < beyond_slower_than_mps
                                                        and self._overlaps_way(track, target_d, target_d, half_ego)))
        return self._neighbours[key]

    def _overlaps_way(self, track: Track, low_d: float, high_d: float, half_ego_m: float) -> bool:
        """Whether ``track``'s body reaches within ``half_ego_m`` of the ego centre's way from ``low_d`` to
        ``high_d``."""
        aside_m = max(low_d - track.d, track.d - high_d, 0.0)  # its centre beside the ego centre's way
        return aside_m < half_ego_m + self._half_breadth_m(track, aside_m)

    def _half_breadth_m(self, track: Track, aside_m: float) -> float:
        """Half the breadth across the ego's lane of the track's body, lying along its heading (along the lane where
        it has none), ``aside_m`` beside the ego."""
        far_aside = aside_m > 0.5 * (self.ego_width_m + track.length_m) + 1.0
        if far_aside or not math.isfinite(track.heading_rad):
            return 0.5 * track.width_m  # too far aside to reach over whichever way it lies, or no heading
        lane = self.lanes.ego_lane
        angle = track.heading_rad - float(lane.pose_at(lane.ego_s + track.s)[2])
        return 0.5 * (track.length_m * abs(math.sin(angle)) + track.width_m * abs(math.cos(angle)))

    def _ahead(self, track: Track) -> Neighbour:
        return Neighbour(track, track.s - 0.5 * (track.length_m + self.ego_length_m), self.ego.speed_mps - track.speed_mps)

    def neighbours(self, offset: int, merging_horizon_s: float = 0.0,
                   signalled: bool = False) -> tuple[Neighbour | None, Neighbour | None]:
        """The nearest tracks ahead and behind in the lane ``offset`` lanes to the left (negative: right).

        A track level with the ego counts as ahead when its centre is ahead; its gap is then
        negative. With ``merging_horizon_s`` > 0, a track in another lane whose lateral motion
        brings it into this lane within that time counts as in it already; with ``signalled``, so does one
        in the lane beyond it, not the ego's, that signals towards it (SUMO's drivers signal as they begin a change).
        """
        key = (offset, merging_horizon_s, signalled)
        if key not in self._neighbours:
            self._neighbours[key] = self._find_neighbours(offset, merging_horizon_s, signalled)
        return self._neighbours[key]

    def _find_neighbours(self, offset: int, merging_horizon_s: float,
                         signalled: bool) -> tuple[Neighbour | None, Neighbour | None]:
        lane = self.lanes.lane_index + offset
        ahead = behind = None
        normal = None
        if merging_horizon_s > 0 and self.tracks:
            heading = float(self.lanes.ego_lane.pose_at(self.lanes.ego_lane.ego_s)[2])
            normal = np.array([-math.sin(heading), math.cos(heading)])
            width = self.lanes.ego_lane.width_m
        for track in self.tracks:
            if track.lane_index is None:
                continue
            if track.lane_index != lane:
                if abs(track.lane_index - lane) != 1:
                    continue
                signals_in = signalled and track.lane_index != self.lanes.lane_index and \
                    track.indicator == (LEFT if track.lane_index < lane else RIGHT)
                if not signals_in:
                    if normal is None:
                        continue
                    predicted_d = track.d + float(track.velocity @ normal) * merging_horizon_s
                    if int(round(predicted_d / width)) + self.lanes.lane_index != lane:
                        continue
            if track.s >= 0.0:
                if ahead is None or track.s < ahead.s:
                    ahead = track
            elif behind is None or track.s > behind.s:
                behind = track
        return (
            None if ahead is None else self._ahead(ahead),
            None if behind is None else Neighbour(behind, -behind.s - 0.5 * (behind.length_m + self.ego_length_m),
                                                  behind.speed_mps - self.ego.speed_mps),
        )


@dataclass(frozen=True)
class Decision:
    """A tactical decision as proposed by the policy and as approved by the supervisor."""

    proposed: Maneuver
    approved: Maneuver
    decided_by: str = "policy"
    override_reason: str | None = None

    @property
    def overridden(self) -> bool:
        return self.override_reason is not None


@dataclass(frozen=True)
class Trajectory:
    """A time-stamped reference for the controller, at the centre of gravity."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    speed_mps: np.ndarray
    curvature: np.ndarray
    maneuver: Maneuver = Maneuver.KEEP_LANE

    def __len__(self) -> int:
        return len(self.t)


@dataclass(frozen=True)
class Command:
    """Actuator request: longitudinal acceleration and front-wheel steering angle, and a yaw moment asked of the
    brakes (braking one side harder than the other: the way to steer left when the steering fails)."""

    accel_mps2: float
    steer_rad: float
    fallback: bool = False
    solve_ms: float | None = None
    brake_yaw_moment_nm: float = 0.0  # positive turns left; given only while braking, as far as the brakes can split
