import math

import numpy as np

from controllers.pure_pursuit import PurePursuitController
from controllers.vehicle import KinematicBicycle
from hierarchy.types import EgoState, Trajectory


def reference_on_circle(ego: EgoState, radius_m: float, speed_mps: float, n: int = 31) -> Trajectory:
    """The arc of a circle centred at (0, radius) ahead of the ego's projection."""
    phi0 = math.atan2(ego.x, radius_m - ego.y)
    phi = phi0 + np.arange(n) * speed_mps * 0.1 / radius_m
    return Trajectory(t=np.arange(n) * 0.1, x=radius_m * np.sin(phi), y=radius_m - radius_m * np.cos(phi), yaw=phi,
                      speed_mps=np.full(n, speed_mps), curvature=np.full(n, 1 / radius_m))


def reference_on_line(ego: EgoState, speed_mps: float, n: int = 31) -> Trajectory:
    x = ego.x + np.arange(n) * speed_mps * 0.1
    return Trajectory(t=np.arange(n) * 0.1, x=x, y=np.zeros(n), yaw=np.zeros(n), speed_mps=np.full(n, speed_mps),
                      curvature=np.zeros(n))


def closed_loop(reference, state: EgoState, steps: int):
    controller, plant = PurePursuitController(), KinematicBicycle(state)
    states = []
    for _ in range(steps):
        command = controller.control(plant.state, reference(plant.state))
        states.append(plant.step(command, 0.1))
    return states


def test_converges_onto_a_straight_lane_from_one_metre_off():
    states = closed_loop(lambda s: reference_on_line(s, 20.0), EgoState(0.0, 1.0, 0.0, 20.0), 100)
    assert abs(states[-1].y) < 0.05
    assert max(abs(s.y) for s in states) <= 1.0 + 1e-9  # no overshoot beyond the start


def test_tracks_a_circle_of_50_m_at_10_mps_within_30_cm():
    radius = 50.0
    states = closed_loop(lambda s: reference_on_circle(s, radius, 10.0), EgoState(0.0, 0.0, 0.0, 10.0), 150)
    errors = [abs(math.hypot(s.x, s.y - radius) - radius) for s in states[50:]]
    assert max(errors) < 0.3


def test_speed_loop_reaches_the_reference_speed():
    states = closed_loop(lambda s: reference_on_line(s, 25.0), EgoState(0.0, 0.0, 0.0, 15.0), 150)
    assert abs(states[-1].speed_mps - 25.0) < 0.1
