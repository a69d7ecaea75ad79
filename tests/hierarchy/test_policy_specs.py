"""Policy specs: names, NAME:ARGUMENT plugins, module:attribute, objects and functions; bad ones named early."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hierarchy.policies import CallablePolicy, KeepLanePolicy, PolicySpecError, registered_policies, resolve_policy
from hierarchy.run.config import RunConfig
from hierarchy.run.evaluation import evaluate
from hierarchy.types import Maneuver

ROOT = Path(__file__).resolve().parents[2]


class SeededPolicy:
    def __init__(self, seed: int = -1):
        self.seed = seed

    def act(self, world):
        return Maneuver.KEEP_LANE


def make_keep_lane():
    return KeepLanePolicy()


def keep_lane(world):
    return Maneuver.KEEP_LANE


NOT_A_POLICY = 42


def test_module_attribute_specs_take_classes_factories_functions_and_objects():
    here = __name__
    assert isinstance(resolve_policy(f"{here}:make_keep_lane"), KeepLanePolicy)
    assert isinstance(resolve_policy(f"{here}:keep_lane"), CallablePolicy)
    assert isinstance(resolve_policy("hierarchy.policies:KeepLanePolicy"), KeepLanePolicy)
    seeded = [resolve_policy(f"{here}:SeededPolicy", seed=s).seed for s in (1, 1, 2)]
    assert seeded[0] == seeded[1] != seeded[2] and seeded[0] != -1  # a factory's seed follows the run seed
    policy = SeededPolicy()
    assert resolve_policy(policy) is policy and isinstance(resolve_policy(keep_lane), CallablePolicy)


@pytest.mark.parametrize("spec, message", [
    ("fsn", "unknown policy 'fsn': registered policies are keep-lane, fsm, random, dqn, sumo, sb3"),
    ("no_such_module:Policy", "cannot import module 'no_such_module': ModuleNotFoundError"),
    ("hierarchy.policies:NoSuchPolicy", "module 'hierarchy.policies' has no attribute 'NoSuchPolicy'"),
    (f"{__name__}:NOT_A_POLICY", "is not a policy: give an object with act(world)"),
    ("sb3", "needs an argument: sb3:ARGUMENT"),
    ("sb3:/no/such/model.zip", "sb3 model file /no/such/model.zip not found"),
    ("dqn:/no/such/checkpoint", "/no/such/checkpoint"),
])
def test_a_bad_spec_is_a_clear_error(spec, message):
    with pytest.raises(ValueError) as err:
        resolve_policy(spec)
    assert message in str(err.value)


def test_this_package_registers_sb3_in_the_entry_point_group():
    assert registered_policies()["sb3"].value == "hierarchy.rl.sb3:load_sb3_policy"


def test_an_object_that_cannot_reach_the_workers_is_refused_before_any_episode():
    unpicklable = CallablePolicy(lambda world: Maneuver.KEEP_LANE, name="lambda-policy")
    with pytest.raises(ValueError, match="lambda-policy cannot be sent to worker processes"):
        evaluate(RunConfig(duration_s=1.0), [unpicklable], 1, workers=2, progress=False)
    with pytest.raises(PolicySpecError, match="unknown policy 'nope'"):
        evaluate(RunConfig(duration_s=1.0), ["fsm", "nope"], 1, progress=False)


def test_a_policy_object_evaluates_in_process_under_its_own_name():
    report = evaluate(RunConfig(duration_s=4.0, density_veh_h_lane=600.0), [SeededPolicy(), "fsm"], 1, progress=False)
    assert list(report["policies"]) == ["SeededPolicy", "fsm"]
    assert report["config"]["policies"] == ["SeededPolicy", "fsm"] and report["config"]["density_veh_h_lane"] == 600.0
    assert report["policies"]["SeededPolicy"]["lane_changes_per_km"] == 0.0
    speeds = report["distributions"]["SeededPolicy"]["speed_mps"]
    assert sum(speeds["counts"]) == 40 and speeds["bin_width"] == 1.0  # every tick of 4 s


def test_module_attribute_and_sb3_policies_run_through_eval_with_two_workers(tmp_path):
    from stable_baselines3 import DQN

    from hierarchy.rl.env import DriveStackEnv, EnvConfig

    env = DriveStackEnv(EnvConfig(episode_s=8.0, warmup_s=10.0, controller="pure-pursuit"))
    try:
        model = DQN("MlpPolicy", env, learning_starts=20, train_freq=4, buffer_size=500, seed=0, verbose=0,
                    policy_kwargs={"net_arch": [32]})
        model.learn(total_timesteps=60)
    finally:
        env.close()
    model.save(tmp_path / "model")  # sb3 adds .zip; the spec may leave it out
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "hierarchy.cli", "eval", "--policies",
                           f"sb3:{tmp_path / 'model'},examples.my_policy:overtake_when_slow", "--episodes", "2",
                           "--workers", "2", "--duration", "20", "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    report = json.loads((out / "metrics.json").read_text())
    sb3, mine = report["policies"][f"sb3:{tmp_path / 'model'}"], report["policies"]["examples.my_policy:overtake_when_slow"]
    for metrics in (sb3, mine):
        assert metrics["episodes"] == 2 and metrics["distance_km"] > 0.2 and metrics["tactical_decisions"] >= 30
        assert 0.0 <= metrics["choice_replaced_share"] <= 1.0
    replaced = sb3["choices_replaced_by_reason"]
    assert set(replaced) <= {"masked_to_fsm", "nan_guard", "supervisor"}
    assert sb3["choice_replaced_share"] == pytest.approx(sum(replaced.values()) / sb3["tactical_decisions"])


def test_a_controller_of_ones_own_drives_by_its_module_attribute_spec():
    from hierarchy.faults import Fault
    from hierarchy.run.episode import run_episode

    result = run_episode(RunConfig(policy="fsm", controller="examples.my_controller:LookAheadController",
                                   duration_s=15.0, density_veh_h_lane=800.0, seed=2))
    assert result.outcome == "time_limit" and result.metrics["collisions"] == 0
    assert result.metrics["tracking_rms_m"] < 0.3 and result.metrics["mpc_solve_ms_p50"] is None  # no MPC ran
    with pytest.raises(ValueError, match="unknown controller 'mpc': available: osqp, casadi-ipopt"):
        RunConfig(controller="mpc")
    with pytest.raises(ValueError, match="a 'solver' fault needs an MPC controller"):
        RunConfig(controller="examples.my_controller:LookAheadController", faults=(Fault("solver", 0.0, 1.0),))
    with pytest.raises(ValueError, match="controller 'hierarchy.policies:KeepLanePolicy' is not a controller"):
        run_episode(RunConfig(controller="hierarchy.policies:KeepLanePolicy", duration_s=1.0))
