id: harmonic-drive-chain
title: Harmonic drive and gear pair in series
topic: transmissions
section: "1.2"
difficulty: 1
solver: transmissions.harmonic_and_gears
tags: [harmonic-drive, gears, reduction-ratio]
params:
  n_cs: {choice: [102, 122, 162, 202, 242]}
  r1_mm: {choice: [10, 12, 15, 20]}
  r2_mm: {choice: [30, 36, 45, 60]}
  w_link_deg: {integer: [30, 120], step: 10}
  tau_link: {real: [20, 120], step: 5}
statement: |
  A joint is driven by a motor through a harmonic drive whose (fixed) circular
  spline has ${{ n_cs }}$ teeth, followed by an external gear pair whose driving
  wheel has radius $r_1 = {{ r1_mm }}\ \mathrm{mm}$ and whose driven wheel has
  radius $r_2 = {{ r2_mm }}\ \mathrm{mm}$. The transmission is ideal.
parts:
  a:
    prompt: The reduction ratio of the harmonic drive.
    answer: eta_hd
    kind: number
    points: 2
    mistakes:
      - answer: eta_hd_cs_over_2
        feedback: >-
          N_CS / 2 uses the circular spline teeth: the flexspline has N_CS - 2 teeth, and the ratio is N_FS / 2.
  b:
    prompt: The reduction ratio of the whole transmission.
    answer: eta_total
    kind: number
    points: 1
    mistakes:
      - answer: eta_total_gear_inverted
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
