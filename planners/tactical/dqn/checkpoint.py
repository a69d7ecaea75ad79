"""Checkpoints: the online network's weights (``NAME.pt``) and a JSON of everything needed to rebuild the policy
(``NAME.json``: observation spec, action set, normalisation, network shape, library version)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any

import torch

from planners.tactical.dqn.network import QNetwork
from planners.tactical.dqn.normalizer import RunningNormalizer

FORMAT_VERSION = 1


class CheckpointError(ValueError):
    """A checkpoint that is missing, corrupt, or does not fit the policy that loads it."""


def library_version() -> str:
    try:
        return metadata.version("drivestack")
    except metadata.PackageNotFoundError:
        return "unknown"


def _paths(path: str | Path) -> tuple[Path, Path]:
    path = Path(path)
    stem = path.with_suffix("") if path.suffix in (".pt", ".json") else path
    return stem.with_suffix(".pt"), stem.with_suffix(".json")


@dataclass(frozen=True)
class Checkpoint:
    network: QNetwork
    normalizer: RunningNormalizer
    meta: dict[str, Any]


def save_checkpoint(path: str | Path, network: QNetwork, normalizer: RunningNormalizer, observation: dict[str, Any],
                    actions: list[str], training: dict[str, Any]) -> Path:
    """Write both files (each whole or not at all); returns the weights path."""
    weights, meta_path = _paths(path)
    weights.parent.mkdir(parents=True, exist_ok=True)
    meta = {"format": FORMAT_VERSION, "library": library_version(), "observation": observation, "actions": actions,
            "network": network.architecture(), "normalizer": normalizer.state(),
            "training": training}
    tmp_weights, tmp_meta = weights.with_name(weights.name + ".tmp"), meta_path.with_name(meta_path.name + ".tmp")
    torch.save(network.state_dict(), tmp_weights)
    tmp_meta.write_text(json.dumps(meta, indent=2) + "\n")
    tmp_weights.replace(weights)
    tmp_meta.replace(meta_path)
    return weights


def load_checkpoint(path: str | Path) -> Checkpoint:
    """Rebuild the network from the JSON and load the weights; every problem is a CheckpointError naming the file."""
    weights, meta_path = _paths(path)
    for p in (weights, meta_path):
        if not p.is_file():
            raise CheckpointError(f"checkpoint file not found: {p}")
    try:
        meta = json.loads(meta_path.read_text())
        observation, actions, net = meta["observation"], meta["actions"], meta["network"]
        size = int(observation["size"])
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
        raise CheckpointError(f"checkpoint description {meta_path} is corrupt: {err!r}") from err
    if meta.get("format") != FORMAT_VERSION:
        raise CheckpointError(f"checkpoint {meta_path} has format {meta.get('format')}, this library reads "
                              f"{FORMAT_VERSION}")
    try:  # checkpoints written before the scan network name only hidden and dueling
        network = QNetwork(size, len(actions), tuple(net["hidden"]), bool(net["dueling"]),
                           tuple(net["scan"]) if net.get("scan") else None, int(net.get("scan_channels", 16)))
    except (KeyError, TypeError, ValueError) as err:
        raise CheckpointError(f"checkpoint description {meta_path}: network {net} cannot be built: {err}") from err
    try:
        state = torch.load(weights, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - torch raises many kinds for a damaged file
        raise CheckpointError(f"weights file {weights} is corrupt or not a torch state dict: {err}") from err
    expected = network.state_dict()
    if set(state) != set(expected):
        raise CheckpointError(f"weights file {weights} has layers {sorted(state)}, the network described in "
                              f"{meta_path.name} has {sorted(expected)}")
    for name, tensor in expected.items():
        if tuple(state[name].shape) != tuple(tensor.shape):
            raise CheckpointError(f"weights file {weights}: layer {name} has shape {tuple(state[name].shape)}, the "
                                  f"network described in {meta_path.name} needs {tuple(tensor.shape)}")
    network.load_state_dict(state)
    network.eval()
    normalizer = RunningNormalizer.from_state(meta["normalizer"])
    if len(normalizer.mean) != size:
        raise CheckpointError(f"checkpoint {meta_path}: normaliser has {len(normalizer.mean)} entries, "
                              f"observation has {size}")
    return Checkpoint(network, normalizer, meta)
