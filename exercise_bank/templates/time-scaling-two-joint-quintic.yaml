id: time-scaling-two-joint-quintic
title: Slowing down a two-joint quintic trajectory by uniform time scaling
topic: time-scaling
section: "12"
difficulty: 2
tags: [uniform-time-scaling, quintic, feasibility]
params:
  q1_i: {integer: [-90, 90], step: 10}
  q2_i: {integer: [-90, 90], step: 10}
  dq1: {choice: [-120, -90, -60, -40, 40, 60, 90, 120]}
  dq2: {choice: [-120, -90, -60, -40, 40, 60, 90, 120]}
  T: {choice: [0.8, 1, 1.2, 1.5]}
  # the bounds are derived: the bound number limit (0..3 = V1, A1, V2, A2) gets the target
  # factor k, the other three k s_j (s_j <= 0.8); each is rounded to two significant figures
  limit: {integer: [0, 3]}
  k: {choice: [1.2, 1.3, 1.5, 1.6, 1.8, 2, 2.4]}
  s1: {choice: [0.4, 0.5, 0.6, 0.7, 0.8]}
  s2: {choice: [0.4, 0.5, 0.6, 0.7, 0.8]}
  s3: {choice: [0.4, 0.5, 0.6, 0.7, 0.8]}
compute:
  q1_f: float(q1_i + dq1)
  q2_f: float(q2_i + dq2)
  plan: trajectories.JointTrajectory((trajectories.quintic(q1_i, q1_f, T), trajectories.quintic(q2_i, q2_f, T)))
  peak_vel: array(plan.peak_velocity)
  peak_acc: array(plan.peak_acceleration)
  targets: concat([s1, s2, s3][0:limit], [1.0], [s1, s2, s3][limit:])
  fV1: k * targets[0]                          # the target factors of V1, A1, V2, A2
  fA1: k * targets[1]
  fV2: k * targets[2]
  fA2: k * targets[3]
  V1: round(peak_vel[0] / fV1, 1 - floor(log10(peak_vel[0] / fV1)))
  A1: round(peak_acc[0] / fA1^2, 1 - floor(log10(peak_acc[0] / fA1^2)))
  V2: round(peak_vel[1] / fV2, 1 - floor(log10(peak_vel[1] / fV2)))
  A2: round(peak_acc[1] / fA2^2, 1 - floor(log10(peak_acc[1] / fA2^2)))
  factor: time_scaling.scaling_factor_for(plan, v_max=[V1, V2], a_max=[A1, A2])   # erratum 48
  k_scale: factor.k
  k_acc_ratios: sqrt(array(factor.acceleration_ratios))
  tight: "'abcd'[2 * factor.joint + (0 if factor.limit == 'velocity' else 1)]"   # the choice of part d
  scaled: time_scaling.time_scaled(plan, k_scale)
  T_new: scaled.T
  new_peak_vel: array(scaled.peak_velocity)
  new_peak_acc: array(scaled.peak_acceleration)
checks:
  quintic_peaks: "isclose(peak_vel, 15 * abs([dq1, dq2]) / (8 * T)) and isclose(peak_acc, 10 * abs([dq1, dq2]) / (sqrt(3) * T^2))"
  factor_closed_form: >-
    isclose(k_scale, max([peak_vel[0] / V1, sqrt(peak_acc[0] / A1), peak_vel[1] / V2, sqrt(peak_acc[1] / A2)]))
  tight_bound_named: >-
    tight == 'abcd'[argmax([peak_vel[0] / V1, sqrt(peak_acc[0] / A1), peak_vel[1] / V2, sqrt(peak_acc[1] / A2)])]
  slowed_down: "k_scale > 1.1 and isclose(T_new, k_scale * T)"
  scaled_within_bounds: "all(new_peak_vel <= [V1, V2] * (1 + 1e-12)) and all(new_peak_acc <= [A1, A2] * (1 + 1e-12))"
degenerate:
  # part d asks which bound is tight after the scaling: the second largest of the four
  # ratios must stay clear of k (the bounds are derived so the others are at most 0.8 k
  # before rounding them to two figures; this guards it)
  tight_bound_ambiguous: >-
    sort([peak_vel[0] / V1, sqrt(peak_acc[0] / A1), peak_vel[1] / V2, sqrt(peak_acc[1] / A2)])[2] > 0.99 * k_scale
statement: |
  A 2R robot was planned to move from $q_i = ({{ q1_i }}, {{ q2_i }})^\circ$ to
  $q_f = ({{ q1_f }}, {{ q2_f }})^\circ$ in $T = {{ T }}\ \mathrm{s}$, each joint with a
  rest-to-rest quintic polynomial (same $T$ for both). The joint bounds are
  $|\dot q_1| \le V_1 = {{ V1 }}\ \mathrm{deg/s}$, $|\ddot q_1| \le A_1 = {{ A1 }}\ \mathrm{deg/s^2}$,
  $|\dot q_2| \le V_2 = {{ V2 }}\ \mathrm{deg/s}$, $|\ddot q_2| \le A_2 = {{ A2 }}\ \mathrm{deg/s^2}$.
  The trajectory is to be made feasible by uniform time scaling, as fast as the bounds allow.
parts:
  a:
    prompt: The peak speeds $(|\dot q_1|_{max}, |\dot q_2|_{max})$ of the planned trajectory, as a vector.
    answer: peak_vel
    kind: vector
    unit: deg/s
    points: 2
  b:
    prompt: The peak accelerations $(|\ddot q_1|_{max}, |\ddot q_2|_{max})$ of the planned trajectory, as a vector.
    answer: peak_acc
    kind: vector
    unit: deg/s^2
    points: 2
  c:
    prompt: The time scaling factor $k$ (new duration $= k T$).
    answer: k_scale
    kind: number
    points: 3
  d:
    prompt: Which bound is met with equality after the scaling?
    answer: tight
    kind: choice
    choices: ["the velocity bound of joint 1", "the acceleration bound of joint 1", "the velocity bound of joint 2", "the acceleration bound of joint 2"]
    points: 1
  e:
    prompt: The duration of the scaled trajectory.
    answer: T_new
    kind: number
    unit: s
    points: 2
solution:
  - title: Peaks of the rest-to-rest quintics (eq. 59)
    formula: '|\dot q_i|_{max} = \frac{15 |\Delta q_i|}{8T},\quad |\ddot q_i|_{max} = \frac{10 |\Delta q_i|}{\sqrt3\,T^2}'
    result: '\;\Rightarrow\; |\dot q|_{max} = {{ peak_vel | tex }}\ \mathrm{deg/s},\quad |\ddot q|_{max} = {{ peak_acc | tex }}\ \mathrm{deg/s^2}'
  - title: 'Ratios to the bounds (erratum 48: accelerations scale with 1/k^2)'
    formula: 'k_{V,i} = \frac{|\dot q_i|_{max}}{V_i},\quad k_{A,i} = \sqrt{\frac{|\ddot q_i|_{max}}{A_i}}'
    result: 'k_V = {{ factor.velocity_ratios | tex }},\quad k_A = {{ k_acc_ratios | tex }}'
  - title: Scaling factor
    formula: 'k = \max_i(k_{V,i}, k_{A,i})'
    result: '= {{ k_scale | tex }}\ (\text{ {{- factor.limit }} of joint {{ factor.joint + 1 -}} })'
    note: 'k > 1: the trajectory must be slowed down.'
  - title: New duration and peaks (eqs. 102-104)
    formula: "T' = kT,\\quad \\dot q' = \\dot q / k,\\quad \\ddot q' = \\ddot q / k^2"
    result: >-
      T' = {{ k_scale | tex }} \cdot {{ T | tex }} = {{ (k_scale * T) | tex }}\ \mathrm{s},\
      |\dot q'| = {{ new_peak_vel | tex }},\ |\ddot q'| = {{ new_peak_acc | tex }}
