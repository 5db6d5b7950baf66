id: trapezoid-minimum-time
title: Minimum-time bang-bang or bang-coast-bang joint motion
topic: joint-trajectories
section: "9.2.5"
difficulty: 2
tags: [bang-bang, trapezoidal, coast-phase, minimum-time]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 150], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [60, 75, 90, 120]}
  r: {choice: [0.5, 0.65, 0.8, 1.3, 1.6, 2, 2.5]}
  t_frac: {choice: [0.15, 0.3, 0.45, 0.6, 0.8, 0.9]}
compute:
  q_f: float(q_i + direction * dq)
  delta: float(direction * dq)                 # the signed displacement (dq is its size)
  A_raw: r * V * V / dq                        # L A / V^2 = r: never close to 1, the profile type is clear
  A: round(A_raw, 1 - floor(log10(A_raw)))     # printed: two significant figures
  profile: trajectories.trapezoidal(delta, V, A, q_i)
  coast: trajectories.has_coast_phase(dq, V, A)   # eq. 61, erratum 33
  Ts: profile.Ts
  Tc: profile.Tc
  T: profile.T
  peak_vel: profile.peak_velocity
  t1: round(t_frac * T, 2)                     # printed on the sheet as is
  q_t1: profile.position(t1)
  V2_over_A: V * V / A
checks:
  # the closed forms of the minimum-time profile (errata 33, 35, 37-38) and of its positions (errata 34, 36)
  closed_forms: >-
    isclose([Ts, T, Tc, peak_vel], [V / A, dq / V + V / A, dq / V - V / A, V] if coast
    else [sqrt(dq / A), 2 * sqrt(dq / A), 0, sqrt(dq * A)])
  profile_type_clear: "abs(dq * A / V^2 - 1) > 0.1"
  position: >-
    isclose(q_t1, q_i + direction * A * t1^2 / 2 if t1 < Ts
    else (q_i + direction * V * (t1 - Ts / 2) if t1 < T - Ts else q_f - direction * A * (T - t1)^2 / 2))
statement: |
  A joint must move from $q_i = {{ q_i }}^\circ$ to $q_f = {{ q_f }}^\circ$, at rest at
  both ends, in minimum time, with $|\dot q| \le V = {{ V }}\ \mathrm{deg/s}$ and
  $|\ddot q| \le A = {{ A }}\ \mathrm{deg/s^2}$. The acceleration may be discontinuous:
  the minimum-time profile is a bang-bang or a bang-coast-bang (trapezoidal velocity)
  profile.
parts:
  a:
    prompt: Does the minimum-time profile have a coast phase (yes or no)?
    answer: coast
    kind: boolean
    points: 1
  b:
    prompt: The duration $T_s$ of the acceleration phase.
    answer: Ts
    kind: number
    unit: s
    points: 2
  c:
    prompt: The minimum motion time $T$.
    answer: T
    kind: number
    unit: s
    points: 2
  d:
    prompt: The joint position at $t_1 = {{ t1 }}\ \mathrm{s}$.
    answer: q_t1
    kind: number
    unit: deg
    points: 3
    atol: 0.05
  e:
    prompt: The largest joint speed $|\dot q|$ reached during the motion.
    answer: peak_vel
    kind: number
    unit: deg/s
    points: 2
figures:
  - name: profile
    kind: time-plot
    in: key
    caption: >-
      The minimum-time motion: position, velocity and acceleration of the joint; dashed, the
      bounds $\pm V$ and $\pm A$; dotted, the switching instants.
    data:
      t: "linspace(0, T, 301)"
      position: "trajectories.trapezoidal(direction * dq, V, peak_vel / Ts, q_i).position(linspace(0, T, 301))"
      velocity: "trajectories.trapezoidal(direction * dq, V, peak_vel / Ts, q_i).velocity(linspace(0, T, 301))"
      acceleration: "trajectories.trapezoidal(direction * dq, V, peak_vel / Ts, q_i).acceleration(linspace(0, T, 301))"
      names: "['q']"
      position_unit: "'deg'"
      velocity_unit: "'deg/s'"
      acceleration_unit: "'deg/s^2'"
      velocity_bound: V
      acceleration_bound: "peak_vel / Ts"
      marks: "[Ts, T - Ts] if coast else [Ts]"
      mark_labels: "['Ts', 'T - Ts'] if coast else ['Ts']"
solution:
  - title: Coast test (eq. 61, erratum 33)
    formula: '\text{coast phase} \iff L > \frac{V^2}{A}'
    result: >-
      L = {{ dq | tex }}{}^\circ,\ \frac{V^2}{A} = \frac{ {{- V | tex }}^2}{ {{- A | tex -}} } = {{ V2_over_A | tex }}{}^\circ\ \Rightarrow\
      \text{ {{- "bang-coast-bang" if coast else "bang-bang (no coast)" -}} }
  - title: Switch time (eq. 68)
    formula: 'T_s = \frac{V}{A}'
    result: '= \frac{ {{- V | tex -}} }{ {{- A | tex -}} } = {{ Ts | tex }}\ \mathrm{s}'
    when: coast
  - title: Total and coast time (errata 37-38)
    formula: 'T = \frac{L}{V} + \frac{V}{A},\quad T_c = T - 2T_s'
    result: 'T = {{ (dq / V) | tex }} + {{ (V / A) | tex }} = {{ T | tex }}\ \mathrm{s},\quad T_c = {{ Tc | tex }}\ \mathrm{s}'
    when: coast
  - title: Peak velocity
    formula: '|\dot q|_{max} = V'
    result: '= {{ V | tex }}\ \mathrm{deg/s}'
    when: coast
  - title: 'Bang-bang: half the distance accelerating (erratum 35)'
    formula: 'T_s = \sqrt{\frac{L}{A}},\quad T = 2T_s = \sqrt{\frac{4L}{A}}'
    result: 'T_s = \sqrt{\frac{ {{- dq | tex -}} }{ {{- A | tex -}} }} = {{ Ts | tex }}\ \mathrm{s},\quad T = {{ T | tex }}\ \mathrm{s},\quad T_c = 0'
    when: not coast
  - title: Peak velocity (at T/2, below V)
    formula: '|\dot q|_{max} = A T_s = \sqrt{L A}'
    result: '= {{ peak_vel | tex }}\ \mathrm{deg/s} < {{ V | tex }}'
    when: not coast
  - title: 'Position at $t_1 = {{ t1 | tex }}$ s (accelerating; errata 34, 36)'
    formula: 'q = q_i + s\,\frac{A t_1^2}{2},\quad s = \mathrm{sign}(\Delta q)'
    result: 's = {{ direction }}:\ q(t_1) = {{ q_t1 | tex }}{}^\circ'
    when: t1 < Ts
  - title: 'Position at $t_1 = {{ t1 | tex }}$ s (coasting; errata 34, 36)'
    formula: 'q = q_i + s\,V\left(t_1 - \frac{T_s}{2}\right),\quad s = \mathrm{sign}(\Delta q)'
    result: 's = {{ direction }}:\ q(t_1) = {{ q_t1 | tex }}{}^\circ'
    when: Ts <= t1 < T - Ts
  - title: 'Position at $t_1 = {{ t1 | tex }}$ s (decelerating; errata 34, 36)'
    formula: 'q = q_f - s\,\frac{A (T - t_1)^2}{2},\quad s = \mathrm{sign}(\Delta q)'
    result: 's = {{ direction }}:\ q(t_1) = {{ q_t1 | tex }}{}^\circ'
    when: t1 >= T - Ts and t1 >= Ts
