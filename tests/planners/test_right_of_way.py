"""Gap acceptance at a junction on staged tracks: a left turn on a green without priority, an oncoming lane."""

import numpy as np
import pytest

from hierarchy.types import JunctionAhead, LanePath, Track
from planners.right_of_way import GapAcceptance, reason_to_wait, time_to_cover_s

# the ego waits 2 m short of a junction at x = 0 heading east; oncoming traffic comes west along y = 3.5
ONCOMING = LanePath.of_polyline("east_in_0", np.array([[200.0, 3.5], [12.0, 3.5]]), 3.5, 13.9)
CROSSING = LanePath.of_polyline(":centre_5_0", np.array([[12.0, 3.5], [-12.0, 3.5]]), 3.5, 13.9)
EXIT = LanePath.of_polyline("north_out_0", np.array([[2.0, 12.0], [2.0, 200.0]]), 3.5, 13.9)


def junction(state="g", distance_m=2.0):
    return JunctionAhead(distance_m, state, 12.0, (ONCOMING,), (CROSSING,), EXIT,
                         frozenset({"east_in_0", ":centre_5_0"}))


def car(x, y, vx, vy=0.0):
    return Track(1, np.array([x, y, vx, vy]), np.eye(4) * 0.04)


def test_time_to_cover_from_standstill_and_at_speed():
    assert time_to_cover_s(12.0, 0.0, 1.5) == pytest.approx(4.0)
    assert time_to_cover_s(20.0, 10.0, 1.5) == pytest.approx((np.sqrt(160.0) - 10.0) / 1.5)  # 20 = 10 t + 0.75 t^2
    assert time_to_cover_s(-5.0, 3.0, 1.5) == 0.0


def test_an_oncoming_car_too_close_makes_the_ego_wait_a_far_one_does_not():
    clear_s = time_to_cover_s(2.0 + 12.0 + 4.7, 0.0, 1.5)  # about 5 s from standstill
    near = car(12.0 + 14.0 * (clear_s + 0.5), 3.5, -14.0)  # arrives 0.5 s after the ego would clear: inside the margin
    far = car(12.0 + 14.0 * (clear_s + 1.5), 3.5, -14.0)
    assert reason_to_wait(junction(), (near,), 0.0, 4.7) == "foe_approaching"
    assert reason_to_wait(junction(), (far,), 0.0, 4.7) is None


def test_who_does_not_count():
    standing_at_red = car(14.0, 3.5, 0.0)
    going_away = car(60.0, 3.5, 14.0)  # on the foe lane's line but driving the other way
    beside_the_lane = car(40.0, 9.0, -14.0)
    for track in (standing_at_red, going_away, beside_the_lane):
        assert reason_to_wait(junction(), (track,), 0.0, 4.7) is None


def test_a_foe_inside_the_junction_makes_the_ego_wait():
    assert reason_to_wait(junction(), (car(3.0, 3.5, -10.0),), 0.0, 4.7) == "foe_in_junction"


def test_with_priority_only_the_exit_counts():
    oncoming_close = car(20.0, 3.5, -14.0)
    assert reason_to_wait(junction("G"), (oncoming_close,), 8.0, 4.7) is None
    queue_on_the_exit = car(2.0, 16.0, 0.0, 0.0)  # standing 4 m into the exit lane: no room for the ego
    assert reason_to_wait(junction("G"), (queue_on_the_exit,), 8.0, 4.7) == "exit_blocked"
    assert reason_to_wait(junction("G"), (car(2.0, 40.0, 0.0, 0.0),), 8.0, 4.7) is None


def test_bad_gap_acceptance_is_named():
    with pytest.raises(ValueError, match="start_accel_mps2"):
        GapAcceptance(start_accel_mps2=0.0)


def test_a_foe_that_has_passed_the_egos_path_no_longer_counts():
    ego_xy = np.array([-2.0, -1.75])  # waiting 2 m short of the junction, heading east
    coming = car(3.0, 3.5, -10.0)
    gone = car(-6.0, 3.5, -10.0)  # the oncoming car is past the ego, driving away from it
    assert reason_to_wait(junction(), (coming,), 0.0, 4.7, ego_xy=ego_xy) == "foe_in_junction"
    assert reason_to_wait(junction(), (gone,), 0.0, 4.7, ego_xy=ego_xy) is None
