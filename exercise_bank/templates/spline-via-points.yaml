id: spline-via-points
title: Cubic spline through via points
topic: joint-trajectories
section: "9.1"
difficulty: 3
solver: trajectories.spline_via_points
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
    prompt: The acceleration at $t = 0$.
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
    prompt: The velocity at $t = {{ ts }}\ \mathrm{s}$.
    answer: vel_t
    kind: number
    unit: deg/s
    points: 1
    atol: 0.05
  e:
    prompt: The acceleration at $t = {{ ts }}\ \mathrm{s}$.
    answer: acc_t
    kind: number
    unit: deg/s^2
    points: 2
    atol: 0.1
