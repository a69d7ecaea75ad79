"""The sensor and tracker together: a car that leaves the simulation is no blind sensor."""

import numpy as np

from hierarchy.types import GroundTruth
from perception.pipeline import SensorTracker


def _truth(t, cars, vanished=()):
    """Ground truth with cars given as (x, y) driving east at 15 m/s; the ego at the origin, facing east."""
    n = len(cars)
    return GroundTruth(t=t, ids=tuple(f"v{k}" for k in range(n)), xy=np.array(cars, dtype=float).reshape(n, 2),
                       yaw=np.zeros(n), speed_mps=np.full(n, 15.0), length_m=np.full(n, 4.5), width_m=np.full(n, 1.8),
                       lane_ids=("e_0",) * n, vanished_xy=np.array(vanished, dtype=float).reshape(-1, 2))


def _degraded_after_the_car_vanished(tell_where: bool) -> bool:
    perception = SensorTracker(seed=3)
    t, x = 0.0, 40.0
    for _ in range(30):  # 3 s with the car in view: a confirmed track
        perception.update(_truth(t, [(x, 0.0)]), t)
        t, x = t + 0.1, x + 1.5
    assert not perception.degraded
    gone = (x - 1.5, 0.0)
    for _ in range(15):  # SUMO removed it at the end of its trip (random town soak 3,023,005)
        perception.update(_truth(t, [], vanished=[gone] if tell_where else []), t)
        t += 0.1
    return perception.degraded


def test_a_car_that_left_the_simulation_in_view_is_not_taken_for_a_blind_sensor():
    assert _degraded_after_the_car_vanished(tell_where=False)  # its track expected, missed for a second: dropout
    assert not _degraded_after_the_car_vanished(tell_where=True)
