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

from hierarchy.faults import SENSOR_FAULT_KINDS, Fault
from hierarchy.rl.reward import RewardConfig, StepEvents, reward_terms, total_reward
from hierarchy.run.config import RunConfig
from hierarchy.run.episode import EpisodeRunner
from hierarchy.run.replay import frame_of, lane_outlines, render_rgb
from hierarchy.stack import StackConfig, TickOutput
from hierarchy.supervisor import SupervisorConfig
from hierarchy.types import Decision, Maneuver, WorldModel
from hierarchy.validation import reject_unknown_keys
from planners.tactical.observation import ObservationConfig, observe


@dataclass(frozen=True)
class EnvConfig:
    scenario: str = "highway"
    episode_s: float = 60.0
    density_range: tuple[float, float] = (400.0, 1200.0)
    supervisor: bool = True
    keep_right: bool = False  # keep-right rules enforced by the supervisor (hierarchy/supervisor.py)
    tactical_period_s: float = 0.5
    controller: str = "osqp"
    perception: str = "tracker"
    perception_diagnostics: bool = False  # the tracks against ground truth (NEES in the last step's metrics): slower
    warmup_s: float = 30.0
    observation: ObservationConfig = field(default_factory=ObservationConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    faults: tuple[Fault, ...] = ()  # sensor, solver and actuator faults of every episode, times from its start
    random_faults: bool = False  # one fault per episode drawn from its seed,
    random_fault_kinds: tuple[str, ...] = SENSOR_FAULT_KINDS  # of these kinds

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

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None, **overrides: Any):
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode {render_mode!r}: available: {', '.join(self.metadata['render_modes'])}")
        self.render_mode = render_mode
        self._lanes: list | None = None  # the net's lanes, drawn once per net
        self._last_tick: TickOutput | None = None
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
                         perception_diagnostics=c.perception_diagnostics,
                         supervisor="safety" if c.supervisor else "none",
                         safety=SupervisorConfig(keep_right=c.keep_right), faults=c.faults,
                         random_faults=c.random_faults, random_fault_kinds=c.random_fault_kinds,
                         stack=StackConfig(tactical_period_s=1e9))  # the environment sets the decision rate

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.close()
        options = options or {}
        unknown = sorted(set(options) - {"density", "density_range"})
        if unknown:
            raise ValueError(f"unknown reset option(s) {unknown}; known options: ['density', 'density_range']")
        episode_seed = int(self.np_random.integers(2 ** 31 - 1))
        low, high = options.get("density_range", self.config.density_range)
        density = float(options.get("density", self.np_random.uniform(low, high) if high > low else low))
        self._runner = EpisodeRunner(self._run_config(episode_seed, density), self._agent)
        self._last_tick = None
        world = self._runner.start()
        self._last_change = None
        return self._observe(world), self._info(world, {"density_veh_h_lane": density, "episode_seed": episode_seed})

    def step(self, action):
        """One tactical decision: simulate its period, observe, reward terms, terminated / truncated, info."""
        if self._runner is None:
            raise RuntimeError("call reset() before step()")
        if self._runner.done:
            raise RuntimeError(f"the episode ended ({self._runner.outcome}): call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is outside the action space {self.action_space}")
        runner = self._runner
        start_goal_m = runner.world_model.route.distance_to_goal_m
        ticks = self._simulate(Maneuver(int(action)))
        self._last_tick = ticks[-1]
        world = ticks[-1].world if runner.done else runner.world_model
        decision = next((out.decision for out in ticks if out.decision is not None), None)
        terms = reward_terms(self._events(ticks, decision, world, start_goal_m), self.config.reward,
                             self.config.observation.speed_scale_mps)
        outcome = runner.outcome
        terminated = outcome in ("collision", "off_road", "goal", "wrong_exit")
        truncated = outcome == "time_limit"
        info = self._info(world, {"reward_terms": terms, "outcome": outcome, "decision": decision,
                                  "aborted": any(out.aborted for out in ticks)})
        if runner.done:
            info["metrics"] = runner.result().metrics
        return self._observe(world), total_reward(terms), terminated, truncated, info

    def _simulate(self, maneuver: Maneuver) -> list[TickOutput]:
        """Hand ``maneuver`` to the Stack as its decision and run the ticks of one tactical period."""
        runner = self._runner
        self._agent.maneuver = maneuver
        runner.stack.force_decision()
        ticks = []
        for _ in range(max(1, int(round(self.config.tactical_period_s / runner.dt)))):
            ticks.append(runner.tick())
            if runner.done:
                break
        return ticks

    def _events(self, ticks: list[TickOutput], decision: Decision | None, world: WorldModel,
                start_goal_m: float) -> StepEvents:
        """What the reward needs of the step just simulated; remembers the side of an approved lane change."""
        speeds = tuple(out.world.ego.speed_mps for out in ticks)
        dt = self._runner.dt
        if self._runner.done:
            travelled = sum(speeds) * dt
        else:
            travelled = max(start_goal_m - world.route.distance_to_goal_m, 0.0)
        changed = decision is not None and decision.approved is not Maneuver.KEEP_LANE
        oscillation = False
        if changed:
            side = decision.approved.lane_offset
            last = self._last_change
            oscillation = last is not None and last[1] == -side and \
                world.t - last[0] < self.config.reward.oscillation_window_s
            self._last_change = (world.t, side)
        return StepEvents(speeds, travelled, dt, changed, oscillation,
                          decision is not None and decision.override_reason is not None, self._runner.outcome)

    def render(self) -> np.ndarray | None:
        """With ``render_mode="rgb_array"``: the bird's-eye view of now (``hierarchy.run.replay``) as RGB."""
        if self.render_mode is None:
            return None
        runner = self._runner
        if runner is None:
            raise RuntimeError("call reset() before render()")
        world = self._last_tick.world if runner.done else runner.world_model
        if self._lanes is None:
            self._lanes = lane_outlines(runner.road)
        return render_rgb(frame_of(world, runner.ground_truth, self._last_tick), self._lanes)

    def close(self) -> None:
        if self._runner is not None:
            self._runner.close()
            self._runner = None

    # --- helpers -------------------------------------------------------------------------------

    def _observe(self, world: WorldModel) -> np.ndarray:
        return np.clip(observe(world, self.config.observation), -1.0, 1.0)

    def _info(self, world: WorldModel, extra: dict) -> dict:
        stack = self._runner.stack
        if stack.changing_lanes:
            mask = np.array([m is Maneuver.KEEP_LANE for m in Maneuver])
        else:
            mask = stack.supervisor.allowed(world)
        return {"action_mask": np.asarray(mask, dtype=bool), **extra}

    def action_masks(self) -> np.ndarray:
        """The supervisor's mask of the pending decision (sb3-contrib's MaskablePPO convention)."""
        return self._info(self._runner.world_model, {})["action_mask"]
