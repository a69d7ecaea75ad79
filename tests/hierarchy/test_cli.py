"""The command line on real SUMO: the run command's summary and JSON, and its errors."""

import csv
import json

import pytest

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


def test_the_ego_trace_says_why_the_ego_waits_at_a_junction(tmp_path):
    out, record = tmp_path / "m.json", tmp_path / "ego.csv"
    assert main(["run", "--scenario", "intersection", "--policy", "fsm", "--duration", "40", "--seed", "5",
                 "--json", str(out), "--record", str(record)]) == 0
    waits = json.loads(out.read_text())["give_way_s_by_reason"]
    rows = list(csv.DictReader(record.open()))
    assert waits and {r["maneuver"] for r in rows} <= {"keep_lane", "change_left", "change_right"}
    for reason, seconds in waits.items():
        assert sum(r["giving_way"] == reason for r in rows) * 0.1 == pytest.approx(seconds, abs=0.05)
    assert {r["giving_way"] for r in rows} - {""} == set(waits)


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


def test_a_fault_from_the_command_line_counts_from_the_episode_start(tmp_path):
    out = tmp_path / "m.json"
    code = main(["run", "--duration", "12", "--density", "600", "--seed", "2", "--fault", "dropout:3:8:1",
                 "--json", str(out)])
    assert code == 0
    metrics = json.loads(out.read_text())
    # 5 s of fault, then up to 2 s for the monitors' window to calm and 1 s of healthy frames
    assert 4.0 <= metrics["degraded_s"] <= 8.5 and metrics["minimal_risk_maneuvers"] == 1


def test_bad_faults_are_one_line_errors_with_exit_code_2(capsys):
    import pytest

    for spec, message in (("blind", "unknown fault 'blind'"), ("dropout:5", "expected KIND[:START_S:END_S"),
                          ("dropout:5:2", "must start at a finite time >= 0 s and end after it"),
                          ("dropout:1:5:2.0", "magnitude must lie in (0, 1], got 2.0"),
                          ("noise:1:5:nan", "magnitude must lie in (1, 100], got nan"),
                          ("dropout:1:5:-1", "magnitude must lie in (0, 1], got -1.0")):
        with pytest.raises(SystemExit) as exit_code:
            main(["run", "--fault", spec])
        assert exit_code.value.code == 2
        assert message in capsys.readouterr().err, spec


def test_random_faults_follow_the_run_seed():
    from hierarchy.faults import random_faults

    assert random_faults(5, 60.0) == random_faults(5, 60.0) != random_faults(6, 60.0)
    (fault,) = random_faults(5, 60.0)
    assert 0.0 <= fault.start_s <= 30.0 and 5.0 <= fault.end_s - fault.start_s <= 30.0


def test_repeated_policies_and_unwritable_outputs_are_named_before_any_episode(tmp_path, capsys):
    assert main(["eval", "--policies", "keep-lane,fsm,keep-lane", "--out", str(tmp_path / "e")]) == 2
    assert "policies keep-lane are named more than once" in capsys.readouterr().err
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    assert main(["run", "--duration", "5", "--json", str(blocker / "m.json")]) == 2
    assert f"--json {blocker / 'm.json'} cannot be written: {blocker} is not a writable directory" in capsys.readouterr().err
    assert main(["run", "--duration", "5", "--record", str(tmp_path)]) == 2
    assert f"--record {tmp_path} is a directory, not a file" in capsys.readouterr().err
    assert main(["eval", "--out", str(blocker), "--episodes", "1"]) == 2
    assert "cannot be written" in capsys.readouterr().err


def test_a_duration_of_true_is_no_number():
    import pytest

    from hierarchy.run.config import RunConfig

    with pytest.raises(ValueError, match="duration must be a finite number of seconds > 0, got True"):
        RunConfig(duration_s=True)


def test_a_sumocfg_scenario_runs_with_the_egos_route_from_the_command_line(tmp_path, capsys):
    from scenarios.scenario import SCENARIO_DIR

    sumocfg = str(SCENARIO_DIR / "highway" / "highway.sumocfg")
    assert main(["run", "--scenario", sumocfg, "--duration", "5"]) == 2
    assert "--ego-route E1,E2,... or --origin and --destination" in capsys.readouterr().err
    out = tmp_path / "m.json"
    assert main(["run", "--scenario", sumocfg, "--origin", "main_in", "--destination", "offramp", "--duration", "5",
                 "--json", str(out)]) == 0
    assert json.loads(out.read_text())["distance_km"] > 0.05
    assert main(["run", "--scenario", sumocfg, "--ego-route", "main_in,offramp", "--duration", "5"]) == 2
    assert "no connection from edge 'main_in' to 'offramp'" in capsys.readouterr().err


def test_a_flow_that_cannot_reach_its_destination_is_named(tmp_path, capsys):
    from scenarios.scenario import SCENARIO_DIR

    scenario = tmp_path / "backwards.toml"
    scenario.write_text(f'net_file = "{SCENARIO_DIR / "highway" / "highway.net.xml"}"\n'
                        'ego_origin = "main_in"\nego_destination = "main_out"\n'
                        'flows = [{ origin = "main_out", destination = "main_in", share = 1.0 }]\n')
    assert main(["run", "--scenario", str(scenario), "--duration", "5"]) == 2
    assert "flow main_out -> main_in has no route in net" in capsys.readouterr().err


def test_train_takes_the_observation_features_and_the_densities_from_the_command_line(tmp_path, monkeypatch):
    import hierarchy.rl.training as training

    taken = {}

    def train(config, out, **kwargs):  # the command's configuration, without the hour of training
        taken["config"] = config
        return {}

    monkeypatch.setattr(training, "train", train)
    assert main(["train", "--features", "ego,lanes,gaps,flow", "--densities", "400,1600",
                 "--eval-densities", "400,800,1600", "--reward", "lane_change=-0.08", "--out", str(tmp_path / "t")]) == 0
    config = taken["config"]
    assert config.env.observation.features == ("ego", "lanes", "gaps", "flow")
    assert config.env.reward.lane_change == -0.08 and config.env.reward.speed == 0.6  # the others keep their defaults
    assert config.env.density_range == (400.0, 1600.0) and config.eval_densities_veh_h_lane == (400.0, 800.0, 1600.0)


@pytest.mark.parametrize("option, value, message", [
    ("--features", "ego,gap", "unknown observation feature(s) ['gap']"),
    ("--densities", "400", "--densities: expected LOW,HIGH"),
    ("--densities", "1600,400", "density_range must be 0 <= low <= high"),
    ("--eval-densities", ",", "eval_densities_veh_h_lane must be one or more densities > 0"),
    ("--reward", "lane_chnage=-0.1", "unknown reward term(s) ['lane_chnage']"),
    ("--reward", "speed=fast", "expected TERM=WEIGHT,..., got 'speed=fast'"),
])
def test_train_rejects_bad_features_and_densities_before_it_writes_anything(tmp_path, capsys, option, value, message):
    assert main(["train", option, value, "--out", str(tmp_path / "t")]) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "t").exists()
