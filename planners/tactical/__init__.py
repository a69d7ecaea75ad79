"""The tactical layer: the rule-based FSM baseline, observation features, learned policies and the DQN."""
