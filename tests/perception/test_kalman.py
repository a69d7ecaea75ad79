import numpy as np
from filterpy.kalman import KalmanFilter

from perception import kalman


def test_batched_filter_matches_filterpy_to_1e_9():
    rng = np.random.default_rng(0)
    R = np.diag([0.09, 0.09, 0.09, 0.09])
    accel_variance = 2.0
    reference = []
    x = np.zeros((3, 4))
    P = np.broadcast_to(np.eye(4) * 4.0, (3, 4, 4)).copy()
    for i in range(3):
        kf = KalmanFilter(dim_x=4, dim_z=4)
        kf.x = x[i].copy()
        kf.P = P[i].copy()
        kf.H = np.eye(4)
        kf.R = R.copy()
        reference.append(kf)
    truth = rng.normal(size=(3, 4)) * [20, 5, 10, 1]
    for step in range(60):
        dt = 0.1 if step % 7 else 0.2  # uneven frame spacing too
        truth[:, :2] += truth[:, 2:] * dt
        z = truth + rng.normal(size=(3, 4)) * 0.3
        x, P = kalman.predict(x, P, dt, accel_variance)
        x, P = kalman.update(x, P, z, np.broadcast_to(R, (3, 4, 4)))
        for i, kf in enumerate(reference):
            kf.F = kalman.transition(dt)
            kf.Q = kalman.process_noise(dt, accel_variance)
            kf.predict()
            kf.update(z[i])
            assert np.max(np.abs(kf.x.ravel() - x[i])) < 1e-9
            assert np.max(np.abs(kf.P - P[i])) < 1e-9


def test_mahalanobis_distance_of_a_perfect_prediction_is_zero_and_grows_with_the_miss():
    x = np.array([[0.0, 0.0, 10.0, 0.0]])
    P = np.eye(4)[None] * 0.5
    R = np.eye(4) * 0.5
    d2 = kalman.mahalanobis_sq(x, P, np.array([[0.0, 0.0, 10.0, 0.0], [2.0, 0.0, 10.0, 0.0]]), R)
    assert d2[0, 0] == 0.0 and d2[0, 1] == np.float64(4.0)
