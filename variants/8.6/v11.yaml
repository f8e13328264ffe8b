# Task 8.6, variant 11: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "11"
title: "Planetary gear in a horizontal plane: central gear 2, two-armed cage 1 with satellites 3 and 4"
picture: >-
  Everything lies in a horizontal plane. The central gear 2 (radius R2 = 5r, radius of gyration
  i2y = 4r) and the cage 1 (a straight two-armed bar, pivoted at its middle) turn independently
  about the same fixed axle O. At the ends of the cage's arms, 7r from O, the satellites 3 (radius
  2r, radius of gyration i3y = r√2) and 4 (radius 2r) turn on their axles and mesh externally with
  gear 2. A couple M1 acts on the cage, a couple M2 on gear 2 (both counter-clockwise); φ1 and φ2
  are the angles of the cage and of gear 2 (counter-clockwise).
assumptions:
  - "The mechanism lies in a horizontal plane (the statement): the weights do no work."
  - "Radii not given (the figure is lost): R2 = 5r (i2y = 4r < R2), satellites 3 and 4 of radius 2r; the cage's arms are R2 + 2r = 7r long (the bar is 14r long, pivoted at its middle, a thin homogeneous rod)."
  - "Satellite 4 has no radius of gyration in the table: a solid homogeneous disk; the teeth do not slip; bearing resistance is neglected."
  - "M1 acts on the cage (the coordinate φ1 is the cage's angle), M2 on gear 2; the system starts from rest at φ1 = φ2 = 0."
reasoning: >-
  The row gives four bodies, radii of gyration of bodies 2 and 3 (gears), two moments M1, M2,
  angles φ1, φ2, horizontal plane, no P, f, b: a planetary gear whose cage and central gear are
  both free and each driven by its own moment. Willis: R2(ω2 - ω1) + R3(ω3 - ω1) = 0, so the
  satellites turn at ω3 = ω4 = 3.5 φ1' - 2.5 φ2'; their axles move at 7r φ1'.
  T = (1/2)(m1 (14r)²/12) φ1'² + (1/2) m2 i2² φ2'² + (1/2)(m3 + m4)(7r φ1')²
      + (1/2)(m3 i3² + m4 (2r)²/2) ω3²
    = m r² (1421/12 φ1'² - 52.5 φ1' φ2' + 42.75 φ2'²).
  Q1 = M1, Q2 = M2. Equations: m r² (1421/6 φ1'' - 52.5 φ2'') = M1;
  m r² (-52.5 φ1'' + 85.5 φ2'') = M2: constant angular accelerations,
  φ1 = (85.5 M1 + 52.5 M2) t²/(2Δ), φ2 = (52.5 M1 + (1421/6) M2) t²/(2Δ), Δ = 17493 m r²
  (det of the matrix, (1421/6)(85.5) - 52.5² = 17493). dynagrade solve 8.6 11 prints the same.
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "5*r", why: "radius of gear 2 (the figure is lost); i2y = 4r < R2", changes_answer: true}
  R3: {value: "2*r", why: "radius of satellite 3 (i3y = r√2 < R3: as a solid disk of radius 2r)", changes_answer: true}
  R4: {value: "2*r", why: "radius of satellite 4, the same as 3 so that both mesh with gear 2 on the cage's arms", changes_answer: true}
scene:
  title: "8.6 variant 11"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, i2y: m, i3y: m, r: m, R2: m, R3: m, R4: m,
               M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    - {name: "1", mass: m1, shape: rod, length: 2*(R2 + R3)}
    - {name: "2", mass: m2, shape: gyration, gyration: i2y, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3y, radius: R3}
    - {name: "4", mass: m4, shape: disk, radius: R4}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: carried, body: "3", carrier: "1", radius: R2 + R3, angle: 0}
    - {kind: carried, body: "4", carrier: "1", radius: R2 + R4, angle: 180}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, carrier: "1"}
    - {kind: gear, a: "2", ra: R2, b: "4", rb: R4, carrier: "1"}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
