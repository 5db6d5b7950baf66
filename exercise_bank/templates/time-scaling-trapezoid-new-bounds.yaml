id: time-scaling-trapezoid-new-bounds
title: Time scaling of a trapezoidal profile versus re-planning
topic: time-scaling
section: "12"
difficulty: 3
tags: [uniform-time-scaling, trapezoidal, bang-bang, minimum-time]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 160], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [60, 90, 120]}
  A: {choice: [100, 150, 200, 300]}
  fv: {choice: [0.5, 0.6, 0.75, 0.8, 1.0]}
  fa: {choice: [0.5, 0.6, 0.75, 0.8, 0.9]}
compute:
  q_f: float(q_i + direction * dq)
  delta: float(direction * dq)                 # the signed displacement (dq is its size)
  V2: round(V * fv, 6)                         # the new bounds V' = fv V, A' = fa A
  A2: round(A * fa, 6)
  profile: trajectories.trapezoidal(delta, V, A, q_i)
  coast: profile.has_coast
  T: profile.T
  Ts: profile.Ts
  factor: time_scaling.scaling_factor_for(profile, v_max=V2, a_max=A2)   # erratum 48
  k: factor.k
  scaled: time_scaling.time_scaled(profile, k)
  T_new: scaled.T
  cruise_new: scaled.peak_velocity
  Ts_new: k * Ts
  replanned: trajectories.trapezoidal(delta, V2, A2, q_i)
  T_replanned: replanned.T
  reach: V * V / A                             # the coast tests L > V^2/A, before and after
  reach_new: V2 * V2 / A2
checks:
  factor_closed_form: "isclose(k, max(profile.peak_velocity / V2, sqrt(A / A2))) and k > 1"
  scaled_within_new_bounds: "cruise_new <= V2 * (1 + 1e-12) and scaled.peak_acceleration <= A2 * (1 + 1e-12)"
  replanning_never_slower: "T_replanned <= T_new * (1 + 1e-12)"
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
solution:
  - title: Original minimum-time profile
    formula: >-
      {% if coast %}L > \frac{V^2}{A}:\ T_s = \frac{V}{A},\ T = \frac{L}{V} + \frac{V}{A}{% else
      %}L \le \frac{V^2}{A}:\ \text{bang-bang},\ T_s = \sqrt{L/A},\ T = 2T_s,\ v_{peak} = \sqrt{LA}{% endif %}
    result: >-
      \frac{V^2}{A} = {{ reach | tex }}{}^\circ:\ T_s = {{ Ts | tex }}\ \mathrm{s},\ T = {{ T | tex }}\ \mathrm{s},\
      v_{peak} = {{ profile.peak_velocity | tex }}\ \mathrm{deg/s}
  - title: 'Scaling factor against the new bounds (erratum 48: use the actual peaks)'
    formula: 'k = \max\left(\frac{v_{peak}}{V''}, \sqrt{\frac{A}{A''}}\right)'
    result: >-
      = \max\left(\frac{ {{- profile.peak_velocity | tex -}} }{ {{- V2 | tex -}} },
      \sqrt{\frac{ {{- A | tex -}} }{ {{- A2 | tex -}} }}\right) = \max({{ factor.k_velocity | tex }},
      {{ factor.k_acceleration | tex }}) = {{ k | tex }}
  - title: Scaled profile
    formula: "T' = kT,\\quad T_s' = k T_s,\\quad v' = v_{peak}/k,\\quad a' = A/k^2"
    result: >-
      T' = {{ T_new | tex }}\ \mathrm{s},\ T_s' = {{ Ts_new | tex }}\ \mathrm{s},\ v' = {{ cruise_new | tex }}\ \mathrm{deg/s},\
      a' = {{ scaled.peak_acceleration | tex }}\ \mathrm{deg/s^2}
  - title: Re-planned with the new bounds
    formula: >-
      T^* = \frac{L}{V'} + \frac{V'}{A'}\ \text{if}\ L > \frac{V'^2}{A'},\ \text{else}\ 2\sqrt{L/A'}
    result: >-
      \frac{V'^2}{A'} = {{ reach_new | tex }}{}^\circ:\ T^* = {{ T_replanned | tex }}\ \mathrm{s} \le T' = {{ T_new | tex }}\ \mathrm{s}
    note: Uniform scaling keeps the shape (the ratio of the phases); re-planning may use both new bounds fully.
