id: singularity-spherical-arm
title: Singularities, range and zero-acceleration motion of a spherical arm
topic: singularities
section: "6.2"
difficulty: 2
solver: jacobians.spherical_arm_mobility
tags: [singularity, range, null-space, spherical-arm, joint-acceleration]
params:
  d2: {real: [0.1, 0.3], step: 0.05}
  q1_deg: {integer: [-150, 180], step: 30}
  q2s_deg: {choice: [0, 180]}
  q3: {real: [0.3, 0.9], step: 0.05}
statement: |
  A spherical (RRP) arm, the first three joints of the Stanford arm, has the standard
  Denavit-Hartenberg table below (offset $d_2 = {{ d2 }}\ \mathrm{m}$). The task is the
  end-effector position $p$, with Jacobian $J_P(q) = \partial p / \partial q$ ($3 \times 3$).

  {{ dh_table }}

  Consider the configuration $\bar q = ({{ q1_deg }}^\circ,\ {{ q2s_deg }}^\circ,\ {{ q3 }}\ \mathrm{m})$.
parts:
  a:
    prompt: The determinant $\det J_P(q)$ as a function of the joint variables.
    answer: det_JP
    kind: expression
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0.1, 1]}
    points: 2
    mistakes:
      - answer: det_JP_negated
        feedback: The sign is wrong; check the order of the columns (q1, q2, q3) and rows (x, y, z).
  b:
    prompt: For $q_3 > 0$, all the values of $q_2$ in $[0, 2\pi)$ at which the arm is singular.
    answer: q2_singular
    kind: set
    unit: rad
    period: 2*pi
    atol: 0.01
    points: 2
  c:
    prompt: The rank of $J_P(\bar q)$.
    answer: rank
    kind: integer
    points: 1
  d:
    prompt: A basis of the range $R(J_P(\bar q))$ (the end-effector velocities that can be produced).
    answer: range
    kind: subspace
    rtol: 0.01
    points: 2
  e:
    prompt: >-
      The arm is at rest at $\bar q$. A non-zero joint acceleration $\ddot q$ (rad/s², rad/s², m/s²)
      for which the end-effector acceleration is zero at that instant (any non-zero multiple is accepted).
    answer: qdd
    kind: vector
    up_to_scale: true
    rtol: 0.01
    atol: 0.002
    points: 2
