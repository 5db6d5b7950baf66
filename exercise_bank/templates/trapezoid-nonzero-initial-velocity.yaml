id: trapezoid-nonzero-initial-velocity
title: Minimum-time stop at a target from a moving start
topic: joint-trajectories
section: "9.2"
difficulty: 2
tags: [bang-coast-bang, trapezoidal, minimum-time, initial-velocity]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 150], step: 5}
  direction: {choice: [1, -1]}
  V: {choice: [60, 75, 90, 120]}
  f0: {choice: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7]}
  # r > 1: the free peak speed sqrt(A dq + v0^2/2) exceeds V (a coast phase); r < 1: it does not
  r: {choice: [0.6, 0.75, 1.5, 2, 2.5]}
  A: {derived: "max(round(r * (V^2 - (f0 * V)^2 / 2) / dq / 5) * 5, 5)"}
compute:
  v0: "f0 * V"
  q_f: "q_i + direction * dq"
  prof: "trajectories.trapezoidal_from_velocity(direction * dq, direction * v0, V, A, q0=q_i)"
  coast: "prof.has_coast"
  t1: "prof.T1"
  t2: "prof.T1 + prof.Tc"
  T: "prof.T"
  v_peak: "abs(prof.v_peak)"
  v_free: "sqrt(A * dq + v0^2 / 2)"
  d_acc: "(v_peak^2 - v0^2) / (2 * A)"
  d_dec: "v_peak^2 / (2 * A)"
  T_rest: "trajectories.trapezoidal_minimum_time(dq, V, A)"
  t1_rest: "V / A if coast else sqrt(dq / A)"
  d_brake: "v0^2 / (2 * A)"
statement: |
  A revolute joint passes through $q_i = {{ q_i }}^\circ$ at $t = 0$ with velocity
  $\dot q(0) = {{ direction * v0 }}\ \mathrm{deg/s}$ (towards the target). It must stop at
  $q_f = {{ q_f }}^\circ$, at rest, in minimum time, with $|\dot q| \le V = {{ V }}\ \mathrm{deg/s}$
  and $|\ddot q| \le A = {{ A }}\ \mathrm{deg/s^2}$. The acceleration may be discontinuous: the
  minimum-time motion accelerates at $A$ (towards the target), possibly coasts at the
  speed $V$, then decelerates at $A$ to rest.
parts:
  a:
    prompt: Does the minimum-time motion have a coast phase at the speed $V$ (yes or no)?
    answer: coast
    kind: boolean
    points: 1
  b:
    prompt: The instant $t_1$ at which the acceleration phase ends.
    answer: t1
    kind: number
    unit: s
    points: 2
    mistakes:
      - answer: t1_rest
        feedback: >-
          This is the acceleration time of a motion that starts at rest; here the joint
          already moves at $\dot q(0)$, so it reaches its peak speed after
          $(v_{peak} - |\dot q(0)|)/A$.
  c:
    prompt: The instant $t_2$ at which the deceleration to rest begins.
    answer: t2
    kind: number
    unit: s
    points: 1
  d:
    prompt: The minimum motion time $T$.
    answer: T
    kind: number
    unit: s
    points: 2
    mistakes:
      - answer: T_rest
        feedback: >-
          This is the minimum time of a rest-to-rest motion over the same distance: the
          initial velocity saves part of the acceleration phase.
  e:
    prompt: The largest joint speed $|\dot q|$ reached during the motion.
    answer: v_peak
    kind: number
    unit: deg/s
    points: 1
    mistakes:
      - answer: sqrt(A * dq)
        feedback: >-
          This is the peak speed of a rest-to-rest bang-bang; from a moving start the
          distance gives $A\,|\Delta q| = v_{peak}^2 - \dot q(0)^2/2$.
solution:
  - title: Distance and braking check
    formula: '|\Delta q| = {{ dq }}^\circ,\quad \frac{\dot q(0)^2}{2A} = \frac{ {{- v0 | tex }}^2}{2 \cdot {{ A | tex -}} }'
    result: '= {{ d_brake | tex }}{}^\circ < |\Delta q|\ \text{(no overshoot: accelerate first)}'
  - title: Peak speed without the velocity bound
    formula: '\frac{v_p^2 - \dot q(0)^2}{2A} + \frac{v_p^2}{2A} = |\Delta q| \Rightarrow v_p = \sqrt{A|\Delta q| + \dot q(0)^2/2}'
    result: '= \sqrt{ {{- A | tex }} \cdot {{ dq }} + {{ v0 | tex }}^2/2} = {{ v_free | tex }}\ \mathrm{deg/s}'
  - title: Coast phase
    when: coast
    formula: 'v_p = {{ v_free | tex }} > V = {{ V }}\ \Rightarrow\ \text{coast at } V:\ t_1 = \frac{V - |\dot q(0)|}{A}'
    result: '= \frac{ {{- V }} - {{ v0 | tex -}} }{ {{- A | tex -}} } = {{ t1 | tex }}\ \mathrm{s}'
  - title: Start of the deceleration
    when: coast
    formula: 't_2 = t_1 + \frac{|\Delta q| - \frac{V^2 - \dot q(0)^2}{2A} - \frac{V^2}{2A}}{V}'
    result: '= {{ t1 | tex }} + \frac{ {{- dq }} - {{ d_acc | tex }} - {{ d_dec | tex -}} }{ {{- V -}} } = {{ t2 | tex }}\ \mathrm{s}'
  - title: No coast phase
    when: not coast
    formula: 'v_p = {{ v_free | tex }} \le V = {{ V }}\ \Rightarrow\ t_1 = t_2 = \frac{v_p - |\dot q(0)|}{A}'
    result: '= \frac{ {{- v_free | tex }} - {{ v0 | tex -}} }{ {{- A | tex -}} } = {{ t1 | tex }}\ \mathrm{s}'
  - title: Peak speed
    formula: 'v_{peak} = \min(v_p, V)'
    result: '= {{ v_peak | tex }}\ \mathrm{deg/s}'
  - title: Minimum time
    formula: 'T = t_2 + \frac{v_{peak}}{A}'
    result: '= {{ t2 | tex }} + \frac{ {{- v_peak | tex -}} }{ {{- A | tex -}} } = {{ T | tex }}\ \mathrm{s}'
checks:
  covers_the_distance: "abs((v0 + v_peak) / 2 * t1 + v_peak * (t2 - t1) + v_peak / 2 * (T - t2) - dq) < 1e-9 * dq"
  no_overshoot: "d_brake < dq"
  within_bounds: "v_peak <= V * (1 + 1e-12)"
degenerate:
  coast_too_short: "coast and t2 - t1 < 0.05 * T"
