# Task 8.4, variant 7: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
task: "8.4"
variant: "7"
title: "Weight 1 slides down a rough incline on drum R of step pulley 2; drum r lifts the movable block 3"
picture: >-
  The step pulley 2 (drums R = 3r and r, radius of gyration 2r) turns about a fixed horizontal
  axis at the top of a rough plane inclined at α = 60° (friction coefficient f). Weight 1 lies on
  the plane below and to the left; its thread, parallel to the plane, leaves the upper left of
  drum R. A thread wound on drum r leaves its right side, goes vertically down, under the
  movable block 3 (a solid disk) and vertically up to the ceiling.
assumptions:
  - "The incline angle α = 60° is not in the table; it is the worked example's angle (Fig. 114)."
  - "Block 3 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "Weight 1's thread is parallel to the incline (normal force G1 cos α); both branches at block 3 are vertical; the threads do not slip."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  Same data as variants 6 and 8 (G1 = G3 = 2G, R/r = 3, i2x = 2r, f = 0.2), here with body 3 a
  movable block (a solid disk, no i3) and the friction on weight 1, which slides on an incline
  like the worked example's weight 1 (α = 60° assumed, as there). Weight 1 slides down from
  rest: per unit of its travel G1 (sin α − f cos α) = 2G (0.8660 − 0.1) = 1.532 G drives against
  the block's G3 r/(2R) = G/3. With q the travel of weight 1 down the plane, ω2 = q'/R,
  v3 = q' r/(2R) = q'/6, ω3 = v3/R3: A = m1 + m2 i2²/R² + m3/36 + (m3/2)/36 = 2 + 4/9 + 1/18 +
  1/36 = 2.5278 m, driving generalized force 1.5321 G − 0.3333 G = 1.1987 G, so
  a1 = 1.1987 g/2.5278 = 4.652 m/s²; cutting the thread at weight 1, T(1-2) = G1 sin α −
  f G1 cos α − m1 a1 = (1.5321 − 0.9484) G = 0.5836 G. Every given enters: G1, G2, G3, R/r,
  i2x and f.
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R3: {value: 12, unit: cm, why: "uniform disk: its radius cancels", changes_answer: false}
  alpha: {value: 60, unit: deg, why: "the incline of the worked example (Fig. 114); the table gives no angle", changes_answer: true}
scene:
  title: "8.4 variant 7"
  parameters: {m1: kg, m2: kg, m3: kg, r: m, R_over_r: "", i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R_over_r*r}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - kind: slides
      body: "1"
      x: "-R_over_r*r*sin(alpha*pi/180) - 0.7*cos(alpha*pi/180)"
      y: "R_over_r*r*cos(alpha*pi/180) - 0.7*sin(alpha*pi/180)"
      angle: "180 + alpha"
      coordinate: q
    - {kind: slides, body: "3", x: r + R3, y: -0.55, angle: 90, rotates: true}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "1"}, b: {body: "2", radius: R_over_r*r, side: left}, angle: alpha}]
    - kind: thread
      name: "2-3-ceiling"
      segments:
        - {a: {body: "2", radius: r, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
  forces:
    - {kind: friction, body: "1", f: f}
