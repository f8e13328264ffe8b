# Task 8.4, variant 29: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md (the same format; task "8.4", coordinate q). x right, y up, m.
#
# Thread sides (connections.py): for a segment of direction e the "left" tangent point is on the
# k×e side. Rightward (0°): left = top. Downward (270°): left = the +x side, right = the -x side;
# upward (90°): right = the +x side.
task: "8.4"
variant: "29"
title: "Weight 1 on movable block 2 hangs from drum R of step pulley 3; drum r draws the step roller 4"
picture: >-
  The step pulley 3 (drums R = 2r and r, radius of gyration i3 = r√2) turns about a fixed
  horizontal axis at the edge of a horizontal table. A thread from the ceiling goes down, under the
  movable block 2 (a solid disk) and up to drum R of pulley 3 (right side), on which it is wound;
  weight 1 hangs on a vertical thread from the axle of block 2. A thread wound on drum r leaves its
  top horizontally along the table to the top of drum r of the step roller 4, identical to pulley
  3 (drums 2r and r, i4 = i3), which rolls without slipping on the table on its drum R.
assumptions:
  - "Body 4 is a step wheel identical to body 3 (drums R = 2r and r; the table's i4x = i3x), rolling on the table on its drum R; the thread is wound on its hub r and leaves it from the top."
  - "Block 2 is a solid homogeneous disk (no radius of gyration is given); its radius cancels."
  - "The axes of pulley 3 and roller 4 are at the same height (equal drums), so the thread between the tops of their drums r is horizontal; the other threads are vertical; none slips."
  - "r = 10 cm sets the drawing's scale: the answers do not depend on it."
reasoning: >-
  G3 with i3x = r√2 and R/r = 2 is a step pulley; body 4 has i4x = i3x, so it is a wheel of the
  same kind, here a step roller; G2 = 3G without a radius of gyration is a solid block, and
  G1 = 6G is the only weight. No f and no P: the roller runs on a horizontal table. With v1 of
  weight 1 down: v2 = v1, ω2 = v1/R2; the loop winds drum R at 2v1, so ω3 = v1/r and drum r draws
  its thread at v1; the top of the roller's drum r moves at v4 (R + r)/R = 1.5 v4, so v4 = 2v1/3,
  ω4 = v4/R = v1/(3r). A = m1 + 1.5 m2 + m3 i3²/r² + m4 (4/9) + m4 i4²/(9 r²) = 6 + 4.5 + 2 +
  0.4444 + 0.2222 = 13.1667 m; Q = G1 + G2 = 9G, weight 1 descends: a1 = 9 g/13.1667 = 6.706 m/s²
  (0.68354 g); T(1-2) = G1 − m1 a1 = 6G(1 − 0.68354) = 1.8987 G. Every given enters: G1..G4,
  R/r (pulley and roller), i3x (and through i4 = i3 the roller).
assumed:
  r: {value: 10, unit: cm, why: "scale of the drawing: the answers do not depend on r", changes_answer: false}
  R2: {value: 12, unit: cm, why: "block 2 is a uniform disk: its radius cancels", changes_answer: false}
  i4: {value: "i3", why: "the table: i4x = i3x", changes_answer: false}
scene:
  title: "8.4 variant 29"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, r: m, R_over_r: "", i3: m, i4: m, R2: m}
  coordinates: [q]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R_over_r*r}
    - {name: "4", mass: m4, shape: gyration, gyration: i4, radius: R_over_r*r}
  connections:
    - {kind: fixed, body: "3", x: 0, y: 0}
    - {kind: rolls, body: "4", x: -0.75, y: 0, angle: 0, radius: R_over_r*r}
    - {kind: slides, body: "2", x: R_over_r*r + R2, y: -0.45, angle: 270, rotates: true}
    - {kind: slides, body: "1", x: R_over_r*r + R2, y: -0.85, angle: 270, coordinate: q}
    - kind: thread
      name: "4-3"
      segments: [{a: {body: "4", radius: r, side: left}, b: {body: "3", radius: r, side: left}, angle: 0}]
    - kind: thread
      name: "3-2-ceiling"
      segments:
        - {a: {body: "3", radius: R_over_r*r, side: left}, b: {body: "2", radius: R2, side: right}, angle: 270}
        - {a: {body: "2", radius: R2, side: right}, b: {}, angle: 90}
    - kind: thread
      name: "1-2"
      segments: [{a: {body: "2"}, b: {body: "1"}, angle: 270}]
