# Task 8.6, variant 30: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up (the mechanism lies in a horizontal plane);
# the common axis of cage 1 and wheel 2 at (0, 0).
task: "8.6"
variant: "30"
title: "Planetary gear in a horizontal plane: cage 1 (M1) carries satellite 3 round the central wheel 2 (M2)"
picture: >-
  The mechanism lies in a horizontal plane. The central gear wheel 2 (radius 2r) and the cage 1
  turn independently about the same fixed vertical axis O. The cage is a straight bar of length
  6r pivoted at its middle on O; at the end of one arm, 3r from O, it carries the axle of the
  satellite gear 3 (radius r), which meshes externally with wheel 2. The couple M1 acts on the
  cage, the couple M2 on wheel 2, both counter-clockwise. φ1 and φ2 are the angles of the cage and
  of wheel 2, counter-clockwise.
assumptions:
  - "Wheels 2 and 3 are solid homogeneous gear wheels of radii 2r and r (no radius of gyration given); the cage is a thin homogeneous bar of length 6r turning about its middle (the same moment of inertia, m1 (3r)²/3, as a crank of length 3r pivoted at its end)."
  - "The mechanism lies in a horizontal plane (the statement): gravity does no work; there is no friction in the axles."
  - "φ1 (cage) and φ2 (wheel 2) are absolute angles, counter-clockwise; M1 and M2 are counter-clockwise; at the start the cage turns at φ̇10 and wheel 2 is at rest."
reasoning: >-
  The row gives three bodies, two couples M1 (at the cage, the supplementary note) and M2, two
  absolute angles and a horizontal plane: a planetary gear whose cage 1 and central wheel 2 both
  turn, with one satellite 3. Willis: 2r(φ2 − φ1) + r(φ3 − φ1) = 0, so ω3 = 3φ1' − 2φ2', and the
  satellite's centre moves at 3r φ1'. J1 = m1 (6r)²/12 = 9mr², J2 = m2 (2r)²/2 = 4mr²,
  J3 = m3 r²/2 = mr². 2T = mr²[9 φ1'² + 4 φ2'² + 18 φ1'² + (3φ1' − 2φ2')²] = mr²[36 φ1'² −
  12 φ1'φ2' + 8 φ2'²]. Q1 = M1, Q2 = M2 (the couples; no work of gravity). Equations:
  36 mr² φ1'' − 6 mr² φ2'' = M1, −6 mr² φ1'' + 8 mr² φ2'' = M2: constant angular accelerations
  φ1'' = (8 M1 + 6 M2)/(252 mr²), φ2'' = (6 M1 + 36 M2)/(252 mr²), φ1 = φ̇10 t + φ1'' t²/2.
check_values: {m: 1.0, r: 0.1, M1: 2.0, M2: 1.0, phidot10: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "the central wheel's radius (the figure is lost): twice the satellite's r", changes_answer: true}
scene:
  title: "8.6 variant 30"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R2: m, M1: N*m, M2: N*m}
  coordinates: [phi1, phi2]
  vertical: false
  bodies:
    - {name: "1", mass: m1, shape: rod, length: 6*r}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: r}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi1}
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi2}
    - {kind: carried, body: "3", carrier: "1", radius: R2 + r, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: r, carrier: "1"}
  forces:
    - {kind: couple, body: "1", moment: M1}
    - {kind: couple, body: "2", moment: M2}
