id: encoder-compare-setups
title: Two incremental encoder setups - which one resolves the link finer?
topic: encoders
section: "2.3"
difficulty: 1
tags: [incremental-encoder, resolution, counting-mode, reduction-ratio]
params:
  N_A: {choice: [100, 200, 250, 360, 500]}
  c_A: {choice: [1, 2]}
  eta: {choice: [30, 50, 70, 90, 110, 150]}
  N_B: {choice: [1024, 2048, 4096, 8192, 16384]}
  L: {real: [0.3, 1.0], step: 0.05}
compute:
  res_A: "encoders.incremental_link_resolution(N_A, c_A, eta)"
  res_B: "encoders.incremental_link_resolution(N_B, 4)"
  res_A_deg: "degrees(res_A)"
  res_B_deg: "degrees(res_B)"
  finer: "'a' if res_A < res_B else 'b'"
  factor: "max(res_A, res_B) / min(res_A, res_B)"
  factor_no_counting: "max(N_A * eta, N_B) / min(N_A * eta, N_B)"
  tip_um: "1e6 * encoders.tip_resolution(min(res_A, res_B), L)"
statement: |
  The position of a revolute joint can be measured in two ways.

  In setup A, an incremental encoder with $N_A = {{ N_A }}$ pulses per turn sits on the
  motor shaft and is read with x{{ c_A }} counting ({% if c_A == 1 %}one edge of one
  channel per pulse{% else %}both edges of one channel{% endif %}); the motor drives the
  joint through a reduction with ratio $\eta = {{ eta }}$ (motor speed over joint speed).

  In setup B, an incremental encoder with $N_B = {{ N_B }}$ pulses per turn is mounted
  directly on the joint shaft and read with x4 (quadrature) counting.

  The link is $L = {{ L }}\ \mathrm{m}$ long.
parts:
  a:
    prompt: The angular resolution of the joint with setup A.
    answer: res_A_deg
    kind: number
    unit: deg
    points: 2
    mistakes:
      - answer: degrees(encoders.incremental_link_resolution(N_A, 4, eta))
        feedback: >-
          Setup A is read with x{{ c_A }} counting, not x4: it gives c N_p counts per motor
          turn with the c of its own electronics.
      - answer: degrees(encoders.incremental_resolution(N_A, c_A))
        feedback: >-
          This is the resolution on the motor shaft: the joint turns eta times slower, so
          its resolution is eta times finer.
  b:
    prompt: The angular resolution of the joint with setup B.
    answer: res_B_deg
    kind: number
    unit: deg
    points: 1
    mistakes:
      - answer: degrees(encoders.incremental_link_resolution(N_B, 1))
        feedback: >-
          With x4 counting each pulse gives four counts: the resolution is 360 deg / (4 N_B).
  c:
    prompt: Which setup, A or B, resolves the joint angle finer?
    answer: finer
    kind: choice
    choices: [setup A, setup B]
    points: 1
  d:
    prompt: By what factor is it finer (the coarser resolution divided by the finer one)?
    answer: factor
    kind: number
    points: 1
    mistakes:
      - answer: factor_no_counting
        feedback: >-
          The counting modes count too: compare the counts per joint turn,
          c_A N_A eta against 4 N_B, not the pulses alone.
  e:
    prompt: The Cartesian resolution at the link tip with the finer setup.
    answer: tip_um
    kind: number
    unit: um
    points: 1
solution:
  - title: 'Setup A ($c_A N_A \eta$ counts per joint turn)'
    formula: '\Delta\theta_A = \frac{360^\circ}{c_A N_A\,\eta}'
    result: '= \frac{360^\circ}{ {{- c_A }} \cdot {{ N_A }} \cdot {{ eta -}} } = {{ res_A_deg | tex }}{}^\circ'
  - title: 'Setup B ($4 N_B$ counts per joint turn)'
    formula: '\Delta\theta_B = \frac{360^\circ}{4 N_B}'
    result: '= \frac{360^\circ}{4 \cdot {{ N_B -}} } = {{ res_B_deg | tex }}{}^\circ'
  - title: Comparison
    formula: '\frac{\max(\Delta\theta_A, \Delta\theta_B)}{\min(\Delta\theta_A, \Delta\theta_B)} = \frac{\max(c_A N_A \eta,\ 4 N_B)}{\min(c_A N_A \eta,\ 4 N_B)}'
    result: '= {{ factor | tex }}'
    note: "{% if res_A < res_B %}Setup A is finer: the reduction multiplies its counts per joint turn.{% else %}Setup B is finer.{% endif %}"
  - title: Tip resolution with the finer setup
    formula: '\Delta r = L\,\Delta\theta_{min}'
    result: '= {{ L }}\ \mathrm{m} \cdot {{ [res_A, res_B] | min | tex }}\ \mathrm{rad} = {{ (tip_um / 1e6) | tex }}\ \mathrm{m} = {{ tip_um | tex }}\ \mu \mathrm{m}'
degenerate:
  about_equal: "factor < 1.05"
