id: drive-three-gear-encoder
title: Three-gear train with the encoder on the intermediate shaft
topic: encoders
section: "2.1"
difficulty: 2
tags: [gears, idler, incremental-encoder, resolution, direction-of-rotation]
params:
  z1: {integer: [12, 30]}
  z2: {integer: [20, 50]}
  z3: {integer: [60, 150], step: 2}
  N_p: {choice: [256, 360, 500, 512, 1000, 1024]}
  n_m: {integer: [600, 3000], step: 100}
constraints: ["abs(z2 - z1) >= 4", "z3 >= z2 + 10"]
compute:
  eta_ml: "abs(transmissions.gear_train_ratio([z1, z2, z3]))"
  eta_il: "abs(transmissions.gear_train_ratio([z2, z3]))"
  res_link: "encoders.incremental_link_resolution(N_p, 4, eta_il)"
  res_link_deg: "degrees(res_link)"
  res_enc_deg: "degrees(encoders.incremental_resolution(N_p, 4))"
  res_as_on_motor_deg: "degrees(encoders.incremental_link_resolution(N_p, 4, eta_ml))"
  res_x1_deg: "degrees(encoders.incremental_link_resolution(N_p, 1, eta_il))"
  speeds: "transmissions.gear_train_speeds([z1, z2, z3], n_m)"
  n_i: "speeds[1]"
  n_l: "speeds[2]"
  counts_link: "encoders.counts_per_link_turn(N_p, 4, eta_il)"
statement: |
  A motor drives a link through three external spur gears, each on its own parallel
  shaft: the motor gear ($z_1 = {{ z1 }}$ teeth) meshes with an intermediate gear
  ($z_2 = {{ z2 }}$ teeth), which meshes with the link gear ($z_3 = {{ z3 }}$ teeth). An
  incremental encoder with $N_p = {{ N_p }}$ pulses per turn is mounted on the
  *intermediate* shaft and read with x4 (quadrature) counting. Speeds are positive
  counterclockwise, seen from the same side for every shaft.
parts:
  a:
    prompt: The reduction ratio between the motor and the link (motor speed over link speed, as a positive number).
    answer: eta_ml
    kind: number
    points: 1
    mistakes:
      - answer: z1 / z3
        feedback: >-
          The ratio is the driven gear over the driving one, z_3 / z_1 (the intermediate gear's teeth cancel).
  b:
    prompt: The ratio between the intermediate shaft and the link (intermediate speed over link speed, positive).
    answer: eta_il
    kind: number
    points: 1
    mistakes:
      - answer: z2 / z3
        feedback: >-
          The ratio is the driven gear over the driving one, z_3 / z_2.
  c:
    prompt: The angular resolution of the link position measured by the encoder.
    answer: res_link_deg
    kind: number
    unit: deg
    points: 3
    mistakes:
      - answer: res_as_on_motor_deg
        feedback: >-
          This would hold with the encoder on the motor shaft. Here it sits on the
          intermediate shaft: only the reduction z_3 / z_2 lies between the encoder and the link.
      - answer: res_x1_deg
        feedback: >-
          With x4 counting every edge of both channels is counted: 4 N_p counts per turn
          of the encoder, not N_p.
      - answer: res_enc_deg
        feedback: >-
          This is the resolution on the encoder's own shaft; the link turns z_3 / z_2 times
          slower, so its resolution is that many times finer.
  d:
    prompt: >-
      The speed of the intermediate shaft, with its sign, when the motor turns at
      $+{{ n_m }}\ \mathrm{rpm}$.
    answer: n_i
    kind: number
    unit: rpm
    points: 2
    mistakes:
      - answer: -n_i
        feedback: >-
          An external mesh reverses the rotation: the intermediate gear turns opposite to the motor gear.
      - answer: -n_m * z2 / z1
        feedback: >-
          Speeds go inversely with the teeth, n_2 = n_1 z_1 / z_2 (the smaller gear turns faster).
  e:
    prompt: The speed of the link, with its sign, for the same motor speed.
    answer: n_l
    kind: number
    unit: rpm
    points: 1
    mistakes:
      - answer: -n_l
        feedback: >-
          Two external meshes reverse the rotation twice: the link turns the same way as
          the motor (the intermediate gear acts as an idler for the direction).
solution:
  - title: Ratios (speeds go inversely with the teeth)
    formula: '\eta_{ml} = \frac{z_2}{z_1}\cdot\frac{z_3}{z_2} = \frac{z_3}{z_1},\qquad \eta_{il} = \frac{z_3}{z_2}'
    result: '\eta_{ml} = \frac{ {{- z3 -}} }{ {{- z1 -}} } = {{ eta_ml | tex }},\qquad \eta_{il} = \frac{ {{- z3 -}} }{ {{- z2 -}} } = {{ eta_il | tex }}'
  - title: Counts per link turn and link resolution (encoder on the intermediate shaft)
    formula: '4 N_p\,\eta_{il},\qquad \Delta\theta_l = \frac{360^\circ}{4 N_p\,\eta_{il}}'
    result: '\;\Rightarrow\; 4 N_p\,\eta_{il} = 4 \cdot {{ N_p }} \cdot {{ eta_il | tex }} = {{ counts_link | tex(6) }},\qquad \Delta\theta_l = \frac{360^\circ}{ {{- counts_link | tex(6) -}} } = {{ res_link_deg | tex }}{}^\circ'
  - title: Intermediate shaft speed (one external mesh reverses)
    formula: 'n_2 = -n_1 \frac{z_1}{z_2}'
    result: '= -{{ n_m }} \cdot \frac{ {{- z1 -}} }{ {{- z2 -}} } = {{ n_i | tex }}\ \mathrm{rpm}'
  - title: Link speed (two external meshes reverse twice)
    formula: 'n_3 = -n_2 \frac{z_2}{z_3} = n_1 \frac{z_1}{z_3}'
    result: '= {{ n_m }} \cdot \frac{ {{- z1 -}} }{ {{- z3 -}} } = {{ n_l | tex }}\ \mathrm{rpm}'
checks:
  same_direction: "n_l > 0 and n_i < 0"
