"""A missed turn: the strategic layer plans again from where the ego's lane leads, instead of stopping at its end."""

import numpy as np

from hierarchy.run.config import RunConfig
from hierarchy.run.episode import EpisodeRunner


def test_a_forced_miss_of_the_off_ramp_leads_to_a_re_route_not_a_stop():
    config = RunConfig(scenario="highway-exit", policy="keep-lane", seed=7000, duration_s=100.0)
    with EpisodeRunner(config) as runner:  # keep-lane never changes into the exit lane: it must miss the ramp
        runner.start()
        while not runner.done:
            runner.tick()
        result, world = runner.result(), runner.world
    assert world.reroutes == result.metrics["reroutes"] == 1
    assert world.route[-2:] == ("diverge", "main_out") and world.destination == "offramp"
    passed_the_diverge = np.array([lane.startswith("main_out") for lane in result.trace.lane_ids])
    assert passed_the_diverge.any()
    near_the_diverge = result.trace.speed_mps[len(result.trace.speed_mps) // 2:]
    assert near_the_diverge.min() > 20.0  # it drove on past the ramp: no stop before the end of its lane
    assert result.outcome != "goal" and result.metrics["goal_reached_rate"] == 0.0
