"""Frenet projection onto lane paths: one point in plain floats gives numpy's batched result bit for bit."""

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
