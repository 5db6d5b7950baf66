id: incremental-encoder-sizing
title: Sizing an incremental encoder for a tip resolution
topic: encoders
section: "2.3"
difficulty: 2
tags: [sizing, quadrature]
params:
  eta: {choice: [20, 40, 50, 80, 100]}
  L: {real: [0.4, 1.5], step: 0.1}
  dx_mm: {choice: [0.01, 0.02, 0.05, 0.1]}
compute:
  dx: dx_mm * 1e-3
  res_link_req: dx / L
  pulses: encoders.pulses_for_resolution(res_link_req, eta=eta, counting=4)
  res_link: encoders.link_resolution(encoders.incremental_resolution(pulses, 4), eta)   # from part b: carried forward
  tip_actual_mm: encoders.tip_resolution(res_link, L) * 1e3
  counts: encoders.counts_per_turn(pulses, 4)
  pulses_exact: 2 * pi / (4 * eta * res_link_req)
statement: |
  An incremental encoder read with quadrature ($\times 4$) electronics is mounted
  on the motor of a revolute joint with reduction ratio $\eta = {{ eta }}$. The
  link is $L = {{ L }}\ \mathrm{m}$ long, and its tip must be positioned with a
  Cartesian resolution of at least ${{ dx_mm }}\ \mathrm{mm}$.
parts:
  a:
    prompt: The angular resolution the link needs.
    answer: res_link_req
    kind: number
    unit: rad
    points: 2
  b:
    prompt: The smallest number of pulses per turn $N_p$ of the encoder.
    answer: pulses
    kind: integer
    unit: pulses/turn
    points: 3
    mistakes:
      - answer: encoders.pulses_for_resolution(res_link_req, eta=eta, counting=1)
        feedback: >-
          This ignores the x4 quadrature counting: each pulse gives four counts.
      - answer: encoders.pulses_for_resolution(res_link_req, counting=4)
        feedback: >-
          This ignores the reduction: the encoder is on the motor, which turns eta times more than the link.
  c:
    prompt: The Cartesian resolution at the tip actually obtained with that encoder.
    answer: tip_actual_mm
    kind: number
    unit: mm
    points: 2
    carry_forward:
      from: b
  d:
    prompt: The number of counts per motor turn.
    answer: counts
    kind: integer
    unit: counts/turn
    points: 1
solution:
  - title: Link resolution needed for the tip resolution
    formula: '\Delta\theta_l = \frac{\Delta r}{L}'
    result: '= \frac{ {{- dx | tex -}} }{ {{- L | tex -}} } = {{ res_link_req | tex }}\ \mathrm{rad}'
  - title: Pulses per turn (x4 counting, encoder on the motor)
    formula: '\frac{2\pi}{4 N_p \eta} \le \Delta\theta_l \;\Rightarrow\; N_p = \left\lceil \frac{2\pi}{4\eta\,\Delta\theta_l} \right\rceil'
    result: '= \left\lceil {{ pulses_exact | tex }} \right\rceil = {{ pulses }}'
  - title: Actual tip resolution
    formula: '\Delta r = L \frac{2\pi}{4 N_p \eta}'
    result: '= {{ L | tex }}\ \mathrm{m} \cdot \frac{2\pi}{4 \cdot {{ pulses }} \cdot {{ eta | tex -}} } = {{ (tip_actual_mm / 1000) | tex }}\ \mathrm{m} = {{ tip_actual_mm | tex }}\ \mathrm{mm}'
  - title: Counts per motor turn
    formula: '4 N_p'
    result: '= {{ counts }}'
