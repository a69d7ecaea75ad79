"""Reports of episodes and evaluations: aligned tables for the terminal, JSON, CSV, a per-seed plot, an HTML page."""

from __future__ import annotations

import csv
import io
import json
import os
from pathlib import Path
from typing import Any

from hierarchy.run.compare import Comparison
from hierarchy.run.html_report import html_report, per_seed_figure
from hierarchy.run.metrics import METRIC_KEYS, SCALAR_METRIC_KEYS


def format_metrics(metrics: dict[str, Any]) -> str:
    """An aligned two-column table of the metrics object."""
    lines = []
    for key in METRIC_KEYS:
        value = metrics[key]
        if isinstance(value, float):
            value = f"{value:.4g}"
        elif value is None:
            value = "-"
        lines.append(f"  {key:<27} {value}")
    return "\n".join(lines)


def check_writable(path: Path, what: str) -> None:
    """Raise ValueError naming ``path`` when a file could not be written there (checked before any episode runs)."""
    if path.is_dir():
        raise ValueError(f"{what} {path} is a directory, not a file")
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir() or not os.access(parent, os.W_OK):
        raise ValueError(f"{what} {path} cannot be written: {parent} is not a writable directory")


def csv_text(rows: list) -> str:
    """Rows as the text of a CSV file."""
    buffer = io.StringIO()
    csv.writer(buffer).writerows(rows)
    return buffer.getvalue()


def write_atomic(path: Path, text: str) -> None:
    """Write a file whole or not at all."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def format_table(report: dict[str, Any]) -> str:
    """The policies side by side, one metric per row."""
    names = list(report["policies"])
    width = max(12, *(len(n) + 2 for n in names))
    lines = [f"{'metric':<28}" + "".join(f"{n:>{width}}" for n in names)]
    for key in SCALAR_METRIC_KEYS:
        cells = []
        for n in names:
            value = report["policies"][n][key]
            cells.append(f"{'-' if value is None else (f'{value:.4g}' if isinstance(value, float) else value):>{width}}")
        lines.append(f"{key:<28}" + "".join(cells))
    return "\n".join(lines)


def write_report(report: dict[str, Any], out: Path, comparison: Comparison | None = None) -> None:
    """metrics.json, metrics.csv (one row per policy), episodes.csv, metrics.png and the page report.html (with the
    comparison's verdict when there is one) in ``out``."""
    scalar = SCALAR_METRIC_KEYS
    write_atomic(out / "metrics.json", json.dumps(report, indent=2) + "\n")
    write_atomic(out / "metrics.csv", csv_text([["policy", *scalar]] + [[name, *(metrics[k] for k in scalar)]
                                                                        for name, metrics in report["policies"].items()]))
    write_atomic(out / "episodes.csv", csv_text([["policy", "seed", "outcome", *scalar, "traffic_mean_speed_mps"]] + [
        [row["policy"], row["seed"], row["outcome"], *(row[k] for k in scalar), row.get("traffic_mean_speed_mps")]
        for row in report["episodes"]]))
    _plot(report, out / "metrics.png")
    write_atomic(out / "report.html", html_report(report, comparison))


def _plot(report: dict[str, Any], path: Path) -> None:
    import matplotlib.pyplot as plt

    fig = per_seed_figure(report)
    tmp = path.with_name(f"{path.stem}.tmp{path.suffix}")  # whole or not at all, like the other files
    fig.savefig(tmp, dpi=90)
    tmp.replace(path)
    plt.close(fig)
