"""The DQN learner: targets, loss, optimisation, exploration (Mnih et al. 2015; van Hasselt et al. 2016).

Targets (``DQNConfig.target``):
- ``double`` (default): the online network picks the next action, the target network values it;
- ``q_learning``: the target network's own maximum;
- ``expected_sarsa``: the expectation of the target network's values under the epsilon-greedy policy;
- ``sarsa``: the value of a next action drawn from that epsilon-greedy policy.
Invalid next actions (the supervisor's mask at the next state) never enter a maximum or
an expectation. Loss: Huber, weighted by the replay's importance weights; Adam with
gradient-norm clipping; hard or soft (Polyak) target updates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F

from planners.tactical.dqn.network import QNetwork
from planners.tactical.exploration import ExplorationSchedule, choose_actions

TARGETS = ("double", "q_learning", "expected_sarsa", "sarsa")


@dataclass(frozen=True)
class DQNConfig:
    hidden: tuple[int, ...] = (256, 256)
    dueling: bool = True
    gamma: float = 0.98
    n_step: int = 3
    learning_rate: float = 5e-4
    batch_size: int = 128
    buffer_size: int = 100_000
    learning_starts: int = 1_000
    gradient_steps_per_env_step: float = 1.0
    target: str = "double"
    target_update: str = "soft"
    tau: float = 0.01
    target_update_interval: int = 1_000
    max_grad_norm: float = 10.0
    huber_delta: float = 1.0
    prioritized: bool = True
    priority_alpha: float = 0.6
    priority_beta_start: float = 0.4
    exploration: ExplorationSchedule = ExplorationSchedule(decay_steps=20_000)
    scan_cnn: bool = False  # read the observation's 'lidar' scan with a 1D CNN (QNetwork's scan)

    def __post_init__(self) -> None:
        if self.target not in TARGETS:
            raise ValueError(f"DQNConfig.target must be one of {TARGETS}, got {self.target!r}")
        if self.target_update not in ("soft", "hard"):
            raise ValueError(f"DQNConfig.target_update must be soft or hard, got {self.target_update!r}")
        if not (0 < self.gamma <= 1 and 0 < self.tau <= 1 and self.batch_size > 0 and self.n_step >= 1):
            raise ValueError(f"bad DQNConfig {self}")


def masked(values: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    return values.masked_fill(~mask, -torch.inf)


def epsilon_greedy_probabilities(q: torch.Tensor, mask: torch.Tensor, epsilon: float) -> torch.Tensor:
    """Probabilities of each action under epsilon-greedy restricted to the allowed actions."""
    allowed = mask.float()
    greedy = F.one_hot(masked(q, mask).argmax(dim=1), q.shape[1]).float()
    return (1 - epsilon) * greedy + epsilon * allowed / allowed.sum(dim=1, keepdim=True)


def td_targets(rewards: torch.Tensor, discounts: torch.Tensor, next_q_online: torch.Tensor,
               next_q_target: torch.Tensor, next_masks: torch.Tensor, kind: str, epsilon: float = 0.0,
               generator: torch.Generator | None = None) -> torch.Tensor:
    """n-step TD targets y = R + discount * bootstrap; discount is 0 for terminal transitions."""
    if kind == "double":
        best = masked(next_q_online, next_masks).argmax(dim=1, keepdim=True)
        bootstrap = next_q_target.gather(1, best).squeeze(1)
    elif kind == "q_learning":
        bootstrap = masked(next_q_target, next_masks).max(dim=1).values
    else:
        probabilities = epsilon_greedy_probabilities(next_q_online, next_masks, epsilon)
        if kind == "expected_sarsa":
            bootstrap = (probabilities * next_q_target.masked_fill(~next_masks, 0.0)).sum(dim=1)
        else:
            drawn = torch.multinomial(probabilities, 1, generator=generator)
            bootstrap = next_q_target.gather(1, drawn).squeeze(1)
    return rewards + discounts * bootstrap


class DQNLearner:
    """Online and target networks, the optimiser and action selection."""

    def __init__(self, observation_size: int, action_count: int, config: DQNConfig = DQNConfig(), seed: int = 0,
                 scan: tuple[int, int] | None = None):
        """``scan``: where the observation's scan lies (start, sectors), for ``config.scan_cnn``."""
        if config.scan_cnn and scan is None:
            raise ValueError("DQNConfig.scan_cnn needs an observation with the 'lidar' feature")
        self.config = config
        torch.manual_seed(seed)
        self.generator = torch.Generator().manual_seed(seed)
        self.rng = np.random.default_rng(seed)
        scan = scan if config.scan_cnn else None
        self.online = QNetwork(observation_size, action_count, config.hidden, config.dueling, scan)
        self.target = QNetwork(observation_size, action_count, config.hidden, config.dueling, scan)
        self.target.load_state_dict(self.online.state_dict())
        self.optimizer = torch.optim.Adam(self.online.parameters(), lr=config.learning_rate)
        self.updates = 0
        self.action_count = action_count

    def act(self, observations: np.ndarray, masks: np.ndarray, step: int, greedy: bool = False) -> np.ndarray:
        """Actions for a batch: masked argmax, or epsilon-greedy / Boltzmann exploration among allowed actions."""
        masks = np.asarray(masks, dtype=bool)
        with torch.no_grad():
            q = self.online(torch.as_tensor(observations, dtype=torch.float32))
        q = masked(q, torch.as_tensor(masks)).numpy()
        return choose_actions(q, masks, self.config.exploration, step, self.rng, greedy)

    def update(self, batch: dict[str, np.ndarray], weights: np.ndarray, epsilon: float = 0.0) -> tuple[float, np.ndarray]:
        """One gradient step; returns the loss and the TD errors (for priorities)."""
        c = self.config
        obs = torch.as_tensor(batch["observations"])
        next_obs = torch.as_tensor(batch["next_observations"])
        actions = torch.as_tensor(batch["actions"]).unsqueeze(1)
        with torch.no_grad():
            y = td_targets(torch.as_tensor(batch["rewards"]), torch.as_tensor(batch["discounts"]),
                           self.online(next_obs), self.target(next_obs), torch.as_tensor(batch["next_masks"]),
                           c.target, epsilon, self.generator)
        q = self.online(obs).gather(1, actions).squeeze(1)
        td = y - q
        loss = (torch.as_tensor(weights) * F.huber_loss(q, y, reduction="none", delta=c.huber_delta)).mean()
        self.optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.online.parameters(), c.max_grad_norm)
        self.optimizer.step()
        self.updates += 1
        self._update_target()
        return float(loss.detach()), td.detach().numpy()

    def _update_target(self) -> None:
        c = self.config
        if c.target_update == "hard":
            if self.updates % c.target_update_interval == 0:
                self.target.load_state_dict(self.online.state_dict())
            return
        with torch.no_grad():
            for target, online in zip(self.target.parameters(), self.online.parameters()):
                target.mul_(1 - c.tau).add_(online, alpha=c.tau)
