# Task 8.2, variant 4: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "4"
title: "Load 1 on movable block 4 turns wheel 2, whose crank AB and link BC drive roller 3 to and fro"
picture: >-
  Wheel 2 (radius R2, radius of gyration i2) turns about a fixed horizontal axle O. A thread wound
  on its rim leaves it on the left, runs down, passes under the movable block 4 and is tied to the
  ceiling; load 1 hangs from the axle of block 4. A crank pin A on the rim of wheel 2, drawn at the
  top, carries the massless rod AB; its massless slider B moves in a horizontal guide through O,
  and the massless horizontal link BC pushes and pulls the heavy roller 3 (a homogeneous cylinder
  of radius R3), which rolls without slipping on the horizontal floor to the right.
assumptions:
  - "Block 4 is a homogeneous disk (no radius of gyration given); its radius cancels. Wheel 2 has the given radius of gyration i2; roller 3 is a homogeneous solid cylinder."
  - "The crank pin A is on the rim of wheel 2 (OA = R2) and is drawn at the top (OA perpendicular to the guide of B), as in the worked example."
  - "Rod AB has the length l = 4·OA (the ratio of the worked example; the table gives none). It sets the to-and-fro path of roller 3 and so the work of rolling friction."
  - "Both branches at block 4 are vertical; no slip of the thread on wheel 2 and block 4."
  - "Masses of slider B, links AB and BC are neglected (the row's note); no sliding friction (variant 4 is not in that list), rolling friction on roller 3 only."
reasoning: >-
  No angles and no f, but δ for body 3, a heavy m3 = 40 m with R3 and the note on slider B and links
  AB, BC: so it is the worked example's crank-slider without the rod's mass: a hanging load drives a
  crank wheel 2 (R2, i2), which drives roller 3 rolling on the floor; body 4 (m) is the movable block
  that carries load 1, which makes wheel 2 turn through φ2 = 2 s/R2 = π, the worked example's angle:
  pin A goes from the top to the bottom, ω_AB = 0 at both ends and roller 3 returns to its start
  after a path 2 (sqrt(l² − R2²) − (l − R2)) = 0.3492 m. At the end v_C3 = v_A = 2 v1, so
  A = m1 + 3 m4/2 + m2 i2² (2/R2)² + (3/2) m3 (2)² = 1 + 1.5 + 6.48 + 240 = 248.98 m; the work is
  (m1 + m4) g s − δ m3 g · 0.3492/R3 = (0.62832 − 0.10476) m g = 0.52356 m g, so v1 = 0.2031 m/s.
  The start is sure (A'(0) v² = 0, a1(0) = 2 m g/A(0) with A(0) = A(s)). At the end the slider speeds
  up, dv_B/ds = (2/R2)² R2²/sqrt(l² − R2²) = 5.164 v1/m, so A' = 3 m3 · 2 · 5.164 = 1239.4 m per m and
  a1 = [(m1 + m4) g − δ m3 g · 2/R3 − A' v1²/2]/A = (13.734 − 25.567)/248.98 = −0.04753 m/s²: body 1
  is decelerating at that instant (the book's dT = ΣdA with a constant A would give +0.0552).
  Every given enters: R2 and i2 in T2 and the crank, R3 and δ in the rolling resistance, m1, m4 in
  the drive and A, m2, m3 in A (m3 also in the resistance).
assumed:
  l: {value: "4*R2", unit: m, why: "rod AB = 4·OA, the ratio of the worked example (AB = 4 R3 there); not a given, it sets the path of roller 3 (does not cancel)", changes_answer: true}
  R4: {value: 10, unit: cm, why: "uniform disk block: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 4"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, delta: m, l: m, R4: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4, shape: disk, radius: R4}
    - {name: B, mass: 0}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "1", x: "-R2 - R4", y: -1.3, angle: 270, coordinate: s1}
    - {kind: slides, body: "4", x: "-R2 - R4", y: -0.8, angle: 270, rotates: true}
    - kind: thread
      name: "4-1 (load on the block's axle)"
      segments:
        - {a: {body: "4"}, b: {body: "1"}, angle: 270}
    - kind: thread
      name: "2-4-ceiling"
      segments:
        - {a: {body: "2", radius: R2, side: right}, b: {body: "4", radius: R4, side: left}, angle: 270}
        - {a: {body: "4", radius: R4, side: left}, b: {}, angle: 90}
    - {kind: crank_slider, crank: "2", pin: R2, pin_angle: 90, slider: B, length: l, x: 0, y: 0, angle: 0, side: 1}
    - {kind: rolls, body: "3", x: 1.6, y: 0, angle: 0, radius: R3}
    - kind: thread
      name: "B-3 (link BC)"
      segments:
        - {a: {body: B}, b: {body: "3"}, angle: 0}
  forces:
    - {kind: rolling_friction, body: "3", delta: delta}
