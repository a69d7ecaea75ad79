"""Collision geometry and fault: every kind, at every heading of the ego."""

import math

import numpy as np
import pytest

from scenarios.collision import EgoInLane, classify_collision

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
def test_a_car_coming_into_the_egos_lane_cut_in_not_the_ego(yaw):
    # Soak seeds 3,001,703 and 3,001,815: the ego, just across into a lane and moving on towards its centre, is
    # met by a car merging into the same lane from the far side, its centre still in its own lane.
    in_lane = EgoInLane(0.8, yaw, 3.5, 4.7, 1.85)  # 0.8 m left of its lane's centre: inside on the right
    merging = place(yaw, -1.5, -2.7)  # centre 1.9 m right of the ego's lane centre: beyond the edge
    assert classify_collision(np.zeros(2), yaw, -0.9, merging, in_lane) == ("hit_from_side", False)
    assert classify_collision(np.zeros(2), yaw, -0.9, merging) == ("cut_in", True)  # no lane known: as before


@pytest.mark.parametrize("yaw", HEADINGS)
def test_changing_into_a_lane_in_front_of_a_car_in_it_is_a_cut_in(yaw):
    # The recorded no-supervisor episode: the ego, its centre just across into the new lane and its body still
    # over the edge it came from, is hit by the car already in that lane.
    in_lane = EgoInLane(-1.6, yaw, 3.5, 4.7, 1.85)
    assert classify_collision(np.zeros(2), yaw, 1.1, place(yaw, -4.0, 1.5), in_lane) == ("cut_in", True)
    # over its left edge, inside its right one: a car coming in from the right cut in; moving left, the ego did
    wide = EgoInLane(1.2, yaw, 3.5, 4.7, 1.85)
    assert classify_collision(np.zeros(2), yaw, -0.9, place(yaw, -1.5, -3.2), wide) == ("hit_from_side", False)
    assert classify_collision(np.zeros(2), yaw, 0.9, place(yaw, -1.5, 2.4), wide) == ("cut_in", True)


@pytest.mark.parametrize("yaw", HEADINGS)
def test_a_long_vehicle_whose_box_cuts_into_the_egos_lane_beside_it_came_in_not_the_ego(yaw):
    # random town 114, fsm 3,042,129: in a double right turn a 12-m truck on the outer turn, its box laid along the
    # chord of its arc, had its centre 0.1 m inside the ego's lane beside the ego, which kept 0.28 m right of its
    # lane's centre and whose lateral speed read 0.30 m/s towards it
    in_lane = EgoInLane(-0.28, yaw, 3.2, 4.7, 1.85)
    truck = place(yaw, -1.0, 1.7)  # centre 1.42 m left of the lane's centre: inside the lane, beyond the ego's body
    assert classify_collision(np.zeros(2), yaw, 0.31, truck, in_lane) == ("hit_from_side", False)
    over_the_edge = EgoInLane(0.9, yaw, 3.2, 4.7, 1.85)  # its body past the left edge: the ego moved into it
    assert classify_collision(np.zeros(2), yaw, 0.31, place(yaw, -1.0, 0.6), over_the_edge) == ("cut_in", True)


def test_lane_clearance_counts_the_corners_of_a_box_turned_to_its_lane():
    assert EgoInLane(0.0, 0.0, 3.5, 4.7, 1.85).clearance_m(0.0) == pytest.approx((0.825, 0.825))
    left, right = EgoInLane(0.0, 0.0, 3.5, 4.7, 1.85).clearance_m(0.2)
    assert left == pytest.approx(right) and left < 0.4


@pytest.mark.parametrize("yaw", HEADINGS)
def test_being_hit_from_behind_or_from_the_side_is_not_the_egos_fault(yaw):
    assert classify_collision(np.zeros(2), yaw, 0.0, place(yaw, -4.5, 0.5)) == ("hit_from_behind", False)
    assert classify_collision(np.zeros(2), yaw, 0.0, place(yaw, -1.0, -2.0)) == ("hit_from_side", False)


@pytest.mark.parametrize("yaw", HEADINGS)
def test_a_standing_ego_driven_into_from_across_is_not_at_fault_a_slow_or_following_one_is(yaw):
    ahead = place(yaw, 4.0, 1.0)
    across = 6.0 * np.array([math.cos(yaw + math.pi / 2), math.sin(yaw + math.pi / 2)])
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, ego_speed_mps=0.0, other_velocity=across) == \
        ("hit_while_standing", False)
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, ego_speed_mps=2.0, other_velocity=across) == ("front", True)
    same_way = 6.0 * np.array([math.cos(yaw), math.sin(yaw)])  # reversing into the ego counts as ahead and along
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, ego_speed_mps=0.0, other_velocity=same_way) == \
        ("front", True)
    # a car oncoming past the ego standing at its stop line (town, soak seed 3,002,152): towards it, not across
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, ego_speed_mps=0.0, other_velocity=-same_way) == \
        ("hit_while_standing", False)
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, ego_speed_mps=2.0, other_velocity=-same_way) == \
        ("front", True)
    # a standing ego inside its lane touched by a car moving on past its front (town, 3,008,251: a truck's tail
    # swung into it as the truck turned); its body out of its lane, a car passing along the lane it sticks into
    # hits what stands in its way: the ego's fault (highway, 3,005,429)
    centred, sticking_out = EgoInLane(0.0, yaw, 3.5, 4.7, 1.85), EgoInLane(1.5, yaw + 0.07, 3.5, 4.7, 1.85)
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, centred, 0.0, same_way) == ("hit_while_standing", False)
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, sticking_out, 0.0, same_way) == ("front", True)
    assert classify_collision(np.zeros(2), yaw, 0.0, ahead, centred, 2.0, same_way) == ("front", True)


@pytest.mark.parametrize("yaw", HEADINGS)
def test_driving_into_a_vehicle_standing_beside_the_front_is_the_egos_fault(yaw):
    # inside a junction: the other stands across the ego's way, its centre beside the ego's front corner
    beside_front = place(yaw, 1.0, 2.5)
    standing = np.zeros(2)
    assert classify_collision(np.zeros(2), yaw, 0.0, beside_front, ego_speed_mps=0.6, other_velocity=standing) == \
        ("into_standing", True)
    assert classify_collision(np.zeros(2), yaw, 0.0, beside_front, ego_speed_mps=0.0, other_velocity=standing) == \
        ("hit_from_side", False)  # the ego at rest: the other made the contact
    assert classify_collision(np.zeros(2), yaw, 0.0, place(yaw, -1.0, 2.5), ego_speed_mps=0.6,
                              other_velocity=standing) == ("hit_from_side", False)  # beside the rear half
