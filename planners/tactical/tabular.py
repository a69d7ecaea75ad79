"""Tabular Q-learning on a discretised observation: the seed documents' Q-table, as a learner beside the DQN.

A state is the tuple of bins that a few elements of the observation vector
(``planners.tactical.observation``) fall into: the ego's speed, which neighbour lanes exist,
the gap ahead in each lane, whether the car ahead is closing in, the lane offset the route
requires. The table holds one Q-value per state and action, learnt by one-step Q-learning
(a time-limit truncation bootstraps, a termination does not) with a constant step size;
actions are chosen among those the supervisor allows. Saved as ``.npz`` with its bins and
the observation's element names, and driven as the policy ``tabular:PATH``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from planners.tactical.exploration import ExplorationSchedule, choose_actions
from planners.tactical.learned import ACTIONS, ObservationPolicy
from planners.tactical.observation import ObservationConfig

# (observation element, bin edges): speed (/33.3 m/s), left and right lane exist, gap ahead on the left, in the
# lane and on the right (/150 m), the car ahead closing in faster than 1 m/s, the route's required lane offset (/2)
DEFAULT_BINS: tuple[tuple[str, tuple[float, ...]], ...] = (
    ("ego[0]", (0.55, 0.75, 0.9)),
    ("lanes[0]", (0.5,)),
    ("lanes[1]", (0.5,)),
    ("gaps[0]", (0.2, 0.5)),
    ("gaps[4]", (0.2, 0.5)),
    ("gaps[5]", (0.03,)),
    ("gaps[8]", (0.2, 0.5)),
    ("route[0]", (-0.25, 0.25)),
)


class TabularError(ValueError):
    """A Q-table file that is missing, corrupt, or does not fit the observation."""


@dataclass(frozen=True)
class TabularQConfig:
    bins: tuple[tuple[str, tuple[float, ...]], ...] = DEFAULT_BINS
    learning_rate: float = 0.1
    gamma: float = 0.98
    exploration: ExplorationSchedule = field(default_factory=lambda: ExplorationSchedule(decay_steps=20_000))

    def __post_init__(self) -> None:
        if not (0 < self.learning_rate <= 1 and 0 < self.gamma <= 1):
            raise ValueError(f"TabularQConfig: learning_rate and gamma must lie in (0, 1], got {self.learning_rate}, "
                             f"{self.gamma}")
        for name, edges in self.bins:
            if not edges or list(edges) != sorted(edges):
                raise ValueError(f"TabularQConfig: the bin edges of {name} must be increasing and not empty: {edges}")


class Discretiser:
    """Observation vectors to state indices (mixed radix over the bins of each chosen element)."""

    def __init__(self, bins: tuple[tuple[str, tuple[float, ...]], ...], observation: ObservationConfig):
        names = observation.names()
        unknown = [name for name, _ in bins if name not in names]
        if unknown:
            raise TabularError(f"observation elements {unknown} are not in the observation ({names})")
        self.columns = np.array([names.index(name) for name, _ in bins])
        self.edges = [np.asarray(edges, dtype=float) for _, edges in bins]
        self.radix = np.array([len(e) + 1 for e in self.edges])
        self.n_states = int(np.prod(self.radix))

    def states(self, observations: np.ndarray) -> np.ndarray:
        """The state index of each row of ``observations`` (n, size)."""
        observations = np.atleast_2d(observations)
        index = np.zeros(len(observations), dtype=np.int64)
        for column, edges, radix in zip(self.columns, self.edges, self.radix):
            index = index * radix + np.searchsorted(edges, observations[:, column], side="right")
        return index


class TabularQLearner:
    """The Q-table, its visit counts, epsilon-greedy (or Boltzmann) action choice and the one-step update."""

    def __init__(self, config: TabularQConfig = TabularQConfig(), observation: ObservationConfig = ObservationConfig(),
                 seed: int = 0):
        self.config, self.observation = config, observation
        self.discretiser = Discretiser(config.bins, observation)
        self.q = np.zeros((self.discretiser.n_states, len(ACTIONS)))
        self.visits = np.zeros_like(self.q, dtype=np.int64)
        self.rng = np.random.default_rng(seed)

    def act(self, observations: np.ndarray, masks: np.ndarray, step: int, greedy: bool = False) -> np.ndarray:
        """An action per row: the allowed action of highest value (ties to the first), or exploration."""
        masks = np.asarray(masks, dtype=bool)
        q = np.where(masks, self.q[self.discretiser.states(observations)], -np.inf)
        return choose_actions(q, masks, self.config.exploration, step, self.rng, greedy)

    def update(self, observation: np.ndarray, action: int, reward: float, next_observation: np.ndarray,
               next_mask: np.ndarray, terminated: bool) -> float:
        """One Q-learning step on a transition; returns its TD error."""
        state, next_state = self.discretiser.states(np.stack([observation, next_observation]))
        allowed = np.asarray(next_mask, dtype=bool)
        bootstrap = 0.0 if terminated or not allowed.any() else float(self.q[next_state][allowed].max())
        td = reward + self.config.gamma * bootstrap - self.q[state, action]
        self.q[state, action] += self.config.learning_rate * td
        self.visits[state, action] += 1
        return float(td)

    def save(self, path: Path) -> Path:
        """The table, its visits, bins and the observation's element names, as ``path`` (.npz), whole or not at all."""
        path = Path(path).with_suffix(".npz")
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.stem + ".tmp.npz")
        np.savez(tmp, q=self.q, visits=self.visits, names=np.array([n for n, _ in self.config.bins]),
                 edges=np.array([",".join(map(repr, e)) for _, e in self.config.bins]),
                 observation=np.array(self.observation.names()), actions=np.array(ACTIONS))
        tmp.replace(path)
        return path


def load_table(path: str | Path, observation: ObservationConfig = ObservationConfig()) -> TabularQLearner:
    """A saved Q-table as a learner (greedy use); a clear error when the file is missing, corrupt or does not fit."""
    path = Path(path)
    if not path.exists() and path.with_suffix(".npz").exists():
        path = path.with_suffix(".npz")
    try:
        with np.load(path, allow_pickle=False) as data:
            stored = {key: data[key] for key in ("q", "visits", "names", "edges", "observation", "actions")}
    except FileNotFoundError as err:
        raise TabularError(f"Q-table file {path} not found") from err
    except (OSError, ValueError, KeyError) as err:
        raise TabularError(f"{path} is not a Q-table file of this library: {err}") from err
    if list(stored["observation"]) != observation.names() or list(stored["actions"]) != ACTIONS:
        raise TabularError(f"{path}: made for observation {list(stored['observation'])} and actions "
                           f"{list(stored['actions'])}, not this library's {observation.names()} and {ACTIONS}")
    bins = tuple((str(n), tuple(float(x) for x in str(e).split(","))) for n, e in zip(stored["names"], stored["edges"]))
    learner = TabularQLearner(TabularQConfig(bins=bins), observation)
    if stored["q"].shape != learner.q.shape:
        raise TabularError(f"{path}: table of shape {stored['q'].shape}, its bins make {learner.q.shape}")
    learner.q, learner.visits = stored["q"].astype(float), stored["visits"].astype(np.int64)
    return learner


class TabularPolicy(ObservationPolicy):
    """The greedy, masked action of a saved Q-table (``tabular:PATH``)."""

    def __init__(self, path: str | Path):
        self.learner = load_table(path)
        super().__init__(None, self.learner.observation, name=f"tabular:{path}")

    def _choose(self, obs: np.ndarray, allowed: np.ndarray) -> int:
        return int(self.learner.act(obs[None], allowed[None], 0, greedy=True)[0])
