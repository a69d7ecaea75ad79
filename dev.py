#!/usr/bin/env python3
"""Set up the virtual environment (idempotent) and run the demo or the tests.

    python3 dev.py demo    # the highway demo with the best policy available, prints metrics
    python3 dev.py test    # the layering contract (lint-imports), then the test suite on both cores
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
STAMP = VENV / ".drivestack-installed"
DEMO = ["run", "--scenario", "highway", "--policy", "dqn", "--duration", "120", "--seed", "0",
        "--json", "runs/demo/metrics.json", "--record", "runs/demo/ego.csv"]


def _install_fingerprint() -> str:
    digest = hashlib.sha256()
    for name in ("pyproject.toml", "constraints.txt"):
        digest.update((ROOT / name).read_bytes())
    return digest.hexdigest()


def setup() -> None:
    """Create .venv and install the project with its test tools, unless already done for these files."""
    if not (BIN / "python").exists():
        print("creating .venv ...", flush=True)
        venv.create(VENV, with_pip=True)
    fingerprint = _install_fingerprint()
    if STAMP.exists() and STAMP.read_text() == fingerprint:
        return
    print("installing drivestack and its dependencies into .venv ...", flush=True)
    pip = [str(BIN / "python"), "-m", "pip", "install", "--disable-pip-version-check", "-q"]
    subprocess.run(pip + ["--upgrade", "pip"], check=True)
    subprocess.run(pip + ["-c", "constraints.txt", "-e", ".[test]"], check=True, cwd=ROOT)
    STAMP.write_text(fingerprint)


def main(argv: list[str]) -> int:
    if len(argv) < 1 or argv[0] not in ("demo", "test", "setup"):
        print(__doc__, file=sys.stderr)
        return 2
    setup()
    if argv[0] == "demo":
        return subprocess.run([str(BIN / "drivestack"), *DEMO, *argv[1:]], cwd=ROOT).returncode
    if argv[0] == "test":
        layering = subprocess.run([str(BIN / "lint-imports"), "--no-cache"], cwd=ROOT, capture_output=True, text=True)
        print(layering.stdout[layering.stdout.find("Contracts:"):].strip() or layering.stdout, flush=True)
        if layering.returncode != 0:
            print(layering.stdout + layering.stderr, file=sys.stderr)
            return layering.returncode
        workers = ["-n", "2", "--dist", "worksteal"] if not any(a.startswith("-n") for a in argv[1:]) else []
        # the slowest tests listed, so that the suite's time budget shows where it goes
        return subprocess.run([str(BIN / "python"), "-m", "pytest", *workers, "--durations=15", *argv[1:]],
                              cwd=ROOT).returncode
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
