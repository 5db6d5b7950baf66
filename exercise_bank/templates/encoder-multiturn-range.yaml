id: encoder-multiturn-range
title: Measuring range of a multi-turn absolute encoder on a ball-screw axis
topic: encoders
section: "2.4"
difficulty: 2
tags: [multiturn-encoder, absolute-encoder, measuring-range, ball-screw, turn-bits]
params:
  Ns: {integer: [10, 17]}
  Nt: {integer: [6, 12]}
  eta: {choice: [2, 3, 4, 5, 8, 10]}
  lead_mm: {choice: [4, 5, 10, 16, 20]}
  stroke: {real: [0.3, 3.0], step: 0.1}
constraints: ["2^Nt * lead_mm / eta >= 200", "2^Nt * lead_mm / eta <= 5000"]
compute:
  lead: "lead_mm / 1000"
  turns_motor: "2^Nt"
  range_screw: "encoders.multiturn_range(Nt, eta)"
  range_screw_turns: "range_screw / (2 * pi)"
  travel: "transmissions.screw_travel(range_screw, lead)"
  res_screw: "encoders.link_resolution(encoders.absolute_resolution(Ns), eta)"
  res_lin_um: "1e6 * transmissions.screw_travel(res_screw, lead)"
  stroke_turns: "encoders.motor_turns(eta, 2 * pi * stroke / lead)"
  stroke_bits: "encoders.turn_bits(stroke_turns)"
statement: |
  A prismatic axis is driven by a motor through a belt reduction with ratio
  $\eta = {{ eta }}$ (motor speed over screw speed) and a ball screw of lead
  $p = {{ lead_mm }}\ \mathrm{mm}$ per turn. A multi-turn absolute encoder on the motor
  shaft has $N_s = {{ Ns }}$ bits for the position within one turn and $N_t = {{ Nt }}$
  bits for the turn counter. The position is measured without ambiguity as long as the
  turn counter does not wrap around.
parts:
  a:
    prompt: The number of motor turns the encoder tells apart.
    answer: turns_motor
    kind: integer
    unit: turns
    points: 1
    mistakes:
      - answer: 2^(Ns + Nt)
        feedback: >-
          This is the number of distinct readings. Only the N_t turn-counter bits count
          turns: 2^N_t of them; the N_s bits divide each turn.
  b:
    prompt: The largest rotation of the screw that the encoder measures without ambiguity.
    answer: range_screw_turns
    kind: number
    unit: turns
    points: 2
    mistakes:
      - answer: turns_motor
        feedback: >-
          This is the range of the motor: the screw turns eta times less, 2^N_t / eta turns.
  c:
    prompt: The largest travel of the axis that the encoder measures without ambiguity.
    answer: travel
    kind: number
    unit: m
    points: 2
    mistakes:
      - answer: lead * turns_motor
        feedback: >-
          The reduction lies between the motor (where the encoder is) and the screw: the
          screw makes 2^N_t / eta turns, each advancing the nut by one lead.
  d:
    prompt: The linear resolution of the axis position.
    answer: res_lin_um
    kind: number
    unit: um
    points: 2
    mistakes:
      - answer: 1e6 * lead / 2^Ns
        feedback: >-
          This ignores the belt reduction: one motor step of 2 pi / 2^N_s turns the screw
          eta times less, so the resolution is p / (2^N_s eta).
  e:
    prompt: >-
      The smallest number of turn-counter bits that would cover a stroke of
      ${{ stroke }}\ \mathrm{m}$ with the same reduction and screw.
    answer: stroke_bits
    kind: integer
    unit: bits
    points: 1
    mistakes:
      - answer: stroke_bits - 1
        feedback: >-
          Bits are rounded up, never down: with one bit fewer the counter wraps before the
          end of the stroke.
solution:
  - title: Turns told apart by the turn counter
    formula: 'N_r = 2^{N_t}'
    result: '= 2^{ {{- Nt -}} } = {{ turns_motor }}\ \mathrm{turns\ of\ the\ motor}'
  - title: Range of the screw (through the reduction)
    formula: '\Delta\theta_{screw} = \frac{2^{N_t}}{\eta}\ \mathrm{turns}'
    result: '= \frac{ {{- turns_motor -}} }{ {{- eta -}} }\ \mathrm{turns} = {{ range_screw_turns | tex }}\ \mathrm{turns}'
  - title: Travel of the axis
    formula: 'x_{max} = p\,\frac{2^{N_t}}{\eta}'
    result: '= {{ lead | tex }}\ \mathrm{m} \cdot {{ range_screw_turns | tex }} = {{ travel | tex }}\ \mathrm{m}'
    note: The last reading is one resolution step short of this range.
  - title: Linear resolution
    formula: '\Delta x = \frac{p}{2^{N_s}\,\eta}'
    result: '= \frac{ {{- lead | tex -}} \ \mathrm{m}}{2^{ {{- Ns -}} } \cdot {{ eta -}} } = {{ (res_lin_um / 1e6) | tex }}\ \mathrm{m} = {{ res_lin_um | tex }}\ \mu \mathrm{m}'
  - title: Turn-counter bits for the stroke
    formula: 'N_r = \left\lceil \frac{\eta\, s}{p} \right\rceil'
    result: '= \left\lceil \frac{ {{- eta }} \cdot {{ stroke -}} }{ {{- lead | tex -}} } \right\rceil = {{ stroke_turns }} \;\Rightarrow\; N_t = \lceil \log_2 {{ stroke_turns }} \rceil = {{ stroke_bits }}\ \mathrm{bits}'
checks:
  covers_stroke: "2^stroke_bits * lead / eta >= stroke * (1 - 1e-12)"
  minimal: "stroke_bits == 0 or 2^(stroke_bits - 1) * lead / eta < stroke"
