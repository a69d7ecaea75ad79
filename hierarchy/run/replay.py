"""Bird's-eye replays without a GUI: the net's lanes, every vehicle, the ego's tracks and plan, to GIF, MP4 or RGB.

``ReplayRecorder`` keeps a frame every ``every`` ticks of an episode (ground truth, the ego, its
confirmed tracks with their 2-sigma position ellipses, the planned trajectory, the maneuver
proposed and approved, the supervisor's override); ``write_replay`` draws them with matplotlib,
centred on the ego, into a GIF (Pillow) or an MP4 (needs ffmpeg); ``render_rgb`` draws one frame
as an RGB array (the Gymnasium environment's ``rgb_array`` mode).
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hierarchy.geometry import box_corners
from hierarchy.types import GroundTruth, WorldModel
from scenarios.road import Road

REPLAY_SUFFIXES = (".gif", ".mp4")
VIEW_HALF_WIDTH_M = 60.0
FIGURE_IN = (8.0, 5.2)


@dataclass(frozen=True)
class Frame:
    """What one replay image shows."""

    t: float
    ego: tuple[float, float, float, float, float]  # x, y, yaw, length, width
    vehicles_xy: np.ndarray  # (n, 2) box centres
    vehicles_yaw: np.ndarray
    vehicles_size: np.ndarray  # (n, 2) length, width
    tracks_xy: np.ndarray  # (k, 2)
    tracks_cov: np.ndarray  # (k, 2, 2)
    plan_xy: np.ndarray  # (m, 2)
    maneuver: str
    note: str  # the proposal that was replaced and why, or what overrides the controller


def frame_of(world: WorldModel, truth: GroundTruth, out: Any | None) -> Frame:
    """The frame of one tick: the world model the stack saw, the ground truth, the stack's output (None when SUMO
    drives the ego)."""
    ego = world.ego
    tracks = world.tracks
    plan = np.zeros((0, 2)) if out is None else np.stack([out.trajectory.x, out.trajectory.y], axis=1)
    maneuver, note = "sumo drives", ""
    if out is not None:
        maneuver = out.trajectory.maneuver.name.lower()
        decision = out.decision
        if decision is not None and decision.override_reason is not None:
            note = f"{decision.proposed.name.lower()} replaced: {decision.override_reason}"
        for flag, text in ((out.emergency_braking, "AEB"), (out.minimal_risk, "minimal risk"),
                           (out.giving_way is not None, f"giving way: {out.giving_way}"), (out.aborted, "abort")):
            if flag:
                note = f"{note}; {text}" if note else text
    return Frame(world.t, (ego.x, ego.y, ego.yaw, world.ego_length_m, world.ego_width_m), truth.xy.copy(),
                 truth.yaw.copy(), np.stack([truth.length_m, truth.width_m], axis=1),
                 np.array([t.mean[:2] for t in tracks]).reshape(-1, 2),
                 np.array([t.covariance[:2, :2] for t in tracks]).reshape(-1, 2, 2), plan, maneuver, note)


class ReplayRecorder:
    """Collects a frame every ``every`` ticks."""

    def __init__(self, every: int = 2):
        if every < 1:
            raise ValueError(f"ReplayRecorder: every must be >= 1, got {every}")
        self.every = every
        self.frames: list[Frame] = []
        self._ticks = 0

    def on_tick(self, world: WorldModel, truth: GroundTruth, out: Any | None) -> None:
        if self._ticks % self.every == 0:
            self.frames.append(frame_of(world, truth, out))
        self._ticks += 1


def check_replay_path(path: Path) -> None:
    """A replay file the renderer can write, checked before any episode runs."""
    suffix = Path(path).suffix.lower()
    if suffix not in REPLAY_SUFFIXES:
        raise ValueError(f"replay file {path}: use one of {', '.join(REPLAY_SUFFIXES)}")
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        raise ValueError(f"replay file {path}: an MP4 needs ffmpeg on the PATH, which is not there; write a .gif")


def lane_outlines(road: Road) -> list[tuple[np.ndarray, float]]:
    """Every lane's centre line and width (internal junction lanes included), for the background."""
    return [(np.asarray(lane.getShape(), dtype=float)[:, :2], lane.getWidth())
            for edge in road.net.getEdges(withInternal=True) for lane in edge.getLanes()]


def _ellipse(mean: np.ndarray, cov: np.ndarray, sigmas: float = 2.0, points: int = 24) -> np.ndarray:
    values, vectors = np.linalg.eigh(0.5 * (cov + cov.T))
    angle = np.linspace(0.0, 2 * np.pi, points)
    circle = np.stack([np.cos(angle), np.sin(angle)], axis=1) * sigmas * np.sqrt(np.maximum(values, 0.0))
    return mean + circle @ vectors.T


def in_window(frame: Frame) -> np.ndarray:
    """Which ground-truth vehicles the frame's window shows."""
    x, y = frame.ego[:2]
    return (np.abs(frame.vehicles_xy[:, 0] - x) < VIEW_HALF_WIDTH_M) & \
        (np.abs(frame.vehicles_xy[:, 1] - y) < VIEW_HALF_WIDTH_M * 0.6)


def draw_frame(ax: Any, frame: Frame, lanes: list[tuple[np.ndarray, float]]) -> list:
    """Draw one frame on ``ax``; returns the vehicle patches (the others' first, the ego's last)."""
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Polygon

    ax.clear()
    x, y = frame.ego[:2]
    ax.set_xlim(x - VIEW_HALF_WIDTH_M, x + VIEW_HALF_WIDTH_M)
    ax.set_ylim(y - VIEW_HALF_WIDTH_M * 0.6, y + VIEW_HALF_WIDTH_M * 0.6)
    ax.set_aspect("equal")
    ax.set_facecolor("#dfe8d8")
    points_per_m = FIGURE_IN[0] * 72.0 * 0.98 / (2 * VIEW_HALF_WIDTH_M)  # the axes span 98 % of the figure
    centres = [centre for centre, _ in lanes]
    # each lane a little narrower than it is, so that the lanes' edges show between them
    ax.add_collection(LineCollection(centres, colors="#b8b8b8", linewidths=[0.92 * w * points_per_m for _, w in lanes],
                                     capstyle="butt", zorder=1))
    patches = []
    for k in np.flatnonzero(in_window(frame)):
        box = box_corners(*frame.vehicles_xy[k], frame.vehicles_yaw[k], *frame.vehicles_size[k])
        patches.append(ax.add_patch(Polygon(box, closed=True, facecolor="#3a6ea5", edgecolor="black", lw=0.5,
                                            zorder=3)))
    for mean, cov in zip(frame.tracks_xy, frame.tracks_cov):
        outline = _ellipse(mean, cov)
        ax.plot(outline[:, 0], outline[:, 1], color="#e07b00", linewidth=0.9, zorder=4)
        ax.plot(*mean, marker="+", color="#e07b00", markersize=5, zorder=4)
    if len(frame.plan_xy):
        ax.plot(frame.plan_xy[:, 0], frame.plan_xy[:, 1], color="#c00000", linewidth=1.2, zorder=4)
    patches.append(ax.add_patch(Polygon(box_corners(*frame.ego), closed=True, facecolor="#d62728", edgecolor="black",
                                        lw=0.7, zorder=5)))
    title = f"t = {frame.t:.1f} s   {frame.maneuver}" + (f"   [{frame.note}]" if frame.note else "")
    ax.set_title(title, fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])
    return patches


def _figure():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=FIGURE_IN, dpi=80)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.93)
    return fig, ax


def write_replay(frames: list[Frame], road: Road, path: Path, fps: float = 5.0) -> None:
    """Draw the frames into a GIF or MP4 at ``path`` (written whole, then renamed)."""
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter, PillowWriter

    check_replay_path(path)
    if not frames:
        raise ValueError("no frames to write: the episode ended before its first tick")
    lanes = lane_outlines(road)
    fig, ax = _figure()
    writer = PillowWriter(fps=fps) if path.suffix.lower() == ".gif" else FFMpegWriter(fps=fps)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.stem}.tmp{path.suffix}")
    try:
        with writer.saving(fig, str(tmp), dpi=80):
            for frame in frames:
                draw_frame(ax, frame, lanes)
                writer.grab_frame()
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)
        plt.close(fig)


def render_rgb(frame: Frame, lanes: list[tuple[np.ndarray, float]]) -> np.ndarray:
    """One frame as an RGB array (height, width, 3) of uint8."""
    import matplotlib.pyplot as plt

    fig, ax = _figure()
    try:
        draw_frame(ax, frame, lanes)
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    finally:
        plt.close(fig)
