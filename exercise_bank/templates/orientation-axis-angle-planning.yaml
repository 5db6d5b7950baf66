id: orientation-axis-angle-planning
title: Position and orientation planning with the axis-angle method
topic: cartesian-trajectories
section: "10.4.2"
difficulty: 3
tags: [orientation, axis-angle, angular-velocity, rpy, cubic]
params:
  pA_x: {real: [0.3, 0.6], step: 0.05}
  pA_y: {real: [-0.3, 0.0], step: 0.05}
  pA_z: {real: [0.2, 0.5], step: 0.05}
  pB_x: {real: [0.3, 0.7], step: 0.05}
  pB_y: {real: [0.1, 0.4], step: 0.05}
  pB_z: {real: [0.2, 0.6], step: 0.05}
  roll_A: {integer: [-20, 20], step: 10}
  pitch_A: {integer: [-20, 20], step: 10}
  yaw_A: {integer: [-20, 20], step: 10}
  roll_B: {integer: [-20, 20], step: 10}
  pitch_B: {integer: [-20, 20], step: 10}
  yaw_B: {integer: [60, 110], step: 10}
  T: {real: [1.5, 4.0], step: 0.5}
  frac: {choice: [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8]}
# R_A tilted (not a rotation about z alone, nor the identity): with R_A = I, or R_A and
# R_B both about z (then r = z), R_A r = r, and omega in frame A (a predicted mistake)
# is the key
constraints: ["roll_A != 0 or pitch_A != 0"]
compute:
  # vectors printed or graded have their round-off residues (|x| < 1e-12: the axis of two
  # rotations about one tilted axis, the grid's pA_y = 5.6e-17) as exact zeros:
  # x * sign(floor(|x| / 1e-12)) + 0.0
  pA: "[pA_x, pA_y, pA_z]"
  pB: "[pB_x, pB_y, pB_z]"
  pA_shown: pA * sign(floor(abs(pA) / 1e-12)) + 0.0
  R_A: "rotations.matrix_from_euler('RPY', [roll_A, pitch_A, yaw_A] * (pi / 180))"
  R_B: "rotations.matrix_from_euler('RPY', [roll_B, pitch_B, yaw_B] * (pi / 180))"
  timing: trajectories.cubic(0.0, 1.0, T)
  orient: cartesian.AxisAngleOrientation(R_A, R_B, timing)     # erratum 42
  theta: orient.angle
  r: orient.axis
  axis: r * sign(floor(abs(r) / 1e-12)) + 0.0
  t1: frac * T
  w: orient.angular_velocity(t1)
  omega_t1: w * sign(floor(abs(w) / 1e-12)) + 0.0
  w_A: orient.angular_velocity(t1, frame='A')
  omega_t1_frame_A: w_A * sign(floor(abs(w_A) / 1e-12)) + 0.0
  line: paths.Line(pA, pB)
  traj: cartesian.CartesianTrajectory(line, trajectories.cubic(0.0, line.L, T))
  R_AB: transpose(R_A) @ R_B
  trace_AB: float(trace(R_AB))
  theta_deg: degrees(theta)
  sigma_dot: float(timing.velocity(t1))
  RA_r: (R_A @ axis) * sign(floor(abs(R_A @ axis) / 1e-12)) + 0.0
  peak_omega: orient.peak_angular_velocity
  peak_speed: traj.peak_speed
degenerate:
  # the axis is ill-defined near 0 and pi (the grid keeps theta within 30..150 deg)
  angle near 0 or pi: not 5 * (pi / 180) < theta < 175 * (pi / 180)
statement: |
  The end-effector frame must move, starting and ending at rest, from the pose
  $(p_A, R_A)$ to the pose $(p_B, R_B)$ in $T = {{ T }}\ \mathrm{s}$, with
  $p_A = ({{ pA_shown[0] | sig(4) }},\ {{ pA_shown[1] | sig(4) }},\ {{ pA_shown[2] | sig(4) }})\ \mathrm{m}$, $p_B = ({{ pB_x | sig(4) }},\ {{ pB_y | sig(4) }},\ {{ pB_z | sig(4) }})\ \mathrm{m}$, and the orientations
  given by RPY angles (roll $\alpha$, pitch $\beta$, yaw $\gamma$ about the fixed axes,
  $R = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)$):
  $(\alpha_A, \beta_A, \gamma_A) = ({{ roll_A }}^\circ,\ {{ pitch_A }}^\circ,\ {{ yaw_A }}^\circ)$ and
  $(\alpha_B, \beta_B, \gamma_B) = ({{ roll_B }}^\circ,\ {{ pitch_B }}^\circ,\ {{ yaw_B }}^\circ)$.
  The position follows the straight line $p = p_A + \sigma\,(p_B - p_A)$ and the orientation
  the axis-angle interpolation $R(t) = R_A\,\mathrm{Rot}(r, \sigma\theta)$, where
  $R_A^T R_B = \mathrm{Rot}(r, \theta)$, both with the same cubic timing law
  $\sigma(t) = 3\tau^2 - 2\tau^3$, $\tau = t/T$.
parts:
  a:
    prompt: The angle $\theta \in (0, \pi)$ of the relative rotation $R_A^T R_B$.
    answer: theta
    kind: number
    unit: rad
    points: 2
  b:
    prompt: The unit axis $r$ of the relative rotation (components in frame $A$, a vector), for that $\theta$.
    answer: axis
    kind: vector
    points: 2
    atol: 0.005
  c:
    prompt: "The angular velocity $\\omega(t_1)$ at $t_1 = {{ t1 }}\\ \\mathrm{s}$, with components in the base frame (a vector)."
    answer: omega_t1
    kind: vector
    unit: rad/s
    points: 3
    atol: 0.003
    mistakes:
      - answer: omega_t1_frame_A
        feedback: >-
          theta sigma_dot r has its components in frame A (r comes from R_A^T R_B); in the base frame omega = theta sigma_dot R_A r.
  d:
    prompt: The largest angular speed $\max_t \|\omega(t)\|$.
    answer: peak_omega
    kind: number
    unit: rad/s
    points: 1
  e:
    prompt: The largest linear speed $\max_t \|\dot p(t)\|$.
    answer: peak_speed
    kind: number
    unit: m/s
    points: 1
solution:
  - title: Initial and final orientations
    formula: 'R = R_z(\gamma) R_y(\beta) R_x(\alpha)'
    result: '\quad\Rightarrow\quad R_A = {{ R_A | tex }},\quad R_B = {{ R_B | tex }}'
  - title: Relative rotation
    formula: 'R_{AB} = R_A^T R_B'
    result: '= {{ R_AB | tex }}'
  - title: Angle
    formula: '\theta = \arccos\frac{\operatorname{tr} R_{AB} - 1}{2}'
    result: '= \arccos\frac{ {{- trace_AB | tex }} - 1}{2} = {{ theta | tex }}\ \mathrm{rad} = {{ theta_deg | tex }}{}^\circ'
  - title: Axis (in frame A)
    formula: 'r = \frac{1}{2\sin\theta}\begin{bmatrix} R_{32} - R_{23} \\ R_{13} - R_{31} \\ R_{21} - R_{12} \end{bmatrix}'
    result: '= {{ axis | tex }}'
  - title: Angular velocity at $t_1 = {{ t1 | tex }}\ \mathrm{s}$ in the base frame (erratum 42)
    formula: '\omega = \theta\,\dot\sigma\,R_A r,\quad \dot\sigma = \frac{6}{T}\tau(1-\tau)'
    result: '\quad\Rightarrow\quad \dot\sigma = {{ sigma_dot | tex }}\ \mathrm{s^{-1}},\quad R_A r = {{ RA_r | tex }},\quad \omega = {{ omega_t1 | tex }}\ \mathrm{rad/s}'
  - title: Peak angular speed
    formula: '\max\|\omega\| = \theta \max\dot\sigma = \frac{3\theta}{2T}'
    result: '= {{ peak_omega | tex }}\ \mathrm{rad/s}'
  - title: Peak linear speed
    formula: '\max\|\dot p\| = \frac{3\,\|p_B - p_A\|}{2T}'
    result: '= \frac{3 \cdot {{ line.L | tex }}}{2 \cdot {{ T | tex }}} = {{ peak_speed | tex }}\ \mathrm{m/s}'
checks:
  R(T) = R_B: isclose(orient.rotation(T), R_B, 1e-12)
  Rot(r, theta) = R_A^T R_B: isclose(rotations.matrix_from_axis_angle(axis, theta), R_AB, 1e-12)
