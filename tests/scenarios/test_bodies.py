"""A long vehicle's body along the path its front drove, where SUMO's angle departs from it."""

import math

import traci.constants as tc

from scenarios.bodies import BodyTrails

TRUCK_M, CAR_M = 12.0, 4.5


def _context(x: float, y: float, lane: str, length_m: float = TRUCK_M) -> dict:
    return {"truck": {tc.VAR_POSITION: (x, y), tc.VAR_LENGTH: length_m, tc.VAR_LANE_ID: lane}}


def _drive_right_turn(trails: BodyTrails, length_m: float = TRUCK_M) -> tuple[float, float]:
    """North on 'in_0' up to (0, 0), a quarter circle of 10 m radius to the right, then east on 'out_0' for 0.5 m;
    returns the front's last position."""
    for k in range(40):
        trails.update(_context(0.0, -20.0 + 0.5 * k, "in_0", length_m))
    radius, steps = 10.0, 31
    for k in range(1, steps + 1):
        a = 0.5 * math.pi * k / steps
        trails.update(_context(radius - radius * math.cos(a), radius * math.sin(a), ":j_0_0", length_m))
    x, y = radius + 0.5, radius
    trails.update(_context(x, y, "out_0", length_m))
    return x, y


def test_a_truck_just_out_of_a_turn_lies_along_the_path_it_drove_not_along_its_lane():
    trails = BodyTrails()
    x, y = _drive_right_turn(trails)
    # SUMO's glitch: a lane change begun here puts the back at the lane's start, the angle the lane's (east: 0)
    yaw = trails.yaw_rad("truck", 0.0)
    # the back 12 m back along the path the front drove: 0.5 m on the lane out, 11.5 m on the arc
    arc = 0.5 * math.pi * 10.0 - (TRUCK_M - 0.5)
    back = (10.0 - 10.0 * math.cos(arc / 10.0), 10.0 * math.sin(arc / 10.0))
    assert abs(yaw - math.atan2(y - back[1], x - back[0])) < 0.01
    assert yaw > 0.5  # the chord points 0.55 rad north of east, not along the lane out


def test_sumo_angle_is_kept_where_it_agrees_with_the_path():
    trails = BodyTrails()
    _drive_right_turn(trails)
    chord = trails.yaw_rad("truck", 0.0)
    assert trails.yaw_rad("truck", chord + 0.03) == chord + 0.03


def test_sumo_angle_stands_once_the_front_is_a_length_into_its_lane():
    trails = BodyTrails()
    x, y = _drive_right_turn(trails)
    for k in range(1, 26):
        trails.update(_context(x + 0.5 * k, y, "out_0"))
    assert trails.yaw_rad("truck", 0.3) == 0.3


def test_cars_and_vehicles_without_a_trail_keep_sumo_angle():
    trails = BodyTrails()
    _drive_right_turn(trails, CAR_M)
    assert trails.yaw_rad("truck", 0.0) == 0.0
    assert trails.yaw_rad("unseen", 0.2) == 0.2


def test_a_teleported_truck_starts_its_trail_again():
    trails = BodyTrails()
    _drive_right_turn(trails)
    trails.update(_context(200.0, 10.0, "far_0"))
    assert trails.yaw_rad("truck", 0.0) == 0.0


def test_vehicles_that_left_the_context_are_forgotten():
    trails = BodyTrails()
    _drive_right_turn(trails)
    trails.update({})
    trails.update(_context(10.5, 10.0, "out_0"))
    assert trails.yaw_rad("truck", 0.0) == 0.0
