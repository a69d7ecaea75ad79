"""Locating the SUMO binaries that the eclipse-sumo package ships."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from scenarios.errors import SumoStartError


def sumo_home() -> Path:
    """SUMO_HOME of the eclipse-sumo wheel (or the environment's SUMO_HOME)."""
    try:
        import sumo

        return Path(sumo.SUMO_HOME)
    except ImportError:
        home = os.environ.get("SUMO_HOME")
        if not home:
            raise SumoStartError("SUMO is not installed: pip install eclipse-sumo (or set SUMO_HOME)") from None
        return Path(home)


def sumo_binary(name: str) -> Path:
    """Full path of a SUMO binary such as 'sumo', 'sumo-gui' or 'netconvert'; an explicit path is checked."""
    if os.sep in name:
        path = Path(name)
        if not (path.is_file() and os.access(path, os.X_OK)):
            raise SumoStartError(f"SUMO binary {path} does not exist or is not executable")
        return path
    candidate = sumo_home() / "bin" / name
    if candidate.is_file():
        return candidate
    found = shutil.which(name)
    if found is None:
        raise SumoStartError(f"SUMO binary '{name}' not found in {sumo_home() / 'bin'} nor on PATH")
    return Path(found)
