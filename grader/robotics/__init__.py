"""Reference solvers of the Robotics 1 course: pure functions, numpy and sympy, no I/O.

One module per topic of the course notes:

========================  =====================================================
module                    topic (section of the notes)
========================  =====================================================
:mod:`.motors`            DC motor equations (1.1)
:mod:`.transmissions`     reduction ratios, optimal ratio, motor torque (1.2-1.4)
:mod:`.encoders`          absolute, incremental, multi-turn encoders, Gray (2)
========================  =====================================================

Conventions (``docs/design.md``): SI units, angles in radians; a reduction ratio
``eta`` is motor speed over link speed (``eta > 1`` for a reducer). This package
imports nothing else of the project.
"""
