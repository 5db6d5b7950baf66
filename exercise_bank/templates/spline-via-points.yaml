id: spline-via-points
title: Cubic spline through via points
topic: joint-trajectories
section: "9.1"
difficulty: 3
tags: [spline, via-points, continuity]
params:
  q0: {integer: [-60, 60], step: 10}
  d1: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  d2: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  d3: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  h1: {choice: [1, 1.5, 2, 2.5]}
  h2: {choice: [1, 1.5, 2, 2.5]}
  h3: {choice: [1, 1.5, 2, 2.5]}
  seg: {integer: [1, 3]}
  frac: {choice: [0.25, 0.5, 0.75]}
compute:
  q1: float(q0 + d1)
  q2: q1 + d2
  q3: q2 + d3
  t1: float(h1)
  t2: t1 + h2
  t3: t2 + h3
  knots: "[q0, q1, q2, q3]"
  times: "[0, t1, t2, t3]"
  hs: "[h1, h2, h3]"
  ts: round(times[seg - 1] + frac * hs[seg - 1], 3)   # an instant inside segment seg
  x_seg: ts - times[seg - 1]
  spline: splines.cubic_spline(times, knots, v0=0.0, vf=0.0)
  velocities: spline.knot_velocities
  knot_velocities: velocities[1:3]
  acc_start: spline.acceleration(0.0)
  q_t: spline.position(ts)
  vel_t: spline.velocity(ts)
  acc_t: spline.acceleration(ts)
  # the right-hand sides of the two continuity equations, and the segment's cubic of the worked steps
  rhs: >-
    [3 * (h1 / h2 * (q2 - q1) + h2 / h1 * (q1 - q0)), 3 * (h2 / h3 * (q3 - q2) + h3 / h2 * (q2 - q1))]
  slope: (knots[seg] - knots[seg - 1]) / hs[seg - 1]
  c2: (3 * slope - 2 * velocities[seg - 1] - velocities[seg]) / hs[seg - 1]
  c3: (velocities[seg - 1] + velocities[seg] - 2 * slope) / hs[seg - 1]^2
checks:
  continuity_equations: "isclose([[2 * (h1 + h2), h1], [h3, 2 * (h2 + h3)]] @ knot_velocities, rhs)"
  segment_cubic: >-
    isclose([q_t, vel_t, acc_t], [knots[seg - 1] + velocities[seg - 1] * x_seg + c2 * x_seg^2 + c3 * x_seg^3,
    velocities[seg - 1] + 2 * c2 * x_seg + 3 * c3 * x_seg^2, 2 * c2 + 6 * c3 * x_seg])
  at_rest_at_the_ends: "isclose([velocities[0], velocities[3], spline.position(t3)], [0, 0, q3])"
statement: |
  A joint must pass through the following via points at the given times, starting and
  ending at rest:

  | knot | 0 | 1 | 2 | 3 |
  |---|---|---|---|---|
  | $t_k$ [s] | 0 | {{ t1 }} | {{ t2 }} | {{ t3 }} |
  | $q_k$ [deg] | {{ q0 }} | {{ q1 }} | {{ q2 }} | {{ q3 }} |

  The trajectory is a cubic spline: a cubic polynomial on each interval, with position,
  velocity and acceleration continuous at the interior knots 1 and 2, and
  $\dot q(0) = \dot q(t_3) = 0$.
parts:
  a:
    prompt: The velocities at the interior knots, as a vector $(\dot q(t_1), \dot q(t_2))$.
    answer: knot_velocities
    kind: vector
    unit: deg/s
    points: 3
    atol: 0.05
  b:
    prompt: The acceleration $\ddot q(0)$ at $t = 0$, with its sign.
    answer: acc_start
    kind: number
    unit: deg/s^2
    points: 2
    atol: 0.1
  c:
    prompt: The position at $t = {{ ts }}\ \mathrm{s}$.
    answer: q_t
    kind: number
    unit: deg
    points: 2
    atol: 0.05
  d:
    prompt: The velocity $\dot q$ at $t = {{ ts }}\ \mathrm{s}$, with its sign.
    answer: vel_t
    kind: number
    unit: deg/s
    points: 1
    atol: 0.05
  e:
    prompt: The acceleration $\ddot q$ at $t = {{ ts }}\ \mathrm{s}$, with its sign.
    answer: acc_t
    kind: number
    unit: deg/s^2
    points: 2
    atol: 0.1
solution:
  - title: >-
      Each segment is a cubic with given end positions and velocities; the interior velocities make
      the acceleration continuous
    formula: >-
      h_k v_{k-1} + 2(h_{k-1} + h_k) v_k + h_{k-1} v_{k+1} =
      3\left(\frac{h_{k-1}}{h_k}(q_{k+1} - q_k) + \frac{h_k}{h_{k-1}}(q_k - q_{k-1})\right)
    result: 'h = ({{ h1 | tex }}, {{ h2 | tex }}, {{ h3 | tex }})\ \mathrm{s},\ v_0 = v_3 = 0'
  - title: The two equations (knots 1 and 2)
    formula: >-
      \begin{bmatrix} {{ (2 * (h1 + h2)) | tex }} & {{ h1 | tex }} \\ {{ h3 | tex }} & {{ (2 * (h2 + h3)) | tex }}
      \end{bmatrix}\begin{bmatrix} v_1 \\ v_2 \end{bmatrix} = {{ rhs | tex }}
    result: 'v_1 = {{ knot_velocities[0] | tex }},\ v_2 = {{ knot_velocities[1] | tex }}\ \mathrm{deg/s}'
  - title: Acceleration at the start (first segment)
    formula: '\ddot q(0) = \frac{6(q_1 - q_0)}{h_1^2} - \frac{4 v_0 + 2 v_1}{h_1}'
    # a negative factor of a product in parentheses
    result: >-
      = \frac{6 \cdot {{ (d1 | tex) if d1 >= 0 else "(" ~ (d1 | tex) ~ ")" -}} }{ {{- h1 | tex }}^2} -
      \frac{2 \cdot {{ (knot_velocities[0] | tex) if knot_velocities[0] >= 0 else "(" ~ (knot_velocities[0] | tex) ~ ")" -}}
      }{ {{- h1 | tex -}} } = {{ acc_start | tex }}\ \mathrm{deg/s^2}
  - title: 'Segment {{ seg }} at $t = {{ ts | tex }}$ s ($x = t - t_{{ seg - 1 }} = {{ x_seg | tex }}$)'
    formula: >-
      q = q_k + v_k x + c_2 x^2 + c_3 x^3,\ c_2 = \frac{3 s_k - 2 v_k - v_{k+1}}{h},\
      c_3 = \frac{v_k + v_{k+1} - 2 s_k}{h^2},\ s_k = \frac{q_{k+1} - q_k}{h}
    result: >-
      q = {{ q_t | tex }}{}^\circ,\ \dot q = {{ vel_t | tex }}\ \mathrm{deg/s},\ \ddot q = 2c_2 + 6c_3 x =
      {{ acc_t | tex }}\ \mathrm{deg/s^2}
