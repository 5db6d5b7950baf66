id: time-scaling-via-points
title: Uniform time scaling of a trajectory through via points
topic: time-scaling
section: "12"
difficulty: 2
solver: scaling.multi_segment
tags: [uniform-time-scaling, via-points, speed-up, slow-down]
params:
  t_start: {choice: [0, 0.5, 1, 2]}
  q0: {integer: [-60, 60], step: 10}
  d1: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  d2: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  d3: {choice: [-60, -40, -30, -20, 20, 30, 40, 60]}
  h1: {choice: [0.5, 1, 1.5, 2]}
  h2: {choice: [0.5, 1, 1.5, 2]}
  h3: {choice: [0.5, 1, 1.5, 2]}
  limit: {integer: [0, 1]}
  k: {choice: [0.5, 0.6, 0.7, 0.8, 1.25, 1.4, 1.6, 2]}
  s: {choice: [0.5, 0.6, 0.7, 0.8]}
statement: |
  A joint moves through the via points below, stopping at each one: every interval is
  covered by a rest-to-rest cubic polynomial.

  | knot | 0 | 1 | 2 | 3 |
  |---|---|---|---|---|
  | $t_k$ [s] | {{ t0 }} | {{ t1 }} | {{ t2 }} | {{ t3 }} |
  | $q_k$ [deg] | {{ q0 }} | {{ q1 }} | {{ q2 }} | {{ q3 }} |

  The joint bounds are $|\dot q| \le V = {{ V }}\ \mathrm{deg/s}$ and
  $|\ddot q| \le A = {{ A }}\ \mathrm{deg/s^2}$. The whole trajectory is uniformly
  time-scaled (the start time $t_0$ is kept) so that it is as fast as the bounds allow.
parts:
  a:
    prompt: The largest joint speed $|\dot q|$ of the trajectory as planned.
    answer: peak_vel
    kind: number
    unit: deg/s
    points: 1
  b:
    prompt: The largest $|\ddot q|$ of the trajectory as planned.
    answer: peak_acc
    kind: number
    unit: deg/s^2
    points: 1
  c:
    prompt: The time scaling factor $k$ (durations are multiplied by $k$).
    answer: k
    kind: number
    points: 3
  d:
    prompt: The knot times after scaling, as a vector $(t_0', t_1', t_2', t_3')$.
    answer: knot_times
    kind: vector
    unit: s
    points: 2
  e:
    prompt: The largest $|\ddot q|$ of the scaled trajectory.
    answer: new_peak_acc
    kind: number
    unit: deg/s^2
    points: 2
