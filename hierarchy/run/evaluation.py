"""Side-by-side evaluation of tactical policies over the same seeds, episodes in worker processes or on Ray."""

from __future__ import annotations

import pickle
from collections.abc import Sequence
from dataclasses import asdict, replace
from typing import Any

from tqdm import tqdm

from hierarchy.policies import PolicySpec, policy_label, resolve_policy
from hierarchy.run.assembly import resolve_scenario
from hierarchy.run.backends import run_episodes
from hierarchy.run.episode import RunConfig, run_episode
from hierarchy.run.metrics import EpisodeSummary, distributions, summarize


def episode_job(config: RunConfig) -> tuple[int, EpisodeSummary, float | None]:
    """One episode as a worker's job: its seed, summary and the traffic's mean speed."""
    result = run_episode(config)
    return config.seed, result.summary, result.traffic_mean_speed_mps


def check_policies(policies: Sequence[PolicySpec], seed: int = 0, to_workers: bool = False,
                   names: Sequence[str] | None = None) -> list[str]:
    """The policies' report names (``names``, else their labels); every spec resolved once here, so that a bad one
    fails before any episode (and one that worker processes cannot receive, when ``to_workers``)."""
    labels = list(names) if names is not None else [policy_label(p) for p in policies]
    if len(labels) != len(policies):
        raise ValueError(f"{len(labels)} names for {len(policies)} policies")
    repeated = sorted({name for name in labels if labels.count(name) > 1})
    if repeated:
        raise ValueError(f"policies {', '.join(repeated)} are named more than once (their episodes would be pooled)")
    for spec in policies:
        resolve_policy(spec, seed)
        if to_workers and not isinstance(spec, str):
            try:
                pickle.dumps(spec)
            except Exception as err:  # noqa: BLE001 - whatever stops it being sent
                raise ValueError(f"policy {policy_label(spec)} cannot be sent to worker processes ({err}): give it "
                                 f"as a 'module:attribute' spec, or run with one worker") from err
    return labels


def evaluate(base: RunConfig, policies: Sequence[PolicySpec], episodes: int, workers: int = 1,
             progress: bool = True, backend: str = "process", address: str | None = None,
             names: Sequence[str] | None = None) -> dict[str, Any]:
    """Every policy (a spec of ``hierarchy.policies.SPEC_FORMS``) on seeds base.seed .. base.seed + episodes - 1;
    the metrics object per policy, keyed by ``names`` (by default the policies' labels)."""
    labels = check_policies(policies, base.seed, to_workers=workers > 1 or backend == "ray", names=names)
    seeds = [base.seed + i for i in range(episodes)]
    jobs = [replace(base, policy=p, seed=s) for p in policies for s in seeds]
    results = []
    with tqdm(total=len(jobs), desc="episodes", disable=not progress) as bar:
        for done in run_episodes(episode_job, jobs, workers, backend, address):
            results.append(done)
            bar.update()
    by_policy = {label: results[i * episodes:(i + 1) * episodes] for i, label in enumerate(labels)}  # in job order
    return {
        "policies": {p: summarize([r[1] for r in runs]) for p, runs in by_policy.items()},
        "traffic_mean_speed_mps": {p: _mean([r[2] for r in runs]) for p, runs in by_policy.items()},
        "distributions": {p: distributions([r[1] for r in runs]) for p, runs in by_policy.items()},
        "episodes": [{"policy": p, "seed": s, "outcome": summary.outcome, **summarize([summary]),
                      "traffic_mean_speed_mps": traffic} for p, runs in by_policy.items() for s, summary, traffic in runs],
        "seeds": seeds,
        "scenario": resolve_scenario(base).name,
        "config": run_record(base, labels, episodes),
    }


def run_record(base: RunConfig, labels: list[str], episodes: int) -> dict[str, Any]:
    """What ran, for the report: the policies by label, the scenario's effective density, duration and warm-up."""
    scenario = resolve_scenario(base)
    record = _jsonable(asdict(replace(base, policy="")))
    del record["policy"]
    return {**record, "scenario": scenario.name, "policies": labels, "episodes": episodes,
            "density_veh_h_lane": scenario.density_veh_h_lane, "duration_s": scenario.duration_s,
            "warmup_s": scenario.warmup_s}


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
