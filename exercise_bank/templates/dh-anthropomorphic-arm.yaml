id: dh-anthropomorphic-arm
title: Direct kinematics of an anthropomorphic arm from its DH table
topic: dh
section: "3.2"
difficulty: 2
solver: kinematics.anthropomorphic_dk
tags: [dh-table, direct-kinematics, anthropomorphic-arm, homogeneous-transform]
params:
  d1: {real: [0.3, 0.8], step: 0.05}
  a2: {real: [0.4, 0.9], step: 0.05}
  a3: {real: [0.3, 0.8], step: 0.05}
  q1_deg: {integer: [-150, 180], step: 30}
  q2_deg: {integer: [-60, 90], step: 15}
  q3_deg: {choice: [-135, -120, -90, -60, -45, -30, 30, 45, 60, 90, 120, 135]}
statement: |
  An anthropomorphic (RRR) arm stands on a column: its shoulder is $d_1 = {{ d1 }}\ \mathrm{m}$
  above the base, the upper arm is $a_2 = {{ a2 }}\ \mathrm{m}$ and the forearm
  $a_3 = {{ a3 }}\ \mathrm{m}$ long. Its frames follow the standard Denavit-Hartenberg
  convention, $A_i = R_z(\theta_i)\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i)$, with this table:

  {{ dh_table }}

  The arm is at the configuration $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3_deg }}^\circ)$.
  Positions are in the base frame 0, in metres.
parts:
  a:
    prompt: The position ${}^0p_2$ of the origin of frame 2 (the elbow) at $\bar q$.
    answer: p_elbow
    kind: vector
    unit: m
    atol: 0.002
    points: 2
  b:
    prompt: The position ${}^0p_3$ of the origin of frame 3 (the end-effector) at $\bar q$.
    answer: p_tip
    kind: vector
    unit: m
    atol: 0.002
    points: 2
    mistakes:
      - answer: p_tip_reversed
        feedback: >-
          You multiplied the matrices from the tip to the base: 0T_3 = A_1 A_2 A_3, each new
          transform on the right.
  c:
    prompt: The orientation ${}^0R_3$ of the end-effector frame at $\bar q$.
    answer: R_tip
    kind: rotation
    points: 2
  d:
    prompt: >-
      The position ${}^0p_3(q)$ as a function of the joint variables $q_1, q_2, q_3$ (a
      $3 \times 1$ vector; the shorthand $c_1$, $s_{23}$, ... may be used).
    answer: p_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi]}
    points: 3
