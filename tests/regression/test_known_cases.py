"""Episodes that once ended in an ego-at-fault collision: each must end without one, for every policy.

highway, seed 88000, 1,600 veh/h/lane, 120 s (stop-and-go at the on-ramp merge): the shipped DQN
changed left at 2.6 m/s, aborted before it was across, aborted the return too, and then the
re-planned reference swung right (from the old plan's lateral velocity, not the ego's) into
v85 at t = 115.3 s: a cut-in at fault. The unit tests of the two fixes are in
tests/planners/trajectory/test_planner.py (re-planning from the ego's own lateral motion) and
tests/hierarchy/test_supervisor.py (no discretionary lane change in a queue).

The fault soak's highway episodes that ended at fault (`bench/soak.py --episodes 1000 --seed 1000`,
each a 60-s episode with its random sensor fault): three (3,001,638, 3,001,703 and 3,001,815) were a
lane change met by a car merging into the same lane from the far side (twice from the on-ramp).
SUMO's lane-level check had them collide while the bodies stayed 1.7 m and more apart (a car
changing lanes fills both lanes there): such contacts are now counted apart as
`sumo_lane_contacts`, not as collisions (scenarios/world.py). Where the bodies did touch, a car
whose centre is beyond the ego's lane edge while the ego's body keeps inside it is the one that
came in (scenarios/collision.py). The others were
noisy or missing detections around a lane change, where the ego aborted back over the boundary on
untrusted tracks, in front of a car it no longer tracked (3,001,412; now a change under way on
degraded perception is finished in, or kept to, the lane the ego is in).

The four at the intersection (fsm 3,001,964, dqn 3,001,144 and 3,001,744, random 3,001,149) were all the
same: a left turn on a green without priority, straight into an oncoming car, once the fault had
changed the timing. The ego now gives way (planners/right_of_way.py); with gap acceptance switched
off the same episodes still end in those collisions, now classed by right of way.

A policy early in training (`bench/ablation.py`, variant `prioritized`, training seed 1, its
checkpoint at 1,500 steps, kept in fixtures/) on the held-out evaluation seed 1,000,000,002 at
1,000 veh/h/lane: the ego at 21.7 m/s changed left at the on-ramp, aborted after crossing the
boundary and returned to lane 1, while v63 in the ending acceleration lane ahead-right braked from
20 to 10 m/s and then cut into lane 1 11 m ahead (t = 104.7 s); the AEB fired at 104.3 s on the merge
it predicts 1 s ahead, too late, and the ego ran into v63 at 105.5 s: `front`, at fault. The planner
followed only leaders in its lane. Now a car ahead in a lane beside the ego's that stops with no way
on (an acceleration lane, a lane drop; not a lane that turns off the route at a junction), so near its
end that it must merge within 4 s, is a leader already (`planners.trajectory.planner.merging_leaders`).

The first fault soak of the town and the intersection (600 episodes, seeds 3,002,000-599): 8 at fault.
A minimal-risk stop that ended inside a junction, then drove on when the sensor recovered (town random
3,002,112, fsm 3,002,522): the stop now ends at the line, or after the junction. Cars standing half over a
lane line passed with 0.1 m to spare by the estimate and touched (fsm 3,002,282, dqn 3,002,524, intersection
dqn 3,002,057): the overlap leader keeps 0.3 m. A car oncoming past the ego standing at its stop line (dqn
3,002,152) was booked as the ego's fault (`front`): it is `hit_while_standing`. A 12-m truck standing with its
centre outside the junction and its front across the ego's left turn, first seen after a dropout (fsm
3,002,540): a standing track never seen moving may lie any way. One is open: fsm 3,002,408, the same truck
geometry, matched to a foe path that lies along the ego's (see docs/reliability.md).

town, fsm, seed 6115, found when the planner took urban car-following parameters: the ego changed left
behind a car braking for a red light, slowed below walking pace half over the line, was assigned to the new
lane (no leader there) and accelerated into the car it still overlapped in the old one (`front`, at fault).
A track ahead whose width overlaps the ego's is now a leader whatever lane either is assigned to, for the
planner and the AEB (`WorldModel.leader_in_path`).

town, fsm, seed 6100, found when the world began to read SUMO's vehicles as far as the sensors reach: turning left
from the major road, the ego stopped mid-turn for a car creeping in from the minor road (its sweep passed 0.5 m from
that car's nose), stood with its tail in that car's lane, and SUMO's driver, which does not see the ego, drove into
its side. It was booked at fault by right of way: the attribution counted every lane that meets the ego's inside the
junction, not only those of the connections the ego gives way to. Now a moving car whose connection gives way to the
ego's is passed closer (`GapAcceptance.priority_crossing_clearance_m`), and the collision as then is `hit_from_side`.

intersection, fsm, seed 6111: oncoming turners that never crossed the ego's way held it at its waiting point to
the end of the green; a car long signalling a turn its lane takes away from the ego's path is now taken at its word.

highway, dqn, seed 2,000,000,002 at 1,200 veh/h/lane, found in the DQN-against-FSM evaluation on unseen seeds: a
change aborted on the line in a merge queue, SUMO's lane of the ego flipping with its front bumper, a car from the
on-ramp moving in beside it, the return aborted at each flip. SUMO now places the ego by its centre's lane
(`WorldConfig.sumo_lane_by_centre`) and a return is not aborted for slowness.
"""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from controllers.brake_steer import BrakeSteering
from hierarchy.faults import FAULT_KINDS, Fault
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from hierarchy.supervisor import SafetySupervisor, SupervisorConfig
from hierarchy.types import WorldModel
from perception.health import HealthConfig
from perception.pipeline import PerceptionConfig
from perception.sensor import DEFAULT_FIELDS_OF_VIEW, SensorConfig
from perception.tracker import MultiObjectTracker, TrackerConfig
from planners import right_of_way
from planners.right_of_way import GapAcceptance, predicted_motions
from planners.trajectory import planner as planner_module
from planners.trajectory.idm import IDMParams
from planners.trajectory.planner import FrenetPlanner, TrajectoryConfig
from scenarios.bodies import BodyTrails
from scenarios.random_net import RandomNetConfig, generate_random_net
from scenarios.world import SumoWorld, WorldConfig
from tests.regression.controllers_as_found import OSQP_BEFORE_2026_12_24

SOAK_CASES = [("highway", "dqn", 3001412, 1600.0), ("highway", "random", 3001625, 600.0),
              ("highway-exit", "dqn", 3001638, 1000.0), ("highway-exit", "random", 3001703, 1000.0),
              ("highway", "dqn", 3001815, 600.0)]
# the first soak of the town (bench/soak.py --episodes 600 --seed 2000 --scenarios town:100,intersection:300)
JUNCTION_SOAK_CASES = [("intersection", "dqn", 3002057, 300.0), ("town", "random", 3002112, 100.0),
                       ("town", "dqn", 3002152, 100.0), ("town", "fsm", 3002282, 100.0),
                       ("town", "fsm", 3002522, 100.0), ("town", "dqn", 3002524, 100.0),
                       ("town", "fsm", 3002408, 100.0), ("town", "fsm", 3002540, 100.0)]
LEFT_TURNS = [("fsm", 3001964), ("dqn", 3001144), ("dqn", 3001744), ("random", 3001149)]
SOAKED_FIELDS_OF_VIEW = tuple(replace(f, range_m=160.0) if f.name == "front_long" else f
                              for f in DEFAULT_FIELDS_OF_VIEW if "corner" not in f.name)
# the world the soaks ran in: SUMO's vehicles read within 150 m of the ego (now as far as the sensors reach), the
# ego placed in SUMO by its front bumper (now by its centre's lane), so
# that an episode replayed "as then" meets the situation it was found in
AS_SOAKED = WorldConfig(context_range_m=150.0, sumo_lane_by_centre=False)
# before 2026-12-24's third session: a lane change could start with the ego still moving across its lane, and an
# abort's return asked for as much lateral acceleration as the curvature limit gave at its speed
UNSETTLED_LANE_CHANGES = dict(lane_change_max_lateral_speed_mps=1e9)
ABORTS_AS_SHARP_AS_THEN = TrajectoryConfig(abort_max_lat_accel_mps2=math.inf)
AS_FOUND = WorldConfig(sumo_lane_by_centre=False)  # the junction bench's episodes, found in the wider world
# the gap acceptance before 2026-12-24: a track crossing inside was waited for where the ways meet, not at the line, and
# a car waiting at its line outside the junction was passed at crossing_clearance_m
BEFORE_THE_TURNS = dict(line_stop_decel_mps2=0.0, waiting_outside_clearance_m=0.5)
MERGE_QUEUE = dict(scenario="highway", seed=88000, density_veh_h_lane=1600.0, duration_s=120.0)
EARLY_POLICY = Path(__file__).parent / "fixtures" / "prioritized_seed1_step1500"
# the DQN shipped when these episodes were found (trained 2026-12-12): the one shipped since starts otherwise
SOAKED_DQN = Path(__file__).parent / "fixtures" / "dqn_shipped_2026-12-12"


def as_found(policy: str) -> str:
    """The policy spec as the episode was found: ``dqn`` is the DQN shipped then."""
    return f"dqn:{SOAKED_DQN}" if policy == "dqn" else policy


@pytest.mark.parametrize("policy", ["dqn", "fsm", "random"])
def test_stop_and_go_at_the_merge_ends_without_an_at_fault_collision(policy):
    result = run_episode(RunConfig(policy=as_found(policy), **MERGE_QUEUE))
    assert [c for c in result.collisions if c.ego_at_fault] == []
    assert result.metrics["distance_km"] > 0.8  # it drove on through the queue


def test_a_car_that_must_merge_from_the_on_ramp_ahead_is_slowed_for():
    result = run_episode(RunConfig(scenario="highway", policy=f"dqn:{EARLY_POLICY}", seed=1_000_000_002,
                                   density_veh_h_lane=1000.0, duration_s=90.0))
    assert [c for c in result.collisions if c.ego_at_fault] == []


@pytest.mark.parametrize("scenario,policy,seed,density", SOAK_CASES + JUNCTION_SOAK_CASES)
def test_the_soaks_cases_end_without_an_at_fault_collision(scenario, policy, seed, density):
    result = run_episode(RunConfig(scenario=scenario, policy=as_found(policy), seed=seed, density_veh_h_lane=density,
                                   duration_s=60.0, random_faults=True))
    assert [c for c in result.collisions if c.ego_at_fault] == []
    assert result.metrics["degraded_s"] > 0.0  # its fault was there and seen


# the first junction soak with every fault kind (bench/soak.py --episodes 600 --seed 4000 --faults random-all
# --scenarios town:100,intersection:300): four at-fault collisions, each after a sensor fault (frozen or noisy)
ALL_FAULTS_CASES = {"inside_with_priority": ("town", "dqn", 3004086, 100.0),
                    "slow_change_before_red": ("town", "random", 3004178, 100.0),
                    "noticed_late": ("intersection", "random", 3004467, 300.0),
                    "standing_in_the_turn": ("town", "random", 3004586, 100.0),
                    "stopped_a_hair_inside": ("town", "dqn", 3004422, 100.0),
                    "change_before_red_at_5_mps": ("town", "fsm", 3004528, 100.0)}


def all_faults_case(name: str, **changes) -> list[bool]:
    """Who was at fault in each collision of the all-faults soak's episode ``name``."""
    scenario, policy, seed, density = ALL_FAULTS_CASES[name]
    config = RunConfig(scenario=scenario, policy=as_found(policy), seed=seed, density_veh_h_lane=density, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS, world=AS_SOAKED)
    return [c.ego_at_fault for c in run_episode(replace(config, **changes)).collisions]


def along_velocity(track):
    """Which way a moving track was predicted to go before its body's heading was used: its velocity's."""
    return math.atan2(track.mean[3], track.mean[2])


def straight_on_only(track, steps_s, config, foes=(), ways_apart=()):
    """The crossing check's prediction as it was: straight on alone (along the velocity, with ``along_velocity``)."""
    return predicted_motions(track, steps_s, config)[:1]


@pytest.fixture(autouse=True)
def before_the_curve_braking(monkeypatch):
    """Every case here was found before 2026-12-24, when the reference began to brake for a curve ahead at the rate
    that meets it at its speed (the IDM alone eased towards the curve limit) and long vehicles began to lie along the
    path their fronts drove where SUMO's angle departs from it (``scenarios.bodies``): both change episodes with a
    turn or a truck, so they replay as found. The cases found since are in test_known_cases_turns.py."""
    curve_speed_limit = planner_module.curve_speed_limit
    monkeypatch.setattr(planner_module, "curve_speed_limit",
                        lambda *args: (curve_speed_limit(*args)[0], math.inf, math.inf))
    monkeypatch.setattr(BodyTrails, "yaw_rad", lambda self, vid, sumo_yaw_rad: sumo_yaw_rad)


@pytest.fixture
def before_the_bodies(monkeypatch, before_the_ways_apart):
    """The stack before 2026-12-22: conflict zones where the centre lines cross (not where the bodies may touch), a
    track crossing the ego's path predicted straight on, and no rule holding a lane change short of a junction where
    ways cross; the episodes found before then meet their situations again."""
    monkeypatch.setattr("scenarios.world.where_bodies_meet", lambda *args, **kwargs: None)
    monkeypatch.setattr("planners.right_of_way.predicted_motions", straight_on_only)
    monkeypatch.setattr("planners.right_of_way.moving_heading_rad", along_velocity)
    monkeypatch.setattr("hierarchy.supervisor.distance_to_crossing_m", lambda *args, **kwargs: float("inf"))


@pytest.fixture
def before_the_signals(monkeypatch):
    """The stack before a car signalling into a lane beside was taken to be changing into it (2026-12-22, later)."""
    find_neighbours = WorldModel._find_neighbours
    monkeypatch.setattr(WorldModel, "_find_neighbours",
                        lambda self, offset, horizon_s, signalled: find_neighbours(self, offset, horizon_s, False))
    monkeypatch.setattr("planners.trajectory.planner.signalling_leaders", lambda *args: [])


@pytest.fixture
def before_the_lane_change_rules(monkeypatch, before_the_ways_apart):
    """The stack before 2026-12-23: a lane change could start inside a junction and close behind the car ahead in the
    lane it left, and the lateral plan ran in time alone, kept however far the ego fell behind it."""
    monkeypatch.setattr(SafetySupervisor, "_in_junction", lambda self, world: False)
    monkeypatch.setattr("hierarchy.supervisor.gap_to_leader_after_m", lambda *args: math.inf)
    monkeypatch.setattr("planners.trajectory.planner.lateral_clock_rate",
                        lambda speed, config: np.ones_like(np.asarray(speed, dtype=float)))
    init = FrenetPlanner.__init__
    monkeypatch.setattr(FrenetPlanner, "__init__", lambda self, config=TrajectoryConfig():
                        init(self, replace(config, replan_lateral_lag_m=1e9)))


@pytest.fixture
def before_the_junction_hold_while_blind(monkeypatch):
    """The minimal-risk stop before 2026-12-23: nothing kept the ego out of a junction before the stop began."""
    stop_outside_junctions = SafetySupervisor._stop_outside_junctions
    monkeypatch.setattr(SafetySupervisor, "_stop_outside_junctions", lambda self, world, decel_mps2: decel_mps2
                        if decel_mps2 <= 0.0 else stop_outside_junctions(self, world, decel_mps2))


@pytest.fixture
def before_the_brake_steering_limits(monkeypatch):
    """Brake steering before 2026-12-23's second session: traded braking inside junctions and on any curve."""
    command = BrakeSteering.command
    monkeypatch.setattr(BrakeSteering, "lane_steer_rad", lambda self, speed_mps, lane: 0.0)
    monkeypatch.setattr(BrakeSteering, "command", lambda self, stop, ego, lane: command(
        self, stop, replace(ego, lane_id=ego.lane_id.lstrip(":")), lane))


@pytest.fixture
def the_stack_as_then(monkeypatch, before_the_bodies, before_the_lane_change_rules):
    """The world as it was: inside a junction entered with priority it gave the stack no junction."""
    seen_inside = SumoWorld._seen_inside
    monkeypatch.setattr(SumoWorld, "_seen_inside",
                        lambda self: None if self._in_junction_giving_way is None else seen_inside(self))


@pytest.mark.parametrize("name", ["inside_with_priority", "standing_in_the_turn"])
def test_inside_a_junction_entered_with_priority_the_ego_minds_what_stands_in_its_turn(
        name, request):
    # 3,004,086: the ego stood in the junction through a frozen sensor and, on recovery, drove into a car standing
    # 4 m ahead and 2.6 m left of its turn; 3,004,586: the same turn under strong noise. No check looked: the
    # world gave the junction inside only when entered giving way
    assert True not in all_faults_case(name)
    request.getfixturevalue("the_stack_as_then")
    # (and with the minimal-risk stop at the line, as then: 2 m short of it, 3,004,586 never enters the junction; and
    # the health monitors as then: scatter was every detection that fit no track, a dropout ended whatever tentative
    # tracks did)
    as_then = PerceptionConfig(tracker=TrackerConfig(health=HealthConfig(scatter_radius_m=1e9,
                                                                         release_lost_tentative_rate=1e9)))
    assert all_faults_case(name, safety=SupervisorConfig(junction_stop_short_m=0.0), sensing=as_then)[-1:] == [True]


def test_slow_the_ego_changes_lanes_only_with_room_to_finish_the_change():
    # 3,004,178: after a frozen sensor, 9 m short of a red light, the ego changed lanes for its route at walking
    # pace, stopped at the line 38 degrees across it with its tail in the lane it left, and the truck behind there
    # drove into it at the green (cut_in). With the rule off the episode collided so until the crossing check measured
    # bodies, which changes its course; the rule's own test is in tests/hierarchy/test_supervisor.py
    assert True not in all_faults_case("slow_change_before_red")


def test_the_stop_on_a_fault_noticed_late_keeps_to_the_leader_seen_before_it():
    # 3,004,467: under 8.6 times the sensor noise the queue's last car, 7 m ahead at 1 m/s, seemed to turn
    # across the lane and lost its lane; the ego lost its leader and accelerated, and the monitor flagged the
    # fault 0.3 s later: the stop kept to "no leader" and the ego ran into the car
    assert True not in all_faults_case("noticed_late")
    assert all_faults_case("noticed_late", safety=SupervisorConfig(fault_noticed_late_s=0.0)) == [True]


def test_a_partial_dropout_that_thins_the_tracks_out_is_noticed(monkeypatch):
    # 73 % of the detections lost from 14 s: the monitor needed three tracks expected per frame, and as the
    # tracks died fewer were expected (53-59 over 20 frames, 60 needed); the ego changed lanes into a car it had lost
    config = RunConfig(scenario="highway", policy="random", seed=3001115, density_veh_h_lane=600.0, duration_s=60.0,
                       random_faults=True, world=AS_SOAKED)
    result = run_episode(config)
    assert [c for c in result.collisions if c.ego_at_fault] == []
    assert result.metrics["degraded_s"] > 20.0  # the fault lasts 25.3 s
    three_per_frame = TrackerConfig(health=HealthConfig(window_min_expected=3.0))
    as_before = replace(config, sensing=PerceptionConfig(tracker=three_per_frame))
    assert run_episode(as_before).metrics["degraded_s"] < 20.0  # noticed late
    # and the collision it led to, now also stopped by the AEB on the car the changing ego overlaps as it reappears
    monkeypatch.setattr(WorldModel, "leaders_in_path", lambda self, *args, **kwargs: ())
    assert [c.ego_at_fault for c in run_episode(as_before).collisions] == [True]


def test_a_lane_change_given_up_over_the_line_minds_the_car_in_the_lane_it_straddles(monkeypatch, request):
    # town, fsm, seed 6115: a change left begun behind a car braking for a red light ended over the lane line at
    # walking pace; assigned to the new lane, the ego saw no leader there and drove into the car it still overlapped
    config = RunConfig(scenario="town", policy="fsm", seed=6115, duration_s=35.0, world=AS_FOUND)
    result = run_episode(config)
    assert [c for c in result.collisions if c.ego_at_fault] == []
    monkeypatch.setattr(WorldModel, "leaders_in_path", lambda self, *args, **kwargs: ())
    request.getfixturevalue("before_the_bodies")
    # and with no room asked for a lane change before a red light, as then (the room rules, later, stop that change)
    as_then = replace(config, safety=SupervisorConfig(slow_lane_change_room_m=0.0, lane_change_room_s=0.0),
                      controller=OSQP_BEFORE_2026_12_24)
    assert [c.ego_at_fault for c in run_episode(as_then).collisions] == [True]

@pytest.mark.parametrize("policy,seed", LEFT_TURNS)
def test_a_left_turn_on_a_green_without_priority_gives_way(policy, seed):
    config = RunConfig(scenario="intersection", policy=as_found(policy), seed=seed, density_veh_h_lane=300.0,
                       duration_s=60.0, random_faults=True, world=AS_SOAKED)
    result = run_episode(config)
    assert [c for c in result.collisions if c.ego_at_fault] == []
    assert result.metrics["overrides_by_reason"].get("give_way", 0) >= 1  # it waited for the oncoming car
    # matches no track, looks at no crossing, assumes nothing where it cannot see
    blind = GapAcceptance(lane_match_m=1e-6, crossing_lookahead_m=1e-6, check_view=False)
    blind_to_right_of_way = SupervisorConfig(gap_acceptance=blind)
    following_then = TrajectoryConfig(urban_idm=IDMParams())  # the car-following these were found with: their timing
    (collision,) = run_episode(replace(config, safety=blind_to_right_of_way, planner=following_then)).collisions
    assert collision.kind == "right_of_way" and collision.ego_at_fault
    assert "gives way ('g')" in collision.rule


@pytest.mark.parametrize("scenario,policy,seed,density", [c for c in SOAK_CASES if c[2] in (3001638, 3001703)])
def test_a_lane_level_contact_of_bodies_apart_is_counted_apart_not_as_a_collision(scenario, policy, seed, density,
                                                                                  before_the_signals,
                                                                                  before_the_lane_change_rules):
    # the sensor and tracker of the soak (no corner radars, a 160-m front radar, constant-velocity filters), and its
    # minimal-risk stop (on the last healthy tick's leader alone): its trace
    # its scatter monitor, which counted every detection that fit no track however far from any, and no car signalling
    # from the lane beyond the target taken to change into it
    as_soaked = PerceptionConfig(sensor=SensorConfig(fields_of_view=SOAKED_FIELDS_OF_VIEW),
                                 tracker=TrackerConfig(motion_model="cv", health=HealthConfig(scatter_radius_m=1e9)))
    result = run_episode(RunConfig(scenario=scenario, policy=as_found(policy), seed=seed, density_veh_h_lane=density,
                                   duration_s=60.0, random_faults=True, sensing=as_soaked, world=AS_SOAKED,
                                   safety=SupervisorConfig(fault_noticed_late_s=0.0,
                                                           established_perception_for_lane_change=False,
                                                           **UNSETTLED_LANE_CHANGES),
                                   planner=ABORTS_AS_SHARP_AS_THEN))
    assert result.collisions == () and result.metrics["sumo_lane_contacts"] == 1


def test_the_minimal_risk_stop_leaves_the_front_on_the_approach(request):
    # 3,004,422 (the all-faults soak's rerun): the stop for a frozen sensor aimed at the stop line and ended with the
    # front a few centimetres past it; when the sensor came back at the amber the stack, "inside", drove on to clear
    # the junction, into a 12-m truck turning left into the same exit (front, at fault). It now stands 2 m short of
    # the line. Stopped at the line as then, the ego still drives in, but it now brakes for the truck's body, not its
    # centre, and stands when the truck's tail sweeps into it (not at fault)
    assert all_faults_case("stopped_a_hair_inside") == []
    request.getfixturevalue("before_the_bodies")
    request.getfixturevalue("before_the_junction_hold_while_blind")
    assert all_faults_case("stopped_a_hair_inside", safety=SupervisorConfig(junction_stop_short_m=0.0)) == [False]


def test_a_lane_change_is_not_begun_where_it_cannot_be_finished_before_a_red_light(request):
    # 3,004,528 (the all-faults soak): a route lane change begun at 5.06 m/s, 10 m before a red light the ego then
    # braked for, went on at walking pace and left the ego standing 49 degrees across both lanes; the car in the lane
    # it had left drove into its tail (hit_from_behind, not at fault by the rules, but the ego's doing)
    assert all_faults_case("change_before_red_at_5_mps") == []
    request.getfixturevalue("before_the_bodies")
    request.getfixturevalue("before_the_lane_change_rules")
    assert all_faults_case("change_before_red_at_5_mps",
                           safety=SupervisorConfig(slow_lane_change_room_m=0.0, lane_change_room_s=0.0)) == [False]


def test_at_the_waiting_point_the_ego_takes_oncoming_turners_at_their_signals_word():
    # intersection, fsm, seed 6111: the oncoming left-turners (to the south) and right-turners (to the north) rode
    # the straight-on lanes the ego yields to and held it at its waiting point until the end of the green, 86 m
    # short of its destination at the episode's end; SUMO's own driver went through the gaps between them
    config = RunConfig(scenario="intersection", policy="fsm", seed=6111)
    result = run_episode(config)
    assert result.metrics["goal_reached_rate"] == 1.0 and result.metrics["collisions"] == 0
    deaf = SupervisorConfig(gap_acceptance=GapAcceptance(indicator_trust_s=1e9))  # no signal is ever trusted
    assert run_episode(replace(config, safety=deaf)).metrics["goal_reached_rate"] == 0.0


def test_turning_with_priority_the_ego_passes_a_car_creeping_in_from_the_minor_road_rather_than_stop_before_it(
        request):
    config = RunConfig(scenario="town", policy="fsm", seed=6100, world=AS_FOUND)
    result = run_episode(config)
    assert result.outcome == "goal" and result.collisions == ()
    request.getfixturevalue("before_the_bodies")
    as_then = replace(config, safety=SupervisorConfig(gap_acceptance=GapAcceptance(priority_crossing_clearance_m=0.5,
                                                                                   **BEFORE_THE_TURNS),
                                                      junction_exit_room_m=0.0))  # nor waiting out of a junction
    assert [(c.kind, c.ego_at_fault) for c in run_episode(as_then).collisions] == [("hit_from_side", False)]


def test_a_lane_change_given_up_in_a_merge_queue_is_not_taken_back_over_a_car_merging_beside_it(monkeypatch):
    # highway, dqn, seed 2,000,000,002 at 1,200 veh/h/lane: changing left in the queue before the on-ramp's merge,
    # slowed to 5 m/s, the change was aborted on the line; SUMO, which had the ego by its front bumper, now placed it
    # in the lane it was leaving, and a car from the on-ramp moved in beside it. Each flip of that lane aborted the
    # return towards the other lane, and the ego, back to the first, steered into the car: `front`, at fault
    config = RunConfig(scenario="highway", policy=as_found("dqn"), seed=2000000002, density_veh_h_lane=1200.0,
                       duration_s=120.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []
    should_abort = SafetySupervisor.should_abort
    monkeypatch.setattr(SafetySupervisor, "should_abort", lambda self, world, offset, returning=False:
                        should_abort(self, world, offset))
    as_then = replace(config, world=WorldConfig(sumo_lane_by_centre=False),
                      safety=SupervisorConfig(established_perception_for_lane_change=False, **UNSETTLED_LANE_CHANGES),
                      planner=replace(ABORTS_AS_SHARP_AS_THEN, abort_max_curvature_1pm=math.inf))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(as_then).collisions] == [("front", True)]


def test_no_lane_change_before_perception_is_established_and_a_sensor_blind_from_the_start_is_noticed():
    # highway all-faults soak, dqn 3,005,930 at 1,600 veh/h/lane: a 93 % dropout from 0.15 s after the start; no
    # track was ever confirmed, so no monitor expected one, and on an empty picture the DQN changed lanes at once,
    # into a truck beside it (front, at fault, 2.5 s in). Now the change waits for perception to be established, the
    # blindness is noticed (tentative tracks lost, none confirmed) and the ego stops in its lane
    config = RunConfig(scenario="highway", policy=as_found("dqn"), seed=3005930, density_veh_h_lane=1600.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["degraded_s"] > 15.0
    as_then = replace(config, safety=SupervisorConfig(established_perception_for_lane_change=False),
                      sensing=PerceptionConfig(tracker=TrackerConfig(health=HealthConfig(window_lost_tentative_rate=1e9))))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(as_then).collisions] == [("front", True)]


def test_the_ego_is_not_put_beside_a_car_changing_into_its_lane(monkeypatch):
    # highway soak, fsm 3,005,698 at 1,600 veh/h/lane (no fault yet): put into the gap nearest its departure place,
    # the ego stood beside a car 0.9 m across the line from the lane to its right, which cut in 0.7 s later (`front`:
    # its rear was ahead of the ego's centre); the episode's length sets the traffic's demand, so it runs its 60 s
    config = RunConfig(scenario="highway", policy="fsm", seed=3005698, density_veh_h_lane=1600.0, duration_s=60.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []
    monkeypatch.setattr(SumoWorld, "_changing_into", lambda self, lane_index: [])
    assert [(c.t, c.ego_at_fault) for c in run_episode(config).collisions] == [(75.8, True)]


def test_with_the_steering_stuck_the_brakes_keep_the_ego_in_its_lane():
    # highway all-faults soak, random 3,005,429 at 1,200 veh/h/lane: the steering stuck at 0.27 degrees to the left;
    # braking alone (8 m/s^2 from 24 m/s) the ego curved 1.5 m to the left, stood with its front corner in the next
    # lane and a car passing there struck it (`front`, at fault). Braking one side harder now holds it in its lane
    config = RunConfig(scenario="highway", policy="random", seed=3005429, density_veh_h_lane=1200.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["actuator_fault_s"] > 0.0
    assert abs(result.trace.d_m[-1]) < 0.3 and result.trace.speed_mps[-1] < 0.1
    assert [(c.kind, c.ego_at_fault) for c in run_episode(replace(config, brake_steer=None)).collisions] == \
        [("front", True)]


def test_a_truck_turning_past_an_ego_standing_in_its_lane_is_not_the_egos_fault():
    # stuck-steering soak (bench/soak.py --faults steering_stuck --seed 8000), town random 3,008,251: the steering
    # stuck at 6.6 degrees in a right turn, more than the brakes can hold against: the ego stopped 4.6 m into the
    # junction, centred in its turn's lane, and stood; 19 s later a 12-m truck turning past in front of it swung its
    # tail into the ego's front. Booked `front`, at fault, by the front-quadrant rule (the truck moved on, not
    # across or towards the ego); the ego, still and inside its lane, touched nothing
    fault = Fault("steering_stuck", 11.342588106503257, 40.53369492395481)
    config = RunConfig(scenario="town", policy="random", seed=3008251, density_veh_h_lane=100.0, duration_s=60.0,
                       faults=(fault,))
    result = run_episode(config)
    assert [(c.kind, c.ego_at_fault) for c in result.collisions] == [("hit_while_standing", False)]
    assert result.metrics["actuator_fault_s"] > 15.0


@pytest.fixture(scope="module")
def towns(tmp_path_factory) -> dict[int, Path]:
    """The random towns (``drivestack generate-net [--junctions priority] --seed N``) these cases were found on."""
    folder = tmp_path_factory.mktemp("towns")
    kinds = {15: "priority", 23: "mixed", 33: "priority", 41: "mixed", 61: "mixed", 93: "priority",
             105: "right_before_left"}
    return {seed: generate_random_net(folder, RandomNetConfig(seed=seed, junctions=kind)) for seed, kind in kinds.items()}


def test_the_creep_for_view_stops_short_of_where_a_turning_trucks_body_reaches(towns):
    # nominal random-town soak, random 3,022,088 on town 15: on a minor road, held for what it could not see, the ego
    # crept past its line towards the first crossing of its path with a foe's centre line (7 m in) as a 12-m truck
    # from the major road turned left out beside the ego's lane, its body over the ego's line (right_of_way, at
    # fault, 3.6 m in). The conflict zone now begins where the bodies can touch (FoePath.contact; unit tests in
    # tests/hierarchy/test_geometry.py and tests/planners/test_right_of_way_nets.py)
    config = RunConfig(scenario=towns[15], policy="random", seed=3022088, density_veh_h_lane=100.0,
                       duration_s=120.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []


@pytest.mark.parametrize("policy", ["fsm", "dqn"])
def test_inside_a_junction_the_ego_does_not_stand_in_a_zone_it_entered_for_what_it_cannot_see(towns, policy):
    # unseen-town junction bench, fsm and dqn seed 6106 on town 33: creeping for view, the ego went on zone by zone
    # while each next foe's way looked clear, stopped 19 m in, short of a zone it could not see up, with its body in a
    # zone it had entered, and a car from there drove into it (right_of_way, at fault, 217.3 s); the unit test of the
    # rule is in tests/planners/test_right_of_way.py
    config = RunConfig(scenario=towns[33], policy=policy, seed=6106, duration_s=230.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []


def test_from_a_minor_road_the_ego_yields_to_a_turn_whose_body_may_touch_its_own(towns):
    # nominal random-town soak round 5, dqn 3,025,132 on town 41 (generate-net --seed 41): turning right out of a
    # minor road the ego went as a car on the major road turned left across the junction out into the lane beside the
    # one the ego turned into; their centre lines never meet and SUMO's junction logic lists no conflict, but the
    # bodies did (front, at fault). Where only the bodies may touch, the ego yields where it gives way
    config = RunConfig(scenario=towns[41], policy="dqn", seed=3025132, density_veh_h_lane=100.0, duration_s=120.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []


def test_a_car_turning_inside_the_junction_is_predicted_along_its_connection(towns):
    # nominal random-town soak round 4, random 3,023,141 on town 23 (generate-net --seed 23): on the major road inside
    # a priority junction the ego crept on towards where its crossing check had a left-turner from the minor road pass,
    # predicted straight on; turning out into the lane beside the ego's it met the ego's front (front, at fault). The
    # turn is now a foe by the bodies and the car is predicted along it: the ego stands short, and SUMO's driver, which
    # does not see a car its junction logic does not list, may still swing into it (not at fault)
    config = RunConfig(scenario=towns[23], policy="random", seed=3023141, density_veh_h_lane=100.0, duration_s=120.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []


def test_in_a_queue_the_ego_does_not_creep_into_a_car_lying_across_the_lane_line(towns, monkeypatch, request):
    # nominal random-town soak round 6, random 3,026,048 on town 61 (generate-net --seed 61): in a queue a car stood in
    # the lane to the left 32 degrees to it, stopped halfway through a change, its centre 2 m left of the ego's and its
    # rear corner 0.1 m ahead of the ego's front, across the line; its heading came from velocities while it crept
    # (17 degrees the other way), its body was taken to lie along the lane, it flickered out of the ego's path, and the
    # ego crept on into it (front, at fault). A standing track now lies as its boxes do, and reaches across the lane
    # as it lies (unit tests in tests/perception/test_tracker.py and tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[61], policy="random", seed=3026048, density_veh_h_lane=100.0, duration_s=120.0)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []
    request.getfixturevalue("before_the_lane_change_rules")
    monkeypatch.setattr(WorldModel, "_half_breadth_m", lambda self, track, aside_m: 0.5 * track.width_m)
    remember = MultiObjectTracker._remember_headings
    monkeypatch.setattr(MultiObjectTracker, "_remember_headings",
                        lambda self, tracks, box_yaw: remember(self, tracks[:0], box_yaw[:0]))
    # (and, as then, no wait for a car that can no longer stop at its line where the ego has the right of way)
    trusting = SupervisorConfig(gap_acceptance=GapAcceptance(not_giving_way_decel_mps2=1e9))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(replace(config, safety=trusting)).collisions] == \
        [("front", True)]


def test_turning_across_a_lane_the_ego_does_not_stop_with_its_tail_in_it(monkeypatch):
    # junction bench, town, fsm seed 6112: turning left from the minor road at j21 across the major road's westbound
    # lane, the ego was stopped for a 12-m truck moving off at its line there and stood with its tail in the truck's
    # lane; the truck drove into it (front, at fault). The truck crept at 0.5-1 m/s, its velocity swung +-0.3 rad
    # about its heading, and its 3-s prediction, laid along the velocity, swept its body's ends 1.8 m into the lane
    # the ego turned into. A moving track is now predicted along its body's heading (its boxes' while it creeps)
    config = RunConfig(scenario="town", policy="fsm", seed=6112)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []
    monkeypatch.setattr(right_of_way, "moving_heading_rad", along_velocity)
    assert [(c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == [("front", True)]


def test_at_a_walk_a_route_lane_change_is_not_begun_just_short_of_a_junction(request):
    # busier junction soak, town at 250 veh/h, random seed 3,028,130: in the left lane, its route turning right, the
    # ego began the route's change at 4.8 m/s 12 m short of the junction (at a walk only a red line and the target
    # lane's leader were asked for room), gave way at the line 49 degrees to its lane with its tail in the lane it had
    # left, and a car passing there ran into it (hit_from_behind). At a walk the change now needs 20 m to a junction
    # where ways cross too (unit test in tests/hierarchy/test_supervisor.py); with no room asked at a walk, it ends as found
    config = RunConfig(scenario="town", policy="random", seed=3028130, density_veh_h_lane=250.0, duration_s=120.0)
    assert run_episode(config).collisions == ()
    request.getfixturevalue("before_the_lane_change_rules")
    no_room_asked = replace(config, safety=SupervisorConfig(slow_lane_change_room_m=0.0))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(no_room_asked).collisions] == [("hit_from_behind", False)]


def test_no_lane_change_starts_inside_a_junction_nor_past_a_car_it_would_reach_before_it_is_out_of_its_lane(
        tmp_path, monkeypatch, request):
    # nominal random-town soak round 9, random 3,033,013 on town 92 (generate-net --lanes 3 --seed 92 --size 14) at
    # 250 veh/h: the route's change right, refused before a left turn, was approved 0.4 m into it (the room rule saw no
    # junction ahead once inside one); carried through the turn beside a car taking the other connection, the ego was
    # hit by it (cut_in, at fault). No change now starts until the tail is out of the junction. Past it, the same
    # change came at 9 m/s 27 m behind a car standing in the lane the ego left: braked hard for it mid-change, the ego
    # stopped 1.5 m short of a lateral plan that had run on, and steering for it at a standstill ran it off the road.
    # A change now needs 3 s of room to the car ahead in its own lane, and the lateral plan waits for a standing ego
    # and starts again from where the ego is (unit tests in tests/hierarchy/test_supervisor.py and
    # tests/planners/trajectory/test_planner.py)
    import numpy as np

    from planners.trajectory import planner

    town = generate_random_net(tmp_path, RandomNetConfig(seed=92, iterations=14, max_lanes=3))
    config = RunConfig(scenario=town, policy="random", seed=3033013, density_veh_h_lane=250.0, duration_s=120.0)
    assert run_episode(config).outcome == "goal"
    request.getfixturevalue("before_the_ways_apart")
    with monkeypatch.context() as as_then:
        as_then.setattr(SafetySupervisor, "_in_junction", lambda self, world: False)
        assert [(c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == [("cut_in", True)]
    monkeypatch.setattr(planner, "lateral_clock_rate", lambda speed, config: np.ones_like(np.asarray(speed, float)))
    request.getfixturevalue("before_bodies_beyond_the_leader")
    as_then = replace(config, safety=SupervisorConfig(origin_leader_clear_s=1e-9),
                      planner=TrajectoryConfig(replan_lateral_lag_m=1e9))
    assert run_episode(as_then).outcome == "off_road"


def test_blind_the_ego_does_not_creep_into_a_junction_before_the_minimal_risk_stop_begins(towns, request):
    # random-town fault soak on round 9's towns (bench/soak.py --episodes 150 --seed 34000 --faults random-all), fsm
    # 3,034,110 on town 93 (generate-net --junctions priority --seed 93) at 200 veh/h: a frozen sensor, noticed 0.9 m
    # short of a junction where the ego gave way to a car crossing its way; nothing held it in the second before the
    # minimal-risk stop begins, it crept in at 2 m/s, and inside, clearing the junction, it ran into that car, whose
    # frozen track seemed to stand (front, at fault). The stop now keeps the ego short of a junction from the first
    # degraded tick (unit test in tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[93], policy="fsm", seed=3034110, density_veh_h_lane=200.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert run_episode(config).collisions == ()
    request.getfixturevalue("before_the_junction_hold_while_blind")
    as_then = replace(config, safety=SupervisorConfig(gap_acceptance=GapAcceptance(**BEFORE_THE_TURNS)))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(as_then).collisions] == [("front", True)]


def test_with_the_right_of_way_the_ego_waits_for_a_car_that_can_no_longer_stop_at_its_line(towns):
    # random-town fault soak on round 9's towns (bench/soak.py --episodes 150 --seed 34000 --faults random-all), random
    # 3,034,122 on town 93 at 200 veh/h (its dropout over 17 s before): with the right of way (`M`) the ego came up to
    # a junction as a car from a minor road merging into its exit came up its approach at 11.9 m/s and entered at 9.5
    # m/s without slowing (SUMO's drivers do not see the ego as a car to yield to); the gap acceptance counted no car on
    # a connection that gives way to the ego's until it was inside, the ego's first reason to wait came 1 m short of
    # its line, and it met the car inside (front, at fault). Such a car now counts once it can no longer stop at its
    # line braking at 4 m/s^2 (unit test in tests/planners/test_right_of_way.py)
    config = RunConfig(scenario=towns[93], policy="random", seed=3034122, density_veh_h_lane=200.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert [c for c in run_episode(config).collisions if c.ego_at_fault] == []
    trusting = SupervisorConfig(gap_acceptance=GapAcceptance(not_giving_way_decel_mps2=1e9))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(replace(config, safety=trusting)).collisions] == \
        [("front", True)]


def test_with_the_steering_stuck_in_a_curve_the_brakes_do_not_trade_braking_for_a_turn_they_cannot_make(towns,
                                                                                                       request):
    # random-town fault soak on round 10's towns (bench/soak.py --episodes 150 --seed 37000 --faults random-all), fsm
    # 3,037,022 on town 105 (generate-net --junctions right_before_left --seed 105) at 150 veh/h: the steering stuck
    # at -0.6 degrees as the ego entered a junction at 11.9 m/s on a right curve (0.31 rad in the 16 m of a stop at
    # 4 m/s^2); steering by the brakes halved the braking and still drifted the ego 1.7 m across, into a car coming
    # the other way (front, at fault, at 4.4 m/s). The lane's turn is now part of what the brakes must hold against:
    # the ego brakes fully, stands 1.6 m across, and the SUMO car, which does not see it, drives into it
    config = RunConfig(scenario=towns[105], policy="fsm", seed=3037022, density_veh_h_lane=150.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert [(c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == [("hit_while_standing", False)]
    request.getfixturevalue("before_the_brake_steering_limits")
    assert [(c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == [("front", True)]


@pytest.fixture(scope="module")
def town_103(tmp_path_factory) -> Path:
    """Round 10's town 103 (``drivestack generate-net --junctions priority --lanes 2 --seed 103``)."""
    return generate_random_net(tmp_path_factory.mktemp("town_103"),
                               RandomNetConfig(seed=103, junctions="priority", max_lanes=2))


def test_with_the_steering_stuck_inside_a_junction_the_stop_is_the_shortest(town_103, request):
    # stuck-steering soak on round 10's towns (bench/soak.py --episodes 150 --seed 38000 --faults steering_stuck), dqn
    # 3,038,116 on town 103 (generate-net --junctions priority --lanes 2 --seed 103) at 200 veh/h: stuck on a straight
    # approach, the fault showed only at the junction's turn, with the ego inside at 12.4 m/s; steering by the brakes
    # stopped it at 4 m/s^2, 21 m in and 1.9 m off its lane, where a car from the major road drove into it 12 s later
    # (right_of_way, at fault: its link gives way). Inside a junction the stop is now the shortest
    config = RunConfig(scenario=town_103, policy="dqn", seed=3038116, density_veh_h_lane=200.0, duration_s=60.0,
                       faults=(Fault("steering_stuck", 10.783844151803434, 37.81446561547272),))
    assert run_episode(config).collisions == ()
    request.getfixturevalue("before_the_brake_steering_limits")
    assert [(c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == [("right_of_way", True)]


def test_a_car_the_ego_yields_to_standing_at_its_line_may_set_off_at_once(town_103):
    # weak-brakes soak on round 10's towns (bench/soak.py --episodes 150 --seed 40000 --faults weak_brakes), dqn
    # 3,040,098 on town 103 at 200 veh/h, at fault with its brakes healthy too: on a minor road the ego yielded to a
    # car on the other minor road, on its right, standing at its line for a gap in the major road; not counted while
    # it stood, it set off as the ego, at 11 m/s, came within 15 m (too late to stop at 4 m/s^2), and the ego, stopping
    # inside, was met (right_of_way, at fault). A car standing at its line now counts as setting off at once (unit
    # test in tests/planners/test_right_of_way.py)
    config = RunConfig(scenario=town_103, policy="dqn", seed=3040098, density_veh_h_lane=200.0, duration_s=20.0)
    assert run_episode(config).collisions == ()
    as_then = replace(config, safety=SupervisorConfig(gap_acceptance=GapAcceptance(at_line_m=1e-9)))
    assert [(c.kind, c.ego_at_fault) for c in run_episode(as_then).collisions] == [("right_of_way", True)]


def test_at_an_all_way_stop_a_car_that_came_after_the_ego_is_not_one_it_lacked_priority_over(
        tmp_path, before_the_ways_apart, before_the_foes_speeding_up):
    # nominal soak on round 10's towns (bench/soak.py --episodes 144 --seed 41000 --faults none), dqn 3,041,083 on
    # town 106 (generate-net --junctions allway_stop --lanes 3 --seed 106) at 150 veh/h: the ego stopped at its line
    # 10 s before the car stopped at its own, went, stopped inside for a car crossing its path, and the car, moving
    # off from its line after it, drove into its side. Booked at fault (every all-way link gives way to every other),
    # it was the car's turn to wait: at an all-way stop the cars go by order of arrival
    town = generate_random_net(tmp_path, RandomNetConfig(seed=106, junctions="allway_stop", max_lanes=3))
    config = RunConfig(scenario=town, policy="dqn", seed=3041083, density_veh_h_lane=150.0, duration_s=120.0,
                       controller=OSQP_BEFORE_2026_12_24)  # with OSQP's settings since, the car passes behind
    collisions = run_episode(config).collisions
    assert [(c.other_id, c.kind, c.ego_at_fault) for c in collisions] == [("v66", "hit_from_side", False)]
    assert "came after the ego by order of arrival" in collisions[0].rule


def test_a_trucks_box_cutting_across_the_egos_lane_in_a_double_turn_is_not_the_egos_cut_in(tmp_path):
    # nominal soak on round 11's towns (bench/soak.py --episodes 144 --seed 42000 --faults none), fsm 3,042,129 on
    # town 114 (generate-net --junctions traffic_light --lanes 2 --seed 114) at 250 veh/h: in a double right turn at
    # a signal a 12-m truck on the outer turn passed the ego on the inner one; its box, laid along the chord of its
    # arc, cut 0.1 m across the ego's lane with its centre, and the ego, 0.28 m right of its lane's centre, read 0.30
    # m/s sideways towards it: booked cut_in, at fault. Keeping to its lane, the ego's body is the line (unit test in
    # tests/scenarios/test_collision.py)
    town = generate_random_net(tmp_path, RandomNetConfig(seed=114, junctions="traffic_light", max_lanes=2))
    config = RunConfig(scenario=town, policy="fsm", seed=3042129, density_veh_h_lane=250.0, duration_s=120.0,
                       planner=TrajectoryConfig(long_vehicle_m=math.inf))  # as found: it turned beside the truck
    assert [(c.other_id, c.kind, c.ego_at_fault) for c in run_episode(config).collisions] == \
        [("v76", "hit_from_side", False)]
