"""The ``flow`` feature of the observation: how fast each lane ahead moves beyond its first car."""

import numpy as np
import pytest

from hierarchy.types import EgoState, Track
from planners.tactical.observation import DEFAULT_FEATURES, FLOW_CARS, ObservationConfig, observe

FLOW = ObservationConfig(features=(*DEFAULT_FEATURES, "flow"))


def car(track_id, x, lane_index, speed_mps, ego_x=100.0):
    """A track on the straight lanes (3.5 m apart, lane 0 at y = 0) at ``x``, placed relative to the ego."""
    mean = np.array([x, 3.5 * lane_index, speed_mps, 0.0])
    return Track(track_id, mean, np.eye(4) * 0.1).placed(lane_index, x - ego_x, 0.0)


def flow_of(world):
    start = FLOW.offset_of("flow")
    return observe(world, FLOW)[start:start + 6]


def test_each_lane_reads_the_mean_speed_and_number_of_the_cars_ahead_in_it(straight_world):
    ego = EgoState(100.0, 3.5, 0.0, 25.0)  # the middle of three lanes
    tracks = (car(1, 130.0, 2, 30.0), car(2, 170.0, 2, 20.0),  # left: two cars ahead, 25 m/s on average
              car(3, 80.0, 2, 40.0),                           # left, behind: not ahead, does not count
              car(4, 300.0, 1, 10.0),                          # own lane, beyond the sensor range
              car(5, 140.0, 0, 15.0))                          # right: one car
    left_speed, left_n, own_speed, own_n, right_speed, right_n = flow_of(straight_world(ego, tracks))
    assert left_speed == pytest.approx(25.0 / FLOW.speed_scale_mps) and left_n == pytest.approx(2 / FLOW_CARS)
    assert own_speed == 1.0 and own_n == 0.0  # nobody ahead within range: a free lane
    assert right_speed == pytest.approx(15.0 / FLOW.speed_scale_mps) and right_n == pytest.approx(1 / FLOW_CARS)


def test_a_lane_that_does_not_exist_reads_as_standing_and_full_and_a_long_queue_saturates(straight_world):
    ego = EgoState(100.0, 0.0, 0.0, 25.0)  # the rightmost lane: none to its right
    queue = tuple(car(i, 110.0 + 12.0 * i, 0, 5.0) for i in range(FLOW_CARS + 3))
    _, _, own_speed, own_n, right_speed, right_n = flow_of(straight_world(ego, queue))
    assert own_n == 1.0 and own_speed == pytest.approx(5.0 / FLOW.speed_scale_mps)
    assert (right_speed, right_n) == (0.0, 1.0)


def test_flow_is_not_in_the_default_observation_so_the_shipped_weights_keep_their_size():
    assert "flow" not in ObservationConfig().features
    assert FLOW.size == ObservationConfig().size + 6
