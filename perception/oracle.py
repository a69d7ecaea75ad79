"""The ground-truth oracle: passes SUMO's exact state through as tracks (for ablations, not realism)."""

from __future__ import annotations

import numpy as np

from hierarchy.types import GroundTruth, Track

_ZERO_COVARIANCE = np.zeros((4, 4))
_ZERO_COVARIANCE.setflags(write=False)


class GroundTruthOracle:
    """Exact tracks with zero covariance; SUMO ids become our own track ids, numbered as first seen."""

    name = "oracle"
    degraded = False

    def __init__(self) -> None:
        self._ids: dict[str, int] = {}
        self._first_seen: dict[str, float] = {}
        self._signal_since: dict[str, tuple[int, float]] = {}  # each vehicle's turn signal and since when

    def reset(self) -> None:
        self._ids.clear()
        self._first_seen.clear()
        self._signal_since.clear()

    def update(self, ground_truth: GroundTruth, t: float) -> list[Track]:
        tracks = []
        gt = ground_truth
        velocity = gt.speed_mps[:, None] * np.stack([np.cos(gt.yaw), np.sin(gt.yaw)], axis=1)
        for i, (sumo_id, signal) in enumerate(zip(gt.ids, gt.turn_signals.tolist())):
            track_id = self._ids.setdefault(sumo_id, len(self._ids))
            first = self._first_seen.setdefault(sumo_id, t)
            shown = self._signal_since.get(sumo_id)
            if shown is None or shown[0] != signal:
                self._signal_since[sumo_id] = shown = (signal, t)
            since = shown[1]
            tracks.append(Track(track_id=track_id, mean=np.concatenate([gt.xy[i], velocity[i]]),
                                covariance=_ZERO_COVARIANCE, length_m=float(gt.length_m[i]),
                                width_m=float(gt.width_m[i]), age_s=t - first, last_update_s=t,
                                heading_rad=float(gt.yaw[i]), indicator=signal,
                                indicator_on_s=t - since if signal else 0.0))
        return tracks
