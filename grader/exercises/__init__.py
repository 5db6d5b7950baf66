"""Exercise solvers: one per template, from sampled parameters to answers and worked
steps. Solvers call :mod:`grader.robotics` for the mathematics and add the words.

Modules import lazily: :func:`get_solver` loads only the module a template needs.
"""

from .base import MODULES, Solution, SolverSpec, Step, get_solver, solver, solvers

__all__ = ["MODULES", "Solution", "SolverSpec", "Step", "get_solver", "solver", "solvers"]
