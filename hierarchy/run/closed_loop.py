"""Closed-loop runs of trajectory planner, controller and vehicle plant on synthetic roads, without SUMO.

Used by the controller tests and the MPC benchmark: a straight multi-lane road and a
single-lane turn, a scripted maneuver schedule, and a record of what happened.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from controllers.vehicle import DynamicBicycle, VehicleParams
from hierarchy.layers import Controller
from hierarchy.run.metrics import lateral_error_m
from hierarchy.types import Command, EgoState, LaneGeometry, LanePath, Maneuver, RouteContext, WorldModel
from planners.trajectory.planner import FrenetPlanner, TrajectoryConfig

LANE_WIDTH_M = 3.5


@dataclass(frozen=True)
class SyntheticRoad:
    """Lanes as polylines, lane 0 rightmost; the ego's lane is the one it is nearest to."""

    lanes: tuple[LanePath, ...]

    @classmethod
    def straight(cls, lane_count: int = 3, length_m: float = 3000.0, speed_limit_mps: float = 33.3) -> SyntheticRoad:
        """Parallel lanes along +x from x = -100 m, lane i centred at y = i * 3.5 m."""
        centre_lines = [np.array([[-100.0, i * LANE_WIDTH_M], [length_m, i * LANE_WIDTH_M]]) for i in range(lane_count)]
        return cls(tuple(LanePath.of_polyline(f"lane_{i}", xy, LANE_WIDTH_M, speed_limit_mps, i)
                         for i, xy in enumerate(centre_lines)))

    @classmethod
    def turn(cls, radius_m: float, angle_rad: float = math.pi / 2, straight_m: float = 80.0,
             speed_limit_mps: float = 6.0) -> SyntheticRoad:
        """One lane: straight along +x to the origin, a left arc of ``radius_m``, straight again."""
        phi = np.linspace(0.0, angle_rad, max(int(angle_rad * radius_m / 0.5), 8))
        arc = np.stack([radius_m * np.sin(phi), radius_m * (1 - np.cos(phi))], axis=1)
        end, heading = arc[-1], np.array([math.cos(angle_rad), math.sin(angle_rad)])
        xy = np.vstack([[[-straight_m, 0.0]], arc, [end + straight_m * heading]])
        return cls((LanePath.of_polyline("turn_0", xy, LANE_WIDTH_M, speed_limit_mps),))

    def geometry(self, x: float, y: float) -> LaneGeometry:
        projections = [lane.project(np.array([[x, y]])) for lane in self.lanes]
        nearest = int(np.argmin([abs(d[0]) for _, d in projections]))
        paths = {}
        for offset in (-1, 0, 1):
            index = nearest + offset
            if 0 <= index < len(self.lanes):
                s, d = projections[index]
                paths[offset] = replace(self.lanes[index], lane_index=index, ego_s=float(s[0]), ego_d=float(d[0]))
        return LaneGeometry(nearest, len(self.lanes), paths)


@dataclass
class ClosedLoopRecord:
    """Per step: time, ego state, command, lateral error to the reference, controller step time."""

    t: list = field(default_factory=list)
    states: list = field(default_factory=list)
    commands: list = field(default_factory=list)
    lateral_error_m: list = field(default_factory=list)
    step_ms: list = field(default_factory=list)
    iterations: list = field(default_factory=list)
    references: list = field(default_factory=list)

    def rms_m(self, start: int = 0) -> float:
        e = np.asarray(self.lateral_error_m[start:])
        return float(np.sqrt(np.mean(e ** 2)))

    def max_m(self, start: int = 0) -> float:
        return float(np.max(np.abs(self.lateral_error_m[start:])))


def run_closed_loop(road: SyntheticRoad, controller: Controller, start: EgoState, seconds: float,
                    schedule: Callable[[float, LaneGeometry], Maneuver] = lambda t, lanes: Maneuver.KEEP_LANE,
                    params: VehicleParams = VehicleParams(), planner: FrenetPlanner | None = None,
                    dt_s: float = 0.1, clock: Callable[[], float] = time.perf_counter) -> ClosedLoopRecord:
    """Drive the dynamic plant with ``controller`` along references from ``planner``; maneuvers from ``schedule``.

    ``clock`` times each controller step (``time.thread_time`` gives CPU time).
    """
    planner = planner or FrenetPlanner(TrajectoryConfig(cg_to_rear_m=params.cg_to_rear_m,
                                                        max_speed_mps=max(lane.speed_limit_mps for lane in road.lanes)))
    plant = DynamicBicycle(start, params)
    record = ClosedLoopRecord()
    route = RouteContext(("synthetic",))
    for k in range(int(round(seconds / dt_s))):
        t = k * dt_s
        s = plant.state
        lanes = road.geometry(s.x, s.y)
        ego = EgoState(s.x, s.y, s.yaw, s.speed_mps, s.accel_mps2, s.steer_rad, lanes.ego_lane.lane_id,
                       lanes.lane_index, lanes.ego_lane.ego_s, lanes.ego_lane.ego_d)
        trajectory = planner.plan(WorldModel(t, ego, (), lanes, route), schedule(t, lanes))
        began = clock()
        command: Command = controller.control(ego, trajectory)
        record.step_ms.append((clock() - began) * 1e3)
        stats = getattr(controller, "stats", None)
        record.iterations.append(stats.last_iterations if stats is not None else 0)
        record.t.append(t)
        record.states.append(ego)
        record.commands.append(command)
        record.lateral_error_m.append(lateral_error_m(ego, trajectory))
        record.references.append(trajectory)
        plant.step(command, dt_s)
    return record


def lane_change_schedule(start_s: float, origin_index: int, offset: int) -> Callable[[float, LaneGeometry], Maneuver]:
    """Change by ``offset`` lanes once, at ``start_s``; keep the lane before and after."""
    change = Maneuver.toward(offset)

    def schedule(t: float, lanes: LaneGeometry) -> Maneuver:
        return change if t >= start_s and lanes.lane_index == origin_index else Maneuver.KEEP_LANE

    return schedule


def abort_schedule(start_s: float, abort_s: float, origin_index: int, offset: int) -> Callable:
    """Start a lane change at ``start_s`` and abort it at ``abort_s``: back to the origin lane."""
    change, back = Maneuver.toward(offset), Maneuver.toward(-offset)

    def schedule(t: float, lanes: LaneGeometry) -> Maneuver:
        if t < start_s:
            return Maneuver.KEEP_LANE
        if t < abort_s:
            return change if lanes.lane_index == origin_index else Maneuver.KEEP_LANE
        return Maneuver.KEEP_LANE if lanes.lane_index == origin_index else back

    return schedule
