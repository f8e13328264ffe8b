# Task 8.2, variant 3: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "3"
title: "Load 1 slides down a 45° plane; the thread over pulley 2 lifts the light movable block 3 with load 4"
picture: >-
  Load 1 lies on a plane inclined at α = 45° and slides down it. Its thread runs parallel to the
  plane up to the fixed pulley 2 at the top, over it and down to the movable block 3; it passes
  under block 3 and is tied to the ceiling. Load 4 hangs from the axle of block 3.
assumptions:
  - "Pulley 2 and block 3 are homogeneous disks (the table gives no radii of gyration); their radii cancel."
  - "Both branches of the thread at block 3 are vertical; the thread does not slip on the pulleys."
  - "Sliding friction acts on load 1 only (f), with the normal force m1 g cos α; no rolling friction (variant 3 is not in that list)."
reasoning: >-
  The row gives only α, f, s and four masses, with sliding friction on body 1 and no rolling
  friction and no radii, so all wheels are uniform disks whose radii cancel: load 1 on the α-plane
  drives the fixed pulley 2 (mass m) and the light movable block 3 (m/10) that lifts load 4 (m).
  Block 3 rises at v1/2 and turns at ω3 = v1/(2 R3), so A = m1 + m2/2 + 3 m3/8 + m4/4 = 1.7875 m.
  The driving force m1 g (sin α − f cos α) = 0.6364 m g beats the resistance (m3 + m4) g/2 = 0.55 m g
  (the other way round, block 3 with load 4 could not drag load 1 up the plane: 0.55 < 0.7778), so
  the system starts as the statement says with F = 0.08640 m g; a1 = F/A = 0.4742 m/s² and
  v1 = sqrt(2 a1 s) = 1.377 m/s after s = 2 m. Every given enters: α and f through the driving force,
  m2 and m3 through A, m3 and m4 through the lifted weight, m1 through both.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
  R3: {value: 8, unit: cm, why: "uniform disk block: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 3"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, alpha: deg, f: "", R2: m, R3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4}
  connections:
    - {kind: slides, body: "1", x: -0.8707, y: -0.7293, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    - {kind: slides, body: "3", x: "R2 + R3", y: -1.4, angle: 90, rotates: true}
    - {kind: slides, body: "4", x: "R2 + R3", y: -1.9, angle: 90}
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
