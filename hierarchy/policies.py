"""Tactical policies shipped with the stack and the registry that resolves a policy spec."""

from __future__ import annotations

import inspect
from collections.abc import Callable
from importlib.metadata import entry_points
from typing import Any

import numpy as np

from hierarchy.layers import TacticalPolicy
from hierarchy.seeding import derive_seed
from hierarchy.types import Maneuver, WorldModel
from hierarchy.validation import SpecError, build_with, import_attribute


class KeepLanePolicy:
    """Never changes lanes: the simplest baseline."""

    name = "keep-lane"

    def act(self, world: WorldModel) -> Maneuver:
        return Maneuver.KEEP_LANE


class CallablePolicy:
    """Adapts a plain function from WorldModel to Maneuver (or its int) into a TacticalPolicy."""

    def __init__(self, fn: Callable[[WorldModel], Maneuver | int], name: str | None = None):
        self._fn = fn
        self.name = name or getattr(fn, "__name__", "callable")

    def act(self, world: WorldModel) -> Maneuver:
        value = self._fn(world)
        valid = not isinstance(value, bool) and isinstance(value, (int, np.integer)) and 0 <= value < len(Maneuver)
        return Maneuver(value) if valid else value  # the Stack names the policy that returned something else


class RandomPolicy:
    """Uniformly random maneuvers, seeded: what a supervisor must keep safe."""

    name = "random"

    def __init__(self, seed: int = 0):
        self._seed = seed
        self.reset()

    def reset(self) -> None:
        self._rng = np.random.default_rng(self._seed)

    def act(self, world: WorldModel) -> Maneuver:
        return Maneuver(int(self._rng.integers(len(Maneuver))))


class SumoReferenceDriver:
    """The yardstick: SUMO's own models (Krauss, LC2013, its junction logic) drive the ego on the same route and
    traffic, with ground truth. Only episodes can run it (``run``, ``eval``); it makes no tactical choices."""

    name = "sumo"

    def act(self, world: WorldModel) -> Maneuver:
        raise TypeError("the 'sumo' reference driver drives inside SUMO; run it through run/eval episodes, "
                        "not as a tactical policy of the Stack or the Gymnasium environment")


BUILT_IN_POLICIES = ("keep-lane", "fsm", "random", "dqn", "sumo")
ENTRY_POINT_GROUP = "drivestack.policies"  # installable packages add names here: NAME = "module:factory"
SPEC_FORMS = ("a registered name, NAME:ARGUMENT (dqn:PATH, sb3:PATH, tabular:PATH), module:attribute, a policy object "
              "or a function")
PolicySpec = str | TacticalPolicy | Callable


class PolicySpecError(SpecError):
    """A policy spec that names no policy: unknown name, failing import, or something that is not a policy."""


def policy_label(spec: PolicySpec) -> str:
    """The name a policy goes by in reports: the spec string itself, else the object's ``name`` or its type's."""
    if isinstance(spec, str):
        return spec
    return str(getattr(spec, "name", None) or getattr(spec, "__name__", None) or type(spec).__name__)


def registered_policies() -> dict[str, Any]:
    """The entry points of installed policy packages (and this one's own ``sb3``), by name."""
    return {ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)}


def resolve_policy(spec: PolicySpec, seed: int = 0) -> TacticalPolicy:
    """A policy from a spec (``SPEC_FORMS``); ``seed`` seeds random ones (and factories that take a ``seed``)."""
    if isinstance(spec, str):
        return _policy_from_string(spec.strip(), seed)
    return _policy_from_object(spec, repr(spec), seed)


def _policy_from_string(spec: str, seed: int) -> TacticalPolicy:
    if spec == "keep-lane":
        return KeepLanePolicy()
    if spec == "fsm":
        from planners.tactical.fsm import FsmPolicy

        return FsmPolicy()
    if spec == "random":
        return RandomPolicy(derive_seed(seed, "policy"))
    if spec == "sumo":
        return SumoReferenceDriver()
    name, colon, argument = spec.partition(":")
    if name == "dqn":
        from planners.tactical.dqn.policy import SHIPPED_WEIGHTS, DQNPolicy

        return DQNPolicy(argument or SHIPPED_WEIGHTS)
    if name == "tabular" and argument:
        from planners.tactical.tabular import TabularPolicy

        return TabularPolicy(argument)
    plugins = registered_policies()
    if name in plugins:
        try:
            factory = plugins[name].load()
        except Exception as err:  # noqa: BLE001 - whatever the plugin's import raises, name the plugin
            raise PolicySpecError(f"policy '{spec}': the entry point {plugins[name].value} did not load: "
                                  f"{type(err).__name__}: {err}") from err
        where = f"policy '{spec}' ({plugins[name].value})"
        if not colon and hasattr(factory, "act") and not isinstance(factory, type):
            return factory
        if not colon and _required_parameters(factory):
            raise PolicySpecError(f"{where} needs an argument: {name}:ARGUMENT")
        return _policy_from_object(_call(factory, (argument,) if colon else (), where, seed), where, seed)
    if colon and argument:
        return _policy_from_object(import_attribute(spec, f"policy '{spec}'"), f"policy '{spec}'", seed)
    known = ", ".join([*BUILT_IN_POLICIES, *sorted(plugins)])
    raise PolicySpecError(f"unknown policy '{spec}': registered policies are {known}; or give {SPEC_FORMS}")


def _call(factory: Callable, args: tuple, where: str, seed: int) -> Any:
    """``factory(*args)``, with ``seed=`` when it takes one (so a plugin's randomness follows the run seed)."""
    return build_with(factory, args, where, PolicySpecError, seed=derive_seed(seed, "policy"))


def _required_parameters(fn: Callable) -> int | None:
    try:
        parameters = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return None
    return sum(1 for p in parameters if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD))


def _policy_from_object(target: Any, where: str, seed: int) -> TacticalPolicy:
    """A policy object as it is; a class or a factory of no arguments called; a function of one argument (the
    world model) wrapped as a policy."""
    if isinstance(target, type) or (callable(target) and not hasattr(target, "act")
                                    and _required_parameters(target) == 0):
        target = _call(target, (), where, seed)
    if hasattr(target, "act") and callable(target.act):
        return target
    if callable(target) and _required_parameters(target) == 1:
        return CallablePolicy(target)
    raise PolicySpecError(f"{where} is not a policy: give an object with act(world) -> Maneuver, a class or a factory "
                          f"of no arguments that makes one, or a function of the world model; got {target!r}")
