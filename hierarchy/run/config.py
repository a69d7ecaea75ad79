"""The run configuration: everything one episode needs, frozen and validated, with working defaults."""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from controllers.brake_steer import BrakeSteerConfig
from controllers.mpc_common import MpcConfig
from controllers.vehicle import VehicleParams
from hierarchy.faults import FAULT_KINDS, SENSOR_FAULT_KINDS, Fault
from hierarchy.policies import SPEC_FORMS
from hierarchy.stack import StackConfig
from hierarchy.supervisor import SupervisorConfig
from hierarchy.validation import is_finite_number, reject_unknown_keys
from perception.pipeline import PerceptionConfig
from planners.trajectory.planner import TrajectoryConfig
from scenarios.scenario import Scenario, check_density
from scenarios.world import WorldConfig, check_seed

MPC_CONTROLLERS = ("osqp", "casadi-ipopt", "casadi-rti")
CONTROLLERS = (*MPC_CONTROLLERS, "pure-pursuit")
PERCEPTIONS = ("tracker", "oracle")
SUPERVISORS = ("safety", "none")


@dataclass(frozen=True)
class RunConfig:
    """Everything one episode needs; the defaults drive the highway with the keep-lane policy."""

    scenario: str | os.PathLike | Scenario = "highway"  # a built-in name, a .toml / .sumocfg path, or a Scenario
    policy: str | Any = "keep-lane"  # a spec of hierarchy.policies.SPEC_FORMS: a name, or a policy object / function
    seed: int = 0
    duration_s: float | None = None
    density_veh_h_lane: float | None = None
    warmup_s: float | None = None
    perception: str = "tracker"
    sensing: PerceptionConfig = field(default_factory=PerceptionConfig)
    perception_diagnostics: bool = True  # the tracks against ground truth each tick (NEES, errors; evaluation only)
    faults: tuple[Fault, ...] = ()  # sensor, solver and actuator faults, times from the episode's start
    random_faults: bool = False  # and one fault drawn from the run seed,
    random_fault_kinds: tuple[str, ...] = SENSOR_FAULT_KINDS  # of these kinds
    world: WorldConfig = field(default_factory=WorldConfig)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    stack: StackConfig = field(default_factory=StackConfig)
    planner: TrajectoryConfig = field(default_factory=TrajectoryConfig)
    controller: str | Any = "osqp"  # a name of CONTROLLERS, module:attribute of the user's, or a controller object
    supervisor: str = "safety"
    safety: SupervisorConfig = field(default_factory=SupervisorConfig)
    mpc: MpcConfig = field(default_factory=MpcConfig)
    brake_steer: BrakeSteerConfig | None = field(default_factory=BrakeSteerConfig)  # None: stuck steering, brakes only

    def __post_init__(self) -> None:
        if isinstance(self.scenario, os.PathLike):
            object.__setattr__(self, "scenario", os.fspath(self.scenario))
        if not isinstance(self.scenario, (str, Scenario)):
            raise ValueError(f"RunConfig.scenario must be a name, a path or a Scenario, got {self.scenario!r}")
        if not isinstance(self.policy, str) and not (hasattr(self.policy, "act") or callable(self.policy)):
            raise ValueError(f"RunConfig.policy must be a policy spec ({SPEC_FORMS}), got {self.policy!r}")
        if not all(isinstance(f, Fault) for f in self.faults):
            raise ValueError(f"RunConfig.faults must be hierarchy.faults.Fault objects, got {self.faults!r}")
        check_seed(self.seed)
        if isinstance(self.controller, str) and self.controller not in CONTROLLERS and ":" not in self.controller:
            raise ValueError(f"unknown controller '{self.controller}': available: {', '.join(CONTROLLERS)}, or "
                             f"module:attribute of your own")
        if not isinstance(self.controller, str) and not callable(getattr(self.controller, "control", None)):
            raise ValueError(f"RunConfig.controller must be a controller name, a module:attribute spec or an object "
                             f"with control(ego, trajectory), got {self.controller!r}")
        if not self.random_fault_kinds or set(self.random_fault_kinds) - set(FAULT_KINDS):
            raise ValueError(f"RunConfig.random_fault_kinds must be some of {', '.join(FAULT_KINDS)}, "
                             f"got {self.random_fault_kinds!r}")
        if self.controller not in MPC_CONTROLLERS and any(f.kind == "solver" for f in self.faults):
            raise ValueError(f"a 'solver' fault needs an MPC controller ({', '.join(MPC_CONTROLLERS)}), not "
                             f"{self.controller!r}")
        if self.supervisor not in SUPERVISORS:
            raise ValueError(f"unknown supervisor '{self.supervisor}': available: {', '.join(SUPERVISORS)}")
        if self.perception not in PERCEPTIONS:
            raise ValueError(f"unknown perception '{self.perception}': available: {', '.join(PERCEPTIONS)}")
        if self.duration_s is not None and not is_finite_number(self.duration_s):
            raise ValueError(f"duration must be a finite number of seconds > 0, got {self.duration_s!r}")
        if self.density_veh_h_lane is not None:
            check_density(self.density_veh_h_lane)

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any]) -> RunConfig:
        """Build from a flat mapping (a parsed TOML/YAML file); unknown keys are an error."""
        reject_unknown_keys(values, cls, noun="RunConfig key")
        return cls(**values)
