"""rob1: exercise generator, reference solvers and autograder for Robotics 1.

Layers (see ``docs/design.md``):

- :mod:`grader.robotics` -- pure reference solvers (numpy, sympy), no I/O;
- :mod:`grader.answers` -- the safe answer parser and the answer kinds;
- :mod:`grader.exercises` -- one solver per exercise: parameters to answers and steps;
- :mod:`grader.bank` -- templates and exams: load, validate, sample variants;
- :mod:`grader.render` -- sheets and answer keys;
- :mod:`grader.grading` -- submissions and gradebooks;
- :mod:`grader.cli` -- the ``rob1`` command.

Importing :mod:`grader` is cheap: no subpackage (and so neither numpy nor sympy) is
imported until it is used.
"""

__version__ = "0.1.0"
