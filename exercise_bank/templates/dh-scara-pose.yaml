id: dh-scara-pose
title: Pose of a SCARA arm from its DH table
topic: dh
section: "3.2"
difficulty: 2
solver: kinematics.scara_dk
tags: [dh-table, direct-kinematics, scara, homogeneous-transform]
params:
  a1: {real: [0.3, 0.6], step: 0.05}
  a2: {real: [0.2, 0.5], step: 0.05}
  d1: {real: [0.4, 0.9], step: 0.05}
  d4: {real: [0.05, 0.2], step: 0.05}
  q1_deg: {integer: [-120, 120], step: 15}
  q2_deg: {choice: [-135, -120, -90, -60, -45, -30, 30, 45, 60, 90, 120, 135]}
  q3: {real: [0.05, 0.3], step: 0.01}
  q4_deg: {integer: [-180, 150], step: 30}
statement: |
  A SCARA arm (joints R, R, P, R; all axes vertical) has the standard Denavit-Hartenberg
  table below, with $A_i = R_z(\theta_i)\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i)$. Frame 2 is
  turned upside down ($\alpha_2 = \pi$), so the prismatic joint 3 moves the gripper down.

  {{ dh_table }}

  The arm is at $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3 }}\ \mathrm{m},\ {{ q4_deg }}^\circ)$.
parts:
  a:
    prompt: The homogeneous transformation ${}^0T_4$ at $\bar q$ (a $4 \times 4$ matrix, lengths in m).
    answer: T_tip
    kind: matrix
    atol: 0.002
    points: 3
    mistakes:
      - answer: T_tip_reversed
        feedback: >-
          You multiplied the matrices from the tip to the base: 0T_4 = A_1 A_2 A_3 A_4, each
          new transform on the right.
  b:
    prompt: The end-effector position ${}^0p_4(q)$ as a function of $q_1, \dots, q_4$ (a $3 \times 1$ vector, in m).
    answer: p_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0, 0.4], q4: [-pi, pi]}
    points: 2
  c:
    prompt: The entry $(1, 1)$ of the end-effector orientation ${}^0R_4(q)$, as a function of the joint variables.
    answer: r11
    kind: expression
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0, 0.4], q4: [-pi, pi]}
    points: 2
    mistakes:
      - answer: r11_plus
        feedback: >-
          The sign of q4 is wrong: z_3 points down (alpha_2 = pi), so the gripper turns by
          q1 + q2 - q4 about the upward z_0 axis.
  d:
    prompt: The matrix $A_2(q_2)$ of the second row, as a function of $q_2$.
    answer: A2
    kind: symbolic_matrix
    variables: {q2: [-pi, pi]}
    points: 2
