# Task 8.4, variant 5: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
# The mechanism of the worked example (Fig. 114, tests/scenes/example84.yaml) with weight 1
# hanging vertically: the row has the example's bodies (G1 = 2G, G3 = G4 = G) and no f.
task: "8.4"
variant: "5"
title: "Weight 1 on drum R of step pulley 2; block 3 hangs in a loop from drums r and R and carries weight 4"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis. Weight 1 hangs on a vertical thread leaving the left side of drum R. The movable block 3
  (a solid disk of radius (R + r)/2 = 2r) hangs in a loop of thread: its left branch comes down
  from the left side of drum r, its right branch from the right side of drum R, both vertical.
  Weight 4 hangs on a vertical thread from the axle of block 3.
assumptions:
  - "Block 3 is a solid homogeneous disk (no radius of gyration is given); with both branches vertical its radius is (R + r)/2."
  - "As in the worked example (Fig. 114), the loop under block 3 is wound on both drums, paid out by drum r and wound in by drum R, and does not slip on the block."
  - "All threads are vertical (no friction is given)."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  Four bodies with G1 = 2G, G3 = G4 = G, a step pulley R/r = 3, i2x = 2r and no f: the worked
  example's differential block without its incline, so weight 1 hangs vertically and block 3
  (a solid disk, no i3) carries weight 4. As weight 1 descends, drum R winds the right branch in
  at ω2 R while drum r pays the left one out at ω2 r, so block 3 and weight 4 rise at
  ω2 (R − r)/2 = v1/3 and the block turns with ω3 = ω2 (R + r)/(R + r) = v1/(3r). Weight 1 wins:
  G1 = 2G against (G3 + G4)/3 = 2G/3. With q the descent of weight 1: A = m1 + m2 i2²/R² +
  (m3 + m4)/9 + (m3 (2r)²/2)/(9 r²) = 2 + 4/9 + 2/9 + 2/9 = 26/9 m = 2.889 m, driving force
  G1 − (G3 + G4)/3 = 4G/3, so a1 = (4/3) g/(26/9) = 6g/13 = 4.528 m/s², a4 = a1/3 = 1.509 m/s²;
  cutting the threads, T(1-2) = G1 − m1 a1 = 14G/13 = 1.077 G, T(3-4) = G4 + m4 a4 = 15G/13 =
  1.154 G. Every given enters: G1..G4, R/r and i2x.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
scene:
  title: "8.4 variant 5"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i2: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: (R_over_r + 1)*r/2}
    - {name: "4", mass: m4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: -R_over_r*r, y: -0.75, angle: 270, coordinate: q}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2", radius: R_over_r*r, side: right}, b: {body: "1"}, angle: 270}]
    - {kind: slides, body: "3", x: (R_over_r - 1)*r/2, y: -0.6, angle: 90, rotates: true}
    - kind: thread
      name: "2-3 left branch (drum r to block 3)"
      segments: [{a: {body: "2", radius: r, side: right}, b: {body: "3", radius: (R_over_r + 1)*r/2, side: right}, angle: 270}]
    - kind: thread
      name: "2-3 right branch (drum R to block 3)"
      segments: [{a: {body: "2", radius: R_over_r*r, side: left}, b: {body: "3", radius: (R_over_r + 1)*r/2, side: left}, angle: 270}]
    - {kind: slides, body: "4", x: (R_over_r - 1)*r/2, y: -1.05, angle: 90}
    - kind: thread
      name: "3-4"
      segments: [{a: {body: "3"}, b: {body: "4"}, angle: 270}]
