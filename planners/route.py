"""Strategic layer: the fastest route through a SUMO net, on a networkx graph of its edges.

One node per normal edge; an arc for every connection a vehicle class may use (both lanes
allow it). An arc costs the free-flow travel time of the edge it enters (length over the
speed limit of its fastest allowed lane), as SUMO's own router costs a route by default, so
the route equals ``simulation.findRoute`` on the same net. Dijkstra by default; A* with the
straight-line distance between the edges' ends over the net's highest speed limit, a bound
that never overestimates, gives the same routes.
"""

from __future__ import annotations

import math

import networkx as nx

from hierarchy.types import Route


class RouteNotFoundError(ValueError):
    """No route between the given edges (or an edge is not in the net)."""


def _allowed_lanes(edge, vclass: str) -> list:
    return [lane for lane in edge.getLanes() if lane.allows(vclass)]


def edge_graph(net, vclass: str = "passenger") -> nx.DiGraph:
    """Directed graph of the net's normal edges that ``vclass`` may use, arcs along its connections, weighted by the
    free-flow travel time (s) of the edge entered; nodes keep their length, travel time and end point."""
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
                if target.getID() in graph and connection.getToLane().allows(vclass):
                    graph.add_edge(edge.getID(), target.getID(), weight=graph.nodes[target.getID()]["travel_time_s"])
    return graph


class ShortestPathRoutePlanner:
    """The fastest route over the edge graph (Dijkstra, or A* with ``algorithm='astar'``); one graph per net."""

    def __init__(self, algorithm: str = "dijkstra", vclass: str = "passenger") -> None:
        if algorithm not in ("dijkstra", "astar"):
            raise ValueError(f"unknown routing algorithm '{algorithm}': use dijkstra or astar")
        self.algorithm, self.vclass = algorithm, vclass
        self._graphs: dict[int, nx.DiGraph] = {}

    def graph(self, net) -> nx.DiGraph:
        graph = self._graphs.get(id(net))
        if graph is None:
            graph = self._graphs[id(net)] = edge_graph(net, self.vclass)
        return graph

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

