"""Each benchmark runs once in smoke mode, so that it cannot rot; its figures are finite and positive."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[2] / "bench"


@pytest.mark.parametrize("script, keys", [
    ("sumo_throughput.py", ("bare_sumo_steps_per_s", "world_steps_per_s", "stack_ticks_per_s", "stack_over_bare")),
])
def test_benchmark_smoke(tmp_path, script, keys):
    out = tmp_path / "figures.json"
    subprocess.run([sys.executable, str(BENCH / script), "--smoke", "--json", str(out)], check=True,
                   capture_output=True, timeout=300)
    figures = json.loads(out.read_text())
    for key in keys:
        assert math.isfinite(figures[key]) and figures[key] > 0, key
