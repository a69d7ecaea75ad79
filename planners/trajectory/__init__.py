"""The trajectory layer: IDM, the Frenet frame, quintic lane changes, and the planner that builds references."""
