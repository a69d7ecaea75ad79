"""The command line on real SUMO: the run command's summary and JSON, and its errors."""

import csv
import json

from hierarchy.cli import main
from hierarchy.run.metrics import METRIC_KEYS


def test_run_writes_every_metric_and_the_ego_trace(tmp_path, capsys):
    out, record = tmp_path / "m.json", tmp_path / "ego.csv"
    code = main(["run", "--scenario", "highway", "--policy", "keep-lane", "--duration", "8", "--density", "600",
                 "--seed", "3", "--json", str(out), "--record", str(record)])
    assert code == 0
    metrics = json.loads(out.read_text())
    assert list(metrics) == list(METRIC_KEYS)
    assert metrics["duration_s"] > 7.9 and metrics["distance_km"] > 0.1
    printed = capsys.readouterr().out
    assert "mean_speed_mps" in printed and "policy keep-lane, seed 3" in printed
    rows = list(csv.DictReader(record.open()))
    assert len(rows) == 80 and rows[0]["lane_id"].startswith("main_in")


def test_unknown_scenario_is_a_clear_error(tmp_path, capsys):
    assert main(["run", "--scenario", "nowhere", "--json", str(tmp_path / "m.json")]) == 2
    assert "unknown scenario 'nowhere'" in capsys.readouterr().err
    assert not (tmp_path / "m.json").exists()


def test_negative_density_is_a_clear_error(capsys):
    assert main(["run", "--density", "-3"]) == 2
    assert "density must be a finite number >= 0 veh/h/lane, got -3" in capsys.readouterr().err


def test_unknown_policy_is_a_clear_error(capsys):
    assert main(["run", "--policy", "dqm", "--duration", "1"]) == 2
    assert "unknown policy 'dqm'" in capsys.readouterr().err


def test_eval_compares_policies_on_the_same_seeds(tmp_path, capsys):
    out = tmp_path / "eval"
    code = main(["eval", "--policies", "fsm,keep-lane", "--episodes", "2", "--duration", "6", "--density", "600",
                 "--seed", "7", "--workers", "2", "--out", str(out)])
    assert code == 0
    report = json.loads((out / "metrics.json").read_text())
    assert set(report["policies"]) == {"fsm", "keep-lane"} and report["seeds"] == [7, 8]
    assert all(list(m) == list(METRIC_KEYS) and m["episodes"] == 2 for m in report["policies"].values())
    assert report["scenario"] == "highway" and "config" in report
    assert (out / "metrics.png").stat().st_size > 1000 and (out / "metrics.csv").exists()
    table = capsys.readouterr().out
    assert "fsm" in table and "keep-lane" in table and "mean_speed_mps" in table


def test_eval_rejects_an_unknown_policy_before_running(capsys):
    assert main(["eval", "--policies", "fsm,nope", "--episodes", "1"]) == 2
    assert "unknown policy 'nope'" in capsys.readouterr().err


def test_eval_rejects_seeds_beyond_sumos_range_before_running(capsys):
    assert main(["eval", "--policies", "fsm", "--episodes", "2", "--seed", str(2 ** 31 - 1)]) == 2
    assert "got 2147483648" in capsys.readouterr().err
