"""Side-by-side evaluation of tactical policies over the same seeds, episodes in worker processes or on Ray."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, replace
from typing import Any

from tqdm import tqdm

from hierarchy.run.backends import run_episodes
from hierarchy.run.episode import RunConfig, run_episode
from hierarchy.run.metrics import EpisodeSummary, summarize
from scenarios.scenario import Scenario


def _episode(config: RunConfig) -> tuple[str, int, EpisodeSummary, float | None]:
    result = run_episode(config)
    return config.policy, config.seed, result.summary, result.traffic_mean_speed_mps


def evaluate(base: RunConfig, policies: Sequence[str], episodes: int, workers: int = 1,
             progress: bool = True, backend: str = "process", address: str | None = None) -> dict[str, Any]:
    """Every policy on seeds base.seed .. base.seed + episodes - 1; the metrics object per policy."""
    seeds = [base.seed + i for i in range(episodes)]
    jobs = [replace(base, policy=p, seed=s) for p in policies for s in seeds]
    results = []
    with tqdm(total=len(jobs), desc="episodes", disable=not progress) as bar:
        for done in run_episodes(_episode, jobs, workers, backend, address):
            results.append(done)
            bar.update()
    by_policy = {p: [r for r in results if r[0] == p] for p in policies}
    return {
        "policies": {p: summarize([r[2] for r in runs]) for p, runs in by_policy.items()},
        "traffic_mean_speed_mps": {p: _mean([r[3] for r in runs]) for p, runs in by_policy.items()},
        "episodes": [{"policy": p, "seed": s, "outcome": summary.outcome, **summarize([summary])}
                     for p, s, summary, _ in results],
        "seeds": seeds,
        "scenario": base.scenario.name if isinstance(base.scenario, Scenario) else base.scenario,
        "config": _jsonable(asdict(base)),
    }


def _mean(values: list) -> float | None:
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)
