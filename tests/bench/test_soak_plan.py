"""The soak's episode plan: each episode's fault and the one-line command that reproduces it."""

from bench.soak import plan
from hierarchy.faults import Fault
from hierarchy.run.assembly import run_faults


def test_a_soak_of_one_fault_kind_draws_only_that_kind_and_its_command_spells_the_fault_out():
    for episode in plan(6, 7000, 60.0, faults="steering_stuck", scenarios=(("highway", 1200.0),)):
        drawn = run_faults(episode.config(), 60.0)
        assert [f.kind for f in drawn] == ["steering_stuck"]
        words = episode.command().split()
        assert words[words.index("--seed") + 1] == str(episode.seed) and "--faults" not in words
        assert Fault.parse(words[words.index("--fault") + 1]) == drawn[0]  # the very fault drawn, to the last bit
        assert episode.drawn_faults() == [{"kind": "steering_stuck", "start_s": drawn[0].start_s,
                                           "end_s": drawn[0].end_s, "magnitude": 1.0}]


def test_a_nominal_soak_injects_no_fault_and_its_command_names_none():
    for episode in plan(3, 7000, 60.0, faults="none", scenarios=(("town", 100.0), ("runs/nets/my.toml", 80.0))):
        assert run_faults(episode.config(), 60.0) == () and episode.drawn_faults() == []
        assert "--fault" not in episode.command() and episode.command().endswith("--duration 60")
