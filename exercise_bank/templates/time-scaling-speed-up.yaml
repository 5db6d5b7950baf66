id: time-scaling-speed-up
title: Speeding up a conservative two-joint motion by uniform time scaling
topic: time-scaling
section: "12"
difficulty: 2
tags: [uniform-time-scaling, speed-up, cubic, quintic]
params:
  q1_i: {integer: [-90, 90], step: 10}
  q2_i: {integer: [-90, 90], step: 10}
  dq1: {choice: [-120, -90, -60, -45, 45, 60, 90, 120]}
  dq2: {choice: [-120, -90, -60, -45, 45, 60, 90, 120]}
  T: {choice: [2, 2.5, 3, 4]}
  # the bound met with equality after scaling (0: V1, 1: A1, 2: V2, 3: A2), the factor k,
  # and how far below k the other ratios stay
  limit: {integer: [0, 3]}
  k: {choice: [0.5, 0.55, 0.6, 0.7, 0.75, 0.8]}
  s1: {choice: [0.5, 0.6, 0.7, 0.8]}
  s2: {choice: [0.5, 0.6, 0.7, 0.8]}
  s3: {choice: [0.5, 0.6, 0.7, 0.8]}
  s4: {choice: [0.5, 0.6, 0.7, 0.8]}
  V1: {derived: "round(1.5 * abs(dq1) / T / (k if limit == 0 else k * s1))"}
  A1: {derived: "round(6 * abs(dq1) / T^2 / (k^2 if limit == 1 else (k * s2)^2))"}
  V2: {derived: "round(15 / 8 * abs(dq2) / T / (k if limit == 2 else k * s3))"}
  A2: {derived: "round(10 / sqrt(3) * abs(dq2) / T^2 / (k^2 if limit == 3 else (k * s4)^2))"}
compute:
  q1_f: "q1_i + dq1"
  q2_f: "q2_i + dq2"
  pk1: "trajectories.rest_to_rest_peaks(dq1, T, 'cubic')"
  pk2: "trajectories.rest_to_rest_peaks(dq2, T, 'quintic')"
  peak_vel: "[pk1[0], pk2[0]]"
  peak_acc: "[pk1[1], pk2[1]]"
  sc: "time_scaling.uniform_scaling(T, peak_vel, peak_acc, [V1, V2], [A1, A2])"
  k_v: "sc.k_velocity"
  k_a: "sc.k_acceleration"
  k_a_wrong: "max(peak_acc / [A1, A2])"
  factor: "sc.k"
  T_new: "sc.T_new"
  new_vel: "array(sc.peak_velocity)"
  new_acc: "array(sc.peak_acceleration)"
statement: |
  A 2R robot was planned to move from $q_i = ({{ q1_i }}, {{ q2_i }})^\circ$ to
  $q_f = ({{ q1_f }}, {{ q2_f }})^\circ$ in $T = {{ T }}\ \mathrm{s}$, at rest at both ends:
  joint 1 with a cubic, $q_1 = q_{1,i} + \Delta q_1 (3\tau^2 - 2\tau^3)$, joint 2 with a
  quintic, $q_2 = q_{2,i} + \Delta q_2 (10\tau^3 - 15\tau^4 + 6\tau^5)$, $\tau = t/T$. The
  joint bounds are $|\dot q_1| \le V_1 = {{ V1 }}\ \mathrm{deg/s}$,
  $|\ddot q_1| \le A_1 = {{ A1 }}\ \mathrm{deg/s^2}$, $|\dot q_2| \le V_2 = {{ V2 }}\ \mathrm{deg/s}$,
  $|\ddot q_2| \le A_2 = {{ A2 }}\ \mathrm{deg/s^2}$. The planned motion is well within them:
  it is to be made as fast as the bounds allow by uniform time scaling, the same path run in
  $T' = k T$ (so $k < 1$ speeds it up).
parts:
  a:
    prompt: >-
      The peak accelerations $(|\ddot q_1|_{max}, |\ddot q_2|_{max})$ of the planned motion,
      as a vector.
    answer: peak_acc
    kind: vector
    unit: deg/s^2
    points: 1
  b:
    prompt: >-
      The smallest factor $k_a$ that the acceleration bounds alone allow.
    answer: k_a
    kind: number
    points: 2
    mistakes:
      - answer: k_a_wrong
        feedback: >-
          Accelerations scale with $1/k^2$: the acceleration bound gives
          $k_a = \max_j \sqrt{|\ddot q_j|_{max} / A_j}$, with the square root (erratum 48).
  c:
    prompt: The scaling factor $k$ that makes the motion as fast as the bounds allow.
    answer: factor
    kind: number
    points: 2
    mistakes:
      - answer: "1"
        feedback: >-
          Clipping the factor at 1 only allows slowing down; a conservative motion is
          sped up with the same formula, which then gives $k < 1$ (erratum 49).
  d:
    prompt: The duration $T'$ of the scaled motion.
    answer: T_new
    kind: number
    unit: s
    points: 1
    mistakes:
      - answer: T / factor
        feedback: >-
          With $T' = k T$ and $k < 1$ the motion gets shorter: multiply by $k$, do not divide.
  e:
    prompt: >-
      The peak speeds $(|\dot q_1|_{max}, |\dot q_2|_{max})$ of the scaled motion, as a vector.
    answer: new_vel
    kind: vector
    unit: deg/s
    points: 2
    mistakes:
      - answer: peak_vel * factor
        feedback: >-
          Velocities scale with $1/k$: running the path in $kT$ divides them by $k$.
solution:
  - title: Peaks of the planned motion
    formula: >-
      |\dot q_1|_{max} = \frac{3|\Delta q_1|}{2T},\ |\ddot q_1|_{max} = \frac{6|\Delta q_1|}{T^2},\
      |\dot q_2|_{max} = \frac{15|\Delta q_2|}{8T},\ |\ddot q_2|_{max} = \frac{10|\Delta q_2|}{\sqrt3\,T^2}
    result: >-
      \;\Rightarrow\; |\dot q_1|_{max} = {{ peak_vel[0] | tex }},\ |\ddot q_1|_{max} = {{ peak_acc[0] | tex }},\
      |\dot q_2|_{max} = {{ peak_vel[1] | tex }},\ |\ddot q_2|_{max} = {{ peak_acc[1] | tex }}
  - title: Factor from the velocity bounds
    formula: 'k_v = \max\left(\frac{ {{- peak_vel[0] | tex -}} }{ {{- V1 -}} },\ \frac{ {{- peak_vel[1] | tex -}} }{ {{- V2 -}} }\right)'
    result: '= {{ k_v | tex }}'
  - title: Factor from the acceleration bounds
    formula: 'k_a = \max\left(\sqrt{\frac{ {{- peak_acc[0] | tex -}} }{ {{- A1 -}} }},\ \sqrt{\frac{ {{- peak_acc[1] | tex -}} }{ {{- A2 -}} }}\right)'
    result: '= {{ k_a | tex }}'
  - title: Scaling factor and new duration
    formula: 'k = \max(k_v, k_a) = {{ factor | tex }}\ \text{(the {{ sc.limit }} bound of joint {{ sc.joint + 1 }})},\quad T'' = k T'
    result: '= {{ factor | tex }} \cdot {{ T }} = {{ T_new | tex }}\ \mathrm{s}'
  - title: Peaks of the scaled motion
    formula: '|\dot q_j|'' = |\dot q_j| / k,\quad |\ddot q_j|'' = |\ddot q_j| / k^2'
    result: >-
      \;\Rightarrow\; |\dot q_j|' = ({{ new_vel[0] | tex }},\ {{ new_vel[1] | tex }})\ \mathrm{deg/s},\
      |\ddot q_j|' = ({{ new_acc[0] | tex }},\ {{ new_acc[1] | tex }})\ \mathrm{deg/s^2}
checks:
  speeds_up: "factor < 1"
  one_bound_tight: "abs(max(max(new_vel / [V1, V2]), max(new_acc / [A1, A2])) - 1) < 1e-9"
  the_designed_bound: "2 * sc.joint + (0 if sc.limit == 'velocity' else 1) == limit"
