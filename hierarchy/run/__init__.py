"""Running episodes: the run configuration, assembling the Stack, the episode runner, metrics, evaluation, reports."""
