# Task 8.6, variant 26: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; the axle of block 3 at (0, 0).
task: "8.6"
variant: "26"
title: "Stepped block 3 (couple M) with load 4 pulls prism 2; block 1 slides on the prism's face"
picture: >-
  Block 3 is a stepped wheel (steps r and 2r) on a fixed horizontal axle O; the couple M acts on
  it counter-clockwise. Load 4 hangs on a vertical thread from the left of the small step. From
  the top of the large step a horizontal thread runs to the right to prism 2, which slides on a
  smooth horizontal table. The prism's smooth face rises to the right at α = 30°; block 1
  slides on it. φ is the angle of block 3, counter-clockwise (load 4 goes down, the prism moves
  to the left), ξ the travel of block 1 up the face relative to the prism.
assumptions:
  - "Block 3 has the radius of gyration i3y = r given and steps r (load 4) and 2r (thread to the prism); the thread of the prism is horizontal."
  - "The table, the face of prism 2 and the axle are smooth (f not given); the face is plane, inclined at α = 30°."
  - "φ is the absolute angle of block 3 (counter-clockwise, the sense of M), ξ the travel of block 1 up the face relative to the prism; at the start everything is at rest but block 1, which moves up the face at ξ̇0."
reasoning: >-
  The row gives four bodies, the gyration of body 3 only, one couple M, no friction, the
  coordinates φ (absolute) and ξ (relative) and the relative initial velocity ξ̇0: a block 3 on a
  fixed axle turned by M (φ), which drives body 2 in translation, with body 1 moving on body 2
  (ξ); load 4 is the weight that drives it too. The prism moves to the left at 2r φ', load 4 goes
  down at r φ'; block 1 moves at 2r φ' to the left plus ξ' at α.
  2T = m3 i3y² φ'² + m4 r² φ'² + m2 (2r)² φ'² + m1 [(2r φ')² − 2·2r φ' ξ' cos α + ξ'²]
  = m[21 r² φ'² − 2√3 r φ'ξ' + ξ'²]. Q_φ = M + m4 g r = M + 3mgr, Q_ξ = −m1 g sin α = −mg/2.
  Equations: 21 mr² φ'' − √3 mr ξ'' = M + 3mgr, −√3 mr φ'' + m ξ'' = −mg/2: constant
  accelerations (determinant 18 m² r²). At the check values the thread of the prism stays taut
  and block 1 stays on the face.
check_values: {m: 1.0, r: 0.1, M: 1.0, xidot0: 1.0}
law_horizon: 1.0
assumed:
  R3: {value: "2*r", why: "the large step of block 3 (the figure is lost); the small step is r", changes_answer: true}
  alpha: {value: 30, unit: deg, why: "the face's drawn inclination (the figure is lost)", changes_answer: true}
scene:
  title: "8.6 variant 26"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, i3y: m, r: m, R3: m, M: N*m, alpha: deg}
  coordinates: [phi, xi]
  bodies:
    - {name: "3", mass: m3, shape: gyration, gyration: i3y}
    - {name: "2", mass: m2}
    - {name: "1", mass: m1}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0, coordinate: phi}
    - {kind: slides, body: "2", x: 5*r, y: 2*r, angle: 0}
    - {kind: slides, body: "1", carrier: "2", x: 7*r, y: 3*r, angle: alpha, coordinate: xi}
    - {kind: slides, body: "4", x: -r, y: -4*r, angle: 270}
    - kind: thread
      name: "2-3"
      segments:
        - {a: {body: "2"}, b: {body: "3", radius: R3, side: right}, angle: 180}
    - kind: thread
      name: "3-4"
      segments:
        - {a: {body: "3", radius: r, side: right}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: couple, body: "3", moment: M}
