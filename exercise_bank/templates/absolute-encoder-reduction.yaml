id: absolute-encoder-reduction
title: Absolute encoder behind a reduction
topic: encoders
section: "2.2"
difficulty: 1
solver: encoders.absolute_through_reduction
tags: [resolution, cartesian-resolution]
params:
  bits: {integer: [10, 16]}
  eta: {choice: [30, 50, 80, 100, 120, 160]}
  L: {real: [0.3, 1.2], step: 0.05}
statement: |
  A revolute joint is driven by a motor through a reduction with ratio
  $\eta = {{ eta }}$ (motor speed over link speed). An absolute encoder with
  $N = {{ bits }}$ bits is mounted on the motor shaft. The link is
  $L = {{ L }}\ \mathrm{m}$ long.
parts:
  a:
    prompt: The angular resolution of the encoder on the motor shaft.
    answer: res_motor
    kind: number
    unit: rad
    points: 2
  b:
    prompt: The angular resolution of the link.
    answer: res_link_deg
    kind: number
    unit: deg
    points: 2
    mistakes:
      - answer: res_motor_deg
        feedback: >-
          This is the motor-side resolution: the encoder is on the motor, so divide by the reduction ratio for the link.
      - answer: res_link_times_eta_deg
        feedback: >-
          You multiplied by the reduction ratio: the link turns eta times slower than the motor, so its resolution is eta times finer.
  c:
    prompt: The Cartesian resolution at the tip of the link.
    answer: res_tip_mm
    kind: number
    unit: mm
    points: 2
    carry_forward:
      from: b
  d:
    prompt: >-
      The smallest number of bits of an absolute encoder mounted directly on the
      link that would give the same link resolution.
    answer: bits_on_link
    kind: integer
    unit: bits
    points: 2
    mistakes:
      - answer: bits_on_link_floor
        feedback: >-
          Bits are rounded up, never down: with one bit fewer the link resolution is not met.
