"""The batched IMM (constant velocity and two coordinated turns) against filterpy's IMMEstimator, and on a turn."""

import math

import numpy as np
import pytest
from filterpy.kalman import IMMEstimator, KalmanFilter

from perception import imm, kalman

DT, ACCEL_VAR = 0.1, 4.0
R = np.diag([0.25, 0.25, 0.5, 0.5])


def filterpy_imm(config: imm.ImmConfig, x0: np.ndarray) -> IMMEstimator:
    filters = []
    for w, noise in ((0.0, 1.0), (config.turn_rate_radps, config.turn_noise_factor),
                     (-config.turn_rate_radps, config.turn_noise_factor)):
        f = KalmanFilter(dim_x=4, dim_z=4)
        f.F, f.H, f.R = imm.turn_transition(DT, w), np.eye(4), R.copy()
        f.Q = kalman.process_noise(DT, ACCEL_VAR) * noise
        f.x, f.P = x0.copy(), R.copy()
        filters.append(f)
    return IMMEstimator(filters, config.initial_probabilities(), config.switching())


def test_the_batched_imm_matches_filterpy_to_1e_9():
    config = imm.ImmConfig()
    rng = np.random.default_rng(3)
    x0 = np.array([0.0, 0.0, 10.0, 0.0])
    reference = filterpy_imm(config, x0)
    x = np.repeat(x0[None, None], 3, axis=1)
    P = np.repeat(R[None, None], 3, axis=1)
    mu = config.initial_probabilities()[None]
    for k in range(40):
        heading = config.turn_rate_radps * DT * k  # a turn to the left at the left mode's rate
        truth = np.array([0, 0, 10 * math.cos(heading), 10 * math.sin(heading)])
        z = truth + rng.normal(0.0, 0.5, 4)
        reference.predict()
        reference.update(z)
        x, P, predicted = imm.predict(x, P, mu, DT, ACCEL_VAR, config)
        x, P, mu = imm.update(x, P, predicted, z[None], R[None])
        mean, cov = imm.combine(x, P, mu)
        np.testing.assert_allclose(mu[0], reference.mu, atol=1e-9)
        np.testing.assert_allclose(mean[0], reference.x, atol=1e-9)
        np.testing.assert_allclose(cov[0], reference.P, atol=1e-9)
    assert mu[0, 1] > 0.6  # the left turn's mode carries the weight


def test_a_turn_transition_keeps_the_speed_and_turns_the_velocity():
    F = imm.turn_transition(1.0, 0.5)
    x = F @ np.array([0.0, 0.0, 10.0, 0.0])
    assert math.hypot(x[2], x[3]) == pytest.approx(10.0)
    assert math.atan2(x[3], x[2]) == pytest.approx(0.5)
    np.testing.assert_allclose(imm.turn_transition(0.1, 0.0), kalman.transition(0.1))


def test_bad_imm_settings_are_named():
    with pytest.raises(ValueError, match="stay_probability"):
        imm.ImmConfig(stay_probability=1.0)
