id: joint-cubic-quintic-rest-to-rest
title: Rest-to-rest cubic and quintic joint trajectories
topic: joint-trajectories
section: "9.1"
difficulty: 1
tags: [cubic, quintic, peak-velocity, peak-acceleration]
params:
  q_i: {integer: [-60, 60], step: 10}
  dq: {integer: [40, 120], step: 5}
  direction: {choice: [1, -1]}
  T: {choice: [1.5, 2, 2.5, 3, 4]}
  t_frac: {choice: [0.2, 0.3, 0.4, 0.6, 0.7, 0.8]}
compute:
  q_f: float(q_i + direction * dq)
  delta: float(direction * dq)                 # the signed displacement (dq is its size)
  t1: round(t_frac * T, 2)                     # printed on the sheet as is
  tau1: t1 / T
  cubic_law: trajectories.cubic(q_i, q_f, T)
  quintic_law: trajectories.quintic(q_i, q_f, T)
  cubic_peak_vel: cubic_law.peak_velocity
  cubic_peak_acc: cubic_law.peak_acceleration
  quintic_peak_vel: quintic_law.peak_velocity
  quintic_peak_acc: quintic_law.peak(2).magnitude
  quintic_peak_acc_time: quintic_law.peak(2).time   # erratum 32: not at the ends
  quintic_q_t1: quintic_law.position(t1)
  cubic_q_t1: cubic_law.position(t1)
checks:
  # the closed forms of eqs. 56 and 59 (erratum 32), against the library's exact peaks
  cubic_peaks: "isclose([cubic_peak_vel, cubic_peak_acc], [1.5 * dq / T, 6 * dq / T^2])"
  quintic_peaks: "isclose([quintic_peak_vel, quintic_peak_acc], [15 * dq / (8 * T), 10 * dq / (sqrt(3) * T^2)])"
  quintic_peak_instant: "isclose(quintic_peak_acc_time, T * (0.5 - sqrt(3) / 6))"
  quintic_position: "isclose(quintic_q_t1, q_i + delta * (6 * tau1^5 - 15 * tau1^4 + 10 * tau1^3))"
statement: |
  A revolute joint must move from $q_i = {{ q_i }}^\circ$ to $q_f = {{ q_f }}^\circ$
  in $T = {{ T }}\ \mathrm{s}$, starting and ending at rest. Two timing laws are
  compared: the rest-to-rest cubic polynomial and the rest-to-rest quintic polynomial
  (which also starts and ends with zero acceleration).
parts:
  a:
    prompt: With the cubic, the largest joint speed $|\dot q|$ during the motion.
    answer: cubic_peak_vel
    kind: number
    unit: deg/s
    points: 2
  b:
    prompt: With the cubic, the largest $|\ddot q|$ during the motion.
    answer: cubic_peak_acc
    kind: number
    unit: deg/s^2
    points: 2
  c:
    prompt: With the quintic, the largest $|\ddot q|$ during the motion.
    answer: quintic_peak_acc
    kind: number
    unit: deg/s^2
    points: 2
  d:
    prompt: With the quintic, the first instant at which $|\ddot q|$ reaches its largest value.
    answer: quintic_peak_acc_time
    kind: number
    unit: s
    points: 2
  e:
    prompt: With the quintic, the joint position at $t_1 = {{ t1 }}\ \mathrm{s}$.
    answer: quintic_q_t1
    kind: number
    unit: deg
    points: 2
    atol: 0.05
figures:
  - name: profiles
    kind: time-plot
    in: key
    caption: >-
      The two timing laws: position, velocity and acceleration against time; dotted, the
      instant $t_1$ of part e and the first peak of the quintic's acceleration (part d).
    data:
      t: "linspace(0, T, 201)"
      position: >-
        stack([trajectories.cubic(q_i, q_i + direction * dq, T).position(linspace(0, T, 201)),
               trajectories.quintic(q_i, q_i + direction * dq, T).position(linspace(0, T, 201))])
      velocity: >-
        stack([trajectories.cubic(q_i, q_i + direction * dq, T).velocity(linspace(0, T, 201)),
               trajectories.quintic(q_i, q_i + direction * dq, T).velocity(linspace(0, T, 201))])
      acceleration: >-
        stack([trajectories.cubic(q_i, q_i + direction * dq, T).acceleration(linspace(0, T, 201)),
               trajectories.quintic(q_i, q_i + direction * dq, T).acceleration(linspace(0, T, 201))])
      names: "['cubic', 'quintic']"
      position_unit: "'deg'"
      velocity_unit: "'deg/s'"
      acceleration_unit: "'deg/s^2'"
      marks: "[round(t_frac * T, 2), quintic_peak_acc_time]"
      mark_labels: "['t1', '']"
solution:
  - title: Doubly normalised cubic, rest to rest (eq. 56)
    formula: 'q(\tau) = q_i + \Delta q\,(3\tau^2 - 2\tau^3),\quad \tau = t/T'
    result: '\Delta q = {{ q_f | tex }} - ({{ q_i | tex }}) = {{ delta | tex }}{}^\circ,\quad T = {{ T | tex }}\ \mathrm{s}'
  - title: 'Cubic: peak velocity at the midpoint'
    formula: '\dot q = \frac{6\Delta q}{T}(\tau - \tau^2),\quad |\dot q|_{max} = \frac{3|\Delta q|}{2T}\ (\tau = 1/2)'
    result: '= \frac{3 \cdot {{ dq | tex -}} }{2 \cdot {{ T | tex -}} } = {{ cubic_peak_vel | tex }}\ \mathrm{deg/s}'
  - title: 'Cubic: peak acceleration at the ends'
    formula: '\ddot q = \frac{6\Delta q}{T^2}(1 - 2\tau),\quad |\ddot q|_{max} = \frac{6|\Delta q|}{T^2}\ (\tau = 0, 1)'
    result: '= \frac{6 \cdot {{ dq | tex -}} }{ {{- T | tex }}^2} = {{ cubic_peak_acc | tex }}\ \mathrm{deg/s^2}'
    note: The acceleration jumps from 0 to this value at the start (erratum 29).
  - title: Doubly normalised quintic, rest to rest (eq. 59)
    formula: 'q(\tau) = q_i + \Delta q\,(6\tau^5 - 15\tau^4 + 10\tau^3)'
    result: '|\dot q|_{max} = \frac{15|\Delta q|}{8T} = {{ quintic_peak_vel | tex }}\ \mathrm{deg/s}\ (\tau = 1/2)'
  - title: 'Quintic: peak acceleration where the jerk vanishes (erratum 32)'
    formula: '\dddot q \propto 1 - 6\tau + 6\tau^2 = 0 \Rightarrow \tau = \tfrac12 \mp \tfrac{\sqrt3}{6},\quad |\ddot q|_{max} = \frac{10|\Delta q|}{\sqrt3\,T^2}'
    result: '= \frac{10 \cdot {{ dq | tex -}} }{\sqrt3 \cdot {{ T | tex }}^2} = {{ quintic_peak_acc | tex }}\ \mathrm{deg/s^2}\ \text{first at}\ t = {{ T | tex }}\left(\tfrac12 - \tfrac{\sqrt3}{6}\right) = {{ quintic_peak_acc_time | tex }}\ \mathrm{s}'
  - title: 'Quintic position at $t_1 = {{ t1 | tex }}$ s'
    formula: 'q(t_1) = q_i + \Delta q\,(6\tau_1^5 - 15\tau_1^4 + 10\tau_1^3),\ \tau_1 = t_1/T'
    result: '\tau_1 = {{ tau1 | tex }},\quad q(t_1) = {{ quintic_q_t1 | tex }}{}^\circ\quad (\text{cubic: } {{ cubic_q_t1 | tex }}{}^\circ)'
