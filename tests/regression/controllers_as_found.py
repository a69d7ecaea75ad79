"""Controllers as they were when a known case was found, for the counterfactuals that replay it as found."""

from __future__ import annotations

from controllers.mpc_osqp import LtvMpcOsqp
from controllers.vehicle import VehicleParams

# before 2026-12-24's fifth session OSQP checked termination every 25 iterations and scaled with 10 Ruiz passes
OSQP_BEFORE_2026_12_24 = "tests.regression.controllers_as_found:osqp_before_2026_12_24"


def osqp_before_2026_12_24(params: VehicleParams) -> LtvMpcOsqp:
    """The OSQP LTV-MPC with its solver settings of before 2026-12-24's fifth session."""
    return LtvMpcOsqp(params, osqp_settings=dict(check_termination=25, scaling=10))
