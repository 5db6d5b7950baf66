id: orientation-euler-planning
title: Orientation planning by interpolating Euler or RPY angles
topic: cartesian-trajectories
section: "10.4.1"
difficulty: 3
solver: cartesian.euler_orientation
tags: [orientation, euler-angles, rpy, angular-velocity, quintic]
params:
  seq: {choice: [RPY, ZYZ]}
  a1_A: {integer: [-30, 30], step: 10}
  a2_A: {integer: [20, 50], step: 10}
  a3_A: {integer: [-30, 30], step: 10}
  a1_B: {integer: [40, 90], step: 10}
  a2_B: {integer: [-20, 10], step: 10}
  a3_B: {integer: [30, 80], step: 10}
  T: {real: [1.0, 4.0], step: 0.5}
  frac: {choice: [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8]}
statement: |
  The orientation of a tool is described by {{ seq_text }}
  ${{ names_tex }}$, with ${{ formula_tex }}$. It must change, starting and ending at rest, from
  ${{ names_tex }}_A = ({{ a1_A }}^\circ,\ {{ a2_A }}^\circ,\ {{ a3_A }}^\circ)$ to
  ${{ names_tex }}_B = ({{ a1_B }}^\circ,\ {{ a2_B }}^\circ,\ {{ a3_B }}^\circ)$ in
  $T = {{ T }}\ \mathrm{s}$. Each angle is interpolated with the same quintic timing law,
  $\phi(t) = \phi_A + (\phi_B - \phi_A)\,\sigma(t)$ with
  $\sigma = 6\tau^5 - 15\tau^4 + 10\tau^3$, $\tau = t/T$. Consider the instant
  $t_1 = {{ t1 }}\ \mathrm{s}$.
parts:
  a:
    prompt: "The three angles ${{ names_tex }}$ at $t_1$ (a vector, in degrees)."
    answer: angles_t1
    kind: vector
    unit: deg
    points: 1
    atol: 0.05
  b:
    prompt: "Their time derivatives at $t_1$ (a vector)."
    answer: rates_t1
    kind: vector
    unit: rad/s
    points: 2
    atol: 0.002
  c:
    prompt: "The angular velocity $\\omega(t_1)$ of the tool, with components in the base frame (a vector)."
    answer: omega_t1
    kind: vector
    unit: rad/s
    points: 3
    atol: 0.003
    mistakes:
      - answer: rates_t1
        feedback: >-
          These are the time derivatives of the angles, not the angular velocity: omega = T(phi) phi_dot, whose columns are the successive rotation axes.
  d:
    prompt: The rotation matrix $R(t_1)$ of the tool.
    answer: R_t1
    kind: rotation
    points: 2
