"""drivestack compare: paired differences, tolerances, and the exit code as the contract."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hierarchy.run.compare import compare_metric, load_tolerances
from hierarchy.run.metrics import METRIC_KEYS

ROOT = Path(__file__).resolve().parents[3]


def test_a_metric_regresses_only_beyond_its_tolerance_in_its_bad_direction():
    slower = compare_metric("mean_speed_mps", [30.0, 30.0, 30.0], [28.0, 28.5, 27.5], "3%")
    assert slower.mean_difference == pytest.approx(-2.0) and slower.tolerance == pytest.approx(0.9)
    assert slower.regressed and slower.ci_low < -2.0 < slower.ci_high < 0.0
    assert not compare_metric("mean_speed_mps", [30.0, 30.0], [29.5, 29.6], "3%").regressed
    assert not compare_metric("mean_speed_mps", [30.0, 30.0], [33.0, 34.0], "3%").regressed  # faster is fine
    more_changes = compare_metric("lane_changes_per_km", [1.0, 2.0], [3.5, 4.0], 1.0)
    assert more_changes.regressed and "lane_changes_per_km: 2.25 higher" in more_changes.describe()
    assert compare_metric("collisions_at_fault", [0, 0, 0], [0, 1, 0], 0.0).regressed  # any extra one
    missing = compare_metric("rms_jerk_lat_mps3", [None, 0.5], [0.4, None], "25%")
    assert missing.pairs == 0 and not missing.regressed


def test_a_tolerances_file_is_checked_and_names_what_is_wrong(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text('[tolerances]\nmean_speed_mps = "5%"\ncollisions = 0\n')
    assert load_tolerances(good) == {"mean_speed_mps": "5%", "collisions": 0}
    for text, message in (('[tolerances]\nspeed = 1.0\n', "unknown metric 'speed'"),
                          ('[tolerances]\nmean_speed_mps = -1\n', "mean_speed_mps: a tolerance must be"),
                          ('[tolerances]\nmean_speed_mps = "x%"\n', "a relative tolerance must be"),
                          ('mean_speed_mps = 1\n', "needs a [tolerances] table")):
        bad = tmp_path / "bad.toml"
        bad.write_text(text)
        with pytest.raises(ValueError, match="bad.toml") as err:
            load_tolerances(bad)
        assert message in str(err.value)


def run_compare(tmp_path, *options):
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "hierarchy.cli", "compare", "--episodes", "2", "--duration", "30",
                           "--density", "1000", "--workers", "2", "--out", str(out), *options],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    return done, (json.loads((out / "compare.json").read_text()) if (out / "compare.json").exists() else None)


def test_compare_fails_a_policy_that_changes_lanes_at_every_decision_naming_what_regressed(tmp_path):
    done, result = run_compare(tmp_path, "--policy", "examples.my_policy:zigzag")
    assert done.returncode == 1, done.stderr
    regressed = {m["metric"] for m in result["metrics"] if m["regressed"]}
    assert "overrides_per_km" in regressed and "collisions_at_fault" not in regressed
    assert "FAIL: examples.my_policy:zigzag is worse than fsm" in done.stdout
    assert "overrides_per_km:" in done.stdout and "beyond the tolerance of 2" in done.stdout
    page = (tmp_path / "out" / "report.html").read_text()
    assert all(key in page for key in METRIC_KEYS) and "FAIL: examples.my_policy:zigzag is worse than fsm" in page
    assert page.count("data:image/png;base64,") == 3 and "density_veh_h_lane" in page  # self-contained, what ran
    assert "Speed and headway" in page and "collisions_by_reason" in page


def test_compare_passes_the_fsm_against_itself_and_refuses_a_bad_spec_before_any_episode(tmp_path):
    done, result = run_compare(tmp_path, "--policy", "fsm")
    assert done.returncode == 0, done.stdout + done.stderr
    assert result["passed"] and all(m["mean_difference"] in (0.0, None) for m in result["metrics"])
    done, result = run_compare(tmp_path / "bad", "--policy", "examples.my_policy:no_such_policy")
    assert done.returncode == 2 and result is None
    assert "module 'examples.my_policy' has no attribute 'no_such_policy'" in done.stderr


def test_the_example_regression_test_runs_as_a_user_would_run_it():
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "examples/test_my_policy.py"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "1 passed" in done.stdout


@pytest.mark.parametrize("maskable", [False, True], ids=["ppo", "maskable-ppo"])
def test_the_sb3_ppo_example_trains_saves_and_plugs_back_by_its_spec(tmp_path, maskable):
    done = subprocess.run([sys.executable, "examples/sb3_ppo.py", "--steps", "128", "--episodes", "1", "--out",
                           str(tmp_path / "ppo"), *(["--maskable"] if maskable else [])],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.strip().splitlines()
    assert lines[0].startswith("fsm: ") and lines[1].startswith(f"sb3:{tmp_path / 'ppo'}.zip: ")
    assert "of its choices replaced" in lines[1] and (tmp_path / "ppo.zip").exists()
    if maskable:  # it acts among the allowed maneuvers: none of its choices is masked to the FSM
        assert "masked_to_fsm" not in lines[1]


def test_the_own_net_example_builds_a_net_and_drives_it(tmp_path):
    done = subprocess.run([sys.executable, "examples/own_net.py", "--out", str(tmp_path), "--episodes", "1"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    lines = done.stdout.strip().splitlines()
    assert [line.split(":")[0] for line in lines] == ["fsm", "dqn"] and all("0 at fault" in line for line in lines)
    assert (tmp_path / "own.net.xml").stat().st_size > 1000 and (tmp_path / "own.toml").exists()
