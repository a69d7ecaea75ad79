"""Frenet projection onto lane paths: one point in plain floats gives numpy's batched result bit for bit."""

from dataclasses import replace

import numpy as np
import pytest

from hierarchy import types
from hierarchy.types import LanePath


def test_one_point_is_projected_exactly_as_numpy_projects_many(monkeypatch):
    rng = np.random.default_rng(7)
    cases = []
    for _ in range(300):
        xy = np.cumsum(rng.normal(0.0, 10.0, (int(rng.integers(2, 40)), 2)), axis=0) + rng.normal(0.0, 1e3, 2)
        path = LanePath.of_polyline("lane_0", xy, 3.2, 13.9)
        points = xy[rng.integers(len(xy), size=4)] + rng.normal(0.0, 15.0, (4, 2))
        cases.append((path, points, [path.project(p[None]) for p in points]))
    monkeypatch.setattr(types, "SCALAR_PROJECTION_SEGMENTS", -1)  # numpy for every call
    for path, points, one_by_one in cases:
        batched_s, batched_d = path.project(points)
        assert [float(s[0]) for s, _ in one_by_one] == batched_s.tolist()
        assert [float(d[0]) for _, d in one_by_one] == batched_d.tolist()


def test_a_point_left_of_the_path_has_positive_offset_and_its_arc_length():
    path = LanePath.of_polyline("lane_0", np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 3.2, 13.9)
    (s,), (d,) = path.project(np.array([[4.0, 1.5]]))
    assert (s, d) == pytest.approx((4.0, 1.5))
    (s,), (d,) = path.project(np.array([[11.0, 6.0]]))  # right of the second leg, which heads north
    assert (s, d) == pytest.approx((16.0, -1.0))


def test_the_pose_at_one_arc_length_is_numpys_batched_pose_bit_for_bit():
    rng = np.random.default_rng(11)
    for _ in range(200):
        xy = np.cumsum(rng.normal(0.0, 10.0, (int(rng.integers(2, 30)), 2)), axis=0) + rng.normal(0.0, 1e3, 2)
        path = LanePath.of_polyline("lane_0", xy, 3.2, 13.9)
        arcs = [*rng.uniform(-5.0, path.length_m + 5.0, 6), 0.0, path.length_m, float(path.s[len(path.s) // 2])]
        batched = path.pose_at(np.array(arcs))
        for k, s in enumerate(arcs):
            one = path.pose_at(float(s))
            assert all(isinstance(v, float) for v in one)
            assert list(one) == [float(batched[0][k]), float(batched[1][k]), float(batched[2][k])]


def test_a_copy_with_the_ego_shares_the_geometry_and_changes_only_the_ego():
    path = LanePath.of_polyline("lane_0", np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 3.2, 13.9)
    path.project(np.array([[1.0, 1.0]]))  # fills the segment geometry
    moved = path.with_ego(4.0, -0.5)
    assert (moved.ego_s, moved.ego_d, path.ego_s, path.ego_d) == (4.0, -0.5, 0.0, 0.0)
    assert moved.segments is path.segments and moved.xy is path.xy
    assert moved == replace(path, ego_s=4.0, ego_d=-0.5)
