"""Strategic layer: the shortest route through a SUMO net, on a networkx graph of its edges."""

from __future__ import annotations

import networkx as nx

from hierarchy.types import Route


class RouteNotFoundError(ValueError):
    """No route between the given edges (or an edge is not in the net)."""


def edge_graph(net) -> nx.DiGraph:
    """Directed graph with one node per normal SUMO edge, arcs along connections, weighted by length (m)."""
    graph = nx.DiGraph()
    for edge in net.getEdges(withInternal=False):
        graph.add_node(edge.getID(), length_m=edge.getLength())
    for edge in net.getEdges(withInternal=False):
        for successor in edge.getOutgoing():
            if not successor.isSpecial():
                graph.add_edge(edge.getID(), successor.getID(), weight=successor.getLength())
    return graph


class ShortestPathRoutePlanner:
    """Dijkstra over the edge graph; the graph is built once per net."""

    def __init__(self) -> None:
        self._graphs: dict[int, nx.DiGraph] = {}

    def route(self, net, start: str, goal: str) -> Route:
        graph = self._graphs.get(id(net))
        if graph is None:
            graph = self._graphs[id(net)] = edge_graph(net)
        for name, edge in (("start", start), ("goal", goal)):
            if edge not in graph:
                raise RouteNotFoundError(f"route {name} edge '{edge}' is not in the net")
        try:
            edges = nx.shortest_path(graph, start, goal, weight="weight")
        except nx.NetworkXNoPath:
            raise RouteNotFoundError(f"no route from edge '{start}' to edge '{goal}'") from None
        return Route(edges=tuple(edges), length_m=sum(graph.nodes[e]["length_m"] for e in edges))
