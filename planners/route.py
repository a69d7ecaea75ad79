"""Strategic layer: the fastest route through a SUMO net, on networkx graphs of its edges and lanes.

One node per normal edge; an arc for every connection a vehicle class may use (both lanes
allow it). An arc costs the free-flow travel time of the edge it enters (length over the
speed limit of its fastest allowed lane), as SUMO's own router costs a route by default, so
the route equals ``simulation.findRoute`` on the same net. Dijkstra by default; A* with the
straight-line distance between the edges' ends over the net's highest speed limit, a bound
that never overestimates, gives the same routes.

A turn sharper than the ego's vehicle can drive (its sharpest curvature as the trajectory planner smooths it,
``hierarchy.geometry.turn_curvature_1pm``, above ``max_turn_curvature_1pm``) is left out of both graphs, as a lane
its class may not use is: SUMO draws a turn between roads meeting at an acute angle on a radius of about 4 m, which
SUMO's drivers follow and a car with a 4.8-m turning radius cannot.

The lane graph (``lane_graph``) has a node per lane and arcs along the connections (the travel time
of the junction's internal lanes and of the lane entered) and between neighbouring lanes of an edge
(``LANE_CHANGE_S`` each, so of two equally fast ways the one with fewer changes wins). It answers
what the edge graph cannot: the fastest way on from the lane the ego is in (``route_from_lane``),
which is how the ego re-plans after a missed turn.
"""

from __future__ import annotations

import math

import networkx as nx

from hierarchy.geometry import turn_curvature_1pm
from hierarchy.types import Route


class RouteNotFoundError(ValueError):
    """No route between the given edges (or an edge is not in the net)."""


def _allowed_lanes(edge, vclass: str) -> list:
    return [lane for lane in edge.getLanes() if lane.allows(vclass)]


def through_lanes(net, connection) -> list:
    """The junction's internal lanes a connection runs along, in order."""
    lanes, via = [], connection.getViaLaneID()
    while via:
        try:
            lanes.append(net.getLane(via))
        except KeyError:
            raise ValueError(f"the net has no junction lane '{via}': read it with withInternal=True") from None
        via = next((c.getViaLaneID() for c in lanes[-1].getOutgoing()), "")
    return lanes


def turn_is_drivable(net, connection, max_turn_curvature_1pm: float | None) -> bool:
    """Whether a vehicle whose paths bend at most ``max_turn_curvature_1pm`` (None: any) can take the connection."""
    if max_turn_curvature_1pm is None:
        return True
    through = [xy for lane in through_lanes(net, connection) for xy in lane.getShape()]
    return turn_curvature_1pm(connection.getFromLane().getShape(), through,
                              connection.getToLane().getShape()) <= max_turn_curvature_1pm


def edge_graph(net, vclass: str = "passenger", max_turn_curvature_1pm: float | None = None) -> nx.DiGraph:
    """Directed graph of the net's normal edges that ``vclass`` may use, arcs along its connections (those it can
    drive), weighted by the free-flow travel time (s) of the edge entered; nodes keep their length, travel time and
    end point."""
    graph = nx.DiGraph()
    for edge in net.getEdges(withInternal=False):
        lanes = _allowed_lanes(edge, vclass)
        if lanes and not edge.isSpecial():
            speed = max(lane.getSpeed() for lane in lanes)
            graph.add_node(edge.getID(), length_m=edge.getLength(), travel_time_s=edge.getLength() / speed,
                           speed_mps=speed, end_xy=edge.getToNode().getCoord()[:2])
    for edge in net.getEdges(withInternal=False):
        if edge.getID() not in graph:
            continue
        for lane in _allowed_lanes(edge, vclass):
            for connection in lane.getOutgoing():
                target = connection.getTo()
                if target.getID() in graph and connection.getToLane().allows(vclass) \
                        and turn_is_drivable(net, connection, max_turn_curvature_1pm):
                    graph.add_edge(edge.getID(), target.getID(), weight=graph.nodes[target.getID()]["travel_time_s"])
    return graph


LANE_CHANGE_S = 1.0


def _lane_time_s(lane) -> float:
    return lane.getLength() / lane.getSpeed()


def lane_graph(net, vclass: str = "passenger", max_turn_curvature_1pm: float | None = None) -> nx.DiGraph:
    """Directed graph of the lanes ``vclass`` may use on normal edges: ``follow`` arcs along the connections it can
    drive, weighted by
    the travel time through the junction and along the lane entered (s), and ``change`` arcs between neighbouring
    lanes of an edge (``LANE_CHANGE_S``); nodes keep their edge."""
    graph = nx.DiGraph()
    for edge in net.getEdges(withInternal=False):
        if edge.isSpecial():
            continue
        lanes = _allowed_lanes(edge, vclass)
        for lane in lanes:
            graph.add_node(lane.getID(), edge=edge.getID())
        for a, b in zip(lanes, lanes[1:]):
            if b.getIndex() == a.getIndex() + 1:
                graph.add_edge(a.getID(), b.getID(), weight=LANE_CHANGE_S, kind="change")
                graph.add_edge(b.getID(), a.getID(), weight=LANE_CHANGE_S, kind="change")
    for lane_id in list(graph.nodes):
        for connection in net.getLane(lane_id).getOutgoing():
            target = connection.getToLane()
            if target.getID() not in graph or not turn_is_drivable(net, connection, max_turn_curvature_1pm):
                continue
            through_s = sum(_lane_time_s(internal) for internal in through_lanes(net, connection))
            graph.add_edge(lane_id, target.getID(), weight=through_s + _lane_time_s(target), kind="follow")
    return graph


class ShortestPathRoutePlanner:
    """The fastest route over the edge graph (Dijkstra, or A* with ``algorithm='astar'``); one graph per net. With
    ``max_turn_curvature_1pm``, over the turns a vehicle bending at most that much can drive."""

    def __init__(self, algorithm: str = "dijkstra", vclass: str = "passenger",
                 max_turn_curvature_1pm: float | None = None) -> None:
        if algorithm not in ("dijkstra", "astar"):
            raise ValueError(f"unknown routing algorithm '{algorithm}': use dijkstra or astar")
        self.algorithm, self.vclass, self.max_turn_curvature_1pm = algorithm, vclass, max_turn_curvature_1pm
        self._graphs: dict[int, nx.DiGraph] = {}
        self._lane_graphs: dict[int, nx.DiGraph] = {}

    def graph(self, net) -> nx.DiGraph:
        graph = self._graphs.get(id(net))
        if graph is None:
            graph = self._graphs[id(net)] = edge_graph(net, self.vclass, self.max_turn_curvature_1pm)
        return graph

    def lane_graph(self, net) -> nx.DiGraph:
        graph = self._lane_graphs.get(id(net))
        if graph is None:
            graph = self._lane_graphs[id(net)] = lane_graph(net, self.vclass, self.max_turn_curvature_1pm)
        return graph

    def route_from_lane(self, net, lane_id: str, goals: list[str], change_first: bool = False) -> Route:
        """The fastest route from the lane ``lane_id`` to the nearest (in time) of the ``goals`` edges, over the lane
        graph; without ``change_first`` it leaves that lane by its own connections (the ego can change no more)."""
        graph = self.lane_graph(net)
        if lane_id not in graph:
            raise RouteNotFoundError(f"lane '{lane_id}' is not in the net (or not open to {self.vclass})")
        targets = {lane for lane, edge in graph.nodes(data="edge") if edge in set(goals)}
        if not targets:
            raise RouteNotFoundError(f"none of the edges {goals} is in the net (or open to {self.vclass})")
        start_edge = graph.nodes[lane_id]["edge"]

        def weight(u: str, _v: str, arc: dict) -> float | None:
            if not change_first and arc["kind"] == "change" and graph.nodes[u]["edge"] == start_edge:
                return None
            return arc["weight"]

        times, paths = nx.single_source_dijkstra(graph, lane_id, weight=weight)
        reached = sorted(lane for lane in targets if lane in times)  # sorted: ties go the same way every run
        if not reached:
            raise RouteNotFoundError(f"no route from lane '{lane_id}' to any of {goals}")
        lanes = paths[min(reached, key=times.__getitem__)]
        edges = [graph.nodes[lane]["edge"] for lane in lanes]
        edges = tuple(e for k, e in enumerate(edges) if k == 0 or e != edges[k - 1])
        return Route(edges=edges, length_m=sum(net.getEdge(e).getLength() for e in edges))

    def exits(self, net, origin: str) -> list[str]:
        """The edges that lead out of the net (no onward edge) and can be reached from ``origin`` (itself too), sorted."""
        graph = self.graph(net)
        if origin not in graph:
            raise RouteNotFoundError(f"route start edge '{origin}' is not in the net (or not open to {self.vclass})")
        return sorted(e for e in nx.descendants(graph, origin) | {origin} if graph.out_degree(e) == 0)

    def route(self, net, start: str, goal: str) -> Route:
        graph = self.graph(net)
        for name, edge in (("start", start), ("goal", goal)):
            if edge not in graph:
                raise RouteNotFoundError(f"route {name} edge '{edge}' is not in the net (or not open to {self.vclass})")
        try:
            if self.algorithm == "astar":
                top_speed = max(speed for _, speed in graph.nodes(data="speed_mps"))
                gx, gy = graph.nodes[goal]["end_xy"]

                def heuristic(node: str, _goal: str) -> float:
                    x, y = graph.nodes[node]["end_xy"]
                    return math.hypot(gx - x, gy - y) / top_speed

                edges = nx.astar_path(graph, start, goal, heuristic=heuristic, weight="weight")
            else:
                edges = nx.shortest_path(graph, start, goal, weight="weight")
        except nx.NetworkXNoPath:
            raise RouteNotFoundError(f"no route from edge '{start}' to edge '{goal}'") from None
        return Route(edges=tuple(edges), length_m=sum(graph.nodes[e]["length_m"] for e in edges))

