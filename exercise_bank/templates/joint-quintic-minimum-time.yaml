id: joint-quintic-minimum-time
title: Minimum time of a quintic joint trajectory under velocity and acceleration bounds
topic: joint-trajectories
section: "9.1.4"
difficulty: 2
tags: [quintic, cubic, minimum-time, bounds]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 120], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [45, 60, 90, 120]}
  r: {choice: [0.6, 0.7, 0.8, 1.25, 1.4, 1.6]}   # T_acc / T_vel is about r: never close to 1
compute:
  q_f: float(q_i + direction * dq)
  T_vel: trajectories.minimum_time_quintic(q_i, q_f, v_max=V)
  A_equal: 10 * dq / (sqrt(3) * T_vel^2)       # the bound that would give the same time
  A: round(A_equal / r^2, 1 - floor(log10(A_equal / r^2)))   # printed: two significant figures
  T_acc: trajectories.minimum_time_quintic(q_i, q_f, a_max=A)
  T_min: trajectories.minimum_time_quintic(q_i, q_f, v_max=V, a_max=A)
  T_cubic: trajectories.minimum_time_cubic(q_i, q_f, v_max=V, a_max=A)
  T_cubic_vel: 1.5 * dq / V
  T_cubic_acc: sqrt(6 * dq / A)
  active: "'a' if T_vel >= T_acc else 'b'"    # the choice: a) velocity, b) acceleration
  peak_vel_at_T: trajectories.quintic(q_i, q_f, T_min).peak_velocity
checks:
  # the closed forms of eq. 59 and erratum 32 (quintic) and erratum 29 (cubic)
  quintic_times: "isclose([T_vel, T_acc, T_min], [15 * dq / (8 * V), sqrt(10 * dq / (sqrt(3) * A)), max(T_vel, T_acc)])"
  cubic_time: "isclose(T_cubic, max(T_cubic_vel, T_cubic_acc))"
  active_bound_clear: "max(T_vel, T_acc) > 1.1 * min(T_vel, T_acc)"
  bounds_met: "peak_vel_at_T <= V * (1 + 1e-12) and trajectories.quintic(q_i, q_f, T_min).peak_acceleration <= A * (1 + 1e-12)"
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
solution:
  - title: 'Quintic rest to rest: peaks for a duration T (eq. 59, erratum 32)'
    formula: '|\dot q|_{max} = \frac{15 L}{8 T},\qquad |\ddot q|_{max} = \frac{10 L}{\sqrt3\,T^2}'
    result: 'L = |\Delta q| = {{ dq | tex }}{}^\circ'
  - title: Shortest T for the velocity bound
    formula: '\frac{15 L}{8 T} \le V \Rightarrow T_V = \frac{15 L}{8 V}'
    result: '= \frac{15 \cdot {{ dq | tex -}} }{8 \cdot {{ V | tex -}} } = {{ T_vel | tex }}\ \mathrm{s}'
  - title: Shortest T for the acceleration bound
    formula: '\frac{10 L}{\sqrt3\,T^2} \le A \Rightarrow T_A = \sqrt{\frac{10 L}{\sqrt3\,A}}'
    result: '= \sqrt{\frac{10 \cdot {{ dq | tex -}} }{\sqrt3 \cdot {{ A | tex -}} }} = {{ T_acc | tex }}\ \mathrm{s}'
  - title: 'Minimum time: both bounds must hold'
    formula: 'T_{min} = \max(T_V, T_A)'
    result: '= {{ T_min | tex }}\ \mathrm{s}\ (\text{the {{ "velocity" if active == "a" else "acceleration" }} bound is active})'
    note: 'With $T_{min}$ the peak velocity is ${{ peak_vel_at_T | tex }}$ deg/s.'
  - title: Cubic instead (acceleration jumps at the ends, erratum 29)
    formula: 'T = \max\left(\frac{3L}{2V}, \sqrt{\frac{6L}{A}}\right)'
    result: '= \max\left({{ T_cubic_vel | tex }}, {{ T_cubic_acc | tex }}\right) = {{ T_cubic | tex }}\ \mathrm{s}'
