"""Episode metrics: one definition (DESIGN.md) used by run, eval, tests and benchmarks.

A ``MetricsRecorder`` accumulates raw sums during an episode into an ``EpisodeSummary``;
``summarize`` turns one or more summaries into the metrics object, where a metric
that does not apply is ``None`` (JSON null), never missing.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hierarchy.types import EgoState, GroundTruth, Maneuver, Trajectory
from perception.metrics import PerceptionStats

METRIC_KEYS = (
    "episodes", "distance_km", "duration_s", "goal_reached_rate", "time_to_goal_s", "collisions", "collisions_at_fault",
    "collisions_by_reason", "sumo_lane_contacts",
    "collisions_per_100km", "mean_speed_mps", "lane_changes_per_km", "overtakes_on_right_per_km", "time_share_by_lane",
    "aborted_lane_changes", "overrides_per_km",
    "overrides_by_reason", "give_way_s_by_reason", "tactical_decisions", "choice_replaced_share",
    "choices_replaced_by_reason",
    "aeb_activations", "degraded_s", "actuator_fault_s", "minimal_risk_maneuvers",
    "red_light_violations", "reroutes",
    "rms_jerk_long_mps3", "rms_jerk_lat_mps3",
    "peak_lat_accel_mps2", "tracking_rms_m", "mpc_solve_ms_p50", "mpc_solve_ms_p99", "controller_fallbacks",
    "track_rmse_m", "nees_mean", "missed_objects", "false_tracks", "accuracy",
)

# histograms kept beside the metrics: the ego's speed every tick, its time headway to the track ahead in its lane
SPEED_BIN_MPS, SPEED_BINS = 1.0, 40  # 0 to 40 m/s; the last bin holds everything faster
HEADWAY_BIN_S, HEADWAY_BINS = 0.25, 16  # 0 to 4 s; the last bin holds everything longer

# the others are counts (or seconds) by reason and shares by lane
SCALAR_METRIC_KEYS = tuple(k for k in METRIC_KEYS if not k.endswith(("_by_reason", "_by_lane")))

# measurements of the machine, not of the run: the only metrics that differ between two runs of one seed
TIMING_KEYS = ("mpc_solve_ms_p50", "mpc_solve_ms_p99")


def reproducible_part(metrics: dict[str, Any]) -> dict[str, Any]:
    """The metrics without the timing figures: equal, bit for bit, for equal seeds."""
    return {k: v for k, v in metrics.items() if k not in TIMING_KEYS}


def lateral_error_m(ego: EgoState, trajectory: Trajectory) -> float:
    """Signed lateral distance of the ego from the reference's first sample (the reference at this instant)."""
    yaw0 = trajectory.yaw[0]
    return float(-(ego.x - trajectory.x[0]) * math.sin(yaw0) + (ego.y - trajectory.y[0]) * math.cos(yaw0))


@dataclass(frozen=True)
class EpisodeSummary:
    """Raw totals of one episode, enough to aggregate any number of episodes exactly."""

    outcome: str
    goal_reached: bool
    distance_m: float
    duration_s: float
    collisions: int
    collisions_at_fault: int
    sumo_lane_contacts: int
    lane_changes: int
    aborted_lane_changes: int
    overrides_by_reason: dict[str, int]
    aeb_activations: int
    degraded_s: float
    actuator_fault_s: float
    minimal_risk_maneuvers: int
    red_light_violations: int
    jerk_long_sq_sum: float
    jerk_lat_sq_sum: float
    jerk_samples: int
    peak_lat_accel_mps2: float
    tracking_sq_sum_m2: float
    tracking_samples: int
    solve_ms: tuple[float, ...]
    controller_fallbacks: int
    overtaken: int
    perception: PerceptionStats | None = None
    reroutes: int = 0
    tactical_decisions: int = 0
    choices_replaced: dict[str, int] = field(default_factory=dict)  # the policy's choice, replaced: by reason
    collisions_by_kind: dict[str, int] = field(default_factory=dict)  # "kind" or "kind (at fault)"
    speed_counts: tuple[int, ...] = ()  # ticks per speed bin (SPEED_BIN_MPS wide)
    headway_counts: tuple[int, ...] = ()  # ticks with a track ahead (moving faster than 1 m/s), per headway bin
    give_way_s: dict[str, float] = field(default_factory=dict)  # time under a give-way, by its reason
    overtakes_on_right: int = 0  # vehicles passed while they drove in a lane left of the ego's, on its edge
    lane_ticks: dict[int, int] = field(default_factory=dict)  # ticks per lane index (0 = rightmost)


@dataclass
class MetricsRecorder:
    """Accumulates one episode, tick by tick."""

    dt_s: float
    distance_m: float = 0.0
    duration_s: float = 0.0
    lane_changes: int = 0
    aborted_lane_changes: int = 0
    aeb_activations: int = 0
    degraded_s: float = 0.0
    actuator_fault_s: float = 0.0
    minimal_risk_maneuvers: int = 0
    overrides: Counter = field(default_factory=Counter)
    give_way_s: Counter = field(default_factory=Counter)
    lane_ticks: Counter = field(default_factory=Counter)
    overtakes_on_right: int = 0
    jerk_long_sq_sum: float = 0.0
    jerk_lat_sq_sum: float = 0.0
    jerk_samples: int = 0
    peak_lat_accel_mps2: float = 0.0
    tracking_sq_sum_m2: float = 0.0
    tracking_samples: int = 0
    solve_ms: list = field(default_factory=list)
    controller_fallbacks: int = 0
    tactical_decisions: int = 0
    supervisor_replaced: int = 0
    speed_counts: list = field(default_factory=lambda: [0] * SPEED_BINS)
    headway_counts: list = field(default_factory=lambda: [0] * HEADWAY_BINS)
    _prev: EgoState | None = None
    _braking: bool = False
    _minimal_risk: bool = False
    _giving_way: str | None = None
    _prev_lat_accel: float | None = None
    _first_side: dict = field(default_factory=dict)
    _last_side: dict = field(default_factory=dict)

    def on_tick(self, ego: EgoState, tracking_error_m: float | None, decision, command, ground_truth: GroundTruth,
                aborted: bool = False, emergency_braking: bool = False, degraded: bool = False,
                minimal_risk: bool = False, actuator_fault: bool = False, giving_way: str | None = None,
                gap_ahead_m: float | None = None) -> None:
        """Record the ego's state before this tick's command, the tick's decision, command and overrides;
        ``giving_way``: the reason of the give-way in force, if one is; ``gap_ahead_m``: to the track ahead in the
        ego's lane, bumper to bumper, if there is one."""
        dt = self.dt_s
        self.speed_counts[min(int(max(ego.speed_mps, 0.0) / SPEED_BIN_MPS), SPEED_BINS - 1)] += 1
        if gap_ahead_m is not None and ego.speed_mps > 1.0:
            headway_s = max(gap_ahead_m, 0.0) / ego.speed_mps
            self.headway_counts[min(int(headway_s / HEADWAY_BIN_S), HEADWAY_BINS - 1)] += 1
        self.duration_s += dt
        self.distance_m += ego.speed_mps * dt
        if self._prev is not None:
            yaw_rate = math.remainder(ego.yaw - self._prev.yaw, math.tau) / dt
            lat_accel = ego.speed_mps * yaw_rate
            self.peak_lat_accel_mps2 = max(self.peak_lat_accel_mps2, abs(lat_accel))
            if self._prev_lat_accel is not None:
                self.jerk_long_sq_sum += ((ego.accel_mps2 - self._prev.accel_mps2) / dt) ** 2
                self.jerk_lat_sq_sum += ((lat_accel - self._prev_lat_accel) / dt) ** 2
                self.jerk_samples += 1
            self._prev_lat_accel = lat_accel
        self._prev = ego
        if tracking_error_m is not None:  # None: no reference to track (SUMO drives the ego)
            self.tracking_sq_sum_m2 += tracking_error_m ** 2
            self.tracking_samples += 1
        if decision is not None:
            self.tactical_decisions += 1
            if decision.approved is not Maneuver.KEEP_LANE:
                self.lane_changes += 1
            if decision.override_reason is not None:
                self.overrides[decision.override_reason] += 1
                self.supervisor_replaced += 1
        if aborted:
            self.aborted_lane_changes += 1
            self.overrides["lane_change_abort"] += 1
        if emergency_braking and not self._braking:
            self.aeb_activations += 1
            self.overrides["aeb"] += 1
        self._braking = emergency_braking
        self.degraded_s += dt if degraded else 0.0
        self.actuator_fault_s += dt if actuator_fault else 0.0
        if minimal_risk and not self._minimal_risk:
            self.minimal_risk_maneuvers += 1
            self.overrides["minimal_risk"] += 1
        self._minimal_risk = minimal_risk
        if giving_way is not None:
            self.give_way_s[giving_way] += dt
            if self._giving_way is None:
                self.overrides["give_way"] += 1
        self._giving_way = giving_way
        if command.solve_ms is not None:
            self.solve_ms.append(command.solve_ms)
        self.controller_fallbacks += int(command.fallback)
        if ego.lane_index is not None and not (ego.lane_id or "").startswith(":"):
            self.lane_ticks[ego.lane_index] += 1
        self._record_sides(ego, ground_truth)

    def _record_sides(self, ego: EgoState, gt: GroundTruth) -> None:
        """Which vehicles are ahead of the ego (along its heading) and which behind, for overtakes; a vehicle the ego
        passes while it drives in a lane left of the ego's on the same edge is an overtake on the right."""
        if not len(gt):
            return
        ahead = (gt.xy[:, 0] - ego.x) * math.cos(ego.yaw) + (gt.xy[:, 1] - ego.y) * math.sin(ego.yaw) > 0
        edge, _, index = (ego.lane_id or "").rpartition("_")
        for vid, is_ahead, lane_id in zip(gt.ids, ahead, gt.lane_ids):
            self._first_side.setdefault(vid, bool(is_ahead))
            if self._last_side.get(vid) and not is_ahead and edge and not edge.startswith(":"):
                other_edge, _, other_index = lane_id.rpartition("_")
                self.overtakes_on_right += other_edge == edge and int(other_index) > int(index)
            self._last_side[vid] = bool(is_ahead)

    def finish(self, outcome: str, collisions: Sequence, red_light_violations: int,
               perception: PerceptionStats | None = None, sumo_lane_contacts: int = 0, reroutes: int = 0,
               policy_replaced: Mapping[str, int] | None = None) -> EpisodeSummary:
        """The episode's totals; ``policy_replaced``: the policy's own count of choices it did not make itself
        (a learned policy's masked or non-finite cases, decided by its fallback)."""
        overtaken = sum(1 for vid, first in self._first_side.items() if first and not self._last_side[vid])
        replaced = {**(policy_replaced or {}), "supervisor": self.supervisor_replaced}
        return EpisodeSummary(
            outcome=outcome, goal_reached=outcome == "goal", distance_m=self.distance_m, duration_s=self.duration_s,
            collisions=len(collisions), collisions_at_fault=sum(1 for c in collisions if c.ego_at_fault),
            sumo_lane_contacts=sumo_lane_contacts,
            lane_changes=self.lane_changes, aborted_lane_changes=self.aborted_lane_changes,
            overrides_by_reason=dict(self.overrides), aeb_activations=self.aeb_activations,
            degraded_s=self.degraded_s, actuator_fault_s=self.actuator_fault_s,
            minimal_risk_maneuvers=self.minimal_risk_maneuvers,
            red_light_violations=red_light_violations, jerk_long_sq_sum=self.jerk_long_sq_sum,
            jerk_lat_sq_sum=self.jerk_lat_sq_sum, jerk_samples=self.jerk_samples,
            peak_lat_accel_mps2=self.peak_lat_accel_mps2, tracking_sq_sum_m2=self.tracking_sq_sum_m2,
            tracking_samples=self.tracking_samples, solve_ms=tuple(self.solve_ms),
            controller_fallbacks=self.controller_fallbacks, overtaken=overtaken, perception=perception,
            reroutes=reroutes, tactical_decisions=self.tactical_decisions,
            choices_replaced={k: v for k, v in replaced.items() if v},
            collisions_by_kind=dict(Counter(f"{c.kind} (at fault)" if c.ego_at_fault else c.kind for c in collisions)),
            speed_counts=tuple(self.speed_counts), headway_counts=tuple(self.headway_counts),
            give_way_s=dict(self.give_way_s), overtakes_on_right=self.overtakes_on_right,
            lane_ticks=dict(self.lane_ticks))


def _per_km(count: float, km: float) -> float | None:
    return count / km if km > 0 else None


def _rms(sq_sum: float, n: int) -> float | None:
    return math.sqrt(sq_sum / n) if n else None


def distributions(episodes: Iterable[EpisodeSummary]) -> dict[str, dict[str, Any]]:
    """The ego's speed and time-headway histograms over the episodes (tick counts per bin)."""
    eps = list(episodes)

    def total(name: str, bins: int) -> list[int]:
        return [int(sum(getattr(e, name)[k] for e in eps if getattr(e, name))) for k in range(bins)]

    return {"speed_mps": {"bin_width": SPEED_BIN_MPS, "counts": total("speed_counts", SPEED_BINS)},
            "time_headway_s": {"bin_width": HEADWAY_BIN_S, "counts": total("headway_counts", HEADWAY_BINS)}}


def summarize(episodes: Iterable[EpisodeSummary]) -> dict[str, Any]:
    """The metrics object over one or more episodes (sums, then rates)."""
    eps = list(episodes)
    if not eps:
        raise ValueError("summarize needs at least one episode")
    km = sum(e.distance_m for e in eps) / 1000.0
    duration = sum(e.duration_s for e in eps)
    collisions = sum(e.collisions for e in eps)
    overrides: Counter = Counter()
    replaced: Counter = Counter()
    collided: Counter = Counter()
    give_way_s: Counter = Counter()
    lane_ticks: Counter = Counter()
    for e in eps:
        lane_ticks.update(e.lane_ticks)
        overrides.update(e.overrides_by_reason)
        give_way_s.update(e.give_way_s)
        replaced.update(e.choices_replaced)
        collided.update(e.collisions_by_kind)
    decisions = sum(e.tactical_decisions for e in eps)
    solve = np.concatenate([np.asarray(e.solve_ms, dtype=float) for e in eps])
    overtaken = sum(e.overtaken for e in eps)
    stats = [e.perception for e in eps if e.perception is not None]
    metrics = {
        "episodes": len(eps),
        "distance_km": km,
        "duration_s": duration,
        "goal_reached_rate": sum(e.goal_reached for e in eps) / len(eps),
        "time_to_goal_s": float(np.mean(arrived)) if (arrived := [e.duration_s for e in eps if e.goal_reached]) else None,
        "collisions": collisions,
        "collisions_at_fault": sum(e.collisions_at_fault for e in eps),
        "collisions_by_reason": dict(sorted(collided.items())),
        "sumo_lane_contacts": sum(e.sumo_lane_contacts for e in eps),
        "collisions_per_100km": _per_km(100.0 * collisions, km),
        "mean_speed_mps": km * 1000.0 / duration if duration > 0 else None,
        "lane_changes_per_km": _per_km(sum(e.lane_changes for e in eps), km),
        "overtakes_on_right_per_km": _per_km(sum(e.overtakes_on_right for e in eps), km),
        "time_share_by_lane": {str(k): v / sum(lane_ticks.values()) for k, v in sorted(lane_ticks.items())},
        "aborted_lane_changes": sum(e.aborted_lane_changes for e in eps),
        "overrides_per_km": _per_km(sum(overrides.values()), km),
        "overrides_by_reason": dict(sorted(overrides.items())),
        "give_way_s_by_reason": {k: round(v, 6) for k, v in sorted(give_way_s.items())},
        "tactical_decisions": decisions,
        "choice_replaced_share": sum(replaced.values()) / decisions if decisions else None,
        "choices_replaced_by_reason": dict(sorted(replaced.items())),
        "aeb_activations": sum(e.aeb_activations for e in eps),
        "degraded_s": sum(e.degraded_s for e in eps),
        "actuator_fault_s": sum(e.actuator_fault_s for e in eps),
        "minimal_risk_maneuvers": sum(e.minimal_risk_maneuvers for e in eps),
        "red_light_violations": sum(e.red_light_violations for e in eps),
        "reroutes": sum(e.reroutes for e in eps),
        "rms_jerk_long_mps3": _rms(sum(e.jerk_long_sq_sum for e in eps), sum(e.jerk_samples for e in eps)),
        "rms_jerk_lat_mps3": _rms(sum(e.jerk_lat_sq_sum for e in eps), sum(e.jerk_samples for e in eps)),
        "peak_lat_accel_mps2": max(e.peak_lat_accel_mps2 for e in eps),
        "tracking_rms_m": _rms(sum(e.tracking_sq_sum_m2 for e in eps), sum(e.tracking_samples for e in eps)),
        "mpc_solve_ms_p50": float(np.percentile(solve, 50)) if solve.size else None,
        "mpc_solve_ms_p99": float(np.percentile(solve, 99)) if solve.size else None,
        "controller_fallbacks": sum(e.controller_fallbacks for e in eps),
        "track_rmse_m": _rms(sum(s.squared_error_sum_m2 for s in stats), sum(s.error_samples for s in stats)),
        "nees_mean": (sum(s.nees_sum for s in stats) / n) if (n := sum(s.nees_samples for s in stats)) else None,
        "missed_objects": sum(s.missed_objects for s in stats) if stats else None,
        "false_tracks": sum(s.false_tracks for s in stats) if stats else None,
        "accuracy": overtaken / (overtaken + collisions) if overtaken + collisions else None,
    }
    assert tuple(metrics) == METRIC_KEYS
    return metrics
