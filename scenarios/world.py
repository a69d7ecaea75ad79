"""The SUMO world: starts and closes SUMO, inserts the externally driven ego, reads ground truth.

libsumo runs one simulation per process; ``gui=True`` runs sumo-gui through traci instead.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import traci.constants as tc

from hierarchy.geometry import box_overlaps, where_bodies_meet
from hierarchy.types import (
    ALL_WAY_STOP,
    LEFT,
    RIGHT,
    FoePath,
    GroundTruth,
    JunctionAhead,
    LaneGeometry,
    LanePath,
    RouteContext,
    wrap_angle,
)
from hierarchy.validation import require_finite
from scenarios.binaries import sumo_binary
from scenarios.bodies import BodyTrails
from scenarios.collision import COLLISION_RULES, CollisionEvent, EgoInLane, classify_collision
from scenarios.demand import EGO_TYPE_ID, write_demand
from scenarios.errors import ScenarioError, SumoStartError
from scenarios.road import Road
from scenarios.scenario import Scenario

EGO_ID = "ego"
_EGO_VARS = (tc.VAR_LANE_ID, tc.VAR_LANEPOSITION)
_OTHER_VARS = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_LANE_ID, tc.VAR_SIGNALS)
# the turn signal by SUMO's three blinker bits (right 1, left 2, hazard 4): hazard lights and both at once are no turn
_TURN_OF_BLINKER_BITS = np.array([0, RIGHT, LEFT, 0, 0, 0, 0, 0])
RIGHT_BLINKER_BIT, LEFT_BLINKER_BIT = 1, 2  # of SUMO's vehicle signals
LANE_CHANGE_STARTED_M = 0.1  # a SUMO car this far off its lane's centre towards a neighbour is changing into it
_LEFT_TURNS, _RIGHT_TURNS = "lLt", "rR"  # sumolib's connection directions (t: a turnaround, signalled left)


def _indicators_away(approach, meeting: set[str]) -> frozenset[int]:
    """The turn signals with which a car on the sumolib lane ``approach`` takes one of its connections whose first
    internal lane is not in ``meeting`` (those that meet the ego's), where the signal cannot mean a lane change: no
    lane a car may use lies beside ``approach`` on that side."""
    edge, index = approach.getEdge(), approach.getIndex()
    lanes = edge.getLanes()
    away = set()
    for side, directions, beside in ((LEFT, _LEFT_TURNS, index + 1), (RIGHT, _RIGHT_TURNS, index - 1)):
        if 0 <= beside < len(lanes) and lanes[beside].allows("passenger"):
            continue
        turns = [c for c in approach.getOutgoing() if c.getDirection() in directions]
        if turns and all(c.getViaLaneID() not in meeting for c in turns):
            away.add(side)
    return frozenset(away)


DEFAULT_CONTEXT_RANGE_M = 150.0


@dataclass(frozen=True)
class WorldConfig:
    """How SUMO is run around the ego.

    Traffic changes lanes continuously over ``lane_change_duration_s`` (SUMO's default is
    a jump in one step, which no sensor or tracker could follow); ``lateral_resolution_m``
    > 0 switches to SUMO's sublane model instead (about 3.5 times slower, bench/sumo_throughput.py).
    """

    step_length_s: float = 0.1
    context_range_m: float | None = None  # how far around the ego SUMO's vehicles are read; None: as far as the
    # perception reaches (``hierarchy.run.episode.ground_truth_range_m``), DEFAULT_CONTEXT_RANGE_M without one
    ego_length_m: float = 4.7
    ego_width_m: float = 1.85
    gui: bool = False
    sumo_binary: str = ""
    insert_timeout_s: float = 30.0
    goal_tolerance_m: float = 5.0
    off_road_margin_m: float = 0.3
    lateral_resolution_m: float = 0.0
    lane_change_duration_s: float = 3.0
    end_on_collision: bool = True
    contact_margin_m: float = 0.25  # SUMO's collision is confirmed when the ground-truth boxes come this close
    reroute_within_s: float = 4.0  # in a lane that cannot take the route's next edge: per change still needed, the
    # time before the lane's end when the route is planned again from where the lane leads
    sumo_lane_by_centre: bool = True  # SUMO is given the ego's front along its lane (the lane of its centre), not
    # along its heading (the lane of its front bumper, as before 2026-12-20)
    fcd_output: str = ""  # a file for SUMO's floating-car-data output (every vehicle, every step), for users' tools
    vanished_memory_s: float = 2.0  # how long the ground truth keeps where a vehicle left the simulation
    body_trail_min_length_m: float = 7.0  # vehicles this long lie along the path their front drove where SUMO's
    # angle departs from it just past a lane's start (``scenarios.bodies``); inf: SUMO's angle always, as before

    def __post_init__(self) -> None:
        require_finite(self, ("step_length_s", "ego_length_m", "ego_width_m", "insert_timeout_s"))
        if self.context_range_m is not None:
            require_finite(self, ("context_range_m",))
        require_finite(self, ("lateral_resolution_m", "contact_margin_m"), strict=False)
        if not self.body_trail_min_length_m > 0.0:  # inf allowed: no vehicle is laid along its trail
            raise ValueError(f"WorldConfig.body_trail_min_length_m must be > 0, got {self.body_trail_min_length_m!r}")


def simulation_options(config: WorldConfig, seed: int) -> list[str]:
    """SUMO's options that shape the simulation around the ego (also what a bare-SUMO benchmark must run with)."""
    options = ["--step-length", str(config.step_length_s), "--seed", str(seed),
               "--collision.action", "warn", "--collision.check-junctions", "true",
               "--collision.mingap-factor", "0", "--no-step-log", "true", "--no-warnings", "true"]
    if config.lateral_resolution_m > 0:
        options += ["--lateral-resolution", str(config.lateral_resolution_m)]
    elif config.lane_change_duration_s > 0:  # traffic moves sideways over seconds, not in one step
        options += ["--lanechange.duration", str(config.lane_change_duration_s)]
    return options


@dataclass(frozen=True)
class EgoPose:
    """The ego's pose at the centre of its box, as our vehicle plant sees it."""

    x: float
    y: float
    yaw: float
    speed_mps: float


def yaw_from_sumo_angle(angle_deg: float | np.ndarray) -> float | np.ndarray:
    """SUMO's heading (degrees, 0 = north, clockwise) as yaw (rad, 0 = east, counter-clockwise)."""
    return np.radians(90.0 - np.asarray(angle_deg))


def sumo_angle_from_yaw(yaw: float) -> float:
    return (90.0 - math.degrees(yaw)) % 360.0


def along_heading(x: float | np.ndarray, y: float | np.ndarray, yaw: float | np.ndarray,
                  distance_m: float | np.ndarray) -> tuple:
    """The point ``distance_m`` ahead of (x, y) along ``yaw``: from a box's centre to its front bumper (SUMO's
    position of a vehicle) with half its length, back from the bumper to the centre with minus half."""
    return x + distance_m * np.cos(yaw), y + distance_m * np.sin(yaw)


MAX_SEED = 2 ** 31 - 1  # SUMO's --seed is a signed 32-bit integer


def check_seed(seed: int) -> None:
    """Reject a seed SUMO cannot take, naming it (SUMO itself only says it cannot parse its options)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= MAX_SEED:
        raise ValueError(f"seed must be an integer in [0, {MAX_SEED}] (SUMO's --seed is 32-bit), got {seed!r}")


def insertion_gap(cars: list[tuple[float, float, float]], lane_length_m: float, ego_length_m: float,
                  wanted_front_m: float, max_speed_mps: float, headway_s: float = 1.5,
                  min_gap_m: float = 2.5) -> tuple[float, float] | None:
    """Where to put the ego's front on a lane of ``cars`` (front position, length, speed; sorted by position), and at
    what speed: the place nearest ``wanted_front_m`` with ``min_gap_m`` plus ``headway_s`` of the car behind's speed
    behind it and of its own speed ahead of it, at the speed of the car ahead (at most ``max_speed_mps``); None when
    the lane has no such gap."""
    best = None
    bounds = [(-math.inf, 0.0, 0.0)] + list(cars) + [(lane_length_m + ego_length_m + min_gap_m, 0.0, max_speed_mps)]
    for (behind_front, _, behind_speed), (ahead_front, ahead_length, ahead_speed) in zip(bounds, bounds[1:]):
        speed = min(ahead_speed, max_speed_mps)
        lowest = max(behind_front + min_gap_m + headway_s * behind_speed + ego_length_m, ego_length_m)
        highest = min(ahead_front - ahead_length - min_gap_m - headway_s * speed, lane_length_m - 1.0)
        if lowest <= highest:
            front = min(max(wanted_front_m, lowest), highest)
            if best is None or abs(front - wanted_front_m) < abs(best[0] - wanted_front_m):
                best = (front, speed)
    return best


class SumoWorld:
    """One SUMO episode with an ego moved by ``moveToXY`` from our own plant; use as a context manager."""

    def __init__(self, scenario: Scenario, route: tuple[str, ...], seed: int,
                 config: WorldConfig = WorldConfig(), road: Road | None = None, sumo_drives: bool = False):
        check_seed(seed)
        scenario.validate_files()
        self.scenario, self.config, self.seed = scenario, config, int(seed)
        self.sumo_drives = sumo_drives  # SUMO's own models drive the ego (the reference driver), not our plant
        self.road = road if road is not None else Road(scenario.net_file)
        self.route = tuple(route)
        self.destination = self.route[-1] if self.route else ""
        self.road.check_route(self.route, where=f"ego route of scenario '{scenario.name}'")
        lanes = self.road.lane_count(self.route[0])
        if scenario.ego_depart_lane >= lanes:
            raise ScenarioError(f"scenario '{scenario.name}': ego_depart_lane {scenario.ego_depart_lane} "
                                f"does not exist on edge '{self.route[0]}' ({lanes} lanes)")
        if scenario.ego_depart_pos_m >= self.road.edge_length(self.route[0]):
            raise ScenarioError(f"scenario '{scenario.name}': ego_depart_pos_m {scenario.ego_depart_pos_m} is beyond "
                                f"the end of edge '{self.route[0]}'")
        depart_lane = f"{self.route[0]}_{scenario.ego_depart_lane}"
        limit = self.road.speed_limit(depart_lane)
        if scenario.ego_depart_speed_mps > limit + 1e-6:  # SUMO would refuse it only after it started
            raise ScenarioError(f"scenario '{scenario.name}': ego_depart_speed_mps {scenario.ego_depart_speed_mps} "
                                f"exceeds the speed limit {limit:.2f} m/s of lane '{depart_lane}'")
        if config.gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise SumoStartError("--gui needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set: run without "
                                 "--gui, or under a virtual display (xvfb-run)")
        self._route_lanes = self.road.route_lanes(self.route)
        self._has_signals = bool(self.road.net.getTrafficLights())
        self._sumo = None
        self._tmp: Path | None = None
        self._route_index = 0
        self._ego_lane = ""
        self._ego_lane_pos = 0.0
        self._pose: EgoPose | None = None
        self._prev_pose: EgoPose | None = None
        self._context: dict = {}
        self._bodies = BodyTrails(config.body_trail_min_length_m)
        self._lanes: LaneGeometry | None = None
        self._truth: GroundTruth | None = None
        self._signal_ahead: tuple | None = None
        self._junction_maps: dict[tuple[str, str], JunctionAhead] = {}
        self._has_junctions = any(j.getType() not in ("dead_end", "internal") for j in self.road.net.getNodes())
        self._junction: JunctionAhead | None = None  # the junction ahead as of the last step on a normal lane
        self._in_junction: JunctionAhead | None = None  # the junction the ego is in, as it met it at the line
        self._junction_inside: JunctionAhead | None = None
        self._before_ego: frozenset[str] | None = None  # at an all-way stop, the cars ahead of the ego in its order
        self._entered_lanes: tuple[str, ...] = ()  # the junction lanes of the connection the ego is on, inside
        self._vanished: list[tuple[float, float, float]] = []  # (t, x, y) where vehicles around left the simulation
        self.collisions: list[CollisionEvent] = []
        self.sumo_lane_contacts: set[str] = set()  # vehicles SUMO's lane check had touch the ego while they did not
        self.red_light_violations = 0
        self.reroutes = 0
        self.left_road = False
        self._arrived = False
        self.t = 0.0

    # --- lifecycle -----------------------------------------------------------------------

    def __enter__(self) -> SumoWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def start(self) -> EgoPose:
        """Start SUMO, let traffic warm up, insert the ego; returns its pose."""
        try:
            self._start_sumo()
            self._sumo.simulationStep(self.scenario.warmup_s)
            return self._insert_ego()
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        """Close SUMO and remove the episode's temporary files; safe to call twice."""
        sumo, self._sumo = self._sumo, None
        if sumo is not None:
            try:
                sumo.close()
            except Exception:  # noqa: BLE001 - closing a simulation that already died
                pass
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None

    def _command(self) -> list[str]:
        cfg, sc = self.config, self.scenario
        end_s = sc.warmup_s + sc.duration_s + cfg.insert_timeout_s + 10.0
        demand = write_demand(sc, self.road, self.seed, end_s, self._tmp / "demand.rou.xml",
                              cfg.ego_length_m, cfg.ego_width_m, sublane=cfg.lateral_resolution_m > 0)
        routes = [str(demand)] + [str(p) for p in sc.route_files]
        binary = cfg.sumo_binary or ("sumo-gui" if cfg.gui else "sumo")
        cmd = [str(sumo_binary(binary)) if cfg.gui or cfg.sumo_binary else "sumo",
               "-n", str(sc.net_file), "-r", ",".join(routes), *simulation_options(cfg, self.seed),
               "--error-log", str(self._tmp / "sumo-errors.log"), "--end", str(end_s)]
        if sc.additional_files:
            cmd += ["-a", ",".join(str(p) for p in sc.additional_files)]
        if cfg.fcd_output:
            cmd += ["--fcd-output", cfg.fcd_output]
        if cfg.gui:
            cmd += ["--start", "--delay", "50"]
        return cmd

    def _start_sumo(self) -> None:
        self._tmp = Path(tempfile.mkdtemp(prefix="drivestack-"))
        cmd = self._command()
        if self.config.gui or self.config.sumo_binary:
            import traci

            label = f"drivestack-{id(self)}"
            try:
                traci.start(cmd, label=label)
            except (OSError, traci.exceptions.TraCIException, traci.exceptions.FatalTraCIError) as err:
                raise SumoStartError(f"could not start SUMO binary {cmd[0]}: {err}{self._sumo_errors()}") from err
            self._sumo = traci.getConnection(label)
            return
        import libsumo

        if libsumo.simulation.isLoaded():
            raise SumoStartError("a libsumo simulation is already running in this process; "
                                 "run parallel episodes in worker processes")
        try:
            libsumo.start(cmd)
        except libsumo.TraCIException as err:
            libsumo.close()  # a failed load still leaves libsumo's simulation marked as loaded
            raise SumoStartError(f"SUMO could not load scenario '{self.scenario.name}': "
                                 f"{err}{self._sumo_errors()}") from err
        self._sumo = libsumo

    def _sumo_errors(self) -> str:
        log = self._tmp / "sumo-errors.log" if self._tmp else None
        text = log.read_text().strip() if log is not None and log.is_file() else ""
        return f"\n{text}" if text else ""

    def _insert_ego(self) -> EgoPose:
        sumo, sc = self._sumo, self.scenario
        sumo.route.add("ego_route", list(self.route))
        self._add_ego(departPos=str(sc.ego_depart_pos_m), departSpeed=str(sc.ego_depart_speed_mps))
        start_s = sumo.simulation.getTime()
        # SUMO inserts in order of departure on an edge: behind a backlog of its own traffic that cannot get in
        # (the demand above what the edge carries), the ego would wait for ever; after half the time, it is put
        # into the gap on its lane nearest its departure place with room ahead and behind (``insertion_gap``)
        while EGO_ID not in sumo.simulation.getDepartedIDList():
            now = sumo.simulation.getTime()
            if now >= start_s + self.config.insert_timeout_s:
                raise ScenarioError(
                    f"scenario '{sc.name}': the ego could not enter edge '{self.route[0]}' lane "
                    f"{sc.ego_depart_lane} at {sc.ego_depart_pos_m} m within {self.config.insert_timeout_s} s "
                    f"(traffic too dense there?)")
            if now >= start_s + self.config.insert_timeout_s / 2 and self._force_into_gap():
                break
            sumo.simulationStep()
        if not self.sumo_drives:
            sumo.vehicle.setSpeedMode(EGO_ID, 0)
            sumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        sumo.vehicle.subscribe(EGO_ID, _EGO_VARS)
        sumo.vehicle.subscribeContext(EGO_ID, tc.CMD_GET_VEHICLE_VARIABLE,
                                      self.config.context_range_m or DEFAULT_CONTEXT_RANGE_M, _OTHER_VARS)
        self._pose = self._sumo_pose()
        self._read_subscriptions()
        self._read_ahead()
        self.t = sumo.simulation.getTime()
        return self._pose

    def _add_ego(self, **depart: str) -> None:
        """Ask SUMO to insert the ego now on its route, in the scenario's departure lane (``depart``: where, how fast)."""
        self._sumo.vehicle.add(EGO_ID, "ego_route", typeID=EGO_TYPE_ID, depart="now",
                               departLane=str(self.scenario.ego_depart_lane), arrivalPos="max", **depart)

    def _force_into_gap(self) -> bool:
        """Put the pending ego into ``insertion_gap`` on its lane by ``moveTo`` (True), or find none (False)."""
        sumo, sc = self._sumo, self.scenario
        lane = f"{self.route[0]}_{sc.ego_depart_lane}"
        cars = sorted((sumo.vehicle.getLanePosition(v), sumo.vehicle.getLength(v), sumo.vehicle.getSpeed(v))
                      for v in (*sumo.lane.getLastStepVehicleIDs(lane), *self._changing_into(sc.ego_depart_lane)))
        place = insertion_gap(cars, sumo.lane.getLength(lane), self.config.ego_length_m, sc.ego_depart_pos_m,
                              sc.ego_depart_speed_mps)
        if place is None:
            return False
        front_m, speed_mps = place
        sumo.vehicle.remove(EGO_ID)
        self._add_ego(departSpeed=f"{speed_mps:.2f}")
        sumo.vehicle.moveTo(EGO_ID, lane, front_m)
        sumo.simulationStep()
        return True

    def _changing_into(self, lane_index: int) -> list[str]:
        """The cars on the lanes beside lane ``lane_index`` of the route's first edge that are moving into it, part
        way across or signalling: the ego put beside one would be cut into (highway seed 3,005,698 at 1,600
        veh/h/lane: a car 0.9 m across the line, 0.6 m behind the ego's front, cut in 0.7 s after the start)."""
        sumo, edge = self._sumo, self.route[0]
        changing = []
        for side, blinker in ((-1, LEFT_BLINKER_BIT), (1, RIGHT_BLINKER_BIT)):  # the lane to the right moves left
            index = lane_index + side
            if not 0 <= index < self.road.lane_count(edge):
                continue
            for v in sumo.lane.getLastStepVehicleIDs(f"{edge}_{index}"):
                towards = -side * sumo.vehicle.getLateralLanePosition(v) > LANE_CHANGE_STARTED_M
                if towards or sumo.vehicle.getSignals(v) & blinker:
                    changing.append(v)
        return changing

    # --- stepping ------------------------------------------------------------------------

    def step(self, pose: EgoPose | None) -> None:
        """Place the ego at ``pose`` and advance SUMO by one step (``None`` when SUMO drives the ego)."""
        sumo = self._sumo
        self._prev_pose = self._pose
        if pose is not None:
            self._pose = pose
            front_x, front_y = along_heading(pose.x, pose.y, self._front_heading(pose), self.config.ego_length_m / 2)
            try:
                sumo.vehicle.moveToXY(EGO_ID, "", -1, front_x, front_y, sumo_angle_from_yaw(pose.yaw), keepRoute=1)
                sumo.vehicle.setSpeed(EGO_ID, max(pose.speed_mps, 0.0))
            except Exception as err:  # noqa: BLE001 - SUMO found no lane of the route near the pose
                if type(err).__name__ not in ("TraCIException", "FatalTraCIError"):
                    raise
                self.left_road = True
        seen = self._truth
        sumo.simulationStep()
        self.t = sumo.simulation.getTime()
        self._note_vanished(seen)
        if not sumo.vehicle.getSubscriptionResults(EGO_ID):  # SUMO removed the ego (or it arrived)
            if self.sumo_drives and EGO_ID in sumo.simulation.getArrivedIDList():
                self._arrived = True
            else:
                self.left_road = True
            return
        if pose is None:
            self._pose = self._sumo_pose()
        before = self._ego_lane
        self._read_subscriptions()
        self._note_junction(before)
        self._check_red_light()
        self._check_collisions()

    def _note_vanished(self, seen: GroundTruth | None) -> None:
        """Remember where vehicles of the last ground truth left the simulation in this step: SUMO removes a vehicle
        at the end of its route (a random trip's often ends in the middle of a town) or to teleport it out of a
        jam; the sensor model, expecting to see it again, took the vanished car of a random town for a blind
        sensor (a dropout declared after a second of misses, and a minimal-risk stop: soak 3,023,005)."""
        memory = self.config.vanished_memory_s
        self._vanished = [v for v in self._vanished if self.t - v[0] <= memory]
        if seen is None or not len(seen):
            return
        gone = set(self._sumo.simulation.getArrivedIDList()) | set(self._sumo.simulation.getStartingTeleportIDList())
        for k in (k for k, vid in enumerate(seen.ids) if vid in gone):
            self._vanished.append((self.t, float(seen.xy[k, 0]), float(seen.xy[k, 1])))

    def _front_heading(self, pose: EgoPose) -> float:
        """The direction from the ego's centre to the point SUMO is given as its front: along its lane, not its
        heading, so that SUMO places the ego in the lane its centre is in. SUMO keeps the ego on a lane's centre line
        (it does not see a body across a line); placed by the front bumper, the ego crossed into a lane in SUMO's
        eyes long before most of its body did, or, turning back from a change, left it while still half in it, and
        SUMO's drivers moved into the lane beside the ego it seemed to have left."""
        return self._ego_lane_heading() if self.config.sumo_lane_by_centre else pose.yaw

    def _ego_lane_heading(self) -> float:
        """The heading of the ego's lane where the ego is, in this tick's lane geometry."""
        path = self.lane_geometry().ego_lane
        return float(path.pose_at(path.ego_s)[2])

    def _note_junction(self, lane_before: str) -> None:
        """Remember the junction the ego enters as it met it at the line, until it leaves it; inside, the junction as
        the ego sees it there (``_junction_inside``)."""
        inside = self._ego_lane.startswith(":")
        if inside and not lane_before.startswith(":"):
            self._in_junction = self._junction
            if self._junction is not None and self._junction.link_state == ALL_WAY_STOP:
                self._before_ego = (self._before_ego or frozenset()) | self._ahead_in_order(self._junction, False)
        elif not inside:
            if lane_before.startswith(":"):
                self._before_ego = None
            self._in_junction = None
        if not inside:
            self._junction = self.junction_ahead()
            ahead = self._junction
            if self._before_ego is None and ahead is not None and ahead.link_state == ALL_WAY_STOP \
                    and ahead.distance_m <= STOPPED_AT_LINE_M and self._pose.speed_mps < STOPPED_MPS:
                self._before_ego = self._ahead_in_order(ahead, True)
        self._junction_inside = self._seen_inside() if inside else None

    def _ahead_in_order(self, junction: JunctionAhead, standing_at_line: bool) -> frozenset[str]:
        """At an all-way stop, the cars that go before the ego by order of arrival: on the junction's foe connections,
        inside it, and (``standing_at_line``: when the ego has made its stop) standing within ``AT_LINE_M`` of their
        lines."""
        ids = set()
        for vid, values in self._context.items():
            lane = values[tc.VAR_LANE_ID]
            if vid == EGO_ID or lane not in junction.foe_lane_ids:
                continue
            if lane.startswith(":") or standing_at_line and values[tc.VAR_SPEED] < STOPPED_MPS and \
                    self.road.net.getLane(lane).getLength() - self._sumo.vehicle.getLanePosition(vid) <= AT_LINE_M:
                ids.add(vid)
        return frozenset(ids)

    @property
    def _in_junction_giving_way(self) -> JunctionAhead | None:
        """The junction the ego is in, when it entered it on a link that gives way (for the fault attribution)."""
        entered = self._in_junction
        return entered if entered is not None and entered.gives_way else None

    def _seen_inside(self) -> JunctionAhead | None:
        """The junction the ego is in (``distance_m``: minus how far past the stop line), whatever its entry's
        priority, so the check for what stands or crosses in its path runs there: live signal states, and traffic
        that had a red light when the ego entered must let it clear (only such vehicles already inside count)."""
        entered = self._in_junction
        if entered is None:
            return None
        past_m = self._ego_lane_pos + (0.0 if self._ego_lane == entered.wait_lane else entered.wait_at_m)
        live = self._link_states(entered.foes) if entered.foe_link_states else ()
        foes = tuple(replace(f, yields_to_it=f.yields_to_it and state != "r")
                     for f, state in zip(entered.foes, entered.foe_link_states)) if live else entered.foes
        phase_over = False
        if entered.wait_lane and live:
            own = self._states_by_via(self.road.base_lane(entered.wait_lane)).get(entered.wait_lane, "g")
            phase_over = own not in ("g", "G")
        return replace(entered, distance_m=-past_m, foes=foes, foe_link_states=live, phase_over=phase_over)

    def _sumo_pose(self) -> EgoPose:
        """The ego's pose (box centre) as SUMO has it."""
        sumo = self._sumo
        yaw = float(yaw_from_sumo_angle(sumo.vehicle.getAngle(EGO_ID)))
        x, y = along_heading(*sumo.vehicle.getPosition(EGO_ID), yaw, -self.config.ego_length_m / 2)
        return EgoPose(float(x), float(y), yaw, sumo.vehicle.getSpeed(EGO_ID))

    def sumo_acceleration_mps2(self) -> float:
        """The ego's acceleration in SUMO's last step (for the reference driver's comfort metrics)."""
        return float(self._sumo.vehicle.getAcceleration(EGO_ID))

    def _read_subscriptions(self) -> None:
        ego = self._sumo.vehicle.getSubscriptionResults(EGO_ID)
        lane_before = self._ego_lane
        self._ego_lane = ego[tc.VAR_LANE_ID]
        self._ego_lane_pos = ego[tc.VAR_LANEPOSITION]
        self._keep_to_entered_connection(lane_before)
        edge = self.road.base_lane(self._ego_lane).rsplit("_", 1)[0]
        if edge in self.route[self._route_index:]:
            self._route_index = self.route.index(edge, self._route_index)
        self._context = self._sumo.vehicle.getContextSubscriptionResults(EGO_ID) or {}
        self._bodies.update(self._context)
        self._lanes = self._truth = None

    def _keep_to_entered_connection(self, lane_before: str) -> None:
        """Inside a junction, the ego is on the junction lanes of the connection it entered by, whichever SUMO puts it
        on. SUMO places a vehicle moved by position on the nearest lane of its route, with no regard to the lane it
        came from inside a junction: where two turns run side by side (a double right turn of a random town) the
        ego, a little inside its own turn, was put on the other; its lane, the planner's reference and the route's
        lane offset jumped to that turn's, and the reference zig-zagged back at full lock into the other turn's path
        (random net soak, dqn 3,021,064, hit standing there)."""
        if self.sumo_drives or not self._ego_lane.startswith(":"):
            self._entered_lanes = ()
            return
        if not lane_before.startswith(":") and lane_before:
            self._entered_lanes = self.road.connection_lanes(lane_before, self.route, self._route_index)
        if not self._entered_lanes or self._ego_lane in self._entered_lanes:
            return
        x, y = self._pose.x, self._pose.y
        frenet = {lane: self.road.path_through([lane]).project_point(x, y) for lane in self._entered_lanes}
        self._ego_lane = min(frenet, key=lambda lane: abs(frenet[lane][1]))
        length = self.road.net.getLane(self._ego_lane).getLength()
        self._ego_lane_pos = min(max(frenet[self._ego_lane][0] + 0.5 * self.config.ego_length_m, 0.0), length)

    def _read_ahead(self) -> None:
        """The signal and, off the junctions' lanes, the junction ahead along the route as it is now."""
        if self._has_signals:
            self._signal_ahead = self._next_signal()
        if not self._ego_lane.startswith(":"):
            self._junction = self.junction_ahead()

    def _next_signal(self) -> tuple | None:
        ahead = self._sumo.vehicle.getNextTLS(EGO_ID)
        return ahead[0] if ahead else None

    def _check_red_light(self) -> None:
        """Count passing a stop line that was red at the step before; keeps the next signal for the route context."""
        if not self._has_signals:
            return
        before, now = self._signal_ahead, self._next_signal()
        self._signal_ahead = now
        if before is None:
            return
        passed = now is None or now[:2] != before[:2]
        travelled = self._pose.speed_mps * self.config.step_length_s + 1.0
        if passed and before[3] in "rR" and before[2] <= travelled:
            self.red_light_violations += 1

    def _check_collisions(self) -> None:
        """Collisions are bodies that touch: our box check on ground truth, and SUMO's own check where the boxes
        confirm it. SUMO's check is by lane: a car changing lanes fills both, so two cars merging into one lane
        from both sides 'collide' metres apart; those contacts are counted apart (``sumo_lane_contacts``)."""
        truth = self.ground_truth()
        near = self._near(truth)
        ego_hits = [hit for hit in self._sumo.simulation.getCollisions() if EGO_ID in (hit.collider, hit.victim)]
        if not len(near) and not ego_hits:
            return
        seen = {c.other_id for c in self.collisions}
        pose, c = self._pose, self.config
        others = {truth.ids[i]: (*truth.xy[i].tolist(), float(truth.yaw[i]), float(truth.length_m[i]) / 2,
                                 float(truth.width_m[i]) / 2) for i in near.tolist()}

        def touches(other: str, margin_m: float) -> bool:
            return box_overlaps(pose.x, pose.y, pose.yaw, c.ego_length_m / 2 + margin_m, c.ego_width_m / 2 + margin_m,
                                *others[other])

        for hit in ego_hits:
            other = hit.victim if hit.collider == EGO_ID else hit.collider
            if other in seen or other not in self._context:
                continue
            if other in others and touches(other, c.contact_margin_m):
                self._record_collision(other, "sumo")
                seen.add(other)
            else:
                self.sumo_lane_contacts.add(other)
        for other in others:
            if other not in seen and touches(other, 0.0):
                self._record_collision(other, "box")
                seen.add(other)

    def _near(self, truth: GroundTruth) -> np.ndarray:
        """Indices of the vehicles close enough to the ego to touch it."""
        if not len(truth):
            return np.zeros(0, dtype=int)
        reach = (self.config.ego_length_m + truth.length_m) / 2 + 2.0
        return np.flatnonzero(np.hypot(*(truth.xy - [self._pose.x, self._pose.y]).T) < reach)

    def _record_collision(self, other: str, source: str) -> None:
        values = self._context[other]
        truth = self.ground_truth()
        k = truth.ids.index(other)
        yaw, other_xy = float(truth.yaw[k]), truth.xy[k]
        path = self.lane_geometry().ego_lane
        in_lane = EgoInLane(path.ego_d, self._ego_lane_heading(), path.width_m, self.config.ego_length_m,
                            self.config.ego_width_m)
        junction, lane = self._in_junction_giving_way, values[tc.VAR_LANE_ID]
        yields_to_it = junction is not None and lane in junction.foe_lane_ids and not _had_red_at_entry(junction, lane)
        came_after_ego = yields_to_it and junction.link_state == ALL_WAY_STOP and other not in (self._before_ego or ())
        if yields_to_it and not came_after_ego:
            kind, at_fault = "right_of_way", True
            rule = f"entered the junction on a link that gives way ('{junction.link_state}') to {lane}"
        else:
            other_velocity = values[tc.VAR_SPEED] * np.array([math.cos(yaw), math.sin(yaw)])
            kind, at_fault = classify_collision(np.array([self._pose.x, self._pose.y]), self._pose.yaw,
                                                self.ego_lateral_speed_mps(), other_xy, in_lane, self._pose.speed_mps,
                                                other_velocity)
            rule = COLLISION_RULES[kind]
            if came_after_ego:
                rule += f"; at the all-way stop {other} came after the ego by order of arrival"
        self.collisions.append(CollisionEvent(self.t, other, kind, at_fault, source, rule))

    # --- queries -------------------------------------------------------------------------

    @property
    def route_index(self) -> int:
        """Which edge of the route the ego is on."""
        return self._route_index

    @property
    def ego_pose(self) -> EgoPose:
        return self._pose

    @property
    def ego_lane_id(self) -> str:
        return self._ego_lane

    def ego_lateral_speed_mps(self) -> float:
        """The ego's speed to the left of its lane direction, from its last two poses."""
        if self._prev_pose is None:
            return 0.0
        lane_heading = self._ego_lane_heading()
        dx, dy = self._pose.x - self._prev_pose.x, self._pose.y - self._prev_pose.y
        return float(-dx * math.sin(lane_heading) + dy * math.cos(lane_heading)) / self.config.step_length_s

    def ground_truth(self) -> GroundTruth:
        """Vehicles within the context range of the ego (the ego excluded), boxes at their centres."""
        if self._truth is None:
            self._truth = self._read_ground_truth()
        return self._truth

    def _read_ground_truth(self) -> GroundTruth:
        context = self._context
        ids = tuple([vid for vid in context if vid != EGO_ID])
        others = [context[vid] for vid in ids]
        # every vehicle's values in one array: one conversion, not one per column
        values = np.array([(*v[tc.VAR_POSITION], v[tc.VAR_ANGLE], v[tc.VAR_SPEED], v[tc.VAR_LENGTH], v[tc.VAR_WIDTH],
                            v[tc.VAR_SIGNALS]) for v in others], dtype=float).reshape(len(ids), 7)
        speed, length, width = values[:, 3].copy(), values[:, 4].copy(), values[:, 5].copy()
        yaw = yaw_from_sumo_angle(values[:, 2])
        self._bodies.correct_yaws(ids, yaw)
        xy = np.stack(along_heading(values[:, 0], values[:, 1], yaw, -length / 2), axis=1)
        indicators = _TURN_OF_BLINKER_BITS[values[:, 6].astype(int) & 7]
        return GroundTruth(t=self.t, ids=ids, xy=xy, yaw=yaw, speed_mps=speed, length_m=length, width_m=width,
                           lane_ids=tuple([v[tc.VAR_LANE_ID] for v in others]),
                           ego_xy=np.array([self._pose.x, self._pose.y]), ego_yaw=self._pose.yaw, indicators=indicators,
                           vanished_xy=np.array([(x, y) for _, x, y in self._vanished]).reshape(-1, 2))

    def lane_geometry(self) -> LaneGeometry:
        """The ego's lane and its neighbours along the route, the ego projected onto each."""
        if self._lanes is None:
            self._lanes = self.road.lane_geometry(self._ego_lane, self.route, self._route_index, self._pose.x,
                                                  self._pose.y)
        return self._lanes

    def route_context(self) -> RouteContext:
        """Lane offset the route requires and the distances to the next mandatory change and the goal."""
        rl, i = self._route_lanes, self._route_index
        base = self.road.base_lane(self._ego_lane)
        lane_index = int(base.rsplit("_", 1)[1])
        on_lane_m = self._ego_lane_pos if base == self._ego_lane else self.road.net.getLane(base).getLength()
        best = rl.best[i]
        offset = 0 if lane_index in best else min((b - lane_index for b in best), key=abs)
        to_change = math.inf if rl.reaches_goal[i][lane_index] else rl.continuation_m[i][lane_index] - on_lane_m
        to_goal = rl.length_m - rl.edge_start_m[i] - on_lane_m
        signal = self._signal_ahead
        to_stop = signal[2] if signal is not None and signal[3] in "rRyY" else math.inf
        junction = self._junction_inside if self._ego_lane.startswith(":") else self._junction
        return RouteContext(self.route, offset, to_change, to_goal, to_stop, junction)

    def junction_ahead(self, lookahead_m: float = 120.0) -> JunctionAhead | None:
        """The junction at the end of the ego's lane within ``lookahead_m``: its link state and the foes' lanes."""
        if not self._has_junctions or self._ego_lane.startswith(":"):
            return None
        distance = self.road.net.getLane(self._ego_lane).getLength() - self._ego_lane_pos
        if distance > lookahead_m:
            return None
        links = self._sumo.vehicle.getNextLinks(EGO_ID)
        if not links:
            return None
        to_lane, _, _, _, via, state = links[0][:6]
        key = (self._ego_lane, to_lane)
        if key not in self._junction_maps and not any(c.getToLane().getID() == to_lane for c in
                                                      self.road.net.getLane(self._ego_lane).getOutgoing()):
            return None  # SUMO's next link is from another lane: this one does not lead on along the route
        if key not in self._junction_maps:
            self._junction_maps[key] = self._junction_map(self._ego_lane, to_lane, via)
        junction = replace(self._junction_maps[key], distance_m=distance, link_state=state)
        return replace(junction, foe_link_states=self._link_states(junction.foes)) if self._has_signals else junction

    def _link_states(self, foes: tuple[FoePath, ...]) -> tuple[str, ...]:
        """The signal state of each foe's connection now (V2I, as the ego's own)."""
        by_approach = {approach: self._states_by_via(approach) for approach in {f.link[0] for f in foes}}
        return tuple(by_approach[f.link[0]].get(f.link[1], "G") for f in foes)

    def _states_by_via(self, approach: str) -> dict[str, str]:
        """The signal state of each connection out of the lane ``approach``, by its first internal lane."""
        return {link[4]: link[5] for link in self._sumo.lane.getLinks(approach)}

    def _junction_map(self, lane: str, to_lane: str, via: str) -> JunctionAhead:
        """The junction as the connection from ``lane`` to ``to_lane`` meets it, from the net (distance and signal
        states are the caller's): its way through, the foes' paths that meet it, the ways through it that do not,
        its exit lane, its waiting point."""
        sumo, road = self._sumo, self.road
        connections = [c for c in road.net.getLane(lane).getOutgoing() if c.getToLane().getID() == to_lane]
        through = road.via_lanes(connections[0]) if connections else ([via] if via else [])
        crossing = sum(sumo.lane.getLength(p) for p in through)
        yielded = tuple(dict.fromkeys(sumo.lane.getFoes(lane, to_lane)))  # the net's foes, whatever the signal shows
        internal = set(f for f in yielded if f.startswith(":")) | {f for p in through for f in sumo.lane.getInternalFoes(p)}
        node = road.net.getLane(lane).getEdge().getToNode()
        approaches = {approach.getID() for edge in node.getIncoming() for approach in edge.getLanes()
                      if not approach.getID().startswith(":")}
        ours = road.path_through(through) if through else None
        ego_size = (self.config.ego_length_m, self.config.ego_width_m)
        traffic_sizes = sorted({(v.length_m, v.width_m) for v in self.scenario.vehicle_types} | {ego_size})
        foes, foe_lanes, apart = [], set(yielded), []
        for approach in sorted(approaches - {lane}):  # a car from the ego's own lane is a leader or a follower
            gives_way_to = approach in yielded
            approach_lane = road.net.getLane(approach)
            entry = approach_lane.getLength()
            meeting = []
            for conn in approach_lane.getOutgoing():
                chain = road.via_lanes(conn)
                if not chain or ours is None:
                    continue
                foe = road.path_through([approach, *chain])
                # the net's foes meet the ego's where their centre lines do; any connection may where the bodies do
                met = _where_paths_meet(ours, foe, entry) if internal.intersection(chain) else None
                contact = where_bodies_meet(ours, foe, entry, ego_size, traffic_sizes, BODY_MARGIN_M)
                # the centre lines stay apart, a turning truck's body not; where the two touch only as the ego stands
                # at its line, the other passes its approach lane, and the lane keeping has that
                if met is None and contact is not None and contact[0] < crossing \
                        and contact[1] + ego_size[0] > BODY_CONTACT_PAST_LINE_M:
                    met = (contact[0], contact[2], math.nan)
                if met is None:  # the two never come close (e.g. into side by side lanes)
                    apart.append(road.path_through([approach, *chain, conn.getToLane().getID()]))
                    continue
                meeting.append((chain, foe, met, contact))
                if gives_way_to:
                    foe_lanes.update(chain)
            away = _indicators_away(approach_lane, {chain[0] for chain, *_ in meeting})
            # where only the bodies may touch, the net has no rule between the two: the ego, where it gives way, yields
            # (random town dqn 3,025,132: turning right from a minor road into a major-road truck's left turn)
            foes += [FoePath(foe, entry, met[1], met[0], met[2], gives_way_to or math.isnan(met[2]),
                             (approach, chain[0]), away, contact)
                     for chain, foe, met, contact in meeting]
        turn = abs(float(np.sum(wrap_angle(np.diff(ours.segment_headings()))))) \
            if ours is not None and len(ours.xy) > 2 else 0.0
        wait_lane = through[0] if len(through) > 1 else ""  # a turn SUMO lets wait inside, at its internal junction
        wait_at = sumo.lane.getLength(wait_lane) if wait_lane else 0.0
        area = np.asarray(node.getShape(), dtype=float)[:, :2] if len(node.getShape()) >= 3 else None
        return JunctionAhead(0.0, "", crossing, tuple(foes), road.path_through([to_lane]), frozenset(foe_lanes),
                             turn, wait_at, wait_lane, area_xy=area, ways_apart=tuple(apart))

    def outcome(self) -> str | None:
        """Why the episode ends now: 'collision', 'off_road', 'goal', 'wrong_exit' (the end of a route re-planned
        after a missed turn, when the destination could no longer be reached), or None to go on."""
        if self.collisions and self.config.end_on_collision:
            return "collision"
        if self.left_road or (not self.sumo_drives and self._off_road()):  # SUMO keeps its own driver on the road
            return "off_road"
        if self._arrived or self.route_context().distance_to_goal_m <= self.config.goal_tolerance_m:
            return "goal" if self.route[-1] == self.destination else "wrong_exit"
        return None

    # --- re-routing ----------------------------------------------------------------------

    def missed_turn(self) -> bool:
        """Whether the ego can no longer take the route's next edge: its lane does not continue there and ends
        within ``WorldConfig.reroute_within_s`` per lane change still needed (or 20 m)."""
        i = self._route_index
        if self.sumo_drives or self._ego_lane.startswith(":") or i >= len(self.route) - 1:
            return False
        if self.route[i + 1] in self.road.onward_edges(self._ego_lane):
            return False
        to_end_m = self.road.net.getLane(self._ego_lane).getLength() - self._ego_lane_pos
        changes = max(abs(self.route_context().required_lane_offset), 1)
        return to_end_m <= max(20.0, self.config.reroute_within_s * changes * self._pose.speed_mps)

    def reroute(self, edges: tuple[str, ...]) -> None:
        """Follow ``edges`` from the edge the ego is on (the first of them) instead of the rest of its route."""
        i = self._route_index
        if not edges or edges[0] != self.route[i]:
            raise ValueError(f"a new route must start at the ego's edge '{self.route[i]}', got {edges!r}")
        self.road.check_route(tuple(edges), where="re-planned ego route")
        self._sumo.vehicle.setRoute(EGO_ID, list(edges))
        self.route = self.route[:i] + tuple(edges)
        self._route_lanes = self.road.route_lanes(self.route)
        self.reroutes += 1
        self._lanes = None
        # along the new route now, not after the next step: a change taken back on the tick after a re-route saw
        # no junction ahead (round 25, random 3,070,104)
        self._read_ahead()

    def _off_road(self) -> bool:
        lanes = self.lane_geometry()
        d, edge = lanes.ego_lane.ego_d, lanes.ego_lane.width_m / 2 + self.config.off_road_margin_m
        return bool((d < -edge and not lanes.has_lane(-1)) or (d > edge and not lanes.has_lane(1)))

    @property
    def sumo(self):
        """The running simulation's API (libsumo, or a traci connection with --gui); for tests and benches."""
        return self._sumo


def _had_red_at_entry(junction: JunctionAhead, lane: str) -> bool:
    """Whether every foe connection through ``lane`` had a red light when the ego entered the junction (its traffic
    then had to let the ego clear)."""
    states = [state for foe, state in zip(junction.foes, junction.foe_link_states) if lane in foe.path.lane_ids]
    return bool(states) and all(state == "r" for state in states)


STOPPED_AT_LINE_M = 3.0  # the ego standing this near its line has made its stop (the supervisor's stop_line_reach_m)
STOPPED_MPS = 0.1  # the ego, or a car at its line, slower than this has stopped
AT_LINE_M = 5.0  # a car standing this near its line has arrived at it
MERGE_DISTANCE_M = 2.5  # paths whose centre lines come closer than this without crossing merge
BODY_CONTACT_PAST_LINE_M = 1.0  # a foe by the bodies alone touches the ego with its front this far into the junction
BODY_MARGIN_M = 0.25  # around the ego's body, where a foe's may touch it (the ego's tracking error in a turn)


def _where_paths_meet(ours: LanePath, foe: LanePath, foe_entry_s: float) -> tuple[float, float, float] | None:
    """Where the ego's connection and a foe's path (beyond ``foe_entry_s``) meet: arc length on each and the angle
    (0 for a merge, at their closest approach), or None when they stay apart."""
    met = ours.first_crossing(foe)
    if met is not None and met[1] >= foe_entry_s:
        return met
    inside = foe.s >= foe_entry_s
    s_ours, d = ours.project(foe.xy[inside])
    k = int(np.argmin(np.abs(d)))
    if abs(d[k]) >= MERGE_DISTANCE_M:
        return None
    return float(s_ours[k]), float(foe.s[inside][k]), 0.0


def lane_following_pose(world: SumoWorld, speed_mps: float, lateral_offset_m: float = 0.0) -> EgoPose:
    """The ego's next pose when it simply rides its lane at a constant speed (a scripted ego, no stack)."""
    path = world.lane_geometry().ego_lane
    x, y, yaw = path.pose_at(path.ego_s + speed_mps * world.config.step_length_s)
    return EgoPose(float(x - lateral_offset_m * math.sin(yaw)), float(y + lateral_offset_m * math.cos(yaw)),
                   float(yaw), speed_mps)
