id: drive-speed-from-count-rate
title: Motor and link speed from an incremental encoder's count
topic: encoders
section: "2.3"
difficulty: 1
tags: [incremental-encoder, count-rate, speed-measurement, counting-mode]
params:
  N_p: {choice: [500, 1000, 1024, 2000, 2048, 2500]}
  c: {choice: [2, 4]}
  eta: {choice: [30, 50, 80, 100, 120, 160]}
  dt_ms: {choice: [1, 2, 5, 10]}
  n_true: {integer: [300, 6000]}
  dn: {derived: "n_true / 60 * c * N_p * dt_ms / 1000", round: 0}
constraints: ["dn >= 20"]
compute:
  rate: "dn / (dt_ms / 1000)"
  w_m: "encoders.speed_from_count_rate(rate, N_p, c)"
  n_m: "motors.rpm_from_rad_s(w_m)"
  n_m_x1: "motors.rpm_from_rad_s(encoders.speed_from_count_rate(rate, N_p, 1))"
  w_l: "encoders.speed_from_count_rate(rate, N_p, c, eta)"
  w_l_deg: "degrees(w_l)"
  dtheta_l_deg: "degrees(dn * encoders.incremental_link_resolution(N_p, c, eta))"
statement: |
  An incremental encoder with $N_p = {{ N_p }}$ pulses per turn (lines per channel) is
  mounted on the shaft of a motor, which drives a link through a reduction with ratio
  $\eta = {{ eta }}$ (motor speed over link speed). The encoder is read with
  x{{ c }} counting ({% if c == 4 %}every edge of both channels{% else %}both edges
  of one channel{% endif %}). The motor turns at a constant speed, and in a sampling
  interval of $\Delta t = {{ dt_ms }}\ \mathrm{ms}$ the counter increases by
  $\Delta n = {{ dn }}$ counts.
parts:
  a:
    prompt: The count rate.
    answer: rate
    kind: number
    unit: counts/s
    points: 1
    mistakes:
      - answer: dn / dt_ms
        feedback: >-
          The interval is given in milliseconds: divide by it in seconds (1 ms = 0.001 s).
  b:
    prompt: The motor speed.
    answer: n_m
    kind: number
    unit: rpm
    points: 2
    mistakes:
      - answer: n_m_x1
        feedback: >-
          The counting mode multiplies the counts: with x2 or x4 counting each turn of the
          encoder gives 2 N_p or 4 N_p counts, not N_p. Divide the count rate by c N_p to get
          turns per second.
      - answer: w_m
        feedback: >-
          This is the speed in rad/s; the part asks for rpm (multiply by 60 / 2 pi).
  c:
    prompt: The link speed.
    answer: w_l_deg
    kind: number
    unit: deg/s
    points: 2
    mistakes:
      - answer: degrees(w_m * eta)
        feedback: >-
          The link is the slow side of the reduction: divide the motor speed by eta.
      - answer: w_l
        feedback: >-
          This is the link speed in rad/s; the part asks for degrees per second.
  d:
    prompt: The rotation of the link during the sampling interval.
    answer: dtheta_l_deg
    kind: number
    unit: deg
    points: 1
    mistakes:
      - answer: degrees(dn * encoders.incremental_resolution(N_p, c))
        feedback: >-
          This is the rotation of the motor shaft; the link turns eta times less.
solution:
  - title: Count rate
    formula: 'f = \frac{\Delta n}{\Delta t}'
    result: '= \frac{ {{- dn -}} }{ {{- dt_ms / 1000 -}}\ \mathrm{s} } = {{ rate | tex(6) }}\ \mathrm{counts/s}'
  - title: 'Motor speed (${{ c }} N_p$ counts per turn)'
    formula: '\omega_m = \frac{2\pi f}{ {{- c -}}\, N_p}'
    result: '= \frac{2\pi \cdot {{ rate | tex(6) }} }{ {{- c }} \cdot {{ N_p -}} } = {{ w_m | tex }}\ \mathrm{rad/s} = {{ n_m | tex }}\ \mathrm{rpm}'
  - title: Link speed
    formula: '\omega_l = \frac{\omega_m}{\eta}'
    result: '= \frac{ {{- w_m | tex -}} }{ {{- eta -}} } = {{ w_l | tex }}\ \mathrm{rad/s} = {{ w_l_deg | tex }}{}^\circ/\mathrm{s}'
  - title: Link rotation in the interval (link resolution times the counts)
    formula: '\Delta\theta_l = \Delta n \, \frac{360^\circ}{ {{- c -}}\, N_p\, \eta}'
    result: '= {{ dn }} \cdot \frac{360^\circ}{ {{- c }} \cdot {{ N_p }} \cdot {{ eta -}} } = {{ dtheta_l_deg | tex }}{}^\circ'
checks:
  rotation_is_speed_times_time: "abs(dtheta_l_deg - w_l_deg * dt_ms / 1000) <= 1e-9 * dtheta_l_deg"
