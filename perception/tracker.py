"""Multi-object tracker: batched Kalman filters, global nearest-neighbour association.

The motion model is constant velocity (``motion_model="cv"``) or an IMM of constant velocity
and two coordinated turns (``"imm"``, ``perception.imm``: for traffic turning at junctions);
association, gating and the tracks handed on use the (combined) mean and covariance.

Association minimises the total squared Mahalanobis distance (Hungarian assignment)
among pairs inside the chi-square gate. A new track is tentative until it has been
updated in M of its last N frames; a confirmed track coasts on predictions through
missed frames up to ``coast_s`` and is then deleted. Frames whose measurements are not
finite are dropped row by row and counted; a frame that is no newer than the last one
(a frozen sensor) is not used. A turn signal read on a track starts a run that lasts while
it is not read dark for longer than ``indicator_hold_s`` (a blinker's dark half, a missed
reading); a track shows the signal, and how long its run has lasted, within that hold of the
last reading that saw it lit. ``perception.health`` watches every frame and says when
perception is degraded (frozen, blind or noisy sensor).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from hierarchy.types import Track
from hierarchy.validation import require_finite
from perception import imm, kalman
from perception.health import HealthConfig, PerceptionHealth
from perception.imm import ImmConfig
from perception.sensor import DetectionFrame

MOTION_MODELS = ("cv", "imm")


@dataclass(frozen=True)
class TrackerConfig:
    accel_variance_m2ps4: float = 4.0
    gate_chi2: float = 18.47  # 99.9 % of chi-square with 4 degrees of freedom
    birth_clearance_m: float = 2.0
    confirm_hits: int = 3
    confirm_window: int = 4
    coast_s: float = 1.5
    size_smoothing: float = 0.2
    heading_min_speed_mps: float = 1.0  # a track faster than this shows its heading; a slower one's is its boxes'
    indicator_hold_s: float = 0.5
    health: HealthConfig = field(default_factory=HealthConfig)
    motion_model: str = "imm"
    imm: ImmConfig = field(default_factory=ImmConfig)

    def __post_init__(self) -> None:
        if self.motion_model not in MOTION_MODELS:
            raise ValueError(f"TrackerConfig: unknown motion_model '{self.motion_model}': use {', '.join(MOTION_MODELS)}")
        if not 1 <= self.confirm_hits <= self.confirm_window:
            raise ValueError(f"TrackerConfig: need 1 <= confirm_hits <= confirm_window, got "
                             f"{self.confirm_hits} of {self.confirm_window}")
        require_finite(self, ("accel_variance_m2ps4", "gate_chi2", "coast_s", "indicator_hold_s"))


def _near_any(points: np.ndarray, others: np.ndarray, radius_m: float) -> np.ndarray:
    """Which of ``points`` lie within ``radius_m`` of any of ``others`` (positions in their first two columns)."""
    if not len(points) or not len(others):
        return np.zeros(len(points), dtype=bool)
    distance = np.hypot(points[:, None, 0] - others[None, :, 0], points[:, None, 1] - others[None, :, 1])
    return distance.min(axis=1) < radius_m


class MultiObjectTracker:
    """Tracks in arrays: mean (n, 4), covariance (n, 4, 4), and their bookkeeping."""

    def __init__(self, config: TrackerConfig = TrackerConfig()):
        self.config = config
        self.health = PerceptionHealth(config.health)
        self.reset()

    def reset(self) -> None:
        self.x = np.zeros((0, 4))
        self.P = np.zeros((0, 4, 4))
        modes = self.config.imm.modes
        self.xm, self.Pm, self.mu = np.zeros((0, modes, 4)), np.zeros((0, modes, 4, 4)), np.zeros((0, modes))
        self.size = np.zeros((0, 2))
        self.heading = np.zeros(0)
        self.indicator, self.indicator_since, self.indicator_seen = np.zeros(0, dtype=int), np.zeros(0), np.zeros(0)
        self.ids = np.zeros(0, dtype=int)
        self.born = np.zeros(0)
        self.updated = np.zeros(0)
        self.hits = np.zeros((0, self.config.confirm_window), dtype=bool)
        self.frames = np.zeros(0, dtype=int)
        self.confirmed = np.zeros(0, dtype=bool)
        self.t: float | None = None
        self._lost = np.zeros((0, 5))  # tentative tracks lost unconfirmed: t, x, y, vx, vy
        self._ahead: tuple[float, tuple[np.ndarray, ...]] | None = None  # confirmed_tracks' prediction, for step
        self._next_id = 0
        self.rejected_measurements = 0
        self.health.reset()

    @property
    def degraded(self) -> bool:
        """True while the health monitors distrust the sensor (see ``perception.health``)."""
        return self.health.degraded

    @property
    def established(self) -> bool:
        """Whether the tracks can tell an empty road from an unseen one yet (``perception.health``)."""
        return self.health.established

    def _keep(self, mask: np.ndarray) -> None:
        for name in ("x", "P", "xm", "Pm", "mu", "size", "heading", "indicator", "indicator_since", "indicator_seen",
                     "ids", "born", "updated", "hits", "frames", "confirmed"):
            setattr(self, name, getattr(self, name)[mask])

    def step(self, frame: DetectionFrame | None,
             in_view: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None) -> None:
        """Use one frame: predict to its time, associate, update, confirm, delete, start new tracks.

        ``in_view(positions, widths)`` tells which predicted tracks the sensor must have seen (for the
        health monitors); without it, every confirmed track updated within ``expected_within_s`` is expected."""
        ahead, self._ahead = self._ahead, None
        if frame is None:
            return
        if self.t is not None and frame.t <= self.t:
            self.health.on_stale_frame()
            return
        z, size, R = frame.z, frame.size, frame.covariance
        indicators = frame.indicators if frame.indicators is not None else np.zeros(len(z), dtype=int)
        box_yaw = frame.box_yaw if frame.box_yaw is not None else np.full(len(z), np.nan)
        finite = np.isfinite(z).all(axis=1) & np.isfinite(size).all(axis=1)
        if not finite.all():
            self.rejected_measurements += int(np.count_nonzero(~finite))
            z, size, indicators, box_yaw = z[finite], size[finite], indicators[finite], box_yaw[finite]
        c = self.config
        if self.t is not None and len(self.x):
            # the tracks handed on at the last tick were predicted to this frame's time already
            predicted = ahead[1] if ahead is not None and ahead[0] == frame.t else self._predicted(frame.t - self.t)
            self.x, self.P, self.xm, self.Pm, self.mu = predicted
        self.t = frame.t
        expected = self.confirmed & (frame.t - self.updated <= c.health.expected_within_s + 1e-9)
        if in_view is not None and expected.any():
            expected &= in_view(self.x[:, :2], self.size[:, 1])
        assigned_tracks, assigned_dets, near_a_track, nis = self._associate(z, R)
        unmatched = np.ones(len(z), dtype=bool)
        unmatched[assigned_dets] = False
        unassigned = z[unmatched]
        scattered = self._scattered(unassigned)
        # a car seen outside its track's gate (braking harder than the filter follows) yet too near it to start a
        # track of its own is not one the sensor missed
        seen = _near_any(self.x, unassigned, c.birth_clearance_m)
        hit = np.zeros(len(self.x), dtype=bool)
        if len(assigned_tracks):
            self._update(assigned_tracks, z[assigned_dets], np.broadcast_to(R, (len(assigned_tracks), 4, 4)))
            self.size[assigned_tracks] += c.size_smoothing * (size[assigned_dets] - self.size[assigned_tracks])
            self.updated[assigned_tracks] = frame.t
            hit[assigned_tracks] = True
            self._remember_headings(assigned_tracks, box_yaw[assigned_dets])
            self._read_indicators(assigned_tracks, indicators[assigned_dets], frame.t)
        self.hits = np.hstack([self.hits[:, 1:], hit[:, None]])
        self.frames += 1
        hits = self.hits.sum(axis=1)
        self.confirmed |= hits >= c.confirm_hits
        # a tentative track goes once it can no longer reach M of N; a confirmed one once it coasted too long
        hopeless = (self.frames - hits > c.confirm_window - c.confirm_hits) | (self.frames >= c.confirm_window)
        expired = np.where(self.confirmed, frame.t - self.updated > c.coast_s, hopeless)
        lost = expired & ~self.confirmed
        # a detection inside a track's gate, or within birth_clearance_m of a confirmed track, is no new object
        fresh = unmatched & ~near_a_track & ~self._near_confirmed(z)
        reborn = self._reborn(z[fresh], frame.t)
        if lost.any():
            self._lost = np.vstack([self._lost, np.column_stack([np.full(np.count_nonzero(lost), frame.t),
                                                                 self.x[lost]])])
        keep = ~expired & ~self._duplicates()
        if not keep.all():
            self._keep(keep)
        self.health.on_frame(frame.t, len(z), int(expected.sum()), int((expected & ~hit & ~seen).sum()), nis,
                             int(np.count_nonzero(lost)), int(np.count_nonzero(self.confirmed)), scattered, reborn)
        self._start_tracks(np.flatnonzero(fresh), z, size, indicators, R, frame.t)

    def _read_indicators(self, tracks: np.ndarray, readings: np.ndarray, t: float) -> None:
        """A signal read continues the track's run of it, or starts one (none before, or the other side); read
        dark more than ``indicator_hold_s`` after it was last read lit, the run ends. Frames that miss the track
        (occluded behind the car ahead in a queue) neither continue nor end it."""
        lit = readings != 0
        starts = lit & (readings != self.indicator[tracks])
        self.indicator_since[tracks[starts]] = t
        self.indicator[tracks[lit]] = readings[lit]
        self.indicator_seen[tracks[lit]] = t
        self.indicator[tracks[~lit & (t - self.indicator_seen[tracks] > self.config.indicator_hold_s)]] = 0

    def _remember_headings(self, tracks: np.ndarray, box_yaw: np.ndarray) -> None:
        """Each moving track's heading from its velocity; a standing one's follows the orientation of its boxes (the
        way it last moved where none is measured): creeping in a queue, a car's velocity says little of how it lies,
        and one stopped halfway through a lane change lies across the line."""
        moving = np.hypot(self.x[:, 2], self.x[:, 3]) > self.config.heading_min_speed_mps
        self.heading[moving] = np.arctan2(self.x[moving, 3], self.x[moving, 2])
        measured = ~moving[tracks] & np.isfinite(box_yaw)
        tracks, box_yaw = tracks[measured], box_yaw[measured]
        known = np.isfinite(self.heading[tracks])
        # a box has no front: of its two ways, the one nearer the heading so far
        turn = np.remainder(box_yaw - self.heading[tracks] + 0.5 * np.pi, np.pi) - 0.5 * np.pi
        self.heading[tracks] = np.where(known, self.heading[tracks] + self.config.size_smoothing * turn, box_yaw)

    def _predicted(self, dt: float) -> tuple[np.ndarray, ...]:
        """Every track's filter ``dt`` seconds on: x, P, and the IMM's mode means, covariances and probabilities."""
        c = self.config
        if c.motion_model == "imm":
            xm, Pm, mu = imm.predict(self.xm, self.Pm, self.mu, dt, c.accel_variance_m2ps4, c.imm)
            return *imm.combine(xm, Pm, mu), xm, Pm, mu
        return *kalman.predict(self.x, self.P, dt, c.accel_variance_m2ps4), self.xm, self.Pm, self.mu

    def _update(self, tracks: np.ndarray, z: np.ndarray, R: np.ndarray) -> None:
        if self.config.motion_model == "imm":
            xm, Pm, mu = imm.update(self.xm[tracks], self.Pm[tracks], self.mu[tracks], z, R)
            self.xm[tracks], self.Pm[tracks], self.mu[tracks] = xm, Pm, mu
            self.x[tracks], self.P[tracks] = imm.combine(xm, Pm, mu)
        else:
            self.x[tracks], self.P[tracks] = kalman.update(self.x[tracks], self.P[tracks], z, R)

    def _associate(self, z: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Assigned (track, detection) index pairs, which detections lie inside any track's gate, and the
        normalised innovation squared of each assigned pair."""
        none = np.zeros(0, dtype=int)
        if not len(self.x) or not len(z):
            return none, none, np.zeros(len(z), dtype=bool), np.zeros(0)
        d2 = kalman.mahalanobis_sq(self.x, self.P, z, R)
        gated = d2 <= self.config.gate_chi2
        rows, cols = linear_sum_assignment(np.where(gated, d2, 1e6))
        keep = gated[rows, cols]
        return rows[keep], cols[keep], gated.any(axis=0), d2[rows[keep], cols[keep]]

    def _scattered(self, unassigned: np.ndarray) -> int:
        """Of the detections that fit no track, those within ``scatter_radius_m`` of one's prediction: a noisy
        sensor's scatter, not the clutter and newcomers that appear away from every track."""
        return int(np.count_nonzero(_near_any(unassigned, self.x, self.config.health.scatter_radius_m)))

    def _reborn(self, z: np.ndarray, t: float) -> int:
        """New detections within ``rebirth_radius_m`` of where a tentative track lost in the last ``rebirth_within_s``
        would be now, and within ``rebirth_max_velocity_change_mps`` of its velocity: a car seen too seldom to confirm,
        seen again (clutter falls anywhere, with any velocity)."""
        c = self.config.health
        self._lost = self._lost[t - self._lost[:, 0] <= c.rebirth_within_s]
        predicted = self._lost[:, 1:3] + self._lost[:, 3:5] * (t - self._lost[:, :1])
        off_prediction = np.hypot(z[:, None, 0] - predicted[None, :, 0], z[:, None, 1] - predicted[None, :, 1])
        velocity_change = np.hypot(z[:, None, 2] - self._lost[None, :, 3], z[:, None, 3] - self._lost[None, :, 4])
        again = (off_prediction < c.rebirth_radius_m) & (velocity_change < c.rebirth_max_velocity_change_mps)
        return int(np.count_nonzero(again.any(axis=1)))

    def _near_confirmed(self, z: np.ndarray) -> np.ndarray:
        return _near_any(z, self.x[self.confirmed], self.config.birth_clearance_m)

    def _duplicates(self) -> np.ndarray:
        """Younger tracks that follow the same object as an older confirmed one (within a metre and 1 m/s)."""
        n = len(self.x)
        if n < 2:
            return np.zeros(n, dtype=bool)
        x = self.x
        def near(i: int, j: int) -> np.ndarray:
            return (x[:, None, i] - x[None, :, i]) ** 2 + (x[:, None, j] - x[None, :, j]) ** 2 < 1.0
        candidates = near(0, 1) & (self.born[None, :] < self.born[:, None]) & self.confirmed[None, :]
        if not candidates.any():  # as nearly always: no two tracks within a metre
            return np.zeros(n, dtype=bool)
        return np.any(candidates & near(2, 3), axis=1)

    def _start_tracks(self, detections: np.ndarray, z: np.ndarray, size: np.ndarray, indicators: np.ndarray,
                      R: np.ndarray, t: float) -> None:
        n = len(detections)
        if not n:
            return
        window = self.config.confirm_window
        hits = np.zeros((n, window), dtype=bool)
        hits[:, -1] = True
        self.x = np.vstack([self.x, z[detections]])
        self.P = np.concatenate([self.P, np.broadcast_to(R, (n, 4, 4))])
        modes = self.config.imm.modes
        self.xm = np.concatenate([self.xm, np.repeat(z[detections][:, None], modes, axis=1)])
        self.Pm = np.concatenate([self.Pm, np.broadcast_to(R, (n, modes, 4, 4))])
        self.mu = np.vstack([self.mu, np.broadcast_to(self.config.imm.initial_probabilities(), (n, modes))])
        self.size = np.vstack([self.size, size[detections]])
        self.heading = np.concatenate([self.heading, np.full(n, np.nan)])
        self.indicator = np.concatenate([self.indicator, indicators[detections]])
        self.indicator_since = np.concatenate([self.indicator_since, np.full(n, t)])
        self.indicator_seen = np.concatenate([self.indicator_seen, np.full(n, t)])
        self.ids = np.concatenate([self.ids, self._next_id + np.arange(n)])
        self._next_id += n
        self.born = np.concatenate([self.born, np.full(n, t)])
        self.updated = np.concatenate([self.updated, np.full(n, t)])
        self.hits = np.vstack([self.hits, hits])
        self.frames = np.concatenate([self.frames, np.ones(n, dtype=int)])
        self.confirmed = np.concatenate([self.confirmed, np.zeros(n, dtype=bool)])

    def confirmed_tracks(self, t: float) -> list[Track]:
        """Confirmed tracks predicted to time ``t`` (the filters themselves stay at the last frame)."""
        index = np.flatnonzero(self.confirmed)
        if not len(index) or self.t is None:
            return []
        c = self.config
        if t <= self.t:
            x, P = self.x[index], self.P[index]
        else:
            predicted = self._predicted(t - self.t)
            self._ahead = (t, predicted)  # where the next frame's step starts when that frame is of time t
            x, P = predicted[0][index], predicted[1][index]
        lit = (self.indicator[index] != 0) & (t - self.indicator_seen[index] <= c.indicator_hold_s + 1e-9)
        indicator = np.where(lit, self.indicator[index], 0)
        indicator_on_s = np.where(lit, t - self.indicator_since[index], 0.0)
        turn_rate = imm.turn_rate_radps(self.mu[index], c.imm) if c.motion_model == "imm" else np.zeros(len(index))
        columns = zip(self.ids[index].tolist(), self.size[index].tolist(), (t - self.born[index]).tolist(),
                      self.updated[index].tolist(), self.heading[index].tolist(), indicator.tolist(),
                      indicator_on_s.tolist(), turn_rate.tolist())
        return [Track.of_fields(track_id=track_id, mean=x[k], covariance=P[k], length_m=size[0], width_m=size[1],
                                age_s=age, last_update_s=updated, heading_rad=heading, indicator=lit_side,
                                indicator_on_s=on_s, turn_rate_radps=rate)
                for k, (track_id, size, age, updated, heading, lit_side, on_s, rate) in enumerate(columns)]

