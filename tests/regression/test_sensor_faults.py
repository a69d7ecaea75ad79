"""Sensor faults at full magnitude in real traffic: detected, answered by a stop in lane, never an at-fault collision.

highway at 1,200 veh/h/lane, 60 s episodes, a fault from 15 s to 45 s into the episode. Before the
health monitors, a total dropout ended in an at-fault front collision in 5 of 5 seeds with the FSM,
11-17 s after it began.
"""

import numpy as np
import pytest

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from perception.sensor import Fault

FAULTS = {"dropout": Fault("dropout", 15.0, 45.0, 1.0), "frozen": Fault("frozen", 15.0, 45.0),
          "noise": Fault("noise", 15.0, 45.0, 10.0)}


@pytest.mark.parametrize("policy", ["fsm", "dqn"])
@pytest.mark.parametrize("kind", list(FAULTS))
def test_a_sensor_fault_is_detected_and_the_ego_stops_in_its_lane_without_fault(kind, policy):
    for seed in range(5):
        result = run_episode(RunConfig(policy=policy, seed=seed, density_veh_h_lane=1200.0, duration_s=60.0,
                                       faults=(FAULTS[kind],)))
        assert [c for c in result.collisions if c.ego_at_fault] == [], (kind, policy, seed)
        m, trace = result.metrics, result.trace
        # the 30 s fault, then up to 2 s for the monitors' window to calm and 1 s of healthy frames
        assert 29.0 <= m["degraded_s"] <= 33.5 and m["minimal_risk_maneuvers"] == 1, (seed, m["degraded_s"])
        t = trace.t - trace.t[0]
        stopped = (t >= 32.0) & (t < 45.0)  # a controlled stop from highway speed takes about 14 s
        assert np.all(trace.speed_mps[stopped] < 0.5) and np.all(np.abs(trace.d_m[stopped]) < 1.0), seed
        assert trace.speed_mps[-1] > 5.0, seed  # and it drives on once the sensor is trusted again
