"""Replays without a GUI: a GIF of the episode, every vehicle drawn, the environment's rgb_array, FCD output."""

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from hierarchy.run import replay
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import run_episode
from scenarios.road import Road
from scenarios.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def recorded():
    recorder = replay.ReplayRecorder(every=2)
    run_episode(RunConfig(policy="fsm", duration_s=6.0, density_veh_h_lane=1200.0, seed=3), replay=recorder)
    return recorder.frames


def test_the_gif_has_a_frame_every_other_tick(recorded, tmp_path):
    assert len(recorded) == 30  # 60 ticks
    path = tmp_path / "episode.gif"
    replay.write_replay(recorded, Road(load_scenario("highway").net_file), path)
    with Image.open(path) as gif:
        assert gif.n_frames == 30 and gif.size == (640, 416)
    assert not list(tmp_path.glob("*.tmp*"))


def test_every_vehicle_in_view_is_drawn_where_it_is(recorded):
    import matplotlib.pyplot as plt

    frame = max(recorded, key=lambda f: int(replay.in_window(f).sum()))
    bare = replace(frame, tracks_xy=np.zeros((0, 2)), tracks_cov=np.zeros((0, 2, 2)), plan_xy=np.zeros((0, 2)))
    fig, ax = replay._figure()
    try:
        patches = replay.draw_frame(ax, bare, replay.lane_outlines(Road(load_scenario("highway").net_file)))
        shown = np.flatnonzero(replay.in_window(frame))
        assert len(shown) >= 3 and len(patches) == len(shown) + 1  # the others, then the ego
        fig.canvas.draw()
        image = np.asarray(fig.canvas.buffer_rgba())[..., :3]
        for k in shown:  # a metre ahead of each centre along its heading lies inside its box
            point = frame.vehicles_xy[k] + np.array([np.cos(frame.vehicles_yaw[k]), np.sin(frame.vehicles_yaw[k])])
            x, y = ax.transData.transform(point)
            pixel = image[int(round(image.shape[0] - y)), int(round(x))].astype(int)
            assert np.abs(pixel - [0x3a, 0x6e, 0xa5]).max() <= 12, (k, pixel)
    finally:
        plt.close(fig)
    assert len(frame.vehicles_xy) == len(frame.vehicles_yaw) and frame.plan_xy.shape[1] == 2


def test_the_environment_renders_rgb_arrays():
    from hierarchy.rl.env import DriveStackEnv, EnvConfig

    with pytest.raises(ValueError, match="render_mode 'human'"):
        DriveStackEnv(render_mode="human")
    env = DriveStackEnv(EnvConfig(episode_s=4.0, warmup_s=10.0), render_mode="rgb_array")
    try:
        env.reset(seed=1)
        first = env.render()
        env.step(0)
        image = env.render()
    finally:
        env.close()
    assert image.shape == (416, 640, 3) and image.dtype == np.uint8 and first.shape == image.shape
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10


def test_a_replay_file_the_renderer_cannot_write_is_refused_before_sumo_starts(monkeypatch, tmp_path):
    monkeypatch.setattr(replay.shutil, "which", lambda name: None)
    with pytest.raises(ValueError, match="an MP4 needs ffmpeg on the PATH"):
        replay.check_replay_path(tmp_path / "x.mp4")
    done = subprocess.run([sys.executable, "-m", "hierarchy.cli", "run", "--duration", "2", "--record",
                           str(tmp_path / "x.avi")], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "x.avi: give FILE.csv (the ego trace) or FILE.gif" in done.stderr
    assert not (tmp_path / "x.avi").exists()


def test_run_writes_a_gif_and_sumo_s_fcd_output(tmp_path):
    done = subprocess.run([sys.executable, "-m", "hierarchy.cli", "run", "--policy", "fsm", "--duration", "3",
                           "--record", str(tmp_path / "run.gif"), "--fcd", str(tmp_path / "fcd.xml")],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    with Image.open(tmp_path / "run.gif") as gif:
        assert gif.n_frames == 15
    fcd = (tmp_path / "fcd.xml").read_text()
    assert "<fcd-export" in fcd and 'id="ego"' in fcd
