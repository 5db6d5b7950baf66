id: optimal-reduction-ratio
title: Optimal reduction ratio and the acceleration it allows
topic: transmissions
section: "1.3"
difficulty: 2
solver: transmissions.optimal_ratio
tags: [optimal-ratio, inertia-matching, motor-torque]
params:
  J_m: {real: [1.0e-5, 8.0e-5], step: 0.5e-5}
  J_l: {real: [0.5, 4.0], step: 0.25}
  tau_max: {real: [0.2, 1.2], step: 0.05}
  eta: {choice: [50, 80, 100, 160, 250, 400]}
  acc: {integer: [2, 10]}
statement: |
  A motor with rotor inertia $J_m = {{ J_m | tex }}\ \mathrm{kg\,m^2}$ drives a
  link with inertia $J_l = {{ J_l }}\ \mathrm{kg\,m^2}$ about its joint axis
  through an ideal reduction. The motor delivers at most
  $\tau_{max} = {{ tau_max }}\ \mathrm{N\,m}$. Gravity and friction are negligible.
parts:
  a:
    prompt: The reduction ratio that maximises the link acceleration.
    answer: eta_opt
    kind: number
    points: 2
  b:
    prompt: The largest link acceleration with that ratio.
    answer: acc_max_opt
    kind: number
    unit: rad/s^2
    points: 2
    mistakes:
      - answer: acc_opt_no_factor_2
        feedback: >-
          At the optimal ratio the torque is split equally between motor and link inertia: the acceleration is tau / (2 sqrt(J_m J_l)).
  c:
    prompt: >-
      With a ratio $\eta = {{ eta }}$ instead, the motor torque that gives the link
      an acceleration of ${{ acc }}\ \mathrm{rad/s^2}$.
    answer: tau_needed
    kind: number
    unit: N m
    points: 2
    mistakes:
      - answer: tau_needed_link_only
        feedback: >-
          This leaves out the torque that accelerates the rotor itself, J_m eta times the link acceleration.
  d:
    prompt: With $\eta = {{ eta }}$, the largest link acceleration.
    answer: acc_max_eta
    kind: number
    unit: rad/s^2
    points: 2
