"""The world on real SUMO: warm-up, the externally driven ego, ground truth, collisions, determinism."""

from dataclasses import replace

import numpy as np
import pytest

from hierarchy.run.episode import RunConfig, run_episode
from hierarchy.run.metrics import reproducible_part
from hierarchy.types import Maneuver
from scenarios.scenario import SCENARIO_DIR, load_scenario
from scenarios.world import EGO_ID, SumoWorld, WorldConfig, insertion_gap, lane_following_pose

THROUGH = ("main_in", "merge", "main_mid", "diverge", "main_out")


@pytest.fixture(scope="module")
def keep_lane_run():
    return run_episode(RunConfig(scenario="highway", policy="keep-lane", duration_s=120.0,
                                 density_veh_h_lane=300.0, seed=0))


def test_keep_lane_runs_120_s_without_collision(keep_lane_run):
    assert keep_lane_run.outcome == "time_limit"
    assert keep_lane_run.metrics["duration_s"] == pytest.approx(120.0, abs=0.05)
    assert keep_lane_run.collisions == ()


def test_keep_lane_ends_on_the_lane_centre_at_a_plausible_speed(keep_lane_run):
    trace = keep_lane_run.trace
    assert abs(trace.d_m[-1]) < 0.05
    assert np.max(np.abs(trace.d_m)) < 0.3  # also through the merge and the diverge
    assert 20.0 < keep_lane_run.metrics["mean_speed_mps"] <= 33.34
    assert np.all(trace.speed_mps <= 33.34 + 0.3)
    assert trace.lane_ids[-1].startswith("main_out")


def test_ego_is_seen_by_sumo_at_the_plant_speed(keep_lane_run):
    # the keep-lane ego reached the last edge: SUMO followed our pose along the whole route
    assert {lane.rsplit("_", 1)[0] for lane in keep_lane_run.trace.lane_ids if not lane.startswith(":")} == set(THROUGH)


def drive_scripted(world, speed_mps, steps, lateral_offset_m=0.0):
    """Move the ego along its lane at a constant speed (no stack), returning ground truth per step."""
    seen = []
    for _ in range(steps):
        world.step(lane_following_pose(world, speed_mps, lateral_offset_m))
        truth = world.ground_truth()
        seen.append((truth.ids, truth.xy.copy(), truth.speed_mps.copy()))
        if world.outcome() is not None:
            break
    return seen


def test_same_seed_same_ground_truth_other_seed_differs():
    scenario = load_scenario("highway", density_veh_h_lane=1200.0, warmup_s=30.0)

    def run(seed):
        with SumoWorld(scenario, THROUGH, seed=seed) as world:
            world.start()
            return drive_scripted(world, 20.0, 100)

    a, b, c = run(11), run(11), run(12)
    assert len(a) == len(b) == 100
    for (ids_a, xy_a, v_a), (ids_b, xy_b, v_b) in zip(a, b):
        assert ids_a == ids_b
        assert np.array_equal(xy_a, xy_b) and np.array_equal(v_a, v_b)
    assert any(ids_a != ids_c or not np.array_equal(xy_a, xy_c) for (ids_a, xy_a, _), (ids_c, xy_c, _) in zip(a, c))


def test_same_seed_same_metrics_other_seed_differs():
    config = RunConfig(scenario="highway", duration_s=20.0, density_veh_h_lane=1200.0, seed=21)
    first, second = run_episode(config), run_episode(config)
    assert reproducible_part(first.metrics) == reproducible_part(second.metrics)
    assert first.metrics["mpc_solve_ms_p50"] is not None
    assert np.array_equal(first.trace.x, second.trace.x)
    other = run_episode(RunConfig(scenario="highway", duration_s=20.0, density_veh_h_lane=1200.0, seed=22))
    assert reproducible_part(other.metrics) != reproducible_part(first.metrics)


def stopped_vehicle_ahead(world, gap_m):
    sumo = world.sumo
    lane_pos = sumo.vehicle.getLanePosition(EGO_ID)
    sumo.vehicle.add("stopped", "ego_route", typeID="car_krauss", depart="now", departLane="1",
                     departPos=str(lane_pos + gap_m), departSpeed="0")
    sumo.vehicle.setSpeedMode("stopped", 0)
    sumo.vehicle.setLaneChangeMode("stopped", 0)
    sumo.vehicle.setSpeed("stopped", 0.0)


def test_staged_rear_end_by_the_ego_is_detected_and_the_ego_is_at_fault():
    scenario = load_scenario("highway", density_veh_h_lane=0.0, warmup_s=0.0)
    with SumoWorld(scenario, THROUGH, seed=0) as world:
        world.start()
        stopped_vehicle_ahead(world, 60.0)
        drive_scripted(world, 15.0, 100)
        assert world.outcome() == "collision"
        (hit,) = world.collisions
        assert hit.other_id == "stopped" and hit.kind == "front" and hit.ego_at_fault


def test_staged_hit_from_behind_is_not_the_ego_s_fault():
    scenario = load_scenario("highway", density_veh_h_lane=0.0, warmup_s=0.0, ego_depart_pos_m=200.0)
    with SumoWorld(scenario, THROUGH, seed=0) as world:
        world.start()
        sumo = world.sumo
        sumo.vehicle.add("reckless", "ego_route", typeID="car_krauss", depart="now", departLane="1",
                         departPos="20", departSpeed="0")
        sumo.vehicle.setSpeedMode("reckless", 0)
        sumo.vehicle.setLaneChangeMode("reckless", 0)
        sumo.vehicle.setSpeed("reckless", 30.0)
        drive_scripted(world, 3.0, 300)
        assert world.outcome() == "collision"
        hit = world.collisions[0]
        assert hit.other_id == "reckless" and hit.kind == "hit_from_behind" and not hit.ego_at_fault


def test_leaving_the_road_ends_the_episode():
    scenario = load_scenario("highway", density_veh_h_lane=0.0, warmup_s=0.0, ego_depart_lane=0)
    with SumoWorld(scenario, THROUGH, seed=0) as world:
        world.start()
        drive_scripted(world, 10.0, 5, lateral_offset_m=-2.6)
        assert world.outcome() == "off_road"


def test_keep_lane_ego_turns_left_through_the_intersection():
    config = RunConfig(scenario="intersection", duration_s=120.0, density_veh_h_lane=0.0, seed=0)
    result = run_episode(config)
    assert result.outcome == "goal"
    assert result.metrics["red_light_violations"] == 0
    assert any(lane.startswith(":centre") for lane in result.trace.lane_ids)
    assert np.max(np.abs(result.trace.d_m)) < 0.6
    assert result.trace.lane_ids[-1].startswith("north_out")


def test_driving_through_a_red_light_is_counted():
    scenario = load_scenario("intersection", density_veh_h_lane=0.0, warmup_s=0.0, ego_depart_pos_m=300.0)
    with SumoWorld(scenario, ("west_in", "east_out"), seed=0) as world:
        world.start()
        world.sumo.trafficlight.setRedYellowGreenState("centre", "r" * 16)
        drive_scripted(world, 10.0, 150)
        assert world.red_light_violations == 1


def test_users_own_sumocfg_runs_with_its_own_traffic():
    path = SCENARIO_DIR / "highway" / "highway.sumocfg"
    scenario = load_scenario(path, ego_route=THROUGH, warmup_s=20.0, duration_s=10.0)
    assert scenario.route_files and not scenario.flows
    with SumoWorld(scenario, THROUGH, seed=0, config=WorldConfig()) as world:
        world.start()
        drive_scripted(world, 20.0, 50)
        assert world.sumo.vehicle.getIDCount() > 5


def test_traci_path_runs_the_sumo_binary_like_libsumo():
    """--gui runs sumo-gui through traci; the same path with the plain sumo binary, headless here."""
    scenario = load_scenario("highway", density_veh_h_lane=600.0, warmup_s=10.0)
    results = []
    for config in (WorldConfig(), WorldConfig(sumo_binary="sumo")):
        with SumoWorld(scenario, THROUGH, seed=4, config=config) as world:
            world.start()
            results.append(drive_scripted(world, 20.0, 30))
    (ids_lib, xy_lib, _), (ids_traci, xy_traci, _) = results[0][-1], results[1][-1]
    assert ids_lib == ids_traci and np.allclose(xy_lib, xy_traci, atol=1e-6)


def scripted_lane_changes(*plan):
    """A policy that asks for each (seconds after the first decision, maneuver) once."""
    state = {"t0": None, "done": 0}

    def policy(world):
        state["t0"] = world.t if state["t0"] is None else state["t0"]
        if state["done"] < len(plan) and world.t - state["t0"] >= plan[state["done"]][0]:
            state["done"] += 1
            return plan[state["done"] - 1][1]
        return Maneuver.KEEP_LANE

    return policy


def test_mpc_driven_ego_completes_scripted_lane_changes_on_the_highway():
    config = RunConfig(scenario="highway", controller="osqp", supervisor="none", duration_s=40.0,
                       density_veh_h_lane=150.0, seed=5)
    result = run_episode(config, policy=scripted_lane_changes((3.0, Maneuver.CHANGE_LEFT), (20.0, Maneuver.CHANGE_RIGHT)))
    assert result.outcome == "time_limit" and result.collisions == ()
    lanes = [int(lane.rsplit("_", 1)[1]) for lane in result.trace.lane_ids if lane.startswith("main_in")]
    assert lanes[0] == 1 and 2 in lanes and lanes[-1] == 1  # over to the left and back again
    assert result.metrics["lane_changes_per_km"] > 0 and result.metrics["controller_fallbacks"] == 0
    assert abs(result.trace.d_m[-1]) < 0.05
    assert result.metrics["tracking_rms_m"] < 0.05


def test_insertion_gap_is_the_room_nearest_the_wanted_place_with_headway_on_both_sides():
    # (front position, length, speed) of the cars on the lane, sorted
    cars = [(40.0, 5.0, 30.0), (70.0, 5.0, 25.0), (200.0, 5.0, 22.0)]
    front, speed = insertion_gap(cars, 1000.0, 5.0, wanted_front_m=150.0, max_speed_mps=20.0)
    assert front == pytest.approx(150.0) and speed == 20.0  # at the speed of the car ahead, at most 20 m/s
    # the room between the cars at 70 and 200: behind the ego 2.5 m + 1.5 s x 25 m/s, ahead 2.5 m + 1.5 s x 20 m/s;
    # the gaps further back have none: wanted there, the ego goes to the nearest end of that room
    assert insertion_gap(cars, 1000.0, 5.0, 75.0, 20.0)[0] == pytest.approx(70.0 + 2.5 + 37.5 + 5.0)
    assert insertion_gap(cars, 1000.0, 5.0, 190.0, 20.0)[0] == pytest.approx(200.0 - 5.0 - 2.5 - 30.0)
    # a lane packed bumper to bumper at speed has no room anywhere
    packed = [(float(x), 5.0, 25.0) for x in range(10, 1000, 20)]
    assert insertion_gap(packed, 1000.0, 5.0, 100.0, 20.0) is None


def test_in_traffic_whose_backlog_blocks_the_edge_the_ego_is_put_into_a_gap_and_drives():
    # at 1,600 veh/h/lane SUMO cannot insert all of its own traffic on this seed, and inserts the ego behind that
    # backlog only: it used to end in "the ego could not enter edge 'main_in'"
    result = run_episode(RunConfig(scenario="highway", policy="fsm", duration_s=10.0, density_veh_h_lane=1600.0,
                                   seed=1_000_000_004))
    assert result.outcome == "time_limit" and result.collisions == ()
    assert result.trace.lane_ids[0] == "main_in_1" and result.metrics["mean_speed_mps"] > 15.0


def test_sumo_places_the_ego_in_the_lane_its_centre_is_in_not_its_front_bumper():
    # SUMO keeps the ego on a lane's centre line; a body half across a line must stay, in SUMO's eyes, in the lane
    # that holds most of it, or SUMO's drivers take the lane beside it for free
    scenario = load_scenario("highway", density_veh_h_lane=0.0, warmup_s=0.0, ego_depart_lane=0)
    with SumoWorld(scenario, THROUGH, seed=0) as world:
        world.start()
        drive_scripted(world, 10.0, 3)
        lane, half_width_m = world.ego_lane_id, 0.5 * world.lane_geometry().ego_lane.width_m

        def turning_left(offset_m):  # 12 degrees off the lane: the front bumper 0.5 m left of the centre
            pose = lane_following_pose(world, 10.0, offset_m)
            return replace(pose, yaw=pose.yaw + np.radians(12.0))

        world.step(turning_left(half_width_m - 0.2))  # the centre 0.2 m short of the lane line
        assert world.ego_lane_id == lane
        world.step(turning_left(half_width_m + 0.2))  # the centre past it
        assert world.ego_lane_id != lane and world.ego_lane_id.rsplit("_", 1)[0] == lane.rsplit("_", 1)[0]


def test_the_ground_truth_keeps_where_vehicles_left_the_simulation_for_two_seconds():
    """SUMO removes a vehicle at its route's end: the place is kept (``GroundTruth.vanished_xy``) so that the sensor
    model does not wait for that car to be seen again (``perception.pipeline``)."""
    from hierarchy.run.episode import EpisodeRunner

    with EpisodeRunner(RunConfig(scenario="intersection", policy="fsm", seed=6100, duration_s=40.0)) as runner:
        runner.start()
        net = runner.road.net
        ends = np.array([lane.getShape()[-1] for edge in net.getEdges() for lane in edge.getLanes()
                         if not lane.getOutgoing()])
        ticks, points = 0, []
        while not runner.done:
            truth = runner.ground_truth
            ticks += bool(len(truth.vanished_xy))
            points += [tuple(p) for p in truth.vanished_xy]
            runner.tick()
    assert points, "no vehicle left the simulation within the sensors' reach in 40 s"
    assert all(np.min(np.hypot(*(ends - p).T)) < 5.0 for p in points)  # at a lane's end, half a car short of it
    assert ticks <= len(set(points)) * 21  # each kept for 2 s (20 steps and the one it vanished in)
