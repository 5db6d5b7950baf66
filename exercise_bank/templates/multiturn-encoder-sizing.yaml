id: multiturn-encoder-sizing
title: Sizing a multi-turn absolute encoder
topic: encoders
section: "2.4"
difficulty: 2
solver: encoders.multiturn_sizing
tags: [sizing, multi-turn]
params:
  eta: {choice: [50, 80, 100, 120, 160, 200]}
  range_deg: {choice: [180, 270, 300, 340, 360]}
  res_link_deg: {choice: [0.001, 0.002, 0.005, 0.01]}
statement: |
  A multi-turn absolute encoder is mounted on the motor of a revolute joint with
  reduction ratio $\eta = {{ eta }}$. The link moves over a range of
  ${{ range_deg }}^\circ$ and its angle must be measured with a resolution of at
  least ${{ res_link_deg }}^\circ$.
parts:
  a:
    prompt: The smallest number of bits of the single-turn part.
    answer: single_bits
    kind: integer
    unit: bits
    points: 2
    mistakes:
      - answer: single_bits_no_eta
        feedback: >-
          This sizes an encoder on the link: on the motor, the reduction already makes the link resolution eta times finer.
  b:
    prompt: The number of motor turns the encoder must count over the link range.
    answer: turns
    kind: integer
    unit: turns
    points: 2
    mistakes:
      - answer: turns_no_eta
        feedback: >-
          These are link turns: the encoder is on the motor, which turns eta times more.
  c:
    prompt: The number of bits of the turn counter.
    answer: turn_bits
    kind: integer
    unit: bits
    points: 2
    mistakes:
      - answer: turn_bits_floor
        feedback: >-
          The turn counter needs ceil(log2 N_r) bits: rounding down cannot count every turn.
    carry_forward:
      from: b
  d:
    prompt: The total number of bits of the encoder.
    answer: total_bits
    kind: integer
    unit: bits
    points: 1
