"""Stable-Baselines3 models as tactical policies in the Stack: an object, or a saved model by the spec ``sb3:PATH``."""

from __future__ import annotations

import importlib
import inspect
import json
import zipfile
from pathlib import Path

import numpy as np

from planners.tactical.learned import ObservationPolicy
from planners.tactical.observation import ObservationConfig

# algorithm class by the module of the saved policy class (PPO and A2C share theirs: told apart by their data)
ALGORITHMS = {
    "stable_baselines3.dqn.policies": ("stable_baselines3", "DQN"),
    "sb3_contrib.qrdqn.policies": ("sb3_contrib", "QRDQN"),
    "sb3_contrib.common.maskable.policies": ("sb3_contrib", "MaskablePPO"),
}
BY_NAME = {"dqn": ("stable_baselines3", "DQN"), "ppo": ("stable_baselines3", "PPO"), "a2c": ("stable_baselines3", "A2C"),
           "qrdqn": ("sb3_contrib", "QRDQN"), "maskableppo": ("sb3_contrib", "MaskablePPO")}


class Sb3Policy(ObservationPolicy):
    """A Stable-Baselines3 model's deterministic action; a model whose ``predict`` takes ``action_masks``
    (sb3-contrib's MaskablePPO) is given the supervisor's mask, the others are masked after the fact."""

    def __init__(self, model, observation: ObservationConfig = ObservationConfig(), name: str = "sb3"):
        super().__init__(None, observation, name=name)
        self.model = model
        self._takes_masks = "action_masks" in inspect.signature(model.predict).parameters

    def _choose(self, obs: np.ndarray, allowed: np.ndarray) -> int:
        masks = {"action_masks": allowed} if self._takes_masks else {}
        return int(np.asarray(self.model.predict(obs, deterministic=True, **masks)[0]).ravel()[0])


def sb3_policy(model, observation: ObservationConfig = ObservationConfig()) -> ObservationPolicy:
    """A Stable-Baselines3 model (anything with ``predict(obs, deterministic=True)``) as a TacticalPolicy."""
    return Sb3Policy(model, observation)


def algorithm_of(path: Path) -> tuple[str, str]:
    """(package, class) of the algorithm that saved the model at ``path``, read from the file's data."""
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (OSError, zipfile.BadZipFile, KeyError, json.JSONDecodeError) as err:
        raise ValueError(f"{path} is not a Stable-Baselines3 model file: {err}") from err
    module = str(data.get("policy_class", {}).get("__module__", ""))
    if module in ALGORITHMS:
        return ALGORITHMS[module]
    if module == "stable_baselines3.common.policies":
        return ("stable_baselines3", "PPO") if "clip_range" in data else ("stable_baselines3", "A2C")
    raise ValueError(f"{path}: cannot tell which algorithm saved it (policy class from '{module}'); "
                     f"name it: sb3:ALGORITHM:PATH with ALGORITHM one of {', '.join(BY_NAME)}")


def load_sb3_policy(spec: str) -> Sb3Policy:
    """The policy of the spec's argument ``PATH[.zip]`` or ``ALGORITHM:PATH``: the saved model, its algorithm read
    from the file unless named; its observation must be the stack's."""
    algorithm, _, rest = spec.partition(":")
    named = algorithm.lower() in BY_NAME and rest
    path = Path(rest if named else spec)
    if not path.exists() and path.with_suffix(".zip").exists():
        path = path.with_suffix(".zip")
    if not path.is_file():
        raise FileNotFoundError(f"sb3 model file {path} not found")
    package, name = BY_NAME[algorithm.lower()] if named else algorithm_of(path)
    try:
        cls = getattr(importlib.import_module(package), name)
    except ImportError as err:
        raise ImportError(f"{path} was saved by {name}, which needs the package '{package.replace('_', '-')}': "
                          f"{err}") from err
    model = cls.load(path, device="cpu")
    observation = ObservationConfig()
    shape = tuple(model.observation_space.shape or ())
    if shape != (observation.size,):
        raise ValueError(f"{path}: the model takes observations of shape {shape}, the stack's observation has "
                         f"{observation.size} features (hierarchy.rl.env.DriveStackEnv's)")
    return Sb3Policy(model, observation, name=f"sb3:{spec}")
