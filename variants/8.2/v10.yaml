# Task 8.2, variant 10: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "10"
title: "Load 1 slides down a 60° plane and, over pulleys 2 and 3, lifts the hanging load 4"
picture: >-
  Load 1 lies on a plane inclined at α = 60° and slides down it. Its thread runs parallel to the
  plane up to the fixed pulley 2 at the top corner, over it, horizontally to the fixed pulley 3 at
  the edge of a shelf, over it and down to load 4, which hangs free and is lifted.
assumptions:
  - "Pulleys 2 and 3 are homogeneous disks (no radii or radii of gyration given); their radii cancel."
  - "The thread between the pulleys is horizontal, the branch to load 4 vertical; no slip on the pulleys."
  - "Sliding friction acts on load 1 only (f, normal force m1 g cos α); no rolling friction (variant 10 is not in that list)."
reasoning: >-
  The row gives only α, f, s and four masses, no radii and no rolling friction: load 1 slides on the
  α-plane, bodies 2 and 3 (both m/4) are uniform pulleys whose radii cancel, and body 4 (m/5) is a
  hanging load; the scene chosen (unlike the movable block of variants 1 and 3) leads the thread
  over two fixed pulleys to load 4, so every body moves with v1 and
  A = m1 + m2/2 + m3/2 + m4 = 1.45 m. The generalized force is constant,
  F = g [m1 (sin α − f cos α) − m4] = (0.86603 − 0.05 − 0.2) m g = 0.61603 m g > 0 (load 4 cannot pull
  load 1 up), so a1 = F/A = 4.168 m/s² and v1 = sqrt(2 a1 s) = 5.001 m/s after s = 3 m. Every given
  enters: α and f in the drive, m4 in the lifted weight and A, m2 and m3 in A, m1 in both.
  Doubt: a movable block 3 carrying load 4 (as in variant 1) fits the row equally well
  (A = m1 + m2/2 + 3 m3/8 + m4/4, F = g [m1 (sin α − f cos α) − (m3 + m4)/2]); check against the book.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
  R3: {value: 8, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 10"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, alpha: deg, f: "", R2: m, R3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "1", x: -0.3815, y: -0.4607, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: fixed, body: "3", x: 1.5, y: "R2 - R3"}
    - {kind: slides, body: "4", x: "1.5 + R3", y: -3.6, angle: 90}
    - kind: thread
      name: "1-2-3-4"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: left}, angle: 0}
        - {a: {body: "3", radius: R3, side: left}, b: {body: "4"}, angle: 270}
  forces:
    - {kind: friction, body: "1", f: f}
