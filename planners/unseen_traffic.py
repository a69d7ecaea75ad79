"""Where on the foe paths of the junction ahead a car the sensors have not seen may be, remembered over time.

A stretch the sensors cannot see now (outside every cone, or wholly behind a track) may hold a car
only if one could have got there unseen: each foe path is a grid of cells, all unknown when the
junction comes into view; every tick the unknown moves on as a car at the lane's speed limit would
(and comes in from beyond the grid's upstream end), and every cell the sensors see now is cleared.
A stretch seen empty and shadowed since, whose upstream edge stays in view, therefore stays empty:
the tracker would have seen a car go into the shadow and tracks it there. The right of way
(``right_of_way.py``) treats the nearest such place as a car driving at the speed limit.

What this does not cover: a car that was already in a shadow, slower than the limit, when the
junction came into view (it is treated as the gap acceptance treats a track standing short of the
junction: it counts once it is seen).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hierarchy.types import FoePath, JunctionAhead, SensorCoverage, Track


@dataclass(frozen=True)
class UnseenTrafficConfig:
    grid_m: float = 250.0  # how far up each foe path, from its conflict zone, the grid reaches (the front radar's range)
    cell_m: float = 2.0
    range_factor: float = 0.9  # what the sensors see for sure: their cones shrunk in range ...
    angle_margin_rad: float = 0.1  # ... and angle (the health monitors' margins)
    car_width_m: float = 1.8  # the car that may be where the sensors cannot see
    lane_match_m: float = 2.5  # a track this close to a path's centre line drives on it and hides nothing there


@dataclass(frozen=True)
class EgoView:
    """What the ego sees from where it stands: its sensors' coverage at its pose."""

    coverage: SensorCoverage
    ego_xy: np.ndarray
    ego_yaw: float


@dataclass
class _Grid:
    s: np.ndarray  # cell centres' arc lengths on the foe path, upstream end first
    xy: np.ndarray
    unknown: np.ndarray  # may hold a car not seen
    carried_m: float = 0.0  # how far an unseen car has moved since the grid last shifted by whole cells


class UnseenTraffic:
    """The grids of the junction ahead (see the module docstring); ``update`` every tick, then ``nearest_s``."""

    def __init__(self, config: UnseenTrafficConfig = UnseenTrafficConfig()):
        self.config = config
        self.reset()

    def reset(self) -> None:
        self._links: tuple | None = None
        self._grids: list[_Grid] = []
        self._t: float | None = None

    def update(self, junction: JunctionAhead, zone_s: tuple[float, ...], tracks: tuple[Track, ...], view: EgoView,
               t: float) -> None:
        """Let unseen cars move on since the last tick and clear what the sensors see now. ``zone_s``: where each
        foe's conflict zone begins on its path (the grid ends there)."""
        links = tuple(f.link for f in junction.foes)
        if links != self._links:
            self._links, self._t = links, None
            self._grids = [self._grid(foe, s) for foe, s in zip(junction.foes, zone_s)]
        dt = 0.0 if self._t is None else t - self._t
        self._t = t
        for foe, grid in zip(junction.foes, self._grids):
            self._move_on(grid, foe.path.speed_limit_mps * dt)
        # only the cells that may hold a car need looking at: a clear one stays clear whatever is seen now
        cells = [np.flatnonzero(g.unknown) for g in self._grids]
        xy = np.concatenate([g.xy[k] for g, k in zip(self._grids, cells)]) if self._grids else np.zeros((0, 2))
        if not len(xy):
            return
        c = self.config
        seen = view.coverage.in_cones(xy, view.ego_xy, view.ego_yaw, c.range_factor, c.angle_margin_rad)
        track_xy = np.array([tr.mean[:2] for tr in tracks]).reshape(-1, 2)
        track_width = np.array([tr.width_m for tr in tracks])
        width = np.full(len(xy), c.car_width_m)
        hidden = view.coverage.hidden(xy, width, view.ego_xy, view.ego_yaw, track_xy, track_width)
        start = 0
        for foe, grid, k in zip(junction.foes, self._grids, cells):
            part = slice(start, start + len(k))
            start += len(k)
            if hidden[part].any():  # tracks on this path hide nothing on it that matters: a car behind arrives after
                others = np.abs(foe.path.project(track_xy)[1]) > c.lane_match_m
                if not others.all():
                    hidden[part] = view.coverage.hidden(xy[part], width[part], view.ego_xy, view.ego_yaw,
                                                        track_xy[others], track_width[others])
            grid.unknown[k[seen[part] & ~hidden[part]]] = False

    def nearest_s(self, index: int) -> float | None:
        """The farthest-downstream place on foe ``index``'s path where a car not seen may now be (its front, one cell
        ahead to be safe), or None."""
        grid = self._grids[index]
        unknown = np.flatnonzero(grid.unknown)
        return None if not len(unknown) else float(grid.s[unknown[-1]]) + self.config.cell_m

    def _grid(self, foe: FoePath, zone_s: float) -> _Grid:
        c = self.config
        s = np.arange(zone_s - c.cell_m / 2, max(zone_s - c.grid_m, 0.0), -c.cell_m)[::-1]
        x, y, _ = foe.path.pose_at(s) if len(s) else (np.zeros(0), np.zeros(0), None)
        return _Grid(s, np.stack([x, y], axis=1), np.ones(len(s), dtype=bool))

    def _move_on(self, grid: _Grid, distance_m: float) -> None:
        """Unseen cars move downstream by ``distance_m``; unknown traffic comes in from beyond the grid, where the
        sensors may not reach."""
        grid.carried_m += distance_m
        cells = min(math.floor(grid.carried_m / self.config.cell_m), len(grid.s))
        if cells <= 0:
            return
        grid.carried_m -= cells * self.config.cell_m
        grid.unknown[cells:] = grid.unknown[:-cells].copy()
        grid.unknown[:cells] = True
