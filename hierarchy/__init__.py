"""The hierarchy: shared types, layer protocols, seeding, the Stack, the supervisor and the policy registry.

Subpackages: ``hierarchy.run`` runs episodes (runner, metrics, evaluation, reports);
``hierarchy.rl`` is the learning side (Gymnasium environment, reward terms, training);
``hierarchy.cli`` is the ``drivestack`` command. Importing this package or
``hierarchy.types`` imports neither gymnasium nor torch.
"""
