"""Q-networks: an MLP with an optional dueling head (Wang et al. 2016), optionally reading a scan with a 1D CNN."""

from __future__ import annotations

from typing import Any

import torch
from torch import nn


class QNetwork(nn.Module):
    """Q-values of every action for a batch of observations.

    ``scan``: (start, sectors) of a scan in the observation (``sectors`` ranges, then ``sectors`` closing speeds, the
    sectors round the ego): two circular 1D convolutions read it, and their features join the rest of the
    observation in the MLP.
    """

    def __init__(self, observation_size: int, action_count: int, hidden: tuple[int, ...] = (256, 256),
                 dueling: bool = True, scan: tuple[int, int] | None = None, scan_channels: int = 16):
        super().__init__()
        self.hidden, self.dueling, self.scan, self.scan_channels = tuple(hidden), dueling, scan, scan_channels
        width = observation_size
        if scan is not None:
            start, sectors = scan
            if start < 0 or start + 2 * sectors > observation_size or sectors < 2:
                raise ValueError(f"scan {scan} does not fit an observation of {observation_size}")
            self.scan_net = nn.Sequential(
                nn.Conv1d(2, scan_channels, 3, padding=1, padding_mode="circular"), nn.ReLU(),
                nn.Conv1d(scan_channels, scan_channels, 3, padding=1, padding_mode="circular"), nn.ReLU(),
                nn.MaxPool1d(2))
            width = observation_size - 2 * sectors + scan_channels * (sectors // 2)
        layers: list[nn.Module] = []
        for size in hidden:
            layers += [nn.Linear(width, size), nn.ReLU()]
            width = size
        self.body = nn.Sequential(*layers)
        if dueling:
            self.value = nn.Linear(width, 1)
            self.advantage = nn.Linear(width, action_count)
        else:
            self.head = nn.Linear(width, action_count)

    def architecture(self) -> dict[str, Any]:
        """What rebuilds this network beside its sizes (``QNetwork(size, actions, **architecture)``)."""
        return {"hidden": list(self.hidden), "dueling": self.dueling,
                "scan": None if self.scan is None else list(self.scan), "scan_channels": self.scan_channels}

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        if self.scan is not None:
            start, sectors = self.scan
            end = start + 2 * sectors
            scan = observations[:, start:end].reshape(-1, 2, sectors)
            observations = torch.cat([self.scan_net(scan).flatten(1), observations[:, :start], observations[:, end:]],
                                     dim=1)
        features = self.body(observations)
        if not self.dueling:
            return self.head(features)
        advantage = self.advantage(features)
        return self.value(features) + advantage - advantage.mean(dim=1, keepdim=True)
