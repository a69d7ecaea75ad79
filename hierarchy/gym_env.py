"""Gymnasium environment: one step per tactical period, the lower layers ticking inside.

``reset(seed=...)`` starts a new SUMO episode whose every random source (traffic, SUMO,
sensor noise, density) follows from that seed; ``step(action)`` hands the maneuver to
the Stack as its tactical decision and runs the 0.1 s ticks of one tactical period. While
an approved lane change runs there is nothing to decide: the mask then allows only
keeping the lane and the action is ignored. Every step thus spans the same time, so
rewards and discounting mean the same at every step. A collision or leaving the road (a
missed exit) terminates; the episode's time limit truncates. The action mask of the
supervisor is in ``info["action_mask"]``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym
import numpy as np

from hierarchy.episode import EpisodeRunner, RunConfig
from hierarchy.observation import ObservationConfig, observe
from hierarchy.stack import StackConfig
from hierarchy.types import Maneuver, WorldModel
from scenarios.errors import reject_unknown_keys


@dataclass(frozen=True)
class RewardConfig:
    """Weights of the named reward terms; the sum is clipped to [-1, 1]."""

    speed: float = 0.6
    progress: float = 0.2
    collision: float = -1.0
    lane_change: float = -0.15
    oscillation: float = -0.2
    override: float = -0.05
    missed_exit: float = -1.0
    oscillation_window_s: float = 10.0

    @classmethod
    def from_mapping(cls, values: Mapping[str, float]) -> RewardConfig:
        """Weights from a mapping; a key that names no term is an error (a typo must not become zero)."""
        reject_unknown_keys(values, cls, noun="reward term")
        return cls(**values)


@dataclass(frozen=True)
class EnvConfig:
    scenario: str = "highway"
    episode_s: float = 60.0
    density_range: tuple[float, float] = (400.0, 1200.0)
    supervisor: bool = True
    tactical_period_s: float = 0.5
    controller: str = "osqp"
    perception: str = "tracker"
    warmup_s: float = 30.0
    observation: ObservationConfig = field(default_factory=ObservationConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)

    def __post_init__(self) -> None:
        low, high = self.density_range
        if not (0 <= low <= high and math.isfinite(high)):
            raise ValueError(f"EnvConfig.density_range must be 0 <= low <= high, got {self.density_range}")


class ExternalPolicy:
    """The tactical policy whose maneuver the environment's agent sets before each decision."""

    name = "agent"

    def __init__(self) -> None:
        self.maneuver = Maneuver.KEEP_LANE

    def act(self, world: WorldModel) -> Maneuver:
        return self.maneuver


class DriveStackEnv(gym.Env):
    """Lane-change decisions in SUMO traffic behind (or without) the safety supervisor."""

    metadata = {"render_modes": []}

    def __init__(self, config: EnvConfig | None = None, **overrides: Any):
        base = config or EnvConfig()
        if "reward" in overrides and isinstance(overrides["reward"], Mapping):
            overrides["reward"] = RewardConfig.from_mapping(overrides["reward"])
        reject_unknown_keys(overrides, EnvConfig, noun="environment option")
        self.config = replace(base, **overrides)
        size = self.config.observation.size
        self.observation_space = gym.spaces.Box(-1.0, 1.0, shape=(size,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(len(Maneuver))
        self._agent = ExternalPolicy()
        self._runner: EpisodeRunner | None = None
        self._last_change: tuple[float, int] | None = None

    # --- episode -----------------------------------------------------------------------------

    def _run_config(self, seed: int, density: float) -> RunConfig:
        c = self.config
        return RunConfig(scenario=c.scenario, seed=seed, duration_s=c.episode_s, density_veh_h_lane=density,
                         warmup_s=c.warmup_s, controller=c.controller, perception=c.perception,
                         supervisor="safety" if c.supervisor else "none",
                         stack=StackConfig(tactical_period_s=1e9))  # the environment sets the decision rate

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.close()
        options = options or {}
        episode_seed = int(self.np_random.integers(2 ** 31 - 1))
        low, high = options.get("density_range", self.config.density_range)
        density = float(options.get("density", self.np_random.uniform(low, high) if high > low else low))
        self._runner = EpisodeRunner(self._run_config(episode_seed, density), self._agent)
        world = self._runner.start()
        self._last_change = None
        return self._observe(world), self._info(world, {"density_veh_h_lane": density, "episode_seed": episode_seed})

    def step(self, action):
        if self._runner is None:
            raise RuntimeError("call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is outside the action space {self.action_space}")
        runner, c = self._runner, self.config.reward
        self._agent.maneuver = Maneuver(int(action))
        runner.stack.force_decision()
        start_goal = runner.world_model.route.distance_to_goal_m
        speeds, decision, aborted = [], None, False
        for _ in range(max(1, int(round(self.config.tactical_period_s / runner.dt)))):
            out = runner.tick()
            speeds.append(out.world.ego.speed_mps)
            decision = decision or out.decision
            aborted |= out.aborted
            if runner.done:
                break
        world = runner.world_model if not runner.done else out.world
        outcome = runner.outcome
        terms = {"speed": c.speed * float(np.mean(speeds)) / self.config.observation.speed_scale_mps}
        travelled = max(start_goal - world.route.distance_to_goal_m, 0.0) if not runner.done else sum(speeds) * 0.1
        terms["progress"] = c.progress * travelled / (self.config.observation.speed_scale_mps * 0.1 * len(speeds))
        if decision is not None and decision.approved is not Maneuver.KEEP_LANE:
            terms["lane_change"] = c.lane_change
            side = decision.approved.lane_offset
            if self._last_change is not None and self._last_change[1] == -side \
                    and world.t - self._last_change[0] < c.oscillation_window_s:
                terms["oscillation"] = c.oscillation
            self._last_change = (world.t, side)
        if decision is not None and decision.override_reason is not None:
            terms["override"] = c.override
        if outcome == "collision":
            terms["collision"] = c.collision
        if outcome == "off_road":
            terms["missed_exit"] = c.missed_exit
        reward = float(np.clip(sum(terms.values()), -1.0, 1.0))
        terminated = outcome in ("collision", "off_road", "goal")
        truncated = outcome == "time_limit"
        info = self._info(world, {"reward_terms": terms, "outcome": outcome, "decision": decision, "aborted": aborted})
        if runner.done:
            info["metrics"] = runner.result().metrics
        return self._observe(world), reward, terminated, truncated, info

    def close(self) -> None:
        if self._runner is not None:
            self._runner.close()
            self._runner = None

    # --- helpers -------------------------------------------------------------------------------

    def _observe(self, world: WorldModel) -> np.ndarray:
        return np.clip(observe(world, self.config.observation), -1.0, 1.0)

    def _info(self, world: WorldModel, extra: dict) -> dict:
        stack = self._runner.stack
        allowed = getattr(stack.supervisor, "allowed", None)
        if stack.changing_lanes:
            mask = np.array([m is Maneuver.KEEP_LANE for m in Maneuver])
        elif callable(allowed):
            mask = allowed(world)
        else:
            mask = np.array([world.lanes.has_lane(m.lane_offset) for m in Maneuver])
        return {"action_mask": np.asarray(mask, dtype=bool), **extra}

    def action_masks(self) -> np.ndarray:
        """The supervisor's mask of the pending decision (sb3-contrib's MaskablePPO convention)."""
        return self._info(self._runner.world_model, {})["action_mask"]
