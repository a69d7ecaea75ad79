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
    ("mpc.py", ("osqp_ltv", "casadi_ipopt", "casadi_rti", "pure_pursuit")),
    ("perception.py", ("per_tick_ms", "track_rmse_m", "raw_rmse_m", "nees_mean")),
])
def test_benchmark_smoke(tmp_path, script, keys):
    out = tmp_path / "figures.json"
    subprocess.run([sys.executable, str(BENCH / script), "--smoke", "--json", str(out)], check=True,
                   capture_output=True, timeout=300)
    figures = json.loads(out.read_text())
    for key in keys:
        values = figures[key].values() if isinstance(figures[key], dict) else [figures[key]]
        assert all(math.isfinite(v) and v >= 0 for v in values), key
    for controller in ("osqp_ltv", "casadi_ipopt", "casadi_rti", "pure_pursuit"):
        if controller in figures:
            assert set(figures[controller]) >= {"step_ms_p50", "step_ms_p99", "iterations_p50", "lane_change_rms_m",
                                                "lane_change_max_m", "turn_rms_m", "fallbacks"}
