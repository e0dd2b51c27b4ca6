"""What inspect loads through csp's `inspect_ai` entry point: the task, solvers, scorer and model provider."""

from csp.integrations.inspect_ai.oracle_model import CspOracleAPI
from csp.integrations.inspect_ai.scorer import csp_scorer
from csp.integrations.inspect_ai.solver import csp_method_solver, csp_solver
from csp.integrations.inspect_ai.task import benchmark

__all__ = ["CspOracleAPI", "benchmark", "csp_method_solver", "csp_scorer", "csp_solver"]
