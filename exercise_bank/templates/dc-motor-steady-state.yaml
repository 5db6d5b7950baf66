id: dc-motor-steady-state
title: Steady state of a DC motor under load
topic: motors
section: "1.1"
difficulty: 1
solver: motors.steady_state
tags: [dc-motor, back-emf]
params:
  V: {choice: [12, 24, 36, 48]}
  R: {real: [0.5, 3.0], step: 0.1}
  k: {real: [0.05, 0.2], step: 0.01}
  tau_load: {real: [0.05, 0.4], step: 0.05}
statement: |
  A permanent-magnet DC motor has armature resistance $R = {{ R }}\ \Omega$ and
  torque constant equal to its back-emf constant,
  $k_t = k_v = {{ k }}\ \mathrm{N\,m/A}$ ($\mathrm{V\,s/rad}$). It is supplied
  with a constant voltage $V = {{ V }}\ \mathrm{V}$ and drives a constant load
  torque $\tau_L = {{ tau_load }}\ \mathrm{N\,m}$. Friction and inductance are
  negligible; consider the steady state.
parts:
  a:
    prompt: The armature current.
    answer: current
    kind: number
    unit: A
    points: 2
  b:
    prompt: The motor speed.
    answer: speed_rpm
    kind: number
    unit: rpm
    points: 2
    mistakes:
      - answer: speed_rad_s
        feedback: >-
          This is the speed in rad/s; the part asks for rpm (multiply by 60 / 2 pi).
      - answer: speed_no_drop_rpm
        feedback: >-
          This is the no-load speed: under load the current through R lowers the speed, w = (V - R i) / k.
  c:
    prompt: The back electromotive force.
    answer: back_emf
    kind: number
    unit: V
    points: 1
  d:
    prompt: The speed the motor would reach with no load.
    answer: no_load_rpm
    kind: number
    unit: rpm
    points: 1
