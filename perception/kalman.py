"""Constant-velocity Kalman filter for many tracks at once, in numpy.

The equations are filterpy's ``KalmanFilter`` (predict: x = F x, P = F P F' + Q;
update with the Joseph form P = (I - K H) P (I - K H)' + K R K'), batched over tracks;
a test holds the two equal to 1e-9. The state is [x, y, vx, vy]; the sensor measures
all four (H = I). Process noise is filterpy's discrete white-noise acceleration model.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from filterpy.common import Q_discrete_white_noise

DIM = 4
_IDENTITY = np.eye(DIM)


def transition(dt: float) -> np.ndarray:
    """F of the constant-velocity model over ``dt`` seconds."""
    F = np.eye(DIM)
    F[0, 2] = F[1, 3] = dt
    return F


@lru_cache(maxsize=64)
def _process_noise(dt: float, accel_variance: float) -> np.ndarray:
    Q = Q_discrete_white_noise(dim=2, dt=dt, var=accel_variance, block_size=2, order_by_dim=False)
    Q.setflags(write=False)
    return Q


def process_noise(dt: float, accel_variance: float) -> np.ndarray:
    """Q for white-noise acceleration of variance ``accel_variance`` (m^2/s^4), state order [x, y, vx, vy]."""
    return _process_noise(round(dt, 9), accel_variance)


@lru_cache(maxsize=64)
def _transition(dt: float) -> np.ndarray:
    F = transition(dt)
    F.setflags(write=False)
    return F


def predict(x: np.ndarray, P: np.ndarray, dt: float, accel_variance: float) -> tuple[np.ndarray, np.ndarray]:
    """Predicted means (n, 4) and covariances (n, 4, 4) after ``dt`` seconds."""
    F = _transition(dt)
    return x @ F.T, F @ P @ F.T + process_noise(dt, accel_variance)


def innovation_covariance(P: np.ndarray, R: np.ndarray) -> np.ndarray:
    return P + R


def update(x: np.ndarray, P: np.ndarray, z: np.ndarray, R: np.ndarray,
           S_inv: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Updated means and covariances of n tracks with their n measurements (Joseph form, H = I); ``S_inv``, the
    inverse innovation covariances, when the caller has them already."""
    K = P @ (np.linalg.inv(innovation_covariance(P, R)) if S_inv is None else S_inv)
    x_new = x + np.einsum("nij,nj->ni", K, z - x)
    I_KH = _IDENTITY - K
    P_new = I_KH @ P @ np.swapaxes(I_KH, 1, 2) + K @ R @ np.swapaxes(K, 1, 2)
    return x_new, P_new


def mahalanobis_sq(x: np.ndarray, P: np.ndarray, z: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Squared Mahalanobis distances (n_tracks, n_detections) of the innovations."""
    S_inv = np.linalg.inv(innovation_covariance(P, R))
    diff = z[None, :, :] - x[:, None, :]
    return np.sum((diff @ S_inv) * diff, axis=2)
