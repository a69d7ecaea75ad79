"""The stack: shared types, layer protocols, the Stack, supervisor, metrics, episodes, CLI, Gymnasium env."""

import gymnasium as _gym

for _id, _scenario in (("drivestack/Highway-v0", "highway"), ("drivestack/Intersection-v0", "intersection")):
    if _id not in _gym.registry:
        _gym.register(id=_id, entry_point="hierarchy.gym_env:DriveStackEnv", kwargs={"scenario": _scenario})
