# Task 8.2, variant 15: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Schema: variants/8.2/README.md. Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "15"
title: "Roller 3, unwinding its thread, rolls down the α-plane and lifts block 4 with load 1 over wheel 2"
picture: >-
  Roller 3 (a homogeneous cylinder of radius R3) rolls without slipping down a plane inclined at
  α = 60° that descends to the right of the fixed wheel 2. A thread wound round the roller leaves it
  at the top (the side away from the plane), runs up parallel to the plane to wheel 2 (radius R2,
  radius of gyration i2), over its top and down its left side to the movable block 4, under it and
  up to the ceiling. Load 1 hangs from the axle of block 4 and rises.
assumptions:
  - "Roller 3 and block 4 are homogeneous disks (no radii of gyration given); the radius of block 4 cancels, R3 enters through the rolling resistance δ/R3."
  - "The thread leaves roller 3 tangentially at the point farthest from the plane, so it moves at twice the roller's centre speed."
  - "Both branches at block 4 are vertical; the thread does not slip on wheel 2, block 4 or roller 3."
  - "No sliding friction (variant 15 is not in that list: load 1 hangs freely); rolling friction acts on roller 3, normal force m3 g cos α."
reasoning: >-
  As in variant 13 the row has rolling friction of body 3 on the single plane α, no f (load 1
  hangs), wheel 2 with R2 and i2 and a light body 4 without a radius (a movable block). Here the
  heavy roller (4m on a 60° plane) unwinds a thread from its top: the thread moves at 2 v3 and, via
  the 2:1 block, at 2 v1, so the roller centre moves exactly with load 1 (v3 = v1, ω3 = v1/R3,
  ω2 = 2 v1/R2, v4 = v1). A = m1 + (3/2) m4 + 4 m2 i2²/R2² + (3/2) m3 = 9.37 m and
  F = g [m3 (sin α − (δ/R3) cos α) − m1 − m4] = 1.93077 m g (constant, load 1 rises). a1 = F/A
  = 2.0214 m/s², v1 = √(2 a1 s) = 2.4626 m/s at s = 1.5 m. α, δ and R3 enter through the roller's
  force, R2 and i2 through wheel 2's inertia, every mass through A and F.
assumed:
  R4: {value: 8, unit: cm, why: "block 4 is a uniform disk: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 15"
  parameters: {m1: kg, m2: kg, m3: kg, m4: kg, R2: m, i2: m, R3: m, R4: m, alpha: deg, delta: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: gyration, gyration: i2, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
    - {name: "4", mass: m4, shape: disk, radius: R4}
  connections:
    - {kind: fixed, body: "2", x: 0, y: 0}
    # roller 3 on the plane descending to the right: its line points down the plane (360° − α),
    # the plane on its right (below)
    - {kind: rolls, body: "3", x: 0.6297, y: -0.9906, angle: "360 - alpha", radius: R3}
    - {kind: slides, body: "4", x: "-R2 - R4", y: -1.0, angle: 90, rotates: true}
    # load 1 rises: its coordinate points up
    - {kind: slides, body: "1", x: "-R2 - R4", y: -1.5, angle: 90, coordinate: s1}
    - kind: thread
      name: "3-2-4-ceiling"
      segments:
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3", radius: R3, side: left}, angle: "360 - alpha"}
        - {a: {body: "2", radius: R2, side: right}, b: {body: "4", radius: R4, side: left}, angle: 270}
        - {a: {body: "4", radius: R4, side: left}, b: {}, angle: 90}
    - kind: thread
      name: "4-1"
      segments:
        - {a: {body: "4"}, b: {body: "1"}, angle: 270}
  forces:
    - {kind: rolling_friction, body: "3", delta: delta}
