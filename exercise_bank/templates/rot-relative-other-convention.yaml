id: rot-relative-other-convention
title: Relative rotation between frames given in two conventions, in a third
topic: differential-kinematics
section: "10.4"
difficulty: 3
tags: [relative-rotation, rpy, euler-angles, axis-angle, conventions]
params:
  roll_a: {choice: [-60, -45, -30, 30, 45, 60, 90]}
  pitch_a: {choice: [-45, -30, 30, 45, 60]}
  yaw_a: {choice: [-135, -90, -60, -45, 45, 60, 90, 135, 180]}
  phi_b: {choice: [-135, -90, -60, -45, -30, 30, 45, 60, 90, 135, 180]}
  theta_b: {choice: [30, 45, 60, 90, 120, 135]}
  psi_b: {choice: [-135, -90, -60, -45, -30, 30, 45, 60, 90, 135, 180]}
  seq3: {choice: [ZYX, XYZ, YXZ, ZXY, ZXZ, YZY, XYX]}
compute:
  R_A: "round(rotations.matrix_from_euler('RPY', radians([roll_a, pitch_a, yaw_a])), 12) + 0.0"
  R_B: "round(rotations.matrix_from_euler('ZYZ', radians([phi_b, theta_b, psi_b])), 12) + 0.0"
  R_AB: "round(rotations.relative_rotation(R_A, R_B), 12) + 0.0"
  R_AB_world: "rotations.relative_rotation(R_A, R_B, frame='base')"
  R_BA: "transpose(R_AB)"
  sol3: "rotations.euler_from_matrix(seq3, R_AB)"
  sols3: "round(array(sol3.solutions), 12) + 0.0"
  sols3_world: "rotations.euler_from_matrix(seq3, R_AB_world).solutions"
  theta_deg: "degrees(rotations.rot_angle_between(R_A, R_B))"
checks:
  B_from_A_and_relative: "norm(R_A @ R_AB - R_B) < 1e-9"
  angle_same_in_both_frames: "abs(degrees(rotations.axis_angle_from_matrix(R_AB_world).angle) - theta_deg) < 1e-6"
  angles_rebuild_relative: "norm(rotations.matrix_from_euler(seq3, sols3[0]) - R_AB) < 1e-9"
degenerate:
  near_singular_third: "sol3.singular or abs(rotations.euler_rate_determinant(seq3, sols3[0])) < 0.15"
  frames_indistinguishable: "norm(R_AB - R_AB_world) < 0.05 or norm(R_AB - R_BA) < 0.05"
statement: |
  Two frames $A$ and $B$ are given with respect to a world frame $W$ in two conventions:

  - ${}^WR_A$ by roll, pitch and yaw angles about the fixed axes, ${}^WR_A = R_z(\gamma)\,R_y(\beta)\,R_x(\alpha)$ with $\alpha = {{ roll_a }}^\circ$, $\beta = {{ pitch_a }}^\circ$, $\gamma = {{ yaw_a }}^\circ$;
  - ${}^WR_B$ by ZYZ Euler angles about the moving axes, ${}^WR_B = R_z(\varphi)\,R_y(\vartheta)\,R_z(\psi)$ with $\varphi = {{ phi_b }}^\circ$, $\vartheta = {{ theta_b }}^\circ$, $\psi = {{ psi_b }}^\circ$.

  Angles are in radians in the answers unless a unit is asked.
parts:
  a:
    prompt: The orientation ${}^AR_B$ of frame $B$ relative to frame $A$ (it maps $B$ components to $A$ components).
    answer: R_AB
    kind: matrix
    atol: 0.005
    points: 3
    mistakes:
      - answer: R_AB_world
        feedback: >-
          This is WR_B WR_A^T, the same relative rotation in world components (WR_B = (WR_B WR_A^T) WR_A).
          In frame A: AR_B = WR_A^T WR_B.
      - answer: R_BA
        feedback: >-
          This is BR_A, the inverse: AR_B = WR_A^T WR_B, not WR_B^T WR_A.
  b:
    prompt: >-
      All the triples of {{ seq3 }} Euler angles (about the moving axes,
      $R = R_{ {{- seq3[0] -}} }(\phi_1) R_{ {{- seq3[1] -}} }(\phi_2) R_{ {{- seq3[2] -}} }(\phi_3)$) of ${}^AR_B$,
      as a set of vectors.
    answer: sols3
    kind: vector_set
    unit: rad
    period: 2*pi
    atol: 0.005
    points: 3
    mistakes:
      - answer: sols3_world
        feedback: >-
          These are the angles of WR_B WR_A^T, the relative rotation in world components; the
          angles asked are those of AR_B = WR_A^T WR_B.
  c:
    prompt: The angle $\theta \in [0^\circ, 180^\circ]$ of the rotation from $A$ to $B$ (axis-angle).
    answer: theta_deg
    kind: number
    unit: deg
    atol: 0.3
    points: 1
solution:
  - title: The two orientations
    formula: '{}^WR_A = R_z(\gamma) R_y(\beta) R_x(\alpha),\quad {}^WR_B = R_z(\varphi) R_y(\vartheta) R_z(\psi)'
    result: '{}^WR_A = {{ R_A | tex(4) }},\quad {}^WR_B = {{ R_B | tex(4) }}'
  - title: Relative rotation
    formula: '{}^AR_B = {}^WR_A^T\,{}^WR_B'
    result: '= {{ R_AB | tex(4) }}'
  - title: '{{ seq3 }} angles of the relative rotation'
    formula: 'R_{ {{- seq3[0] -}} }(\phi_1) R_{ {{- seq3[1] -}} }(\phi_2) R_{ {{- seq3[2] -}} }(\phi_3) = {}^AR_B'
    result: '(\phi_1, \phi_2, \phi_3) = {{ sols3[0] | tex(5) }}\ \text{and}\ {{ sols3[1] | tex(5) }}\ \mathrm{rad}'
  - title: Angle of the relative rotation
    formula: '\theta = \operatorname{atan2}\left(\tfrac{1}{2}\|({}^AR_B - {}^AR_B^T)^\vee\|,\ \tfrac{1}{2}(\operatorname{tr} {}^AR_B - 1)\right)'
    result: '= {{ theta_deg | sig(5) }}{}^\circ'
    note: The trace is the same for WR_B WR_A^T, so the angle does not depend on the frame of the components.
