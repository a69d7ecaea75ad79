"""Learned tactical policies in the Stack: any callable from the observation vector to an action index
(a Stable-Baselines3 model, a torch module, a plain function), masked by the run's supervisor."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from hierarchy.layers import Supervisor
from hierarchy.types import Maneuver, WorldModel
from planners.tactical.fsm import FsmPolicy
from planners.tactical.observation import ObservationConfig, observe

ACTIONS = [m.name for m in Maneuver]


def lanes_that_exist(world: WorldModel) -> np.ndarray:
    """The mask of a policy no supervisor is attached to: every maneuver whose target lane exists."""
    return np.array([world.lanes.has_lane(m.lane_offset) for m in Maneuver])


class ObservationPolicy:
    """Any callable from the observation vector to an action index, as a TacticalPolicy.

    The action is taken among those the supervisor allows (the Stack attaches the run's
    own supervisor; an illegal or unsafe index becomes the fallback FSM's choice); a
    non-finite observation is never passed on: the FSM decides and the event is counted
    in ``nan_observations``. Where the route needs a lane change within the FSM's window for
    mandatory changes, the FSM decides too (``route_to_fsm``): the shipped DQN learned on the
    highway, where the route never asks for one, and kept its lane into missed turns in the town.
    """

    def __init__(self, fn: Callable[[np.ndarray], int | np.ndarray] | None,
                 observation: ObservationConfig = ObservationConfig(), name: str = "observation-policy"):
        self._fn, self.observation, self.name = fn, observation, name
        self._allowed: Callable[[WorldModel], np.ndarray] = lanes_that_exist
        self._fallback = FsmPolicy()
        self.nan_observations = 0
        self.masked_actions = 0
        self.route_to_fsm = 0

    def attach_supervisor(self, supervisor: Supervisor) -> None:
        """Mask actions with ``supervisor.allowed`` (called by the Stack with the run's supervisor)."""
        self._allowed = supervisor.allowed

    def reset(self) -> None:
        self._fallback.reset()
        self.nan_observations = self.masked_actions = self.route_to_fsm = 0

    def replaced_choices(self) -> dict[str, int]:
        """How often this episode the fallback FSM chose instead: the action was masked (illegal or unsafe), or the
        observation was not finite, or the route needed a lane change."""
        return {"masked_to_fsm": self.masked_actions, "nan_guard": self.nan_observations,
                "route_to_fsm": self.route_to_fsm}

    def act(self, world: WorldModel) -> Maneuver:
        obs = observe(world, self.observation)
        if not np.all(np.isfinite(obs)):
            self.nan_observations += 1
            return self._fallback.act(world)
        if self._fallback.route_change_due(world):
            self.route_to_fsm += 1
            return self._fallback.act(world)
        allowed = self._allowed(world)
        action = self._choose(np.clip(obs, -1.0, 1.0), allowed)
        if not (0 <= action < len(Maneuver)) or not allowed[action]:
            self.masked_actions += 1
            return self._fallback.act(world)
        return Maneuver(action)

    def _choose(self, obs: np.ndarray, allowed: np.ndarray) -> int:
        """The wrapped callable's action (the mask is applied by ``act``)."""
        return int(np.asarray(self._fn(obs)).ravel()[0])
