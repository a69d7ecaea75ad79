"""The DQN tactical policy: Q-network, replay, learner, normaliser, checkpoints, the policy and its shipped weights."""
