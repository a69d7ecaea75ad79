"""Fixtures the known cases share: the stack as it was before a rule, so a case's counterfactual replays as found."""

from dataclasses import replace

import pytest

from hierarchy.types import WorldModel
from planners import right_of_way
from scenarios.world import SumoWorld


@pytest.fixture
def before_the_ways_apart(monkeypatch) -> None:
    """The stack before 2026-12-24's seventh session: a car on a way through the junction that meets the ego's nowhere
    was predicted straight on, and one standing on a connection that gives way to the ego's was passed as any other."""
    junction_map = SumoWorld._junction_map
    monkeypatch.setattr(SumoWorld, "_junction_map",
                        lambda self, *args: replace(junction_map(self, *args), ways_apart=()))
    clearance = right_of_way.standing_clearance_m
    monkeypatch.setattr(right_of_way, "standing_clearance_m",
                        lambda track, lies_rad, junction, foe, config: clearance(track, lies_rad, junction, None, config))


@pytest.fixture
def before_the_foes_speeding_up(monkeypatch) -> None:
    """The stack before round 20 (2026-12-25, docs/reliability.md): a car on a foe's connection inside the junction
    was predicted on at its speed only, never speeding up."""
    monkeypatch.setattr(right_of_way, "distance_speeding_up_m", lambda steps_s, speed_mps, *_: speed_mps * steps_s)


@pytest.fixture
def before_bodies_beyond_the_leader(monkeypatch) -> None:
    """The stack before round 21's fault soak (2026-12-25, docs/reliability.md): of the bodies in the ego's way only
    the nearest was braked for."""
    leaders_in_path = WorldModel.leaders_in_path
    monkeypatch.setattr(WorldModel, "leaders_in_path", lambda self, margin_m=0.3, toward_d=None, lane_offset=0,
                        beyond_slower_than_mps=2.0: leaders_in_path(self, margin_m, toward_d)[:1])
