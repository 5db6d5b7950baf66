id: joint-quintic-minimum-time
title: Minimum time of a quintic joint trajectory under velocity and acceleration bounds
topic: joint-trajectories
section: "9.1.4"
difficulty: 2
solver: trajectories.polynomial_minimum_time
tags: [quintic, cubic, minimum-time, bounds]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 120], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [45, 60, 90, 120]}
  r: {choice: [0.6, 0.7, 0.8, 1.25, 1.4, 1.6]}
statement: |
  A joint must move from $q_i = {{ q_i }}^\circ$ to $q_f = {{ q_f }}^\circ$, at rest at
  both ends. The acceleration must be continuous, also at the start and at the end, so
  a rest-to-rest quintic polynomial is used. The joint bounds are
  $|\dot q| \le V = {{ V }}\ \mathrm{deg/s}$ and
  $|\ddot q| \le A = {{ A }}\ \mathrm{deg/s^2}$.
parts:
  a:
    prompt: The shortest duration of the quintic if only the velocity bound had to be met.
    answer: T_vel
    kind: number
    unit: s
    points: 2
  b:
    prompt: The shortest duration of the quintic if only the acceleration bound had to be met.
    answer: T_acc
    kind: number
    unit: s
    points: 2
  c:
    prompt: The minimum duration of the quintic that meets both bounds.
    answer: T_min
    kind: number
    unit: s
    points: 2
  d:
    prompt: Which bound is reached (met with equality) by the quintic of minimum duration?
    answer: active
    kind: choice
    choices: ["the velocity bound", "the acceleration bound"]
    points: 1
  e:
    prompt: >-
      If a rest-to-rest cubic were used instead (its acceleration jumps at the ends), the
      minimum duration that meets both bounds.
    answer: T_cubic
    kind: number
    unit: s
    points: 2
