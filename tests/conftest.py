"""Shared fixtures: a world model on synthetic straight lanes, for unit tests of one layer."""

from __future__ import annotations

import pytest

from hierarchy.run.closed_loop import SyntheticRoad
from hierarchy.types import EgoState, RouteContext, WorldModel

STRAIGHT = SyntheticRoad.straight(lane_count=3, length_m=2000.0, speed_limit_mps=30.0)


def world_on_straight_lanes(ego: EgoState, tracks=(), t: float = 0.0) -> WorldModel:
    lanes = STRAIGHT.geometry(ego.x, ego.y)
    path = lanes.ego_lane
    ego = EgoState(ego.x, ego.y, ego.yaw, ego.speed_mps, ego.accel_mps2, ego.steer_rad, path.lane_id,
                   lanes.lane_index, path.ego_s, path.ego_d)
    return WorldModel(t, ego, tuple(tracks), lanes, RouteContext(("e",)))


@pytest.fixture
def straight_world():
    return world_on_straight_lanes
