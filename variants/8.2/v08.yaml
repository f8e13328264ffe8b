# Task 8.2, variant 8: a reconstruction (the figure is lost). The row's numbers are in table.yaml.
# Frame: x right, y up, metres; angles in degrees (ccw from x).
task: "8.2"
variant: "8"
title: "Load 1 slides down the α-plane; the thread over pulley 2 pulls the homogeneous roller 3 up the β-plane"
picture: >-
  A ridge with two faces: on the left a plane inclined at α = 30°, on the right a plane inclined
  at β = 45°; the fixed pulley 2 sits at the top. Load 1 lies on the α-plane and slides down it.
  Its thread runs parallel to the α-plane up to pulley 2, over it, and down parallel to the
  β-plane to the axle of roller 3, a homogeneous cylinder that rolls without slipping up the β-plane.
assumptions:
  - "Pulley 2 is a homogeneous disk (no radius or radius of gyration given); its radius cancels. Roller 3 is a homogeneous solid cylinder (no i3 given)."
  - "The thread is tied to the axle of roller 3 and does not slip on pulley 2."
  - "Sliding friction acts on load 1 (f), rolling friction on roller 3 (δ), with normal forces m1 g cos α and m3 g cos β (strings parallel to the planes)."
reasoning: >-
  The row has the layout of variant 2 (α, β, R3, f for body 1, δ for body 3, no radius of body 2)
  but no i3, so roller 3 is a homogeneous cylinder: load 1 on the α-plane drives it up the β-plane
  over the uniform pulley 2, whose radius cancels. All speeds equal v1 (ω3 = v1/R3), so
  A = m1 + m2/2 + 3 m3/2 = 1.75 m. The generalized force is constant:
  F = g [m1 (sin α − f cos α) − m3 (sin β + δ cos β/R3)] = (0.37010 − 0.23727) m g = 0.13282 m g > 0
  (roller 3 alone could not drag load 1 up: m3 sin β < m1 sin α), so a1 = F/A = 0.7446 m/s² and
  v1 = sqrt(2 a1 s) = 1.614 m/s after s = 1.75 m. Every given enters: α, f in the drive of load 1,
  β, δ, R3 in the resistance of roller 3, m1, m2, m3 in A and the work.
assumed:
  R2: {value: 10, unit: cm, why: "uniform disk pulley: its radius cancels (drawn size only)", changes_answer: false}
scene:
  title: "8.2 variant 8"
  parameters: {m1: kg, m2: kg, m3: kg, alpha: deg, beta: deg, f: "", delta: m, R2: m, R3: m}
  coordinates: [s1]
  bodies:
    - {name: "1", mass: m1}
    - {name: "2", mass: m2, shape: disk, radius: R2}
    - {name: "3", mass: m3, shape: disk, radius: R3}
  connections:
    - {kind: slides, body: "1", x: -0.8982, y: -0.4031, angle: "180 + alpha", coordinate: s1}
    - {kind: fixed, body: "2", x: 0, y: 0}
    # roller 3 on the β-plane (descending to the right); it moves up-left, i.e. backwards along
    # the line direction -β, whose right-hand side is the plane
    - {kind: rolls, body: "3", x: 2.0707, y: -1.9293, angle: "-beta", radius: R3}
    - kind: thread
      name: "1-2-3"
      segments:
        - {a: {body: "1"}, b: {body: "2", radius: R2, side: left}, angle: alpha}
        - {a: {body: "2", radius: R2, side: left}, b: {body: "3"}, angle: "-beta"}
  forces:
    - {kind: friction, body: "1", f: f}
    - {kind: rolling_friction, body: "3", delta: delta}
