id: joint-cubic-boundary-velocities
title: Cubic joint trajectory with non-zero boundary velocities
topic: joint-trajectories
section: "9.1.3"
difficulty: 2
tags: [cubic, normalised-polynomial, boundary-conditions]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 120], step: 10}
  direction: {choice: [1, -1]}
  v_i: {choice: [-30, -20, -10, 0, 10, 20, 30, 40]}
  v_f: {choice: [-30, -20, -10, 10, 20, 30, 40]}
  T: {choice: [2, 2.5, 3, 4]}
  t_frac: {choice: [0.2, 0.3, 0.4, 0.6, 0.7, 0.8]}
compute:
  q_f: float(q_i + direction * dq)
  delta: float(direction * dq)                 # the signed displacement (dq is its size)
  t1: round(t_frac * T, 2)                     # printed on the sheet as is
  tau1: t1 / T
  law: trajectories.cubic(q_i, q_f, T, v0=v_i, vf=v_f)
  coefficients: array(law.normalized_coefficients)   # (a, b, c, d) of eq. 55, erratum 30
  a: coefficients[0]
  b: coefficients[1]
  c: coefficients[2]
  d: coefficients[3]
  vfT: v_f * T / delta                         # v_f T / dq, the slope at tau = 1
  q_t1: law.position(t1)
  v_t1: law.velocity(t1)
  acc_start: law.acceleration(0.0)
  peak_vel: law.peak(1).magnitude
  peak_vel_time: law.peak(1).time
checks:
  boundary_conditions: "isclose([law.position(0.0), law.velocity(0.0), law.position(T), law.velocity(T)], [q_i, v_i, q_f, v_f])"
  coefficient_equations: "isclose([d, c, a + b + c, 3 * a + 2 * b + c], [0, v_i * T / delta, 1, vfT])"
  peak_not_below_the_ends: "peak_vel >= max(abs(v_i), abs(v_f)) and 0 <= peak_vel_time <= T"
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
solution:
  - title: Doubly normalised cubic (eq. 55)
    formula: 'q(\tau) = q_i + \Delta q\,(a\tau^3 + b\tau^2 + c\tau + d),\ \tau = t/T'
    result: '\Delta q = {{ delta | tex }}{}^\circ,\ T = {{ T | tex }}\ \mathrm{s}'
  - title: 'Boundary conditions in tau (erratum 30: dq/dtau = T dq/dt)'
    formula: 'd = 0,\quad c = \frac{v_i T}{\Delta q},\quad a + b + c = 1,\quad 3a + 2b + c = \frac{v_f T}{\Delta q}'
    # a negative factor of a product in parentheses
    result: >-
      c = \frac{ {{- (v_i | tex) if v_i >= 0 else "(" ~ (v_i | tex) ~ ")" }} \cdot {{ T | tex -}}
      }{ {{- (delta | tex) if delta >= 0 else "(" ~ (delta | tex) ~ ")" -}} }
      = {{ c | tex }},\quad \frac{v_f T}{\Delta q} = {{ vfT | tex }}
  - title: Solve for a and b
    formula: 'a = \frac{v_f T}{\Delta q} + c - 2,\quad b = 3 - 2c - \frac{v_f T}{\Delta q}'
    result: '(a, b, c, d) = ({{ a | tex }}, {{ b | tex }}, {{ c | tex }}, {{ d | tex }})'
  - title: 'Position and velocity at $t_1 = {{ t1 | tex }}$ s'
    formula: 'q = q_i + \Delta q\,(a\tau^3 + b\tau^2 + c\tau),\quad \dot q = \frac{\Delta q}{T}(3a\tau^2 + 2b\tau + c)'
    result: '\tau_1 = {{ tau1 | tex }}:\ q = {{ q_t1 | tex }}{}^\circ,\ \dot q = {{ v_t1 | tex }}\ \mathrm{deg/s}'
  - title: Initial acceleration
    formula: '\ddot q(0) = \frac{2 b\,\Delta q}{T^2}'
    result: >-
      = \frac{2 \cdot {{ (b | tex) if b >= 0 else "(" ~ (b | tex) ~ ")" }} \cdot
      {{ (delta | tex) if delta >= 0 else "(" ~ (delta | tex) ~ ")" -}} }{ {{- T | tex }}^2}
      = {{ acc_start | tex }}\ \mathrm{deg/s^2}
  - title: 'Peak speed: the ends and the instant where the acceleration vanishes'
    formula: '\ddot q = 0 \Rightarrow \tau^* = -\frac{b}{3a};\quad |\dot q|_{max} = \max(|v_i|, |v_f|, |\dot q(\tau^*)|)'
    result: '= {{ peak_vel | tex }}\ \mathrm{deg/s}\ \text{at}\ t = {{ peak_vel_time | tex }}\ \mathrm{s}'
    note: '$\tau^*$ counts only if it lies in $[0, 1]$ (and $a \ne 0$).'
