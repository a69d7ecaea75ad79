"""A hand-written tactical policy in ten lines: overtake on the left when the car ahead is slower and the gap is free."""

from hierarchy.types import Maneuver, WorldModel


def overtake_when_slow(world: WorldModel) -> Maneuver:
    """Change left behind a car slower than 90 % of the limit when the left lane has room; else keep the lane."""
    ahead, _ = world.neighbours(0)
    slower = ahead is not None and ahead.gap_m < 50.0 and ahead.track.speed_mps < 0.9 * world.lanes.ego_lane.speed_limit_mps
    left_ahead, left_behind = world.neighbours(1) if world.lanes.has_lane(1) else (None, None)
    room = world.lanes.has_lane(1) and (left_ahead is None or left_ahead.gap_m > 40.0) \
        and (left_behind is None or left_behind.gap_m > 20.0)
    return Maneuver.CHANGE_LEFT if slower and room else Maneuver.KEEP_LANE


def zigzag(world: WorldModel) -> Maneuver:
    """A deliberately bad policy: asks for a lane change at every decision (the supervisor keeps it safe)."""
    return Maneuver.CHANGE_LEFT if world.lanes.has_lane(1) else Maneuver.CHANGE_RIGHT
