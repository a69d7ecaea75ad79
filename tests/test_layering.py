"""The import layering at run time: what a light import pulls in (lint-imports checks the static graph)."""

import subprocess
import sys

import pytest


def modules_loaded_by(statement: str) -> set[str]:
    """Top-level modules a fresh interpreter has loaded after ``statement``."""
    code = f"{statement}\nimport sys\nprint(' '.join(sorted({{m.split('.')[0] for m in sys.modules}})))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


@pytest.mark.parametrize("statement", [
    "import hierarchy.types",
    "import hierarchy.stack, hierarchy.supervisor, hierarchy.layers",
    "import planners.route, planners.trajectory.planner, planners.tactical.fsm",
    "import controllers.mpc_osqp, perception.pipeline, scenarios.world",
])
def test_the_kernel_and_the_leaf_layers_load_neither_torch_nor_gymnasium(statement):
    assert not {"torch", "gymnasium"} & modules_loaded_by(statement)


def test_importing_hierarchy_rl_registers_the_environments_without_loading_the_stack():
    loaded = modules_loaded_by("import hierarchy.rl, gymnasium\n"
                               "assert 'drivestack/Highway-v0' in gymnasium.registry")
    assert "gymnasium" in loaded and not {"torch", "libsumo", "osqp", "casadi"} & loaded
