"""Checks shared by the frozen configuration dataclasses of every package: unknown keys, finite positive numbers;
and ``module:attribute`` specs of the layers users plug in."""

from __future__ import annotations

import importlib
import inspect
import math
from collections.abc import Callable, Iterable
from dataclasses import fields
from typing import Any


def reject_unknown_keys(keys: Iterable[str], cls: type, noun: str = "key", where: str = "",
                        error: type[Exception] = ValueError) -> None:
    """Raise ``error`` naming every key that is no field of the dataclass ``cls``: a typo must not pass silently."""
    known = sorted(f.name for f in fields(cls))
    unknown = sorted(set(keys) - set(known))
    if unknown:
        prefix = f"{where}: " if where else ""
        raise error(f"{prefix}unknown {noun}(s) {unknown}; known {noun}s: {known}")


def is_finite_number(value: object, minimum: float = 0.0, strict: bool = True) -> bool:
    """Whether ``value`` is a real, finite number above ``minimum`` (or at least it, when not ``strict``)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return False
    return value > minimum if strict else value >= minimum


def require_finite(config: object, names: Iterable[str] | None = None, minimum: float = 0.0, strict: bool = True,
                   error: type[Exception] = ValueError, where: str | None = None) -> None:
    """Raise ``error`` naming the first field of ``config`` (all fields by default) that is not a finite number
    above ``minimum`` (at least ``minimum`` when not ``strict``); ``where`` replaces the class name in the message."""
    for name in names if names is not None else (f.name for f in fields(config)):
        value = getattr(config, name)
        if not is_finite_number(value, minimum, strict):
            field = f"{where}: {name}" if where else f"{type(config).__name__}.{name}"
            raise error(f"{field} must be a finite number {'>' if strict else '>='} {minimum:g}, got {value!r}")


class SpecError(ValueError):
    """A spec of a pluggable layer that names nothing usable: unknown name, failing import, wrong kind of object."""


def import_attribute(spec: str, what: str) -> Any:
    """The object a ``module:attribute`` spec names (the attribute may be dotted); ``what`` names the spec in errors
    ("policy 'x'", "controller 'x'")."""
    module_name, _, attribute = spec.partition(":")
    try:
        module = importlib.import_module(module_name)
    except Exception as err:  # noqa: BLE001 - an import can raise anything; say which spec it was
        raise SpecError(f"{what}: cannot import module '{module_name}': {type(err).__name__}: {err}") from err
    target: Any = module
    for part in attribute.split("."):
        if not hasattr(target, part):
            raise SpecError(f"{what}: module '{module_name}' has no attribute '{attribute}'")
        target = getattr(target, part)
    return target


def build_with(factory: Callable, args: tuple, what: str, error: type[SpecError] = SpecError, **offered: Any) -> Any:
    """``factory(*args)``, given those of the ``offered`` keyword arguments its signature takes (a run seed, the
    vehicle's parameters); whatever else it raises comes back as ``error`` naming ``what``."""
    try:
        accepted = inspect.signature(factory).parameters
    except (TypeError, ValueError):  # a builtin without a signature
        accepted = {}
    try:
        return factory(*args, **{name: value for name, value in offered.items() if name in accepted})
    except SpecError:
        raise
    except Exception as err:  # noqa: BLE001 - a user's factory can raise anything; say which spec it was
        raise error(f"{what}: building it failed: {type(err).__name__}: {err}") from err
