id: jacobian-scara-geometric
title: Geometric Jacobian of a SCARA arm with a prismatic joint
topic: jacobians
section: "5.2"
difficulty: 2
solver: jacobians.scara_geometric
tags: [geometric-jacobian, scara, prismatic-joint, twist]
params:
  a1: {real: [0.3, 0.6], step: 0.05}
  a2: {real: [0.2, 0.5], step: 0.05}
  d1: {real: [0.4, 0.9], step: 0.05}
  d4: {real: [0.05, 0.2], step: 0.05}
  q1_deg: {integer: [-120, 120], step: 15}
  q2_deg: {choice: [-135, -120, -90, -60, -45, -30, 30, 45, 60, 90, 120, 135]}
  q3: {real: [0.05, 0.3], step: 0.01}
  q4_deg: {integer: [-180, 150], step: 30}
  dq1: {choice: [-1, -0.5, 0.5, 1]}
  dq2: {choice: [-1, -0.5, 0.5, 1]}
  dq3: {choice: [-0.2, -0.1, 0.1, 0.2]}
  dq4: {choice: [-2, -1, 1, 2]}
statement: |
  A SCARA arm (joints R, R, P, R) has the standard Denavit-Hartenberg table below
  ($A_i = R_z(\theta_i)\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i)$; $\alpha_2 = \pi$, so $z_2$ and
  $z_3$ point down):

  {{ dh_table }}

  Its geometric Jacobian $J(q)$ ($6 \times 4$, linear part over angular part, base-frame
  components) gives the twist $(v, \omega)$ of the end-effector frame 4. Consider
  $\bar q = ({{ q1_deg }}^\circ,\ {{ q2_deg }}^\circ,\ {{ q3 }}\ \mathrm{m},\ {{ q4_deg }}^\circ)$.
parts:
  a:
    prompt: The geometric Jacobian $J(q)$ as a function of the joint variables.
    answer: J_sym
    kind: symbolic_matrix
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0, 0.4], q4: [-pi, pi]}
    points: 3
    mistakes:
      - answer: J_sym_prismatic_angular
        feedback: >-
          A prismatic joint does not rotate the end-effector: its angular column is zero
          (erratum 20).
  b:
    prompt: The Jacobian at $\bar q$.
    answer: J_num
    kind: matrix
    atol: 0.002
    points: 2
  c:
    prompt: >-
      The twist $(v_x, v_y, v_z, \omega_x, \omega_y, \omega_z)$ at $\bar q$ for
      $\dot q = ({{ dq1 }}\ \mathrm{rad/s},\ {{ dq2 }}\ \mathrm{rad/s},\ {{ dq3 }}\ \mathrm{m/s},\ {{ dq4 }}\ \mathrm{rad/s})$
      (in m/s and rad/s).
    answer: twist
    kind: vector
    atol: 0.002
    points: 2
  d:
    prompt: >-
      The determinant of the $4 \times 4$ Jacobian of the task $(x, y, z, \phi)$, where $\phi$ is the
      rotation of the gripper about $z_0$ (rows 1, 2, 3 and 6 of $J$).
    answer: det_task
    kind: expression
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [0, 0.4], q4: [-pi, pi]}
    points: 2
