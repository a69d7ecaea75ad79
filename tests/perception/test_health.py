import numpy as np

from perception.health import PerceptionHealth


def test_a_partial_dropout_that_lost_every_track_stays_a_dropout_while_tentative_ones_die_unconfirmed():
    """90 % of the detections lost at the intersection (soak, dqn 3,041,279): every confirmed track coasted out, none
    was expected, a detection or two came each frame, and now and then a track was confirmed by chance, which kept
    the monitor of a sensor blind from the start quiet; the dropout was released three times in 26 s (four
    minimal-risk stops, driving on in between). A sensor delivering again confirms its tracks instead."""
    health = PerceptionHealth()
    for k in range(20):  # blind: the confirmed tracks missed
        health.on_frame(0.1 * k, 0, 6, 6, np.zeros(0), 0, 6)
    assert health.fault == "dropout"
    for k in range(20, 80):  # two detections a frame, two tentative tracks lost a frame, a chance confirmation
        health.on_frame(0.1 * k, 2, 0, 0, np.zeros(0), 2, 1 if k % 10 == 0 else 0)
        assert health.fault == "dropout", k
    for k in range(80, 110):  # delivering again: every track confirmed and updated
        health.on_frame(0.1 * k, 6, 6, 0, np.full(6, 4.0), 0, 6)
    assert health.fault is None and health.detected["dropout"] == 1
