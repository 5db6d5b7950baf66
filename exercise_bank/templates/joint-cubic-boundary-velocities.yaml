id: joint-cubic-boundary-velocities
title: Cubic joint trajectory with non-zero boundary velocities
topic: joint-trajectories
section: "9.1.3"
difficulty: 2
solver: trajectories.cubic_with_velocities
tags: [cubic, normalised-polynomial, boundary-conditions]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 120], step: 10}
  direction: {choice: [1, -1]}
  v_i: {choice: [-30, -20, -10, 0, 10, 20, 30, 40]}
  v_f: {choice: [-30, -20, -10, 10, 20, 30, 40]}
  T: {choice: [2, 2.5, 3, 4]}
  t_frac: {choice: [0.2, 0.3, 0.4, 0.6, 0.7, 0.8]}
statement: |
  A joint must go from $q_i = {{ q_i }}^\circ$, where its velocity is
  $v_i = {{ v_i }}\ \mathrm{deg/s}$, to $q_f = {{ q_f }}^\circ$, where its velocity must be
  $v_f = {{ v_f }}\ \mathrm{deg/s}$, in $T = {{ T }}\ \mathrm{s}$. A cubic polynomial is used,
  written in doubly normalised form as
  $q(\tau) = q_i + \Delta q\,(a\tau^3 + b\tau^2 + c\tau + d)$ with $\tau = t/T$ and
  $\Delta q = q_f - q_i$.
parts:
  a:
    prompt: The coefficients as a vector $(a, b, c, d)$.
    answer: coefficients
    kind: vector
    points: 3
    atol: 0.002
  b:
    prompt: The joint position at $t_1 = {{ t1 }}\ \mathrm{s}$.
    answer: q_t1
    kind: number
    unit: deg
    points: 2
    atol: 0.05
  c:
    prompt: The joint velocity at $t_1 = {{ t1 }}\ \mathrm{s}$ (with its sign).
    answer: v_t1
    kind: number
    unit: deg/s
    points: 2
    atol: 0.05
  d:
    prompt: The joint acceleration at $t = 0$ (with its sign).
    answer: acc_start
    kind: number
    unit: deg/s^2
    points: 2
    atol: 0.05
  e:
    prompt: The largest joint speed $|\dot q|$ over $0 \le t \le T$.
    answer: peak_vel
    kind: number
    unit: deg/s
    points: 2
