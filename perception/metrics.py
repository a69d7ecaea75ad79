"""Perception diagnostics against ground truth, for evaluation only (never fed back to the stack).

Each tick every vehicle within sensor range is matched to the nearest confirmed track
within ``match_m``: squared position error, NEES of the full state, identity switches
(the matched track id of a vehicle changes). Missed objects: vehicles in range for at
least ``missed_after_s`` that never got a track. False tracks: confirmed tracks that
never matched a vehicle.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from hierarchy.types import GroundTruth, Track


@dataclass(frozen=True)
class PerceptionStats:
    """Raw sums of the perception diagnostics of one episode."""

    squared_error_sum_m2: float = 0.0
    error_samples: int = 0
    nees_sum: float = 0.0
    nees_samples: int = 0
    missed_objects: int = 0
    false_tracks: int = 0


@dataclass
class PerceptionEvaluator:
    range_m: float
    match_m: float = 3.0
    missed_after_s: float = 1.0
    squared_error_sum_m2: float = 0.0
    raw_squared_error_sum_m2: float = 0.0
    raw_samples: int = 0
    error_samples: int = 0
    nees_sum: float = 0.0
    nees_samples: int = 0
    switches_by_vehicle: Counter = field(default_factory=Counter)
    _in_range_since: dict = field(default_factory=dict)
    _ever_tracked: set = field(default_factory=set)
    _matched_track: dict = field(default_factory=dict)
    _track_ever_matched: dict = field(default_factory=dict)

    def on_tick(self, gt: GroundTruth, tracks: list[Track]) -> None:
        """Match this tick's confirmed tracks to the vehicles in range."""
        if not len(gt):
            return
        distance = np.hypot(*(gt.xy - gt.ego_xy).T)
        in_range = np.flatnonzero(distance <= self.range_m)
        for track in tracks:
            self._track_ever_matched.setdefault(track.track_id, False)
        for i in in_range.tolist():
            self._in_range_since.setdefault(gt.ids[i], gt.t)
        if not tracks:
            return
        means = np.array([t.mean for t in tracks])
        d = np.hypot(gt.xy[in_range, None, 0] - means[None, :, 0], gt.xy[in_range, None, 1] - means[None, :, 1])
        nearest = np.argmin(d, axis=1)
        nearest_m = d[np.arange(len(in_range)), nearest]
        matched = nearest_m <= self.match_m
        rows, ks = in_range[matched], nearest[matched]
        velocity = gt.speed_mps[rows, None] * np.stack([np.cos(gt.yaw[rows]), np.sin(gt.yaw[rows])], axis=1)
        error = means[ks] - np.concatenate([gt.xy[rows], velocity], axis=1)
        covariance = np.array([tracks[k].covariance for k in ks]).reshape(-1, 4, 4)
        nees = np.einsum("ij,ij->i", error, np.linalg.solve(covariance, error[:, :, None])[:, :, 0])
        for i, k in zip(rows.tolist(), ks.tolist()):
            vid, track_id = gt.ids[i], tracks[k].track_id
            self._ever_tracked.add(vid)
            self._track_ever_matched[track_id] = True
            previous = self._matched_track.get(vid)
            if previous is not None and previous != track_id:
                self.switches_by_vehicle[vid] += 1
            self._matched_track[vid] = track_id
        # sums in the order of the matches, as one addition after another
        self.squared_error_sum_m2 = sum((nearest_m[matched] ** 2).tolist(), self.squared_error_sum_m2)
        self.nees_sum = sum(nees.tolist(), self.nees_sum)
        self.error_samples += len(rows)
        self.nees_samples += len(rows)

    def on_raw(self, gt: GroundTruth, z: np.ndarray) -> None:
        """Error of raw detections (matched to the nearest vehicle), the baseline the tracker must beat."""
        if not len(gt) or not len(z):
            return
        d = np.hypot(z[:, None, 0] - gt.xy[None, :, 0], z[:, None, 1] - gt.xy[None, :, 1]).min(axis=1)
        d = d[d <= self.match_m]
        self.raw_squared_error_sum_m2 += float(np.sum(d ** 2))
        self.raw_samples += len(d)

    @property
    def identity_switches(self) -> int:
        return sum(self.switches_by_vehicle.values())

    @property
    def tracked_vehicles(self) -> int:
        return len(self._ever_tracked)

    def share_without_switches(self) -> float:
        """Share of the tracked vehicles that kept one track id throughout."""
        return 1.0 - len(self.switches_by_vehicle) / self.tracked_vehicles if self.tracked_vehicles else 1.0

    @property
    def track_rmse_m(self) -> float | None:
        return float(np.sqrt(self.squared_error_sum_m2 / self.error_samples)) if self.error_samples else None

    @property
    def raw_rmse_m(self) -> float | None:
        return float(np.sqrt(self.raw_squared_error_sum_m2 / self.raw_samples)) if self.raw_samples else None

    def stats(self, t_end: float) -> PerceptionStats:
        missed = sum(1 for vid, since in self._in_range_since.items()
                     if vid not in self._ever_tracked and t_end - since >= self.missed_after_s)
        false_tracks = sum(1 for matched in self._track_ever_matched.values() if not matched)
        return PerceptionStats(self.squared_error_sum_m2, self.error_samples, self.nees_sum, self.nees_samples,
                               missed, false_tracks)
