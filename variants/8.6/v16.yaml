# Task 8.6, variant 16: a reconstruction (Figs. 127-129 are lost). The row is in table.yaml.
# Schema: variants/8.6/README.md. Frame: x right, y up; lengths in r; angles in degrees (ccw).
task: "8.6"
variant: "16"
title: "Cage 1 (moment M) carries satellite 3 round the step wheel 2, whose drum holds load 4 (vertical plane)"
picture: >-
  In a vertical plane the step wheel 2 (toothed rim R2 = 3r, drum r, radius of gyration i2y = 2r)
  and the cage 1 (a straight two-armed bar pivoted at its middle) turn independently about the
  same fixed horizontal axle O. The satellite 3 (radius r) turns on an axle at the end of the
  cage's right arm, 4r from O, and meshes with the rim of wheel 2. Load 4 hangs on a thread wound
  on the right of the drum. A couple M (counter-clockwise) acts on the cage; φ is the cage's angle
  from the horizontal (counter-clockwise), x the descent of load 4. At the start the cage is
  horizontal and at rest, the load moves down at ẋ0.
assumptions:
  - "Radii not given (the figure is lost): rim R2 = 3r and drum r of wheel 2 (i2y = 2r < R2), satellite r, the cage's arms 4r (the bar 8r long, pivoted at its middle: its own weight does no work)."
  - "The satellite 3 is a solid homogeneous disk, the cage a thin homogeneous rod (the statement); the teeth and the thread do not slip; bearing resistance is neglected; load 4 hangs vertically (it does not swing)."
  - "The cage turns in the vertical plane: the weight of the satellite gives the term 8 m g r cos φ, so the equations are nonlinear and are not integrated in closed form (only the equations are asked)."
reasoning: >-
  The row gives four bodies, the radius of gyration of body 2, a moment M 'applied at cage', the
  coordinates φ (the cage) and x (a translation) and ẋ0: a planetary train with a driven cage
  whose central wheel carries a hanging load. Kinematics: ω2 = -x'/r (the load descends on the
  right of the drum), the satellite's axle moves at 4r φ', Willis 3r(ω2 - φ') + r(ω3 - φ') = 0
  gives ω3 = 4 φ' + 3 x'/r.
  T = (1/2)(m1 (8r)²/12) φ'² + (1/2) m2 i2² (x'/r)² + (1/2) m3 (4r φ')² + (1/2)(m3 r²/2) ω3²
      + (1/2) m4 x'² = m (88/3 r² φ'² + 12 r φ' x' + 11 x'²).
  Π = m3 g 4r sin φ - m4 g x; Q1 = M - 8 m g r cos φ, Q2 = m g.
  Equations: (176/3) m r² φ'' + 12 m r x'' = M - 8 m g r cos φ;  12 m r φ'' + 22 m x'' = m g.
  The cos φ term makes them nonlinear (the row puts the moment on a cage turning in a vertical
  plane, so this cannot be avoided); ẋ0 enters the motion through the initial state only.
  dynagrade solve 8.6 16 prints the same.
check_values: {m: 1.0, r: 0.1, M: 10.0, xdot0: 0.5}
law_horizon: 1.0
assumed:
  R2: {value: "3*r", why: "the toothed rim of wheel 2 (the figure is lost); i2y = 2r < R2", changes_answer: true}
  R3: {value: "r", why: "radius of the satellite 3", changes_answer: true}
scene:
  title: "8.6 variant 16"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, i2y: m, r: m, R2: m, R3: m, M: N*m}
  coordinates: [phi, x]
  bodies:
    - {name: "1", mass: m1, shape: rod, length: 2*(R2 + R3)}
    - {name: "2", mass: m2, shape: gyration, gyration: i2y, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "1", x: 0, y: 0, coordinate: phi}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: carried, body: "3", carrier: "1", radius: R2 + R3, angle: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, carrier: "1"}
    - {kind: slides, body: "4", x: r, y: -7*r, angle: 270, coordinate: x}
    - kind: thread
      name: "2-4"
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: couple, body: "1", moment: M}
