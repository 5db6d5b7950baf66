id: orientation-euler-planning
title: Orientation planning by interpolating Euler or RPY angles
topic: cartesian-trajectories
section: "10.4.1"
difficulty: 3
tags: [orientation, euler-angles, rpy, angular-velocity, quintic]
params:
  seq: {choice: [RPY, ZYZ]}
  a1_A: {integer: [-30, 30], step: 10}
  a2_A: {integer: [20, 50], step: 10}
  a3_A: {integer: [-30, 30], step: 10}
  a1_B: {integer: [40, 90], step: 10}
  a2_B: {integer: [-20, 10], step: 10}
  a3_B: {integer: [30, 80], step: 10}
  T: {real: [1.0, 4.0], step: 0.5}
  frac: {choice: [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8]}
compute:
  rpy: seq == 'RPY'
  seq_text: "'roll, pitch, yaw about the fixed axes x, y, z' if rpy else seq + ' Euler angles (moving axes)'"
  names_tex: r'(\alpha, \beta, \gamma)' if rpy else r'(\varphi, \theta, \psi)'
  formula_tex: r'R = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)' if rpy else r'R = R_z(\varphi)\,R_y(\theta)\,R_z(\psi)'
  phi_A: "[a1_A, a2_A, a3_A] * (pi / 180)"
  phi_B: "[a1_B, a2_B, a3_B] * (pi / 180)"
  timing: trajectories.quintic(0.0, 1.0, T)
  orient: cartesian.EulerOrientation(seq, phi_A, phi_B, timing)
  t1: frac * T
  sigma: float(timing.position(t1))
  sigma_dot: float(timing.velocity(t1))
  phi1: orient.angles(t1)
  # the answers have their round-off residues (|x| < 1e-12) as exact zeros:
  # x * sign(floor(|x| / 1e-12)) + 0.0
  deg1: phi1 / (pi / 180)
  angles_t1: deg1 * sign(floor(abs(deg1) / 1e-12)) + 0.0
  rates: orient.angle_rates(t1)
  rates_t1: rates * sign(floor(abs(rates) / 1e-12)) + 0.0
  omega: orient.angular_velocity(t1)                   # T(phi) phi_dot
  omega_t1: omega * sign(floor(abs(omega) / 1e-12)) + 0.0
  R1: orient.rotation(t1)
  R_t1: R1 * sign(floor(abs(R1) / 1e-12)) + 0.0
  Tm: rotations.euler_rate_matrix(seq, phi1)
  T_phi1: Tm * sign(floor(abs(Tm) / 1e-12)) + 0.0
statement: |
  The orientation of a tool is described by {{ seq_text }}
  ${{ names_tex }}$, with ${{ formula_tex }}$. It must change, starting and ending at rest, from
  ${{ names_tex }}_A = ({{ a1_A }}^\circ,\ {{ a2_A }}^\circ,\ {{ a3_A }}^\circ)$ to
  ${{ names_tex }}_B = ({{ a1_B }}^\circ,\ {{ a2_B }}^\circ,\ {{ a3_B }}^\circ)$ in
  $T = {{ T }}\ \mathrm{s}$. Each angle is interpolated with the same quintic timing law,
  $\phi(t) = \phi_A + (\phi_B - \phi_A)\,\sigma(t)$ with
  $\sigma = 6\tau^5 - 15\tau^4 + 10\tau^3$, $\tau = t/T$. Consider the instant
  $t_1 = {{ t1 }}\ \mathrm{s}$.
parts:
  a:
    prompt: "The three angles ${{ names_tex }}$ at $t_1$ (a vector, in degrees)."
    answer: angles_t1
    kind: vector
    unit: deg
    points: 1
    atol: 0.05
  b:
    prompt: "Their time derivatives at $t_1$ (a vector)."
    answer: rates_t1
    kind: vector
    unit: rad/s
    points: 2
    atol: 0.002
  c:
    prompt: "The angular velocity $\\omega(t_1)$ of the tool, with components in the base frame (a vector)."
    answer: omega_t1
    kind: vector
    unit: rad/s
    points: 3
    atol: 0.003
    mistakes:
      - answer: rates_t1
        feedback: >-
          These are the time derivatives of the angles, not the angular velocity: omega = T(phi) phi_dot, whose columns are the successive rotation axes.
  d:
    prompt: The rotation matrix $R(t_1)$ of the tool.
    answer: R_t1
    kind: rotation
    points: 2
solution:
  - title: Normalised law at $t_1 = {{ t1 | tex }}\ \mathrm{s}$, $\tau_1 = {{ frac | tex }}$
    formula: '\sigma = 6\tau^5 - 15\tau^4 + 10\tau^3,\quad \dot\sigma = \frac{30}{T}\tau^2(1-\tau)^2'
    result: '\quad\Rightarrow\quad \sigma = {{ sigma | tex }},\quad \dot\sigma = {{ sigma_dot | tex }}\ \mathrm{s^{-1}}'
  - title: Angles
    formula: '\phi(t_1) = \phi_A + (\phi_B - \phi_A)\,\sigma'
    result: '= {{ angles_t1 | tex }}{}^\circ'
  - title: Angle rates
    formula: '\dot\phi = (\phi_B - \phi_A)\,\dot\sigma'
    result: '= {{ rates_t1 | tex }}\ \mathrm{rad/s}'
  - title: Angular velocity (base frame)
    formula: '\omega = T(\phi)\,\dot\phi'
    result: '\quad\Rightarrow\quad T(\phi_1) = {{ T_phi1 | tex }},\quad \omega = {{ omega_t1 | tex }}\ \mathrm{rad/s}'
  - title: Orientation at $t_1$
    formula: '{{ formula_tex }}'
    result: '\quad\Rightarrow\quad R(t_1) = {{ R_t1 | tex }}'
checks:
  R(T) = R(phi_B): isclose(orient.rotation(T), rotations.matrix_from_euler(seq, phi_B), 1e-12)
  R(t1) = R(phi(t1)): isclose(R_t1, rotations.matrix_from_euler(seq, phi1), 1e-12)
