# Task 8.2, variant 6: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "6"
title: "Roller 3 rolls down the β-plane and, over pulley 2, drags load 1 up the α-plane"
picture: >-
  A ridge with two faces: on the left a plane inclined at α = 30°, on the right a plane inclined
  at β = 45°; the fixed pulley 2 sits at the top. Load 1 lies on the α-plane; its thread runs
  parallel to that plane up to pulley 2, over it, and down parallel to the β-plane to the axle of
  roller 3, a homogeneous cylinder that rolls without slipping down the β-plane and pulls load 1
  up its plane.
assumptions:
  - "Pulley 2 is a homogeneous disk (no radius or radius of gyration given); its radius cancels. Roller 3 is a homogeneous solid cylinder (no i3 given)."
  - "The thread is tied to the axle of roller 3 and does not slip on pulley 2."
  - "Sliding friction acts on load 1 (f), rolling friction on roller 3 (δ), with normal forces m1 g cos α and m3 g cos β (strings parallel to the planes)."
reasoning: >-
  The row gives α and β, R3 without i3, f for body 1 and δ for body 3, no radius for body 2: the
  two-plane ridge with the uniform pulley 2 on top and the homogeneous roller 3 on the β-plane, as
  in variants 2, 8, 11. With these masses load 1 cannot pull roller 3 up (m1 (sin α − f cos α) =
  0.4134 < m3 sin β = 0.7071), while roller 3 rolling down beats load 1 on its way up:
  m3 (sin β − δ cos β/R3) − m1 (sin α + f cos α) = 0.70004 − 0.58660 = 0.11343 (× m g) > 0, so body 1
  moves UP the α-plane (s1 counted up the plane). All speeds equal v1 (ω3 = v1/R3), so
  A = m1 + m2/2 + 3 m3/2 = 4.0 m, a1 = 0.11343 g/4 = 0.2782 m/s² and v1 = sqrt(2 a1 s) = 0.9136 m/s
  after s = 1.5 m. Every given enters: α, f, m1 in the resistance of load 1, β, δ, R3, m3 in the
  drive of roller 3, m2 and m3 (and m1) in A.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 6"
  parameters: {m1: kg, m2: kg, m3: kg, alpha: deg, beta: deg, f: "", delta: m, R2: m, R3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    # load 1 moves UP the α-plane, towards pulley 2
    - {kind: slides, body: "1", x: -1.9946, y: -1.0361, angle: alpha, coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    # roller 3 rolls down the β-plane (descending to the right; the plane is on the right of -β)
    - {kind: rolls, body: "3", x: 0.6207, y: -0.4793, angle: "-beta", radius: R3}
    - kind: thread
      name: "1-2-3"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: "-beta"}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
