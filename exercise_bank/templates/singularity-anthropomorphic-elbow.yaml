id: singularity-anthropomorphic-elbow
title: Mobility of an anthropomorphic arm at an elbow singularity
topic: singularities
section: "6.2"
difficulty: 2
solver: jacobians.anthropomorphic_elbow_singularity
tags: [singularity, rank, null-space, complementary-space, anthropomorphic-arm]
params:
  d1: {real: [0.3, 0.8], step: 0.05}
  a2: {real: [0.5, 0.9], step: 0.05}
  a3: {real: [0.3, 0.7], step: 0.05}
  q1_deg: {integer: [-150, 180], step: 30}
  q2_deg: {choice: [-60, -45, -30, 0, 30, 45, 60]}
  elbow_deg: {choice: [0, 180]}
  v_feasible: {choice: [0, 1]}
  dqa: {choice: [-1, -0.5, 0.5, 1]}
  dqb: {choice: [-1, -0.5, 0.5, 1]}
  v_off: {choice: [-0.5, -0.3, 0.3, 0.5]}
constraints: ["a2 >= a3 + 0.1"]
statement: |
  An anthropomorphic arm has shoulder height $d_1 = {{ d1 }}\ \mathrm{m}$, upper arm
  $a_2 = {{ a2 }}\ \mathrm{m}$ and forearm $a_3 = {{ a3 }}\ \mathrm{m}$, with the standard
  Denavit-Hartenberg table

  {{ dh_table }}

  The task is the end-effector position $p \in \mathbb{R}^3$, with Jacobian $J_L(q) = \partial p / \partial q$.
  The arm is at $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ elbow_deg }}^\circ)$, with the elbow
  {{ pose_word }}.
parts:
  a:
    prompt: The determinant $\det J_L(q)$ as a function of the joint variables.
    answer: det_JL
    kind: expression
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi]}
    points: 2
    mistakes:
      - answer: det_JL_negated
        feedback: The sign is wrong; check the order of the columns (q1, q2, q3) and rows (x, y, z).
  b:
    prompt: The rank of $J_L(\bar q)$.
    answer: rank
    kind: integer
    points: 1
  c:
    prompt: A basis of the null space $N(J_L(\bar q))$ (the joint velocities that do not move the end-effector).
    answer: "null"
    kind: subspace
    rtol: 0.01
    points: 2
  d:
    prompt: A basis of the directions along which the end-effector cannot move at $\bar q$, $N(J_L^T(\bar q))$.
    answer: comp
    kind: subspace
    rtol: 0.01
    points: 2
  e:
    prompt: >-
      Can the end-effector be given the velocity $v = ({{ v1 }},\ {{ v2 }},\ {{ v3 }})\ \mathrm{m/s}$ at
      $\bar q$ (the components are rounded to $1\ \mathrm{mm/s}$)?
    answer: feasible
    kind: boolean
    points: 1
