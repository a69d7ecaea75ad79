import numpy as np
import pytest

from planners.trajectory.idm import IDMParams, idm_accel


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


def test_closing_in_on_a_slower_leader_brakes_harder_than_following_it():
    assert idm_accel(25.0, 30.0, 40.0, 10.0) < idm_accel(25.0, 30.0, 40.0, 0.0) < 0.0
