import numpy as np
import pytest

from hierarchy.types import EgoState, Maneuver, Track
from planners.idm import IDMParams, idm_accel
from planners.trajectory import LaneFollowConfig, LaneFollowPlanner


def test_free_road_from_standstill_accelerates_at_the_maximum():
    p = IDMParams()
    assert idm_accel(0.0, 30.0, np.inf, 0.0, p) == pytest.approx(p.max_accel_mps2)


def test_at_desired_speed_on_a_free_road_acceleration_is_zero():
    assert idm_accel(30.0, 30.0, np.inf, 0.0) == pytest.approx(0.0, abs=1e-12)


def test_equilibrium_gap_behind_a_leader_at_the_same_speed():
    p = IDMParams()
    v, v0 = 20.0, 30.0
    s_star = p.min_gap_m + v * p.time_headway_s
    gap = s_star / np.sqrt(1 - (v / v0) ** 4)
    assert idm_accel(v, v0, gap, 0.0, p) == pytest.approx(0.0, abs=1e-9)


def track_at(track_id, x, y, speed):
    return Track(track_id, np.array([x, y, speed, 0.0]), np.zeros((4, 4)))


def test_planner_stops_behind_a_stopped_leader_without_reaching_it(straight_world):
    from hierarchy.stack import assign_lanes

    ego = EgoState(0.0, 3.5, 0.0, 15.0)
    world = straight_world(ego)
    tracks = assign_lanes([track_at(0, 40.0, 3.5, 0.0)], world.lanes, world.lanes.ego_lane.ego_s, 1.0)
    world = straight_world(ego, tracks)
    ref = LaneFollowPlanner(LaneFollowConfig(horizon_s=8.0)).plan(world, Maneuver.KEEP_LANE)
    assert np.all(np.diff(ref.speed_mps) <= 1e-9)
    assert ref.x[-1] < 40.0 - 0.5 * (4.5 + 4.7)
    assert np.allclose(ref.y, 3.5)


def test_planner_follows_the_target_lane_of_a_lane_change(straight_world):
    world = straight_world(EgoState(0.0, 3.5, 0.0, 20.0))
    ref = LaneFollowPlanner().plan(world, Maneuver.CHANGE_LEFT)
    assert np.allclose(ref.y, 7.0)
    ref = LaneFollowPlanner().plan(straight_world(EgoState(0.0, 7.0, 0.0, 20.0)), Maneuver.CHANGE_LEFT)
    assert np.allclose(ref.y, 7.0)  # no lane to the left: stay
