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
    ("soak.py", ("episodes", "collisions_at_fault", "at_fault_per_1000_episodes")),
    ("junctions.py", ("collisions_at_fault", "goal_reached_rate")),
    ("lane_rules.py", ("episodes_per_policy", "duration_s")),
    ("stack_profile.py", ("ticks_per_s",)),
    ("versions.py", ("stack_ticks_per_s", "world_steps_per_s", "stack_this_over_baseline")),
    ("ablation.py", ("budget_steps", "training_seeds", "fsm_mean_speed_mps")),
    ("hyperparameters.py", ("budget_steps",)),
    ("brake_steer.py", ("widest_offset_m",)),
    ("training.py", ("env_steps_per_s_1_worker", "env_steps_per_s_2_workers", "learner_updates_per_s", "ours_train_s",
                     "sb3_train_s")),
])
def test_benchmark_smoke(tmp_path, script, keys):
    out = tmp_path / "figures.json"
    with_runs = ["--out", str(tmp_path), "--runs", str(tmp_path / "runs")]
    extra = {"mpc.py": [], "perception.py": [], "versions.py": ["--baseline", "HEAD"], "ablation.py": with_runs,
             "hyperparameters.py": with_runs}.get(script, ["--out", str(tmp_path)])
    subprocess.run([sys.executable, str(BENCH / script), "--smoke", "--json", str(out), *extra], check=True,
                   capture_output=True, timeout=900 if script in ("ablation.py", "training.py") else 300)
    figures = json.loads(out.read_text())
    for key in keys:
        values = figures[key].values() if isinstance(figures[key], dict) else [figures[key]]
        assert all(math.isfinite(v) and v >= 0 for v in values), key
    if script == "soak.py":
        assert figures["episodes"] == 3 and (tmp_path / "soak_by_policy.png").stat().st_size > 1000
        assert all(e["command"].startswith(".venv/bin/drivestack run") for e in figures["at_fault_episodes"])
        listed = [h for e in figures["collision_episodes"] for h in e["collisions"]]
        assert len(listed) == sum(p["collisions"] for p in figures["by_policy"].values())
        assert sum(h["ego_at_fault"] for h in listed) == figures["collisions_at_fault"]
        assert len(figures["off_road_episodes"]) == sum(p["off_road"] for p in figures["by_policy"].values())
        assert [e["seed"] for e in figures["per_episode"]] == [3_000_000, 3_000_001, 3_000_002]
        assert sum(e["distance_m"] for e in figures["per_episode"]) == pytest.approx(
            1000.0 * sum(p["distance_km"] for p in figures["by_policy"].values()))
    if script == "junctions.py":
        assert set(figures["goal_reached_rate"]) == {f"{s}/{p}" for s in ("town", "intersection")
                                                     for p in ("sumo", "fsm", "dqn")}
        assert (tmp_path / "junctions.png").stat().st_size > 1000
        listed = [h for e in figures["collision_episodes"] for h in e["collisions"]]
        assert len(listed) == sum(f["collisions"] for f in figures["by_scenario_and_policy"].values())
        assert all(e["command"].startswith(".venv/bin/drivestack run") for e in figures["collision_episodes"])
    if script == "lane_rules.py":
        assert set(figures["by_setting_and_density"]) == {"free/800", "keep_right/800"}
        assert figures["by_setting_and_density"]["keep_right/800"]["fsm"]["overtakes_on_right_per_km"] == 0.0
        assert (tmp_path / "lane_rules.png").stat().st_size > 1000
    if script == "sumo_throughput.py":
        assert [row["density_veh_h_lane"] for row in figures["scaling"]] == [400.0, 1200.0]
        assert figures["scaling"][0]["mean_vehicles"] < figures["scaling"][1]["mean_vehicles"]
        assert (tmp_path / "throughput_scaling.png").stat().st_size > 1000
    if script == "stack_profile.py":
        for profile in figures["by_scenario"].values():
            assert abs(sum(profile["share"].values()) - 1.0) < 1e-6 and min(profile["per_tick_ms"].values()) >= 0.0
            assert profile["per_tick_ms"]["sumo_step"] > 0 and profile["per_tick_ms"]["controller"] > 0
        assert (tmp_path / "stack_profile.png").stat().st_size > 1000
    if script == "ablation.py":  # every variant trained and evaluated twice, and the curves drawn
        assert list(figures["variants"]) == ["dqn", "double", "dueling", "prioritized", "3-step", "sarsa",
                                             "expected-sarsa", "boltzmann", "ours", "lidar-cnn", "tabular-q", "sb3-dqn",
                                             "sb3-ppo"]
        for variant in figures["variants"].values():
            assert variant["steps"] == [10, 20] and all(map(math.isfinite, variant["margin_mean_mps"]))
        assert (tmp_path / "ablation.png").stat().st_size > 1000
    if script == "hyperparameters.py":  # two trials searched, the best and the defaults trained again
        assert len(figures["trials"]) == 2 and set(figures["best_params"]) == {
            "learning_rate", "gamma", "n_step", "tau", "batch_size", "hidden", "exploration_share"}
        assert set(figures["confirm_mps"]) == {"best", "defaults"}
        assert (tmp_path / "hyperparameters.png").stat().st_size > 1000
    if script == "brake_steer.py":  # the brakes keep the ego nearer its lane's centre wherever they can hold the wheel
        widest = figures["widest_offset_m"]
        assert widest["24.5/0.27/brake_steer"] < 0.3 < 1.2 < widest["24.5/0.27/braking_only"]
        assert (tmp_path / "brake_steer.png").stat().st_size > 1000
    if script == "training.py":
        assert (tmp_path / "training_vs_sb3.png").stat().st_size > 1000
        assert [len(figures["curves"][name]) for name in ("ours", "sb3")] == [1, 1]
    for controller in ("osqp_ltv", "casadi_ipopt", "casadi_rti", "pure_pursuit"):
        if controller in figures:
            assert set(figures[controller]) >= {"step_ms_p50", "step_ms_p99", "iterations_p50", "lane_change_rms_m",
                                                "lane_change_max_m", "turn_rms_m", "fallbacks"}
