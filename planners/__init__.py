"""Decisions: the strategic route planner, the tactical policies (FSM, learned, DQN) and the trajectory planner."""
