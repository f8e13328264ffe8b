# Task 8.2, variant 19: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "19"
title: "Load 1 slides down the α-plane; over wheel 2 the thread lifts movable block 3 with load 4"
picture: >-
  Load 1 lies on a rough plane inclined at α = 60° and slides down it. Its thread runs parallel to
  the plane up to the fixed wheel 2 (radius R2, radius of gyration i2), over it and down its right
  side to the movable block 3, under block 3 and up to the ceiling. Load 4 hangs from the axle of
  block 3 and rises.
assumptions:
  - "Block 3 is a homogeneous disk (no radius of gyration given); its radius cancels."
  - "Both branches of the thread at block 3 are vertical; the thread does not slip on wheel 2 or block 3."
  - "Sliding friction acts on load 1 only (f); no rolling friction (variant 19 is not in that list)."
reasoning: >-
  The row gives one plane α with friction on load 1, a wheel 2 with R2 and i2, a light body 3 with
  no radius (m/10: a movable block) and a load 4 = m, so load 1 sliding down lifts block 3 and
  load 4 through a 2:1 tackle: its pull m1 (sin α − f cos α) = 0.79103 m beats (m3 + m4)/2 = 0.55 m,
  while a direct lift of load 4 (m) or the reverse motion would not start. Speeds: ω2 = v1/R2,
  v3 = v4 = v1/2, ω3 = v1/(2 r3), so A = m1 + m2 i2²/R2² + (3/8) m3 + m4/4 = 1.51898 m and
  F = g [m1 (sin α − f cos α) − (m3 + m4)/2] = 0.24103 m g (constant). a1 = F/A = 1.5566 m/s²,
  v1 = √(2 a1 s) = 2.1610 m/s at s = 1.5 m. α and f enter through load 1's force, R2 and i2 through
  wheel 2's inertia, every mass through A and F.
assumed:
  R3: {value: 8, unit: cm, why: "block 3 is a uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 19"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, alpha: deg, f: ""}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "1", x: -0.9275, y: -1.1264, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "3", x: "R2 + R3", y: -1.0, angle: 90, rotates: true}
    - {kind: slides, body: "4", x: "R2 + R3", y: -1.5, angle: 90}
    - kind: thread
      name: "1-2-3-ceiling"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: right}, angle: 270}
        - {a: {body: "3", radius: R3, side: right}, b: {}, angle: 90}
    - kind: thread
      name: "3-4"
      segments:
        - {a: {body: "3"}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
