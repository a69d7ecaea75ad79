"""Per-episode traffic demand from a density and a seed, as SUMO trips: Poisson arrivals per origin of the
scenario's flows, or SUMO's randomTrips between the edges at the net's fringe."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from scenarios.binaries import sumo_home
from scenarios.errors import ScenarioError
from scenarios.road import Road
from scenarios.scenario import Scenario, VehicleType

EGO_TYPE_ID = "drivestack_ego"


def vtype_xml(vtype: VehicleType, lane_change_model: str = "LC2013") -> str:
    return (
        f'    <vType id={quoteattr(vtype.id)} vClass="{vtype.vclass}" length="{vtype.length_m}" width="{vtype.width_m}" '
        f'maxSpeed="{vtype.max_speed_mps}" accel="{vtype.accel_mps2}" decel="{vtype.decel_mps2}" '
        f'sigma="{vtype.sigma}" speedDev="{vtype.speed_factor_dev}" minGap="{vtype.min_gap_m}" tau="{vtype.tau_s}" '
        f'carFollowModel="{vtype.car_follow_model}" laneChangeModel="{lane_change_model}"/>'
    )


def ego_vtype_xml(length_m: float, width_m: float) -> str:
    return (f'    <vType id="{EGO_TYPE_ID}" vClass="passenger" length="{length_m}" width="{width_m}" '
            f'maxSpeed="60" sigma="0" speedDev="0" color="1,0,0"/>')


def _type_choice(scenario: Scenario, rng: np.random.Generator, count: int) -> list[str]:
    types = scenario.vehicle_types
    shares = np.array([v.share for v in types]) / sum(v.share for v in types)
    return [types[i].id for i in rng.choice(len(types), size=count, p=shares)]


def entry_lanes(road: Road) -> int:
    """Lanes entering the net from its fringe: edges that start at a node linked to no other node but their end."""
    def at_fringe(node) -> bool:
        return len({e.getFromNode() for e in node.getIncoming()} | {e.getToNode() for e in node.getOutgoing()}) == 1

    return sum(e.getLaneNumber() for e in road.net.getEdges(withInternal=False) if at_fringe(e.getFromNode()))


def random_trip_rows(scenario: Scenario, road: Road, seed: int, end_s: float) -> list[tuple[float, str, str, str]]:
    """Departures from SUMO's randomTrips (fringe to fringe, Poisson, seeded), at the density per entering lane."""
    rate_veh_h = scenario.density_veh_h_lane * entry_lanes(road)
    if rate_veh_h <= 0:
        return []
    script = sumo_home() / "tools" / "randomTrips.py"
    if not script.is_file():
        raise ScenarioError(f"scenario '{scenario.name}' needs SUMO's randomTrips.py, not found at {script}")
    with tempfile.TemporaryDirectory(prefix="drivestack-trips-") as tmp:
        out = Path(tmp) / "trips.xml"
        cmd = [sys.executable, str(script), "-n", str(road.net_file), "-o", str(out), "-b", "0", "-e", f"{end_s:.1f}",
               "--seed", str(seed % (2 ** 31)), "--insertion-rate", f"{rate_veh_h:.3f}", "--poisson",
               "--fringe-factor", "max", "--min-distance", "200", "--remove-loops", "--vehicle-class", "passenger",
               "--prefix", "rt"]
        done = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)  # its by-products stay in tmp
        if done.returncode != 0 or not out.is_file():
            raise ScenarioError(f"randomTrips failed for scenario '{scenario.name}' on {road.net_file}:\n"
                                f"{(done.stderr or done.stdout).strip()}")
        trips = [(float(t.get("depart")), t.get("from"), t.get("to")) for t in ET.parse(out).getroot().iter("trip")]
    rng = np.random.default_rng(seed)
    types = _type_choice(scenario, rng, len(trips))
    return sorted(((round(t, 1), vtype, o, d) for (t, o, d), vtype in zip(trips, types)), key=lambda r: r[0])


def trip_rows(scenario: Scenario, road: Road, seed: int, end_s: float) -> list[tuple[float, str, str, str]]:
    """Departures (time, type id, origin, destination) sorted by time; rate = density x origin lanes."""
    density = scenario.density_veh_h_lane
    rng = np.random.default_rng(seed)
    by_origin: dict[str, list] = {}
    for flow in scenario.flows:
        for edge in (flow.origin, flow.destination):
            if not road.has_edge(edge):
                raise ScenarioError(f"scenario '{scenario.name}': flow edge '{edge}' is not in net {road.net_file}")
        if not road.reachable(flow.origin, flow.destination):
            raise ScenarioError(f"scenario '{scenario.name}': flow {flow.origin} -> {flow.destination} has no route "
                                f"in net {road.net_file}")
        by_origin.setdefault(flow.origin, []).append(flow)
    rows: list[tuple[float, str, str, str]] = []
    for origin, flows in by_origin.items():
        rate_per_s = density * road.lane_count(origin) / 3600.0
        if rate_per_s <= 0:
            continue
        count = rng.poisson(rate_per_s * end_s)
        times = np.sort(rng.uniform(0.0, end_s, size=count))
        shares = np.array([f.share for f in flows]) / sum(f.share for f in flows)
        flow_choice = rng.choice(len(flows), size=count, p=shares)
        for t, fi, type_id in zip(times, flow_choice, _type_choice(scenario, rng, count)):
            rows.append((round(float(t), 1), type_id, origin, flows[fi].destination))
    rows.sort(key=lambda r: r[0])
    return rows


def write_demand(scenario: Scenario, road: Road, seed: int, end_s: float, path: Path,
                 ego_length_m: float | None = None, ego_width_m: float = 1.85, sublane: bool = False) -> Path:
    """Write the vehicle types (the ego's, given its length) and the trips of one episode to ``path``.

    SUMO's sublane model needs the SL2015 lane-change model instead of LC2013.
    """
    if scenario.random_trips:
        rows = random_trip_rows(scenario, road, seed, end_s)
    else:
        rows = trip_rows(scenario, road, seed, end_s) if scenario.flows else []
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- drivestack demand: scenario {scenario.name}, {scenario.density_veh_h_lane} veh/h/lane, seed {seed} -->",
             "<routes>"]
    if ego_length_m is not None:
        lines.append(ego_vtype_xml(ego_length_m, ego_width_m))
    if scenario.flows or scenario.random_trips:
        lines += [vtype_xml(v, "SL2015" if sublane else "LC2013") for v in scenario.vehicle_types]
    lines += [f'    <trip id="v{k}" type="{type_id}" depart="{t:.1f}" from="{o}" to="{d}" '
              f'departLane="random" departSpeed="desired" departPos="base"/>'
              for k, (t, type_id, o, d) in enumerate(rows)]
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    return path
