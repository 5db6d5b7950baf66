id: dh-robot-family-pose
title: Direct kinematics of a robot given by its DH table
topic: dh
section: "3.2"
difficulty: 2
solver: kinematics.family_pose
tags: [dh-table, forward-kinematics, robot-family]
params:
  arm: {robot: [planar-3r, prr, cylindrical, scara, anthropomorphic, spherical-arm, stanford], lengths: [0.2, 0.8], step: 0.05}
  config: {integer: [0, 999999]}
statement: |
  A {{ arm | robot_name }} has the standard Denavit-Hartenberg table below
  ($A_i = R_z(\theta_i) T_z(d_i) T_x(a_i) R_x(\alpha_i)$; joint types {{ joint_types }}):

  {{ arm | dh_table }}

  The robot is at the configuration $\bar q = ({{ q_text }})$ (revolute joints in
  degrees, prismatic joints in metres). Positions are in the base frame, in metres.
parts:
  a:
    prompt: The position ${}^0p_2$ of the origin of frame 2 at $\bar q$.
    answer: p_frame2
    kind: vector
    unit: m
    points: 2
    atol: 0.001
  b:
    prompt: The position ${}^0p_{ {{- n -}} }$ of the end effector at $\bar q$.
    answer: p_tip
    kind: vector
    unit: m
    points: 2
    atol: 0.001
    mistakes:
      - answer: p_tip_reversed
        feedback: >-
          This multiplies the transforms in the reverse order: 0T_n = A_1 A_2 ... A_n,
          each new frame to the right.
  c:
    prompt: The orientation ${}^0R_{ {{- n -}} }$ of the end effector at $\bar q$.
    answer: R_tip
    kind: rotation
    points: 2
  d:
    prompt: >-
      The height $z$ of the end effector as a function of the joint variables
      (write them q1, q2, ...; the shorthands c1, s12 are accepted).
    answer: z_sym
    kind: expression
    points: 2
    variables: {q1: [-pi, pi], q2: [-pi, pi], q3: [-pi, pi], q4: [-pi, pi], q5: [-pi, pi], q6: [-pi, pi]}
    rtol: 1.0e-5
    atol: 1.0e-6
