"""Solver and actuator faults in real traffic: seen, answered by a stop in lane, never an at-fault collision.

Each fault acts from 15 s to 45 s into a 60-s episode, where the route asks for what the fault
takes away: the exit's lane changes on highway-exit for a stuck steering, the signals' stops at
the intersection for weak brakes. A failing MPC solver is answered by the controller itself
(the shifted last solution, then pure pursuit), counted as fallbacks.
"""

import numpy as np
import pytest

from hierarchy.faults import Fault
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode

CASES = {
    "steering_stuck": dict(scenario="highway-exit", density_veh_h_lane=1000.0,
                           faults=(Fault("steering_stuck", 15.0, 45.0),)),
    "weak_brakes": dict(scenario="intersection", density_veh_h_lane=300.0, faults=(Fault("weak_brakes", 15.0, 45.0, 0.7),)),
    "solver": dict(scenario="highway", density_veh_h_lane=1200.0, faults=(Fault("solver", 15.0, 45.0, 1.0),)),
}


@pytest.mark.parametrize("policy", ["fsm", "dqn"])
@pytest.mark.parametrize("kind", list(CASES))
def test_a_control_fault_never_ends_in_an_at_fault_collision(kind, policy):
    detected = 0
    for seed in range(5):
        result = run_episode(RunConfig(policy=policy, seed=seed, duration_s=60.0, **CASES[kind]))
        assert [c for c in result.collisions if c.ego_at_fault] == [], (kind, policy, seed)
        m, trace = result.metrics, result.trace
        if kind == "solver":
            assert m["controller_fallbacks"] == 300 and m["actuator_fault_s"] == 0.0  # every solve of the 30 s
            continue
        if m["actuator_fault_s"] > 0.0:
            detected += 1
            assert m["minimal_risk_maneuvers"] >= 1 and m["overrides_by_reason"].get("minimal_risk", 0) >= 1
            # declared while the fault acts, then held: the stop in lane follows at once
            t = trace.t - trace.t[0]
            assert 15.0 <= t[-1] - m["actuator_fault_s"] <= 45.0
            if result.outcome == "time_limit":
                assert trace.speed_mps[-1] < 0.5 and np.abs(trace.d_m[-1]) < 1.75
    if kind != "solver":
        assert detected >= 1, f"no episode asked for what the {kind} fault took away: pick other seeds"
