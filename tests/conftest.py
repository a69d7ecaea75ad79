"""Shared fixtures: synthetic straight lanes for unit tests of one layer."""

from __future__ import annotations

import numpy as np
import pytest

from hierarchy.types import EgoState, LaneGeometry, LanePath, RouteContext, WorldModel

LANE_WIDTH_M = 3.5


def straight_lanes(ego_x: float, ego_y: float, lane_count: int = 3, length_m: float = 2000.0,
                   speed_limit_mps: float = 30.0) -> LaneGeometry:
    """Parallel straight lanes along +x, lane 0 centred at y = 0; the ego's lane is the nearest one."""
    lane_index = int(np.clip(np.rint(ego_y / LANE_WIDTH_M), 0, lane_count - 1))
    paths = {}
    for offset in (-1, 0, 1):
        index = lane_index + offset
        if 0 <= index < lane_count:
            y = index * LANE_WIDTH_M
            xy = np.array([[-100.0, y], [length_m, y]])
            paths[offset] = LanePath(f"e_{index}", (f"e_{index}",), xy, np.array([0.0, length_m + 100.0]),
                                     LANE_WIDTH_M, speed_limit_mps, index, ego_s=ego_x + 100.0, ego_d=ego_y - y)
    return LaneGeometry(lane_index, lane_count, paths)


def world_on_straight_lanes(ego: EgoState, tracks=(), t: float = 0.0, lane_count: int = 3) -> WorldModel:
    lanes = straight_lanes(ego.x, ego.y, lane_count)
    d = ego.y - lanes.lane_index * LANE_WIDTH_M
    ego = EgoState(ego.x, ego.y, ego.yaw, ego.speed_mps, ego.accel_mps2, ego.steer_rad,
                   f"e_{lanes.lane_index}", lanes.lane_index, lanes.ego_lane.ego_s, d)
    return WorldModel(t, ego, tuple(tracks), lanes, RouteContext(("e",)))


@pytest.fixture
def straight_world():
    return world_on_straight_lanes
