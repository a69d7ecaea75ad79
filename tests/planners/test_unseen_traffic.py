"""Where a car the sensors have not seen may be on a foe's path: outside the cones, behind a track, remembered."""

import math

import numpy as np

from hierarchy.types import FieldOfView, SensorCoverage, Track
from planners.right_of_way import GapAcceptance, conflict_zone
from planners.unseen_traffic import EgoView, UnseenTraffic, UnseenTrafficConfig
from tests.planners.test_right_of_way import ENTRY_S, ONCOMING, junction

EGO = np.array([-5.0, -1.75])  # 5 m short of the stop line, heading east; oncoming traffic comes west along y = 1.75
WIDE = SensorCoverage((FieldOfView("all_round", 0.0, math.pi, 300.0),))
SHORT = SensorCoverage((FieldOfView("front", 0.0, math.radians(80), 60.0),))
ZONE_S = conflict_zone(junction().foes[0], GapAcceptance()).start_s


def truck_at(x: float, y: float, vx: float = 0.0) -> Track:
    return Track(7, np.array([x, y, vx, 0.0]), np.eye(4) * 0.04, width_m=2.5)


def updated(unseen: UnseenTraffic, coverage: SensorCoverage, tracks=(), ticks: int = 1, t0: float = 0.0,
            ego_xy: np.ndarray = EGO) -> float | None:
    for k in range(ticks):
        unseen.update(junction(), (ZONE_S,), tuple(tracks), EgoView(coverage, ego_xy, 0.0), t0 + 0.1 * k)
    return unseen.nearest_s(0)


def distance_from_ego(s_m: float) -> float:
    x, y, _ = ONCOMING.pose_at(np.array([s_m]))
    return float(np.hypot(x[0] - EGO[0], y[0] - EGO[1]))


def test_a_view_over_the_whole_path_leaves_nothing_unseen():
    assert updated(UnseenTraffic(), WIDE) is None


def test_beyond_the_sensors_range_traffic_keeps_coming_in_at_the_edge_of_view():
    unseen = UnseenTraffic()
    first = updated(unseen, SHORT)
    cell_m = UnseenTrafficConfig().cell_m  # its front is put one cell ahead of the nearest unseen cell
    assert first is not None and abs(distance_from_ego(first) - 0.9 * 60.0) <= cell_m
    assert updated(unseen, SHORT, ticks=20, t0=0.1) == first  # 2 s on: the edge of view, not nearer, not farther


def test_a_stretch_seen_empty_stays_clear_when_a_car_then_hides_it():
    ego_xy = np.array([-5.0, -8.75])  # further right, so that a bus 8 m off, 30 degrees left, shadows x = 10-19 m
    bus = truck_at(1.93, -4.75)  # of the oncoming lane: a stretch whose upstream end stays in view
    seen_first = UnseenTraffic()
    assert updated(seen_first, WIDE, ego_xy=ego_xy) is None
    assert updated(seen_first, WIDE, [bus], ticks=30, t0=0.1, ego_xy=ego_xy) is None  # a car going in would be seen

    hidden_from_the_start = UnseenTraffic()
    shadowed = updated(hidden_from_the_start, WIDE, [bus], ego_xy=ego_xy)
    assert shadowed is not None and ZONE_S - 15.0 < shadowed <= ZONE_S + 2.0  # what it hides may hold a car ...
    assert updated(hidden_from_the_start, WIDE, [bus], ticks=20, t0=0.1, ego_xy=ego_xy) is None  # ... gone in 2 s
    assert updated(UnseenTraffic(), WIDE, [truck_at(8.0, -1.0)], ticks=30) is not None  # a shadow open to the far end


def test_a_car_on_the_foes_path_hides_nothing_on_it():
    x, y, _ = ONCOMING.pose_at(np.array([ENTRY_S - 20.0]))
    oncoming = truck_at(float(x[0]), float(y[0]), vx=-10.0)
    assert updated(UnseenTraffic(), WIDE, [oncoming]) is None


def test_a_new_junction_starts_unknown_again():
    unseen = UnseenTraffic()
    assert updated(unseen, WIDE) is None
    # the same junction: what goes out of view stays clear until a car could have come into it from beyond the grid
    assert updated(unseen, SHORT, t0=0.1) is None
    assert updated(unseen, SHORT, ticks=100, t0=0.2) is not None
    unseen.reset()
    assert updated(unseen, SHORT) is not None

