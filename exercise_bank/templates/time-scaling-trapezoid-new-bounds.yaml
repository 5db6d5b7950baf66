id: time-scaling-trapezoid-new-bounds
title: Time scaling of a trapezoidal profile versus re-planning
topic: time-scaling
section: "12"
difficulty: 3
solver: scaling.trapezoid_new_bounds
tags: [uniform-time-scaling, trapezoidal, bang-bang, minimum-time]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 160], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [60, 90, 120]}
  A: {choice: [100, 150, 200, 300]}
  fv: {choice: [0.5, 0.6, 0.75, 0.8, 1.0]}
  fa: {choice: [0.5, 0.6, 0.75, 0.8, 0.9]}
statement: |
  A joint was planned to move from $q_i = {{ q_i }}^\circ$ to $q_f = {{ q_f }}^\circ$, at
  rest at both ends, in minimum time with $|\dot q| \le V = {{ V }}\ \mathrm{deg/s}$ and
  $|\ddot q| \le A = {{ A }}\ \mathrm{deg/s^2}$ (bang-coast-bang profile, or bang-bang if
  there is no coast phase). With a heavier payload the bounds become
  $V' = {{ V2 }}\ \mathrm{deg/s}$ and $A' = {{ A2 }}\ \mathrm{deg/s^2}$, and the planned
  profile is uniformly time-scaled to meet them, as fast as they allow.
parts:
  a:
    prompt: The duration $T$ of the originally planned motion.
    answer: T
    kind: number
    unit: s
    points: 2
  b:
    prompt: The time scaling factor $k$.
    answer: k
    kind: number
    points: 2
  c:
    prompt: The duration of the scaled motion.
    answer: T_new
    kind: number
    unit: s
    points: 1
  d:
    prompt: The largest joint speed of the scaled motion.
    answer: cruise_new
    kind: number
    unit: deg/s
    points: 2
  e:
    prompt: >-
      The minimum motion time if the profile were planned again from scratch with the new
      bounds $V'$ and $A'$.
    answer: T_replanned
    kind: number
    unit: s
    points: 3
