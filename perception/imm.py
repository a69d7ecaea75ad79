"""Interacting multiple models for turning traffic: constant velocity and two coordinated turns, batched over tracks.

The modes are linear in the state [x, y, vx, vy]: constant velocity and coordinated turns at a
known rate of plus and minus ``turn_rate_radps`` (a car turning through a junction at 6 m/s on a
10-m radius: 0.6 rad/s), each with the white-noise acceleration of ``perception.kalman``, the
turns' ``turn_noise_factor`` (4) times stronger: a car turning also brakes and speeds up (fsm, 4
seeds each: NEES in the town 4.7 -> 4.0 against 4 expected, track RMSE 0.33 -> 0.32 m; highway at
1,200 veh/h/lane 3.0 -> 2.9, RMSE unchanged).
One cycle is filterpy's ``IMMEstimator``: mix the mode estimates by the Markov switching
matrix, predict each mode, update each with the same measurement, weigh the modes by their
measurement likelihoods, combine; a test holds the two equal to 1e-9.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from hierarchy.validation import require_finite
from perception import kalman


@dataclass(frozen=True)
class ImmConfig:
    turn_rate_radps: float = 0.6
    stay_probability: float = 0.95  # per frame, of keeping the mode (the rest is shared by the others)
    initial_cv_probability: float = 0.8
    turn_noise_factor: float = 4.0  # the turn modes' process noise, as a multiple of the constant-velocity mode's

    def __post_init__(self) -> None:
        require_finite(self)
        if not (0.0 < self.stay_probability < 1.0 and 0.0 < self.initial_cv_probability < 1.0):
            raise ValueError("ImmConfig: stay_probability and initial_cv_probability must lie in (0, 1)")

    @property
    def modes(self) -> int:
        return 3

    def switching(self) -> np.ndarray:
        """The Markov matrix p[i, j] of going from mode i to mode j in one frame."""
        off = (1.0 - self.stay_probability) / (self.modes - 1)
        return np.full((self.modes, self.modes), off) + np.eye(self.modes) * (self.stay_probability - off)

    def initial_probabilities(self) -> np.ndarray:
        rest = (1.0 - self.initial_cv_probability) / (self.modes - 1)
        return np.array([self.initial_cv_probability] + [rest] * (self.modes - 1))


def turn_transition(dt: float, turn_rate_radps: float) -> np.ndarray:
    """F of a coordinated turn at a known rate (counter-clockwise positive); the CV model's at zero."""
    if abs(turn_rate_radps) < 1e-9:
        return kalman.transition(dt)
    w = turn_rate_radps
    s, c = math.sin(w * dt), math.cos(w * dt)
    return np.array([[1.0, 0.0, s / w, -(1.0 - c) / w],
                     [0.0, 1.0, (1.0 - c) / w, s / w],
                     [0.0, 0.0, c, -s],
                     [0.0, 0.0, s, c]])


@lru_cache(maxsize=64)
def _transitions(dt: float, turn_rate_radps: float) -> np.ndarray:
    F = np.stack([turn_transition(dt, w) for w in (0.0, turn_rate_radps, -turn_rate_radps)])
    F.setflags(write=False)
    return F


def combine(x: np.ndarray, P: np.ndarray, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mixture's mean (n, 4) and covariance (n, 4, 4) of mode estimates (n, M, 4), (n, M, 4, 4), weights (n, M)."""
    mean = np.einsum("nm,nmi->ni", mu, x)
    spread = x - mean[:, None, :]
    cov = np.einsum("nm,nmij->nij", mu, P + spread[..., :, None] * spread[..., None, :])
    return mean, cov


@lru_cache(maxsize=8)
def _switching(config: ImmConfig) -> np.ndarray:
    switching = config.switching()
    switching.setflags(write=False)
    return switching


@lru_cache(maxsize=64)
def _mode_noise(dt: float, accel_variance: float, turn_noise_factor: float) -> np.ndarray:
    Q = kalman.process_noise(dt, accel_variance) * np.array([1.0] + [turn_noise_factor] * 2)[:, None, None]
    Q.setflags(write=False)
    return Q


def predict(x: np.ndarray, P: np.ndarray, mu: np.ndarray, dt: float, accel_variance: float,
            config: ImmConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mix and predict: mode means, covariances and the predicted mode probabilities after ``dt`` seconds."""
    switching = _switching(config)
    predicted_mu = mu @ switching  # c_j = sum_i p_ij mu_i
    weights = mu[:, :, None] * switching[None] / np.maximum(predicted_mu[:, None, :], 1e-300)  # mu_(i|j)
    x0 = np.einsum("nij,nik->njk", weights, x)
    spread = x[:, :, None, :] - x0[:, None, :, :]  # (n, i, j, 4)
    P0 = np.einsum("nij,nijkl->njkl", weights, P[:, :, None] + spread[..., :, None] * spread[..., None, :])
    F = _transitions(round(dt, 9), config.turn_rate_radps)
    Q = _mode_noise(round(dt, 9), accel_variance, config.turn_noise_factor)
    x1 = np.einsum("mij,nmj->nmi", F, x0)
    P1 = F[None] @ P0 @ np.swapaxes(F, 1, 2)[None] + Q
    return x1, P1, predicted_mu


def turn_rate_radps(mu: np.ndarray, config: ImmConfig) -> np.ndarray:
    """Each track's turn rate as its modes see it: their rates (0, + and - ``turn_rate_radps``) weighted by the
    modes' probabilities ``mu`` (n, 3)."""
    return config.turn_rate_radps * (mu[:, 1] - mu[:, 2])


def update(x: np.ndarray, P: np.ndarray, mu: np.ndarray, z: np.ndarray,
           R: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Update every mode of n tracks with their n measurements (H = I); the new mode probabilities."""
    n, m = mu.shape
    S = P + R[:, None]
    innovation = z[:, None, :] - x
    S_inv = np.linalg.inv(S)
    d2 = np.einsum("nmi,nmij,nmj->nm", innovation, S_inv, innovation)
    _, logdet = np.linalg.slogdet(S)
    log_likelihood = -0.5 * (d2 + logdet + kalman.DIM * math.log(2.0 * math.pi))
    log_weight = np.log(np.maximum(mu, 1e-300)) + log_likelihood
    log_weight -= log_weight.max(axis=1, keepdims=True)
    new_mu = np.exp(log_weight)
    new_mu /= new_mu.sum(axis=1, keepdims=True)
    x_new, P_new = kalman.update(x.reshape(n * m, kalman.DIM), P.reshape(n * m, kalman.DIM, kalman.DIM),
                                 np.repeat(z, m, axis=0), np.repeat(R, m, axis=0),
                                 S_inv.reshape(n * m, kalman.DIM, kalman.DIM))
    return x_new.reshape(n, m, kalman.DIM), P_new.reshape(n, m, kalman.DIM, kalman.DIM), new_mu
