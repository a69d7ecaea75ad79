"""Q-networks: an MLP with an optional dueling head (Wang et al. 2016)."""

from __future__ import annotations

import torch
from torch import nn


class QNetwork(nn.Module):
    """Q-values of every action for a batch of observations."""

    def __init__(self, observation_size: int, action_count: int, hidden: tuple[int, ...] = (256, 256),
                 dueling: bool = True):
        super().__init__()
        layers: list[nn.Module] = []
        width = observation_size
        for size in hidden:
            layers += [nn.Linear(width, size), nn.ReLU()]
            width = size
        self.body = nn.Sequential(*layers)
        self.dueling = dueling
        if dueling:
            self.value = nn.Linear(width, 1)
            self.advantage = nn.Linear(width, action_count)
        else:
            self.head = nn.Linear(width, action_count)

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        features = self.body(observations)
        if not self.dueling:
            return self.head(features)
        advantage = self.advantage(features)
        return self.value(features) + advantage - advantage.mean(dim=1, keepdim=True)
