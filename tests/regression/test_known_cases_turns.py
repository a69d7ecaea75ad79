"""Episodes of the random towns found in the soaks of rounds 11-27 (docs/reliability.md), each a collision in or out
of a turn or a departure from the road: every one must end without one now, and the rule that prevents it must be
what does.

They replay with the stack of 2026-12-24 on, whose reference brakes for a curve ahead at the rate that meets it at
its speed; the cases found before it are in test_known_cases.py.
"""

import math
from dataclasses import replace
from pathlib import Path

import pytest

from hierarchy.faults import FAULT_KINDS
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from hierarchy.supervisor import SafetySupervisor, SupervisorConfig
from hierarchy.types import WorldModel
from perception.health import HealthConfig
from perception.pipeline import PerceptionConfig
from perception.tracker import TrackerConfig
from planners import right_of_way
from planners.right_of_way import GapAcceptance
from planners.trajectory.planner import TrajectoryConfig
from scenarios.random_net import RandomNetConfig, generate_random_net
from scenarios.world import SumoWorld, WorldConfig
from tests.regression.controllers_as_found import OSQP_BEFORE_2026_12_24

# before round 17 (2026-12-24, fifth session) a car standing beside, signalling into the ego's lane, was no leader
NOT_LETTING_IN = TrajectoryConfig(waiting_to_come_in_mps=0.0)

# before 2026-12-25's sixth session (random 3,070,069) no car ahead in the target lane ended a change's room at speed;
# with this only a standing one does, as none in these cases was (the rule keeps the ego from some of their changes)
NO_QUEUE_ROOM = SupervisorConfig(queue_stop_decel_mps2=1e-9)

# the towns, as `drivestack generate-net --junctions KIND --lanes N --size SIZE --seed SEED` wrote them
TOWNS = (RandomNetConfig(seed=114, junctions="traffic_light", max_lanes=2),
         RandomNetConfig(seed=125, junctions="right_before_left", max_lanes=1),
         RandomNetConfig(seed=134, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=142, iterations=10),
         RandomNetConfig(seed=144, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=146, junctions="allway_stop", iterations=10),
         RandomNetConfig(seed=164, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=174, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=181, iterations=12, max_lanes=3),
         RandomNetConfig(seed=184, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=186, junctions="allway_stop", iterations=10),
         RandomNetConfig(seed=191, iterations=12, max_lanes=3),
         RandomNetConfig(seed=211, iterations=12, max_lanes=3),
         RandomNetConfig(seed=234, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=253, junctions="priority", max_lanes=2),
         RandomNetConfig(seed=254, junctions="traffic_light", max_lanes=3),
         RandomNetConfig(seed=271, iterations=12, max_lanes=3),
         RandomNetConfig(seed=273, junctions="priority", max_lanes=2))


@pytest.fixture(scope="module")
def towns(tmp_path_factory) -> dict[int, Path]:
    folder = tmp_path_factory.mktemp("towns")
    return {town.seed: generate_random_net(folder, town) for town in TOWNS}


@pytest.fixture
def stale_junction_after_a_re_route(monkeypatch) -> None:
    """Before 2026-12-25's sixth session the junction and signal ahead were those of the route before a re-route
    until the next step (on a lane that did not lead on along it: none)."""
    reroute = SumoWorld.reroute

    def as_before(self, edges):
        junction, signal = self._junction, self._signal_ahead
        reroute(self, edges)
        self._junction, self._signal_ahead = junction, signal

    monkeypatch.setattr(SumoWorld, "reroute", as_before)


@pytest.fixture
def not_predicted_clearing_on_red(monkeypatch) -> None:
    """Before round 27 (2026-12-25, sixth session) a car inside the junction was predicted along its connection only
    where the ego's connection yields to it, not where it clears the junction on its red."""
    monkeypatch.setattr(right_of_way, "foes_predicted_along",
                        lambda foes, states: tuple(f for f in foes if f.yields_to_it))


@pytest.fixture
def body_in_the_egos_path_only(monkeypatch, before_bodies_beyond_the_leader) -> None:
    """Before round 18 (2026-12-24, sixth session) a body ahead was in the ego's path only where it overlapped the
    ego's body, not the width the ego sweeps on its way to its lateral target (nor, before round 21, one beyond)."""
    nearest_in_path = WorldModel.leaders_in_path
    monkeypatch.setattr(WorldModel, "leaders_in_path", lambda self, margin_m=0.3, *args, **kwargs:
                        nearest_in_path(self, margin_m))


def collided_with(config: RunConfig) -> list[tuple[str, str]]:
    """The other vehicle and the kind of each collision of the episode."""
    return [(c.other_id, c.kind) for c in run_episode(config).collisions]


def test_a_truck_at_its_line_beside_the_exit_is_passed_and_one_turning_across_the_entry_is_waited_for_at_it(towns,
                                                                                                           request):
    # round 12 (bench/soak.py --episodes 144 --seed 43000 --faults none), dqn 3,043,118 on town 125 at 150 veh/h, with
    # the IDM alone slowing for the turn, as found: turning right, the ego stopped mid-turn for a 12-m truck waiting at
    # its line in the lane beside its exit (0.5-0.7 m from its sweep, inside 0.5 m plus twice the track's standard
    # deviation), its nose over that lane's line; the truck set off on its left turn into it. Braking for the turn
    # from 1 m/s^2 on, the ego arrived later, rolled in for the truck setting off across its entry and stopped 3.6 m
    # inside, where the truck's body swept. (Braking from 2 m/s^2, the default, it is too near its line to stop there
    # when the truck sets off, and is hit standing inside: docs/reliability.md, still open.)
    config = RunConfig(scenario=towns[125], policy="dqn", seed=3043118, density_veh_h_lane=150.0, duration_s=80.0)
    as_found = replace(config, planner=TrajectoryConfig(curve_brake_onset_mps2=math.inf))
    assert collided_with(as_found) == []
    request.getfixturevalue("before_the_ways_apart")  # the counterfactuals as found
    request.getfixturevalue("before_the_foes_speeding_up")
    before = SupervisorConfig(gap_acceptance=GapAcceptance(line_stop_decel_mps2=0.0, waiting_outside_clearance_m=0.5))
    assert collided_with(replace(as_found, safety=before, controller=OSQP_BEFORE_2026_12_24)) == \
        [("v30", "hit_while_standing")]
    later = replace(config, planner=TrajectoryConfig(curve_brake_onset_mps2=1.0))
    assert collided_with(later) == []
    stopped_inside = SupervisorConfig(gap_acceptance=GapAcceptance(line_stop_decel_mps2=0.0))
    assert collided_with(replace(later, safety=stopped_inside)) == [("v30", "hit_while_standing")]


@pytest.mark.parametrize("policy,seed,truck", [("random", 3045015, "v85"), ("fsm", 3045093, "v91")])
def test_in_a_double_left_turn_a_truck_passing_in_the_outer_lane_is_let_by_at_the_line(towns, policy, seed, truck,
                                                                                      request):
    # round 13 (bench/soak.py --episodes 144 --seed 45000 --faults none), town 134 at 250 veh/h: moving off towards a
    # triple left turn, the ego was passed in the lane to its right by a 12-m truck at 10-13 m/s, which braked for the
    # turn beside it; laid along its chord, the truck's body swept into the ego's lane (random: `front`, at fault)
    config = RunConfig(scenario=towns[134], policy=policy, seed=seed, density_veh_h_lane=250.0, duration_s=40.0)
    assert collided_with(config) == []
    request.getfixturevalue("body_in_the_egos_path_only")  # as found (fsm: round 18's rule brakes for it too)
    request.getfixturevalue("before_the_ways_apart")
    beside = collided_with(replace(config, planner=TrajectoryConfig(long_vehicle_m=math.inf)))
    assert [other for other, _ in beside] == [truck]


def test_braking_for_a_turn_gently_and_early_the_ego_is_not_caught_beside_a_truck_in_it(towns, request):
    # round 11 (bench/soak.py --episodes 144 --seed 42000 --faults none), fsm 3,042,057 on town 114 at 250 veh/h: the
    # reference took the IDM's ease towards the falling curve limit into a double right turn at 10 m/s (15 m/s^2 of
    # lateral acceleration), the MPC braked at 5 m/s^2 short of it, and a 12-m truck in the outer lane, catching up at
    # 14 m/s, swept the ego from behind in the turn (not at fault)
    config = RunConfig(scenario=towns[114], policy="fsm", seed=3042057, density_veh_h_lane=250.0, duration_s=110.0)
    assert collided_with(config) == []
    as_found = TrajectoryConfig(curve_brake_onset_mps2=math.inf, long_vehicle_m=math.inf)
    request.getfixturevalue("before_the_ways_apart")
    assert collided_with(replace(config, planner=as_found)) == [("v128", "hit_from_behind")]


def test_a_truck_changing_lanes_as_it_leaves_a_turn_keeps_its_body_on_the_path_it_drove(towns):
    # round 14 (bench/soak.py --episodes 144 --seed 46000 --faults none), random 3,046,015 on town 144 at 250 veh/h:
    # the ego turned left from the middle lane beside a 12-m truck turning right from the right lane; the truck began
    # a lane change as its front left the turn, SUMO put its back at the start of its new lane, and its body, laid
    # along SUMO's angle, swung 8 m in one step into the ego (`front`, booked at fault; no contact in SUMO)
    config = RunConfig(scenario=towns[144], policy="random", seed=3046015, density_veh_h_lane=250.0, duration_s=75.0)
    assert collided_with(config) == []
    as_sumo_has_it = replace(config, world=WorldConfig(body_trail_min_length_m=math.inf), safety=NO_QUEUE_ROOM)
    assert collided_with(as_sumo_has_it) == [("v130", "front")]


def test_a_truck_standing_inside_with_its_centre_outside_is_not_passed_as_if_it_waited_at_its_line(towns, request):
    # round 14, random 3,046,035 on town 146 (all-way stops) at 150 veh/h: in a junction filling up, the ego stood
    # facing a 12-m truck standing on its connection inside, its front 5 m in and its centre just outside; taken for
    # one waiting at its line, it was passed at 0.25 m (plus twice its deviation), its box estimated 0.4 m short of its
    # body. Each time the check let go, the ego crept on: from 0.75 m to 5 cm in 70 s, then into it (`front`, at fault)
    config = RunConfig(scenario=towns[146], policy="random", seed=3046035, density_veh_h_lane=150.0, duration_s=120.0)
    assert collided_with(config) == []
    request.getfixturevalue("before_the_ways_apart")
    by_its_centre = SupervisorConfig(gap_acceptance=GapAcceptance(waiting_front_in_m=6.0))  # the truck's half length
    assert collided_with(replace(config, safety=by_its_centre, controller=OSQP_BEFORE_2026_12_24)) == [("v39", "front")]


def test_an_abort_comes_back_gently_and_the_next_change_waits_until_the_ego_has_stopped_swinging(towns):
    # round 14's fault soak (bench/soak.py --episodes 150 --seed 47000 --faults random-all), fsm 3,047,127 on town 142
    # at 250 veh/h: setting off from a minimal-risk stop, the route's change left was aborted at 6 m/s 1.4 m across for
    # a car closing from behind; the return asked for 7 m/s^2, the wheel, turned hard and unwound at its rate limit,
    # swung the ego 0.3 rad past its lane's heading, and the change left begun 0.6 s later, the ego still swinging
    # right at 2.8 m/s, ran it off the road to the right
    config = RunConfig(scenario=towns[142], policy="fsm", seed=3047127, density_veh_h_lane=250.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    result = run_episode(config)
    assert result.outcome == "goal" and result.collisions == () and result.metrics["aborted_lane_changes"] >= 1
    as_found = replace(config, planner=TrajectoryConfig(abort_max_lat_accel_mps2=math.inf),
                       safety=SupervisorConfig(lane_change_max_lateral_speed_mps=1e9))
    assert run_episode(as_found).outcome == "off_road"
    # either rule alone keeps it on the road
    for one_off in (replace(config, planner=as_found.planner), replace(config, safety=as_found.safety)):
        assert run_episode(one_off).outcome != "off_road"


def test_across_a_lane_change_a_car_ahead_is_braked_for_in_the_new_lane_not_fled_back_over_the_line(towns,
                                                                                                    monkeypatch):
    # round 16 (bench/soak.py --episodes 144 --seed 50000 --faults none), fsm 3,050,075 on town 164 at 250 veh/h: 1.4 s
    # across the route's change left at 6.4 m/s, a car standing 9 m ahead in the queue at a red light (1.5 s to
    # collision) aborted the change; going back, the ego stopped on the line behind the queue's car it still overlapped,
    # and stood there 24 s until a car in the lane it had left, whose SUMO driver saw it in the other lane, ran into it
    config = RunConfig(scenario=towns[164], policy="fsm", seed=3050075, density_veh_h_lane=250.0, duration_s=40.0)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["aborted_lane_changes"] == 0
    should_abort = SafetySupervisor.should_abort

    def also_for_the_car_ahead(self, world, offset, returning=False):
        return should_abort(self, world, offset, returning) or (
            offset == 0 and not world.perception_degraded and world.actuator_fault is None
            and self.gap_is_safe(world, 0, margin=self.config.abort_gap_factor) is not None)

    monkeypatch.setattr(SafetySupervisor, "should_abort", also_for_the_car_ahead)
    # as found also in that the queue's car, signalling into the ego's lane, was no leader then (round 17's rule)
    assert collided_with(replace(config, planner=NOT_LETTING_IN)) == [("v179", "hit_from_behind")]


def test_a_car_standing_at_its_lanes_end_signalling_into_the_egos_lane_is_given_room(towns):
    # round 17 (bench/soak.py --episodes 144 --seed 52000 --faults none), fsm 3,052,021 on town 174 at 250 veh/h: a car
    # 40 m ahead in the lane to the left stopped at that lane's end, the junction's line, signalled right, into the
    # ego's lane, and 2 s later turned into it, standing, 15 m ahead of the ego at 13 m/s; seen in its path only then,
    # braked for by the AEB alone, it was hit (`front`, at fault). A car standing or creeping beside, signalling into
    # the ego's lane, is now a leader for the planner (unit test in tests/planners/trajectory/test_planner.py)
    config = RunConfig(scenario=towns[174], policy="fsm", seed=3052021, density_veh_h_lane=250.0, duration_s=30.0)
    assert collided_with(config) == []
    assert collided_with(replace(config, planner=NOT_LETTING_IN)) == [("v97", "front")]


def test_a_change_brakes_for_a_truck_whose_rear_reaches_into_the_target_lane(towns, request):
    # round 18 (bench/soak.py --episodes 144 --seed 54000 --faults none), random 3,054,105 on town 184 at 250 veh/h: the
    # ego changed left at 10 m/s towards a 12-m truck 30 m ahead that was itself changing left, out of the ego's target
    # lane, as it braked for a queue; its centre crossed into the lane beyond, and there it stopped, 0.15 rad to its
    # lane, its rear 1 m into the ego's target. No leader by its centre, it was in the path only once the ego's own
    # body reached it, 1.3 m short (`front`, at fault). The planner now brakes for a body ahead anywhere across the
    # width the ego sweeps on its way to its lateral target (unit test in tests/planners/trajectory/test_planner.py)
    config = RunConfig(scenario=towns[184], policy="random", seed=3054105, density_veh_h_lane=250.0, duration_s=90.0)
    assert collided_with(config) == []
    request.getfixturevalue("body_in_the_egos_path_only")
    assert collided_with(config) == []  # random 3,070,069's rule refuses this change now: the truck was slowing
    assert collided_with(replace(config, safety=NO_QUEUE_ROOM)) == [("v115", "front")]


def test_a_truck_leaving_the_junction_where_the_road_bends_is_predicted_along_its_lane_not_across_the_egos(
        towns, request):
    # round 18, dqn 3,054,009 on town 184 at 250 veh/h: halfway through a change left on its green, 40 m short of the
    # junction, the ego braked at up to 8 m/s^2 to a stop for trucks leaving the junction towards it: the road bends
    # there, and predicted straight on they cut across its lane; a truck in the lane it was changing into ran into it
    # (`hit_from_behind`). On a way through the junction that meets the ego's nowhere, a car is now predicted along
    # it and its exit lane; past that stop, a truck waiting inside to turn left across the ego's way stood 0.64 m
    # beside its path and held the ego by it, inside, for 15 s: a car standing on a connection that gives way to the
    # ego's is now passed at `priority_crossing_clearance_m` (unit tests in tests/planners/test_right_of_way.py)
    config = RunConfig(scenario=towns[184], policy="dqn", seed=3054009, density_veh_h_lane=250.0, duration_s=125.0)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["distance_km"] > 0.55  # 0.45 km as found: on through the junction
    request.getfixturevalue("before_the_ways_apart")
    assert collided_with(config) == [("v127", "hit_from_behind")]


def test_a_truck_turning_from_the_lane_beside_into_another_exit_by_a_way_touching_the_egos_is_let_by(towns):
    # round 18's fault soak (bench/soak.py --episodes 150 --seed 55000 --faults random-all --duration 60), fsm
    # 3,055,144 on town 181 at 200 veh/h: at the line of a left turn, a 12-m truck in the lane to the right, whose way
    # turns left too, into a sharper exit, and whose body may touch the ego's (no rule between the two in the net),
    # crept up beside the ego through the red; on the green both moved off, and the truck swept the ego from the side
    # 3.7 s later (`hit_from_side`). The long vehicle turning beside is let by at the line now also where the lane
    # beside leaves the route by such a way (unit test in tests/planners/trajectory/test_planner.py)
    config = RunConfig(scenario=towns[181], policy="fsm", seed=3055144, density_veh_h_lane=200.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert collided_with(config) == []
    no_long_vehicle_rule = replace(config, planner=TrajectoryConfig(long_vehicle_m=math.inf))
    assert collided_with(no_long_vehicle_rule) == [("v36", "hit_from_side")]


def test_a_change_out_of_a_lane_that_leads_nowhere_is_not_aborted_where_the_lane_ends_too_soon_to_stop_in(towns):
    # round 19 (bench/soak.py --episodes 144 --seed 56000 --faults none), fsm 3,056,108 on town 191 at 200 veh/h: two
    # changes right to leave a lane that led nowhere; 5 m before its end, at 7 m/s, the second was aborted for a car
    # closing behind in the target lane. The ego overran the end into the junction, where SUMO placed it in the
    # target lane's connection; an abort there sent it back towards the lane it had left, it stopped, and the car
    # ran into it (`hit_from_behind`). No abort now leaves the ego in a lane that ends before it could stop in it
    # braking at `abort_stop_decel_mps2` (unit test in tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[191], policy="fsm", seed=3056108, density_veh_h_lane=200.0, duration_s=120.0)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["distance_km"] > 0.95
    any_abort = replace(config, safety=SupervisorConfig(abort_stop_decel_mps2=1e9))  # any lane stops it in time
    assert collided_with(any_abort) == [("v18", "hit_from_behind")]


def test_a_truck_setting_off_across_the_egos_way_is_waited_for_as_speeding_up(towns, request):
    # round 18 (bench/soak.py --episodes 144 --seed 54000 --faults none), fsm 3,054,131 on town 186 at 150 veh/h, as
    # re-soaked on 2026-12-24's seventh session: inside an all-way stop the ego waited for a 12-m truck arriving at
    # its line; as the truck set off on a turn across the ego's way, at 0.5 m/s, predicted 1.5 m on in 3 s, the ego
    # moved off too and stopped 1.8 m on, in the truck's conflict zone, and the truck swept it
    # (`hit_while_standing`). A car on a connection the ego yields to is now predicted speeding up along it as well
    # (unit test in tests/planners/test_right_of_way.py)
    config = RunConfig(scenario=towns[186], policy="fsm", seed=3054131, density_veh_h_lane=150.0, duration_s=120.0)
    result = run_episode(config)
    assert result.collisions == () and result.metrics["distance_km"] > 0.45  # 0.25 km as found
    request.getfixturevalue("before_the_foes_speeding_up")
    assert collided_with(config) == [("v36", "hit_while_standing")]


def test_a_truck_standing_across_the_egos_way_beyond_a_car_that_turns_off_past_it_is_braked_for(towns, request):
    # round 21's fault soak (bench/soak.py --episodes 150 --seed 61000 --faults random-all --duration 60), dqn
    # 3,061,060 on town 211 at 200 veh/h, weak brakes (73 % lost from 12.9 s): changing left 9.5 m before a junction,
    # the ego followed a car into it; a 12-m truck stood inside, across the ego's connection, its centre in the lane
    # beside. Only the nearest body in the ego's way was braked for; the car turned off past the truck, and the truck
    # was braked for 9.4 m short, too late for the weak brakes (`front`, at fault). Now a standing body reaching into the
    # ego's way from beside, beyond its leader, is braked for too (unit tests in tests/planners/trajectory/test_planner.py
    # and tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[211], policy="dqn", seed=3061060, density_veh_h_lane=200.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert collided_with(config) == []
    request.getfixturevalue("before_bodies_beyond_the_leader")
    assert collided_with(config) == [("v29", "front")]


def test_a_noisy_sensor_is_noticed_with_two_cars_in_view_before_the_car_ahead_is_lost(towns):
    # round 23's fault soak (bench/soak.py --episodes 150 --seed 64000 --faults random-all --duration 60), dqn
    # 3,064,099 on town 234 at 250 veh/h: standing 1.9 m behind the car ahead at a red light, two cars in view, a noise
    # fault of 7 times the sensor's sigmas from 19.6 s. The detections scattered out of the gates, and one that fitted
    # had the car ahead moving across the lane at 0.95 m/s: no lane took it, and the ego set off into it 0.5 s later
    # (`front`, at fault). Two cars seen 19 frames in 20 are fewer than the two detections near the tracks a frame the
    # scatter rate waited for; now one a frame will do (unit test in tests/perception/test_tracker.py)
    config = RunConfig(scenario=towns[234], policy="dqn", seed=3064099, density_veh_h_lane=250.0, duration_s=60.0,
                       random_faults=True, random_fault_kinds=FAULT_KINDS)
    assert collided_with(config) == []
    as_found = PerceptionConfig(tracker=TrackerConfig(health=HealthConfig(window_min_near=2.0)))
    assert collided_with(replace(config, sensing=as_found)) == [("v56", "front")]


def test_across_a_lane_change_near_a_junction_the_change_is_finished_not_taken_back(towns):
    # round 27 (bench/soak.py --episodes 144 --seed 73000 --faults none --duration 120), random 3,073,068 on town 273
    # at 200 veh/h: across into the route's lane 12 m before a priority junction at 6 m/s, the change was taken back
    # for a car closing behind in that lane; the return, slowing for the junction, stopped the ego astride the line
    # 2 m short of it, and the car hit it (`hit_from_behind`). Within a lane change's room of a junction where ways
    # cross (the room a change needs to start) a change across is now finished in the lane the ego is in (unit test
    # in tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[273], policy="random", seed=3073068, density_veh_h_lane=200.0, duration_s=50.0)
    assert collided_with(config) == []
    no_room_asked = replace(config, safety=SupervisorConfig(slow_lane_change_room_m=0.0, lane_change_room_s=0.0))
    assert collided_with(no_room_asked) == [("v45", "hit_from_behind")]


def test_after_a_re_route_the_junction_ahead_is_the_new_routes_at_once(towns, request):
    # round 25 (bench/soak.py --episodes 144 --seed 70000 --faults none --duration 120), random 3,070,104 on town 253
    # at 200 veh/h: a change right for the route, 15 m before a priority junction, crossed into a lane that did not
    # lead on along the route as re-planned 2.3 s before; on the step it crossed, the route was planned again, but
    # the junction ahead was still the old route's (none from this lane), and the change was taken back for a car
    # closing behind. Stopped astride the line 1.5 m short of the junction, the ego was hit from behind. The re-route
    # now reads the junction and signal ahead along the new route at once
    config = RunConfig(scenario=towns[253], policy="random", seed=3070104, density_veh_h_lane=200.0, duration_s=60.0)
    assert collided_with(config) == []
    request.getfixturevalue("stale_junction_after_a_re_route")
    assert collided_with(config) == [("v92", "hit_from_behind")]


def test_a_lane_change_before_a_red_light_starts_only_with_room_behind_where_the_target_lanes_car_will_stand(towns):
    # round 25 (bench/soak.py --episodes 144 --seed 70000 --faults none --duration 120), random 3,070,069 on town 254
    # at 250 veh/h: a change right for the route, begun at 9.8 m/s 77 m before a red light, 16 m behind a car at 5.1
    # m/s slowing into the queue there; the ego braked at 5.5 m/s^2, crossed the line at 1.7 m/s and stood 2.3 m
    # behind that car with its body 0.25 m over the line, and a car passing in the lane it had left hit it. Before a
    # red light the target lane's car ahead is now taken to stand where braking at `queue_stop_decel_mps2` (3 m/s^2)
    # stops it, and a change starts only with `lane_change_room_s` of driving to there (unit test in
    # tests/hierarchy/test_supervisor.py)
    config = RunConfig(scenario=towns[254], policy="random", seed=3070069, density_veh_h_lane=250.0, duration_s=70.0)
    assert collided_with(config) == []
    assert collided_with(replace(config, safety=NO_QUEUE_ROOM)) == [("v120", "hit_from_behind")]


def test_a_truck_clearing_the_junction_on_its_red_is_waited_for_along_its_connection(towns, request):
    # round 27 (bench/soak.py --episodes 144 --seed 73000 --faults none --duration 120), dqn 3,073,096 on town 271 at
    # 200 veh/h: turning left into a signalised junction on a fresh green, the ego stopped inside for a car crossing,
    # moved off, and stopped again for a 12-m truck that had waited at its own left turn's waiting point inside
    # through its green and was clearing the junction on its red, setting off at 0.5-4 m/s; predicted straight on,
    # it turned towards the ego as the ego drove up to the meeting point, and swept it standing
    # (`hit_while_standing`). A car inside on a red foe connection is now predicted along it (unit test in
    # tests/planners/test_right_of_way.py)
    config = RunConfig(scenario=towns[271], policy="dqn", seed=3073096, density_veh_h_lane=200.0, duration_s=90.0)
    assert collided_with(config) == []
    request.getfixturevalue("not_predicted_clearing_on_red")
    assert collided_with(config) == [("v27", "hit_while_standing")]
