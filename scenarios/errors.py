"""Errors raised for bad scenario input and SUMO failures; each names the file or value."""


class ScenarioError(ValueError):
    """A scenario file, edge, route or demand value is invalid."""


class SumoStartError(RuntimeError):
    """SUMO could not be started (missing binary, bad configuration)."""
