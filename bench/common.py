"""Shared helpers of the benchmark scripts: argument parsing, writing figures, the command that replays an episode."""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path
from typing import Any


def bench_parser(description: str) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--json", type=Path, default=None, help="write the figures to this JSON file")
    parser.add_argument("--smoke", action="store_true", help="a few steps only, so CI can check the script runs")
    parser.add_argument("--seed", type=int, default=0)
    return parser


def run_command(scenario: str, policy: str, seed: int, *options: str) -> str:
    """The one-line ``drivestack run`` command that replays an episode (empty options left out)."""
    words = [".venv/bin/drivestack run", f"--scenario {scenario}", f"--policy {policy}", f"--seed {seed}", *options]
    return " ".join(w for w in words if w)


def write_figures(figures: dict[str, Any], path: Path | None) -> None:
    """Print the figures and write them, with the machine they were measured on, as JSON."""
    figures = {**figures, "machine": {"python": platform.python_version(), "processor": platform.machine()}}
    text = json.dumps(figures, indent=2)
    print(text)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text + "\n")


def save_figure(fig: Any, path: Path, dpi: int = 110, **options: Any) -> None:
    """Lay out, save (making the folder) and close a matplotlib figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, **options)
    plt.close(fig)
