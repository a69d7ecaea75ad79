"""Errors raised for bad scenario input and SUMO failures; each names the file or value."""

from collections.abc import Iterable
from dataclasses import fields


class ScenarioError(ValueError):
    """A scenario file, edge, route or demand value is invalid."""


class SumoStartError(RuntimeError):
    """SUMO could not be started (missing binary, bad configuration)."""


def reject_unknown_keys(keys: Iterable[str], cls: type, noun: str = "key", where: str = "",
                        error: type[Exception] = ValueError) -> None:
    """Raise ``error`` naming every key that is no field of the dataclass ``cls``: a typo must not pass silently."""
    known = sorted(f.name for f in fields(cls))
    unknown = sorted(set(keys) - set(known))
    if unknown:
        prefix = f"{where}: " if where else ""
        raise error(f"{prefix}unknown {noun}(s) {unknown}; known {noun}s: {known}")
