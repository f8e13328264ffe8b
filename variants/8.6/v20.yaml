# Task 8.6, variant 20: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "20"
title: "Differential planetary gear in a horizontal plane: sun 2, satellite 3 on cage 1, free ring 4"
picture: >-
  Everything lies in a horizontal plane. The sun gear 2 (radius 2r), the cage 1 (a straight bar
  pivoted at its middle) and the ring gear 4 (internal teeth of radius 4r) turn independently about
  the same fixed axle O. The satellite 3 (radius r) turns on an axle at the end of the cage's arm,
  3r from O, and meshes with the sun 2 (outside) and with the ring 4 (inside). A couple M1 acts on
  the cage, a couple M2 on the sun (both counter-clockwise); φ1 and φ2 are the angles of the cage
  and of the sun (counter-clockwise). The ring is not loaded.
assumptions:
  - "The mechanism lies in a horizontal plane (the statement): the weights do no work."
  - "Radii not given (the figure is lost): sun 2r, satellite r, ring 2r + 2r = 4r; the cage is 6r long (arms of 3r, pivoted at its middle), a thin homogeneous rod."
  - "The table gives no radii of gyration: gears 2, 3 and the ring 4 are solid homogeneous disks (the statement's rule; J4 = m4 (4r)²/2); the teeth do not slip; bearing resistance is neglected."
  - "The ring 4 turns freely (nothing holds or loads it), so the system has two degrees of freedom; it starts from rest at φ1 = φ2 = 0."
reasoning: >-
  The row gives four bodies without radii of gyration, the moments M1 (on the cage, the note) and
  M2, the angles φ1, φ2, a horizontal plane: a planetary gear whose cage and sun are driven
  independently; with a fourth body a free ring gear closes the train. Willis:
  2r(ω2 - ω1) + r(ω3 - ω1) = 0, 4r(ω4 - ω1) - r(ω3 - ω1) = 0, so ω3 = 3 φ1' - 2 φ2',
  ω4 = 1.5 φ1' - 0.5 φ2'; the satellite's axle moves at 3r φ1'.
  T = (1/2)(m1 (6r)²/12) φ1'² + (1/2)(m2 (2r)²/2) φ2'² + (1/2) m3 (3r φ1')² + (1/2)(m3 r²/2) ω3²
      + (1/2)(m4 (4r)²/2) ω4²
    = m r² (36.75 φ1'² - 21 φ1' φ2' + 7 φ2'²).
  Q1 = M1, Q2 = M2. Equations: m r² (73.5 φ1'' - 21 φ2'') = M1;  m r² (-21 φ1'' + 14 φ2'') = M2:
  constant angular accelerations (Δ = 73.5·14 - 21² = 588): φ1 = (14 M1 + 21 M2) t²/(2·588 m r²),
  φ2 = (21 M1 + 73.5 M2) t²/(2·588 m r²). dynagrade solve 8.6 20 prints the same.
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "radius of the sun gear 2 (the figure is lost)", changes_answer: true}
  R3: {value: "r", why: "radius of the satellite 3", changes_answer: true}
  R4: {value: "4*r", why: "the ring's internal teeth reach the satellite: R4 = R2 + 2 R3 = 4r", changes_answer: true}
scene:
  title: "8.6 variant 20"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R2: m, R3: m, R4: m, M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    # the ring first: the figure draws the bodies in this order (the ring under the gears)
    - {name: "4", mass: m4, shape: disk, radius: R4}
    - {name: "1", mass: m1, shape: rod, length: 2*(R2 + R3)}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: fixed, body: "4", x: 0, y: 0}
    - {kind: carried, body: "3", carrier: "1", radius: R2 + R3, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, carrier: "1"}
    - {kind: gear, a: "4", ra: R4, b: "3", rb: R3, external: false, carrier: "1"}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
