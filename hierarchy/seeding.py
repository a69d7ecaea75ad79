"""One run seed fans out to every random source, each stream independent of the others."""

from __future__ import annotations

import zlib

import numpy as np

STREAMS = ("sumo", "traffic", "sensor", "exploration", "policy", "faults", "control_faults", "destination")


def derive_seed(run_seed: int, stream: str) -> int:
    """A 32-bit seed for one named stream of the run (stable across Python processes and versions)."""
    if stream not in STREAMS:
        raise ValueError(f"unknown random stream '{stream}': known streams are {', '.join(STREAMS)}")
    entropy = [int(run_seed) & 0xFFFFFFFF, zlib.crc32(stream.encode())]
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])
