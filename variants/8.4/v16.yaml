# Task 8.4, variant 16: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "16"
title: "A horizontal force P pulls the thread of drum r2 of step pulley 2; pulley 3, in mesh with 2, lifts weight 4 on drum r3"
picture: >-
  Two step pulleys turn about fixed horizontal axes side by side: pulley 2 (drums R2 and r2,
  radius of gyration r2√2) on the left, pulley 3 (drums R3 = 1.5 R2 and r3 = r2/2, radius of
  gyration 2r3) on the right; their outer rims R2 and R3 are in mesh (toothed rims), so they turn
  opposite ways. A thread leaves the top of drum r2 horizontally to the left; a constant force P
  pulls its free end A to the left. Weight 4 hangs on a vertical thread wound on the left of drum
  r3, between the pulleys, and is lifted.
assumptions:
  - "There is no body 1 (G1 is not given): the force P acts on the free end A of a thread wound on drum r2, horizontally; the end A is massless."
  - "The outer rims R2 and R3 are in mesh (no slip): ω2 R2 = ω3 R3 = 1.5 ω3 R2."
  - "Weight 4 hangs on the small drum r3 on a vertical thread (no friction is given)."
  - "r3 = 10 cm sets the scale and R2 = 2 r2 the drawing: only the ratios r2/r3 = 2 and R3/R2 = 1.5 of the table enter the answers."
  - "The threads do not slip on the drums."
reasoning: >-
  Same pulleys and relations as variants 14 and 15 (r2 = 2r3, R3 = 1.5R2, i2x = r2√2,
  i3x = 2r3), no G1 and a force P = 4G applied, as in variant 14, at the thread of drum r2 (its
  direction does not change the answers; here it is horizontal). The only weight is 4, so q is
  its travel (upwards); the end A is massless and not asked for. ω3 = q'/r3, ω2 = 1.5 ω3, vA =
  ω2 r2 = 3 q'. A = m4 + m3 i3²/r3² + m2 i2² (1.5/r3)² = 4 + 8 + 18 = 30 kg; the driving
  generalized force Q = 3P − G4 = (12 − 4) G = 8 G > 0: weight 4 rises. a4 = 8·9.81/30 =
  2.616 m/s²; T(3-4) = G4 + m4 a4 = 5.067 G, taut. Every given enters: G2, G3, G4, i2x, i3x, P.
assumed:
  r3: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on it", changes_answer: false}
  r2: {value: "2*r3", unit: "", why: "the table: r2 = 2 r3", changes_answer: false}
  R2: {value: "2*r2", unit: "", why: "drawing only (i2 = r2√2 < R2 needs R2 > 1.41 r2): R2 cancels, only R3/R2 enters", changes_answer: false}
  R3: {value: "1.5*R2", unit: "", why: "the table: R3 = 1.5 R2", changes_answer: false}
scene:
  title: "8.4 variant 16"
  parameters: {m2: kg, m3: kg, m4: kg, P: N, r2: m, r3: m, R2: m, R3: m, i2: m, i3: m}
  coordinates: [q]
  bodies:
    - {name: "A", mass: 0}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: R2 + R3, y: 0}
    - {kind: gear, a: "2", ra: R2, b: "3", rb: R3, external: true}
    - {kind: slides, body: "A", x: -0.7, y: r2, angle: 180}
    - {kind: slides, body: "4", x: R2 + R3 - r3, y: -0.8, angle: 90, coordinate: q}
    - kind: thread
      name: "A-2"
      segments: [{a: {body: "2", radius: r2, side: right}, b: {body: "A"}, angle: 180}]
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3", radius: r3, side: right}, b: {body: "4"}, angle: 270}]
  forces:
    - {kind: force, body: "A", magnitude: P, angle: 180}
