"""The Stack on synthetic straight lanes (a unit test of the tick logic; SUMO runs in tests/scenarios)."""

from dataclasses import replace

import numpy as np
import pytest

from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import KinematicBicycle
from hierarchy.policies import CallablePolicy, KeepLanePolicy, resolve_policy
from hierarchy.run.closed_loop import LANE_WIDTH_M
from hierarchy.stack import Stack, StackConfig, assign_lanes
from hierarchy.supervisor import PassThroughSupervisor
from hierarchy.types import EgoState, GroundTruth, Maneuver, RouteContext, Track
from perception.oracle import GroundTruthOracle
from planners.trajectory.planner import FrenetPlanner
from tests.conftest import STRAIGHT

NO_TRAFFIC = GroundTruth(0.0, (), np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), ())


def drive(policy, seconds, start=EgoState(0.0, LANE_WIDTH_M, 0.0, 25.0), supervisor=None):
    stack = Stack(policy, supervisor or PassThroughSupervisor(), FrenetPlanner(), PurePursuitController(),
                  GroundTruthOracle(), StackConfig(tactical_period_s=0.5))
    plant = KinematicBicycle(start)
    decisions, states = [], []
    for k in range(int(seconds / 0.1)):
        s = plant.state
        lanes = STRAIGHT.geometry(s.x, s.y)
        ego = EgoState(s.x, s.y, s.yaw, s.speed_mps, s.accel_mps2, s.steer_rad, lanes.ego_lane.lane_id,
                       lanes.lane_index, lanes.ego_lane.ego_s, lanes.ego_lane.ego_d)
        out = stack.tick(k * 0.1, ego, NO_TRAFFIC, lanes, RouteContext(("e",)))
        if out.decision is not None:
            decisions.append((k * 0.1, out.decision))
        states.append(plant.step(out.command, 0.1))
    return decisions, states


def test_tactical_decisions_come_at_the_tactical_period():
    decisions, _ = drive(KeepLanePolicy(), 3.0)
    assert [round(t, 1) for t, _ in decisions] == [0.0, 0.5, 1.0, 1.5, 2.0, 2.5]


def test_an_approved_lane_change_runs_until_the_ego_is_centred_in_the_target_lane():
    asked = []

    def once_left(world):
        asked.append(world.t)
        return Maneuver.CHANGE_LEFT if len(asked) == 1 else Maneuver.KEEP_LANE

    decisions, states = drive(CallablePolicy(once_left), 12.0)
    assert decisions[0][1].approved is Maneuver.CHANGE_LEFT
    assert abs(states[-1].y - 2 * LANE_WIDTH_M) < 0.05
    # no decision is asked for while the change runs
    assert asked[1] - asked[0] > 1.0


class ScriptedAborts(PassThroughSupervisor):
    """Calls for an abort the first time it is asked about each listed target offset (a fake of one hook)."""

    def __init__(self, offsets):
        self.pending, self.asked = list(offsets), []

    def should_abort(self, world, target_offset, returning=False):
        self.asked.append((round(world.t, 1), target_offset, world.lanes.lane_index))
        if self.pending and self.pending[0] == target_offset:
            self.pending.pop(0)
            return True
        return False


def once_left(world):
    return Maneuver.CHANGE_LEFT if world.t == 0.0 else Maneuver.KEEP_LANE


def test_an_abort_before_the_ego_is_across_keeps_it_in_its_lane():
    supervisor = ScriptedAborts([1])
    _, states = drive(CallablePolicy(once_left), 8.0, supervisor=supervisor)
    assert abs(states[-1].y - LANE_WIDTH_M) < 0.05
    assert supervisor.asked[0][:2] == (0.0, 1) and len(supervisor.asked) < 40


def test_an_abort_once_across_returns_to_the_origin_lane():
    supervisor = ScriptedAborts([0])
    _, states = drive(CallablePolicy(once_left), 12.0, supervisor=supervisor)
    assert abs(states[-1].y - LANE_WIDTH_M) < 0.05
    assert max(s.y for s in states) > 1.5 * LANE_WIDTH_M  # it was across


def test_a_return_whose_lane_closes_before_the_ego_is_back_stays_in_the_lane_it_is_in():
    supervisor = ScriptedAborts([0, -1])  # across, abort; on the way back, the origin lane closes too
    _, states = drive(CallablePolicy(once_left), 12.0, supervisor=supervisor)
    assert abs(states[-1].y - 2 * LANE_WIDTH_M) < 0.05
    assert not supervisor.pending
    returns = [a for a in supervisor.asked if a[1] == -1]
    assert len(returns) == 1 and returns[0][2] == 2  # asked once, from the target lane; never again after


def test_a_change_towards_a_missing_lane_is_overridden():
    decisions, states = drive(CallablePolicy(lambda w: Maneuver.CHANGE_RIGHT), 2.0,
                              EgoState(0.0, 0.0, 0.0, 25.0))
    assert all(d.approved is Maneuver.KEEP_LANE and d.override_reason == "no_lane" for _, d in decisions)
    assert abs(states[-1].y) < 1e-6


def test_tracks_are_assigned_to_lanes_relative_to_the_ego():
    lanes = STRAIGHT.geometry(100.0, LANE_WIDTH_M)
    tracks = [Track(0, np.array([130.0, 2 * LANE_WIDTH_M + 0.4, 20.0, 0.0]), np.zeros((4, 4))),
              Track(1, np.array([80.0, 0.2, 20.0, 0.0]), np.zeros((4, 4))),
              Track(2, np.array([120.0, LANE_WIDTH_M, -20.0, 0.0]), np.zeros((4, 4))),  # oncoming
              Track(3, np.array([90.0, 12 * LANE_WIDTH_M, 20.0, 0.0]), np.zeros((4, 4)))]  # off the road
    out = assign_lanes(tracks, lanes, lanes.ego_lane.ego_s, 1.0)
    assert [t.lane_index for t in out] == [2, 0, None, None]
    assert out[0].s == np.float64(30.0) and abs(out[0].d - (LANE_WIDTH_M + 0.4)) < 1e-9
    assert out[1].s == -20.0


def test_lane_assignment_keeps_what_the_tracker_knows_of_a_track():
    # it dropped the heading a standing track last moved in, so the junction checks saw every one as never seen moving
    lanes = STRAIGHT.geometry(100.0, LANE_WIDTH_M)
    parked = Track(4, np.array([120.0, 0.0, 0.0, 0.0]), np.eye(4), 12.0, 2.5, age_s=3.0, last_update_s=7.0,
                   heading_rad=0.4)
    (out,) = assign_lanes([parked], lanes, lanes.ego_lane.ego_s, 1.0)
    assert (out.heading_rad, out.length_m, out.width_m, out.age_s, out.last_update_s) == (0.4, 12.0, 2.5, 3.0, 7.0)


def test_policy_registry_names_the_known_policies():
    import pytest

    assert isinstance(resolve_policy("keep-lane"), KeepLanePolicy)
    with pytest.raises(ValueError, match="unknown policy 'bogus': registered policies are keep-lane"):
        resolve_policy("bogus")
    assert resolve_policy(lambda w: 0).act(None) is Maneuver.KEEP_LANE


class OnlyKeepLane(PassThroughSupervisor):
    """A supervisor that allows nothing but keeping the lane."""

    def allowed(self, world):
        return np.array([True, False, False])


def test_a_learned_policy_masks_its_actions_with_the_stacks_own_supervisor(straight_world):
    from planners.tactical.learned import ObservationPolicy

    world = straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 25.0))  # the middle of three free lanes
    always_left = ObservationPolicy(lambda obs: 1)
    assert always_left.act(world) is Maneuver.CHANGE_LEFT  # no supervisor yet: the lane exists
    Stack(always_left, OnlyKeepLane(), FrenetPlanner(), PurePursuitController(), GroundTruthOracle())
    assert always_left.act(world) is Maneuver.KEEP_LANE and always_left.masked_actions == 1
    assert always_left.replaced_choices() == {"masked_to_fsm": 1, "nan_guard": 0, "route_to_fsm": 0}
    always_left.reset()  # a new episode counts afresh
    assert always_left.replaced_choices() == {"masked_to_fsm": 0, "nan_guard": 0, "route_to_fsm": 0}


def test_where_the_route_needs_a_lane_change_soon_the_fsm_chooses_for_a_learned_policy(straight_world):
    from dataclasses import replace

    from planners.tactical.learned import ObservationPolicy

    world = straight_world(EgoState(0.0, LANE_WIDTH_M, 0.0, 25.0))
    always_left = ObservationPolicy(lambda obs: 1)
    turn_right = replace(world, route=replace(world.route, required_lane_offset=-1, distance_to_mandatory_change_m=300.0))
    assert always_left.act(turn_right) is not Maneuver.CHANGE_LEFT  # away from the turn: not the learned choice
    assert always_left.replaced_choices()["route_to_fsm"] == 1
    far = replace(world, route=replace(world.route, required_lane_offset=-1, distance_to_mandatory_change_m=5000.0))
    assert always_left.act(far) is Maneuver.CHANGE_LEFT  # far from the turn: its own choice


def test_a_layer_without_a_hook_the_stack_calls_is_named_when_the_stack_is_built():
    class ReviewOnly:
        def review(self, world, proposed):
            return None

    with pytest.raises(TypeError, match=r"supervisor .*ReviewOnly.* lacks allowed, should_abort, emergency_brake"):
        Stack(KeepLanePolicy(), ReviewOnly(), FrenetPlanner(), PurePursuitController(), GroundTruthOracle())
    with pytest.raises(TypeError, match="perception .* lacks degraded"):
        Stack(KeepLanePolicy(), PassThroughSupervisor(), FrenetPlanner(), PurePursuitController(), object())


@pytest.mark.parametrize("returned", [7, None, "left"])
def test_a_policy_that_returns_no_maneuver_is_named(returned):
    expected = rf"tactical policy 'bad' returned {returned!r}; act\(world\) must return a Maneuver"
    with pytest.raises(TypeError, match=expected):
        drive(CallablePolicy(lambda world: returned, name="bad"), 0.2)


class SteeringStuck:
    """An actuator monitor that has declared the steering stuck (or nothing)."""

    def __init__(self, fault="steering"):
        self.fault = fault

    def update(self, ego, last_command):
        return self.fault

    def compensate(self, command):
        return command


class MarkingFallback:
    """A steering fallback that marks the commands it is handed."""

    def __init__(self):
        self.calls = 0

    def command(self, command, ego, lane):
        self.calls += 1
        return replace(command, brake_yaw_moment_nm=123.0)


class AlwaysBraking(PassThroughSupervisor):
    def emergency_brake(self, world):
        return True


@pytest.mark.parametrize("fault, supervisor, marked", [("steering", PassThroughSupervisor(), True),
                                                       ("braking", PassThroughSupervisor(), False),
                                                       (None, PassThroughSupervisor(), False),
                                                       ("steering", AlwaysBraking(), False)])
def test_the_steering_fallback_acts_only_with_the_steering_stuck_and_never_against_emergency_braking(
        fault, supervisor, marked):
    fallback = MarkingFallback()
    stack = Stack(KeepLanePolicy(), supervisor, FrenetPlanner(), PurePursuitController(), GroundTruthOracle(),
                  actuator_health=SteeringStuck(fault), steering_fallback=fallback)
    lanes = STRAIGHT.geometry(0.0, LANE_WIDTH_M)
    ego = EgoState(0.0, LANE_WIDTH_M, 0.0, 25.0, lane_id=lanes.ego_lane.lane_id, lane_index=lanes.lane_index,
                   s=lanes.ego_lane.ego_s, d=lanes.ego_lane.ego_d)
    out = stack.tick(0.0, ego, NO_TRAFFIC, lanes, RouteContext(("e",)))
    assert (out.command.brake_yaw_moment_nm == 123.0) is marked and fallback.calls == int(marked)
    if isinstance(supervisor, AlwaysBraking):
        assert out.command.accel_mps2 == -8.0
