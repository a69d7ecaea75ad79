"""Perception health: tells the stack when its tracks can no longer be trusted, and why.

Three monitors watch what reaches the tracker, frame by frame:

- ``frozen``: frames that are no newer than the last one (a frozen or replaying sensor);
- ``dropout``: most of the confirmed tracks the sensor must see get no detection, frame after
  frame (a blind sensor), or ``window_miss_rate`` of them over ``window_frames`` with
  ``window_min_expected`` or more tracks expected on average (a partly blind one); a confirmed
  track is expected when it was updated within ``expected_within_s`` and its prediction lies well
  inside a field of view, unoccluded, and missed when no detection fits it and none that fits no track
  lies within the tracker's ``birth_clearance_m`` of it, too near to start a track of its own (a car
  braking harder than its filter follows falls out of its gate, but the sensor still sees it);
- ``noise``: the mean normalised innovation squared (NIS) of the associated detections over
  a window exceeds ``nis_mean_limit`` (a consistent filter's mean is 4, the degrees of freedom),
  or, frame after frame, most detections near the tracks fit none, or ``window_scatter_rate`` of them
  over the window (a sensor noisier than it says). Near is within ``scatter_radius_m`` of a track's
  prediction: clutter and the newcomers of a view that opens (a queue seen round a corner) lie away from
  every track, and in a sparse scene they alone were a third of the detections;
- ``dropout`` too, with no confirmed track to expect: no track confirmed for ``window_frames`` while
  tentative ones are lost unconfirmed at ``window_lost_tentative_rate`` per frame or more and at least
  ``window_min_reborn`` are born again where one was lost, moving as it did (a sensor blind from the start
  sees each car too seldom to confirm it, and sees it again further on; clutter alone comes at 0.3 per
  frame, now and then at twice that for a second or two, and falls anywhere, with any velocity).

Until a track has been confirmed, or the window has run full, perception is not yet ``established``:
an empty road and a blind sensor look alike (the supervisor then forbids lane changes).

Degradation latches: it ends only once the sensor has looked healthy for ``recover_s``
(detections flowing, tracks updated again, NIS back in bounds, tentative tracks no longer lost at
``release_lost_tentative_rate``), so that a sensor that went
blind and then sees an empty road does not pass for a healthy one before it delivers again.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from hierarchy.validation import require_finite

KINDS = ("frozen", "dropout", "noise")


@dataclass(frozen=True)
class HealthConfig:
    stale_frames: int = 3  # frames no newer than the last one before ``frozen``
    dropout_miss_share: float = 0.8  # share of the expected tracks missed in one frame that counts as blind
    dropout_frames: int = 5  # consecutive blind (or scattered) frames before ``dropout`` (or ``noise``)
    scattered_share: float = 0.5  # share of a frame's detections near the tracks that fit none: scattered
    scatter_radius_m: float = 10.0  # fitting no track this near one's prediction is scatter (3 sigmas of noise x10)
    expected_within_s: float = 1.0
    nis_window: int = 200  # associated detections the NIS is averaged over
    nis_mean_limit: float = 8.0  # twice the 4 of a consistent filter: turning traffic alone reaches about 6
    recover_s: float = 1.0
    window_frames: int = 20  # frames of the miss and scatter rates (partial faults)
    window_miss_rate: float = 0.55  # missed / expected over the window that counts as a partial dropout
    window_min_expected: float = 2.0  # tracks expected per frame on average before the miss rate counts (a few
    # tracks may turn away); as a partial dropout loses tracks, fewer are expected, so it must not be set high
    window_scatter_rate: float = 0.35  # scattered / detections near the tracks over the window: noise
    window_min_near: float = 1.0  # detections near the tracks per frame on average before the scatter rate counts
    window_lost_tentative_rate: float = 0.7  # tentative tracks lost unconfirmed per frame, no confirmed one: blind
    release_lost_tentative_rate: float = 0.7  # a degradation ends only with fewer tentative tracks lost per frame
    window_min_reborn: int = 3  # tentative tracks born again where one was lost, over the window: cars, not clutter
    rebirth_radius_m: float = 5.0  # born again: this near where a lost tentative track would be now ...
    rebirth_within_s: float = 2.0  # ... lost no longer ago than this ...
    rebirth_max_velocity_change_mps: float = 1.0  # ... and moving as it did (2.4 sigmas of two readings' difference)

    def __post_init__(self) -> None:
        require_finite(self, ("dropout_miss_share", "scattered_share", "scatter_radius_m", "expected_within_s",
                              "nis_mean_limit", "recover_s", "window_min_expected", "window_min_near",
                              "window_lost_tentative_rate", "release_lost_tentative_rate", "rebirth_radius_m",
                              "rebirth_within_s", "rebirth_max_velocity_change_mps"))
        if not (self.dropout_miss_share <= 1 and self.scattered_share <= 1):
            raise ValueError("HealthConfig: dropout_miss_share and scattered_share must lie in (0, 1]")
        if min(self.stale_frames, self.dropout_frames, self.nis_window) < 1:
            raise ValueError("HealthConfig: stale_frames, dropout_frames and nis_window must be at least 1")


class PerceptionHealth:
    """The monitors of the module docstring; ``fault`` is the kind that made perception degraded, or None."""

    def __init__(self, config: HealthConfig = HealthConfig()):
        self.config = config
        self.reset()

    def reset(self) -> None:
        self.fault: str | None = None
        self.stale_frames = 0
        self._blind_frames = self._scattered_frames = 0
        self._window: deque[tuple[int, int, int, int]] = deque(maxlen=self.config.window_frames)
        self._nis: deque[float] = deque(maxlen=self.config.nis_window)
        self._healthy_since: float | None = None
        self.detected: dict[str, int] = dict.fromkeys(KINDS, 0)
        self._lost_tentative: deque[int] = deque(maxlen=self.config.window_frames)
        self._reborn: deque[int] = deque(maxlen=self.config.window_frames)
        self._frames_unconfirmed = 0  # frames in a row without a confirmed track
        self._frames = 0
        self._ever_confirmed = False

    @property
    def established(self) -> bool:
        """Whether the tracks can tell an empty road from an unseen one yet: a track has been confirmed, or the
        window has run full (see the module docstring)."""
        return self._ever_confirmed or self._frames >= self.config.window_frames

    @property
    def degraded(self) -> bool:
        return self.fault is not None

    def on_stale_frame(self) -> None:
        """A frame no newer than the last one arrived."""
        self.stale_frames += 1
        self._healthy_since = None
        if self.stale_frames >= self.config.stale_frames:
            self._declare("frozen")

    def on_frame(self, t: float, detections: int, expected: int, missed: int, nis: np.ndarray,
                 lost_tentative: int = 0, confirmed: int = 0, scattered: int = 0, reborn: int = 0) -> None:
        """A fresh frame: its detection count, the confirmed tracks expected in it and how many got none, the
        NIS of its associated detections (one per detection that fits a track), the tentative tracks lost
        unconfirmed, the confirmed ones after it, the detections that fit no track though near one, and the new
        ones born where a lost tentative track would be."""
        c = self.config
        self.stale_frames = 0
        self._frames += 1
        self._ever_confirmed = self._ever_confirmed or confirmed > 0
        self._frames_unconfirmed = self._frames_unconfirmed + 1 if confirmed == 0 else 0
        self._lost_tentative.append(lost_tentative)
        self._reborn.append(reborn)
        starved = self._frames_unconfirmed >= c.window_frames and sum(self._reborn) >= c.window_min_reborn and \
            sum(self._lost_tentative) >= c.window_lost_tentative_rate * c.window_frames
        blind = expected > 0 and missed >= c.dropout_miss_share * expected
        self._blind_frames = self._blind_frames + 1 if blind else 0
        # one or two unseen tracks may just have turned away from their prediction: give them twice as long
        blind_frames_needed = c.dropout_frames * (1 if expected >= 3 else 2)
        near = len(nis) + scattered
        scattered_frame = scattered > max(2.0, c.scattered_share * near)
        self._scattered_frames = self._scattered_frames + 1 if scattered_frame else 0
        self._nis.extend(nis.tolist())
        noisy = len(self._nis) == c.nis_window and float(np.mean(self._nis)) > c.nis_mean_limit
        self._window.append((expected, missed, near, scattered))
        expected_n, missed_n, near_n, scattered_n = (sum(column) for column in zip(*self._window))
        miss_rate = missed_n / expected_n if expected_n >= c.window_min_expected * c.window_frames else 0.0
        scatter_rate = scattered_n / near_n if near_n >= c.window_min_near * c.window_frames else 0.0
        # a noisy sensor also makes tracks miss, but its detections still come, scattered: noise first
        if noisy or self._scattered_frames >= c.dropout_frames or scatter_rate >= c.window_scatter_rate:
            self._declare("noise")
        elif self._blind_frames >= blind_frames_needed or miss_rate >= c.window_miss_rate or starved:
            self._declare("dropout")
        # trusted again only once the rates are well below their limits, not just under them, and tentative tracks
        # no longer die unconfirmed as fast as a blind sensor's do (a partial dropout that lost every confirmed track
        # expects none and still delivers a detection or two a frame)
        calm = miss_rate < 0.5 * c.window_miss_rate and scatter_rate < 0.5 * c.window_scatter_rate and \
            sum(self._lost_tentative) < c.release_lost_tentative_rate * c.window_frames
        healthy = not (blind or scattered_frame or noisy or starved) and calm and \
            (detections > 0 if expected == 0 else missed < expected)
        if not healthy:
            self._healthy_since = None
            return
        if self._healthy_since is None:
            self._healthy_since = t
        if self.fault is not None and t - self._healthy_since >= c.recover_s - 1e-9:
            self.fault = None

    def _declare(self, kind: str) -> None:
        if self.fault is None:
            self.detected[kind] += 1
        self.fault = kind
        self._healthy_since = None
