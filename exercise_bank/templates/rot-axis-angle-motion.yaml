id: rot-axis-angle-motion
title: Rotation about a fixed axis between two orientations
topic: differential-kinematics
section: "7.2"
difficulty: 2
solver: rotations.axis_angle_motion
tags: [axis-angle, angular-velocity, orientation-planning]
params:
  rollA_deg: {integer: [-90, 90], step: 15}
  pitchA_deg: {integer: [-60, 60], step: 15}
  yawA_deg: {integer: [-150, 180], step: 30}
  azimuth_deg: {integer: [0, 345], step: 15}
  elevation_deg: {integer: [-60, 60], step: 15}
  theta_deg: {integer: [30, 150], step: 5}
  T: {choice: [1, 1.5, 2, 2.5, 3, 4, 5]}
statement: |
  A tool must turn from the orientation $R_A$ to the orientation $R_B$ (both in the base
  frame) in $T = {{ T }}\ \mathrm{s}$, rotating at constant angular velocity about a fixed axis
  by the smallest angle:
  $$R_A = {{ RA_tex }},\qquad R_B = {{ RB_tex }}.$$
  The relative rotation is $R_{AB} = R_A^T R_B = R(r, \theta)$, with the axis $r$ in frame A.
parts:
  a:
    prompt: The angle $\theta \in (0, \pi)$.
    answer: theta
    kind: number
    unit: rad
    points: 2
  b:
    prompt: The unit axis $r$ (components in frame A) that goes with that angle.
    answer: axis
    kind: vector
    atol: 0.005
    points: 2
  c:
    prompt: The angular velocity of the tool during the motion, in the base frame.
    answer: omega
    kind: vector
    unit: rad/s
    atol: 0.003
    points: 2
    mistakes:
      - answer: omega_frame_A
        feedback: >-
          This is omega in frame A (theta/T times r); in the base frame it is rotated by R_A,
          omega = (theta/T) R_A r.
  d:
    prompt: The orientation of the tool at $t = T/2$.
    answer: R_half
    kind: rotation
    points: 2
