"""A policy against a baseline on the same seeds: paired differences, their intervals, and a verdict.

Both run every seed (paired); per metric, the difference policy minus baseline of each seed,
its mean and a 95 % t-interval. A metric regresses when the mean difference is worse than
its tolerance in the metric's bad direction (an at-fault collision more than the baseline's
always is). Tolerances are in the metric's units, or relative to the baseline's mean
("3%"); a TOML file's ``[tolerances]`` table overrides the defaults and may add any metric
of ``DIRECTIONS``. ``drivestack compare`` exits 1 on a regression; ``assert_no_worse_than``
is the same for a test suite.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from scipy import stats

from hierarchy.policies import PolicySpec, policy_label
from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import evaluate

# whether a larger value is better, for every metric a comparison can judge
DIRECTIONS = {
    "collisions_at_fault": False, "collisions": False, "mean_speed_mps": True, "goal_reached_rate": True,
    "time_to_goal_s": False, "rms_jerk_lat_mps3": False, "rms_jerk_long_mps3": False, "peak_lat_accel_mps2": False,
    "lane_changes_per_km": False, "overtakes_on_right_per_km": False, "overrides_per_km": False,
    "aborted_lane_changes": False,
    "choice_replaced_share": False, "red_light_violations": False, "minimal_risk_maneuvers": False,
    "aeb_activations": False, "controller_fallbacks": False, "tracking_rms_m": False,
}
DEFAULT_TOLERANCES: dict[str, float | str] = {
    "collisions_at_fault": 0.0, "mean_speed_mps": "3%", "goal_reached_rate": 0.0, "rms_jerk_lat_mps3": "25%",
    "rms_jerk_long_mps3": "25%", "lane_changes_per_km": 1.0, "overrides_per_km": 2.0,
}


@dataclass(frozen=True)
class MetricComparison:
    """One metric of the policy against the baseline over the paired seeds."""

    metric: str
    higher_is_better: bool
    baseline_mean: float | None
    policy_mean: float | None
    mean_difference: float | None  # policy minus baseline, per seed, averaged
    ci_low: float | None  # 95 % t-interval of the mean difference
    ci_high: float | None
    tolerance: float  # in the metric's units
    pairs: int

    @property
    def regressed(self) -> bool:
        if self.mean_difference is None:
            return False
        worse_by = -self.mean_difference if self.higher_is_better else self.mean_difference
        return worse_by > self.tolerance + 1e-12

    def describe(self) -> str:
        """One line: what regressed, by how much, against what tolerance."""
        direction = "lower" if self.higher_is_better else "higher"
        interval = "" if self.ci_low is None else f" (95 % CI {self.ci_low:+.4g} .. {self.ci_high:+.4g})"
        return (f"{self.metric}: {abs(self.mean_difference or 0.0):.4g} {direction} than the baseline's per seed"
                f"{interval}, beyond the tolerance of {self.tolerance:.4g} ({self.baseline_mean:.4g} -> "
                f"{self.policy_mean:.4g}, {self.pairs} seeds)")


@dataclass(frozen=True)
class Comparison:
    policy: str
    baseline: str
    seeds: tuple[int, ...]
    metrics: tuple[MetricComparison, ...]
    report: Mapping[str, Any]  # the evaluation's metrics object of both

    @property
    def regressions(self) -> tuple[MetricComparison, ...]:
        return tuple(m for m in self.metrics if m.regressed)

    @property
    def passed(self) -> bool:
        return not self.regressions

    def as_dict(self) -> dict[str, Any]:
        return {"policy": self.policy, "baseline": self.baseline, "seeds": list(self.seeds), "passed": self.passed,
                "regressions": [m.describe() for m in self.regressions],
                "metrics": [{**vars(m), "regressed": m.regressed} for m in self.metrics]}


def load_tolerances(path: Path) -> dict[str, float | str]:
    """The ``[tolerances]`` table of a TOML file, checked: known metrics, numbers >= 0 or "N%"."""
    try:
        table = tomllib.loads(Path(path).read_text()).get("tolerances")
    except (OSError, tomllib.TOMLDecodeError) as err:
        raise ValueError(f"tolerances file {path}: {err}") from err
    if not isinstance(table, dict):
        raise ValueError(f"tolerances file {path}: needs a [tolerances] table of metric = tolerance")
    for metric, value in table.items():
        if metric not in DIRECTIONS:
            raise ValueError(f"tolerances file {path}: unknown metric '{metric}': known are {', '.join(DIRECTIONS)}")
        _tolerance_of(value, 1.0, f"tolerances file {path}: {metric}")
    return table


def _tolerance_of(value: float | str, baseline_mean: float | None, where: str) -> float:
    """A tolerance in the metric's units: a number as it is, "N%" of the baseline's mean (its magnitude)."""
    if isinstance(value, str) and value.strip().endswith("%"):
        try:
            share = float(value.strip()[:-1]) / 100.0
        except ValueError:
            share = -1.0
        if not share >= 0:
            raise ValueError(f"{where}: a relative tolerance must be 'N%' with N >= 0, got {value!r}")
        return share * abs(baseline_mean or 0.0)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0 or not math.isfinite(value):
        raise ValueError(f"{where}: a tolerance must be a number >= 0 or 'N%', got {value!r}")
    return float(value)


def compare_metric(metric: str, baseline: Sequence[float | None], policy: Sequence[float | None],
                   tolerance: float | str) -> MetricComparison:
    """The paired comparison of one metric over seeds (pairs where either value is missing are left out)."""
    pairs = [(b, p) for b, p in zip(baseline, policy) if b is not None and p is not None]
    if not pairs:
        return MetricComparison(metric, DIRECTIONS[metric], None, None, None, None, None,
                                _tolerance_of(tolerance, None, metric), 0)
    b, p = (np.array(x, dtype=float) for x in zip(*pairs))
    d = p - b
    low = high = None
    if len(d) > 1:
        half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / math.sqrt(len(d))
        low, high = float(d.mean() - half), float(d.mean() + half)
    return MetricComparison(metric, DIRECTIONS[metric], float(b.mean()), float(p.mean()), float(d.mean()), low, high,
                            _tolerance_of(tolerance, float(b.mean()), metric), len(d))


def compare(base: RunConfig, policy: PolicySpec, baseline: PolicySpec = "fsm", episodes: int = 5,
            tolerances: Mapping[str, float | str] | None = None, workers: int = 1, progress: bool = False,
            backend: str = "process", address: str | None = None) -> Comparison:
    """Run ``policy`` and ``baseline`` on seeds base.seed .. + episodes - 1 and compare them metric by metric."""
    rules = {**DEFAULT_TOLERANCES, **(tolerances or {})}
    unknown = sorted(set(rules) - set(DIRECTIONS))
    if unknown:
        raise ValueError(f"unknown metric(s) in the tolerances: {', '.join(unknown)}; known are {', '.join(DIRECTIONS)}")
    if episodes < 1:
        raise ValueError("compare needs at least one episode")
    names = policy_label(policy), policy_label(baseline)
    if names[0] == names[1]:  # a policy against itself
        names = names[0], f"{names[1]} (baseline)"
    report = evaluate(base, [policy, baseline], episodes, workers, progress, backend, address, names)
    by_policy = {name: [e for e in report["episodes"] if e["policy"] == name] for name in names}
    metrics = tuple(compare_metric(metric, [e[metric] for e in by_policy[names[1]]],
                                   [e[metric] for e in by_policy[names[0]]], tolerance)
                    for metric, tolerance in rules.items())
    return Comparison(names[0], names[1], tuple(report["seeds"]), metrics, report)


def format_comparison(result: Comparison) -> str:
    """The comparison as a table, then the verdict."""
    def cell(value: float | None) -> str:
        return "-" if value is None else f"{value:.4g}"

    lines = [f"{result.policy} against {result.baseline} on seeds {result.seeds[0]}..{result.seeds[-1]} (paired)",
             f"{'metric':<24}{'better':>8}{'baseline':>13}{'policy':>13}{'difference':>12}"
             f"{'95 % CI':>22}{'tolerance':>11}  verdict"]
    for m in result.metrics:
        interval = "-" if m.ci_low is None else f"{m.ci_low:+.3g} .. {m.ci_high:+.3g}"
        diff = "-" if m.mean_difference is None else f"{m.mean_difference:+.4g}"
        lines.append(f"{m.metric:<24}{'higher' if m.higher_is_better else 'lower':>8}{cell(m.baseline_mean):>13}"
                     f"{cell(m.policy_mean):>13}{diff:>12}{interval:>22}{m.tolerance:>11.3g}  "
                     f"{'REGRESSED' if m.regressed else 'ok'}")
    if result.passed:
        lines.append(f"PASS: {result.policy} is no worse than {result.baseline} beyond the tolerances")
    else:
        lines.append(f"FAIL: {result.policy} is worse than {result.baseline} in {len(result.regressions)} metric(s):")
        lines += [f"  {m.describe()}" for m in result.regressions]
    return "\n".join(lines)


def assert_no_worse_than(policy: PolicySpec, baseline: PolicySpec = "fsm", *, scenario: str = "highway",
                         episodes: int = 5, seed: int = 0, tolerances: Mapping[str, float | str] | None = None,
                         workers: int = 1, **run_options: Any) -> Comparison:
    """For a test suite: raise AssertionError naming every metric where ``policy`` is worse than ``baseline`` beyond
    its tolerance; ``run_options`` are ``RunConfig`` fields (density_veh_h_lane, duration_s, ...)."""
    base = replace(RunConfig(scenario=scenario, seed=seed), **run_options)
    result = compare(base, policy, baseline, episodes, tolerances, workers)
    if not result.passed:
        raise AssertionError(format_comparison(result))
    return result
