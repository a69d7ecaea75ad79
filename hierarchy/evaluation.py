"""Side-by-side evaluation of tactical policies over the same seeds, episodes in worker processes."""

from __future__ import annotations

import csv
import json
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, replace
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from tqdm import tqdm

from hierarchy.episode import RunConfig, run_episode
from hierarchy.metrics import METRIC_KEYS, EpisodeSummary, summarize

PLOTTED = ("mean_speed_mps", "collisions_at_fault", "lane_changes_per_km", "overrides_per_km", "rms_jerk_lat_mps3",
           "track_rmse_m")


def _episode(config: RunConfig) -> tuple[str, int, EpisodeSummary, float | None]:
    result = run_episode(config)
    return config.policy, config.seed, result.summary, result.traffic_mean_speed_mps


def evaluate(base: RunConfig, policies: Sequence[str], episodes: int, workers: int = 1,
             progress: bool = True) -> dict[str, Any]:
    """Every policy on seeds base.seed .. base.seed + episodes - 1; the metrics object per policy."""
    seeds = [base.seed + i for i in range(episodes)]
    jobs = [replace(base, policy=p, seed=s) for p in policies for s in seeds]
    results = []
    with tqdm(total=len(jobs), desc="episodes", disable=not progress) as bar:
        if workers <= 1:
            for job in jobs:
                results.append(_episode(job))
                bar.update()
        else:  # libsumo runs one simulation per process
            with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
                for done in pool.map(_episode, jobs):
                    results.append(done)
                    bar.update()
    by_policy = {p: [r for r in results if r[0] == p] for p in policies}
    return {
        "policies": {p: summarize([r[2] for r in runs]) for p, runs in by_policy.items()},
        "traffic_mean_speed_mps": {p: _mean([r[3] for r in runs]) for p, runs in by_policy.items()},
        "episodes": [{"policy": p, "seed": s, "outcome": summary.outcome, **summarize([summary])}
                     for p, s, summary, _ in results],
        "seeds": seeds,
        "scenario": base.scenario,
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


def format_table(report: dict[str, Any]) -> str:
    """The policies side by side, one metric per row."""
    names = list(report["policies"])
    width = max(12, *(len(n) + 2 for n in names))
    lines = [f"{'metric':<26}" + "".join(f"{n:>{width}}" for n in names)]
    for key in METRIC_KEYS:
        if key == "overrides_by_reason":
            continue
        cells = []
        for n in names:
            value = report["policies"][n][key]
            cells.append(f"{'-' if value is None else (f'{value:.4g}' if isinstance(value, float) else value):>{width}}")
        lines.append(f"{key:<26}" + "".join(cells))
    return "\n".join(lines)


def write_report(report: dict[str, Any], out: Path) -> None:
    """metrics.json, metrics.csv (one row per policy), episodes.csv and metrics.png in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "metrics.json").write_text(json.dumps(report, indent=2) + "\n")
    scalar = [k for k in METRIC_KEYS if k != "overrides_by_reason"]
    with (out / "metrics.csv").open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["policy", *scalar])
        for name, metrics in report["policies"].items():
            writer.writerow([name, *(metrics[k] for k in scalar)])
    with (out / "episodes.csv").open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["policy", "seed", "outcome", *scalar])
        for row in report["episodes"]:
            writer.writerow([row["policy"], row["seed"], row["outcome"], *(row[k] for k in scalar)])
    _plot(report, out / "metrics.png")


def _plot(report: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(report["policies"])
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5))
    for ax, key in zip(axes.ravel(), PLOTTED):
        values = [report["policies"][n][key] for n in names]
        ax.bar(names, [0.0 if v is None else v for v in values], color=plt.cm.tab10.colors[:len(names)])
        ax.set_title(key, fontsize=10)
        ax.tick_params(axis="x", labelrotation=20)
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle(f"{report['scenario']}: {len(report['seeds'])} episodes per policy, seeds {report['seeds'][0]}.."
                 f"{report['seeds'][-1]}")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
