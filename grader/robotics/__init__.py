"""Reference solvers of the Robotics 1 course: pure functions, numpy and sympy, no I/O.

One module per topic of the course notes:

============================  ===========================================================
module                        topic (section of the notes)
============================  ===========================================================
:mod:`.motors`                DC motor equations (1.1)
:mod:`.transmissions`         reduction ratios, optimal ratio, motor torque (1.2-1.4)
:mod:`.encoders`              absolute, incremental, multi-turn encoders, Gray code (2)
:mod:`.elementary_rotations`  Rx, Ry, Rz, Euler sequence names, angle checks (7)
:mod:`.rotations`             RPY/Euler, axis-angle, skew; re-exports the rows around it (7, 10.4)
:mod:`.angular_rates`         T(phi): angular velocity from Euler/RPY rates (7.3-7.4)
:mod:`.dh`                    Denavit-Hartenberg tables and direct kinematics (3)
:mod:`.dh_symbolic`           the symbolic core of DH kinematics: structural poses, tidy (3)
:mod:`.robots`                DH tables of textbook robots, their registry FAMILIES (3)
:mod:`.jacobians`             analytic and geometric Jacobians, J_dot (5)
:mod:`.mobility`              singularities, rank, range, null and complementary spaces (6)
:mod:`.differential`          p_dot = J q_dot, p_ddot = J q_ddot + J_dot q_dot (7.1)
:mod:`.ik`                    closed-form IK; the public face of the two below (4, 13.2)
:mod:`.ik_numeric`            Newton-Raphson and gradient iterations with history (4)
:mod:`.pseudoinverse`         pseudo-inverse, weighted pseudo-inverse, DLS (8.2)
:mod:`.trig_equations`        a sin(t) + b cos(t) = c (13.2)
:mod:`.statics`               tau = J^T F, manipulability ellipsoids (8)
:mod:`.profiles`              the Profile interface of joint trajectories, Peak, checks (9)
:mod:`.polynomials`           cubic and quintic profiles, peaks, minimum time (9.1)
:mod:`.trapezoidal`           bang-bang and trapezoidal profiles, coordination (9.2)
:mod:`.trajectories`          the public face of the joint profiles (9)
:mod:`.splines`               cubic splines through via points (9)
:mod:`.paths`                 arc-length paths: line, arc, circle, helix, ellipse (10.2)
:mod:`.cartesian`             Cartesian trajectories, peaks, minimum time (10)
:mod:`.peaks`                 sampled peaks over [0, T], checks of times and timing laws (10)
:mod:`.orientation`           orientation planning: axis-angle and Euler angles (10.4)
:mod:`.control`               kinematic control laws, error dynamics, gains (11)
:mod:`.simulation`            closed-loop RK4 simulation of the control laws (11)
:mod:`.time_scaling`          uniform time scaling (12)
:mod:`.checks`                input checks shared by the modules above
:mod:`.solutions`             Solutions: the result shape of "all solutions" (a tuple)
============================  ===========================================================

Conventions (``docs/design.md``): SI units, angles in radians; a reduction ratio
``eta`` is motor speed over link speed (``eta > 1`` for a reducer); standard DH
``A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``; RPY ``R = Rz(yaw) Ry(pitch) Rx(roll)``.
This package imports nothing else of the project.
"""
