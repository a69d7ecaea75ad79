"""Oriented vehicle boxes: the overlap test the collision check and the swept-body check share; where two bodies
following two paths may touch; a turn's curvature."""

import math

import numpy as np
import pytest

from hierarchy.geometry import (
    box_corners,
    box_overlaps,
    boxes_overlap,
    boxes_overlap_pairwise,
    turn_curvature_1pm,
    where_bodies_meet,
)
from hierarchy.types import LanePath

EGO = (np.zeros(2), 0.0, (4.7 / 2, 1.85 / 2))


def overlaps(x, y, yaw, length_m, width_m) -> bool:
    return bool(boxes_overlap(np.array([[x, y]]), np.array([yaw]), (length_m / 2, width_m / 2), *EGO)[0])


def test_boxes_overlap_only_when_they_touch_including_rotated_ones():
    assert overlaps(4.6, 0.0, 0.0, 4.5, 1.8)  # bumpers 0.1 m into each other
    assert not overlaps(4.7, 0.0, 0.0, 4.5, 1.8)  # 0.1 m apart
    assert not overlaps(0.0, 1.9, 0.0, 4.5, 1.8)  # side by side, 0.075 m apart
    # a box turned 45 degrees whose axis-aligned hull overlaps the ego's but whose corner does not
    assert not overlaps(3.6, 2.2, math.pi / 4, 2.0, 2.0)
    assert overlaps(2.9, 1.6, math.pi / 4, 2.0, 2.0)


def test_many_boxes_with_their_own_sizes_at_once():
    centres = np.array([[4.6, 0.0], [4.6, 0.0], [0.0, 1.9]])
    sizes = np.array([[4.5, 1.8], [4.3, 1.8], [4.5, 2.0]]) / 2  # the second is 0.1 m shorter: apart
    assert boxes_overlap(centres, np.zeros(3), sizes, *EGO).tolist() == [True, False, True]


def test_box_corners_lie_at_half_length_and_half_width_from_the_centre():
    corners = box_corners(1.0, 2.0, math.pi / 2, 4.0, 2.0)  # pointing north
    assert np.allclose(sorted(map(tuple, corners.round(9))), [(0.0, 0.0), (0.0, 4.0), (2.0, 0.0), (2.0, 4.0)])


def test_one_pair_in_plain_floats_agrees_with_the_batched_test():
    rng = np.random.default_rng(3)
    centres = rng.uniform(-6.0, 6.0, (4000, 2))
    headings = rng.uniform(-math.pi, math.pi, 4000)
    sizes = rng.uniform(0.4, 3.0, (4000, 2))
    batched = boxes_overlap(centres, headings, sizes, np.array([0.5, -0.2]), 0.3, (2.35, 0.925))
    one_by_one = [box_overlaps(0.5, -0.2, 0.3, 2.35, 0.925, *c, h, *s) for c, h, s in zip(centres, headings, sizes)]
    assert one_by_one == batched.tolist() and 0.2 < np.mean(batched) < 0.8
    assert box_overlaps(0.0, 0.0, 0.0, 2.35, 0.925, 4.6, 0.0, 0.0, 2.25, 0.9)  # bumpers 0.1 m into each other
    assert not box_overlaps(0.0, 0.0, 0.0, 2.35, 0.925, 4.7, 0.0, 0.0, 2.25, 0.9)


def test_every_pair_at_once_agrees_with_one_box_against_many():
    rng = np.random.default_rng(4)
    centres, others = rng.uniform(-8.0, 8.0, (60, 2)), rng.uniform(-8.0, 8.0, (50, 2))
    headings, other_headings = rng.uniform(-math.pi, math.pi, 60), rng.uniform(-math.pi, math.pi, 50)
    pairs = boxes_overlap_pairwise(centres, headings, (2.35, 0.925), others, other_headings, (6.0, 1.25))
    by_column = np.stack([boxes_overlap(centres, headings, (2.35, 0.925), others[j], float(other_headings[j]),
                                        (6.0, 1.25)) for j in range(50)], axis=1)
    assert pairs.tolist() == by_column.tolist() and 0.05 < pairs.mean() < 0.6


def path(*points) -> LanePath:
    return LanePath.of_polyline("p", np.array(points, dtype=float), 3.2, 13.9)


CAR, TRUCK = (4.7, 1.85), (12.0, 2.5)


def test_bodies_on_crossing_paths_meet_around_the_crossing():
    ours = path((0.0, 0.0), (30.0, 0.0))  # the ego's connection, from its line
    across = path((15.0, -40.0), (15.0, 40.0))  # entering the junction 30 m up its path, at (15, -10)
    first, last, foe_first, foe_last = where_bodies_meet(ours, across, 30.0, CAR, [CAR], margin_m=0.5)
    # from the ego's front 0.925 + 0.5 short of the other's side until its rear is as far past it, on a 0.5-m grid;
    # the other's front and rear the same across the ego's widened body
    assert 13.575 <= first < 13.575 + 0.5 and 16.425 - 0.5 < last <= 16.425
    assert 38.575 <= foe_first < 38.575 + 0.5 and 41.425 - 0.5 < foe_last <= 41.425


def test_a_trucks_body_turning_left_out_beside_the_ego_reaches_far_short_of_the_crossing():
    """A left turn across the ego's path out into the lane beside the ego's approach (3.2 m to its left): a truck's
    body, laid along the chord of its curve as SUMO lays it, cuts inside the curve, over the ego's stop line; a car's
    meets the ego's 4 m past it, short of the crossing of the two centre lines (8.3 m past the line, at 47 degrees)."""
    ours = path((0.0, 0.0), (30.0, 0.0))
    arc = [(1.0 + 10.0 * math.cos(a), -6.8 + 10.0 * math.sin(a)) for a in np.linspace(0.0, math.pi / 2, 40)]
    turning = path((11.0, -40.0), *arc, (-30.0, 3.2))  # north along x = 11, then left into y = 3.2 westwards
    car_first = where_bodies_meet(ours, turning, 25.0, CAR, [CAR], margin_m=0.5)[0]
    truck_first = where_bodies_meet(ours, turning, 25.0, CAR, [CAR, TRUCK], margin_m=0.5)[0]
    assert truck_first <= 0.5 and 3.0 < car_first < 8.3 - 2.0


def test_bodies_on_paths_apart_never_meet():
    ours = path((0.0, 0.0), (30.0, 0.0))
    assert where_bodies_meet(ours, path((0.0, 4.0), (60.0, 4.0)), 30.0, CAR, [CAR, TRUCK], margin_m=0.5) is None


def test_a_turns_curvature_is_the_sharpest_of_its_smoothed_centre_line():
    def turn(radius, degrees=90.0):
        arc = np.array([[radius * math.sin(a), radius * (1 - math.cos(a))]
                        for a in np.linspace(0, math.radians(degrees), 50)])
        end, heading = arc[-1], math.radians(degrees)
        return arc, end + np.outer([0.0, 20.0], [math.cos(heading), math.sin(heading)])

    approach = np.array([[-20.0, 0.0], [0.0, 0.0]])
    arc, exit_lane = turn(12.0)
    assert turn_curvature_1pm(approach, arc, exit_lane) == pytest.approx(1 / 12.0, rel=0.03)  # a left turn
    assert turn_curvature_1pm(approach, arc * [1, -1], exit_lane * [1, -1]) == pytest.approx(1 / 12.0, rel=0.03)
    tight, tight_exit = turn(4.0, 135.0)  # a 4-m radius: smoothed over 2 m, still sharper than a car's 4.8 m
    assert 1 / 4.8 < turn_curvature_1pm(approach, tight, tight_exit) < 1 / 4.0
    straight = np.array([[0.0, 0.0], [10.0, 0.0]])
    assert turn_curvature_1pm(approach, straight, straight + [10.0, 0.0]) == pytest.approx(0.0, abs=1e-9)
    assert turn_curvature_1pm(approach, straight[:1], exit_lane) == 0.0  # no junction lane to speak of
