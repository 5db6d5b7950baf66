id: incremental-encoder-sizing
title: Sizing an incremental encoder for a tip resolution
topic: encoders
section: "2.3"
difficulty: 2
solver: encoders.incremental_sizing
tags: [sizing, quadrature]
params:
  eta: {choice: [20, 40, 50, 80, 100]}
  L: {real: [0.4, 1.5], step: 0.1}
  dx_mm: {choice: [0.01, 0.02, 0.05, 0.1]}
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
      - answer: pulses_x1
        feedback: >-
          This ignores the x4 quadrature counting: each pulse gives four counts.
      - answer: pulses_no_eta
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
