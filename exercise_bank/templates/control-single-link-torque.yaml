id: control-single-link-torque
title: Torque of a single link driven through a reduction
topic: kinematic-control
section: "11.1"
difficulty: 1
tags: [single-link, reflected-inertia, gravity, motor-torque]
params:
  I_c: {real: [0.02, 0.2], step: 0.01}
  m: {real: [2.0, 6.0], step: 0.5}
  d: {real: [0.1, 0.3], step: 0.05}
  I_m: {choice: [1.0e-5, 2.0e-5, 5.0e-5, 1.0e-4]}
  n_r: {choice: [80, 100, 120, 160]}
  q_deg: {integer: [15, 165], step: 15}
  q_ddot: {real: [1.0, 10.0], step: 0.5}
  tau_max: {real: [0.3, 1.0], step: 0.05}
constraints: ["n_r * tau_max > 9.81 * m * d * sin(q_deg * (pi / 180))"]   # the motor overcomes gravity at q
compute:
  g0: 9.81
  q: q_deg * (pi / 180)
  M: control.single_link_inertia(I_c, I_m, n_r, mass=m, com_distance=d, about='com')   # erratum 43
  g_q: float(control.single_link_gravity_torque(q, m, d, g0, 'down'))
  tau: float(control.single_link_torque(q, q_ddot, M, m, d, g0, 'down'))   # eq. 77
  tau_link_only: tau - n_r^2 * I_m * q_ddot      # the torque on the link alone, rotor left out (a predicted mistake)
  tau_m: tau / n_r
  acc_max: (n_r * tau_max - g_q) / M
statement: |
  A link of mass $m = {{ m }}\ \mathrm{kg}$ rotates in a vertical plane about a horizontal
  joint axis. Its centre of mass is at $d = {{ d }}\ \mathrm{m}$ from the axis and its
  inertia about the centre of mass (around an axis parallel to the joint axis) is
  $I_c = {{ I_c }}\ \mathrm{kg\,m^2}$. It is driven by a motor with rotor inertia
  $I_m = {{ I_m | tex }}\ \mathrm{kg\,m^2}$ through an ideal reduction with ratio
  $n_r = {{ n_r }}$ (motor speed over link speed). The angle $q$ is measured from the
  downward vertical; $g_0 = 9.81\ \mathrm{m/s^2}$. Friction is negligible.
parts:
  a:
    prompt: The total inertia $M$ seen at the link side of the reduction.
    answer: M
    kind: number
    unit: kg m^2
    points: 2
    mistakes:
      - answer: I_c + I_m + m * d * d
        feedback: >-
          The motor inertia is seen through the reduction as n_r^2 I_m, and I_c is about the centre of mass: M = I_c + m d^2 + n_r^2 I_m.
      - answer: I_c + n_r * n_r * I_m
        feedback: >-
          I_c is the inertia about the centre of mass: move it to the joint axis by adding m d^2 (Steiner).
  b:
    prompt: >-
      The gravity torque $g(q)$ at $q = {{ q_deg }}^\circ$: the gravity term of the joint's model
      $\tau = M\ddot q + g(q)$ (eq. 77).
    answer: g_q
    kind: number
    unit: N m
    points: 1
    alternatives:
      - answer: -g_q
        feedback: >-
          taking the torque gravity exerts on the link, $-m g_0 d \sin q$. The model's term $g(q)$ is its
          opposite, the torque that balances gravity, $+m g_0 d \sin q$: that is the one to add in
          $\tau = M\ddot q + g(q)$.
  c:
    prompt: >-
      The torque $\tau = n_r \tau_m$ that the motor must deliver, referred to the link side of the
      reduction (it accelerates the rotor too), at $q = {{ q_deg }}^\circ$ for
      $\ddot q = {{ q_ddot }}\ \mathrm{rad/s^2}$.
    answer: tau
    kind: number
    unit: N m
    points: 2
    mistakes:
      - answer: tau_link_only
        feedback: >-
          This is the torque on the link alone: the motor also accelerates its rotor, whose inertia is seen
          at the link side as n_r^2 I_m, so tau = M q_ddot + g(q) with M = I_c + m d^2 + n_r^2 I_m.
  d:
    prompt: The torque $\tau_m$ the motor must deliver for this motion, on its own shaft.
    answer: tau_m
    kind: number
    unit: N m
    points: 1
  e:
    prompt: >-
      If the motor torque is limited to ${{ tau_max }}\ \mathrm{N\,m}$, the largest
      (positive) acceleration $\ddot q$ the link can have at $q = {{ q_deg }}^\circ$.
    answer: acc_max
    kind: number
    unit: rad/s^2
    points: 2
solution:
  - title: Link-side inertia (erratum 43)
    formula: 'M = I_c + m d^2 + n_r^2 I_m'
    result: '= {{ I_c | tex }} + {{ m | tex }} \cdot {{ d | tex }}^2 + {{ n_r | tex }}^2 \cdot {{ I_m | tex }} = {{ M | tex }}\ \mathrm{kg\,m^2}'
    note: >-
      The motor inertia is reflected through the square of the reduction ratio; m d^2 moves the link
      inertia from its centre of mass to the joint axis.
  - title: Gravity torque (q from the downward vertical)
    formula: 'g(q) = m g_0 d \sin q'
    result: '= {{ m | tex }} \cdot {{ g0 | tex }} \cdot {{ d | tex }} \cdot \sin({{ q_deg | tex }}{}^\circ) = {{ g_q | tex }}\ \mathrm{N\,m}'
  - title: Joint torque (eq. 77)
    formula: '\tau = M\ddot q + g(q)'
    result: '= {{ M | tex }} \cdot {{ q_ddot | tex }} + {{ g_q | tex }} = {{ tau | tex }}\ \mathrm{N\,m}'
  - title: Motor torque
    formula: '\tau_m = \tau / n_r'
    result: '= {{ tau | tex }} / {{ n_r | tex }} = {{ tau_m | tex }}\ \mathrm{N\,m}'
  - title: Largest acceleration at q
    formula: '\ddot q_{max} = \frac{n_r \tau_{max} - g(q)}{M}'
    result: '= \frac{ {{- n_r | tex }} \cdot {{ tau_max | tex }} - {{ g_q | tex -}} }{ {{- M | tex -}} } = {{ acc_max | tex }}\ \mathrm{rad/s^2}'
checks:
  tau_max gives acc_max: >-
    abs(control.single_link_torque(q, acc_max, M, m, d, g0) / n_r - tau_max)
    <= 1e-12 * max(abs(control.single_link_torque(q, acc_max, M, m, d, g0) / n_r), tau_max)
