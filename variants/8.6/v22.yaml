# Task 8.6, variant 22: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up (the mechanism lies in a horizontal plane);
# the common axis of cage 1 and wheel 2 at (0, 0).
task: "8.6"
variant: "22"
title: "Planetary train in a horizontal plane: cage 1 (M1) carries satellites 3 and 4 round wheel 2 (M2)"
picture: >-
  The mechanism lies in a horizontal plane. The central gear wheel 2 (radius 2r) and the cage 1
  turn independently about the same fixed vertical axis O. The cage is a straight bar of length
  10r pivoted at its middle on O; one arm carries the axles of the satellite gears 3 (radius r,
  3r from O), meshing externally with wheel 2, and 4 (radius r, 5r from O), meshing externally
  with satellite 3. The couple M1 acts on the cage, the couple M2 on wheel 2, both
  counter-clockwise. φ1 and φ2 are the angles of the cage and of wheel 2, counter-clockwise.
assumptions:
  - "'The same' is read as row 20's note: the moment M1 is applied at the cage (M2 then acts on the central wheel 2)."
  - "Wheels 2, 3, 4 are solid homogeneous gear wheels of radii 2r, r, r (no radius of gyration given); the cage is a thin homogeneous bar of length 10r turning about its middle (the same moment of inertia, m1 (5r)²/3, as a crank of length 5r pivoted at its end)."
  - "The mechanism lies in a horizontal plane (the statement): gravity does no work; there is no friction in the axles."
  - "φ1 (cage) and φ2 (wheel 2) are absolute angles, counter-clockwise; M1 and M2 are counter-clockwise; the system starts from rest."
reasoning: >-
  The row gives four bodies, two couples M1 (at the cage, 'the same' as row 20) and M2, two
  absolute angles and a horizontal plane: a planetary train whose cage 1 and central wheel 2 both
  turn, with the satellites 3 and 4 in a chain on the cage. Willis: 2r(φ2 − φ1) + r(φ3 − φ1) = 0,
  r(φ3 − φ1) + r(φ4 − φ1) = 0, so ω3 = 3φ1' − 2φ2', ω4 = −φ1' + 2φ2'; the satellites' centres
  move at 3r φ1' and 5r φ1'. J1 = m1 (10r)²/12 = 25mr²/3, J2 = m2 (2r)²/2 = 6mr², J3 = mr²,
  J4 = mr²/2. 2T = mr²[(25/3 + 18 + 9 + 25 + 1/2) φ1'² − 2·7 φ1'φ2' + (6 + 4 + 2) φ2'²] =
  mr²[365/6 φ1'² − 14 φ1'φ2' + 12 φ2'²]. Q1 = M1, Q2 = M2. Equations: 365/6 mr² φ1'' −
  7 mr² φ2'' = M1, −7 mr² φ1'' + 12 mr² φ2'' = M2: constant angular accelerations
  (determinant 681 (mr²)²), φ1 = (12 M1 + 7 M2) t²/(1362 mr²), φ2 = (7 M1 + 365 M2/6) t²/(1362 mr²).
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "the central wheel's radius (the figure is lost): twice the satellites' r", changes_answer: true}
scene:
  title: "8.6 variant 22"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R2: m, M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    - {name: "1", mass: m1, shape: rod, length: 10*r}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r}
    - {name: "4", mass: m4, shape: disk, radius: r}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: carried, body: "3", carrier: "1", radius: R2 + r, angle: 0}
    - {kind: carried, body: "4", carrier: "1", radius: R2 + 3*r, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: r, carrier: "1"}
    - {kind: gear, a: "3", ra: r, b: "4", rb: r, carrier: "1"}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
