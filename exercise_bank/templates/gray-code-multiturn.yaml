id: gray-code-multiturn
title: Reading a Gray-coded multi-turn encoder
topic: encoders
section: "2.4.1"
difficulty: 2
solver: encoders.gray_reading
tags: [gray-code, multi-turn]
params:
  single_bits: {choice: [10, 11, 12]}
  turn_bits: {value: 4}
  turns: {integer: [1, 15]}
  position: {integer: [1, 1023]}
  eta: {choice: [20, 40, 50, 80]}
statement: |
  A multi-turn absolute encoder with $N_s = {{ single_bits }}$ single-turn bits
  and $N_t = {{ turn_bits }}$ turn-counter bits is mounted on the motor of a joint
  with reduction ratio $\eta = {{ eta }}$. It reads zero when the link is at
  $0^\circ$, and now outputs the Gray-coded word (turn bits first, most
  significant bit on the left)

  `{{ word }}`
parts:
  a:
    prompt: The word converted to binary, as a decimal integer.
    answer: binary_value
    kind: integer
    points: 2
    mistakes:
      - answer: gray_as_binary
        feedback: >-
          This reads the Gray word as a plain binary number: convert Gray to binary first (b_MSB = g_MSB, b_i = b_(i+1) XOR g_i).
  b:
    prompt: The number of complete motor turns.
    answer: turns
    kind: integer
    unit: turns
    points: 1
  c:
    prompt: The motor angle from its zero, the complete turns included.
    answer: motor_angle
    kind: number
    unit: rad
    points: 2
  d:
    prompt: The link angle.
    answer: link_angle_deg
    kind: number
    unit: deg
    points: 2
    mistakes:
      - answer: motor_angle_deg
        feedback: >-
          This is the motor angle: divide by the reduction ratio for the link.
