id: ik-newton-gradient-2r
title: Newton-Raphson and gradient iterations for a planar 2R arm
topic: inverse-kinematics
section: "4"
difficulty: 2
solver: ik.newton_gradient_2r
tags: [newton-raphson, gradient-method, numerical-ik, planar-2r]
params:
  l1: {real: [0.5, 1.0], step: 0.1}
  l2: {real: [0.3, 0.8], step: 0.1}
  qd1_deg: {integer: [-90, 90], step: 10}
  qd2_deg: {choice: [-130, -110, -90, -70, -50, 50, 70, 90, 110, 130]}
  dq1_deg: {choice: [-20, -15, -10, 10, 15, 20]}
  dq2_deg: {choice: [-20, -15, -10, 10, 15, 20]}
  alpha: {choice: [0.5, 1, 1.5, 2]}
statement: |
  A planar 2R arm has links $l_1 = {{ l1 }}\ \mathrm{m}$ and $l_2 = {{ l2 }}\ \mathrm{m}$, so
  that $p = f(q) = (l_1 c_1 + l_2 c_{12},\ l_1 s_1 + l_2 s_{12})$. Its tip must reach
  $p_d = ({{ px }}, {{ py }})\ \mathrm{m}$. The numerical methods start from
  $q^0 = ({{ q01_deg }}^\circ, {{ q02_deg }}^\circ)$; write the iterates in radians and
  carry at least five significant figures through the intermediate results.
parts:
  a:
    prompt: The first Newton-Raphson iterate $q^1$.
    answer: q1
    kind: vector
    unit: rad
    period: 2*pi
    atol: 0.002
    points: 3
  b:
    prompt: The second Newton-Raphson iterate $q^2$.
    answer: q2
    kind: vector
    unit: rad
    period: 2*pi
    atol: 0.003
    points: 2
  c:
    prompt: The norm of the Cartesian error $\|p_d - f(q^1)\|$ after the first iteration.
    answer: e1_mm
    kind: number
    unit: mm
    rtol: 0.03
    atol: 0.5
    points: 2
  d:
    prompt: >-
      Instead, one step of the gradient method from $q^0$ with step size
      $\alpha = {{ alpha }}\ \mathrm{rad/m^2}$ (error $e = p_d - f(q)$): the iterate $q^1$.
    answer: q1_gradient
    kind: vector
    unit: rad
    period: 2*pi
    atol: 0.002
    points: 2
    mistakes:
      - answer: q1_gradient_minus
        feedback: >-
          With e = p_d - f(q) the step goes along +J^T e (it descends ||e||^2/2); the minus sign
          only applies to the error f(q) - p_d.
