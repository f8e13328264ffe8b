# Task 8.2, variant 9: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "9"
title: "Load 1 slides down the α-plane; the thread over pulley 2 pulls the heavy roller 3 along a horizontal floor"
picture: >-
  Load 1 lies on a plane inclined at α = 30° and slides down it. Its thread runs parallel to the
  plane up to the fixed pulley 2 at the top corner, over it, and horizontally to the axle of the
  heavy roller 3 (radius R3, radius of gyration i3), which rolls without slipping on the horizontal
  floor towards the pulley.
assumptions:
  - "Pulley 2 is a homogeneous disk (no radius or radius of gyration given); its radius cancels."
  - "Roller 3 (outer radius R3, radius of gyration i3) is pulled by its axle and rolls without slipping on the horizontal floor; the thread is horizontal there."
  - "Sliding friction acts on load 1 (f, normal force m1 g cos α), rolling friction on roller 3 (δ, normal force m3 g)."
reasoning: >-
  One angle α with f (load 1 slides on the α-plane) and δ for body 3 but no β: roller 3 rolls on a
  horizontal floor; no radius for body 2, so pulley 2 is a uniform disk whose radius cancels; roller
  3 has R3 and i3. Tied to its axle, roller 3 moves with v1 and turns at v1/R3, so
  A = m1 + m2/2 + m3 (1 + i3²/R3²) = 1 + 1 + 9·13/9 = 15 m (the round value speaks for m3 = 9m as
  printed). Only rolling resistance holds roller 3 back, so
  F = g [m1 (sin α − f cos α) − δ m3/R3] = (0.5 − 0.10392 − 0.075) m g = 0.32108 m g > 0,
  a1 = F/A = 0.2100 m/s² and v1 = sqrt(2 a1 s) = 0.7937 m/s after s = 1.5 m. Every given enters:
  α, f, m1 in the drive, m3, δ, R3 in the rolling resistance, m2, i3, R3, m3 in A.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 9"
  parameters: {m1: kg, m2: kg, m3: kg, alpha: deg, f: "", delta: m, R2: m, R3: m, i3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: gyration, gyration: i3, radius: R3}
  connections:
    - {kind: slides, body: "1", x: -0.9, y: -0.4, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    # roller 3 on the floor (the floor is on the right of direction 0); it moves to the left
    - {kind: rolls, body: "3", x: 2.3, y: R2, angle: 0, radius: R3}
    - kind: thread
      name: "1-2-3"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: 0}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
