id: jacobian-anthropomorphic-geometric
title: Geometric Jacobian of an anthropomorphic arm and its form in frame 1
topic: jacobians
section: "5.2"
difficulty: 2
solver: jacobians.anthropomorphic_geometric
tags: [geometric-jacobian, anthropomorphic-arm, rotated-frame, determinant]
params:
  d1: {real: [0.3, 0.8], step: 0.05}
  a2: {real: [0.4, 0.9], step: 0.05}
  a3: {real: [0.3, 0.8], step: 0.05}
  q1_deg: {integer: [-150, 180], step: 30}
  q2_deg: {integer: [-60, 90], step: 15}
  q3_deg: {choice: [-135, -120, -90, -60, -45, -30, 30, 45, 60, 90, 120, 135]}
  dq1: {choice: [-1, -0.5, 0.5, 1]}
  dq2: {choice: [-1, -0.5, 0.5, 1]}
  dq3: {choice: [-1, -0.5, 0.5, 1]}
statement: |
  An anthropomorphic arm has shoulder height $d_1 = {{ d1 }}\ \mathrm{m}$, upper arm
  $a_2 = {{ a2 }}\ \mathrm{m}$ and forearm $a_3 = {{ a3 }}\ \mathrm{m}$, with the standard
  Denavit-Hartenberg table

  {{ dh_table }}

  Its geometric Jacobian $J = \begin{bmatrix} J_L \\ J_A \end{bmatrix}$ ($6 \times 3$) gives the
  linear velocity $v$ of the origin of frame 3 and the angular velocity $\omega$ of the last link,
  in base-frame components unless stated otherwise. Consider
  $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3_deg }}^\circ)$.
parts:
  a:
    prompt: The angular part $J_A(q)$ ($3 \times 3$, in the joint variables).
    answer: JA_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi]}
    points: 2
    mistakes:
      - answer: JA_shifted
        feedback: >-
          Joint i turns about z_{i-1}: the columns are z_0, z_1, z_2, not z_1, z_2, z_3.
  b:
    prompt: The linear part $J_L$ at $\bar q$ (in m).
    answer: JL_num
    kind: matrix
    atol: 0.002
    points: 2
  c:
    prompt: >-
      The linear part with its components in frame 1, ${}^1J_L(q)$, as a function of the joint
      variables.
    answer: JL1_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi]}
    points: 3
    mistakes:
      - answer: JL1_wrong_rotation
        feedback: >-
          You multiplied by 0R_1 instead of its transpose: components in frame 1 are
          0R_1^T J_L (erratum 21). The result should not depend on q1.
  d:
    prompt: The determinant $\det J_L(q)$.
    answer: det_JL
    kind: expression
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi]}
    points: 2
  e:
    prompt: >-
      The linear velocity $v$ of the end-effector at $\bar q$ for
      $\dot q = ({{ dq1 }},\ {{ dq2 }},\ {{ dq3 }})\ \mathrm{rad/s}$.
    answer: v
    kind: vector
    unit: m/s
    atol: 0.002
    points: 1
