# Task 8.6, variant 27: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the axle of block 2 at (0, 0).
task: "8.6"
variant: "27"
title: "Stepped block 2 (couple M) with loads 1 and 4 pulls cart 5; wheel 3 rolls freely on the cart"
picture: >-
  Block 2 is a stepped wheel (steps r and 2r) on a fixed horizontal axle O; the couple M acts on
  it counter-clockwise. Load 1 hangs on a vertical thread from the left of the small step, load 4
  from the left of the large step. From the top of the large step a horizontal thread runs to
  the right to cart 5, which slides on a smooth horizontal table. Wheel 3 (radius 2r) stands on
  the horizontal top of the cart and rolls on it without slipping, free. φ is the angle of block
  2, counter-clockwise (the loads go down, the cart moves to the left), ξ the travel of the
  centre of wheel 3 to the right relative to the cart.
assumptions:
  - "Block 2 has the radius of gyration i2y = r√2 and steps r (load 1) and 2r (load 4 and the cart's thread); wheel 3 has the radius of gyration i3y = r√3 and radius 2r."
  - "The table is smooth; wheel 3 rolls on the cart without slipping (no rolling friction); the cart's thread is horizontal."
  - "φ is the absolute angle of block 2 (counter-clockwise, the sense of M), ξ the travel of the centre of wheel 3 to the right relative to the cart; the system starts from rest."
reasoning: >-
  The row gives five bodies, the gyration radii of bodies 2 and 3, one couple M, no friction, an
  absolute angle φ and a relative travel ξ: a stepped block 2 on a fixed axle (φ, M) lowering two
  loads 1 and 4 and pulling cart 5, and a wheel 3 with its own gyration rolling on the cart (ξ
  relative to it). The cart moves to the left at 2r φ', the loads go down at r φ' and 2r φ'; the
  wheel's centre moves at ξ' − 2r φ' and it turns at ξ'/(2r) (the cart translates).
  2T = m2 i2y² φ'² + m1 r² φ'² + m4 (2r)² φ'² + m5 (2r)² φ'² + m3 (ξ' − 2r φ')² +
  m3 i3y² ξ'²/(2r)² = m[30 r² φ'² − 12 r φ'ξ' + 21/4 ξ'²]. Q_φ = M + (m1 r + m4 2r) g =
  M + 4mgr, Q_ξ = 0 (the wheel's weight does no work). Equations: 30 mr² φ'' − 6 mr ξ'' =
  M + 4mgr, −6 mr φ'' + 21/4 m ξ'' = 0: constant accelerations (determinant 243/2 m² r²),
  ξ'' = (8r/7) φ'': the wheel rolls to the right relative to the cart, which moves to the left.
check_values: {m: 1.0, r: 0.1, M: 1.0}
law_horizon: 1.0
assumed:
  R2: {value: "2*r", why: "the large step of block 2 (i2y = r√2 lies between its steps r and 2r)", changes_answer: true}
  R3: {value: "2*r", why: "the radius of wheel 3 (i3y = r√3 < 2r)", changes_answer: true}
scene:
  title: "8.6 variant 27"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, m5: kg, i2y: m, i3y: m, r: m, R2: m, R3: m, M: N*m}
  coordinates: [phi, xi]
  bodies:
    - {name: "2", mass: m2, shape: gyration, gyration: i2y}
    - {name: "5", mass: m5}
    - {name: "3", mass: m3, shape: gyration, gyration: i3y}
    - {name: "1", mass: m1}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0, coordinate: phi}
    - {kind: slides, body: "5", x: 5*r, y: 2*r, angle: 0}
    - {kind: rolls, body: "3", carrier: "5", x: 8*r, y: 4*r, angle: 0, radius: R3, coordinate: xi}
    - {kind: slides, body: "1", x: -r, y: -4*r, angle: 270}
    - {kind: slides, body: "4", x: -2*r, y: -6*r, angle: 270}
    - kind: thread
      name: "5-2"
      segments:
        - {a: {body: "5"}, b: {body: "2", radius: R2, side: right}, angle: 180}
    - kind: thread
      name: "2-1"
      segments:
        - {a: {body: "2", radius: r, side: right}, b: {body: "1"}, angle: 270}
    - kind: thread
      name: "2-4"
      segments:
        - {a: {body: "2", radius: R2, side: right}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: couple, body: "2", moment: M}
