"""Collision geometry and fault: every kind, at every heading of the ego."""

import math

import numpy as np
import pytest

from scenarios.collision import box_corners, boxes_overlap, classify_collision

HEADINGS = [0.0, 0.7, math.pi / 2, -2.5, math.pi]


def place(ego_yaw: float, forward_m: float, left_m: float) -> np.ndarray:
    """A point ``forward_m`` ahead of and ``left_m`` to the left of an ego at the origin heading ``ego_yaw``."""
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    return np.array([forward_m * c - left_m * s, forward_m * s + left_m * c])


@pytest.mark.parametrize("yaw", HEADINGS)
def test_hitting_something_ahead_is_the_egos_fault_whatever_it_does_sideways(yaw):
    for lateral_mps in (0.0, 1.0, -1.0):
        assert classify_collision(np.zeros(2), yaw, lateral_mps, place(yaw, 4.0, 1.0)) == ("front", True)


@pytest.mark.parametrize("yaw", HEADINGS)
def test_moving_sideways_into_a_vehicle_beside_is_a_cut_in_at_fault(yaw):
    assert classify_collision(np.zeros(2), yaw, 0.8, place(yaw, 1.0, 2.0)) == ("cut_in", True)  # it is on the left
    assert classify_collision(np.zeros(2), yaw, -0.8, place(yaw, -1.5, -2.0)) == ("cut_in", True)  # on the right
    # moving sideways below 0.3 m/s, or away from the other vehicle, is no cut-in
    assert classify_collision(np.zeros(2), yaw, 0.2, place(yaw, 1.0, 2.0)) == ("hit_from_side", False)
    assert classify_collision(np.zeros(2), yaw, -0.8, place(yaw, 1.0, 2.0)) == ("hit_from_side", False)


@pytest.mark.parametrize("yaw", HEADINGS)
def test_being_hit_from_behind_or_from_the_side_is_not_the_egos_fault(yaw):
    assert classify_collision(np.zeros(2), yaw, 0.0, place(yaw, -4.5, 0.5)) == ("hit_from_behind", False)
    assert classify_collision(np.zeros(2), yaw, 0.0, place(yaw, -1.0, -2.0)) == ("hit_from_side", False)


def test_boxes_overlap_only_when_they_touch_including_rotated_ones():
    ego = box_corners(0.0, 0.0, 0.0, 4.7, 1.85)
    assert boxes_overlap(ego, box_corners(4.6, 0.0, 0.0, 4.5, 1.8))  # bumpers 0.1 m into each other
    assert not boxes_overlap(ego, box_corners(4.7, 0.0, 0.0, 4.5, 1.8))  # 0.1 m apart
    assert not boxes_overlap(ego, box_corners(0.0, 1.9, 0.0, 4.5, 1.8))  # side by side, 0.075 m apart
    # a box turned 45 degrees whose axis-aligned hull overlaps the ego's but whose corner does not
    assert not boxes_overlap(ego, box_corners(3.6, 2.2, math.pi / 4, 2.0, 2.0))
    assert boxes_overlap(ego, box_corners(2.9, 1.6, math.pi / 4, 2.0, 2.0))
