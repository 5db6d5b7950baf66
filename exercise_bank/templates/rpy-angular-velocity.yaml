id: rpy-angular-velocity
title: Angular velocity from roll-pitch-yaw rates
topic: differential-kinematics
section: "7.3"
difficulty: 2
solver: rotations.rpy_angular_velocity
tags: [rpy, angular-velocity, rotation-derivative]
params:
  roll_deg: {integer: [-150, 150], step: 15}
  pitch_deg: {integer: [-60, 60], step: 15}
  yaw_deg: {integer: [-150, 150], step: 15}
  roll_rate: {real: [-2.0, 2.0], step: 0.1}
  pitch_rate: {real: [-2.0, 2.0], step: 0.1}
  yaw_rate: {real: [-2.0, 2.0], step: 0.1}
  w1: {real: [-1.5, 1.5], step: 0.1}
  w2: {real: [-1.5, 1.5], step: 0.1}
  w3: {real: [-1.5, 1.5], step: 0.1}
constraints: ["pitch_deg != 0", "yaw_deg != 0", "roll_rate != 0", "pitch_rate != 0", "yaw_rate != 0",
              "abs(w1) + abs(w2) + abs(w3) > 0.5"]
statement: |
  A camera's orientation is given by roll, pitch and yaw angles about the fixed axes,
  $R = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)$. At the instant considered
  $\alpha = {{ roll_deg }}^\circ$, $\beta = {{ pitch_deg }}^\circ$, $\gamma = {{ yaw_deg }}^\circ$,
  and the angles change at $\dot\alpha = {{ roll_rate }}$, $\dot\beta = {{ pitch_rate }}$,
  $\dot\gamma = {{ yaw_rate }}\ \mathrm{rad/s}$. Angular velocities are in the base frame,
  $\omega = T_{RPY}\,(\dot\alpha, \dot\beta, \dot\gamma)^T$.
parts:
  a:
    prompt: The matrix $T_{RPY}$ at this orientation (numbers).
    answer: T
    kind: matrix
    atol: 0.002
    points: 2
  b:
    prompt: The angular velocity $\omega$.
    answer: omega
    kind: vector
    unit: rad/s
    atol: 0.002
    points: 2
    mistakes:
      - answer: omega_rates_only
        feedback: >-
          The angle rates are not the components of omega: each rate turns about its own
          (rotated) axis, omega = T_RPY (alpha_dot, beta_dot, gamma_dot).
  c:
    prompt: The time derivative $\dot R$ of the rotation matrix.
    answer: R_dot
    kind: matrix
    unit: 1/s
    atol: 0.003
    points: 2
  d:
    prompt: The determinant of $T_{RPY}$ at this orientation.
    answer: det_T
    kind: number
    atol: 0.001
    points: 1
    mistakes:
      - answer: zero
        feedback: det T_RPY = cos(beta), which vanishes only at beta = +-90 degrees.
  e:
    prompt: >-
      The angle rates $(\dot\alpha, \dot\beta, \dot\gamma)$ that would give
      $\omega = ({{ w1 }}, {{ w2 }}, {{ w3 }})\ \mathrm{rad/s}$ at the same orientation.
    answer: rates
    kind: vector
    unit: rad/s
    atol: 0.002
    points: 2
