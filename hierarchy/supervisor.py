"""Supervisors that review the tactical layer's proposals."""

from __future__ import annotations

from hierarchy.types import Decision, Maneuver, WorldModel


class PassThroughSupervisor:
    """Approves every maneuver whose target lane exists; a placeholder for the safety supervisor."""

    name = "pass-through"

    def review(self, world: WorldModel, proposed: Maneuver) -> Decision:
        if world.lanes.has_lane(proposed.lane_offset):
            return Decision(proposed=proposed, approved=proposed)
        return Decision(proposed=proposed, approved=Maneuver.KEEP_LANE, decided_by="supervisor",
                        override_reason="no_lane")
