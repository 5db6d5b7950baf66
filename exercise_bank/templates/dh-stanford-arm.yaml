id: dh-stanford-arm
title: Wrist centre and end-effector pose of the Stanford arm
topic: dh
section: "3.2"
difficulty: 3
solver: kinematics.stanford_dk
tags: [dh-table, direct-kinematics, stanford-arm, spherical-wrist]
params:
  d2: {real: [0.1, 0.3], step: 0.05}
  d6: {real: [0.05, 0.2], step: 0.05}
  q1_deg: {integer: [-150, 180], step: 30}
  q2_deg: {choice: [-135, -90, -60, -45, -30, 30, 45, 60, 90, 135]}
  q3: {real: [0.3, 0.9], step: 0.05}
  q4_deg: {integer: [-150, 180], step: 30}
  q5_deg: {choice: [-120, -90, -60, -45, -30, 30, 45, 60, 90, 120]}
  q6_deg: {integer: [-150, 180], step: 30}
statement: |
  The Stanford arm is a spherical (RRP) arm with a spherical wrist. With
  $A_i = R_z(\theta_i)\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i)$, its Denavit-Hartenberg table is:

  {{ dh_table }}

  The origins of frames 3, 4 and 5 coincide at the wrist centre $p_W$. The arm is at
  $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3 }}\ \mathrm{m},\ {{ q4_deg }}^\circ,\ {{ q5_deg }}^\circ,\ {{ q6_deg }}^\circ)$.
parts:
  a:
    prompt: The wrist-centre position $p_W = {}^0p_3(q)$ as a function of $q_1, q_2, q_3$ (a $3 \times 1$ vector, in m).
    answer: p_wrist_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0.2, 1]}
    points: 2
  b:
    prompt: The wrist centre $p_W$ at $\bar q$.
    answer: p_wrist
    kind: vector
    unit: m
    atol: 0.002
    points: 1
  c:
    prompt: The orientation ${}^3R_6$ of the end-effector frame relative to frame 3 at $\bar q$.
    answer: R36
    kind: rotation
    points: 2
  d:
    prompt: The end-effector orientation ${}^0R_6$ at $\bar q$.
    answer: R06
    kind: rotation
    points: 2
  e:
    prompt: The end-effector position ${}^0p_6$ at $\bar q$.
    answer: p_tip
    kind: vector
    unit: m
    atol: 0.002
    points: 2
