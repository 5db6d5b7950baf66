id: two-stage-transmission
title: Motor torque through a two-stage transmission
topic: transmissions
section: "1.4"
difficulty: 2
tags: [motor-torque, reflected-inertia]
params:
  J_m: {real: [2.0e-5, 9.0e-5], step: 1.0e-5}
  eta1: {choice: [3, 4, 5]}
  J_1: {real: [1.0e-4, 9.0e-4], step: 1.0e-4}
  eta2: {choice: [20, 30, 50]}
  J_l: {real: [0.2, 2.0], step: 0.1}
  tau_load: {real: [1.0, 10.0], step: 0.5}
  acc: {integer: [2, 12]}
compute:
  eta_total: float(eta1 * eta2)
  J_eq: transmissions.reflected_inertia(J_m, [(eta1, J_1), (eta2, J_l)])   # erratum 5
  motor_acc: eta_total * acc
  tau_motor: J_eq * motor_acc + tau_load / eta_total   # from part b: carried forward
statement: |
  A motor with rotor inertia $J_m = {{ J_m | tex }}\ \mathrm{kg\,m^2}$ drives a
  link through two gear stages in series. The first stage has ratio
  $\eta_1 = {{ eta1 }}$ and its output shaft, with the gears on it, has inertia
  $J_1 = {{ J_1 | tex }}\ \mathrm{kg\,m^2}$; the second stage has ratio
  $\eta_2 = {{ eta2 }}$ and drives the link, whose inertia about the joint axis is
  $J_l = {{ J_l }}\ \mathrm{kg\,m^2}$. A constant load torque
  $\tau_L = {{ tau_load }}\ \mathrm{N\,m}$ acts on the link, opposite to its acceleration: the link must
  accelerate at ${{ acc }}\ \mathrm{rad/s^2}$ against it.
parts:
  a:
    prompt: The total reduction ratio.
    answer: eta_total
    kind: number
    points: 1
  b:
    prompt: The total inertia seen at the motor shaft.
    answer: J_eq
    kind: number
    unit: kg m^2
    points: 3
    mistakes:
      - answer: J_m + J_1 / eta1^2 + J_l / eta2^2
        feedback: >-
          The link inertia is reflected through both stages: divide by (eta1 eta2)^2, not by eta2^2.
  c:
    prompt: The motor acceleration.
    answer: motor_acc
    kind: number
    unit: rad/s^2
    points: 1
  d:
    prompt: The motor torque required.
    answer: tau_motor
    kind: number
    unit: N m
    points: 3
    carry_forward:
      from: b
      credit: 0.75
solution:
  - title: Total ratio
    formula: '\eta = \eta_1 \eta_2'
    result: '= {{ eta1 | tex }} \cdot {{ eta2 | tex }} = {{ eta_total | tex }}'
  - title: Inertia seen by the motor
    formula: 'J_{eq} = J_m + \frac{J_1}{\eta_1^2} + \frac{J_l}{(\eta_1\eta_2)^2}'
    result: '= {{ J_m | tex }} + \frac{ {{- J_1 | tex -}} }{ {{- eta1 | tex }}^2} + \frac{ {{- J_l | tex -}} }{ {{- eta_total | tex }}^2} = {{ J_eq | tex }}\ \mathrm{kg\,m^2}'
  - title: Motor acceleration
    formula: '\ddot\theta_m = \eta\,\ddot\theta_l'
    result: '= {{ eta_total | tex }} \cdot {{ acc | tex }} = {{ motor_acc | tex }}\ \mathrm{rad/s^2}'
  - title: Motor torque
    formula: '\tau_m = J_{eq}\ddot\theta_m + \frac{\tau_L}{\eta}'
    result: '= {{ J_eq | tex }} \cdot {{ motor_acc | tex }} + \frac{ {{- tau_load | tex -}} }{ {{- eta_total | tex -}} } = {{ tau_motor | tex }}\ \mathrm{N\,m}'
