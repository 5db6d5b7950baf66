id: harmonic-drive-chain
title: Harmonic drive and gear pair in series
topic: transmissions
section: "1.2"
difficulty: 1
tags: [harmonic-drive, gears, reduction-ratio]
params:
  n_cs: {choice: [102, 122, 162, 202, 242]}
  r1_mm: {choice: [10, 12, 15, 20]}
  r2_mm: {choice: [30, 36, 45, 60]}
  w_link_deg: {integer: [30, 120], step: 10}
  tau_link: {real: [20, 120], step: 5}
compute:
  n_fs: n_cs - 2                                  # flexspline teeth
  eta_hd: transmissions.harmonic_drive_ratio(circular_spline_teeth=n_cs)
  eta_g: transmissions.gear_ratio(r1_mm, r2_mm)
  eta_total: eta_hd * eta_g
  w_link: w_link_deg * (pi / 180)                 # rad/s
  w_motor: eta_total * w_link
  motor_rpm: w_motor * (60 / (2 * pi))
  tau_motor: tau_link / eta_total
statement: |
  A joint is driven by a motor through a harmonic drive whose (fixed) circular
  spline has ${{ n_cs }}$ teeth, followed by an external gear pair whose driving
  wheel has radius $r_1 = {{ r1_mm }}\ \mathrm{mm}$ and whose driven wheel has
  radius $r_2 = {{ r2_mm }}\ \mathrm{mm}$. The transmission is ideal.
parts:
  a:
    prompt: The reduction ratio of the harmonic drive (input speed over output speed, as a positive number).
    answer: eta_hd
    kind: number
    points: 2
    mistakes:
      - answer: n_cs / 2
        feedback: >-
          N_CS / 2 uses the circular spline teeth: the flexspline has N_CS - 2 teeth, and the ratio is N_FS / 2.
  b:
    prompt: The reduction ratio of the whole transmission (motor speed over link speed, as a positive number).
    answer: eta_total
    kind: number
    points: 1
    mistakes:
      - answer: eta_hd * r1_mm / r2_mm
        feedback: >-
          The gear ratio is r2 / r1 (driven over driving radius), not r1 / r2.
  c:
    prompt: "The motor speed when the link turns at ${{ w_link_deg }}^\\circ/\\mathrm{s}$."
    answer: motor_rpm
    kind: number
    unit: rpm
    points: 2
  d:
    prompt: "The motor torque that holds a static link torque of ${{ tau_link }}\\ \\mathrm{N\\,m}$."
    answer: tau_motor
    kind: number
    unit: N m
    points: 2
solution:
  - title: Harmonic drive
    formula: 'N_{FS} = N_{CS} - 2,\quad \eta_{HD} = \frac{N_{FS}}{N_{CS} - N_{FS}} = \frac{N_{FS}}{2}'
    result: 'N_{FS} = {{ n_fs }},\quad \eta_{HD} = \frac{ {{- n_fs -}} }{2} = {{ eta_hd | tex }}'
  - title: Gear pair (output radius over input radius)
    formula: '\eta_g = \frac{r_2}{r_1}'
    result: '= \frac{ {{- r2_mm | tex -}} }{ {{- r1_mm | tex -}} } = {{ eta_g | tex }}'
  - title: Chain
    formula: '\eta = \eta_{HD}\,\eta_g'
    result: '= {{ eta_hd | tex }} \cdot {{ eta_g | tex }} = {{ eta_total | tex }}'
  - title: Motor speed
    formula: '\omega_m = \eta\,\omega_l'
    result: '= {{ eta_total | tex }} \cdot {{ w_link | tex }}\ \mathrm{rad/s} = {{ w_motor | tex }}\ \mathrm{rad/s} = {{ motor_rpm | tex }}\ \mathrm{rpm}'
  - title: Static motor torque (ideal transmission)
    formula: '\tau_m = \frac{\tau_l}{\eta}'
    result: '= \frac{ {{- tau_link | tex -}} }{ {{- eta_total | tex -}} } = {{ tau_motor | tex }}\ \mathrm{N\,m}'
