id: trig-sin-cos-2r-height
title: Reaching a height with a planar 2R arm (a sin t + b cos t = c)
topic: inverse-kinematics
section: "13.2"
difficulty: 2
solver: ik.sin_cos_height
tags: [transcendental-equation, solvability, planar-2r]
params:
  l1: {real: [0.6, 0.9], step: 0.05}
  l2: {real: [0.4, 0.7], step: 0.05}
  h: {real: [0.6, 0.9], step: 0.05}
  th2_deg: {integer: [-40, 40], step: 5}
constraints: ["th2_deg != 0"]
statement: |
  A planar 2R arm moves in a vertical plane, with links $l_1 = {{ l1 }}\ \mathrm{m}$ and
  $l_2 = {{ l2 }}\ \mathrm{m}$; the height of its tip above the first joint is
  $y = l_1 \sin\theta_1 + l_2 \sin(\theta_1 + \theta_2)$. The tip must be at the height
  $h = {{ h }}\ \mathrm{m}$, which gives an equation $a \sin\theta_1 + b\cos\theta_1 = c$
  with $c = h$.
parts:
  a:
    prompt: "For $\\theta_2 = {{ th2_deg }}^\\circ$: the coefficients $[a, b]$."
    answer: coefficients
    kind: vector
    unit: m
    atol: 0.001
    points: 1
  b:
    prompt: "For $\\theta_2 = {{ th2_deg }}^\\circ$: all the solutions $\\theta_1$ in $(-\\pi, \\pi]$."
    answer: theta1
    kind: set
    unit: rad
    period: 2*pi
    atol: 0.003
    points: 3
  c:
    prompt: >-
      For a general $\theta_2$ the equation has real solutions if and only if
      $\cos\theta_2 \ge \kappa$. Give $\kappa$.
    answer: kappa
    kind: number
    atol: 0.002
    points: 2
    mistakes:
      - answer: kappa_no_two
        feedback: "a^2 + b^2 = l1^2 + l2^2 + 2 l1 l2 cos(theta2): keep the factor 2 of the cross term."
  d:
    prompt: The largest $\theta_2 \in [0, \pi]$ for which the height can be reached.
    answer: th2_max
    kind: number
    unit: rad
    atol: 0.003
    points: 1
  e:
    prompt: For that largest $\theta_2$, the (single) solution $\theta_1$.
    answer: theta1_tangent
    kind: number
    unit: rad
    period: 2*pi
    atol: 0.005
    points: 2
