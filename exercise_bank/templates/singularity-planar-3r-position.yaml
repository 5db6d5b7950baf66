id: singularity-planar-3r-position
title: Singularities and null space of a planar 3R arm positioning its tip
topic: singularities
section: "6.1"
difficulty: 3
solver: jacobians.planar_3r_position_mobility
tags: [singularity, redundancy, null-space, complementary-space, planar-3r, non-square-jacobian]
params:
  l1: {real: [0.3, 0.8], step: 0.05}
  l2: {real: [0.3, 0.7], step: 0.05}
  l3: {real: [0.1, 0.4], step: 0.05}
  q1_deg: {integer: [-90, 90], step: 15}
  q2_deg: {choice: [-120, -90, -60, -45, -30, 30, 45, 60, 90, 120]}
  q3_deg: {choice: [-120, -90, -60, -45, -30, 30, 45, 60, 90, 120]}
  qs1_deg: {integer: [-150, 180], step: 30}
  qs2_deg: {choice: [0, 180]}
  qs3_deg: {choice: [0, 180]}
statement: |
  A planar 3R arm with links $l_1 = {{ l1 }}\ \mathrm{m}$, $l_2 = {{ l2 }}\ \mathrm{m}$,
  $l_3 = {{ l3 }}\ \mathrm{m}$ (standard DH table below) is used only to position its tip:
  the task is $r = (p_x, p_y)$, so the Jacobian $J(q) = \partial r / \partial q$ is $2 \times 3$.

  {{ dh_table }}

  Two configurations are considered: $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3_deg }}^\circ)$ and
  $\bar q_s = ({{ qs1_deg }}^\circ,\ {{ qs2_deg }}^\circ,\ {{ qs3_deg }}^\circ)$.
parts:
  a:
    prompt: >-
      All the pairs $(q_2, q_3)$, with angles in $[0, 2\pi)$, at which $J$ loses rank (for any
      $q_1$), as a set of vectors in radians.
    answer: singular_pairs
    kind: vector_set
    unit: rad
    period: 2*pi
    atol: 0.01
    points: 3
  b:
    prompt: >-
      The arm is at rest at $\bar q$. A non-zero joint acceleration $\ddot q$ for which the tip
      acceleration $\ddot r$ is zero at that instant (any non-zero multiple is accepted).
    answer: qdd_regular
    kind: vector
    up_to_scale: true
    rtol: 0.01
    atol: 0.002
    points: 2
  c:
    prompt: The rank of $J(\bar q_s)$.
    answer: rank_s
    kind: integer
    points: 1
  d:
    prompt: A basis of the null space $N(J(\bar q_s))$.
    answer: null_s
    kind: subspace
    rtol: 0.01
    points: 2
  e:
    prompt: A basis of the tip-velocity directions that are impossible at $\bar q_s$, $N(J^T(\bar q_s))$.
    answer: comp_s
    kind: subspace
    rtol: 0.01
    points: 2
