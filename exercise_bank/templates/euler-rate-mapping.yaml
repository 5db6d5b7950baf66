id: euler-rate-mapping
title: Euler angle rates and angular velocity
topic: differential-kinematics
section: "7.4"
difficulty: 2
solver: rotations.euler_rate_mapping
tags: [euler-angles, angular-velocity, representation-singularity]
params:
  seq: {choice: [ZYZ, ZXZ, YZY, XYX, ZYX, XYZ, ZXY, YXZ]}
  phi1_deg: {integer: [-150, 150], step: 10}
  phi2_deg: {choice: [-70, -60, -50, -40, -30, 30, 40, 50, 60, 70]}
  phi3_deg: {integer: [-150, 150], step: 10}
  rate1: {real: [-1.5, 1.5], step: 0.1}
  rate2: {real: [-1.5, 1.5], step: 0.1}
  rate3: {real: [-1.5, 1.5], step: 0.1}
  w1: {real: [-1.0, 1.0], step: 0.1}
  w2: {real: [-1.0, 1.0], step: 0.1}
  w3: {real: [-1.0, 1.0], step: 0.1}
constraints: ["phi1_deg != 0", "phi3_deg != 0", "rate1 != 0", "rate2 != 0", "rate3 != 0",
              "abs(w1) + abs(w2) + abs(w3) > 0.5"]
statement: |
  The orientation of a body is described by the Euler angles {{ seq }} about the moving axes,
  $$R(\phi) = {{ product_tex }}.$$
  The angular velocity $\omega$ is expressed in the base frame, $\omega = T(\phi)\,\dot\phi$
  with $\dot\phi = (\dot\phi_1, \dot\phi_2, \dot\phi_3)$. Write the symbolic answers in
  `phi1`, `phi2`, `phi3`.
parts:
  a:
    prompt: The matrix $T(\phi)$.
    answer: T
    kind: symbolic_matrix
    variables: {phi1: [-pi, pi], phi2: [-pi, pi], phi3: [-pi, pi]}
    points: 3
    mistakes:
      - answer: T_body
        feedback: >-
          This matrix gives omega in the rotated (body) frame; the base-frame T has as columns the
          rotation axes e_a1, R_a1(phi1) e_a2, R_a1(phi1) R_a2(phi2) e_a3.
  b:
    prompt: The determinant of $T(\phi)$.
    answer: det_T
    kind: expression
    variables: {phi1: [-pi, pi], phi2: [-pi, pi], phi3: [-pi, pi]}
    points: 1
    mistakes:
      - answer: det_zero
        feedback: T is singular only at some angles, not everywhere.
  c:
    prompt: The values of $\phi_2$ in $(-\pi, \pi]$ at which the representation is singular.
    answer: singular_phi2
    kind: set
    unit: rad
    period: 2*pi
    atol: 0.002
    points: 2
  d:
    prompt: >-
      The angular velocity at $\phi = ({{ phi1_deg }}^\circ, {{ phi2_deg }}^\circ, {{ phi3_deg }}^\circ)$
      with $\dot\phi = ({{ rate1 }}, {{ rate2 }}, {{ rate3 }})\ \mathrm{rad/s}$.
    answer: omega
    kind: vector
    unit: rad/s
    atol: 0.002
    points: 2
  e:
    prompt: >-
      At the same angles, the rates $\dot\phi$ that give
      $\omega = ({{ w1 }}, {{ w2 }}, {{ w3 }})\ \mathrm{rad/s}$.
    answer: rates
    kind: vector
    unit: rad/s
    atol: 0.002
    points: 2
