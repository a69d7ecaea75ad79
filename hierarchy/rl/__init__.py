"""Learning: the Gymnasium environment, its reward terms, DQN training, adapters for Stable-Baselines3.

Importing this package registers ``drivestack/Highway-v0`` and ``drivestack/Intersection-v0`` with Gymnasium
(the environment module itself, with the whole stack, loads on ``gym.make``).
"""

import gymnasium as _gym

ENV_IDS = {"drivestack/Highway-v0": "highway", "drivestack/Intersection-v0": "intersection"}

for _id, _scenario in ENV_IDS.items():
    if _id not in _gym.registry:
        _gym.register(id=_id, entry_point="hierarchy.rl.env:DriveStackEnv", kwargs={"scenario": _scenario})
