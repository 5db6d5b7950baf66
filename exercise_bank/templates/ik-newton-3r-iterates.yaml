id: ik-newton-3r-iterates
title: Newton's method for the position and orientation of a planar 3R arm
topic: inverse-kinematics
section: "4.1"
difficulty: 2
tags: [newton-raphson, numerical-ik, planar-3r, orientation]
params:
  l1: {real: [0.4, 1.0], step: 0.1}
  l2: {real: [0.3, 0.8], step: 0.1}
  l3: {real: [0.1, 0.4], step: 0.05}
  s1_deg: {integer: [-90, 90], step: 15}
  s2_deg: {choice: [-120, -105, -90, -75, -60, -45, 45, 60, 75, 90, 105, 120]}
  s3_deg: {integer: [-90, 90], step: 15}
  d1_deg: {choice: [-15, -10, -5, 5, 10, 15]}
  d2_deg: {choice: [-15, -10, -5, 5, 10, 15]}
  d3_deg: {choice: [-15, -10, -5, 5, 10, 15]}
constraints: ["abs(s1_deg + s2_deg + s3_deg) <= 165"]   # phi_d stated in (-180, 180] without ambiguity
compute:
  tk: "jacobians.task_kinematics('[l1*cos(q1) + l2*cos(q1+q2) + l3*cos(q1+q2+q3), l1*sin(q1) + l2*sin(q1+q2) + l3*sin(q1+q2+q3), q1+q2+q3]', 'q1 q2 q3', 'l1 l2 l3', [l1, l2, l3])"
  qstar: "radians([s1_deg, s2_deg, s3_deg])"
  rd_exact: "jacobians.task_vector(tk, qstar)"
  pdx: "round(rd_exact[0], 3)"
  pdy: "round(rd_exact[1], 3)"
  phid_deg: "s1_deg + s2_deg + s3_deg"
  rd: "[pdx, pdy, radians(phid_deg)]"
  q0_deg: "[s1_deg + d1_deg, s2_deg + d2_deg, s3_deg + d3_deg]"
  q0: "radians(q0_deg)"
  res: "ik.newton_raphson_task(tk, rd, q0, max_iter=2)"
  e0: "rd - jacobians.task_vector(tk, q0)"
  J0: "jacobians.task_jacobian(tk, q0)"
  dq0: "solve(J0, e0)"
  q1: "res.qs[1]"
  q2: "res.qs[2]"
  J1: "jacobians.task_jacobian(tk, q1)"
  e1: "rd - jacobians.task_vector(tk, q1)"
  e1_mm: "1000 * norm(e1[0:2])"
  q1_sign: "q0 - dq0"
  q1_transpose: "q0 + J0.T @ e0"
statement: |
  A planar 3R arm has links $l_1 = {{ l1 }}\ \mathrm{m}$, $l_2 = {{ l2 }}\ \mathrm{m}$,
  $l_3 = {{ l3 }}\ \mathrm{m}$. Its task is $r = (p_x, p_y, \phi) = f(q)$ with
  $f(q) = {{ tk.latex }}$
  (base frame; angles in radians, counterclockwise, $q_2, q_3$ relative to the previous link). The desired
  task is $r_d = ({{ pdx }}\ \mathrm{m},\ {{ pdy }}\ \mathrm{m},\ {{ phid_deg }}^\circ)$. Newton's method,
  $q^{k+1} = q^k + J^{-1}(q^k)\,(r_d - f(q^k))$ with $J = \partial f / \partial q$, starts from
  $q^0 = ({{ q0_deg[0] | int }}^\circ, {{ q0_deg[1] | int }}^\circ, {{ q0_deg[2] | int }}^\circ)$. Work in radians
  and keep at least five significant figures in the intermediate results.
parts:
  a:
    prompt: The task error $e^0 = r_d - f(q^0)$ (metres, metres, radians).
    answer: e0
    kind: vector
    atol: 0.001
    points: 1
  b:
    prompt: The Jacobian $J(q^0)$.
    answer: J0
    kind: matrix
    atol: 0.002
    points: 1
  c:
    prompt: The first iterate $q^1$.
    answer: q1
    kind: vector
    unit: rad
    period: 2*pi
    atol: 0.002
    points: 3
    mistakes:
      - answer: q1_sign
        feedback: >-
          With the error e = r_d - f(q) the Newton step is + J^-1 e (from r_d ~ f(q^k) + J (q - q^k)): the sign
          of the step is reversed.
      - answer: q1_transpose
        feedback: >-
          This is a gradient step with alpha = 1, q^0 + J^T e^0: Newton's method uses the inverse J^-1, not the
          transpose.
  d:
    prompt: The second iterate $q^2$.
    answer: q2
    kind: vector
    unit: rad
    period: 2*pi
    atol: 0.003
    points: 2
  e:
    prompt: The position error $\|(p_{d,x}, p_{d,y}) - (p_x, p_y)(q^1)\|$ after the first iteration.
    answer: e1_mm
    kind: number
    unit: mm
    rtol: 0.03
    atol: 0.5
    points: 1
solution:
  - title: Error at the start
    formula: 'e^0 = r_d - f(q^0),\quad q^0 = {{ q0 | tex(5) }}\ \mathrm{rad}'
    result: '= {{ e0 | tex(5) }}'
  - title: Jacobian at the start
    formula: 'J = {{ tk.jacobian_latex }}'
    result: 'J(q^0) = {{ J0 | tex(5) }}'
  - title: First Newton step
    formula: 'q^1 = q^0 + J^{-1}(q^0)\, e^0,\quad J^{-1}(q^0)\, e^0 = {{ dq0 | tex(5) }}'
    result: 'q^1 = {{ q1 | tex(5) }}\ \mathrm{rad}'
  - title: Error after the first step
    formula: 'e^1 = r_d - f(q^1) = {{ e1 | tex(4) }}'
    result: '\|(e^1_x, e^1_y)\| = {{ (e1_mm / 1000) | tex }}\ \mathrm{m} = {{ e1_mm | tex }}\ \mathrm{mm}'
  - title: Second Newton step
    formula: 'q^2 = q^1 + J^{-1}(q^1)\, e^1,\quad J(q^1) = {{ J1 | tex(5) }}'
    result: 'q^2 = {{ q2 | tex(5) }}\ \mathrm{rad}'
    note: The error shrinks quadratically near the solution q* = ({{ s1_deg }}, {{ s2_deg }}, {{ s3_deg }}) deg (up to the rounding of p_d).
checks:
  two_iterations: "len(res.qs) == 3"
  error_decreases: "norm(rd - jacobians.task_vector(tk, q2)) < norm(e1) < norm(e0)"
degenerate:
  near_singular: "abs(sin(q0[1])) < 0.3 or abs(sin(q1[1])) < 0.3"
