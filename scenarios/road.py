"""Static road geometry read once from a SUMO net: lane shapes, neighbours, connections, route lanes."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from hierarchy.geometry import turn_curvature_1pm
from hierarchy.types import LaneGeometry, LanePath
from scenarios.errors import ScenarioError


def parse_xml(path: Path, what: str) -> ET.Element:
    """Parse an XML file, turning a missing file or a syntax error into a ScenarioError naming it."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError(f"{what} file not found: {path}")
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as err:
        raise ScenarioError(f"{what} file {path} is not valid XML: {err}") from err


@dataclass(frozen=True)
class RouteLanes:
    """Per route edge, which lanes lead on towards the goal and how far each lane goes without a change."""

    best: tuple[frozenset[int], ...]
    continuation_m: tuple[tuple[float, ...], ...]
    reaches_goal: tuple[tuple[bool, ...], ...]
    edge_start_m: tuple[float, ...]
    length_m: float


class Road:
    """A SUMO net as geometry: lanes as numpy polylines, their neighbours and connections."""

    def __init__(self, net_file: Path, max_turn_curvature_1pm: float | None = None):
        self.net_file = Path(net_file)
        self.max_turn_curvature_1pm = max_turn_curvature_1pm  # sharper turns are not the ego's (``drivable``)
        root = parse_xml(self.net_file, "net")
        if root.tag != "net":
            raise ScenarioError(f"net file {self.net_file} has root <{root.tag}>, expected <net>")
        self._net = sumolib.net.readNet(str(self.net_file), withInternal=True)
        self._shapes: dict[str, np.ndarray] = {}
        self._from_lane_of_internal: dict[str, str] = {}
        for edge in self._net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                for conn in lane.getOutgoing():
                    for via in self.via_lanes(conn):
                        self._from_lane_of_internal[via] = lane.getID()
        self.lane_path = lru_cache(maxsize=4096)(self._lane_path)
        self.onward_edges = lru_cache(maxsize=4096)(self._onward_edges)
        self._lanes_around = lru_cache(maxsize=4096)(self._find_lanes_around)

    # --- queries -------------------------------------------------------------------------

    @property
    def net(self) -> sumolib.net.Net:
        return self._net

    def has_edge(self, edge_id: str) -> bool:
        return self._net.hasEdge(edge_id)

    def lane_count(self, edge_id: str) -> int:
        return self._net.getEdge(edge_id).getLaneNumber()

    def lane_shape(self, lane_id: str) -> np.ndarray:
        """Centre line of a lane as an (n, 2) array."""
        shape = self._shapes.get(lane_id)
        if shape is None:
            shape = np.asarray(self._net.getLane(lane_id).getShape(), dtype=float)[:, :2]
            self._shapes[lane_id] = shape
        return shape

    def lane_width(self, lane_id: str) -> float:
        return float(self._net.getLane(lane_id).getWidth())

    def speed_limit(self, lane_id: str) -> float:
        return float(self._net.getLane(lane_id).getSpeed())

    def base_lane(self, lane_id: str) -> str:
        """The normal lane a lane belongs to: itself, or for an internal junction lane its incoming lane."""
        seen = 0
        while lane_id.startswith(":") and seen < 8:
            parent = self._from_lane_of_internal.get(lane_id)
            if parent is None:
                incoming = self._net.getLane(lane_id).getIncoming()
                if not incoming:
                    raise ScenarioError(f"internal lane {lane_id} has no incoming lane in {self.net_file}")
                parent = incoming[0].getID()
            lane_id = parent
            seen += 1
        return lane_id

    def via_lanes(self, conn) -> list[str]:
        """The internal lanes a connection runs through (a turn that waits inside the junction has two)."""
        chain = [conn.getViaLaneID()] if conn.getViaLaneID() else []
        while chain and len(chain) < 8:
            onward = self._net.getLane(chain[-1]).getOutgoing()
            if not (onward and onward[0].getViaLaneID()):
                break
            chain.append(onward[0].getViaLaneID())
        return chain

    def turn_curvature_1pm(self, conn) -> float:
        """How sharp a connection's turn is at its sharpest (``hierarchy.geometry.turn_curvature_1pm``), 1/m."""
        through = [xy for via in self.via_lanes(conn) for xy in self._net.getLane(via).getShape()]
        return turn_curvature_1pm(conn.getFromLane().getShape(), through, conn.getToLane().getShape())

    def drivable(self, conn) -> bool:
        """Whether the ego can take a connection: its turn no sharper than ``max_turn_curvature_1pm``."""
        return self.max_turn_curvature_1pm is None or self.turn_curvature_1pm(conn) <= self.max_turn_curvature_1pm

    def _onward_edges(self, lane_id: str) -> tuple[str, ...]:
        """The edges a normal lane's connections lead to, sorted."""
        return tuple(sorted({c.getTo().getID() for c in self._net.getLane(lane_id).getOutgoing()}))

    def edge_length(self, edge_id: str) -> float:
        return float(self._net.getEdge(edge_id).getLength())

    # --- routes --------------------------------------------------------------------------

    def check_route(self, edges: tuple[str, ...], where: str = "route") -> None:
        """Raise a ScenarioError naming the first unknown edge, unconnected pair or turn too sharp for the ego."""
        if not edges:
            raise ScenarioError(f"{where} is empty")
        for edge_id in edges:
            if not self._net.hasEdge(edge_id):
                raise ScenarioError(f"{where}: edge '{edge_id}' is not in net {self.net_file}")
        for a, b in zip(edges, edges[1:]):
            connections = self._net.getEdge(a).getConnections(self._net.getEdge(b))
            if not connections:
                raise ScenarioError(
                    f"{where} is not connected: no connection from edge '{a}' to '{b}' in {self.net_file}")
            if not any(self.drivable(c) for c in connections):
                sharpest = min(self.turn_curvature_1pm(c) for c in connections)
                raise ScenarioError(
                    f"{where}: the turn from edge '{a}' to '{b}' in {self.net_file} is sharper than the ego can drive "
                    f"(a radius of {1.0 / sharpest:.1f} m at its sharpest; the ego's tightest, with a margin: "
                    f"{1.0 / self.max_turn_curvature_1pm:.1f} m)")

    def reachable(self, origin: str, destination: str) -> bool:
        """Whether some route leads from edge ``origin`` to edge ``destination``."""
        path, _ = self._net.getShortestPath(self._net.getEdge(origin), self._net.getEdge(destination))
        return path is not None

    def route_lanes(self, edges: tuple[str, ...]) -> RouteLanes:
        """Backward pass over the route: continuation distances and the lanes to be in on each edge."""
        n = len(edges)
        best: list[frozenset[int]] = [frozenset()] * n
        cont: list[tuple[float, ...]] = [()] * n
        goal: list[tuple[bool, ...]] = [()] * n
        for i in range(n - 1, -1, -1):
            lanes = self._net.getEdge(edges[i]).getLanes()
            c_i, g_i, target_of = [], [], {}
            for lane in lanes:
                length = lane.getLength()
                if i == n - 1:
                    c_i.append(length)
                    g_i.append(True)
                    continue
                options = [(conn.getToLane().getIndex(), conn) for conn in lane.getOutgoing()
                           if conn.getTo().getID() == edges[i + 1] and self.drivable(conn)]
                if not options:
                    c_i.append(length)
                    g_i.append(False)
                    continue
                to_index, conn = max(options, key=lambda o: (goal[i + 1][o[0]], cont[i + 1][o[0]]))
                via_len = sum(self._net.getLane(v).getLength() for v in self.via_lanes(conn))
                c_i.append(length + via_len + cont[i + 1][to_index])
                g_i.append(goal[i + 1][to_index])
                target_of[lane.getIndex()] = [o[0] for o in options]
            cont[i], goal[i] = tuple(c_i), tuple(g_i)
            if i == n - 1:
                best[i] = frozenset(range(len(lanes)))
                continue
            leading = {k for k, targets in target_of.items() if any(t in best[i + 1] for t in targets)}
            if not leading:  # no lane leads straight into a best lane: take those that land nearest to one
                miss = {k: min(abs(t - b) for t in targets for b in best[i + 1]) for k, targets in target_of.items()}
                leading = {k for k, m in miss.items() if m == min(miss.values())}
            best[i] = frozenset(leading)
        starts = np.concatenate([[0.0], np.cumsum([self.edge_length(e) for e in edges])])
        return RouteLanes(tuple(best), tuple(cont), tuple(goal), tuple(float(x) for x in starts[:-1]),
                          float(starts[-1]))

    # --- lane paths ------------------------------------------------------------------------

    @staticmethod
    def _connection_into(lane, edge_id: str):
        """The connection by which a lane leads into the edge ``edge_id``, keeping the lane's place (the target lane
        nearest its index), or None."""
        options = [c for c in lane.getOutgoing() if c.getTo().getID() == edge_id]
        return min(options, key=lambda c: abs(c.getToLane().getIndex() - lane.getIndex()), default=None)

    def connection_lanes(self, lane_id: str, route: tuple[str, ...], route_index: int) -> tuple[str, ...]:
        """The junction lanes by which a normal lane leads on into the route's next edge (the connection the lane
        paths take), or none."""
        if route_index >= len(route) - 1:
            return ()
        conn = self._connection_into(self._net.getLane(lane_id), route[route_index + 1])
        return () if conn is None else tuple(self.via_lanes(conn))

    def _lane_path(self, lane_id: str, route: tuple[str, ...], route_index: int,
                   behind_m: float = 150.0, ahead_m: float = 300.0) -> LanePath:
        """Centre line of a lane, extended back and forth along the route through junction lanes."""
        lane = self._net.getLane(lane_id)
        pieces = [lane_id]
        # backwards: a lane of the previous route edge that leads into this one
        back, i, current = 0.0, route_index, lane
        while back < behind_m and i > 0:
            prev_edge = self._net.getEdge(route[i - 1])
            feeding = [(ln, c) for ln in prev_edge.getLanes() for c in ln.getOutgoing() if c.getToLane() is current]
            if not feeding:
                break
            prev_lane, conn = feeding[0]
            pieces[:0] = [prev_lane.getID(), *self.via_lanes(conn)]
            back += prev_lane.getLength()
            current, i = prev_lane, i - 1
        # forwards: follow the connection into the next route edge, keeping the lane's place
        ahead, i, current, dead_end = 0.0, route_index, lane, False
        while ahead < ahead_m and i < len(route) - 1:
            conn = self._connection_into(current, route[i + 1])
            if conn is None:
                dead_end = not current.getOutgoing()
                break
            pieces += self.via_lanes(conn)
            current, i = conn.getToLane(), i + 1
            pieces.append(current.getID())
            ahead += current.getLength()
        return replace(self.path_through(pieces, lane_id), lane_index=lane.getIndex(), dead_end=dead_end)

    def path_through(self, lane_ids: list[str], lane_id: str | None = None) -> LanePath:
        """One path along consecutive lanes (joined where they meet), with the width and speed limit of ``lane_id``
        (by default the first of them)."""
        lane_id = lane_id or lane_ids[0]
        xy = np.concatenate([self.lane_shape(p) for p in lane_ids])
        keep = np.concatenate([[True], np.linalg.norm(np.diff(xy, axis=0), axis=1) > 0.05])
        xy = xy[keep]
        s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
        return LanePath(lane_id=lane_id, lane_ids=tuple(lane_ids), xy=xy, s=s, width_m=self.lane_width(lane_id),
                        speed_limit_mps=self.speed_limit(lane_id), lane_index=0)

    def lane_geometry(self, lane_id: str, route: tuple[str, ...], route_index: int, ego_x: float,
                      ego_y: float) -> LaneGeometry:
        """The ego's lane path and its neighbours', each with the ego projected onto it."""
        lane_index, lane_count, paths = self._lanes_around(self.base_lane(lane_id), route, route_index)
        return LaneGeometry(lane_index=lane_index, lane_count=lane_count,
                            paths={offset: path.with_ego(*path.project_point(ego_x, ego_y))
                                   for offset, path in paths})

    def _find_lanes_around(self, base_lane: str, route: tuple[str, ...],
                           route_index: int) -> tuple[int, int, tuple[tuple[int, LanePath], ...]]:
        """A lane's index, its edge's lane count, and the paths of the lane and its neighbours by offset."""
        lane = self._net.getLane(base_lane)
        edge = lane.getEdge()
        paths = tuple((offset, self.lane_path(edge.getLanes()[lane.getIndex() + offset].getID(), route, route_index))
                      for offset in (-1, 0, 1) if 0 <= lane.getIndex() + offset < edge.getLaneNumber())
        return lane.getIndex(), edge.getLaneNumber(), paths

