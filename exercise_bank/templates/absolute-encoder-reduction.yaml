id: absolute-encoder-reduction
title: Absolute encoder behind a reduction
topic: encoders
section: "2.2"
difficulty: 1
tags: [resolution, cartesian-resolution]
params:
  bits: {integer: [10, 16]}
  eta: {choice: [30, 50, 80, 100, 120, 160]}
  L: {real: [0.3, 1.2], step: 0.05}
compute:
  DEG: 180 / pi                                   # degrees per radian
  res_motor: encoders.absolute_resolution(bits)
  res_link: encoders.link_resolution(res_motor, eta)
  res_link_deg: res_link * DEG
  res_tip_mm: encoders.tip_resolution(res_link_deg / DEG, L) * 1000   # from part b: carried forward
  bits_on_link: encoders.bits_for_resolution(res_link)
  log2_steps: log2(2 * pi / res_link)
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
      - answer: res_motor * DEG
        feedback: >-
          This is the motor-side resolution: the encoder is on the motor, so divide by the reduction ratio for the link.
      - answer: res_motor * eta * DEG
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
      - answer: bits_on_link - 1
        feedback: >-
          Bits are rounded up, never down: with one bit fewer the link resolution is not met.
solution:
  - title: Resolution on the motor shaft
    formula: '\Delta\theta_m = \frac{2\pi}{2^{N}}'
    result: '= \frac{2\pi}{2^{ {{- bits -}} }} = {{ res_motor | tex }}\ \mathrm{rad}'
  - title: Resolution on the link (through the reduction)
    formula: '\Delta\theta_l = \frac{\Delta\theta_m}{\eta}'
    result: '= \frac{ {{- res_motor | tex -}} }{ {{- eta | tex -}} } = {{ res_link | tex }}\ \mathrm{rad} = {{ res_link_deg | tex }}{}^\circ'
  - title: Cartesian resolution at the tip
    formula: '\Delta r = L\,\Delta\theta_l'
    result: '= {{ L | tex }}\ \mathrm{m} \cdot {{ res_link | tex }}\ \mathrm{rad} = {{ (res_tip_mm / 1000) | tex }}\ \mathrm{m} = {{ res_tip_mm | tex }}\ \mathrm{mm}'
  - title: Bits for the same link resolution with the encoder on the link
    formula: 'N_l = \left\lceil \log_2 \frac{2\pi}{\Delta\theta_l} \right\rceil'
    result: '= \lceil {{ log2_steps | tex }} \rceil = {{ bits_on_link }}'
    note: 'Rounded up, never down: fewer bits would not meet the resolution.'
